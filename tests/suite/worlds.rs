//! Worlds beyond the paper's Earth: shells that switch off (`water`, `clouds`,
//! `atmosphere`), each in no export, render or frame; the paper's planet, with them on,
//! keeps its bytes (`paper_bytes.rs`).

use crate::common;
use little_planet::animation::{Animation, Frames};
use little_planet::export::{self, ExportOptions, Format};
use little_planet::{Params, Planet, Shell};

/// `segments=32` and `key=off` for each of `off`.
fn params_with(off: &[&str]) -> Params {
    let mut p = Params {
        segments: 32,
        ..Params::default()
    };
    for key in off {
        p.set(key, "off").unwrap();
    }
    p.validate().unwrap();
    p
}

#[test]
fn a_shell_switched_off_is_in_no_export_and_no_frame() {
    for off in [
        &["water"][..],
        &["clouds"],
        &["atmosphere"],
        &["water", "clouds", "atmosphere"],
    ] {
        let p = params_with(off);
        let gone: Vec<Shell> = Shell::ALL
            .into_iter()
            .filter(|s| off.contains(&Params::switch_of(*s).unwrap_or("")))
            .collect();
        assert_eq!(gone.len(), off.len());
        let animation = Animation::new(0.25, 8, false).unwrap();
        let export_params = animation.params(&p);
        let frames = Frames::new(&export_params, animation, |_| {});
        let planet = Planet::build(&export_params, |_| {});
        let opts = ExportOptions {
            frames: Some(&frames),
            ..ExportOptions::default()
        };
        let files = export::encode_with(&planet, &export_params, Format::All, &opts).unwrap();
        let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
        let glb = files
            .iter()
            .find(|f| f.name == "planet.glb")
            .unwrap()
            .bytes();
        let (doc, _, _) = gltf::import_slice(&glb).expect("the gltf crate reads it");
        let nodes: Vec<String> = doc
            .nodes()
            .filter_map(|n| n.name().map(str::to_string))
            .collect();
        for shell in Shell::ALL {
            let name = shell.name();
            let is_off = gone.contains(&shell);
            // glTF: no node of the shell, nor of its frames (`water_0001`, ...).
            assert_eq!(
                nodes
                    .iter()
                    .any(|n| n == name || n.starts_with(&format!("{name}_"))),
                !is_off,
                "{off:?}: {name} among the glTF's nodes {nodes:?}"
            );
            assert_eq!(planet.has(shell), !is_off, "{off:?}: {name}");
            // OBJ: no file of the shell (the sun has none anyway).
            if shell.in_obj() {
                assert_eq!(
                    names
                        .iter()
                        .any(|n| n.starts_with(name) && n.ends_with(".obj")),
                    !is_off,
                    "{off:?}: {name} among {names:?}"
                );
            }
        }
        // Every mesh that is exported re-imports with a vertex; none is an empty stand-in.
        for mesh in doc.meshes() {
            assert!(mesh.primitives().all(|p| p.attributes().count() > 0));
        }
        // The scene of the `.blend` and the add-on lists only the shells there are.
        let opts = export::BlendOptions {
            blender: Default::default(),
            size: (64, 64),
            samples: 1,
        };
        let scene = export::blend::scene(&p, &opts, None, false);
        let listed: Vec<&str> = scene.shells.iter().map(|s| s.name).collect();
        for shell in &gone {
            assert!(!listed.contains(&shell.name()), "{off:?}: {listed:?}");
        }
        assert_eq!(listed.len(), Shell::COUNT - gone.len());
    }
}

/// The USD file of a planet without water has no water prim (Pixar's library reads it).
#[test]
fn usd_leaves_out_a_shell_switched_off() {
    let Some(python) = common::need(common::Tool::UsdPython) else {
        return;
    };
    let dir = common::export_into(
        "worlds-usd",
        &["--format", "usd", "--segments", "24", "--set", "water=off"],
    );
    let o = std::process::Command::new(python)
        .args([
            "-c",
            "import sys; from pxr import Usd; stage = Usd.Stage.Open(sys.argv[1]); \
             print(' '.join(str(p.GetName()) for p in stage.Traverse()))",
        ])
        .arg(dir.join("planet.usdc"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let prims = String::from_utf8_lossy(&o.stdout);
    assert!(prims.split(' ').any(|p| p == "ground"), "{prims}");
    assert!(!prims.split(' ').any(|p| p.starts_with("water")), "{prims}");
}

/// `planet render` of a planet whose clouds are off is the same picture as the planet's
/// with clouds of no density, which draw nothing.
#[cfg(feature = "gpu")]
#[test]
fn a_render_without_clouds_is_a_render_of_invisible_clouds() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("worlds-render");
    let render = |name: &str, set: &str| {
        let o = common::planet(
            &dir,
            &[
                "render",
                "--size",
                "96x96",
                "--segments",
                "48",
                "--set",
                set,
                "--out",
                name,
            ],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        little_planet::render::RgbaImage::read_png(&dir.join(name)).unwrap()
    };
    let off = render("off.png", "clouds=off");
    let invisible = render("invisible.png", "cloud_density=0");
    let on = render("on.png", "clouds=on");
    assert!(
        off.pixels == invisible.pixels,
        "clouds off draws as clouds of no density"
    );
    assert!(
        off.pixels != on.pixels,
        "the clouds are in the default render"
    );
}

/// Lague's crater shape (`MODEL.md`, "Craters"), in f64, from an exported catalogue.
fn crater_height(catalogue: &serde_json::Value, n: [f64; 3]) -> f64 {
    let f = |v: &serde_json::Value| v.as_f64().unwrap();
    let (big_r, depth) = (f(&catalogue["planet_radius"]), f(&catalogue["depth"]));
    let (steep, width) = (f(&catalogue["rim_steepness"]), f(&catalogue["rim_width"]));
    let smin = |a: f64, b: f64, k: f64| {
        let h = ((b - a + k) / (2.0 * k)).clamp(0.0, 1.0);
        a * h + b * (1.0 - h) - k * h * (1.0 - h)
    };
    let mut sum = 0.0;
    for c in catalogue["craters"].as_array().unwrap() {
        let centre: Vec<f64> = c["centre"].as_array().unwrap().iter().map(f).collect();
        let (r, floor, k) = (f(&c["radius"]), f(&c["floor"]), f(&c["smoothness"]));
        let d = (0..3)
            .map(|a| (n[a] - centre[a]).powi(2))
            .sum::<f64>()
            .sqrt();
        let x = d / r;
        let cavity = x * x - 1.0;
        let rim = steep * (x - 1.0 - width).min(0.0).powi(2);
        sum += r * smin(smin(cavity, floor, -k), rim, k);
    }
    big_r * depth * sum
}

/// The ground with craters, less the same ground without them, is at every vertex the sum
/// of the exported catalogue's crater shapes; the glTF's ground node carries the same
/// catalogue, and a planet without craters none.
#[test]
fn craters_are_the_catalogues_shapes_at_every_vertex() {
    let p = Params {
        segments: 96,
        craters: 400,
        crater_depth: 2.0,
        ..Params::default()
    };
    let planet = Planet::build(&p, |_| {});
    let files = export::encode(&planet, &p, Format::Glb).unwrap();
    let file = |name: &str| files.iter().find(|f| f.name == name).map(|f| f.bytes());
    let catalogue: serde_json::Value =
        serde_json::from_slice(&file("craters.json").expect("craters.json")).unwrap();
    assert_eq!(catalogue["craters"].as_array().unwrap().len(), 400);
    let (doc, _, _) = gltf::import_slice(file("planet.glb").unwrap()).unwrap();
    let ground = doc.nodes().find(|n| n.name() == Some("ground")).unwrap();
    let extras: serde_json::Value =
        serde_json::from_str(ground.extras().as_ref().unwrap().get()).unwrap();
    assert_eq!(
        extras["craters"], catalogue,
        "the glTF's catalogue is craters.json's"
    );

    let plain = Params {
        craters: 0,
        ..p.clone()
    };
    let plain_planet = Planet::build(&plain, |_| {});
    let flat_files = export::encode(&plain_planet, &plain, Format::Glb).unwrap();
    assert!(flat_files.iter().all(|f| f.name != "craters.json"));

    let base = common::base_for(&p);
    let with = little_planet::shells::build(Shell::Ground, &p, &base);
    let without = little_planet::shells::build(Shell::Ground, &plain, &base);
    let (mut inside, mut worst) = (0, 0.0f64);
    for ((a, b), n) in with
        .positions
        .iter()
        .zip(&without.positions)
        .zip(&base.dirs)
    {
        let len = |v: &[f32; 3]| v.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
        let n = n.map(|x| x as f64);
        let want = crater_height(&catalogue, n);
        let got = len(a) - len(b);
        worst = worst.max((got - want).abs());
        inside += usize::from(want.abs() > 0.01);
    }
    assert!(
        worst < 2e-3,
        "the ground moved by the craters' shapes, to {worst}"
    );
    assert!(
        inside > with.positions.len() / 10,
        "{inside} vertices in a crater"
    );
}
