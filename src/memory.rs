//! How much memory a planet's meshes need, checked before any is built.

use crate::ParamError;
use crate::params::Params;

/// Bytes one base-sphere vertex costs at peak, over all shells: the displaced mesh
/// (position, normal, colour, texcoord, 44 bytes), its share of the indices (2 triangles,
/// 24 bytes), the scratch of normal computation and the encoded export (about as much
/// again), for ground, water, clouds and atmosphere. Deliberately on the safe side: a
/// `.glb` export measured 290 bytes a vertex at peak (`tests/bench/scaling.sh`, 2048
/// segments); `--format all` and `--normals flat` need more.
pub(crate) const BYTES_PER_VERTEX: u64 = 4 * 2 * (44 + 24);

/// Vertices of the base sphere for `segments` (the UV sphere's count; ico is close).
pub(crate) fn base_vertices(segments: u32) -> u64 {
    let s = segments as u64 + 1;
    s * s
}

/// Estimated peak bytes for a planet with `segments`.
pub(crate) fn estimate_bytes(segments: u32) -> u64 {
    base_vertices(segments) * BYTES_PER_VERTEX
}

/// Memory available to this process: `MemAvailable` of /proc/meminfo where there is one;
/// on WebAssembly, half of the 32-bit address space (the module's heap grows into it, and
/// a page holds copies of what it shows).
pub(crate) fn available_bytes() -> Option<u64> {
    if cfg!(target_arch = "wasm32") {
        return Some(2 << 30);
    }
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Formats bytes as KiB/MiB/GiB.
pub(crate) fn human_bytes(b: u64) -> String {
    let b = b as f64;
    if b >= 1024.0 * 1024.0 * 1024.0 {
        format!("{:.1} GiB", b / (1024.0 * 1024.0 * 1024.0))
    } else if b >= 1024.0 * 1024.0 {
        format!("{:.1} MiB", b / (1024.0 * 1024.0))
    } else {
        format!("{:.1} KiB", b / 1024.0)
    }
}

/// Fails when the meshes for `params.segments` would not fit in the memory available now:
/// asked where a build is requested (the command line before any work, the viewer when
/// the base sphere changes), not by [`Params::validate`], so a `planet.toml` is valid or
/// not whatever machine reads it.
pub fn check(params: &Params) -> Result<(), ParamError> {
    let Some(available) = available_bytes() else {
        return Ok(());
    };
    let need = estimate_bytes(params.segments);
    if need <= available {
        return Ok(());
    }
    let max_vertices = available / BYTES_PER_VERTEX;
    let max_segments = ((max_vertices as f64).sqrt() as u32).saturating_sub(1);
    Err(ParamError::TooLarge {
        segments: params.segments,
        need: human_bytes(need),
        available: human_bytes(available),
        max_segments,
    })
}

/// Free disk bytes for writing into `dir` (or its nearest existing ancestor, for a folder
/// an export would create); `None` where the system cannot say.
pub(crate) fn free_disk_bytes(dir: &std::path::Path) -> Option<u64> {
    let mut d = dir;
    while !d.exists() {
        d = d.parent()?;
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let path = if d.as_os_str().is_empty() {
            std::ffi::CString::new(".").ok()?
        } else {
            std::ffi::CString::new(d.as_os_str().as_bytes()).ok()?
        };
        let mut st: libc::statvfs = unsafe { std::mem::zeroed() };
        // SAFETY: `path` is a NUL-terminated string and `st` a valid out-pointer.
        let rc = unsafe { libc::statvfs(path.as_ptr(), &mut st) };
        (rc == 0).then(|| st.f_bavail as u64 * st.f_frsize as u64)
    }
    #[cfg(not(unix))]
    {
        None
    }
}
