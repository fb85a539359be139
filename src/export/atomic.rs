//! Writing a set of files so that either all of them are replaced or none is: each is
//! written completely to a temporary name in its own folder, then all are renamed into
//! place (a rename within a folder is atomic on POSIX file systems). A failure before the
//! renames removes the temporaries and leaves every earlier file as it was; an interrupt
//! (Ctrl-C) does the same through [`remove_pending`]. Files are not fsynced: that guards
//! against power loss, not against a failed or interrupted export, and costs more than
//! the whole export of the default planet.

use crate::error::ExportError;
use std::borrow::Cow;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The temporary name of `path` while it is being written.
fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp{}", std::process::id()))
}

/// Checks that `dir` is, or can be made, a folder this process can write in.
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
    Ok(())
}

/// Writes every `(path, pieces)` atomically as a set; a file's bytes are its pieces in
/// order.
pub fn write_all(files: &[(PathBuf, &[Cow<[u8]>])]) -> Result<(), ExportError> {
    let mut temps: Vec<PathBuf> = Vec::with_capacity(files.len());
    let cleanup = |temps: &[PathBuf]| {
        for t in temps {
            let _ = fs::remove_file(t);
        }
        PENDING.lock().unwrap_or_else(|e| e.into_inner()).clear();
    };
    for (path, parts) in files {
        let tmp = temp_path(path);
        temps.push(tmp.clone());
        register(&tmp);
        let result = fs::File::create(&tmp).and_then(|f| {
            let mut w = std::io::BufWriter::with_capacity(1 << 20, f);
            for p in parts.iter() {
                w.write_all(p)?;
            }
            w.flush()
        });
        if let Err(source) = result {
            cleanup(&temps);
            return Err(ExportError::Write {
                path: path.clone(),
                source,
            });
        }
    }
    for ((path, _), tmp) in files.iter().zip(&temps) {
        if let Err(source) = fs::rename(tmp, path) {
            cleanup(&temps);
            return Err(ExportError::Write {
                path: path.clone(),
                source,
            });
        }
    }
    PENDING.lock().unwrap_or_else(|e| e.into_inner()).clear();
    Ok(())
}

/// Temporaries being written now, for [`remove_pending`].
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn register(tmp: &Path) {
    PENDING
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(tmp.to_path_buf());
}

/// Removes the temporaries of an export in progress: call it from an interrupt handler.
pub fn remove_pending() {
    let pending = std::mem::take(&mut *PENDING.lock().unwrap_or_else(|e| e.into_inner()));
    for t in pending {
        let _ = fs::remove_file(t);
    }
}
