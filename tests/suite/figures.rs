//! The paper's figures against their re-renders (`src/render/figures.rs`): the cameras
//! keep the land / sea agreement the lab's search measured
//! (`cargo run --release --example lab -- figure-cameras`, PERFORMANCE.md).

#![cfg(feature = "gpu")]

use little_planet::render::View;
use little_planet::render::figures::{FIGURES, agreement, atmosphere_radius, fit_disc};
use little_planet::render::offscreen::render_image;

use crate::common::gpu;
use crate::measure::{Scene, load};

/// Each figure's camera still reaches the agreement the search measured (within 0.03, for
/// other drivers' rasterisation), and each figure's disc is where the table has it.
#[test]
fn the_figures_keep_their_agreement() {
    let Some(gpu) = gpu() else { return };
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
        let mut scene = Scene::new(gpu, &f.preset.params());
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
    let Some(gpu) = gpu() else { return };
    let mut scene = Scene::new(gpu, &params);
    let view = View {
        camera: f.camera,
        ..View::default()
    };
    let (cw, ch) = framing.canvas;
    let canvas = render_image(gpu, &mut scene.renderer, cw, ch, &view, &scene.look).unwrap();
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
