//! Sensitivity analysis and uncertainty \[P §Sensitivity analysis, paper-spec §9\]: N random
//! parameter sets (PCSA, moment arms, force–length ability k) through the whole study, both
//! objectives, with intervals on every headline number and the fraction of trials in which each
//! of the paper's two findings holds.

pub mod results;
pub mod run;
pub mod sampling;
pub mod shard;

pub use run::{run, Cancelled, SensitivityRun};
pub use sampling::{apply, draw_trial, TrialDraw};
