//! Blender, the first place users take the planet: a plain glTF import renders a lit planet,
//! and `planet export --format blend` renders in Cycles as `planet render` does.
//!
//! These run Blender (3.4 or later), under the tools' policy (`tools.rs`): `tests/run.sh`
//! installs Debian's and requires it. The measure is `measure::difference`; the pictures
//! README.md shows are the lab's (`cargo run --release --example lab -- blender-images`).

#![cfg(feature = "gpu")]

use crate::common;

use crate::measure::{difference, ours, plain_import_render};
use little_planet::Params;
use little_planet::render::RgbaImage;
use std::path::PathBuf;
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

/// `planet export --format blend` renders in Cycles as `planet render` does, within the
/// threshold README.md states.
#[test]
fn the_blend_renders_as_planet_render_does() {
    let Some(blender) = blender() else { return };
    let Some(gpu) = common::gpu() else { return };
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
    let (all, inner, ring) = difference(&cycles, &ours(gpu, &params, 192), &params);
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
