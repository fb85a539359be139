//! Blender, the first place users take the planet: a plain glTF import renders a lit planet,
//! and `planet export --format blend` renders in Cycles as `planet render` does.
//!
//! These run Blender (3.4 or later). Without one they say so and pass, unless
//! `LITTLE_PLANET_REQUIRE_BLENDER=1` (set by `tests/run.sh`, which installs Debian's).
//! The measure: both pictures downsampled by 4 x 4 blocks (which absorbs Cycles' sampling
//! noise), then the mean absolute difference per channel, in display values 0 to 1, over
//! the blocks inside the atmosphere's projected disc; reported for the inner disc (ground,
//! water and clouds: within 0.75 of the radius) and the atmosphere's ring apart.

#![cfg(feature = "gpu")]

use crate::common;

use little_planet::Params;
use little_planet::render::figures::{atmosphere_radius, projected_disc};
use little_planet::render::offscreen::{self, render_image};
use little_planet::render::{Gpu, Look, Renderer, RgbaImage, View};
use std::path::{Path, PathBuf};
use std::process::Command;

use common::blender;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lp-blender-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn planet(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_planet"))
        .args(args)
        .output()
        .unwrap()
}

use common::run_blender;

/// `planet render`'s picture of the default planet, `side` square.
fn ours(params: &Params, side: u32) -> RgbaImage {
    let gpu = Gpu::headless().expect("a GPU adapter (lavapipe: tests/run.sh installs it)");
    let planet = little_planet::Planet::build(params, |_| {});
    let mut renderer = Renderer::new(
        &gpu,
        offscreen::FORMAT,
        gpu.msaa_samples(offscreen::FORMAT, 4),
    );
    renderer.set_planet(&gpu, &planet);
    render_image(
        &gpu,
        &mut renderer,
        side,
        side,
        &View::default(),
        &Look::new(params),
    )
    .unwrap()
}

/// The measure of the module doc: (whole disc, inner disc, ring).
fn difference(a: &RgbaImage, b: &RgbaImage, params: &Params) -> (f64, f64, f64) {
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
fn plain_import_render(glb: &Path, png: &Path, side: u32, samples: u32) -> String {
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

/// `planet export --format blend` renders in Cycles as `planet render` does, within the
/// threshold README.md states.
#[test]
fn the_blend_renders_as_planet_render_does() {
    let Some(blender) = blender() else { return };
    let dir = tmp("scene");
    let out = planet(&[
        "export",
        "--format",
        "blend",
        "--out",
        dir.to_str().unwrap(),
        "--size",
        "192x192",
        "--samples",
        "16",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let blend = dir.join("planet.blend");
    let png = dir.join("cycles.png");
    let text = run_blender(
        &blender,
        Some(&blend),
        &format!(
            "import bpy; s = bpy.context.scene; \
             assert s.camera and s.camera.name == 'camera', s.camera; \
             assert s.view_settings.view_transform == 'Raw'; \
             assert abs(bpy.data.objects['light'].data.energy - 3.14159) < 1e-3; \
             assert s['little_planet']['sea_level'] == 0.0; \
             s.render.filepath = {png:?}; s.render.image_settings.file_format = 'PNG'; \
             bpy.ops.render.render(write_still=True)"
        ),
    );
    assert!(png.is_file(), "no render:\n{text}");
    let cycles = RgbaImage::read_png(&png).unwrap();
    let params = Params::default();
    let (all, inner, ring) = difference(&cycles, &ours(&params, 192), &params);
    eprintln!(
        "Cycles against planet render, mean |diff| per channel: disc {all:.4}, \
         inner {inner:.4}, atmosphere ring {ring:.4}"
    );
    assert!(
        all < 0.04 && inner < 0.05 && ring < 0.04,
        "disc {all}, inner {inner}, ring {ring}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A plain File > Import > glTF 2.0 of `planet.glb`, then F12 in Cycles: a sun of strength
/// pi and a lit planet, not a black frame. (Blender 3.4's importer needs Shading "Smooth"
/// or "Flat" with numpy 1.24 or later: README.md tells users so, and this does the same.)
#[test]
fn a_plain_gltf_import_renders_a_lit_planet() {
    let Some(blender) = blender() else { return };
    let dir = tmp("import");
    let out = planet(&["export", "--out", dir.to_str().unwrap(), "--quiet"]);
    assert!(out.status.success());
    let png = dir.join("import.png");
    run_blender(
        &blender,
        None,
        &plain_import_render(&dir.join("planet.glb"), &png, 96, 4),
    );
    let img = RgbaImage::read_png(&png).unwrap();
    let (mut lit, mut n) = (0usize, 0usize);
    for y in 24..72 {
        for x in 24..72 {
            let c = img.get(x, y);
            lit += (c[0].max(c[1]).max(c[2]) > 60) as usize;
            n += 1;
        }
    }
    assert!(
        lit * 3 > n,
        "{lit} of {n} pixels of the planet's centre are lit (Debian's Blender has no OpenImageDenoise: denoising is off)"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// No Blender: one message naming what to install, a non-zero exit, nothing written.
#[test]
fn no_blender_is_one_clear_message_and_nothing_written() {
    let dir = tmp("none");
    let out = planet(&[
        "export",
        "--format",
        "blend",
        "--out",
        dir.join("out").to_str().unwrap(),
        "--blender",
        "/nonexistent/blender",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no Blender at /nonexistent/blender")
            && err.contains("apt-get install blender"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        !dir.join("out").exists(),
        "nothing is written, not even the folder"
    );
    // A Blender that fails: its last lines, a non-zero exit, nothing written.
    let fake = dir.join("blender");
    std::fs::write(
        &fake,
        "#!/bin/sh\necho 'Error: this Blender is broken' >&2\nexit 3\n",
    )
    .unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
        let out = planet(&[
            "export",
            "--format",
            "blend",
            "--out",
            dir.join("out").to_str().unwrap(),
            "--blender",
            fake.to_str().unwrap(),
        ]);
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("this Blender is broken"), "{err}");
        assert!(
            std::fs::read_dir(dir.join("out")).map_or(true, |d| d.count() == 0),
            "nothing is written"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// README.md's picture: `planet render`, the `.blend` in Cycles, and a plain glTF import
/// in Cycles (Blender's defaults: Filmic, its grey world), side by side.
/// `cargo test --release --test suite -- --ignored blender::blender_images`
#[test]
#[ignore = "writes tests/images/blender.png"]
fn blender_images() {
    let Some(blender) = blender() else { return };
    let side = 384;
    let dir = tmp("images");
    let d = dir.to_str().unwrap();
    let size = format!("{side}x{side}");
    assert!(
        planet(&[
            "export", "--format", "blend", "--out", d, "--size", &size, "--quiet"
        ])
        .status
        .success()
    );
    assert!(planet(&["export", "--out", d, "--quiet"]).status.success());
    let (scene_png, import_png) = (dir.join("scene.png"), dir.join("import.png"));
    run_blender(
        &blender,
        Some(&dir.join("planet.blend")),
        &format!(
            "import bpy; s = bpy.context.scene; s.render.filepath = {scene_png:?}; \
             bpy.ops.render.render(write_still=True)"
        ),
    );
    run_blender(
        &blender,
        None,
        &plain_import_render(&dir.join("planet.glb"), &import_png, side, 64),
    );
    let pics = [
        ours(&Params::default(), side),
        RgbaImage::read_png(&scene_png).unwrap(),
        RgbaImage::read_png(&import_png).unwrap(),
    ];
    let mut out = RgbaImage::new(3 * side + 8, side, [255, 255, 255, 255]);
    for (i, p) in pics.iter().enumerate() {
        out.blit(p, i as u32 * (side + 4), 0);
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images/blender.png");
    out.write_png(&path).unwrap();
    let (all, inner, ring) = difference(&pics[1], &pics[0], &Params::default());
    eprintln!("at {side} px, 64 samples: disc {all:.4}, inner {inner:.4}, ring {ring:.4}");
}

/// The `.blend` in Eevee (an OpenGL renderer: under `xvfb-run`, on Mesa's llvmpipe here),
/// measured as the Cycles test is. Printed, not kept: Eevee needs a display.
/// `cargo test --release --test suite -- --ignored --nocapture blender::eevee`
#[test]
#[ignore = "needs xvfb-run and an OpenGL 3.3 driver"]
fn eevee() {
    let Some(_) = blender() else { return };
    let dir = tmp("eevee");
    let d = dir.to_str().unwrap();
    assert!(
        planet(&[
            "export", "--format", "blend", "--out", d, "--size", "192x192", "--quiet"
        ])
        .status
        .success()
    );
    let png = dir.join("eevee.png");
    let out = Command::new("xvfb-run")
        .args([
            "-a",
            "blender",
            "--background",
            "--factory-startup",
            "--python-exit-code",
            "1",
        ])
        .arg(dir.join("planet.blend"))
        .args([
            "--python-expr",
            &format!(
                "import bpy; s = bpy.context.scene; s.render.engine = 'BLENDER_EEVEE'; \
                 s.eevee.taa_render_samples = 16; s.render.filepath = {png:?}; \
                 bpy.ops.render.render(write_still=True)"
            ),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let params = Params::default();
    let (all, inner, ring) = difference(
        &RgbaImage::read_png(&png).unwrap(),
        &ours(&params, 192),
        &params,
    );
    eprintln!("Eevee against planet render: disc {all:.4}, inner {inner:.4}, ring {ring:.4}");
}

/// README.md's texture picture and numbers: the ground alone in Cycles, a 64-segment
/// export, the same with `--texture 4096`, and a 1024-segment export without textures;
/// the mean |diff| of the first two against the third over the ground's disc (the
/// measure of the module doc, 4 x 4 blocks).
/// `cargo test --release --test suite -- --ignored --nocapture blender::texture_images`
#[test]
#[ignore = "writes tests/images/blender-textures.png (a few minutes)"]
fn texture_images() {
    let Some(blender) = blender() else { return };
    let side = 384u32;
    let size = format!("{side}x{side}");
    let cases: [(&str, &[&str]); 3] = [
        ("64", &["--segments", "64"]),
        ("64-texture", &["--segments", "64", "--texture", "4096"]),
        ("1024", &["--segments", "1024"]),
    ];
    let mut pics = Vec::new();
    for (name, args) in cases {
        let dir = tmp(&format!("tex-{name}"));
        let d = dir.to_str().unwrap();
        let mut all = vec![
            "export", "--format", "blend", "--out", d, "--size", &size, "--quiet",
        ];
        all.extend_from_slice(args);
        let out = planet(&all);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let png = dir.join("ground.png");
        run_blender(
            &blender,
            Some(&dir.join("planet.blend")),
            &format!(
                "import bpy; s = bpy.context.scene; \
                 [setattr(o, 'hide_render', o.name not in ('ground', 'light', 'camera')) \
                  for o in s.objects]; \
                 s.render.filepath = {png:?}; bpy.ops.render.render(write_still=True)"
            ),
        );
        pics.push(RgbaImage::read_png(&png).unwrap());
        std::fs::remove_dir_all(&dir).unwrap();
    }
    let mut out = RgbaImage::new(3 * side + 8, side, [255, 255, 255, 255]);
    for (i, p) in pics.iter().enumerate() {
        out.blit(p, i as u32 * (side + 4), 0);
    }
    out.write_png(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images/blender-textures.png"))
        .unwrap();
    // The ground's disc: radius 300 + the highest mountains, inside the atmosphere's.
    let params = Params {
        atmosphere_altitude: 40.0,
        ..Params::default()
    };
    for (i, name) in ["64 segments", "64 segments + --texture 4096"]
        .iter()
        .enumerate()
    {
        let (all, _, _) = difference(&pics[i], &pics[2], &params);
        eprintln!("{name} against 1024 segments, the ground alone: mean |diff| {all:.4}");
    }
}
