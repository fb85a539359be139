//! The library's errors. Each names what is wrong and what is allowed.

use std::path::PathBuf;

/// A parameter that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ParamError {
    #[error("unknown parameter `{key}`; known parameters: {known}")]
    UnknownKey { key: String, known: String },
    #[error("parameter `{key}` = `{value}` is not allowed: expected {allowed}")]
    Invalid {
        key: String,
        value: String,
        allowed: String,
    },
    #[error("unknown preset `{name}`; presets: {known}")]
    UnknownPreset { name: String, known: String },
    #[error("{file}:{line}:{col}: malformed TOML: {message}")]
    Toml {
        file: String,
        line: usize,
        col: usize,
        message: String,
    },
    #[error(
        "parameter `segments` = {segments} would need about {need} of memory for the meshes, \
         but only {available} is available; allowed: at most {max_segments} segments here"
    )]
    TooLarge {
        segments: u32,
        need: String,
        available: String,
        max_segments: u32,
    },
}

impl ParamError {
    /// `key` = `value` is not allowed; `allowed` says what is (the one constructor of
    /// [`ParamError::Invalid`], for parameters and command-line options alike).
    pub fn invalid(
        key: impl Into<String>,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        ParamError::Invalid {
            key: one_line(key.into()),
            value: one_line(value.to_string()),
            allowed: allowed.into(),
        }
    }
}

/// `text` on one line, as every message is: control characters (a newline inside a TOML
/// string, found by the fuzzer) written as escapes.
pub(crate) fn one_line(text: String) -> String {
    if !text.chars().any(char::is_control) {
        return text;
    }
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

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
