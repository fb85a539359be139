//! The GitHub workflows (`.github/workflows`), which cannot run here: each is valid against
//! GitHub's workflow schema (check-jsonschema's vendored copy), and they say what the
//! scripts say: release.yml builds with src/python/dist.sh, and no workflow spells a pin
//! that `.ci/env.sh` holds, or a runner image GitHub has retired.

use crate::common::{Tool, need};
use std::path::{Path, PathBuf};
use std::process::Command;

fn workflows() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(".github/workflows");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yml"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_workflow_is_valid_against_githubs_schema() {
    let Some(python) = need(Tool::WorkflowSchema) else {
        return;
    };
    let files = workflows();
    let names: Vec<_> = files.iter().filter_map(|p| p.file_name()).collect();
    for want in ["ci.yml", "pages.yml", "release.yml"] {
        assert!(names.iter().any(|n| *n == want), "{want} in {names:?}");
    }
    let o = Command::new(python)
        .args([
            "-m",
            "check_jsonschema",
            "--builtin-schema",
            "vendor.github-workflows",
        ])
        .args(&files)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn the_workflows_run_the_scripts_with_their_pins() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |name: &str| std::fs::read_to_string(root.join(name)).unwrap();
    let (ci, release, pages) = (
        read(".github/workflows/ci.yml"),
        read(".github/workflows/release.yml"),
        read(".github/workflows/pages.yml"),
    );
    assert!(
        ci.contains("run: bash tests/run.sh"),
        "ci.yml runs the test command"
    );
    assert!(
        ci.contains("--no-default-features"),
        "ci.yml tests the core alone"
    );
    assert!(
        release.contains("run: bash src/python/dist.sh"),
        "release.yml builds with dist.sh"
    );
    assert!(
        pages.contains("run: bash src/web/build.sh"),
        "pages.yml builds the site"
    );
    let env = read(".ci/env.sh");
    let pins: Vec<(&str, &str)> = env
        .lines()
        .filter_map(|l| l.strip_prefix("LP_")?.split_once('='))
        .map(|(k, v)| (k, v.split_whitespace().next().unwrap()))
        .collect();
    assert!(pins.len() >= 5, "{pins:?}");
    for file in workflows() {
        let text = std::fs::read_to_string(&file).unwrap();
        for (name, version) in &pins {
            assert!(
                !text.contains(&format!("=={version}")),
                "{}: spells {name}'s pin {version}; read it from .ci/env.sh",
                file.display()
            );
        }
        for retired in ["macos-12", "macos-13", "ubuntu-20.04", "windows-2019"] {
            assert!(
                !text.contains(retired),
                "{}: {retired} is retired",
                file.display()
            );
        }
    }
}
