//! `planet render`, `planet compare` and `planet view` as a user runs them: on lavapipe in
//! CI (tests/run.sh installs it and Xvfb), any GPU elsewhere; without one, skipped by the
//! tools' policy (`tools.rs`).

#![cfg(feature = "gpu")]

use crate::common;

use little_planet::render::RgbaImage;
use std::path::Path;
use std::process::{Command, Output};

use common::planet;

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("render-size");
    // Without a session runtime folder, as on a headless machine: Mesa's Wayland probe
    // must not complain.
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_planet"))
        .current_dir(&dir)
        .args(["render", "--size", "320x200", "--shading", "split"])
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .unwrap();
    assert!(
        o.stderr.is_empty(),
        "render printed to stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("rendered out/planet.png (320x200, split shading, analytic normals"),
        "{}",
        text(&o)
    );
    assert!(!text(&o).contains("warning"), "{}", text(&o));
    let img = RgbaImage::read_png(&dir.join("out/planet.png")).unwrap();
    assert_eq!((img.width, img.height), (320, 200));
    // The planet is in the middle, space in the corner.
    let c = img.get(160 + 20, 100 - 10);
    assert!(c[0] as u32 + c[1] as u32 + c[2] as u32 > 30, "{c:?}");
    assert_eq!(&img.get(2, 2)[..3], &[0, 0, 0]);
}

/// `--normals cpu|dfdx|split`, the shading's old spelling, still works for one release,
/// with a warning; `--normals` otherwise picks the mesh normals, as on export.
#[test]
fn render_takes_the_old_spelling_with_a_warning() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("render-old-spelling");
    let small = ["render", "--size", "64x64", "--segments", "32", "--normals"];
    for (normals, summary, warning) in [
        ("dfdx", "dfdx shading, analytic normals", true),
        ("flat", "cpu shading, flat normals", false),
    ] {
        let o = planet(&dir, &[&small[..], &[normals]].concat());
        assert!(o.status.success(), "{}", text(&o));
        assert!(text(&o).contains(summary), "{}", text(&o));
        let err = String::from_utf8_lossy(&o.stderr);
        let deprecated = format!(
            "warning: `--normals {normals}` is deprecated: --normals now picks the mesh \
             normals (analytic, average, flat); use `--shading {normals}`"
        );
        assert_eq!(err.contains(&deprecated), warning, "{err}");
        assert_eq!(err.contains("warning"), warning, "{err}");
    }
    // `--time` was seconds beside the parameter `time` in tau: now `--seconds`.
    let o = planet(
        &dir,
        &[
            "render",
            "--size",
            "64x64",
            "--segments",
            "32",
            "--time",
            "0.5",
        ],
    );
    assert!(o.status.success(), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("warning: `--time` is deprecated"), "{err}");
    assert!(err.contains("use `--seconds T`"), "{err}");
}

#[test]
fn render_rejects_bad_options_and_writes_nothing() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("render-bad");
    for (args, needle) in [
        (
            vec!["--shading", "phong"],
            "`--shading` = `phong` is not allowed: expected one of cpu, dfdx, split, pixel",
        ),
        (
            vec!["--normals", "phong"],
            "`normals` = `phong` is not allowed: expected one of analytic, average, flat",
        ),
        (
            vec!["--size", "10x10"],
            "`--size` = `10x10` is not allowed: expected WxH",
        ),
        (vec!["--size", "big"], "`--size` = `big`"),
        (
            vec!["--pitch", "95"],
            "`--pitch` = `95` is not allowed: expected -89.9 to 89.9",
        ),
        (vec!["--seconds", "nan"], "`time`"),
        (vec!["--set", "altitude=-1"], "`altitude`"),
    ] {
        let mut a = vec!["render"];
        a.extend(&args);
        let o = planet(&dir, &a);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert_eq!(err.matches("error:").count(), 1, "one message: {err}");
        assert!(!dir.join("out/planet.png").exists());
    }
}

#[test]
fn compare_prints_and_writes_the_numbers() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("compare");
    let o = planet(
        &dir,
        &["compare", "--size", "384x384", "--json", "out/compare.json"],
    );
    assert!(o.status.success(), "{}", text(&o));
    let out = text(&o);
    assert!(out.contains("faceting") && out.contains("compared cpu, dfdx and pixel normals"));
    let img = RgbaImage::read_png(&dir.join("out/compare.png")).unwrap();
    assert_eq!((img.width, img.height), (384 * 3 + 8, 384));
    let j: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("out/compare.json")).unwrap()).unwrap();
    let f = |m: &str| j["modes"][m]["faceting"].as_f64().unwrap();
    assert!(
        f("dfdx") > 0.8 && f("cpu") < 0.3 && f("split") > f("cpu"),
        "{j}"
    );
    for m in ["cpu", "dfdx", "split"] {
        let mean = j["modes"][m]["mean_error_deg"].as_f64().unwrap();
        let p95 = j["modes"][m]["p95_error_deg"].as_f64().unwrap();
        assert!(mean > 0.0 && p95 >= mean, "{m}: {mean} {p95}");
    }
}

fn xvfb_view(xvfb_run: &Path, dir: &Path, frames: &str, shot: &str) -> Output {
    Command::new(xvfb_run)
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(env!("CARGO_BIN_EXE_planet"))
        .args(["view", "--frames", frames, "--screenshot", shot])
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn viewer_renders_animates_and_writes_a_screenshot_under_xvfb() {
    let Some(_) = common::gpu() else { return };
    let Some(xvfb_run) = common::need(common::Tool::XvfbRun) else {
        return;
    };
    let dir = common::temp_dir("viewer");
    let early = xvfb_view(&xvfb_run, &dir, "2", "early.png");
    assert!(early.status.success(), "{}", text(&early));
    let late = xvfb_view(&xvfb_run, &dir, "16", "late.png");
    assert!(late.status.success(), "{}", text(&late));
    assert!(
        text(&late).contains("rendered 16 frames"),
        "{}",
        text(&late)
    );
    let (a, b) = (
        RgbaImage::read_png(&dir.join("early.png")).unwrap(),
        RgbaImage::read_png(&dir.join("late.png")).unwrap(),
    );
    assert_eq!((a.width, a.height), (1280, 800));
    // The panel on the left has text; the planet sits in the middle of the area right of it.
    let panel_bright = (0..300)
        .flat_map(|x| (0..200).map(move |y| (x, y)))
        .filter(|&(x, y)| a.get(x, y)[0] > 150)
        .count();
    assert!(panel_bright > 100, "panel text");
    let centre = b.get(800 + 30, 400 - 20);
    assert!(
        centre.iter().take(3).map(|&c| c as u32).sum::<u32>() > 30,
        "{centre:?}"
    );
    // Water and clouds moved between the two runs (seconds apart in animation time).
    let moved = (400..1280)
        .flat_map(|x| (100..700).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let (p, q) = (a.get(x, y), b.get(x, y));
            (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 8)
        })
        .count();
    assert!(
        moved > 500,
        "only {moved} pixels changed: the planet did not animate"
    );
}

#[test]
fn view_rejects_bad_options() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("view-bad");
    for (args, needle) in [
        (vec!["--shading", "x"], "`--shading` = `x` is not allowed"),
        (vec!["--normals", "x"], "`normals` = `x` is not allowed"),
        (vec!["--size", "1x1"], "`--size` = `1x1` is not allowed"),
        (
            vec!["--frames", "0"],
            "`--frames` = `0` is not allowed: expected at least 1",
        ),
    ] {
        let mut a = vec!["view"];
        a.extend(&args);
        let o = planet(&dir, &a);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(needle), "{args:?}: {}", text(&o));
    }
}

/// `planet render --figure N`: the figure's frame and size, into out/figure-N.png; a bad
/// figure number or scale is refused with nothing written.
#[test]
fn render_figure_writes_the_figures_frame() {
    let Some(_) = common::gpu() else { return };
    let dir = common::temp_dir("render-figure");
    let o = planet(&dir, &["render", "--figure", "4", "--scale", "0.25"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("rendered Figure 4 (the default settings)"),
        "{}",
        text(&o)
    );
    let img = RgbaImage::read_png(&dir.join("out/figure-4.png")).unwrap();
    let f = little_planet::render::figures::figure(4).unwrap();
    let want = (
        (f.canvas.2 as f32 * 0.25).round() as u32,
        (f.canvas.3 as f32 * 0.25).round() as u32,
    );
    assert_eq!((img.width, img.height), want);
    for (args, needle) in [
        (
            vec!["--figure", "6"],
            "`--figure` = `6` is not allowed: expected 1 to 5",
        ),
        (
            vec!["--figure", "2", "--scale", "9"],
            "`--scale` = `9` is not allowed: expected 0.1 to 2",
        ),
    ] {
        let mut a = vec!["render"];
        a.extend(&args);
        a.extend(["--out", "bad.png"]);
        let o = planet(&dir, &a);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(needle), "{args:?}: {}", text(&o));
        assert!(!dir.join("bad.png").exists());
    }
}
