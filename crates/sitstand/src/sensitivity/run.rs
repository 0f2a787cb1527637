//! Running N trials through the prepared study, both objectives, aggregating as it goes.
//!
//! Cost structure: postures, kinematics and inverse dynamics come from the [`PreparedStudy`],
//! computed once; a trial only recomputes muscle limits, optimisation and contact force. Trials
//! run in chunks; inside a chunk every (trial, movement) pair is solved in parallel, then the
//! chunk is folded into the accumulators in trial order — so results are identical whatever the
//! thread count, and memory does not grow with N beyond one small record per trial.

use std::sync::atomic::AtomicBool;

use rayon::prelude::*;

use super::sampling::{trial, TrialDraw};
use crate::config::Objective;
pub use crate::control::Cancelled;
use crate::control::Control;
use crate::muscle::MuscleParameters;
use crate::study::headline::{seat_off_hip_deg, Headline};
use crate::study::solve::{MovementOutcome, MovementSolver, ObjectiveSet, Stop};
use crate::study::stats::{P2Quantile, Running};
use crate::study::PreparedStudy;

/// Trials solved in parallel before folding into the accumulators.
const CHUNK_TRIALS: u32 = 16;

/// Per-trial metrics of one objective.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialMetrics {
    pub optimal_movements: usize,
    pub slope_n_per_kg_per_deg: Option<f64>,
    pub intercept_n_per_kg: Option<f64>,
    pub r_squared: Option<f64>,
    pub normal_mean_peak_hjcf_n_per_kg: Option<f64>,
    /// Adopted-movement index and seat-off hip angle of the minimum-peak-force movement.
    pub min_movement: Option<(usize, f64)>,
    /// Its peak HJCF, N/kg.
    pub min_peak_hjcf_n_per_kg: Option<f64>,
    pub finding1: bool,
    pub finding2: bool,
}

/// One trial: its draw and, per objective (configured order), its metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialRecord {
    pub draw: TrialDraw,
    pub params: MuscleParameters,
    pub metrics: Vec<TrialMetrics>,
}

/// Per movement and objective, over trials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovementAccumulator {
    pub feasible_trials: u32,
    pub peak_hjcf: Running,
    pub p025: P2Quantile,
    pub p975: P2Quantile,
}

impl Default for MovementAccumulator {
    fn default() -> Self {
        MovementAccumulator {
            feasible_trials: 0,
            peak_hjcf: Running::default(),
            p025: P2Quantile::new(0.025),
            p975: P2Quantile::new(0.975),
        }
    }
}

/// Everything a sensitivity run produces.
#[derive(Debug, Clone)]
pub struct SensitivityRun {
    pub trials: u32,
    pub objectives: Vec<Objective>,
    pub records: Vec<TrialRecord>,
    /// `[objective][movement]`.
    pub movements: Vec<Vec<MovementAccumulator>>,
}

/// Finding 1 \[P\]: peak HJCF rises with seat-off hip flexion — slope > 0 with R² ≥ 0.5.
pub const FINDING1_MIN_R_SQUARED: f64 = 0.5;

/// Runs `trials` parameter sets. `progress` is called with the number of trials done after each
/// chunk; `cancel` is checked between chunks.
pub fn run(
    prepared: &PreparedStudy,
    nominal: &MuscleParameters,
    trials: u32,
    progress: &(dyn Fn(u32) + Sync),
    cancel: &AtomicBool,
) -> Result<SensitivityRun, Cancelled> {
    let report = |done: u64, _total: u64| progress(done as u32);
    run_controlled(
        prepared,
        nominal,
        trials,
        &Control::default()
            .with_cancel(cancel)
            .with_progress(&report),
    )
}

/// [`run`] under run control: cancellation is checked between chunks of trials and before each
/// movement; progress counts trials.
pub fn run_controlled(
    prepared: &PreparedStudy,
    nominal: &MuscleParameters,
    trials: u32,
    control: &Control,
) -> Result<SensitivityRun, Cancelled> {
    let scenario = &prepared.scenario;
    let set = ObjectiveSet::of(&scenario.optimisation)
        .expect("a validated scenario lists each objective once");
    let objectives = set.as_slice().to_vec();
    let n_mov = prepared.movements();
    let mut out = SensitivityRun {
        trials,
        objectives: objectives.clone(),
        records: Vec::with_capacity(trials as usize),
        movements: vec![vec![MovementAccumulator::default(); n_mov]; objectives.len()],
    };
    let mut start = 0;
    while start < trials {
        control.check()?;
        let end = (start + CHUNK_TRIALS).min(trials);
        let chunk: Vec<(TrialDraw, MuscleParameters)> =
            (start..end).map(|t| trial(scenario, nominal, t)).collect();
        // outcomes[(trial_in_chunk * n_mov + movement) * n_obj + objective]
        let n_obj = objectives.len();
        let mut outcomes = vec![MovementOutcome::default(); chunk.len() * n_mov * n_obj];
        outcomes
            .par_chunks_mut(n_obj)
            .enumerate()
            .for_each(|(idx, out)| {
                if control.is_cancelled() {
                    return;
                }
                let (t, k) = (idx / n_mov, idx % n_mov);
                let solved = MovementSolver::new(&scenario.optimisation, set).solve(
                    prepared.frames(k),
                    &chunk[t].1,
                    Stop::AtFirstFailure,
                );
                out.copy_from_slice(solved.as_slice());
            });
        control.check()?;
        for (t, (draw, params)) in chunk.into_iter().enumerate() {
            let mut metrics = Vec::with_capacity(objectives.len());
            for o in 0..n_obj {
                let column: Vec<MovementOutcome> = (0..n_mov)
                    .map(|k| outcomes[(t * n_mov + k) * n_obj + o])
                    .collect();
                metrics.push(trial_metrics(prepared, &column));
                fold(prepared, &mut out.movements[o], &column);
            }
            out.records.push(TrialRecord {
                draw,
                params,
                metrics,
            });
        }
        start = end;
        control.report(start as u64, trials as u64);
    }
    Ok(out)
}

fn fold(prepared: &PreparedStudy, acc: &mut [MovementAccumulator], outcomes: &[MovementOutcome]) {
    let mass = prepared.body.mass_kg;
    for (a, o) in acc.iter_mut().zip(outcomes) {
        if o.feasible {
            let v = o.peak_hjcf_n / mass;
            a.feasible_trials += 1;
            a.peak_hjcf.push(v);
            a.p025.push(v);
            a.p975.push(v);
        }
    }
}

/// The headline metrics of one trial and objective.
pub fn trial_metrics(prepared: &PreparedStudy, outcomes: &[MovementOutcome]) -> TrialMetrics {
    let h = Headline::of(prepared, outcomes);
    let p = &prepared.scenario.postures;
    let tol = prepared.scenario.sensitivity.finding2_tolerance_deg;
    let min_movement = h.min_movement.map(|k| (k, seat_off_hip_deg(prepared, k)));
    TrialMetrics {
        optimal_movements: h.feasible,
        slope_n_per_kg_per_deg: h.fit.map(|f| f.slope),
        intercept_n_per_kg: h.fit.map(|f| f.intercept),
        r_squared: h.fit.map(|f| f.r_squared),
        normal_mean_peak_hjcf_n_per_kg: h.normal_peak_hjcf.map(|m| m.mean),
        min_movement,
        min_peak_hjcf_n_per_kg: h
            .min_movement
            .map(|k| outcomes[k].peak_hjcf_n / prepared.body.mass_kg),
        finding1: h
            .fit
            .is_some_and(|f| f.slope > 0.0 && f.r_squared >= FINDING1_MIN_R_SQUARED),
        finding2: min_movement.is_some_and(|(_, hip)| p.in_normal_window(hip, tol)),
    }
}
