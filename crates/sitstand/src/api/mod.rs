//! # The front door
//!
//! Everything a shell over sitstand — the command line, the Python package, the web server —
//! needs, in one small module: one function per command, the scenario, the typed results, run
//! control and one error type. The modules behind it (`study`, `sensitivity`, `whatif`, …) stay
//! public for research use, but no shell needs to reach into them.
//!
//! | call | what it computes | result |
//! |---|---|---|
//! | [`run_study`] | the paper's whole study (`sitstand reproduce`) | [`StudyResults`] |
//! | [`run_movement`] | one movement frame by frame (`sitstand movement`) | [`MovementResults`] |
//! | [`export_opensim`] | one movement for OpenSim (`sitstand export-opensim`) | [`OpenSimExport`] |
//! | [`run_sensitivity`] | random parameter sets through the study | [`SensitivityResults`] |
//! | [`run_sweep`] | the study over a range of configuration values | [`SweepResult`] |
//! | [`advise`] | the movement of least hip contact force for one person | [`AdviceResults`] |
//! | [`analyze_motion`] | a measured motion (OpenSim `.mot`/`.sto` text) | [`MotionAnalysis`] |
//!
//! Every call takes a validated-or-not [`Scenario`] (it is validated again, so a scenario edited
//! field by field cannot slip through) and loads the muscle table the scenario names. Long calls
//! take a [`Control`]: a cancellation flag checked regularly (a cancelled call returns
//! [`Error::Cancelled`] and produces nothing) and a progress callback `(done, total)`. Errors are
//! one [`Error`] whose [`Error::kind`] tells bad input from a runtime failure and cancellation.
//!
//! Results are plain data (`Clone + Serialize`; the ones read back from files also
//! `Deserialize`). The files of each command are built from them by one function per command in
//! the `sitstand-report` crate (`sitstand_report::files`), so that every shell writes the same
//! bytes. See docs/api.md.
//!
//! ```
//! use sitstand::api::{self, Control, Scenario};
//!
//! // The paper's study on a coarse grid (5 cm × 5°) to keep the example fast.
//! let scenario = Scenario::from_overrides_str(
//!     "[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n",
//!     "example",
//! )?;
//! let study = api::run_study(&scenario, &Control::default())?;
//! assert_eq!(study.summary.postures_generated, 9 * 15);
//! assert!(study.summary.movements_adopted > 0);
//! # Ok::<(), api::Error>(())
//! ```

mod advice;
mod error;
mod motion;
mod movement;
mod sensitivity;
mod study;
mod sweep;

pub use advice::{advise, AdviceResults};
pub use error::{Error, ErrorKind};
pub use motion::{
    analyze_motion, FirstFrameAngles, Lowpass, MotionAnalysis, MotionColumn, MotionInput,
    MotionSource,
};
pub use movement::{
    export_opensim, run_movement, ExportRequest, MovementRequest, MovementResults, OpenSimExport,
    DEFAULT_EXPORT_TIME_STEP_S,
};
pub use sensitivity::{run_sensitivity, SensitivityRequest};
pub use study::{
    load_scenario, muscle_report, run_study, saved_sensitivity_for, SensitivityLookup,
};
pub use sweep::{run_sweep, SweepRequest};

pub use crate::config::{ConfigError, Objective, Scenario, DEFAULT_TOML};
pub use crate::control::{Cancelled, Control, Progress};
pub use crate::muscle::table::MuscleReport;
pub use crate::output::OutputSet;
pub use crate::sensitivity::results::{
    ObjectiveSensitivity, SavedSensitivity, SensitivityFileError, SensitivityResults,
    SensitivitySummary, TrialRow, UncertaintyRow,
};
pub use crate::study::compare::{format_table, ComparisonRow, SitstandValue};
pub use crate::study::curves::{MovementCurves, StudyCurves};
pub use crate::study::detail::{FrameDetail, MovementDetail};
pub use crate::study::results::{
    FeaturedMovement, FeaturedMovements, MovementResult, StudyResults,
};
pub use crate::study::solve::{MovementOutcome, Shortfall};
pub use crate::study::stats::{LinearFit, MeanSd, Spread};
pub use crate::study::summary::{peak_hip_extensor_force_n, Summary};
pub use crate::whatif::advise::{Advice, AdviceRequest, AdvisedMovement, StrengthGroup};
pub use crate::whatif::sweep::{ObjectivePoint, PointResult, SweepResult};
pub use crate::whatif::HipOffsetRule;

use crate::muscle::table::MuscleTable;

/// The scenario, validated, and the muscle table it names.
fn inputs(scenario: &Scenario) -> Result<MuscleTable, Error> {
    crate::config::validate(scenario)?;
    Ok(crate::study::load_table(scenario)?)
}

/// A finite value within `[lo, hi]`, or the error naming `argument`.
fn within(argument: &'static str, v: f64, lo: f64, hi: f64) -> Result<f64, Error> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            argument,
            value: v.to_string(),
            allowed: format!("[{lo}, {hi}]"),
        })
    }
}

/// `scenario` with `sensitivity.trials = trials`, the error naming the argument.
fn with_trials(scenario: &Scenario, trials: u32) -> Result<Scenario, Error> {
    scenario
        .with_number("sensitivity.trials", trials as f64)
        .map_err(|e| Error::Argument {
            argument: "trials",
            message: e.to_string(),
        })
}
