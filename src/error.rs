//! The exports' and renders' errors. Each names what is wrong and what is allowed; the
//! parameters' is the core's [`ParamError`](crate::ParamError).

use std::path::PathBuf;

/// An export that could not be written. Nothing was changed on disk.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("output folder {}: {reason}", path.display())]
    OutDir { path: PathBuf, reason: String },
    #[error("cannot write {}: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{0}")]
    Format(String),
    /// Blender, for `--format blend`: missing, or it failed.
    #[error("{0}")]
    Blender(String),
}

/// A render that could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("no GPU adapter found ({reason}); to render, {hint}")]
    NoAdapter { reason: String, hint: &'static str },
    #[error("the GPU device failed: {0}")]
    Device(String),
    #[error("image size {width}x{height} is not allowed: expected WxH with each side 16 to {max}")]
    Size { width: u32, height: u32, max: u32 },
    #[error("cannot open a window: {0}")]
    Window(String),
}
