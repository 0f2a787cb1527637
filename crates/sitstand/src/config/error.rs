//! Errors in a scenario: each names the offending key and what is allowed.

use thiserror::Error;

use crate::csv_format::readable;

/// A scenario that cannot be used. The CLI exits with code 2 on any of these.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// The file cannot be read: missing, not a regular file, too large, not text
    /// ([`crate::input::read_text`]); `message` says which, naming the file.
    #[error("{message}")]
    Io { path: String, message: String },

    #[error(
        "configuration '{source_name}' is not valid TOML or does not fit the scenario: {message}"
    )]
    Parse {
        source_name: String,
        message: String,
    },

    #[error("unknown configuration key '{key}'; allowed here: {}", allowed.join(", "))]
    UnknownKey { key: String, allowed: Vec<String> },

    #[error("configuration key '{key}' must be {expected}, found {found}")]
    TypeMismatch {
        key: String,
        expected: String,
        found: String,
    },

    #[error("configuration key '{key}' = {} is not a finite number; allowed: {allowed}", readable(*value))]
    NonFinite {
        key: String,
        value: f64,
        allowed: String,
    },

    #[error("configuration key '{key}' = {} is out of range; allowed: {allowed}", readable(*value))]
    OutOfRange {
        key: String,
        value: f64,
        allowed: String,
    },

    #[error("configuration keys '{min_key}' = {} and '{max_key}' = {}: the minimum exceeds the maximum", readable(*min), readable(*max))]
    MinAboveMax {
        min_key: String,
        min: f64,
        max_key: String,
        max: f64,
    },

    #[error("configuration key '{key}': {message}")]
    Invalid { key: String, message: String },

    /// Values that are each within range but impossible together; `key` is the one that differs
    /// from the embedded default (the likely culprit), `with` the others involved.
    #[error("configuration key '{key}' = {}{}: {message}", readable(*value), with_text(with))]
    Relation {
        key: String,
        value: f64,
        with: Vec<(String, f64)>,
        message: String,
    },
}

fn with_text(with: &[(String, f64)]) -> String {
    if with.is_empty() {
        String::new()
    } else {
        format!(
            " (with {})",
            with.iter()
                .map(|(k, v)| format!("'{k}' = {}", readable(*v)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}
