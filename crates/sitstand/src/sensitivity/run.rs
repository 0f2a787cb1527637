//! Running N trials through the prepared study, both objectives, aggregating as it goes.
//!
//! Cost structure: postures, kinematics and inverse dynamics come from the [`PreparedStudy`],
//! computed once; a trial only recomputes muscle limits, optimisation and contact force. Trials
//! run in chunks; inside a chunk every (trial, movement) pair is solved in parallel, then the
//! chunk is folded into the accumulators in trial order — so results are identical whatever the
//! thread count, and memory does not grow with N beyond one small record per trial.

use std::ops::Range;
use std::sync::atomic::AtomicBool;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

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
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    let n_mov = prepared.movements();
    let mut out = SensitivityRun {
        trials,
        objectives: objectives(prepared),
        records: Vec::with_capacity(trials as usize),
        movements: Vec::new(),
    };
    out.movements = vec![vec![MovementAccumulator::default(); n_mov]; out.objectives.len()];
    let mass = prepared.body.mass_kg;
    run_trials(prepared, nominal, 0..trials, control, |record, peaks| {
        for (o, acc) in out.movements.iter_mut().enumerate() {
            fold(mass, acc, peaks.column(o));
        }
        out.records.push(record);
    })?;
    Ok(out)
}

/// The trials `range` of a run: their records and, per trial, objective and movement, the peak
/// HJCF (N) of each movement solved at every frame — what [`merge`] needs to give exactly the
/// single run's results (the percentile estimators are folded in trial order, so the shards
/// keep what is folded, not the estimators).
#[derive(Debug, Clone, PartialEq)]
pub struct ShardRun {
    pub range: Range<u32>,
    pub objectives: Vec<Objective>,
    pub records: Vec<TrialRecord>,
    /// Per trial of the range: `[objective][movement]`.
    pub peaks_n: Vec<Vec<Vec<Option<f64>>>>,
}

/// Runs the trials `range` (trial `t` draws what it draws in any run); progress counts the
/// range's trials.
pub fn run_shard(
    prepared: &PreparedStudy,
    nominal: &MuscleParameters,
    range: Range<u32>,
    control: &Control,
) -> Result<ShardRun, Cancelled> {
    let mut out = ShardRun {
        range: range.clone(),
        objectives: objectives(prepared),
        records: Vec::with_capacity(range.len()),
        peaks_n: Vec::with_capacity(range.len()),
    };
    let n_obj = out.objectives.len();
    run_trials(prepared, nominal, range, control, |record, peaks| {
        out.peaks_n
            .push((0..n_obj).map(|o| peaks.column(o).collect()).collect());
        out.records.push(record);
    })?;
    Ok(out)
}

/// The single run of `trials` trials from shards covering `0..trials` in order, contiguous:
/// the records concatenated and the per-movement accumulators folded in trial order, as
/// [`run_controlled`] folds them (the caller checks the coverage).
pub fn merge(prepared: &PreparedStudy, trials: u32, shards: &[&ShardRun]) -> SensitivityRun {
    let n_mov = prepared.movements();
    let objectives = objectives(prepared);
    let mut movements = vec![vec![MovementAccumulator::default(); n_mov]; objectives.len()];
    let mut records = Vec::with_capacity(trials as usize);
    let mass = prepared.body.mass_kg;
    for shard in shards {
        for (record, peaks) in shard.records.iter().zip(&shard.peaks_n) {
            for (acc, column) in movements.iter_mut().zip(peaks) {
                fold(mass, acc, column.iter().copied());
            }
            records.push(record.clone());
        }
    }
    SensitivityRun {
        trials,
        objectives,
        records,
        movements,
    }
}

fn objectives(prepared: &PreparedStudy) -> Vec<Objective> {
    ObjectiveSet::of(&prepared.scenario.optimisation)
        .expect("a validated scenario lists each objective once")
        .as_slice()
        .to_vec()
}

/// Solves the trials of `range` in chunks, every (trial, movement) pair in parallel, and hands
/// each trial in order to `sink`: its record and, per objective, the peak HJCF (N) of each
/// movement solved at every frame (`None` otherwise).
fn run_trials(
    prepared: &PreparedStudy,
    nominal: &MuscleParameters,
    range: Range<u32>,
    control: &Control,
    mut sink: impl FnMut(TrialRecord, TrialPeaks<'_>),
) -> Result<(), Cancelled> {
    let scenario = &prepared.scenario;
    let set = ObjectiveSet::of(&scenario.optimisation)
        .expect("a validated scenario lists each objective once");
    let n_obj = set.as_slice().len();
    let n_mov = prepared.movements();
    let total = range.len() as u64;
    let mut start = range.start;
    while start < range.end {
        control.check()?;
        let end = (start + CHUNK_TRIALS).min(range.end);
        let chunk: Vec<(TrialDraw, MuscleParameters)> =
            (start..end).map(|t| trial(scenario, nominal, t)).collect();
        // outcomes[(trial_in_chunk * n_mov + movement) * n_obj + objective]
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
            let trial_outcomes = &outcomes[t * n_mov * n_obj..(t + 1) * n_mov * n_obj];
            let metrics = (0..n_obj)
                .map(|o| {
                    let column: Vec<MovementOutcome> =
                        (0..n_mov).map(|k| trial_outcomes[k * n_obj + o]).collect();
                    trial_metrics(prepared, &column)
                })
                .collect();
            sink(
                TrialRecord {
                    draw,
                    params,
                    metrics,
                },
                TrialPeaks {
                    outcomes: trial_outcomes,
                    n_obj,
                },
            );
        }
        start = end;
        control.report((start - range.start) as u64, total);
    }
    Ok(())
}

/// One trial's outcomes, `[movement * n_obj + objective]`.
struct TrialPeaks<'a> {
    outcomes: &'a [MovementOutcome],
    n_obj: usize,
}

impl TrialPeaks<'_> {
    /// The peak HJCF (N) per movement under objective `o`, `None` where not solved.
    fn column(&self, o: usize) -> impl Iterator<Item = Option<f64>> + '_ {
        self.outcomes
            .iter()
            .skip(o)
            .step_by(self.n_obj)
            .map(|x| x.feasible.then_some(x.peak_hjcf_n))
    }
}

/// Folds one trial's peaks (N) into the per-movement accumulators (as N/kg).
fn fold(mass: f64, acc: &mut [MovementAccumulator], peaks_n: impl Iterator<Item = Option<f64>>) {
    for (a, peak) in acc.iter_mut().zip(peaks_n) {
        if let Some(p) = peak {
            let v = p / mass;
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
