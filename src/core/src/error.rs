//! The parameters' error. It names what is wrong and what is allowed.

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
    #[error(
        "config file {path}: {reason}; expected a UTF-8 TOML file of parameters (`planet params` lists them)"
    )]
    ConfigFile { path: String, reason: String },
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
pub fn one_line(text: String) -> String {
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
