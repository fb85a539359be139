//! The paper's figures against their re-renders (`src/render/figures.rs`): the cameras
//! keep their measured land / sea agreement, and the search that found them.
//!
//! The search: `cargo test --release --test suite -- --ignored --nocapture figures::search`.

#![cfg(feature = "gpu")]

use little_planet::render::figures::{
    Disc, FIGURES, Figure, agreement, atmosphere_radius, fit_disc, projected_disc,
};
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::{Look, Renderer, RgbaImage, Shading, View};
use little_planet::scene::OrbitCamera;
use little_planet::{Params, Planet};

use crate::common::gpu;

/// The figure's canvas (the part of the file the original drew).
fn load(f: &Figure) -> RgbaImage {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/figures")
        .join(f.file);
    let img = RgbaImage::read_png(&path).unwrap();
    let (x, y, w, h) = f.canvas;
    img.zoom(x, y, w, h, 1)
}

/// A planet on the GPU, ready to be rendered from any camera.
struct Scene {
    renderer: Renderer,
    look: Look,
    radius: f32,
}

impl Scene {
    fn new(params: &Params) -> Scene {
        let planet = Planet::build(params, |_| {});
        let mut renderer = Renderer::new(gpu(), offscreen::FORMAT, 1);
        renderer.set_planet(gpu(), &planet);
        Scene {
            renderer,
            look: Look::new(params),
            radius: atmosphere_radius(params.atmosphere_altitude),
        }
    }

    fn render(&mut self, camera: OrbitCamera, side: u32) -> (RgbaImage, Disc) {
        let view = View {
            camera,
            shading: Shading::Cpu,
            ..View::default()
        };
        let img = render_image(gpu(), &mut self.renderer, side, side, &view, &self.look).unwrap();
        (img, projected_disc(&camera, self.radius, side, side))
    }
}

/// A frame's own "disc", for comparing frame to frame: centred, half its height.
fn frame_disc(w: u32, h: u32) -> Disc {
    Disc {
        cx: w as f32 / 2.0,
        cy: h as f32 / 2.0,
        r: h as f32 / 2.0,
    }
}

fn cam(yaw: f32, pitch: f32, distance: f32) -> OrbitCamera {
    OrbitCamera {
        yaw_deg: yaw,
        pitch_deg: pitch,
        distance,
        ..OrbitCamera::default()
    }
}

#[test]
#[ignore = "the search for the figures' cameras (minutes on lavapipe)"]
fn search() {
    let only: Option<u32> = std::env::var("FIGURE").ok().and_then(|v| v.parse().ok());
    for f in FIGURES
        .iter()
        .filter(|f| only.is_none_or(|n| n == f.number))
    {
        let fig = load(f);
        // The close-up (Figure 5) has no disc: it is compared frame to frame.
        let close_up = f.disc.is_none() && f.number == 5;
        let fd = if close_up {
            frame_disc(fig.width, fig.height)
        } else {
            fit_disc(&fig, 0).expect("the figure's disc")
        };
        let params = f.preset.params();
        let mut scene = Scene::new(&params);
        let step = ((fig.width * fig.height) as f32 / 40_000.0).sqrt().max(1.0) as u32;
        let score = |c: OrbitCamera, scene: &mut Scene| {
            let (img, rd) = scene.render(c, 256);
            let rd = if close_up { frame_disc(256, 256) } else { rd };
            agreement(&fig, fd, &img, rd, step)
        };
        let d0 = if close_up { 335.0 } else { 1000.0 };
        let mut best = (cam(0.0, 0.0, d0), score(cam(0.0, 0.0, d0), &mut scene));
        let mut grid = Vec::new();
        let ystep = if close_up { 5 } else { 15 };
        for yaw in (0..360).step_by(ystep) {
            for pitch in (-75..=75).step_by(ystep) {
                let c = cam(yaw as f32, pitch as f32, d0);
                let a = score(c, &mut scene);
                grid.push(a.score);
                if a.score > best.1.score && a.pixels > 500 {
                    best = (c, a);
                }
            }
        }
        for (span, dstep) in [(10.0f32, 5.0f32), (4.0, 2.0), (1.5, 1.0)] {
            let b = best.0;
            for dy in [-span, 0.0, span] {
                for dp in [-span, 0.0, span] {
                    for dd in [-dstep * 40.0, 0.0, dstep * 40.0] {
                        let pitch = (b.pitch_deg + dp).clamp(-89.0, 89.0);
                        let (dd, lo, hi) = if close_up {
                            (dd / 16.0, 315.0, 400.0)
                        } else {
                            (dd, 500.0, 1500.0)
                        };
                        let c = cam(b.yaw_deg + dy, pitch, (b.distance + dd).clamp(lo, hi));
                        let a = score(c, &mut scene);
                        if a.score > best.1.score && a.pixels > 500 {
                            best = (c, a);
                        }
                    }
                }
            }
        }
        grid.sort_by(f64::total_cmp);
        eprintln!(
            "figure {}: disc {fd:?}; best camera yaw {} pitch {} distance {}: {:?}; \
             the grid's views score median {:.3}, 90th percentile {:.3}",
            f.number,
            best.0.yaw_deg,
            best.0.pitch_deg,
            best.0.distance,
            best.1,
            grid[grid.len() / 2],
            grid[grid.len() * 9 / 10]
        );
    }
}

/// Each figure's camera still reaches the agreement the search measured (within 0.03, for
/// other drivers' rasterisation), and each figure's disc is where the table has it.
#[test]
fn the_figures_keep_their_agreement() {
    for f in FIGURES.iter().filter(|f| f.disc.is_some()) {
        let fig = load(f);
        let table = f.disc.unwrap();
        let fitted = fit_disc(&fig, 0).unwrap();
        assert!(
            (fitted.cx - table.cx).abs() < 2.0
                && (fitted.cy - table.cy).abs() < 2.0
                && (fitted.r - table.r).abs() < 2.0,
            "figure {}: disc {fitted:?}, table {table:?}",
            f.number
        );
        let mut scene = Scene::new(&f.preset.params());
        let (img, rd) = scene.render(f.camera, 256);
        let step = ((fig.width * fig.height) as f32 / 40_000.0).sqrt().max(1.0) as u32;
        let a = agreement(&fig, table, &img, rd, step);
        eprintln!("figure {}: {a:?} (table {})", f.number, f.agreement);
        assert!(
            a.score >= f.agreement - 0.03 && a.pixels > 300,
            "figure {}: agreement {a:?}, table {}",
            f.number,
            f.agreement
        );
    }
}

/// `planet render --figure N` puts the planet where the figure has it: the rendered
/// frame's own disc fit lands on the figure's.
#[test]
fn a_figure_frame_puts_the_disc_where_the_figure_has_it() {
    use little_planet::render::figures::crop;
    let f = &FIGURES[3];
    let params = f.preset.params();
    let framing = f.framing(atmosphere_radius(params.atmosphere_altitude), 0.5);
    let (w, h) = (f.canvas.2 as f32 * 0.5, f.canvas.3 as f32 * 0.5);
    assert_eq!(framing.size, (w.round() as u32, h.round() as u32));
    let mut scene = Scene::new(&params);
    let view = View {
        camera: f.camera,
        ..View::default()
    };
    let (cw, ch) = framing.canvas;
    let canvas = render_image(gpu(), &mut scene.renderer, cw, ch, &view, &scene.look).unwrap();
    let framed = crop(&canvas, &framing);
    // Our space is exactly black: every other pixel is the planet or its atmosphere.
    let got = fit_disc(&framed, 0).unwrap();
    let want = f.disc.unwrap();
    assert!(
        (got.cx - want.cx / 2.0).abs() < 3.0
            && (got.cy - want.cy / 2.0).abs() < 3.0
            && (got.r - want.r / 2.0).abs() < 3.0,
        "{got:?} against the figure's {want:?} / 2"
    );
}

/// The pictures README.md shows: each figure beside its re-render, a third of the size.
/// `cargo test --release --test suite -- --ignored figures::figure_images`
#[test]
#[ignore = "writes tests/images/figure-N.png"]
fn figure_images() {
    use little_planet::render::figures::crop;
    for f in &FIGURES {
        let fig = load(f);
        let params = f.preset.params();
        let framing = f.framing(atmosphere_radius(params.atmosphere_altitude), 1.0);
        let mut scene = Scene::new(&params);
        let view = View {
            camera: f.camera,
            shading: f.shading,
            ..View::default()
        };
        let (cw, ch) = framing.canvas;
        let canvas = render_image(gpu(), &mut scene.renderer, cw, ch, &view, &scene.look).unwrap();
        let ours = crop(&canvas, &framing);
        let k = 3;
        let (a, b) = (fig.shrink(k), ours.shrink(k));
        let mut out = RgbaImage::new(a.width + b.width + 4, a.height, [255, 255, 255, 255]);
        out.blit(&a, 0, 0);
        out.blit(&b, a.width + 4, 0);
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("tests/images/figure-{}.png", f.number));
        out.write_png(&path).unwrap();
    }
}

/// The share of dark pixels (nothing above 40 of 255) in the inner disc (0.75 of the
/// radius, where the ground is) of `disc` in `img`.
fn dark_share(img: &RgbaImage, disc: Disc) -> f64 {
    let (mut dark, mut n) = (0usize, 0usize);
    for y in 0..img.height {
        for x in 0..img.width {
            let (dx, dy) = (x as f32 - disc.cx, y as f32 - disc.cy);
            if dx * dx + dy * dy < (0.75 * disc.r).powi(2) {
                let c = img.get(x, y);
                dark += (c[0].max(c[1]).max(c[2]) < 40) as usize;
                n += 1;
            }
        }
    }
    dark as f64 / n.max(1) as f64
}

/// The search for the presets of Figures 2 and 3: for each candidate of the two parameters
/// the caption names, the best camera by the mean of the look agreement (land, sea, snow,
/// light) and the land / sea agreement, over at least 500 compared pixels, among the views
/// that show as much night side as the figure.
/// `FIGURE=2 cargo test --release --test suite -- --ignored --nocapture figures::presets`
#[test]
#[ignore = "the search for the presets of Figures 2 and 3 (minutes on lavapipe)"]
fn presets() {
    use little_planet::render::figures::look_agreement;
    let only: Option<u32> = std::env::var("FIGURE").ok().and_then(|v| v.parse().ok());
    type Set = fn(&mut Params, f32, f32);
    /// A figure, its two parameters with their candidates, and how to set them.
    type Search = (u32, &'static str, [f32; 5], &'static str, [f32; 5], Set);
    let searches: [Search; 2] = [
        (
            2,
            "pole_size",
            [0.25, 0.3, 0.35, 0.4, 0.45],
            "sea_level",
            [-40.0, -30.0, -20.0, -10.0, 0.0],
            |p, a, b| {
                p.pole_size = a;
                p.sea_level = b;
            },
        ),
        (
            3,
            "surface_intensity",
            [0.003, 0.004, 0.005, 0.007, 0.01],
            "altitude",
            [40.0, 60.0, 80.0, 100.0, 120.0],
            |p, a, b| {
                p.surface_intensity = a;
                p.altitude = b;
            },
        ),
    ];
    for (number, ka, va, kb, vb, set) in searches {
        if only.is_some_and(|n| n != number) {
            continue;
        }
        let f = &FIGURES[number as usize - 1];
        let fig = load(f);
        let fd = fit_disc(&fig, 0).unwrap();
        let step = ((fig.width * fig.height) as f32 / 40_000.0).sqrt().max(1.0) as u32;
        // The figure's night side: a candidate view must show as much of it (within 0.1).
        let fig_dark = dark_share(&fig, fd);
        let mut results = Vec::new();
        for &a in &va {
            for &b in &vb {
                let mut params = Params::default();
                set(&mut params, a, b);
                let mut scene = Scene::new(&params);
                // The mean of the look and the land / sea agreements, so that neither a
                // view of snow and cloud alone nor one of the night side wins.
                let score = |c: OrbitCamera, scene: &mut Scene| {
                    let (img, rd) = scene.render(c, 192);
                    let ls = agreement(&fig, fd, &img, rd, step);
                    if ls.pixels < 500 || (dark_share(&img, rd) - fig_dark).abs() > 0.1 {
                        return 0.0;
                    }
                    (look_agreement(&fig, fd, &img, rd, step, 0.75) + ls.score) / 2.0
                };
                let mut best = (f.camera, score(f.camera, &mut scene));
                for yaw in (0..360).step_by(30) {
                    for pitch in (-75..=75).step_by(15) {
                        let c = cam(yaw as f32, pitch as f32, f.camera.distance);
                        let s = score(c, &mut scene);
                        if s > best.1 {
                            best = (c, s);
                        }
                    }
                }
                for span in [10.0f32, 5.0, 2.0] {
                    let b0 = best.0;
                    for dy in [-span, 0.0, span] {
                        for dp in [-span, 0.0, span] {
                            for dd in [-4.0 * span, 0.0, 4.0 * span] {
                                let c = cam(
                                    b0.yaw_deg + dy,
                                    (b0.pitch_deg + dp).clamp(-89.0, 89.0),
                                    (b0.distance + dd).clamp(500.0, 1500.0),
                                );
                                let s = score(c, &mut scene);
                                if s > best.1 {
                                    best = (c, s);
                                }
                            }
                        }
                    }
                }
                let (img, rd) = scene.render(best.0, 256);
                let ls = agreement(&fig, fd, &img, rd, step);
                eprintln!(
                    "figure {number}: {ka} {a} {kb} {b}: score {:.3} at yaw {} pitch {} \
                     distance {}; land/sea {:.3} over {} pixels",
                    best.1, best.0.yaw_deg, best.0.pitch_deg, best.0.distance, ls.score, ls.pixels
                );
                results.push((best.1, a, b, best.0, ls));
            }
        }
        results.sort_by(|x, y| y.0.total_cmp(&x.0));
        let mut looks: Vec<f64> = results.iter().map(|r| r.0).collect();
        looks.sort_by(f64::total_cmp);
        let (s, a, b, c, ls) = results[0];
        eprintln!(
            "figure {number}: best {ka} {a} {kb} {b}, camera yaw {} pitch {} distance {}: \
             score {s:.3} (median candidate {:.3}), land/sea {ls:?}",
            c.yaw_deg,
            c.pitch_deg,
            c.distance,
            looks[looks.len() / 2]
        );
    }
}
