//! Uncertainty of one movement's peak contact force: the movement re-solved under the random
//! parameter sets of the sensitivity analysis \[P §Sensitivity analysis\] — trial `t` uses exactly
//! the draw of trial `t` of `sitstand sensitivity` ([`crate::sensitivity::draw_trial`], applied
//! on top of the scenario's own parameters, strength scales included).

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::search::Evaluator;
use crate::joint::JointAngles;
use crate::muscle::MuscleParameters;
use crate::sensitivity::sampling::trial;
use crate::study::stats::Spread;

/// Peak contact force of one movement over random parameter sets.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MovementInterval {
    pub trials: u32,
    /// Trials in which every frame was solvable.
    pub feasible_trials: u32,
    /// Peak HJCF over the feasible trials (N, per leg).
    pub peak_hjcf_n: Option<Spread>,
}

/// The parameter sets of trials `0..trials` for a scenario's nominal parameters.
pub fn trial_parameters(
    evaluator: &Evaluator,
    nominal: &MuscleParameters,
    trials: u32,
) -> Vec<MuscleParameters> {
    (0..trials)
        .map(|t| trial(evaluator.scenario, nominal, t).1)
        .collect()
}

/// The movement from seat-off angles `q0` under each parameter set (in parallel, in order).
pub fn movement_interval(
    evaluator: &Evaluator,
    q0: &JointAngles,
    parameter_sets: &[MuscleParameters],
) -> MovementInterval {
    let peaks: Vec<Option<f64>> = parameter_sets
        .par_iter()
        .map(|p| {
            let o = evaluator.solve(q0, p, true);
            o.feasible.then_some(o.peak_hjcf_n)
        })
        .collect();
    MovementInterval {
        trials: parameter_sets.len() as u32,
        feasible_trials: peaks.iter().flatten().count() as u32,
        peak_hjcf_n: Spread::of(peaks.into_iter().flatten()),
    }
}
