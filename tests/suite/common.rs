//! Helpers shared by the integration tests (the suite's module `common`).
#![allow(dead_code)]
#![allow(clippy::field_reassign_with_default)]

use little_planet::{Params, Planet};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `planet` binary in `dir` with `args`.
pub fn planet(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_planet"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// A small planet that builds in milliseconds but has every feature (clouds, poles).
pub fn small_params() -> Params {
    let mut p = Params::default();
    p.segments = 48;
    p
}

/// The base sphere `params` builds on.
pub fn base_for(params: &Params) -> little_planet::sphere::BaseSphere {
    little_planet::sphere::BaseSphere::new(params.sphere, params.segments)
}

pub fn build(params: &Params) -> Planet {
    params.validate().unwrap();
    Planet::build(params, |_| {})
}

/// A fresh empty folder under the target directory for one test.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Angle between two vectors in degrees.
pub fn angle_deg(a: [f32; 3], b: [f32; 3]) -> f32 {
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let la = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let lb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    (d / (la * lb)).clamp(-1.0, 1.0).acos().to_degrees()
}

pub fn length(v: [f32; 3]) -> f32 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// `name` on PATH.
pub fn which(name: &str) -> Option<PathBuf> {
    std::env::var_os("PATH")?
        .to_str()?
        .split(':')
        .map(|d| Path::new(d).join(name))
        .find(|p| p.is_file())
}

/// Runs `planet export --quiet` with `args` into a fresh folder `name`, which it returns.
pub fn export_into(name: &str, args: &[&str]) -> PathBuf {
    let dir = temp_dir(name);
    let out = Command::new(env!("CARGO_BIN_EXE_planet"))
        .args(["export", "--quiet", "--out"])
        .arg(&dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "export failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir
}

/// Runs Blender in the background on `file` (or none) with a Python expression; its
/// output, stdout then stderr. Fails the test when Blender fails.
pub fn run_blender(blender: &Path, file: Option<&Path>, expr: &str) -> String {
    let mut cmd = Command::new(blender);
    cmd.args([
        "--background",
        "--factory-startup",
        "--python-exit-code",
        "1",
    ]);
    if let Some(f) = file {
        cmd.arg(f);
    }
    let out = cmd.args(["--python-expr", expr]).output().unwrap();
    let text = String::from_utf8_lossy(&[out.stdout, out.stderr].concat()).into_owned();
    assert!(out.status.success(), "Blender failed:\n{text}");
    text
}

/// The Khronos glTF-Validator (`tests/tools`) reports 0 errors and 0 warnings for each
/// of `files`.
pub fn validate(files: &[PathBuf]) {
    let tools = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/tools");
    assert!(
        tools.join("node_modules/gltf-validator").is_dir(),
        "glTF-Validator missing: run `npm ci --prefix tests/tools` (bash tests/run.sh does)"
    );
    let out = Command::new("node")
        .arg(tools.join("validate.mjs"))
        .args(files)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines.len(),
        files.len(),
        "validator output: {stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for line in lines {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        assert_eq!(v["errors"], 0, "{line}");
        assert_eq!(v["warnings"], 0, "{line}");
    }
    assert!(out.status.success());
}

/// The Blender the exporter would run (`blender` on PATH); without one the calling test
/// is skipped, unless `LITTLE_PLANET_REQUIRE_BLENDER` is set (`tests/run.sh`).
pub fn blender() -> Option<PathBuf> {
    match little_planet::export::blend::find_blender(None) {
        Ok(b) => Some(b),
        Err(e) if std::env::var_os("LITTLE_PLANET_REQUIRE_BLENDER").is_some() => {
            panic!("LITTLE_PLANET_REQUIRE_BLENDER is set: {e}")
        }
        Err(e) => {
            eprintln!("skipped: {e}");
            None
        }
    }
}

/// The one headless adapter the renderer's tests share (lavapipe in CI, any GPU elsewhere).
#[cfg(feature = "gpu")]
pub fn gpu() -> &'static little_planet::render::Gpu {
    static GPU: std::sync::OnceLock<little_planet::render::Gpu> = std::sync::OnceLock::new();
    GPU.get_or_init(|| {
        little_planet::render::Gpu::headless().unwrap_or_else(|e| {
            panic!("{e} (these tests need an adapter; tests/run.sh installs lavapipe)")
        })
    })
}
