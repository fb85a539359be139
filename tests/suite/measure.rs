//! What the tests and the lab (`tests/lab`, `cargo run --release --example lab`) share:
//! the paper's figures as images, a planet on the GPU to render from any camera, the
//! measure that compares Blender's renders with `planet render`, and running Blender.
//!
//! The Blender measure: both pictures downsampled by 4 x 4 blocks (which absorbs Cycles'
//! sampling noise), then the mean absolute difference per channel, in display values 0 to
//! 1, over the blocks inside the atmosphere's projected disc; reported for the inner disc
//! (ground, water and clouds: within 0.75 of the radius) and the atmosphere's ring apart.

#![allow(dead_code)]
#![cfg(feature = "gpu")]

use little_planet::Params;
use little_planet::Planet;
use little_planet::render::figures::{Disc, Figure, atmosphere_radius, projected_disc};
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::{Gpu, Look, Renderer, RgbaImage, Shading, View};
use little_planet::scene::OrbitCamera;
use std::path::Path;

/// The figure's canvas (the part of the file the original drew).
pub fn load(f: &Figure) -> RgbaImage {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/figures")
        .join(f.file);
    let img = RgbaImage::read_png(&path).unwrap();
    let (x, y, w, h) = f.canvas;
    img.zoom(x, y, w, h, 1)
}

/// A planet on the GPU, ready to be rendered from any camera.
pub struct Scene {
    pub gpu: &'static Gpu,
    pub renderer: Renderer,
    pub look: Look,
    pub radius: f32,
}

impl Scene {
    pub fn new(gpu: &'static Gpu, params: &Params) -> Scene {
        let planet = Planet::build(params, |_| {});
        let mut renderer = Renderer::new(gpu, offscreen::FORMAT, 1);
        renderer.set_planet(gpu, &planet);
        Scene {
            gpu,
            renderer,
            look: Look::new(params),
            radius: atmosphere_radius(params.atmosphere_altitude),
        }
    }

    pub fn render(&mut self, camera: OrbitCamera, side: u32) -> (RgbaImage, Disc) {
        let view = View {
            camera,
            shading: Shading::Cpu,
            ..View::default()
        };
        let img =
            render_image(self.gpu, &mut self.renderer, side, side, &view, &self.look).unwrap();
        (img, projected_disc(&camera, self.radius, side, side))
    }
}

/// A frame's own "disc", for comparing frame to frame: centred, half its height.
pub fn frame_disc(w: u32, h: u32) -> Disc {
    Disc {
        cx: w as f32 / 2.0,
        cy: h as f32 / 2.0,
        r: h as f32 / 2.0,
    }
}

pub fn cam(yaw: f32, pitch: f32, distance: f32) -> OrbitCamera {
    OrbitCamera {
        yaw_deg: yaw,
        pitch_deg: pitch,
        distance,
        ..OrbitCamera::default()
    }
}

/// The share of dark pixels (nothing above 40 of 255) in the inner disc (0.75 of the
/// radius, where the ground is) of `disc` in `img`.
pub fn dark_share(img: &RgbaImage, disc: Disc) -> f64 {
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

/// `planet render`'s picture of the default planet, `side` square.
pub fn ours(gpu: &Gpu, params: &Params, side: u32) -> RgbaImage {
    let planet = little_planet::Planet::build(params, |_| {});
    let mut renderer = Renderer::new(
        gpu,
        offscreen::FORMAT,
        gpu.msaa_samples(offscreen::FORMAT, 4),
    );
    renderer.set_planet(gpu, &planet);
    render_image(
        gpu,
        &mut renderer,
        side,
        side,
        &View::default(),
        &Look::new(params),
    )
    .unwrap()
}

/// The Blender measure of the module doc: (whole disc, inner disc, ring).
pub fn difference(a: &RgbaImage, b: &RgbaImage, params: &Params) -> (f64, f64, f64) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let disc = projected_disc(
        &View::default().camera,
        atmosphere_radius(params.atmosphere_altitude),
        a.width,
        a.height,
    );
    let k = 4;
    let mean = |img: &RgbaImage, bx: u32, by: u32, c: usize| {
        let mut s = 0.0;
        for y in by..by + k {
            for x in bx..bx + k {
                s += img.get(x, y)[c] as f64;
            }
        }
        s / (k * k) as f64 / 255.0
    };
    let (mut all, mut inner, mut ring) = ((0.0, 0), (0.0, 0), (0.0, 0));
    for by in (0..a.height - k + 1).step_by(k as usize) {
        for bx in (0..a.width - k + 1).step_by(k as usize) {
            let (dx, dy) = (
                bx as f32 + k as f32 / 2.0 - disc.cx,
                by as f32 + k as f32 / 2.0 - disc.cy,
            );
            let d = (dx * dx + dy * dy).sqrt();
            if d > disc.r {
                continue;
            }
            let diff: f64 = (0..3)
                .map(|c| (mean(a, bx, by, c) - mean(b, bx, by, c)).abs())
                .sum::<f64>()
                / 3.0;
            let part = if d < 0.75 * disc.r {
                &mut inner
            } else {
                &mut ring
            };
            for acc in [&mut all, part] {
                acc.0 += diff;
                acc.1 += 1;
            }
        }
    }
    let m = |acc: (f64, usize)| acc.0 / acc.1.max(1) as f64;
    (m(all), m(inner), m(ring))
}

/// The Python of File > Import > glTF 2.0 of `glb` into an empty scene with Blender's
/// defaults, then F12 in Cycles (`side` square, `samples`, no denoiser: Debian's Blender has
/// none) into `png`; it checks that the import made a sun of strength pi. Blender 3.4 with
/// numpy 1.24 or later needs Shading "Smooth" (README.md tells users so).
pub fn plain_import_render(glb: &Path, png: &Path, side: u32, samples: u32) -> String {
    format!(
        "import bpy, numpy; s = bpy.context.scene; \
         [bpy.data.objects.remove(o) for o in list(bpy.data.objects)]; \
         kw = dict(import_shading='SMOOTH') if bpy.app.version < (3, 5) and \
              'bool' not in numpy.__dict__ else dict(); \
         bpy.ops.import_scene.gltf(filepath={glb:?}, **kw); \
         sun = [o for o in s.objects if o.type == 'LIGHT'][0]; \
         assert sun.data.type == 'SUN' and abs(sun.data.energy - 3.14159) < 1e-3, sun.data.energy; \
         s.camera = [o for o in s.objects if o.type == 'CAMERA'][0]; \
         s.render.engine = 'CYCLES'; s.cycles.samples = {samples}; \
         s.cycles.use_denoising = False; \
         s.render.resolution_x = s.render.resolution_y = {side}; \
         s.render.filepath = {png:?}; bpy.ops.render.render(write_still=True)"
    )
}
