//! The Blender add-on (src/blender) in a fresh Blender, as a user drives it: installed from
//! its zip, the planet added, frames stepped and compared with the library's `--animate`
//! frames bit for bit, a keyframed sea level that moves the sea, save and reopen, and a
//! headless `blender -b file.blend -a`. The zip is `src/python/build.sh`'s (`tests/run.sh`
//! builds it); Blender and the zip fall under the tools' policy.

use crate::common::{Tool, blender, need};
use little_planet::Params;
use little_planet::animation::{Animation, Frames};
use std::path::Path;
use std::process::Command;

fn f32s(path: &Path) -> Vec<f32> {
    std::fs::read(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

/// `program` (Blender, or `xvfb-run` around it) with Blender's user folders in `home`,
/// empty at first: a fresh install.
fn with_user_folders(program: &Path, home: &Path) -> Command {
    let mut cmd = Command::new(program);
    cmd.env("BLENDER_USER_CONFIG", home.join("config"))
        .env("BLENDER_USER_SCRIPTS", home.join("scripts"));
    cmd
}

/// Blender in the background with its own user folders (`home`).
fn fresh_blender(blender: &Path, home: &Path) -> Command {
    let mut cmd = with_user_folders(blender, home);
    cmd.args(["--background", "--python-exit-code", "1"]);
    cmd
}

/// The line a script printed after `RESULT `.
/// `cmd` runs tests/tools/`script` on the add-on's `zip`, in the test's folder `dir`.
fn addon_script<'c>(cmd: &'c mut Command, script: &str, zip: &Path, dir: &Path) -> &'c mut Command {
    cmd.arg("--python")
        .arg(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/tools")
                .join(script),
        )
        .arg("--")
        .arg(zip)
        .arg(dir)
}

fn result_of(text: &str) -> &str {
    text.lines()
        .find_map(|l| l.strip_prefix("RESULT "))
        .unwrap_or_else(|| panic!("no result:\n{text}"))
}

fn run(mut cmd: Command) -> String {
    let out = cmd.output().unwrap();
    let text = String::from_utf8_lossy(&[out.stdout, out.stderr].concat()).into_owned();
    assert!(out.status.success(), "Blender failed:\n{text}");
    text
}

#[test]
fn the_addon_builds_animates_saves_reopens_and_renders_the_planet() {
    let Some(blender) = blender() else { return };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon");
    let mut cmd = fresh_blender(&blender, &dir);
    addon_script(&mut cmd, "addon_check.py", &zip, &dir);
    let text = run(cmd);
    let line = result_of(&text);
    let r: serde_json::Value = serde_json::from_str(line).unwrap();

    // Frame f is frame f - 1 of `planet export --animate` (24 fps), bit for bit.
    let params = Params {
        segments: 48,
        ..Params::default()
    };
    let frames = Frames::new(&params, Animation::new(1.0, 24, false).unwrap(), |_| {});
    for f in [1usize, 2, 4] {
        let [(_, water), (_, clouds)]: [(little_planet::Shell, little_planet::Mesh); 2] =
            frames.frame(f - 1).try_into().unwrap();
        assert_eq!(
            f32s(&dir.join(format!("water_{f}.bin"))),
            water.positions.concat(),
            "the water of frame {f}"
        );
        assert_eq!(
            f32s(&dir.join(format!("clouds_{f}.bin"))),
            clouds.positions.concat(),
            "the clouds of frame {f}"
        );
        // And Blender shades them with their exact normals, bit for bit.
        for (name, mesh) in [("water", &water), ("clouds", &clouds)] {
            assert_eq!(
                f32s(&dir.join(format!("{name}_{f}_normals.bin"))),
                mesh.normals.concat(),
                "the normals of the {name} of frame {f}"
            );
        }
    }
    // Blender 4.5 takes them as custom normals; before it the materials read them as an
    // attribute (custom normals would cost Blender 3.4 most of each frame).
    let free = r["free_normals"].as_bool().unwrap();
    for name in ["water", "clouds"] {
        assert_eq!(r["custom_normals"][name], free, "{name}: {r}");
        assert_eq!(r["attribute_shading"][name], !free, "{name}: {r}");
        assert_eq!(r["topology_valid"][name], true, "{name}'s edges: {r}");
    }
    // Blender 3.4 takes the clouds' edges in place, as its MEdge structs (4.x as attributes).
    let version = (r["version"][0].as_u64(), r["version"][1].as_u64());
    if version < (Some(3), Some(6)) {
        assert_eq!(r["legacy_edges"], true, "{r}");
    }
    // The keyframed sea level moved the sea by about 30 between frames 1 and 10.
    let (r1, r10) = (r["r1"].as_f64().unwrap(), r["r10"].as_f64().unwrap());
    assert!(
        (r10 - r1 - 30.0).abs() < 3.0,
        "sea radius {r1} at 1, {r10} at 10"
    );
    assert_eq!(r["ground_vertices"], 49 * 49 - 2);
    assert_eq!(
        r["colour_moved"], true,
        "a keyframed cloud colour reaches the material"
    );
    assert_eq!(r["held"], 3, "the property's limit holds segments: {r}");
    assert_eq!(r["bounds_refused"], serde_json::json!([]), "{r}");
    assert!(r["bounds_built"].as_u64() >= Some(30), "{r}");
    assert_eq!(
        r["switched_off"],
        serde_json::json!([true, false, 0]),
        "water=off: {r}"
    );
    assert_eq!(
        r["switched_on"],
        serde_json::json!([false, false, true]),
        "water=on: {r}"
    );
    assert_eq!(
        r["rings_off"],
        serde_json::json!([true, 0]),
        "rings=off: {r}"
    );
    assert_eq!(
        r["rings_on"],
        serde_json::json!([false, 512 * 9, [1024, 1], true, ["rings"]]),
        "rings=on: {r}"
    );
    let at = |azimuth: f32| {
        let p = little_planet::Params {
            sun_azimuth: azimuth,
            ..little_planet::Params::default()
        };
        little_planet::scene::light_position(&p).map(|v| (v as f64 * 10.0).round() / 10.0)
    };
    assert_eq!(
        r["night_on"],
        serde_json::json!([[2048, 1024], true, ["ground_emissive"], at(150.0), true]),
        "night_lights=2, sun_azimuth=150: {r}"
    );
    assert_eq!(
        r["night_off"],
        serde_json::json!([[], at(0.0)]),
        "night_lights=0: {r}"
    );
    // "Bake maps": every layer of `planet maps` a packed image, the heights decoding to
    // lp.maps' samples, the ground's material reading the colour and normal maps until the
    // ground changes; an odd width refused in the panel with the core's message.
    let m = &r["maps_on"];
    assert_eq!(m[0], serde_json::json!(["FINISHED"]), "{r}");
    let mut stems: Vec<&str> = little_planet::maps::MapSpec::new(
        &little_planet::Params::default(),
        little_planet::maps::Layout::Equirect,
        64,
        None,
        false,
    )
    .unwrap()
    .layers
    .iter()
    .map(|l| l.name())
    .collect();
    stems.sort();
    assert_eq!(m[1], serde_json::json!(stems), "{r}");
    assert_eq!(
        [&m[2], &m[3], &m[4]],
        [
            &serde_json::json!([64, 32]),
            &serde_json::json!(true),
            &serde_json::json!(true)
        ],
        "the heights' packed float image decodes to lp.maps': {r}"
    );
    let hooked: Vec<&str> = m[5]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert!(
        hooked.len() == 2
            && hooked[0].ends_with(" albedo")
            && hooked[1].ends_with(" ground_normal"),
        "the ground reads the baked maps: {r}"
    );
    assert_eq!(
        r["maps_unhooked"],
        serde_json::json!([]),
        "a new ground unhooks them: {r}"
    );
    assert_eq!(r["refused_bake"][0], "CANCELLED", "{r}");
    assert!(
        r["refused_bake"][1]
            .as_str()
            .unwrap()
            .contains("an even width"),
        "the refusal shows in the panel: {r}"
    );
    assert_eq!(
        r["gas"],
        serde_json::json!([[300.0], true, true]),
        "surface=gas: a sphere, no water, bands that drift from frame to frame: {r}"
    );
    for shell in ["atmosphere", "clouds", "ground", "sun", "water"] {
        assert!(
            r["materials"]
                .as_array()
                .unwrap()
                .iter()
                .any(|m| m == shell),
            "{r}"
        );
    }

    // Reopened: the load handler rebuilds the planet from the parameters in the file.
    let mut cmd = fresh_blender(&blender, &dir);
    cmd.arg(dir.join("planet.blend"))
        .arg("--python")
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/addon_reopen.py"))
        .arg("--")
        .arg(&dir);
    run(cmd);
    let [(_, water), (_, clouds)]: [(little_planet::Shell, little_planet::Mesh); 2] =
        frames.frame(0).try_into().unwrap();
    assert_eq!(
        f32s(&dir.join("water_reopened.bin")),
        water.positions.concat()
    );
    assert_eq!(
        f32s(&dir.join("clouds_reopened.bin")),
        clouds.positions.concat()
    );

    // `blender -b planet.blend -a`: the saved two-frame render, headless.
    let mut cmd = fresh_blender(&blender, &dir);
    cmd.arg(dir.join("planet.blend")).arg("-a");
    run(cmd);
    let a = std::fs::read(dir.join("render_0001.png")).expect("frame 1 rendered");
    let b = std::fs::read(dir.join("render_0002.png")).expect("frame 2 rendered");
    assert!(a.len() > 100 && b.len() > 100);
}

/// The add-on's frames 1 and 25 in Cycles render as `planet render` does at those times
/// (the `.blend` test's measure and thresholds), and two Blender processes that split
/// frames 1 to 4 as a farm does (Placeholders, no Overwrite, one shared folder) render the
/// same pixels as one process rendering them all: each frame depends only on the file and
/// its number.
#[cfg(feature = "gpu")]
#[test]
fn the_addon_renders_as_planet_render_and_splits_over_a_farm() {
    use crate::measure::{difference, ours};
    use little_planet::render::RgbaImage;
    let Some(blender) = blender() else { return };
    let Some(gpu) = crate::common::gpu() else {
        return;
    };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-render");
    let side = 192u32;
    let mut cmd = fresh_blender(&blender, &dir);
    addon_script(&mut cmd, "addon_render.py", &zip, &dir)
        .arg(side.to_string())
        .arg("16");
    run(cmd);
    for (f, tau) in [(1, 0.0f32), (25, 4.0)] {
        let params = Params {
            segments: 128,
            time: tau,
            ..Params::default()
        };
        let cycles = RgbaImage::read_png(&dir.join(format!("cycles_{f}.png"))).unwrap();
        let (all, inner, ring) = difference(&cycles, &ours(gpu, &params, side), &params);
        eprintln!(
            "frame {f}: Cycles against planet render: disc {all:.4}, inner {inner:.4}, ring {ring:.4}"
        );
        assert!(
            all < 0.04 && inner < 0.05 && ring < 0.04,
            "frame {f}: disc {all}, inner {inner}, ring {ring}"
        );
    }

    // The farm: two processes at once on one folder, then one process alone.
    let blend = dir.join("farm.blend");
    let workers: Vec<_> = (0..2)
        .map(|_| {
            let mut cmd = fresh_blender(&blender, &dir);
            cmd.arg(&blend).arg("-a");
            cmd.spawn().unwrap()
        })
        .collect();
    for mut w in workers {
        assert!(w.wait().unwrap().success());
    }
    let mut cmd = fresh_blender(&blender, &dir);
    cmd.arg(&blend)
        .arg("-o")
        .arg(dir.join("single/frame_"))
        .arg("-a");
    run(cmd);
    for f in 1..=4 {
        let name = format!("frame_{f:04}.png");
        let farm = RgbaImage::read_png(&dir.join("farm").join(&name)).unwrap();
        let single = RgbaImage::read_png(&dir.join("single").join(&name)).unwrap();
        assert!(
            farm.width > 0 && farm.pixels == single.pixels,
            "frame {f} differs"
        );
    }
    // And the planet moves over them (the handler ran during the render).
    let read = |f: u32| RgbaImage::read_png(&dir.join(format!("single/frame_{f:04}.png"))).unwrap();
    assert_ne!(
        read(1).pixels,
        read(4).pixels,
        "frames 1 and 4 are the same picture"
    );
}

/// A native module that does not load in this Blender: the add-on still registers, and
/// adding the planet reports one message that says what to do, not a traceback.
#[test]
fn a_module_for_another_platform_is_one_clear_report() {
    let Some(blender) = blender() else { return };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-broken");
    let mut cmd = fresh_blender(&blender, &dir);
    addon_script(&mut cmd, "addon_broken.py", &zip, &dir);
    let text = run(cmd);
    let msg = result_of(&text);
    assert!(
        msg.contains("native module does not load in this Blender")
            && msg.contains("bash src/python/build.sh")
            && !msg.contains("Traceback"),
        "{msg}"
    );
}

/// Undo across a parameter edit, in Blender's window under xvfb-run (background mode has
/// no undo stack): the sea level, the water and the handler agree again.
#[test]
fn undo_restores_the_parameters_and_the_meshes_together() {
    let Some(blender) = blender() else { return };
    let Some(xvfb_run) = need(Tool::XvfbRun) else {
        return;
    };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-undo");
    let mut cmd = with_user_folders(&xvfb_run, &dir);
    cmd.args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(&blender)
        .args(["--factory-startup", "--python-exit-code", "1"]);
    addon_script(&mut cmd, "addon_undo.py", &zip, &dir);
    let text = run(cmd);
    let line = result_of(&text);
    let r: serde_json::Value = serde_json::from_str(line).unwrap();
    assert_eq!(r["sea_level"], 0.0, "{r}");
    for key in ["moved", "restored", "consistent", "handler"] {
        assert_eq!(r[key], true, "{key}: {r}");
    }
}

/// `planet export --format blend` and the add-on are one scene builder
/// (`blender_scene.py`, `blender_mesh.py`): the same objects under the same parents and
/// transforms, the same meshes (vertices bit for bit, counts, normals, colour and UV
/// layers) and the same materials, node for node.
#[test]
fn the_blend_and_the_addon_build_the_same_scene() {
    let Some(blender) = blender() else { return };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let blend = crate::common::export_into(
        "blend-and-addon",
        &[
            "--format",
            "blend",
            "--segments",
            "48",
            "--blender",
            blender.to_str().unwrap(),
        ],
    );
    let addon = crate::common::temp_dir("blend-and-addon-live");
    let dump = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/scene_dump.py");
    let mut cmd = fresh_blender(&blender, &addon);
    cmd.arg(blend.join("planet.blend"))
        .arg("--python")
        .arg(&dump)
        .arg("--")
        .arg(&blend);
    let from_blend: serde_json::Value = serde_json::from_str(result_of(&run(cmd))).unwrap();
    let mut cmd = fresh_blender(&blender, &addon);
    cmd.arg("--python")
        .arg(&dump)
        .arg("--")
        .arg(&addon)
        .arg(&zip)
        .arg("48");
    let from_addon: serde_json::Value = serde_json::from_str(result_of(&run(cmd))).unwrap();
    assert_eq!(from_blend, from_addon, "the scenes differ");
    for shell in ["ground", "water", "clouds", "atmosphere", "sun"] {
        let name = format!("{shell}.bin");
        let a = f32s(&blend.join(&name));
        assert!(!a.is_empty(), "{shell} has vertices");
        assert_eq!(a, f32s(&addon.join(&name)), "the vertices of {shell}");
    }
    assert_eq!(from_blend["sun"]["parent"], "little planet");
    for d in [blend, addon] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

/// Planets as an artist multiplies them (tests/tools/addon_planets.py): two in one scene
/// edited apart, one shown in a second scene at another frame, a linked duplicate that
/// shares the meshes and so the parameters, a full duplicate of its own, a planet appended
/// from another file; each shell the module's own at its frame. A value the memory check
/// refuses reaches the panel and leaves the meshes as they were; adding a planet turns on
/// Lock Interface and says why.
#[test]
fn planets_in_scenes_duplicates_and_appends_stay_right() {
    let Some(blender) = blender() else { return };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-planets");
    let mut cmd = fresh_blender(&blender, &dir);
    addon_script(&mut cmd, "addon_planets.py", &zip, &dir);
    let text = run(cmd);
    let r: serde_json::Value = serde_json::from_str(result_of(&text)).unwrap();
    for key in [
        "lock_interface",
        "two_planets_independent",
        "two_planets_frame",
        "rings_apart",
        "second_scene",
        "back_in_first_scene",
        "linked_shares_meshes",
        "linked_edit_reaches_original",
        "linked_frame",
        "full_duplicate_independent",
        "kept_after_refusal",
        "error_cleared",
        "appended_frame",
        "appended_edit",
    ] {
        assert_eq!(r[key], true, "{key}: {r}");
    }
    let memory = "parameter `segments` = 65000 would need about";
    let refused = r["refused_memory"].as_str().unwrap();
    assert!(
        refused.starts_with(memory) && refused.contains("allowed: at most"),
        "{r}"
    );
    assert!(
        r["refused_on_frame"]
            .as_str()
            .unwrap()
            .starts_with(&format!("frame 7: {memory}")),
        "{r}"
    );
    assert!(
        text.contains("Render > Lock Interface is on"),
        "the add operator says why it locks the interface:\n{text}"
    );
}

/// Motion blur in Cycles (tests/tools/addon_blur.py): at each subframe the water is the
/// module's water at frame + subframe and the clouds (whose topology changes) stay the
/// frame's; the moving water renders otherwise than the same water held still, and the
/// clouds render.
#[test]
fn motion_blur_moves_the_water_and_keeps_the_clouds_sharp() {
    let Some(blender) = blender() else { return };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-blur");
    let mut cmd = fresh_blender(&blender, &dir);
    addon_script(&mut cmd, "addon_blur.py", &zip, &dir);
    let text = run(cmd);
    let r: serde_json::Value = serde_json::from_str(result_of(&text)).unwrap();
    assert_eq!(r["subframes"], serde_json::json!([2.5, 3.5]), "{r}");
    for key in [
        "water_at_subframes",
        "clouds_sharp",
        "water_deform_motion",
        "water_after",
    ] {
        assert_eq!(r[key], true, "{key}: {r}");
    }
    assert_eq!(r["clouds_deform_motion"], false, "{r}");
    let share = |k: &str| r[k].as_f64().unwrap();
    assert!(
        share("moving_vs_still") > 0.002,
        "the water's blur does not show: {r}"
    );
    assert!(share("blurred_vs_sharp") > 0.002, "{r}");
    assert!(
        share("clouds_vs_none") > 0.01,
        "the clouds do not render: {r}"
    );
    // Nothing fails after the install (whose first enable reports the add-on as missing).
    let after = text
        .split("Modules Installed")
        .nth(1)
        .expect("the install's line");
    assert!(
        !after.contains("Traceback")
            && !after.contains("Error")
            && !after.contains("Little Planet:"),
        "{text}"
    );
}

/// Render > Render Animation in Blender's window under xvfb-run, the viewport looking at
/// the planet through the camera (tests/tools/addon_interactive.py): Lock Interface is on,
/// Blender finishes and quits, and each frame is the background render's (`blender -b
/// FILE -a`), pixel for pixel; the planet moves between them.
#[cfg(feature = "gpu")]
#[test]
fn render_animation_in_the_window_is_the_background_render() {
    use little_planet::render::RgbaImage;
    let Some(blender) = blender() else { return };
    let Some(xvfb_run) = need(Tool::XvfbRun) else {
        return;
    };
    let Some(zip) = need(Tool::AddonZip) else {
        return;
    };
    let dir = crate::common::temp_dir("blender-addon-interactive");
    let mut cmd = with_user_folders(&xvfb_run, &dir);
    cmd.args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(&blender)
        .args(["--factory-startup", "--python-exit-code", "1"]);
    addon_script(&mut cmd, "addon_interactive.py", &zip, &dir);
    let text = run(cmd);
    let r: serde_json::Value = serde_json::from_str(result_of(&text)).unwrap();
    assert_eq!(r["events"], serde_json::json!(["complete"]), "{r}");
    assert_eq!(r["lock_interface"], true, "{r}");
    assert_eq!(r["viewport_through_camera"], true, "{r}");
    assert_eq!(r["error"], "", "{r}");
    let mut cmd = fresh_blender(&blender, &dir);
    cmd.arg(dir.join("interactive.blend"))
        .arg("-o")
        .arg(dir.join("background_"))
        .arg("-a");
    run(cmd);
    let read = |name: String| {
        RgbaImage::read_png(&dir.join(&name)).unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    for f in 1..=3 {
        let window = read(format!("interactive_{f:04}.png"));
        let background = read(format!("background_{f:04}.png"));
        assert!(
            window.width == 48 && window.pixels == background.pixels,
            "frame {f}: the window's render differs from the background's"
        );
    }
    assert_ne!(
        read("interactive_0001.png".into()).pixels,
        read("interactive_0003.png".into()).pixels,
        "the planet does not move over the animation"
    );
}
