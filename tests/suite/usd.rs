//! `--format usd`: Pixar's own library opens the `.usdc` and its validators report nothing;
//! its arrays are the planet's and, at every time code, the glTF flipbook's frame, bit for
//! bit; Blender 4.5's USD importer plays the animation through its cache, frame k's water
//! and clouds the export's frame k.

use crate::common::{Tool, export_into, need};
use little_planet::Shell;
use little_planet::animation::{Animation, Frames};
use std::path::Path;
use std::process::Command;

/// Runs a tests/tools script with `python` on `file`; returns its report.
fn run(python: &Path, script: &str, file: &Path, out: &Path) -> serde_json::Value {
    let tools = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools");
    let o = Command::new(python)
        .arg(tools.join(script))
        .arg(file)
        .arg(out)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{script} failed:\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap()
}

fn floats(path: &Path) -> Vec<[f32; 3]> {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    bytemuck::pod_collect_to_vec(&b)
}

fn ints(path: &Path) -> Vec<u32> {
    bytemuck::pod_collect_to_vec(&std::fs::read(path).unwrap())
}

fn params_of(dir: &Path) -> little_planet::Params {
    let mut p = little_planet::Params::default();
    let text = std::fs::read_to_string(dir.join("planet.toml")).unwrap();
    p.apply_toml(&text, "planet.toml").unwrap();
    p
}

/// The still export: no validator objects; the stage is Y up in metres with `/planet` as
/// its default prim and the parameters as layer data; every shell's points, normals and
/// triangles are the planet's; the light shines from L at intensity pi / 4 (a sun of
/// strength pi in Blender), the camera is the original's; the ground's material reads its
/// baked maps.
#[test]
fn pixars_library_reads_the_still_export() {
    let Some(python) = need(Tool::UsdPython) else {
        return;
    };
    let dir = export_into(
        "usd-still",
        &["--format", "usd", "--segments", "24", "--texture", "64"],
    );
    let out = dir.join("check");
    let r = run(&python, "usd_check.py", &dir.join("planet.usdc"), &out);
    assert!(
        r["validators"].as_u64().unwrap() >= 20,
        "{}",
        r["validators"]
    );
    assert_eq!(r["errors"], serde_json::json!([]));
    assert_eq!(r["up_axis"], "Y");
    assert_eq!(r["meters_per_unit"], 1.0);
    assert_eq!(r["default_prim"], "/planet");
    assert!(r["start"].is_null() && r["end"].is_null());
    let params = params_of(&dir);
    let table = params.to_toml_table();
    for (k, v) in &table {
        let got = &r["params"][k];
        match v {
            toml::Value::Float(f) => assert_eq!(got.as_f64(), Some(*f), "{k}"),
            toml::Value::Integer(i) => assert_eq!(got.as_i64(), Some(*i), "{k}"),
            toml::Value::String(s) => assert_eq!(got.as_str(), Some(s.as_str()), "{k}"),
            other => panic!("{k} = {other}"),
        }
    }
    let planet = little_planet::Planet::build(&params, |_| {});
    for (shell, mesh) in planet.iter() {
        let p = &r["prims"][format!("/planet/{shell}")];
        assert_eq!(p["type"], "Mesh", "{shell}");
        assert_eq!(p["subdivision"], "none", "{shell}");
        assert_eq!(p["material"], format!("/planet/materials/{shell}"));
        let file = |attr: &str| out.join(format!("{shell}_default_{attr}.bin"));
        assert!(floats(&file("points")) == mesh.positions, "{shell} points");
        assert!(floats(&file("normals")) == mesh.normals, "{shell} normals");
        assert!(ints(&file("faceVertexIndices")) == *mesh.indices, "{shell}");
        let counts = ints(&file("faceVertexCounts"));
        assert!(counts.len() == mesh.triangle_count() && counts.iter().all(|&c| c == 3));
    }
    let light = &r["prims"]["/planet/light"];
    assert_eq!(light["type"], "DistantLight");
    let intensity = light["intensity"].as_f64().unwrap();
    assert!((intensity - std::f64::consts::PI / 4.0).abs() < 1e-6);
    let l = glam::Vec3::from(little_planet::scene::LIGHT_POSITION).normalize();
    for (i, want) in (-l).to_array().into_iter().enumerate() {
        let got = light["direction"][i].as_f64().unwrap() as f32;
        assert!((got - want).abs() < 1e-6, "light direction {i}");
    }
    let camera = &r["prims"]["/planet/camera"];
    assert!((camera["fov_y"].as_f64().unwrap() - 75.0).abs() < 1e-3);
    assert_eq!(camera["position"], serde_json::json!([0.0, 0.0, 1000.0]));
    let surface = &r["prims"]["/planet/materials/ground/surface"];
    assert_eq!(surface["id"], "UsdPreviewSurface");
    assert_eq!(surface["inputs"]["diffuseColor"], "connected");
    assert_eq!(surface["inputs"]["normal"], "connected");
    let map = &r["prims"]["/planet/materials/ground/color_map"];
    assert_eq!(map["id"], "UsdUVTexture");
    assert!(dir.join("ground_color.png").is_file() && dir.join("ground_normal.png").is_file());
    let sun = &r["prims"]["/planet/materials/sun/surface"];
    assert_eq!(sun["inputs"]["emissiveColor"], "(1, 1, 1)");
}

/// The short loop written as glTF and USD in one export, and its frames.
fn animation_export(name: &str) -> (std::path::PathBuf, Frames) {
    let args = [&crate::common::SHORT_LOOP[..], &["--format", "all"]].concat();
    let dir = export_into(name, &args);
    let frames = Frames::new(
        &params_of(&dir),
        Animation::new(0.5, 8, true).unwrap(),
        |_| {},
    );
    (dir, frames)
}

/// At time code k + 1, the water's and clouds' points, normals and triangles are frame k
/// of the glTF flipbook of the same export, bit for bit; the water keeps one topology
/// (its triangles written once), the clouds' is sampled; the stage's range and rate are
/// the animation's.
#[test]
fn time_samples_are_the_flipbooks_frames() {
    let Some(python) = need(Tool::UsdPython) else {
        return;
    };
    let (dir, frames) = animation_export("usd-anim");
    let out = dir.join("check");
    let r = run(&python, "usd_check.py", &dir.join("planet.usdc"), &out);
    assert_eq!(r["errors"], serde_json::json!([]));
    let n = frames.animation.frame_count();
    assert_eq!(n, 5);
    assert_eq!(r["time_codes_per_second"], 8.0);
    assert_eq!(r["start"], 1.0);
    assert_eq!(r["end"], n as f64);
    let water = &r["prims"]["/planet/water"]["times"];
    assert_eq!(water["faceVertexIndices"], serde_json::json!([]));
    assert_eq!(water["points"].as_array().unwrap().len(), n);
    let (doc, buffers, _) = gltf::import(dir.join("planet.glb")).unwrap();
    for k in 0..n {
        let t = k + 1;
        for shell in [Shell::Water, Shell::Clouds] {
            let name = little_planet::animation::frame_name(shell, k);
            let node = doc.nodes().find(|x| x.name() == Some(&name)).unwrap();
            let prim = node.mesh().unwrap().primitives().next().unwrap();
            let reader = prim.reader(|b| Some(&buffers[b.index()]));
            let pos: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            let nor: Vec<[f32; 3]> = reader.read_normals().unwrap().collect();
            let idx: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            let at = |attr: &str| out.join(format!("{shell}_{t}_{attr}.bin"));
            assert!(floats(&at("points")) == pos, "{name} points");
            assert!(floats(&at("normals")) == nor, "{name} normals");
            let usd_idx = match shell {
                Shell::Water => ints(&out.join("water_default_faceVertexIndices.bin")),
                _ => ints(&at("faceVertexIndices")),
            };
            assert!(usd_idx == idx, "{name} triangles");
            assert!(
                pos == frames.mesh(shell, k).positions,
                "{name} is frame {k}"
            );
        }
    }
    // The loop: the last frame is the first.
    let last = floats(&out.join(format!("water_{n}_points.bin")));
    assert!(last == floats(&out.join("water_1_points.bin")));
}

/// Blender 4.5 imports the animation: its scene's range is frames 1 to N, the water and
/// clouds play through Mesh Sequence Cache modifiers, each frame's evaluated vertices the
/// export's frame, bit for bit (the cache reads time code = frame; the importer keeps the
/// scene's frame rate, 24 unless set); the sun has strength pi.
#[test]
fn blender_45_plays_the_usd_cache() {
    let Some(python) = need(Tool::BpyPython) else {
        return;
    };
    let (dir, frames) = animation_export("usd-blender");
    let out = dir.join("blender");
    let r = run(&python, "usd_blender.py", &dir.join("planet.usdc"), &out);
    let n = frames.animation.frame_count();
    assert_eq!(r["frame_start"], 1);
    assert_eq!(r["frame_end"], n);
    assert_eq!(r["sun_type"], "SUN");
    let strength = r["sun_strength"].as_f64().unwrap();
    assert!((strength - std::f64::consts::PI).abs() < 1e-5, "{strength}");
    for shell in [Shell::Water, Shell::Clouds] {
        let o = &r["objects"][shell.name()];
        assert_eq!(o["modifiers"], serde_json::json!(["MESH_SEQUENCE_CACHE"]));
        for k in 0..n {
            let want = frames.mesh(shell, k);
            let got = floats(&out.join(format!("{shell}_{}.bin", k + 1)));
            assert!(got == want.positions, "{shell} frame {}", k + 1);
            let counts = &r["frames"][(k + 1).to_string()][shell.name()];
            assert_eq!(counts[1], want.triangle_count(), "{shell} frame {}", k + 1);
        }
    }
    assert_eq!(
        r["objects"]["ground"]["modifiers"],
        serde_json::json!([]),
        "the still shells are plain meshes"
    );
}
