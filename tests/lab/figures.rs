//! The figures' searches: the cameras `src/render/figures.rs` keeps as found constants,
//! the presets of Figures 2 and 3, and README.md's figure pictures.

use crate::measure::{Scene, cam, dark_share, frame_disc, load};
use little_planet::Params;
use little_planet::render::figures::{
    Class, Disc, FIGURES, agreement, atmosphere_radius, classify, crop, fit_disc,
};
use little_planet::render::offscreen::render_image;
use little_planet::render::{Gpu, RgbaImage, View};
use little_planet::scene::OrbitCamera;

/// The search for the figures' cameras: for each figure, the orbit camera whose render
/// agrees best with the figure's land and sea (a grid of yaw and pitch, then three finer
/// rounds around the best), printed with the grid's median and 90th percentile.
pub fn cameras(gpu: &'static Gpu, only: Option<u32>) {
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
        let mut scene = Scene::new(gpu, &params);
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

/// The pictures README.md shows: each figure beside its re-render, a third of the size.
pub fn images(gpu: &'static Gpu) {
    for f in &FIGURES {
        let fig = load(f);
        let params = f.preset.params();
        let framing = f.framing(atmosphere_radius(params.atmosphere_altitude), 1.0);
        let mut scene = Scene::new(gpu, &params);
        let view = View {
            camera: f.camera,
            shading: f.shading,
            ..View::default()
        };
        let (cw, ch) = framing.canvas;
        let canvas = render_image(gpu, &mut scene.renderer, cw, ch, &view, &scene.look).unwrap();
        let ours = crop(&canvas, &framing);
        let k = 3;
        let (a, b) = (fig.shrink(k), ours.shrink(k));
        let mut out = RgbaImage::new(a.width + b.width + 4, a.height, [255, 255, 255, 255]);
        out.blit(&a, 0, 0);
        out.blit(&b, a.width + 4, 0);
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("tests/images/figure-{}.png", f.number));
        out.write_png(&path).unwrap();
        eprintln!("wrote {}", path.display());
    }
}

/// The search for the presets of Figures 2 and 3: for each candidate of the two parameters
/// the caption names, the best camera by the mean of the look agreement (land, sea, snow,
/// light) and the land / sea agreement, over at least 500 compared pixels, among the views
/// that show as much night side as the figure.
pub fn presets(gpu: &'static Gpu, only: Option<u32>) {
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
                let mut scene = Scene::new(gpu, &params);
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
        results.sort_by(|x: &(f64, f32, f32, OrbitCamera, _), y| y.0.total_cmp(&x.0));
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

/// The look agreement of `render` with `figure`: over the inner disc (within `inner` of the
/// disc radius, where the ground is), the share of pixels on which both show the same of
/// land, sea, white and dark, counting the pixels that both classify. Unlike
/// `agreement` it sees the light (a view of the night side scores low against a lit
/// figure) and the snow, so it is the measure for parameters such as the pole size; the
/// clouds, which move with time, add the same noise to every candidate.
pub fn look_agreement(
    figure: &RgbaImage,
    fd: Disc,
    render: &RgbaImage,
    rd: Disc,
    step: u32,
    inner: f32,
) -> f64 {
    let k = rd.r / fd.r;
    let (mut same, mut n) = (0usize, 0usize);
    let counted = |c: Class| !matches!(c, Class::Other);
    for y in (0..figure.height).step_by(step.max(1) as usize) {
        for x in (0..figure.width).step_by(step.max(1) as usize) {
            let (dx, dy) = (x as f32 - fd.cx, y as f32 - fd.cy);
            if dx * dx + dy * dy > (inner * fd.r).powi(2) {
                continue;
            }
            let a = classify(figure.get(x, y));
            let (rx, ry) = (rd.cx + dx * k, rd.cy + dy * k);
            if !counted(a)
                || rx < 0.0
                || ry < 0.0
                || rx >= render.width as f32
                || ry >= render.height as f32
            {
                continue;
            }
            let b = classify(render.get(rx as u32, ry as u32));
            if counted(b) {
                n += 1;
                same += (a == b) as usize;
            }
        }
    }
    if n > 0 { same as f64 / n as f64 } else { 0.0 }
}
