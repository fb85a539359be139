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

/// Blender with its own, empty user folders (`home`): a fresh install.
fn fresh_blender(blender: &Path, home: &Path) -> Command {
    let mut cmd = Command::new(blender);
    cmd.env("BLENDER_USER_CONFIG", home.join("config"))
        .env("BLENDER_USER_SCRIPTS", home.join("scripts"))
        .args(["--background", "--python-exit-code", "1"]);
    cmd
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
    let tools = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools");
    let mut cmd = fresh_blender(&blender, &dir);
    cmd.arg("--python")
        .arg(tools.join("addon_check.py"))
        .arg("--")
        .arg(&zip)
        .arg(&dir);
    let text = run(cmd);
    let line = text
        .lines()
        .find_map(|l| l.strip_prefix("RESULT "))
        .unwrap_or_else(|| panic!("no result:\n{text}"));
    let r: serde_json::Value = serde_json::from_str(line).unwrap();

    // Frame f is frame f - 1 of `planet export --animate` (24 fps), bit for bit.
    let params = Params {
        segments: 48,
        ..Params::default()
    };
    let frames = Frames::new(&params, Animation::new(1.0, 24, false).unwrap(), |_| {});
    for f in [1usize, 2, 4] {
        let (water, clouds) = frames.frame(f - 1);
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
    }
    // The keyframed sea level moved the sea by about 30 between frames 1 and 10.
    let (r1, r10) = (r["r1"].as_f64().unwrap(), r["r10"].as_f64().unwrap());
    assert!(
        (r10 - r1 - 30.0).abs() < 3.0,
        "sea radius {r1} at 1, {r10} at 10"
    );
    assert_eq!(r["ground_vertices"], 49 * 49 - 2);
    assert_eq!(r["held"], 3, "the property's limit holds segments: {r}");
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
        .arg(tools.join("addon_reopen.py"))
        .arg("--")
        .arg(&dir);
    run(cmd);
    let (water, clouds) = frames.frame(0);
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
