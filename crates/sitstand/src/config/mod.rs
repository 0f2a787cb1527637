//! Configuration: the scenario of a study (TOML), its embedded default, merging and validation.

mod error;
mod load;
mod preset;
mod scenario;
mod validate;

pub use error::ConfigError;
pub use load::DEFAULT_TOML;
pub use preset::{Preset, PAPER_CALIBRATED_WIDTH};
pub use scenario::*;
pub use validate::{grid_count, validate, MAX_FRAMES, MAX_POSTURES};
