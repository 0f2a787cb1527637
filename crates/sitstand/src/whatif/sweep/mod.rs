//! `sitstand sweep`: the whole study repeated while one or two configuration values step through
//! a range, reporting the study's headline quantities at each value.
//!
//! Each point is a complete study of its own scenario — grid, filters, inverse dynamics
//! ([`PreparedStudy`]), every configured objective solved ([`solve_all`]) and summarised by the
//! same [`Headline`] the nominal summary and the sensitivity analysis use — so a one-point sweep
//! at the base values is the single run (tested). Quantities per point and objective: movements
//! adopted / normal / solvable, the mean peak HJCF of the normal movements, the minimum peak HJCF
//! and its movement, and the Fig. 5 slope (peak HJCF against seat-off hip flexion). Per point, for
//! comparison with the literature on hip moments: the mean peak hip extension moment of the normal
//! movements and their hip extension moment impulse ∫ M_hip dt (trapezoidal over the frames),
//! and the mean and least peak hip extension moment over all adopted movements.
//!
//! With `trials`, every point is also solved under the sensitivity analysis's random parameter
//! sets (trial `t` = the draw of trial `t` of `sitstand sensitivity`, the same draws at every
//! point), giving the spread of each headline quantity.

pub mod literature;

use std::sync::atomic::AtomicBool;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use self::literature::LiteratureCheck;
use super::keys::{self, HipOffsetRule};
use crate::config::{grid_count, ConfigError, Objective, Scenario};
use crate::control::Control;
use crate::csv_format::{decimal, readable};
use crate::joint::Joint;
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::posture::Rejection;
use crate::sensitivity::run::TrialMetrics;
use crate::sensitivity::{self, Cancelled};
use crate::study::headline::{seat_off_hip_deg, Headline};
use crate::study::nominal::{column, solve_all};
use crate::study::solve::{MovementOutcome, ObjectiveSet, Stop};
use crate::study::stats::{LinearFit, MeanSd, Spread};
use crate::study::PreparedStudy;

/// Parameters swept at once, at most.
pub const MAX_PARAMETERS: usize = 2;
/// Points of a sweep, at most.
pub const MAX_POINTS: usize = 2000;

/// "did you mean …?" for the nearest keys, or where to find them all.
fn suggestion(nearest: &[String]) -> String {
    let all = "`sitstand config` lists every key";
    match nearest {
        [] => format!("no key is close to it ({all})"),
        [one] => format!("did you mean {one}? ({all})"),
        [init @ .., last] => format!("did you mean {} or {last}? ({all})", init.join(", ")),
    }
}

/// Keys suggested for a misspelt one, at most.
pub const SUGGESTED_KEYS: usize = 5;

/// One swept value: `key` from `from` to `to` (inclusive) in steps of `step`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepParameter {
    pub key: String,
    /// The key in words with its unit, for axes and tables ([`keys::label`]).
    pub label: String,
    pub from: f64,
    pub to: f64,
    pub step: f64,
    /// The values, `from + i·step` for i = 0, 1, … while ≤ `to` (13 significant digits).
    pub values: Vec<f64>,
}

/// A `--param` that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepError {
    #[error("--param '{spec}': {message}; expected NAME=FROM:TO:STEP (or NAME=VALUE), e.g. chair.seat_height_m=0.35:0.55:0.05")]
    Syntax { spec: String, message: String },
    #[error(
        "--param '{spec}': '{key}' is not a numeric configuration key; {}",
        suggestion(suggestions)
    )]
    UnknownKey {
        spec: String,
        key: String,
        /// The nearest numeric keys ([`keys::nearest`]), nearest first (at most five).
        suggestions: Vec<String>,
    },
    #[error("--param {key}: {message}")]
    Range { key: String, message: String },
    #[error("--param: at most {MAX_PARAMETERS} parameters can be swept at once ({given} given)")]
    TooManyParameters { given: usize },
    #[error("--param: a sweep needs at least one parameter")]
    NoParameters,
    #[error("--param {key} is given twice")]
    Duplicate { key: String },
    #[error("the sweep has {points} points; allowed: at most {MAX_POINTS}")]
    TooManyPoints { points: usize },
    #[error("--param at {point}: {source}")]
    Config { point: String, source: ConfigError },
}

fn number(spec: &str, what: &str, text: &str) -> Result<f64, SweepError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(SweepError::Syntax {
            spec: spec.to_string(),
            message: format!("{what} '{text}' is not a finite number"),
        }),
    }
}

impl SweepParameter {
    /// Parses `NAME=FROM:TO:STEP` or `NAME=VALUE`; `NAME` must be a numeric key of `base`.
    pub fn parse(spec: &str, base: &Scenario) -> Result<SweepParameter, SweepError> {
        let Some((key, range)) = spec.split_once('=') else {
            return Err(SweepError::Syntax {
                spec: spec.to_string(),
                message: "no '='".into(),
            });
        };
        let key = key.trim();
        let allowed = keys::numeric_keys(base);
        if !allowed.iter().any(|k| k == key) {
            return Err(SweepError::UnknownKey {
                spec: spec.to_string(),
                key: key.to_string(),
                suggestions: keys::nearest(key, &allowed, SUGGESTED_KEYS),
            });
        }
        let parts: Vec<&str> = range.split(':').collect();
        let (from, to, step) = match parts.as_slice() {
            [v] => {
                let v = number(spec, "value", v)?;
                (v, v, 1.0)
            }
            [a, b, c] => (
                number(spec, "FROM", a)?,
                number(spec, "TO", b)?,
                number(spec, "STEP", c)?,
            ),
            _ => {
                return Err(SweepError::Syntax {
                    spec: spec.to_string(),
                    message: format!("'{range}' has {} ':'-separated parts", parts.len()),
                })
            }
        };
        let key = key.to_string();
        if step <= 0.0 {
            return Err(SweepError::Range {
                key,
                message: format!("STEP = {} must be positive", readable(step)),
            });
        }
        if from > to {
            return Err(SweepError::Range {
                key,
                message: format!("FROM = {} exceeds TO = {}", readable(from), readable(to)),
            });
        }
        let Some(n) = grid_count(from, to, step).filter(|&n| n <= MAX_POINTS) else {
            return Err(SweepError::Range {
                key,
                message: format!(
                    "{} to {} in steps of {} gives more than {MAX_POINTS} values; allowed: at most {MAX_POINTS} points",
                    readable(from),
                    readable(to),
                    readable(step)
                ),
            });
        };
        let values: Vec<f64> = (0..n).map(|i| decimal(from + i as f64 * step)).collect();
        if values.windows(2).any(|w| w[1] <= w[0]) {
            return Err(SweepError::Range {
                key,
                message: format!(
                    "STEP = {} is below the precision of the values (13 significant digits of {}); allowed: a step that changes the value",
                    readable(step),
                    readable(from)
                ),
            });
        }
        Ok(SweepParameter {
            label: keys::label(&key),
            key,
            from,
            to,
            step,
            values,
        })
    }
}

/// One point of a sweep, ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedPoint {
    /// One value per swept parameter, in parameter order.
    pub values: Vec<f64>,
    pub scenario: Scenario,
}

/// A validated sweep: every point's scenario built and checked before anything runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPlan {
    pub preset: crate::config::Preset,
    pub model: String,
    pub parameters: Vec<SweepParameter>,
    pub hip_offset: HipOffsetRule,
    pub points: Vec<PlannedPoint>,
    pub base_digest: String,
}

impl SweepPlan {
    /// Parses the `--param` specifications and builds the scenario of every point (the first
    /// parameter outermost).
    pub fn new(
        base: &Scenario,
        specs: &[String],
        hip_offset: HipOffsetRule,
    ) -> Result<SweepPlan, SweepError> {
        if specs.is_empty() {
            return Err(SweepError::NoParameters);
        }
        if specs.len() > MAX_PARAMETERS {
            return Err(SweepError::TooManyParameters { given: specs.len() });
        }
        let parameters = specs
            .iter()
            .map(|s| SweepParameter::parse(s, base))
            .collect::<Result<Vec<_>, _>>()?;
        if parameters.len() == 2 && parameters[0].key == parameters[1].key {
            return Err(SweepError::Duplicate {
                key: parameters[0].key.clone(),
            });
        }
        let total = parameters
            .iter()
            .try_fold(1usize, |n, p| n.checked_mul(p.values.len()))
            .unwrap_or(usize::MAX);
        if total > MAX_POINTS {
            return Err(SweepError::TooManyPoints { points: total });
        }
        let mut combos: Vec<Vec<f64>> = vec![Vec::new()];
        for p in &parameters {
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    p.values.iter().map(move |&v| {
                        let mut c = c.clone();
                        c.push(v);
                        c
                    })
                })
                .collect();
        }
        let points = combos
            .into_iter()
            .map(|values| {
                let assignments: Vec<(String, f64)> = parameters
                    .iter()
                    .zip(&values)
                    .map(|(p, &v)| (p.key.clone(), v))
                    .collect();
                let scenario = keys::apply(base, &assignments, hip_offset).map_err(|source| {
                    SweepError::Config {
                        point: assignments
                            .iter()
                            .map(|(k, v)| format!("{k} = {v}"))
                            .collect::<Vec<_>>()
                            .join(", "),
                        source,
                    }
                })?;
                Ok(PlannedPoint { values, scenario })
            })
            .collect::<Result<Vec<_>, SweepError>>()?;
        Ok(SweepPlan {
            preset: base.preset,
            model: base.model_line(),
            parameters,
            hip_offset,
            points,
            base_digest: base.digest(),
        })
    }
}

/// The Fig. 6b movement of a point: the solvable movement of least peak HJCF.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MinMovement {
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub seat_off_hip_deg: f64,
    pub peak_hjcf_n_per_kg: f64,
}

/// A spread over the random parameter sets that have the quantity: a trial in which no normal
/// movement is solvable has no normal-movement mean, so an interval may rest on fewer trials
/// than were run — `trials` says on how many.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrialSpread {
    /// Trials with a value (of [`PointIntervals::trials`]).
    pub trials: u32,
    /// min, p05, median, p95, max over those trials.
    #[serde(flatten)]
    pub spread: Spread,
}

impl TrialSpread {
    fn of(values: impl IntoIterator<Item = f64>) -> Option<TrialSpread> {
        let v: Vec<f64> = values.into_iter().collect();
        Spread::of(v.iter().copied()).map(|spread| TrialSpread {
            trials: v.len() as u32,
            spread,
        })
    }
}

/// Spreads over the random parameter sets of a point (see [`TrialSpread`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PointIntervals {
    /// Trials run.
    pub trials: u32,
    pub movements_feasible: Option<TrialSpread>,
    pub normal_peak_hjcf_n_per_kg: Option<TrialSpread>,
    pub min_peak_hjcf_n_per_kg: Option<TrialSpread>,
    pub min_peak_hjcf_seat_off_hip_deg: Option<TrialSpread>,
    pub slope_n_per_kg_per_deg: Option<TrialSpread>,
}

/// The headline quantities of one objective at one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectivePoint {
    pub objective: Objective,
    pub movements_feasible: usize,
    pub normal_movements_feasible: usize,
    /// Mean (SD) of the peak HJCF over the solvable normal movements, N/kg.
    pub normal_peak_hjcf_n_per_kg: Option<MeanSd>,
    pub min_peak_hjcf: Option<MinMovement>,
    /// Fig. 5a: peak HJCF (N/kg) against seat-off hip flexion (deg), solvable movements.
    pub fit_peak_hjcf_vs_seat_off_hip: Option<LinearFit>,
    pub intervals: Option<PointIntervals>,
    /// When movements are adopted but none is solvable: why (the joint whose moment the muscles
    /// cannot meet, and in how many movements).
    pub why_none_solvable: Option<String>,
}

/// Everything reported at one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// One value per swept parameter.
    pub values: Vec<f64>,
    pub seat_height_m: f64,
    pub hip_above_seat_m: f64,
    /// Hip height at seat-off = seat height + hip above seat.
    pub seat_off_hip_height_m: f64,
    pub body_height_m: f64,
    pub body_mass_kg: f64,
    pub movement_duration_s: f64,
    pub postures_generated: usize,
    pub movements_adopted: usize,
    pub movements_normal: usize,
    /// Mean (SD) over the normal movements of the peak hip extension moment (full dynamics), N·m/kg.
    pub normal_peak_hip_extension_moment_nm_per_kg: Option<MeanSd>,
    /// Mean (SD) over the normal movements of ∫ M_hip,extension dt from seat-off to standing,
    /// N·m·s/kg.
    pub normal_hip_extension_impulse_nms_per_kg: Option<MeanSd>,
    /// Mean (SD) over every adopted movement of the peak hip extension moment, N·m/kg.
    pub adopted_peak_hip_extension_moment_nm_per_kg: Option<MeanSd>,
    /// The least peak hip extension moment over the adopted movements (Yoshioka et al. 2007's
    /// "minimum peak joint moment", here with full dynamics), N·m/kg.
    pub min_peak_hip_extension_moment_nm_per_kg: Option<f64>,
    /// Postures failing each filter of adoption.
    pub rejected_by: Vec<FilterCount>,
    /// When no movement is adopted: which filters removed the postures, in words.
    pub why_none_adopted: Option<String>,
    pub objectives: Vec<ObjectivePoint>,
}

/// A finished sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepResult {
    /// The base scenario's preset (`paper-calibrated` results are labelled so).
    pub preset: crate::config::Preset,
    /// The base scenario's model in one line ([`Scenario::model_line`]).
    pub model: String,
    pub parameters: Vec<SweepParameter>,
    pub hip_offset: HipOffsetRule,
    pub trials: Option<u32>,
    pub seed: u64,
    pub base_configuration_digest: String,
    pub points: Vec<PointResult>,
    /// How the sweep compares with published measurements, where it can be
    /// ([`literature`]).
    pub literature: Vec<LiteratureCheck>,
}

/// ∫ M dt over a movement's frames (trapezoidal), for joint `j`, in N·m·s.
pub fn moment_impulse_nms(prepared: &PreparedStudy, k: usize, joint: usize) -> f64 {
    prepared
        .frames(k)
        .windows(2)
        .map(|w| {
            0.5 * (w[0].moments_nm[joint] + w[1].moments_nm[joint]) * (w[1].time_s - w[0].time_s)
        })
        .sum()
}

fn objective_point(
    prepared: &PreparedStudy,
    objective: Objective,
    outcomes: &[MovementOutcome],
) -> ObjectivePoint {
    let h = Headline::of(prepared, outcomes);
    let mass = prepared.body.mass_kg;
    ObjectivePoint {
        objective,
        movements_feasible: h.feasible,
        normal_movements_feasible: h.normal_feasible,
        normal_peak_hjcf_n_per_kg: h.normal_peak_hjcf,
        min_peak_hjcf: h.min_movement.map(|k| {
            let p = prepared.posture(k);
            MinMovement {
                hip_x_cm: p.hip_x_cm,
                trunk_deg: p.trunk_deg,
                seat_off_hip_deg: seat_off_hip_deg(prepared, k),
                peak_hjcf_n_per_kg: outcomes[k].peak_hjcf_n / mass,
            }
        }),
        fit_peak_hjcf_vs_seat_off_hip: h.fit,
        intervals: None,
        why_none_solvable: (h.feasible == 0 && !outcomes.is_empty()).then(|| unsolvable(outcomes)),
    }
}

/// Why no adopted movement is solvable: the unmet moment (joint and direction) in most of them.
fn unsolvable(outcomes: &[MovementOutcome]) -> String {
    // By joint, then by direction: the positive moment (extension, plantarflexion) or the
    // negative one (flexion, dorsiflexion).
    let mut by_moment = [[0usize; 2]; 3];
    for o in outcomes {
        if let Some(w) = o.worst_shortfall {
            by_moment[w.joint.index()][usize::from(w.shortfall_nm < 0.0)] += 1;
        }
    }
    let (j, negative, n) = Joint::ALL
        .iter()
        .flat_map(|j| [(j, false), (j, true)])
        .map(|(j, neg)| (j, neg, by_moment[j.index()][usize::from(neg)]))
        .max_by_key(|(j, neg, n)| (*n, std::cmp::Reverse((j.index(), *neg))))
        .expect("three joints");
    format!(
        "none of the {} adopted movements is solvable: the muscles cannot produce the {} moment in {n} of them (at the first frame that fails)",
        outcomes.len(),
        j.moment_direction(if negative { -1.0 } else { 1.0 }).replace('_', " ")
    )
}

/// Postures failing one filter: in all, and with no other reason.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilterCount {
    /// The filter's key (`knee_window`, `balance`, …; `movements.csv`'s `reject_reason`).
    pub filter: String,
    pub postures: usize,
    /// … of which rejected by this filter only.
    pub only_reason: usize,
}

/// Postures per filter, and — when none is adopted — which filters removed them, in words.
fn filter_counts(prepared: &PreparedStudy) -> (Vec<FilterCount>, Option<String>) {
    let counts: Vec<FilterCount> = Rejection::ALL
        .iter()
        .map(|&r| FilterCount {
            filter: r.key().to_string(),
            postures: prepared
                .postures
                .iter()
                .filter(|p| p.rejections.contains(r))
                .count(),
            only_reason: prepared
                .postures
                .iter()
                .filter(|p| p.rejections.iter().eq([r]))
                .count(),
        })
        .collect();
    if prepared.movements() > 0 {
        return (counts, None);
    }
    let scenario = &prepared.scenario;
    let p = &scenario.postures;
    let range = |j: Joint| {
        prepared
            .postures
            .iter()
            .filter_map(|p| p.angles.map(|q| q.get(j).to_degrees()))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    let words = |r: Rejection| -> String {
        let window = |j: Joint, name: &str| {
            let (lo, hi) = p.window_deg(j);
            let (a, b) = range(j);
            format!("the seat-off {name} window ({lo}–{hi}°; here {a:.0} to {b:.0}°)")
        };
        match r {
            Rejection::Unreachable => format!(
                "reach (the legs cannot reach a hip {:.3} m above the floor)",
                decimal(scenario.chair.seat_off_hip_height_m())
            ),
            Rejection::HipWindow => window(Joint::Hip, "hip flexion"),
            Rejection::KneeWindow => window(Joint::Knee, "knee flexion"),
            Rejection::AnkleWindow => window(Joint::Ankle, "ankle dorsiflexion"),
            Rejection::HipFlexionLimit => {
                format!("the hip-flexion limit ({}°)", p.max_hip_flexion_deg)
            }
            Rejection::Balance => "balance (the centre of mass leaves the feet)".into(),
        }
    };
    let total = prepared.postures.len();
    let mut failing: Vec<&FilterCount> = counts.iter().filter(|c| c.postures > 0).collect();
    failing.sort_by_key(|c| std::cmp::Reverse(c.postures));
    let parts: Vec<String> = failing
        .iter()
        .map(|c| {
            let r = Rejection::ALL
                .into_iter()
                .find(|r| r.key() == c.filter)
                .expect("a filter of Rejection::ALL");
            format!(
                "{} rejects {} of {total} ({} for that reason alone)",
                words(r),
                c.postures,
                c.only_reason
            )
        })
        .collect();
    (
        counts,
        Some(format!("no movement adopted: {}", parts.join("; "))),
    )
}

/// The intervals of one objective (index `o` of the run) over a sensitivity run's trials.
pub(crate) fn intervals(trials: u32, metrics: &[Vec<TrialMetrics>], o: usize) -> PointIntervals {
    let spread = |f: &dyn Fn(&TrialMetrics) -> Option<f64>| {
        TrialSpread::of(metrics.iter().filter_map(|m| f(&m[o])))
    };
    PointIntervals {
        trials,
        movements_feasible: spread(&|t| Some(t.optimal_movements as f64)),
        normal_peak_hjcf_n_per_kg: spread(&|t| t.normal_mean_peak_hjcf_n_per_kg),
        min_peak_hjcf_n_per_kg: spread(&|t| t.min_peak_hjcf_n_per_kg),
        min_peak_hjcf_seat_off_hip_deg: spread(&|t| t.min_movement.map(|m| m.1)),
        slope_n_per_kg_per_deg: spread(&|t| t.slope_n_per_kg_per_deg),
    }
}

/// Runs one point: the whole study of its scenario, and the trials when asked.
pub fn run_point(
    point: &PlannedPoint,
    table: &MuscleTable,
    trials: Option<u32>,
    control: &Control,
) -> Result<PointResult, Cancelled> {
    let (mut result, metrics) = run_point_trials(point, table, trials.map(|n| 0..n), control)?;
    if let (Some(n), Some(m)) = (trials, metrics) {
        for (o, p) in result.objectives.iter_mut().enumerate() {
            p.intervals = Some(intervals(n, &m, o));
        }
    }
    Ok(result)
}

/// Per trial, per objective (configured order), a trial's metrics.
pub(crate) type TrialsMetrics = Vec<Vec<TrialMetrics>>;

/// One point without its intervals, and the metrics (`[trial][objective]`) of the trials
/// `range` when given: the trials of `sitstand sensitivity` for the point's scenario (same
/// draws), every objective in one pass.
pub(crate) fn run_point_trials(
    point: &PlannedPoint,
    table: &MuscleTable,
    range: Option<std::ops::Range<u32>>,
    control: &Control,
) -> Result<(PointResult, Option<TrialsMetrics>), Cancelled> {
    let s = &point.scenario;
    let prepared = PreparedStudy::new_controlled(s, table, control)?;
    let (rejected_by, why_none_adopted) = filter_counts(&prepared);
    let mass = prepared.body.mass_kg;
    let nominal = MuscleParameters::from_scenario(s);
    let normal: Vec<usize> = (0..prepared.movements())
        .filter(|&k| prepared.normal[k])
        .collect();
    let metrics = match range {
        None => None,
        Some(r) => Some(
            sensitivity::run::run_shard(&prepared, &nominal, r, &control.without_progress())?
                .records
                .into_iter()
                .map(|r| r.metrics)
                .collect::<Vec<_>>(),
        ),
    };
    control.check()?;
    let set =
        ObjectiveSet::of(&s.optimisation).expect("validated scenarios list each objective once");
    let solved = solve_all(&prepared, &nominal, set, Stop::AtFirstFailure);
    let mut objectives = Vec::new();
    for (o, &objective) in set.as_slice().iter().enumerate() {
        let outcomes = column(&solved, o);
        objectives.push(objective_point(&prepared, objective, &outcomes));
    }
    let result = PointResult {
        values: point.values.clone(),
        seat_height_m: s.chair.seat_height_m,
        hip_above_seat_m: decimal(s.chair.hip_above_seat_m),
        seat_off_hip_height_m: decimal(s.chair.seat_off_hip_height_m()),
        body_height_m: s.body.height_m,
        body_mass_kg: s.body.mass_kg,
        movement_duration_s: s.movement.duration_s,
        postures_generated: prepared.postures.len(),
        movements_adopted: prepared.movements(),
        movements_normal: normal.len(),
        normal_peak_hip_extension_moment_nm_per_kg: MeanSd::of(
            normal
                .iter()
                .map(|&k| prepared.peaks(k).dynamic_nm[0] / mass),
        ),
        normal_hip_extension_impulse_nms_per_kg: MeanSd::of(
            normal
                .iter()
                .map(|&k| moment_impulse_nms(&prepared, k, 0) / mass),
        ),
        adopted_peak_hip_extension_moment_nm_per_kg: MeanSd::of(
            (0..prepared.movements()).map(|k| prepared.peaks(k).dynamic_nm[0] / mass),
        ),
        min_peak_hip_extension_moment_nm_per_kg: (0..prepared.movements())
            .map(|k| prepared.peaks(k).dynamic_nm[0] / mass)
            .reduce(f64::min),
        rejected_by,
        why_none_adopted,
        objectives,
    };
    Ok((result, metrics))
}

/// Runs every point in order; `progress` gets the number of points done.
pub fn run(
    plan: &SweepPlan,
    table: &MuscleTable,
    trials: Option<u32>,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> Result<SweepResult, Cancelled> {
    let report = |done: u64, _total: u64| progress(done as usize);
    run_controlled(
        plan,
        table,
        trials,
        &Control::default()
            .with_cancel(cancel)
            .with_progress(&report),
    )
}

/// [`run`] under run control: progress counts points.
pub fn run_controlled(
    plan: &SweepPlan,
    table: &MuscleTable,
    trials: Option<u32>,
    control: &Control,
) -> Result<SweepResult, Cancelled> {
    let mut points = Vec::with_capacity(plan.points.len());
    for (i, p) in plan.points.iter().enumerate() {
        control.check()?;
        points.push(run_point(p, table, trials, control)?);
        control.report(i as u64 + 1, plan.points.len() as u64);
    }
    Ok(SweepResult {
        preset: plan.preset,
        model: plan.model.clone(),
        parameters: plan.parameters.clone(),
        hip_offset: plan.hip_offset,
        trials,
        seed: plan
            .points
            .first()
            .map_or(0, |p| p.scenario.sensitivity.seed),
        base_configuration_digest: plan.base_digest.clone(),
        literature: literature::checks(&plan.parameters, &points),
        points,
    })
}
