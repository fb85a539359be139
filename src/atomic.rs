//! Writing a set of files so that it either replaces the old set whole or leaves it whole,
//! also across a crash: the commit protocol of a write-ahead journal (roll forward), with
//! an in-process rollback for a rename that fails.
//!
//! 1. Each file is written completely to a temporary name in its own folder
//!    (`.NAME.tmpPID`) and fsynced. A failure here removes the temporaries: nothing else
//!    was touched.
//! 2. Each file that will be replaced is hard-linked to a backup (`.NAME.oldPID`).
//! 3. A journal (`.little-planet-commit.PID`, in the first file's folder) lists the
//!    renames; it is written to a temporary name, fsynced and renamed into place, and the
//!    folders are fsynced. From here on the new set is committed.
//! 4. The temporaries are renamed over their targets (a rename within a folder is atomic
//!    on POSIX file systems) and the folders fsynced. If a rename fails, the renames done
//!    so far are undone from the backups, and the old set is back.
//! 5. The journal and the backups are removed, and the folders fsynced again.
//!
//! A process killed (SIGKILL, power loss) before step 3 leaves the old set whole, with
//! stray temporaries; killed after it, a set whose renames the journal still lists.
//! `recover`, which [`prepare_dir`] runs before every export into a folder, completes
//! such a commit (roll forward) and removes the strays of dead processes, so the next
//! look at the folder through `planet` finds the old set or the new one, never a mix.
//! Ctrl-C removes the temporaries at once ([`remove_pending`]).
//!
//! The test hook `LITTLE_PLANET_KILL_AT=N` makes the process kill itself with SIGKILL at
//! the N-th step of a commit (`tests/suite/atomic.rs` kills at every step).

use crate::error::ExportError;
use std::borrow::Cow;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// What a file of a set holds: written in order into its temporary. Pieces of bytes
/// (`Vec<Cow<[u8]>>`), or a generator that makes its bytes as it writes them (an
/// animation's frames, built batch by batch, so memory holds a batch, not the file).
pub trait Contents: Sync {
    fn write_to(&self, out: &mut dyn Write) -> io::Result<()>;
}

impl Contents for Vec<Cow<'_, [u8]>> {
    fn write_to(&self, out: &mut dyn Write) -> io::Result<()> {
        for p in self {
            out.write_all(p)?;
        }
        Ok(())
    }
}

/// One file of a set: where it goes and what it holds.
pub type SetFile<'a> = (PathBuf, &'a dyn Contents);

const JOURNAL: &str = ".little-planet-commit.";

fn hidden(path: &Path, tag: &str, pid: u32) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{tag}{pid}"))
}

/// The temporary name of `path` while it is being written.
fn temp_path(path: &Path) -> PathBuf {
    hidden(path, "tmp", std::process::id())
}

/// The backup of `path`'s old contents during a commit.
fn backup_path(path: &Path) -> PathBuf {
    hidden(path, "old", std::process::id())
}

/// The folder `path` is in (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    path.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// Checks that `dir` is, or can be made, a folder this process can write in, and
/// completes or cleans up any commit a killed process left there (`recover`).
pub fn prepare_dir(dir: &Path) -> Result<(), ExportError> {
    let err = |reason: String| ExportError::OutDir {
        path: dir.to_path_buf(),
        reason,
    };
    if dir.exists() && !dir.is_dir() {
        return Err(err("is a file, not a folder".into()));
    }
    fs::create_dir_all(dir).map_err(|e| err(format!("cannot be created: {e}")))?;
    let probe = dir.join(format!(".little-planet-probe{}", std::process::id()));
    fs::File::create(&probe).map_err(|e| err(format!("is not writable: {e}")))?;
    let _ = fs::remove_file(&probe);
    recover(dir).map_err(|e| err(format!("an interrupted export could not be completed: {e}")))
}

/// [`prepare_dir`] for the folder a file will be written into.
pub fn prepare_file(path: &Path) -> Result<(), ExportError> {
    prepare_dir(folder_of(path))
}

/// Writes one file atomically.
pub fn write_file(path: &Path, bytes: Vec<u8>) -> Result<(), ExportError> {
    write_set(&[(path.to_path_buf(), &vec![Cow::Owned(bytes)])])
}

/// Writes every file of `files` as one set: all are replaced, or none is.
pub fn write_set(files: &[SetFile<'_>]) -> Result<(), ExportError> {
    let paths: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
    let temps: Vec<PathBuf> = paths.iter().map(|p| temp_path(p)).collect();
    // 1. Temporaries, complete and on disk.
    for ((path, parts), tmp) in files.iter().zip(&temps) {
        register(tmp);
        if let Err(e) = write_synced(tmp, *parts) {
            return Err(fail(path, e, &temps));
        }
        checkpoint();
    }
    commit(&paths, &temps)
}

/// Writes the files `paths` as one set, as [`write_set`] does, but all at once: `fill`
/// gets a writer for each (in order) and writes them side by side, so that a file made
/// band by band for several files at a time (the texture maps) is never held whole.
/// An error of `fill` (the index of the file, and why) leaves the old set.
pub fn write_streamed(
    paths: &[PathBuf],
    fill: impl FnOnce(&mut [io::BufWriter<fs::File>]) -> Result<(), (usize, io::Error)>,
) -> Result<(), ExportError> {
    let temps: Vec<PathBuf> = paths.iter().map(|p| temp_path(p)).collect();
    let mut writers = Vec::with_capacity(paths.len());
    for (path, tmp) in paths.iter().zip(&temps) {
        register(tmp);
        match fs::File::create(tmp) {
            Ok(f) => writers.push(io::BufWriter::with_capacity(1 << 20, f)),
            Err(e) => return Err(fail(path, e, &temps)),
        }
    }
    if let Err((k, e)) = fill(&mut writers) {
        return Err(fail(&paths[k], e, &temps));
    }
    for (k, w) in writers.into_iter().enumerate() {
        let synced = w
            .into_inner()
            .map_err(|e| e.into_error())
            .and_then(|f| f.sync_all());
        if let Err(e) = synced {
            return Err(fail(&paths[k], e, &temps));
        }
        checkpoint();
    }
    commit(paths, &temps)
}

/// Removes the temporaries of a failed set and names the file that failed.
fn fail(path: &Path, source: io::Error, temps: &[PathBuf]) -> ExportError {
    for t in temps {
        let _ = fs::remove_file(t);
    }
    clear_pending();
    ExportError::Write {
        path: path.to_path_buf(),
        source,
    }
}

/// Steps 2 to 5: the temporaries `temps`, complete and on disk, become `paths`.
fn commit(paths: &[PathBuf], temps: &[PathBuf]) -> Result<(), ExportError> {
    let mut dirs: Vec<&Path> = paths.iter().map(|p| folder_of(p)).collect();
    dirs.dedup();
    // 2. Backups of the files being replaced.
    let backups = match backup_all(paths) {
        Ok(b) => b,
        Err((path, e)) => return Err(fail(&path, e, temps)),
    };
    // 3. The journal: the commit point.
    let journal = folder_of(&paths[0]).join(format!("{JOURNAL}{}", std::process::id()));
    let entries: Vec<(PathBuf, PathBuf)> = paths
        .iter()
        .zip(temps)
        .map(|(p, t)| (absolute(t), absolute(p)))
        .collect();
    if let Err(e) = write_journal(&journal, &entries).and_then(|_| sync_dirs(&dirs)) {
        remove_all(backups.iter().flatten());
        return Err(fail(&journal, e, temps));
    }
    // Committed: an interrupt must leave the temporaries for `recover` to rename.
    clear_pending();
    checkpoint();
    // 4. The renames; undone from the backups if one fails.
    if let Err((path, e)) = rename_all(paths, temps, &backups) {
        remove_all(backups.iter().flatten());
        let _ = fs::remove_file(&journal);
        let _ = sync_dirs(&dirs);
        return Err(fail(&path, e, temps));
    }
    let finish = sync_dirs(&dirs)
        .and_then(|_| fs::remove_file(&journal))
        .map(|_| remove_all(backups.iter().flatten()))
        .and_then(|_| sync_dirs(&dirs));
    checkpoint();
    // The new set is in place; a failure to tidy up leaves only hidden files.
    finish.map_err(|source| ExportError::Write {
        path: journal,
        source,
    })
}

/// Hard-links each file of `files` that exists to its backup name; on a failure removes
/// the backups made and names the file.
fn backup_all(files: &[PathBuf]) -> Result<Vec<Option<PathBuf>>, (PathBuf, io::Error)> {
    let mut backups: Vec<Option<PathBuf>> = Vec::with_capacity(files.len());
    for path in files {
        let backup = if path.is_file() {
            let b = backup_path(path);
            let _ = fs::remove_file(&b);
            if let Err(e) = fs::hard_link(path, &b).or_else(|_| fs::copy(path, &b).map(|_| ())) {
                remove_all(backups.iter().flatten());
                return Err((path.clone(), e));
            }
            Some(b)
        } else {
            None
        };
        backups.push(backup);
        checkpoint();
    }
    Ok(backups)
}

/// Renames each temporary over its file. If one fails, the renames done are undone (the
/// old file back from its backup, a new one removed) and the failing file is named.
fn rename_all(
    files: &[PathBuf],
    temps: &[PathBuf],
    backups: &[Option<PathBuf>],
) -> Result<(), (PathBuf, io::Error)> {
    for (k, (path, tmp)) in files.iter().zip(temps).enumerate() {
        if let Err(e) = fs::rename(tmp, path) {
            for (done, backup) in files[..k].iter().zip(backups) {
                let _ = match backup {
                    Some(b) => fs::rename(b, done),
                    None => fs::remove_file(done),
                };
            }
            return Err((path.clone(), e));
        }
        checkpoint();
    }
    Ok(())
}

/// Completes the commits that killed processes left in `dir` (every rename their journal
/// lists whose temporary is still there), then removes their temporaries, backups and
/// journals.
pub(crate) fn recover(dir: &Path) -> io::Result<()> {
    let mine = std::process::id();
    let mut strays = Vec::new();
    let mut journals = Vec::new();
    for entry in fs::read_dir(dir)? {
        let name = entry?.file_name().to_string_lossy().into_owned();
        let Some((kind, pid)) = stray(&name) else {
            continue;
        };
        if pid == mine || process_alive(pid) {
            continue;
        }
        match kind {
            Stray::Journal => journals.push(dir.join(&name)),
            Stray::File => strays.push(dir.join(&name)),
        }
    }
    for journal in &journals {
        let text = fs::read_to_string(journal)?;
        for line in text.lines() {
            let Some((tmp, path)) = line.split_once('\t') else {
                continue;
            };
            if Path::new(tmp).exists() {
                fs::rename(tmp, path)?;
            }
        }
        sync_dirs(&[dir])?;
        fs::remove_file(journal)?;
    }
    remove_all(strays.iter());
    if !journals.is_empty() || !strays.is_empty() {
        sync_dirs(&[dir])?;
    }
    Ok(())
}

/// What a hidden file of a commit is.
#[derive(Debug, PartialEq)]
enum Stray {
    Journal,
    /// A temporary or a backup.
    File,
}

/// The kind and process id of a commit's hidden file, if `name` is one.
fn stray(name: &str) -> Option<(Stray, u32)> {
    if let Some(pid) = name.strip_prefix(JOURNAL).and_then(|p| p.parse().ok()) {
        return Some((Stray::Journal, pid));
    }
    let (rest, tag) = name.strip_prefix('.')?.rsplit_once('.')?;
    let pid = tag
        .strip_prefix("tmp")
        .or_else(|| tag.strip_prefix("old"))?;
    let pid = pid.parse().ok().filter(|_| !rest.is_empty())?;
    Some((Stray::File, pid))
}

/// Whether process `pid` is running (where the system says; otherwise taken as not).
fn process_alive(pid: u32) -> bool {
    Path::new("/proc").join(pid.to_string()).exists()
}

fn absolute(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

fn write_synced(path: &Path, contents: &dyn Contents) -> io::Result<()> {
    let f = fs::File::create(path)?;
    let mut w = io::BufWriter::with_capacity(1 << 20, f);
    contents.write_to(&mut w)?;
    let f = w.into_inner().map_err(|e| e.into_error())?;
    f.sync_all()
}

fn write_journal(journal: &Path, entries: &[(PathBuf, PathBuf)]) -> io::Result<()> {
    let mut text = String::new();
    for (tmp, path) in entries {
        text.push_str(&format!("{}\t{}\n", tmp.display(), path.display()));
    }
    let tmp = temp_path(journal);
    write_synced(&tmp, &vec![Cow::Owned(text.into_bytes())])?;
    fs::rename(&tmp, journal)
}

/// fsyncs each folder, so that the renames in it are on disk.
fn sync_dirs(dirs: &[&Path]) -> io::Result<()> {
    for d in dirs {
        #[cfg(unix)]
        fs::File::open(d)?.sync_all()?;
        #[cfg(not(unix))]
        let _ = d;
    }
    Ok(())
}

fn remove_all<'a>(paths: impl Iterator<Item = &'a PathBuf>) {
    for p in paths {
        let _ = fs::remove_file(p);
    }
}

/// The test hook: the step of a commit at which to kill this process (`LITTLE_PLANET_KILL_AT`).
fn checkpoint() {
    static KILL_AT: std::sync::OnceLock<Option<usize>> = std::sync::OnceLock::new();
    static STEP: AtomicUsize = AtomicUsize::new(0);
    let Some(at) = *KILL_AT.get_or_init(|| {
        std::env::var("LITTLE_PLANET_KILL_AT")
            .ok()
            .and_then(|v| v.parse().ok())
    }) else {
        return;
    };
    if STEP.fetch_add(1, Ordering::SeqCst) + 1 == at {
        #[cfg(unix)]
        // SAFETY: kill(2) with this process's own id and a valid signal number.
        unsafe {
            libc::kill(libc::getpid(), libc::SIGKILL);
        }
        std::process::abort();
    }
}

/// Temporaries being written now, for [`remove_pending`].
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn register(tmp: &Path) {
    PENDING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(tmp.to_path_buf());
}

fn clear_pending() {
    PENDING.lock().unwrap_or_else(|e| e.into_inner()).clear();
}

/// Removes the temporaries of a commit that has not reached its journal: call it from an
/// interrupt handler. (Once the journal is written, the temporaries are already renamed
/// or about to be, and `recover` completes the set.)
pub fn remove_pending() {
    let pending = std::mem::take(&mut *PENDING.lock().unwrap_or_else(|e| e.into_inner()));
    for t in pending {
        let _ = fs::remove_file(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("lp-atomic-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    }

    #[test]
    fn a_failed_rename_restores_the_set() {
        let d = scratch("rollback");
        fs::write(d.join("a"), "old a").unwrap();
        fs::create_dir(d.join("b")).unwrap(); // a folder where the set's second file goes
        let new = vec![Cow::Borrowed(&b"new"[..])];
        let set: Vec<SetFile> = vec![(d.join("a"), &new), (d.join("b"), &new)];
        let err = write_set(&set).unwrap_err();
        assert!(err.to_string().contains("/b"), "{err}");
        assert_eq!(fs::read_to_string(d.join("a")).unwrap(), "old a");
        assert_eq!(
            names(&d),
            ["a", "b"],
            "no temporary, backup or journal is left"
        );
        // A new file of a failed set is removed again.
        let set: Vec<SetFile> = vec![(d.join("c"), &new), (d.join("b"), &new)];
        write_set(&set).unwrap_err();
        assert_eq!(names(&d), ["a", "b"]);
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_set_replaces_and_tidies_up() {
        let d = scratch("replace");
        fs::write(d.join("a"), "old a").unwrap();
        let (x, y) = (
            vec![Cow::Borrowed(&b"new a"[..])],
            vec![Cow::Borrowed(&b"new b"[..])],
        );
        write_set(&[(d.join("a"), &x), (d.join("b"), &y)]).unwrap();
        assert_eq!(fs::read_to_string(d.join("a")).unwrap(), "new a");
        assert_eq!(fs::read_to_string(d.join("b")).unwrap(), "new b");
        assert_eq!(names(&d), ["a", "b"]);
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn recovery_completes_a_journalled_commit() {
        let d = scratch("recover");
        // What a process (id 4000000000, not running) left after its commit point: one
        // rename done, one to do, a backup and a stray temporary of another set.
        fs::write(d.join("a"), "new a").unwrap();
        fs::write(d.join(".b.tmp4000000000"), "new b").unwrap();
        fs::write(d.join("b"), "old b").unwrap();
        fs::write(d.join(".b.old4000000000"), "old b").unwrap();
        fs::write(d.join(".c.tmp4000000001"), "half").unwrap();
        let journal = format!(
            "{}\t{}\n{}\t{}\n",
            absolute(&d.join(".a.tmp4000000000")).display(),
            absolute(&d.join("a")).display(),
            absolute(&d.join(".b.tmp4000000000")).display(),
            absolute(&d.join("b")).display()
        );
        fs::write(d.join(".little-planet-commit.4000000000"), journal).unwrap();
        prepare_dir(&d).unwrap();
        assert_eq!(fs::read_to_string(d.join("a")).unwrap(), "new a");
        assert_eq!(fs::read_to_string(d.join("b")).unwrap(), "new b");
        assert_eq!(names(&d), ["a", "b"]);
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn stray_names() {
        assert_eq!(stray(".planet.glb.tmp123"), Some((Stray::File, 123)));
        assert_eq!(stray(".planet.glb.old9"), Some((Stray::File, 9)));
        assert_eq!(
            stray(".little-planet-commit.42"),
            Some((Stray::Journal, 42))
        );
        assert_eq!(
            stray(".little-planet-commit.42.tmp42"),
            Some((Stray::File, 42))
        );
        assert_eq!(stray("planet.glb"), None);
        assert_eq!(stray(".gitkeep"), None);
        assert_eq!(stray(".x.tmp"), None);
        assert_eq!(stray(".tmp5"), None);
    }
}
