//! Helpers shared by the integration tests (the suite's module `common`).
#![allow(dead_code)]
#![allow(clippy::field_reassign_with_default)]

use little_planet::{Params, Planet};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

#[cfg(feature = "gpu")]
pub use crate::tools::gpu;
#[cfg(feature = "gpu")]
pub use crate::tools::run_blender;
pub use crate::tools::{Tool, need, run_blender_script, validate};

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

/// Runs `planet export --quiet` with `args` into a fresh folder `name`, which it returns.
pub fn export_into(name: &str, args: &[&str]) -> PathBuf {
    command_into("export", name, args)
}

/// Runs `planet maps --quiet` with `args` into a fresh folder `name`, which it returns.
pub fn maps_into(name: &str, args: &[&str]) -> PathBuf {
    command_into("maps", name, args)
}

/// Runs `planet COMMAND --quiet --out DIR` with `args`, DIR a fresh folder `name`; DIR.
fn command_into(command: &str, name: &str, args: &[&str]) -> PathBuf {
    let dir = temp_dir(name);
    let out = Command::new(env!("CARGO_BIN_EXE_planet"))
        .args([command, "--quiet", "--out"])
        .arg(&dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{command} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir
}

/// The Blender the exporter would run, under the tools' policy (`tools.rs`).
pub fn blender() -> Option<PathBuf> {
    need(Tool::Blender)
}

/// The loop the animation tests play: 0.5 s at 8 fps (5 frames, the last the first), 24
/// segments.
pub const SHORT_LOOP: [&str; 7] = [
    "--animate",
    "0.5",
    "--fps",
    "8",
    "--segments",
    "24",
    "--loop",
];
