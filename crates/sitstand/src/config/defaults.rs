//! The embedded default scenario: its text, parsed once, and its values by dotted key.

use toml::{Table, Value};

/// The embedded default scenario (the paper's study), verbatim, with its comments.
pub const DEFAULT_TOML: &str = include_str!("default.toml");

pub(super) fn default_table() -> Table {
    static DEFAULT: std::sync::OnceLock<Table> = std::sync::OnceLock::new();
    DEFAULT
        .get_or_init(|| {
            DEFAULT_TOML
                .parse()
                .expect("the embedded default scenario is valid TOML")
        })
        .clone()
}

/// The embedded default's numeric value at a dotted key (`None` for another kind of value).
pub(crate) fn default_number(key: &str) -> Option<f64> {
    let table = default_table();
    let mut here = &table;
    let mut parts = key.split('.').peekable();
    while let Some(part) = parts.next() {
        let v = here.get(part)?;
        if parts.peek().is_none() {
            return match v {
                Value::Float(f) => Some(*f),
                Value::Integer(i) => Some(*i as f64),
                _ => None,
            };
        }
        here = v.as_table()?;
    }
    None
}
