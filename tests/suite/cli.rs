//! `planet` as a user runs it: defaults, formats, regeneration from planet.toml, and bad
//! input (one clear message, a non-zero exit, no file written or changed).

#![allow(clippy::field_reassign_with_default)]

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::planet;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Every file below `dir` with its bytes, to show nothing changed.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(snapshot(&p));
            } else {
                out.push((p.clone(), std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn export_with_no_arguments_writes_the_default_planet_to_out() {
    let dir = common::temp_dir("cli-default");
    let o = planet(&dir, &["export"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let glb = std::fs::read(dir.join("out/planet.glb")).unwrap();
    let params = little_planet::Params::default();
    let want =
        little_planet::export::gltf::encode_glb_vec(&common::build(&params), &params).unwrap();
    assert!(glb == want, "out/planet.glb is the default planet");
    assert!(dir.join("out/planet.toml").is_file());
    // One summary line naming files, shells and the time taken.
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    for word in [
        "out/planet.glb",
        "ground",
        "water",
        "clouds",
        "atmosphere",
        "sun",
        " ms",
    ] {
        assert!(stdout.contains(word), "summary lacks {word}: {stdout}");
    }
    // Not a terminal: no progress bar on stderr.
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn format_all_writes_every_file_and_planet_toml_regenerates_it() {
    let dir = common::temp_dir("cli-all");
    let o = planet(
        &dir,
        &[
            "export",
            "--format",
            "all",
            "--segments",
            "32",
            "--set",
            "altitude=55",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "--quiet prints nothing");
    let names: Vec<String> = snapshot(&dir.join("out"))
        .iter()
        .map(|(p, _)| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    let mut want: Vec<String> = [
        "planet.glb",
        "planet.gltf",
        "planet.bin",
        "planet.usdc",
        "planet.toml",
    ]
    .map(String::from)
    .to_vec();
    // The shells of the default planet (the rings are off).
    let shells = little_planet::Params::default().shells();
    for s in shells.iter().filter(|s| s.in_obj()) {
        want.push(format!("{s}.obj"));
        want.push(format!("{s}.mtl"));
    }
    want.sort();
    let mut names_sorted = names.clone();
    names_sorted.sort();
    assert_eq!(names_sorted, want);

    let first = std::fs::read(dir.join("out/planet.glb")).unwrap();
    let o = planet(
        &dir,
        &[
            "export",
            "--config",
            "out/planet.toml",
            "--out",
            "again",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read(dir.join("again/planet.glb")).unwrap() == first,
        "planet.toml regenerates the export exactly"
    );
}

#[test]
fn params_lists_every_key_with_default_and_range() {
    let dir = common::temp_dir("cli-params");
    let o = planet(&dir, &["params"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for spec in little_planet::Params::specs() {
        assert!(text.contains(spec.key), "{} missing", spec.key);
        assert!(
            text.contains(&spec.range_text()),
            "{} range missing",
            spec.key
        );
    }
    for key in [
        "temperature",
        "humidity",
        "noise_offset",
        "segments",
        "sphere",
        "time",
        "seed",
    ] {
        assert!(text.contains(key));
    }
}

/// Runs a bad command in a folder holding an earlier export, and checks the message, the
/// exit status (2: input the user can correct) and that nothing changed.
fn rejects(name: &str, args: &[&str], expect: &[&str]) {
    rejects_with(2, name, args, expect)
}

/// [`rejects`] with exit status `code`: 1 for what is not the input's fault (a file that
/// cannot be read or written). The message is one line, or, for the errors clap finds
/// while parsing the command line, clap's usual block: the error, its details, a usage
/// line and the `--help` hint.
fn rejects_with(code: i32, name: &str, args: &[&str], expect: &[&str]) {
    let dir = common::temp_dir(name);
    let o = planet(&dir, &["export", "--segments", "16", "--quiet"]);
    assert!(o.status.success());
    std::fs::write(dir.join("bad.toml"), "altitude = 50\ncloud_limit = \"x\n").unwrap();
    std::fs::write(dir.join("afile"), "not a folder").unwrap();
    std::fs::write(dir.join("latin1.toml"), b"cloud_color = \"caf\xe9\"\n").unwrap();
    let before = snapshot(&dir);
    let o = planet(&dir, args);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
    let err = stderr(&o);
    let from_clap = err
        .trim_end()
        .ends_with("For more information, try '--help'.");
    if !from_clap {
        assert_eq!(err.trim_end().lines().count(), 1, "one message: {err}");
    }
    assert!(err.starts_with("error: "), "{err}");
    for e in expect {
        assert!(err.contains(e), "{args:?}: message lacks `{e}`: {err}");
    }
    assert!(snapshot(&dir) == before, "{args:?} changed files");
}

#[test]
fn bad_input_is_refused_with_one_clear_message() {
    rejects(
        "bad-key",
        &["export", "--set", "altitud=3"],
        &["unknown parameter `altitud`", "altitude"],
    );
    rejects(
        "bad-number",
        &["export", "--set", "altitude=high"],
        &["`altitude`", "`high`", "a number"],
    );
    rejects(
        "bad-nan",
        &["export", "--set", "altitude=NaN"],
        &["`altitude`", "finite"],
    );
    rejects(
        "bad-inf",
        &["export", "--set", "cloud_limit=inf"],
        &["`cloud_limit`", "finite"],
    );
    rejects(
        "bad-range",
        &["export", "--set", "pole_size=0.7"],
        &["`pole_size`", "0.7", "0 to 0.5"],
    );
    rejects(
        "bad-min",
        &["export", "--set", "sea_level=-60"],
        &["`sea_level`", "-60", "-50 to 1000"],
    );
    rejects(
        "bad-colour",
        &["export", "--set", "cloud_color=white"],
        &["`cloud_color`", "#rrggbb"],
    );
    rejects(
        "bad-sphere",
        &["export", "--sphere", "cube"],
        &["`sphere`", "uv, ico"],
    );
    rejects(
        "bad-normals",
        &["export", "--normals", "smooth"],
        &["`normals`", "analytic, average, flat"],
    );
    rejects(
        "bad-preset",
        &["export", "--preset", "mars"],
        &["'mars'", "default, poles, highlands"],
    );
    rejects("bad-set", &["export", "--set", "altitude"], &["KEY=VALUE"]);
    for (name, n) in [
        ("texture-0", "0"),
        ("texture-huge", "100000"),
        ("texture-odd", "1025"),
    ] {
        rejects(
            name,
            &["export", "--texture", n],
            &["`--texture`", n, "an even width from 16 to 16384"],
        );
    }
    rejects(
        "texture-ico",
        &["export", "--texture", "1024", "--sphere", "ico"],
        &["`--texture`", "UV sphere", "--sphere uv"],
    );
    rejects(
        "texture-flat",
        &["export", "--texture", "1024", "--normals", "flat"],
        &["`--texture`", "smooth mesh normals"],
    );
    for (name, v) in [
        ("animate-0", "0"),
        ("animate-neg", "-2"),
        ("animate-nan", "NaN"),
    ] {
        rejects(
            name,
            &["export", "--animate", v],
            &["`--animate`", "seconds above 0, at most 3600"],
        );
    }
    rejects(
        "animate-huge",
        &[
            "export",
            "--animate",
            "3600",
            "--fps",
            "240",
            "--segments",
            "2048",
        ],
        &[
            "`--animate`",
            "864001 frames of 2048 segments need about",
            "GiB",
            "is free",
        ],
    );
    rejects(
        "fps-0",
        &["export", "--animate", "2", "--fps", "0"],
        &["`--fps`", "1 to 240"],
    );
    rejects(
        "loop-alone",
        &["export", "--loop"],
        &["--loop", "--animate <SECONDS>"],
    );
    rejects(
        "blend-samples",
        &["export", "--format", "blend", "--samples", "0"],
        &["`--samples`", "1 to 65536"],
    );
    rejects(
        "bad-toml",
        &["export", "--config", "bad.toml"],
        &["bad.toml:2:", "TOML"],
    );
    // A config the user named that is no TOML text at all is theirs to correct too.
    rejects(
        "missing-config",
        &["export", "--config", "nope.toml"],
        &["config file nope.toml", "no such file", "TOML"],
    );
    rejects(
        "folder-config",
        &["export", "--config", "."],
        &["config file .", "is a folder", "TOML"],
    );
    rejects(
        "latin1-config",
        &["export", "--config", "latin1.toml"],
        &["config file latin1.toml", "not UTF-8", "byte 18"],
    );
    rejects(
        "too-large",
        &["export", "--segments", "60000"],
        &["`segments`", "60000", "GiB", "available", "at most"],
    );
    rejects_with(
        1,
        "out-is-file",
        &["export", "--out", "afile"],
        &["afile", "is a file"],
    );
    rejects_with(
        1,
        "out-unwritable",
        &["export", "--out", "/proc/little-planet"],
        &["/proc/little-planet", "cannot be created"],
    );
    rejects(
        "bad-format",
        &["export", "--format", "fbx"],
        &["fbx", "glb, gltf, obj, all, blend"],
    );
}

#[test]
fn a_failed_write_leaves_the_earlier_export() {
    // A folder where planet.glb should go: the rename fails after the other files were
    // written to temporaries; all of them are removed, nothing earlier changes.
    let dir = common::temp_dir("cli-failed-write");
    let o = planet(
        &dir,
        &["export", "--segments", "16", "--format", "obj", "--quiet"],
    );
    assert!(o.status.success());
    std::fs::create_dir_all(dir.join("out/planet.glb/blocker")).unwrap();
    let before = snapshot(&dir);
    let o = planet(
        &dir,
        &["export", "--segments", "20", "--format", "all", "--quiet"],
    );
    assert!(!o.status.success());
    assert!(stderr(&o).contains("planet.glb"), "{}", stderr(&o));
    assert!(
        snapshot(&dir) == before,
        "nothing changed, no temporary left"
    );
}

/// The same files on every instruction set this CPU has, and as every kernel variant
/// (`LITTLE_PLANET_KERNEL`) on the best one.
#[test]
fn exports_are_identical_on_every_instruction_set() {
    use little_planet::simd::Variant;
    let dir = common::temp_dir("cli-isa");
    let mut outputs = Vec::new();
    let isas = little_planet::simd::available();
    assert!(isas.contains(&little_planet::simd::Isa::Baseline));
    let runs: Vec<(&str, Option<Variant>)> = isas
        .iter()
        .map(|i| (i.target_name(), None))
        .chain(Variant::ALL.map(|v| (isas[0].target_name(), Some(v))))
        .collect();
    for (k, &(isa, variant)) in runs.iter().enumerate() {
        let out = format!("run{k}");
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_planet"));
        cmd.current_dir(&dir).env("LITTLE_PLANET_ISA", isa);
        if let Some(v) = variant {
            cmd.env("LITTLE_PLANET_KERNEL", v.name());
        }
        let o = cmd
            .args([
                "export",
                "--segments",
                "64",
                "--format",
                "all",
                // The craters' lanes too: each lane finds its craters apart.
                "--set",
                "craters=400",
                "--out",
                &out,
            ])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        // The summary line names the instruction set the export ran on.
        let summary = String::from_utf8_lossy(&o.stdout);
        assert!(
            summary.trim_end().ends_with(&format!(" on {isa}")),
            "LITTLE_PLANET_ISA={isa} ran elsewhere: {summary}"
        );
        let files: Vec<Vec<u8>> = snapshot(&dir.join(&out))
            .into_iter()
            .map(|(_, b)| b)
            .collect();
        outputs.push(files);
    }
    for (run, files) in runs.iter().zip(&outputs) {
        assert!(
            *files == outputs[0],
            "the export on {run:?} differs from {:?}'s",
            runs[0]
        );
    }
}

#[test]
fn readme_documents_every_parameter_as_planet_params_does() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        readme.contains(&little_planet::params::params_markdown()),
        "README.md's parameter table is stale: paste `planet params --markdown`"
    );
    assert!(readme.starts_with("# little-planet\n\n```sh\ncargo run --release -- export"));
    assert!(readme.contains("bash tests/run.sh"));
}

/// Every bound of the table passes `--set` as written (all lower bounds in one planet,
/// all upper ones in another, at few segments), and the nearest `f32` beyond a bound is
/// refused with the table's message. `surface_intensity=0.1` was refused before.
#[test]
fn every_bound_passes_set_as_written() {
    for (name, pick) in [("lower", 0usize), ("upper", 1)] {
        let mut args = vec!["export".to_string(), "--quiet".into()];
        for spec in little_planet::Params::specs() {
            let Some((lo, hi)) = spec.range else { continue };
            let bound = [lo, hi][pick];
            // The largest sphere would not fit in memory: its bound is the memory check's.
            let value = if spec.key == "segments" && pick == 1 {
                8.0
            } else {
                bound
            };
            args.extend(["--set".into(), format!("{}={value}", spec.key)]);
        }
        let dir = common::temp_dir(&format!("bounds-{name}"));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = planet(&dir, &args);
        assert!(o.status.success(), "{name} bounds: {}", stderr(&o));
        let mut p = little_planet::Params::default();
        let toml = std::fs::read_to_string(dir.join("out/planet.toml")).unwrap();
        p.apply_toml(&toml, "planet.toml").unwrap();
        assert_eq!(p.surface_intensity, [0.0, 0.1][pick], "{toml}");
    }
    rejects(
        "bounds-beyond",
        &["export", "--set", "surface_intensity=0.10000001"],
        &["parameter `surface_intensity` = `0.10000001` is not allowed: expected 0 to 0.1"],
    );
}
