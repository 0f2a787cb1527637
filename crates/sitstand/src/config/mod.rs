//! Configuration: the scenario of a study (TOML), its embedded default, merging and validation.

mod defaults;
mod error;
mod load;
mod plausible;
mod preset;
mod scenario;
mod validate;

pub use error::ConfigError;
pub use load::DEFAULT_TOML;
pub use plausible::{warnings, Warning};
pub use preset::{Preset, PAPER_CALIBRATED_WIDTH};
pub use scenario::*;
pub use validate::{
    grid_count, posture_count, validate, BMI_RANGE, MAX_FRAMES, MAX_POSTURES, MAX_SEED,
    MIN_LENGTH_FRACTION, MIN_MASS_FRACTION, PCSA_RANGE, SPECIFIC_TENSION_RANGE,
};
