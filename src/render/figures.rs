//! The paper's figures, re-rendered: each figure's parameters, camera and shading, the
//! frame that puts the planet where the figure has it, and the agreement of a render with
//! the figure.
//!
//! The figures are crops of the original's canvas, so a render is aligned to a figure by
//! the planet's silhouette: the atmosphere's disc, fitted to the edge of the non-black
//! pixels (Kåsa's algebraic circle fit, I. Kåsa, IEEE Trans. Instrum. Meas. 25(1), 1976),
//! against the disc the camera projects. Agreement is judged on the ground's layout: over
//! the pixels that both pictures show as land (green or sand) or sea (blue), the share
//! where they agree. White (snow, and the clouds, which move with time) is left out: with
//! it the clouds' noise outweighed the ground (tried on all four figures).

use super::Shading;
use super::image::RgbaImage;
use crate::params::Preset;
use crate::scene::{CAMERA_FOV_Y_DEG, OrbitCamera};
use crate::shells::PLANET_RADIUS;

/// A circle in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    pub cx: f32,
    pub cy: f32,
    pub r: f32,
}

/// What a pixel shows, as far as the agreement cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    Land,
    Sea,
    /// Snow (and clouds: white too, which move with time).
    White,
    /// Space and the night side: nothing brighter than 40 of 255.
    Dark,
    /// Rock, grey shadow, the atmosphere's haze: left out.
    Other,
}

/// The class of a display colour: sea where blue leads clearly, land where green leads or
/// where the sand's red-yellow does (the thresholds were read off the figures' beaches,
/// forests and seas).
pub fn classify(c: [u8; 4]) -> Class {
    let [r, g, b] = [c[0] as i32, c[1] as i32, c[2] as i32];
    let max = r.max(g).max(b);
    if max < 40 {
        return Class::Dark;
    }
    let min = r.min(g).min(b);
    if min > 150 && max - min < 40 {
        Class::White
    } else if b > r + 25 && b > g + 25 {
        Class::Sea
    } else if (g > r + 20 && g > b + 20) || (r > b + 45 && g > b + 35) {
        Class::Land
    } else {
        Class::Other
    }
}

/// The atmosphere's disc in `img`: Kåsa's fit to the outer silhouette of the non-black
/// region (in each row its first and last pixel brighter than `threshold`, in each column
/// its top and bottom one), leaving out points on the image's border, where a crop cuts
/// the disc. `None` when too little of the outline is visible.
pub fn fit_disc(img: &RgbaImage, threshold: u8) -> Option<Disc> {
    let (w, h) = (img.width, img.height);
    let lit = |x: u32, y: u32| {
        let c = img.get(x, y);
        c[0].max(c[1]).max(c[2]) > threshold
    };
    let mut points: Vec<(u32, u32)> = Vec::new();
    for y in 0..h {
        let first = (0..w).find(|&x| lit(x, y));
        let last = (0..w).rev().find(|&x| lit(x, y));
        points.extend(
            first
                .map(|x| (x, y))
                .into_iter()
                .chain(last.map(|x| (x, y))),
        );
    }
    for x in 0..w {
        let first = (0..h).find(|&y| lit(x, y));
        let last = (0..h).rev().find(|&y| lit(x, y));
        points.extend(
            first
                .map(|y| (x, y))
                .into_iter()
                .chain(last.map(|y| (x, y))),
        );
    }
    // Sums for the linear least squares of x^2 + y^2 + D x + E y + F = 0.
    let mut m = [[0.0f64; 3]; 3];
    let mut v = [0.0f64; 3];
    let mut n = 0usize;
    for (x, y) in points {
        if x < 2 || y < 2 || x + 2 >= w || y + 2 >= h {
            continue;
        }
        let (fx, fy) = (x as f64, y as f64);
        let row = [fx, fy, 1.0];
        let rhs = -(fx * fx + fy * fy);
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += row[i] * row[j];
            }
            v[i] += row[i] * rhs;
        }
        n += 1;
    }
    if n < 50 {
        return None;
    }
    let [d, e, f] = solve3(m, v)?;
    let (cx, cy) = (-d / 2.0, -e / 2.0);
    let r2 = cx * cx + cy * cy - f;
    (r2 > 0.0).then(|| Disc {
        cx: cx as f32,
        cy: cy as f32,
        r: r2.sqrt() as f32,
    })
}

/// `m x = v` by Cramer's rule; `None` when `m` is singular.
fn solve3(m: [[f64; 3]; 3], v: [f64; 3]) -> Option<[f64; 3]> {
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-9 {
        return None;
    }
    Some(std::array::from_fn(|k| {
        let mut a = m;
        for i in 0..3 {
            a[i][k] = v[i];
        }
        det(a) / d
    }))
}

/// The disc a sphere of `radius` about the camera's target projects to, in a `height`-pixel
/// tall image centred on the target (the perspective projection of `OrbitCamera`).
pub fn projected_disc(camera: &OrbitCamera, radius: f32, width: u32, height: u32) -> Disc {
    let alpha = (radius / camera.distance).clamp(-1.0, 1.0).asin();
    let half = (CAMERA_FOV_Y_DEG.to_radians() / 2.0).tan();
    Disc {
        cx: width as f32 / 2.0,
        cy: height as f32 / 2.0,
        r: height as f32 / 2.0 * alpha.tan() / half,
    }
}

/// The land / sea agreement of `render` (its disc `rd`) with `figure` (its disc `fd`).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Agreement {
    /// The share of compared pixels on which both show the same class.
    pub score: f64,
    /// Pixels compared: land or sea in both pictures.
    pub pixels: usize,
    /// The share of land among them, in the figure and in the render.
    pub figure_land: f64,
    pub render_land: f64,
}

/// Compares the pixels of `figure` (every `step`-th in each direction) with the pixels of
/// `render` at the same place relative to the discs.
pub fn agreement(
    figure: &RgbaImage,
    fd: Disc,
    render: &RgbaImage,
    rd: Disc,
    step: u32,
) -> Agreement {
    let k = rd.r / fd.r;
    let (mut same, mut n, mut fl, mut rl) = (0usize, 0usize, 0usize, 0usize);
    for y in (0..figure.height).step_by(step.max(1) as usize) {
        for x in (0..figure.width).step_by(step.max(1) as usize) {
            let a = classify(figure.get(x, y));
            if !matches!(a, Class::Land | Class::Sea) {
                continue;
            }
            let rx = rd.cx + (x as f32 - fd.cx) * k;
            let ry = rd.cy + (y as f32 - fd.cy) * k;
            if rx < 0.0 || ry < 0.0 || rx >= render.width as f32 || ry >= render.height as f32 {
                continue;
            }
            let b = classify(render.get(rx as u32, ry as u32));
            if !matches!(b, Class::Land | Class::Sea) {
                continue;
            }
            n += 1;
            same += (a == b) as usize;
            fl += (a == Class::Land) as usize;
            rl += (b == Class::Land) as usize;
        }
    }
    let share = |c: usize| if n > 0 { c as f64 / n as f64 } else { 0.0 };
    Agreement {
        score: share(same),
        pixels: n,
        figure_land: share(fl),
        render_land: share(rl),
    }
}

/// One of the paper's figures and how to re-render it.
#[derive(Clone, Copy, Debug)]
pub struct Figure {
    pub number: u32,
    /// The figure's file under `tests/data/figures/`.
    pub file: &'static str,
    /// The preset of the parameters the figure shows.
    pub preset: Preset,
    /// What the paper's caption says.
    pub caption: &'static str,
    pub camera: OrbitCamera,
    pub shading: Shading,
    /// The part of the figure that is the original's canvas, `(x, y, width, height)` (Figure
    /// 1 is a screenshot of the whole browser window).
    pub canvas: (u32, u32, u32, u32),
    /// The atmosphere's disc in the figure (`fit_disc` of the file); `None` for the close-up.
    pub disc: Option<Disc>,
    /// The land / sea agreement measured for this camera (`tests/suite/figures.rs` keeps it).
    pub agreement: f64,
}

/// The camera of a figure: yaw, pitch, distance.
const fn camera(yaw_deg: f32, pitch_deg: f32, distance: f32) -> OrbitCamera {
    OrbitCamera {
        yaw_deg,
        pitch_deg,
        distance,
        target: glam::Vec3::ZERO,
    }
}

/// The figures, 1 to 5.
pub const FIGURES: [Figure; 5] = [
    Figure {
        number: 1,
        file: "fig1-app.png",
        preset: Preset::Default,
        caption: "the app at its default settings",
        camera: camera(87.5, -30.0, 1080.0),
        shading: Shading::Dfdx,
        canvas: (680, 215, 1180, 1438),
        disc: Some(Disc {
            cx: 533.6,
            cy: 741.4,
            r: 559.8,
        }),
        agreement: 0.735,
    },
    Figure {
        number: 2,
        file: "fig2-poles-lower-sea.png",
        preset: Preset::Poles,
        caption: "larger poles and a lower sea",
        camera: camera(10.0, 18.0, 692.0),
        shading: Shading::Dfdx,
        canvas: (0, 0, 2516, 1036),
        disc: Some(Disc {
            cx: 1252.2,
            cy: 1131.2,
            r: 1023.8,
        }),
        agreement: 0.963,
    },
    Figure {
        number: 3,
        file: "fig3-flatter-higher-mountains.png",
        preset: Preset::Highlands,
        caption: "less surface variation and higher mountains",
        camera: camera(15.0, 60.0, 900.0),
        shading: Shading::Dfdx,
        canvas: (0, 0, 1174, 1162),
        disc: Some(Disc {
            cx: 576.1,
            cy: 581.3,
            r: 556.8,
        }),
        agreement: 0.907,
    },
    Figure {
        number: 4,
        file: "fig4-default.png",
        preset: Preset::Default,
        caption: "the default settings",
        camera: camera(0.0, 0.0, 1000.0),
        shading: Shading::Dfdx,
        canvas: (0, 0, 1170, 1166),
        disc: Some(Disc {
            cx: 586.1,
            cy: 585.2,
            r: 556.7,
        }),
        agreement: 0.834,
    },
    Figure {
        number: 5,
        file: "fig5-polygons.png",
        preset: Preset::Default,
        caption: "the polygons that derivative normals show",
        camera: camera(20.0, 10.0, 335.0),
        shading: Shading::Dfdx,
        canvas: (0, 0, 1242, 1060),
        disc: None,
        agreement: 0.0,
    },
];

/// Figure `n` (1 to 5).
pub fn figure(n: u32) -> Option<&'static Figure> {
    FIGURES.iter().find(|f| f.number == n)
}

/// Where a render goes to reproduce a figure's frame: render `canvas` pixels with the
/// figure's camera, then take the figure's pixel `(x, y)` from canvas pixel
/// `(x + offset.0, y + offset.1)` (black outside the canvas), for an image of `size`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    pub canvas: (u32, u32),
    pub offset: (i64, i64),
    pub size: (u32, u32),
}

impl Figure {
    /// The frame of this figure, `scale` times its canvas, for a planet whose atmosphere has
    /// `radius`: the canvas's height makes the projected atmosphere disc as large as the
    /// figure's (the original's 75-degree field of view is fixed), and its centre lands on
    /// the figure's disc centre.
    pub fn framing(&self, radius: f32, scale: f32) -> Framing {
        let size = (
            ((self.canvas.2 as f32 * scale).round() as u32).max(16),
            ((self.canvas.3 as f32 * scale).round() as u32).max(16),
        );
        let Some(d) = self.disc else {
            return Framing {
                canvas: size,
                offset: (0, 0),
                size,
            };
        };
        let (cx, cy, r) = (d.cx * scale, d.cy * scale, d.r * scale);
        let alpha = (radius / self.camera.distance).clamp(-1.0, 1.0).asin();
        let focal = r / alpha.tan();
        let height = (2.0 * focal * (CAMERA_FOV_Y_DEG.to_radians() / 2.0).tan()).round();
        let width = 2.0 * cx.max(size.0 as f32 - cx).ceil();
        Framing {
            canvas: (width as u32, height as u32),
            offset: (
                (width / 2.0 - cx).round() as i64,
                (height / 2.0 - cy).round() as i64,
            ),
            size,
        }
    }
}

/// Cuts `framing.size` out of a canvas rendered for `framing`.
pub fn crop(canvas: &RgbaImage, framing: &Framing) -> RgbaImage {
    let (w, h) = framing.size;
    let mut out = RgbaImage::new(w, h, [0, 0, 0, 255]);
    for y in 0..h {
        for x in 0..w {
            let (sx, sy) = (x as i64 + framing.offset.0, y as i64 + framing.offset.1);
            if sx >= 0 && sy >= 0 && (sx as u32) < canvas.width && (sy as u32) < canvas.height {
                out.put(x, y, canvas.get(sx as u32, sy as u32));
            }
        }
    }
    out
}

/// The atmosphere's radius for a planet with `atmosphere_altitude`.
pub fn atmosphere_radius(atmosphere_altitude: f32) -> f32 {
    PLANET_RADIUS + atmosphere_altitude
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drawn_disc_is_fitted() {
        let mut img = RgbaImage::new(300, 200, [0, 0, 0, 255]);
        for y in 0..200u32 {
            for x in 0..300u32 {
                let (dx, dy) = (x as f32 - 170.0, y as f32 - 120.0);
                if dx * dx + dy * dy <= 90.0 * 90.0 {
                    img.put(x, y, [60, 60, 60, 255]);
                }
            }
        }
        let d = fit_disc(&img, 8).unwrap();
        assert!(
            (d.cx - 170.0).abs() < 1.0 && (d.cy - 120.0).abs() < 1.0,
            "{d:?}"
        );
        assert!((d.r - 90.0).abs() < 1.0, "{d:?}");
    }

    #[test]
    fn classes() {
        assert_eq!(classify([30, 40, 200, 255]), Class::Sea);
        assert_eq!(classify([20, 120, 20, 255]), Class::Land);
        assert_eq!(classify([190, 170, 100, 255]), Class::Land);
        assert_eq!(classify([230, 230, 230, 255]), Class::White);
        assert_eq!(classify([90, 90, 90, 255]), Class::Other);
        assert_eq!(classify([5, 5, 5, 255]), Class::Dark);
    }
}
