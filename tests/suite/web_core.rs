//! The core for JavaScript (src/web, `out/web/little-planet`, built by src/web/build.sh)
//! under Node, as a web developer calls it (tests/tools/web_core.mjs): its kernels run on
//! simd128 and give the native bits on the noise reference rows, `build` gives the native
//! planet bit for bit, `frame(k)` is `--animate`'s frame k, `exportGlb` and `exportUsd`
//! are `planet export`'s bytes, and a value the table refuses throws the CLI's message.

use crate::common::{Tool, need, temp_dir};
use little_planet::animation::{Animation, Frames};
use little_planet::noise::batch;
use little_planet::{Params, Planet, Shell};
use std::path::Path;
use std::process::Command;

/// JSON values equal, numbers by value (JavaScript writes 0.0 as 0).
fn same(a: &serde_json::Value, b: &serde_json::Value) -> bool {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => x.as_f64() == y.as_f64(),
        (Array(x), Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same(p, q)),
        (Object(x), Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same(v, w)))
        }
        _ => a == b,
    }
}

fn bits<T: bytemuck::Pod>(v: &[T]) -> Vec<u8> {
    bytemuck::cast_slice(v).to_vec()
}

/// The native kernel on the rows of `tests/data/noise_<kernel>.csv`.
fn native_noise(kernel: &str) -> Vec<f32> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/noise_{kernel}.csv"));
    let text = std::fs::read_to_string(path).unwrap();
    let dims = if kernel.ends_with('3') { 3 } else { 4 };
    let mut c = vec![Vec::new(); dims];
    for row in text.lines().skip(1) {
        for (d, v) in row.split(',').take(dims).enumerate() {
            c[d].push(v.parse::<f32>().unwrap());
        }
    }
    let mut out = vec![0.0; c[0].len()];
    match kernel {
        "snoise3" => batch::snoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "cnoise3" => batch::cnoise3_batch(&c[0], &c[1], &c[2], &mut out),
        "snoise4" => batch::snoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
        _ => batch::cnoise4_batch(&c[0], &c[1], &c[2], &c[3], &mut out),
    }
    out
}

/// The `--set` arguments of each case of web_core.mjs.
const CASES: [(&str, &[&str]); 4] = [
    ("default48", &["segments=48"]),
    (
        "other",
        &[
            "segments=40",
            "seed=7",
            "sea_level=10",
            "normals=average",
            "cloud_color=#ddccbb",
            "surface_intensity=0.1",
        ],
    ),
    (
        "ico",
        &[
            "segments=20",
            "sphere=ico",
            "octaves=listing",
            "altitude=80",
        ],
    ),
    (
        "worlds",
        &[
            "segments=24",
            "surface=gas",
            "gas_storms=5",
            "time=3",
            "rings=on",
            "axial_tilt=25",
            "sun_azimuth=40",
        ],
    ),
];

#[test]
fn the_javascript_module_is_the_native_core() {
    let Some(package) = need(Tool::WebCore) else {
        return;
    };
    let out = temp_dir("web-core");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools/web_core.mjs");
    let o = Command::new("node")
        .arg(script)
        .arg(&package)
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "web_core.mjs failed:\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let read = |name: &str| std::fs::read(out.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let report: serde_json::Value = serde_json::from_slice(&read("report.json")).unwrap();
    assert_eq!(report["isa"], "simd128", "the kernels' tier in wasm");
    assert_eq!(
        report["default_fps"],
        little_planet::animation::DEFAULT_FPS,
        "an omitted fps is the CLI's default"
    );

    for kernel in ["snoise3", "snoise4", "cnoise3", "cnoise4"] {
        assert!(
            read(&format!("noise_{kernel}.bin")) == bits(&native_noise(kernel)),
            "{kernel}: simd128 is not the native kernel, bit for bit"
        );
    }

    for (name, sets) in CASES {
        let mut params = Params::default();
        for s in sets {
            params.set_assignment(s).unwrap();
        }
        params.validate().unwrap();
        let planet = Planet::build(&params, |_| {});
        for (shell, m) in planet.iter() {
            let file = |attr: &str| read(&format!("{name}_{shell}_{attr}.bin"));
            assert!(
                file("positions") == bits(&m.positions),
                "{name} {shell} positions"
            );
            assert!(
                file("normals") == bits(&m.normals),
                "{name} {shell} normals"
            );
            assert!(
                file("indices") == bits(&m.indices),
                "{name} {shell} indices"
            );
        }
        // The exports are `planet export`'s bytes.
        let mut args = vec!["--format", "all"];
        for s in sets {
            args.extend(["--set", s]);
        }
        if name == "other" {
            args.extend(["--light", "viewer"]);
        }
        let dir = crate::common::export_into(&format!("web-core-{name}"), &args);
        for (ours, theirs) in [
            ("glb", "planet.glb"),
            ("usdc", "planet.usdc"),
            ("toml", "planet.toml"),
        ] {
            assert!(
                read(&format!("{name}.{ours}")) == std::fs::read(dir.join(theirs)).unwrap(),
                "{name}: the module's {theirs} is not planet export's"
            );
        }
    }

    // frame(k) is `--animate`'s frame k.
    let params = Params {
        segments: 24,
        time: 1.5,
        ..Params::default()
    };
    let frames = Frames::new(&params, Animation::new(1.0, 8, false).unwrap(), |_| {});
    for shell in Shell::ANIMATED {
        assert!(
            read(&format!("frame_{shell}_positions.bin")) == bits(&frames.mesh(shell, 3).positions),
            "frame 3's {shell}"
        );
    }

    // bake() is `--texture`'s maps.
    let params = Params {
        segments: 24,
        ..Params::default()
    };
    let ground = Planet::build(&params, |_| {});
    let maps = little_planet::bake::bake_ground(&params, &ground[Shell::Ground], 64);
    assert!(
        read("bake_color.png") == maps.color_png,
        "bake's colour map"
    );
    assert!(
        read("bake_normal.png") == maps.normal_png,
        "bake's normal map"
    );

    // nightTexture() is the emissive map's texels, lit somewhere.
    let mut night = params.clone();
    night.night_lights = 2.0;
    night.night_light_density = 1.0;
    night.sea_level = -10.0;
    let texels = little_planet::bake::bake_night(&night, 64);
    assert!(read("night.bin") == texels, "nightTexture's texels");
    assert!(texels.iter().any(|&b| b > 0), "some texel lit");

    // maps() is `planet maps`' files, sample for sample, and its sidecar.
    for (name, args) in [
        (
            "equirect",
            &[
                "--segments",
                "24",
                "--set",
                "night_lights=2",
                "--size",
                "64",
                "--float32",
            ][..],
        ),
        (
            "cube",
            &["--segments", "24", "--layout", "cube", "--size", "16"][..],
        ),
    ] {
        let dir = crate::common::maps_into(&format!("web-core-maps-{name}"), args);
        let side: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("maps.json")).unwrap()).unwrap();
        let js: serde_json::Value =
            serde_json::from_slice(&read(&format!("maps_{name}.json"))).unwrap();
        assert!(
            same(&js, &side),
            "{name}: maps()'s sidecar is maps.json:\n{js}\n{side}"
        );
        for f in side["files"].as_array().unwrap() {
            let file = f["file"].as_str().unwrap();
            let stem = file.rsplit_once('.').unwrap().0;
            let ours = read(&format!("maps_{name}_{stem}.bin"));
            let theirs = crate::maps::file_samples_le(&dir.join(file));
            assert!(
                ours == theirs,
                "{name}: maps()'s {stem} is not planet maps' {file}"
            );
        }
    }

    // Each refusal is the CLI's message.
    let refused = report["refused"].as_object().unwrap();
    assert_eq!(refused.len(), 7, "{refused:?}");
    for (assignment, message) in refused {
        if assignment.ends_with("=true") {
            assert!(
                message
                    .as_str()
                    .unwrap()
                    .starts_with("parameter `altitude` = `true`"),
                "{message}"
            );
            continue;
        }
        let dir = temp_dir("web-core-refused");
        let o = crate::common::planet(&dir, &["export", "--quiet", "--set", assignment]);
        assert_eq!(o.status.code(), Some(2), "{assignment}");
        let cli = String::from_utf8_lossy(&o.stderr);
        assert_eq!(
            cli.trim_end(),
            format!("error: {}", message.as_str().unwrap()),
            "{assignment}"
        );
    }
}
