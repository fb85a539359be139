//! The Python module `little_planet` (src/python) as a Python user runs it: its arrays are
//! the library's meshes bit for bit, its errors are the CLI's, and it releases the GIL (its
//! type stub is written from `src/calls.rs`: a unit test keeps it). The package is `src/python/build.sh`'s
//! (`tests/run.sh` builds it); without it, the tools' policy skips.

use crate::common::{Tool, need};
use little_planet::animation::Animation;
use little_planet::{Params, Planet, Shell};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs tests/tools/`script` with `args`, the package on the path, in `dir`; its stdout.
/// Fails the test when it fails.
fn python(python: &Path, script: &str, args: &[&str], dir: &Path) -> String {
    let package = need(Tool::PythonPackage).expect("checked by the caller");
    let out = Command::new(python)
        .env("PYTHONPATH", package)
        .current_dir(dir)
        .arg(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/tools")
                .join(script),
        )
        .args(args)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "python failed:\n{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    text
}

fn tools() -> Option<PathBuf> {
    need(Tool::PythonPackage)?;
    need(Tool::PythonNumpy)
}

fn f32s(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

/// `build` and `frame` give the library's meshes, bit for bit: every shell of a planet
/// with changed parameters, and frame 5 of an animation at 30 fps (`frame`'s shells are
/// `ANIMATED`); `export` writes the CLI's bytes, and its `planet.toml` reads back as the
/// same parameters.
#[test]
fn build_and_frame_give_the_librarys_meshes_bit_for_bit() {
    let Some(py) = tools() else { return };
    let dir = crate::common::temp_dir("python-arrays");
    let fps = little_planet::animation::DEFAULT_FPS.to_string();
    let printed = python(&py, "python_arrays.py", &[&fps], &dir);
    let mut params = Params::default();
    for (k, v) in [
        ("segments", "40"),
        ("sea_level", "12.5"),
        ("cloud_color", "#ddccbb"),
        ("sphere", "uv"),
    ] {
        params.set(k, v).unwrap();
    }
    params.validate().unwrap();
    let planet = Planet::build(&params, |_| {});
    for (shell, mesh) in planet.iter() {
        let read = |ext: &str| std::fs::read(dir.join(format!("{}.{ext}", shell.name()))).unwrap();
        assert_eq!(
            f32s(&read("pos")),
            mesh.positions.concat(),
            "{shell} positions"
        );
        assert_eq!(f32s(&read("nrm")), mesh.normals.concat(), "{shell} normals");
        let idx: Vec<u32> = read("idx")
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
            .collect();
        assert_eq!(idx, *mesh.indices, "{shell} indices");
    }
    let frames = little_planet::animation::Frames::new(
        &params,
        Animation::new(1.0, 30, false).unwrap(),
        |_| {},
    );
    let [(_, w), (_, c)]: [(Shell, little_planet::Mesh); 2] = frames.frame(5).try_into().unwrap();
    assert_eq!(
        f32s(&std::fs::read(dir.join("w5.pos")).unwrap()),
        w.positions.concat()
    );
    assert_eq!(
        f32s(&std::fs::read(dir.join("c5.pos")).unwrap()),
        c.positions.concat()
    );
    assert!(
        !c.positions.is_empty(),
        "the clouds of frame 5 have vertices"
    );
    // A frame after another: the module keeps the cut's scratch between builds.
    assert_eq!(
        f32s(&std::fs::read(dir.join("c2.pos")).unwrap()),
        frames.frame(2)[1].1.positions.concat()
    );
    assert_ne!(w.positions, planet[Shell::Water].positions, "frame 5 moved");
    assert_eq!(printed.trim(), "['planet.glb', 'planet.toml']");
    let sets = [
        "segments=40",
        "sea_level=12.5",
        "cloud_color=#ddccbb",
        "sphere=uv",
    ];
    let mut args = vec!["export", "--quiet", "--out", "cli", "--format", "all"];
    for s in &sets {
        args.extend(["--set", s]);
    }
    assert!(crate::common::planet(&dir, &args).status.success());
    for name in ["planet.glb", "planet.toml"] {
        assert!(
            std::fs::read(dir.join("exp").join(name)).unwrap()
                == std::fs::read(dir.join("cli").join(name)).unwrap(),
            "{name}: Python's export differs from the CLI's"
        );
    }
    assert!(
        std::fs::read(dir.join("planet.usdc")).unwrap()
            == std::fs::read(dir.join("cli/planet.usdc")).unwrap(),
        "export_usd's bytes are not planet export's"
    );
    // noise() is the library's batch, bit for bit.
    let pts: Vec<f32> = (0..97).map(|i| i as f32 * 0.0625 - 3.0).collect();
    let (y, z): (Vec<f32>, Vec<f32>) = pts.iter().map(|&x| (x * 0.5, -x)).unzip();
    let mut want = vec![0.0f32; pts.len()];
    little_planet::noise::batch::snoise3_batch(&pts, &y, &z, &mut want);
    assert_eq!(
        f32s(&std::fs::read(dir.join("snoise3.bin")).unwrap()),
        want,
        "noise()"
    );
}

/// A bad value raises ValueError with the CLI's message; nothing else is accepted quietly.
#[test]
fn bad_values_raise_the_clis_message() {
    let Some(py) = tools() else { return };
    let dir = crate::common::temp_dir("python-errors");
    let cli = |args: &[&str]| {
        let out = crate::common::planet(&dir, args);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr).trim().to_string();
        err.strip_prefix("error: ").unwrap_or(&err).to_string()
    };
    let cases = [
        ("segments=1", cli(&["export", "--set", "segments=1"])),
        (
            "sea_level='high'",
            cli(&["export", "--set", "sea_level=high"]),
        ),
        ("sphere='cube'", cli(&["export", "--set", "sphere=cube"])),
        ("colour=1", cli(&["export", "--set", "colour=1"])),
    ];
    for (kw, want) in cases {
        let got = python(&py, "python_refuse.py", &[kw], &dir);
        assert_eq!(got.trim(), want, "{kw}");
    }
}

/// Two threads build at once: their builds overlap in time, which they cannot while one
/// of them holds the GIL.
#[test]
fn builds_release_the_gil() {
    let Some(py) = tools() else { return };
    let dir = crate::common::temp_dir("python-gil");
    let out = python(&py, "python_gil.py", &[], &dir);
    assert!(
        out.starts_with("True"),
        "the builds ran one after the other: {out}"
    );
}

/// `Params` takes every bound of the table as written and refuses the nearest value beyond
/// it with the table's message (`Params(surface_intensity=0.1)` was refused); the planet
/// builds at all lower and all upper bounds (tests/tools/python_bounds.py).
#[test]
fn every_bound_is_taken_as_written() {
    let Some(py) = tools() else { return };
    let dir = crate::common::temp_dir("python-bounds");
    let printed = python(&py, "python_bounds.py", &[], &dir);
    let checked: usize = printed
        .lines()
        .find_map(|l| l.strip_prefix("RESULT "))
        .expect("the script's result")
        .parse()
        .unwrap();
    assert!(checked >= 30, "{checked} bounds");
}

/// The maps of `planet maps` read back by Pillow at the bit depths maps.json declares
/// (8-bit grey and RGB, 16-bit grey, 32-bit float TIFF), and `maps` gives the same samples
/// as numpy arrays, with the same sidecar: an equirectangular map with every layer of the
/// `night` preset and float heights, and a cube map.
#[test]
fn maps_read_back_by_pillow_and_as_numpy_arrays() {
    let Some(_) = need(Tool::PythonPackage) else {
        return;
    };
    let Some(py) = need(Tool::PillowPython) else {
        return;
    };
    for (name, args, tail) in [
        (
            "python-maps-equirect",
            &["--preset", "night", "--size", "96", "--float32"][..],
            &["96", "equirect", "float32"][..],
        ),
        (
            "python-maps-cube",
            &["--layout", "cube", "--size", "32"][..],
            &["32", "cube"][..],
        ),
    ] {
        let dir = crate::common::maps_into(name, args);
        let mut script_args = vec![dir.to_str().unwrap()];
        script_args.extend_from_slice(tail);
        let printed = python(&py, "python_maps.py", &script_args, &dir);
        print!("{printed}");
        assert!(printed.contains("ok "), "{printed}");
    }
}
