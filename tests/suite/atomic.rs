//! An export killed with SIGKILL at every step of its commit leaves, once the folder is
//! next prepared (as every `planet` command writing there does), either the old set whole
//! or the new set complete, and no hidden file behind (`src/atomic.rs`).

use crate::common;

use std::collections::BTreeMap;
use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::Command;

/// Every file in `dir` by name, with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect()
}

/// `planet` with `args` (a small planet's files) and `seed` into `dir`; `kill_at` makes it
/// kill itself at that step of the commit.
fn export(
    args: &[&str],
    dir: &Path,
    seed: &str,
    kill_at: Option<usize>,
) -> std::process::ExitStatus {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_planet"));
    cmd.args(args)
        .args(["-q", "--seed", seed])
        .arg("--out")
        .arg(dir);
    if let Some(k) = kill_at {
        cmd.env("LITTLE_PLANET_KILL_AT", k.to_string());
    }
    cmd.status().unwrap()
}

#[test]
fn a_killed_export_leaves_the_old_set_or_the_new_one() {
    killed_at_every_step(
        "atomic-kill",
        &["export", "--format", "all", "--segments", "24"],
    );
}

/// `planet maps` commits its streamed files the same way.
#[test]
fn killed_maps_leave_the_old_set_or_the_new_one() {
    killed_at_every_step(
        "atomic-kill-maps",
        &["maps", "--size", "32", "--layers", "height,albedo"],
    );
}

/// Runs `planet args` over an older set, killed at each step of its commit in turn, and
/// finds after each the old set whole or the new one.
fn killed_at_every_step(name: &str, args: &[&str]) {
    let root = common::temp_dir(name);
    let export = |dir: &Path, seed: &str, kill: Option<usize>| export(args, dir, seed, kill);
    let (old_dir, new_dir) = (root.join("old"), root.join("new"));
    assert!(export(&old_dir, "0", None).success());
    assert!(export(&new_dir, "5", None).success());
    let (old, new) = (files(&old_dir), files(&new_dir));
    assert_eq!(
        old.keys().collect::<Vec<_>>(),
        new.keys().collect::<Vec<_>>()
    );
    assert_ne!(old, new);

    let (mut saw_old, mut saw_new) = (0, 0);
    let mut step = 1;
    loop {
        let dir = root.join(format!("kill-{step}"));
        std::fs::create_dir_all(&dir).unwrap();
        for (name, bytes) in &old {
            std::fs::write(dir.join(name), bytes).unwrap();
        }
        let status = export(&dir, "5", Some(step));
        if status.success() {
            // Past the last step: the commit ran to the end.
            assert_eq!(files(&dir), new);
            break;
        }
        assert_eq!(
            status.signal(),
            Some(9),
            "step {step}: not killed: {status}"
        );
        little_planet::atomic::prepare_dir(&dir).unwrap();
        let after = files(&dir);
        if after == old {
            saw_old += 1;
        } else {
            assert_eq!(after, new, "step {step}: a mix of the two sets");
            saw_new += 1;
        }
        step += 1;
        assert!(step < 200, "the commit never finished");
    }
    // N files: a temporary and a backup each, the journal, N renames, the tidy-up.
    let count = old.len();
    assert!(
        saw_old >= 2 * count && saw_new >= count,
        "old {saw_old}, new {saw_new}"
    );
    let _ = std::fs::remove_dir_all(&root);
}
