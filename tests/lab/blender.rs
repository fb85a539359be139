//! README.md's Blender pictures and the Eevee measure.

use crate::{planet, tmp};

use crate::measure::{difference, ours, plain_import_render};
use crate::tools::run_blender;
use little_planet::Params;
use little_planet::render::{Gpu, RgbaImage};
use std::path::Path;
use std::process::Command;

/// README.md's picture: `planet render`, the `.blend` in Cycles, and a plain glTF import
/// in Cycles (Blender's defaults: Filmic, its grey world), side by side.
pub fn images(gpu: &Gpu, blender: &Path) {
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
        blender,
        Some(&dir.join("planet.blend")),
        &format!(
            "import bpy; s = bpy.context.scene; s.render.filepath = {scene_png:?}; \
             bpy.ops.render.render(write_still=True)"
        ),
    );
    run_blender(
        blender,
        None,
        &plain_import_render(&dir.join("planet.glb"), &import_png, side, 64),
    );
    let pics = [
        ours(gpu, &Params::default(), side),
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
pub fn eevee(gpu: &Gpu, xvfb_run: &Path, blender: &Path) {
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
    let out = Command::new(xvfb_run)
        .args([
            "-a",
            blender.to_str().unwrap(),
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
        &ours(gpu, &params, 192),
        &params,
    );
    eprintln!("Eevee against planet render: disc {all:.4}, inner {inner:.4}, ring {ring:.4}");
}

/// README.md's texture picture and numbers: the ground alone in Cycles, a 64-segment
/// export, the same with `--texture 4096`, and a 1024-segment export without textures;
/// the mean |diff| of the first two against the third over the ground's disc (the
/// measure of the module doc, 4 x 4 blocks).
pub fn texture_images(blender: &Path) {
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
            blender,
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

/// README.md's picture of the add-on: Blender's window under xvfb-run with the planet
/// added (128 segments), the viewport rendered in Cycles from the planet's camera, and the
/// panel of parameters (`tests/tools/addon_panel.py`, run twice in fresh user folders).
pub fn addon_image(xvfb_run: &Path, blender: &Path, zip: &Path) {
    let home = tmp("addon-image");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/addon_panel.py");
    let png = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/images/blender-addon.png");
    let env = |cmd: &mut Command| {
        cmd.env("BLENDER_USER_CONFIG", home.join("config"))
            .env("BLENDER_USER_SCRIPTS", home.join("scripts"));
    };
    let mut setup = Command::new(blender);
    env(&mut setup);
    let ok = setup
        .args(["-b", "--python-exit-code", "1", "--python"])
        .arg(&script)
        .arg("--")
        .arg(zip)
        .status()
        .unwrap();
    assert!(ok.success(), "installing the add-on failed");
    let mut shot = Command::new(xvfb_run);
    env(&mut shot);
    let ok = shot
        .args(["-a", "-s", "-screen 0 1600x1000x24"])
        .arg(blender)
        .arg("--python")
        .arg(&script)
        .arg("--")
        .arg(zip)
        .arg(&png)
        .status()
        .unwrap();
    assert!(ok.success() && png.is_file(), "the screenshot failed");
    eprintln!("wrote {}", png.display());
}
