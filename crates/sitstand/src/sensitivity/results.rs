//! The results of a sensitivity run and its files: `sensitivity.json`, `trials.csv`,
//! `movements_uncertainty.csv` (stable names; fields are added, never renamed). The JSON and the
//! movements table are also read back (by `sitstand reproduce`, to draw the sensitivity band):
//! through the same types, [`SensitivitySummary`] and [`UncertaintyRow`], so each schema is
//! declared once.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::run::{SensitivityRun, FINDING1_MIN_R_SQUARED};
use crate::config::{Distribution, KOperation, Objective};
use crate::csv_format::cell;
use crate::joint::Joint;
use crate::muscle::{Muscle, MUSCLE_COUNT};
use crate::paper;
use crate::study::headline::seat_off_hip_deg;
use crate::study::stats::Spread;
use crate::study::PreparedStudy;
use crate::table::{Cell, Table};

/// File names of a sensitivity run.
pub const SENSITIVITY_JSON: &str = "sensitivity.json";
pub const TRIALS_CSV: &str = "trials.csv";
pub const UNCERTAINTY_CSV: &str = "movements_uncertainty.csv";

/// How trials draw their random numbers.
pub const RNG: &str = "ChaCha8 (rand_chacha 0.9), seed_from_u64(seed), stream = trial index";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveSensitivity {
    /// Movement × trial solutions attempted (the paper's 7180).
    pub solutions: u64,
    /// … of which every frame was solved (the paper's 6617 for J1, 5850 for J2).
    pub optimal_solutions: u64,
    pub optimal_fraction: f64,
    pub paper_optimal_solutions: f64,
    pub paper_solutions: f64,
    pub slope_n_per_kg_per_deg: Option<Spread>,
    pub intercept_n_per_kg: Option<Spread>,
    pub r_squared: Option<Spread>,
    /// Trials whose slope is positive with R² ≥ 0.5 [finding 1].
    pub finding1_fraction: f64,
    /// Trials whose minimum-peak-force movement lies within the normal window widened by
    /// `finding2_tolerance_deg` [finding 2].
    pub finding2_fraction: f64,
    pub finding2_tolerance_deg: f64,
    pub normal_mean_peak_hjcf_n_per_kg: Option<Spread>,
    pub min_peak_hjcf_seat_off_hip_deg: Option<Spread>,
}

/// `sensitivity.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensitivitySummary {
    pub trials: u32,
    pub seed: u64,
    /// [`RNG`].
    pub rng: String,
    pub distribution: Distribution,
    pub pcsa_range_sd: f64,
    pub moment_arm_range_m: f64,
    pub force_length_k_range: f64,
    pub k_operation: KOperation,
    pub finding1_rule: String,
    pub movements: usize,
    /// Whether every trial found the same movements solvable under every objective (it must,
    /// with an exact solver: feasibility does not depend on the objective).
    pub feasibility_identical_across_objectives: bool,
    /// Keyed by [`Objective::key`].
    pub objectives: BTreeMap<String, ObjectiveSensitivity>,
    pub configuration_digest: String,
    /// [`crate::config::Scenario::study_digest`]: the study these trials perturb (a report built
    /// from another study ignores them).
    pub study_digest: String,
}

impl SensitivitySummary {
    /// The results of one objective, if it was run.
    pub fn objective(&self, o: Objective) -> Option<&ObjectiveSensitivity> {
        self.objectives.get(o.key())
    }
}

/// One row of `movements_uncertainty.csv`: one adopted movement under one objective, over the
/// trials (N/kg per leg; percentiles by the P² estimator).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UncertaintyRow {
    #[serde(with = "cell")]
    pub hip_x_cm: f64,
    #[serde(with = "cell")]
    pub trunk_deg: f64,
    #[serde(with = "cell")]
    pub seat_off_hip_deg: f64,
    #[serde(with = "cell")]
    pub seat_off_knee_deg: f64,
    #[serde(with = "cell")]
    pub seat_off_ankle_deg: f64,
    pub normal: bool,
    pub objective: Objective,
    /// Trials in which every frame was solved, as a fraction of the trials.
    #[serde(with = "cell")]
    pub feasible_fraction: f64,
    #[serde(with = "cell::optional", default)]
    pub peak_hjcf_mean_n_per_kg: Option<f64>,
    #[serde(with = "cell::optional", default)]
    pub peak_hjcf_sd_n_per_kg: Option<f64>,
    #[serde(with = "cell::optional", default)]
    pub peak_hjcf_p025_n_per_kg: Option<f64>,
    #[serde(with = "cell::optional", default)]
    pub peak_hjcf_p975_n_per_kg: Option<f64>,
}

impl UncertaintyRow {
    /// The 95 % interval (p2.5, p97.5), when both are present and finite.
    pub fn interval(&self) -> Option<(f64, f64)> {
        match (self.peak_hjcf_p025_n_per_kg, self.peak_hjcf_p975_n_per_kg) {
            (Some(lo), Some(hi)) if lo.is_finite() && hi.is_finite() => Some((lo, hi)),
            _ => None,
        }
    }

    /// Whether the row is the movement at (`hip_x_cm`, `trunk_deg`).
    pub fn is_at(&self, hip_x_cm: f64, trunk_deg: f64) -> bool {
        (self.hip_x_cm - hip_x_cm).abs() < 1e-6 && (self.trunk_deg - trunk_deg).abs() < 1e-6
    }
}

/// One row of `trials.csv`: one trial under one objective, with its sampled parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRow {
    pub trial: u32,
    pub objective: Objective,
    pub pcsa_cm2: [f64; MUSCLE_COUNT],
    /// `[joint][muscle]`; the file lists the pairs each muscle crosses.
    pub moment_arms_m: [[f64; MUSCLE_COUNT]; 3],
    pub k: [f64; MUSCLE_COUNT],
    pub optimal_movements: usize,
    pub slope_n_per_kg_per_deg: Option<f64>,
    pub intercept_n_per_kg: Option<f64>,
    pub r_squared: Option<f64>,
    pub normal_mean_peak_hjcf_n_per_kg: Option<f64>,
    pub min_peak_hjcf_hip_x_cm: Option<f64>,
    pub min_peak_hjcf_trunk_deg: Option<f64>,
    pub min_peak_hjcf_seat_off_hip_deg: Option<f64>,
    pub finding1: bool,
    pub finding2: bool,
}

/// Everything a sensitivity run reports.
///
/// ```
/// use sitstand::api::{self, Control, Objective, Scenario, SensitivityRequest};
///
/// let s = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n",
///     "example",
/// )?;
/// let request = SensitivityRequest { trials: Some(3), seed: None };
/// let r = api::run_sensitivity(&s, &request, &Control::default())?;
/// let j1 = r.summary.objective(Objective::ActivationSquared).unwrap();
/// assert_eq!(j1.solutions, 3 * r.summary.movements as u64);
/// // `movements_uncertainty.csv` has one row per movement and objective.
/// assert_eq!(r.movements.len(), 2 * r.summary.movements);
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensitivityResults {
    pub summary: SensitivitySummary,
    /// Per trial, then objective (configured order).
    pub trials: Vec<TrialRow>,
    /// Per objective (configured order), then adopted movement (grid order).
    pub movements: Vec<UncertaintyRow>,
}

impl SensitivityResults {
    pub fn of(prepared: &PreparedStudy, run: &SensitivityRun) -> SensitivityResults {
        SensitivityResults {
            summary: summary(prepared, run),
            trials: trial_rows(prepared, run),
            movements: uncertainty_rows(prepared, run),
        }
    }

    /// `trials.csv`.
    pub fn trials_csv(&self) -> Vec<u8> {
        trials_csv(&self.trials)
    }

    /// `movements_uncertainty.csv`.
    pub fn movements_csv(&self) -> Vec<u8> {
        movements_csv(&self.movements)
    }

    /// The run's files, name → bytes: `sensitivity.json` (pretty JSON with a final newline),
    /// `trials.csv`, `movements_uncertainty.csv`.
    pub fn files(&self) -> Vec<(String, Vec<u8>)> {
        let mut summary =
            serde_json::to_vec_pretty(&self.summary).expect("the sensitivity summary serialises");
        summary.push(b'\n');
        vec![
            (SENSITIVITY_JSON.to_string(), summary),
            (TRIALS_CSV.to_string(), self.trials_csv()),
            (UNCERTAINTY_CSV.to_string(), self.movements_csv()),
        ]
    }
}

/// `sensitivity.json`.
pub fn summary(prepared: &PreparedStudy, run: &SensitivityRun) -> SensitivitySummary {
    let s = &prepared.scenario.sensitivity;
    let n_mov = prepared.movements() as u64;
    let mut objectives = BTreeMap::new();
    for (o, obj) in run.objectives.iter().enumerate() {
        let m = || run.records.iter().map(move |r| &r.metrics[o]);
        let optimal: u64 = m().map(|x| x.optimal_movements as u64).sum();
        let solutions = n_mov * run.trials as u64;
        let fraction = |f: fn(&super::run::TrialMetrics) -> bool| {
            m().filter(|x| f(x)).count() as f64 / run.trials.max(1) as f64
        };
        let paper_optimal = match obj {
            Objective::ActivationSquared => paper::SENSITIVITY_OPTIMAL_J1,
            Objective::StressSquared => paper::SENSITIVITY_OPTIMAL_J2,
        };
        objectives.insert(
            obj.key().to_string(),
            ObjectiveSensitivity {
                solutions,
                optimal_solutions: optimal,
                optimal_fraction: optimal as f64 / solutions.max(1) as f64,
                paper_optimal_solutions: paper_optimal,
                paper_solutions: paper::SENSITIVITY_SOLUTIONS,
                slope_n_per_kg_per_deg: Spread::of(m().filter_map(|x| x.slope_n_per_kg_per_deg)),
                intercept_n_per_kg: Spread::of(m().filter_map(|x| x.intercept_n_per_kg)),
                r_squared: Spread::of(m().filter_map(|x| x.r_squared)),
                finding1_fraction: fraction(|x| x.finding1),
                finding2_fraction: fraction(|x| x.finding2),
                finding2_tolerance_deg: s.finding2_tolerance_deg,
                normal_mean_peak_hjcf_n_per_kg: Spread::of(
                    m().filter_map(|x| x.normal_mean_peak_hjcf_n_per_kg),
                ),
                min_peak_hjcf_seat_off_hip_deg: Spread::of(
                    m().filter_map(|x| x.min_movement.map(|v| v.1)),
                ),
            },
        );
    }
    let identical = run.records.iter().all(|r| {
        r.metrics
            .windows(2)
            .all(|w| w[0].optimal_movements == w[1].optimal_movements)
    }) && run.movements.windows(2).all(|w| {
        w[0].iter()
            .zip(&w[1])
            .all(|(a, b)| a.feasible_trials == b.feasible_trials)
    });
    SensitivitySummary {
        trials: run.trials,
        seed: s.seed,
        rng: RNG.to_string(),
        distribution: s.distribution,
        pcsa_range_sd: s.pcsa_range_sd,
        moment_arm_range_m: s.moment_arm_range_m,
        force_length_k_range: s.force_length_k_range,
        k_operation: s.k_operation,
        finding1_rule: format!("slope > 0 and R² ≥ {FINDING1_MIN_R_SQUARED}"),
        movements: prepared.movements(),
        feasibility_identical_across_objectives: identical,
        objectives,
        configuration_digest: prepared.scenario.digest(),
        study_digest: prepared.scenario.study_digest(),
    }
}

fn trial_rows(prepared: &PreparedStudy, run: &SensitivityRun) -> Vec<TrialRow> {
    let mut rows = Vec::with_capacity(run.records.len() * run.objectives.len());
    for r in &run.records {
        for (o, &objective) in run.objectives.iter().enumerate() {
            let x = &r.metrics[o];
            let post = x.min_movement.map(|(k, _)| prepared.posture(k));
            rows.push(TrialRow {
                trial: r.draw.trial,
                objective,
                pcsa_cm2: r.params.pcsa_cm2,
                moment_arms_m: r.params.moment_arms_m,
                k: r.draw.k,
                optimal_movements: x.optimal_movements,
                slope_n_per_kg_per_deg: x.slope_n_per_kg_per_deg,
                intercept_n_per_kg: x.intercept_n_per_kg,
                r_squared: x.r_squared,
                normal_mean_peak_hjcf_n_per_kg: x.normal_mean_peak_hjcf_n_per_kg,
                min_peak_hjcf_hip_x_cm: post.map(|p| p.hip_x_cm),
                min_peak_hjcf_trunk_deg: post.map(|p| p.trunk_deg),
                min_peak_hjcf_seat_off_hip_deg: x.min_movement.map(|v| v.1),
                finding1: x.finding1,
                finding2: x.finding2,
            });
        }
    }
    rows
}

/// `trials.csv`: one row per trial and objective, with the sampled parameters (one column per
/// muscle, per crossed muscle–joint pair, per muscle).
pub fn trials_csv(trials: &[TrialRow]) -> Vec<u8> {
    trials_table(trials).to_csv()
}

/// The table of `trials.csv`.
pub fn trials_table(trials: &[TrialRow]) -> Table {
    let mut header: Vec<String> = vec!["trial".into(), "objective".into()];
    for m in Muscle::ALL {
        header.push(format!("pcsa_{}_cm2", m.key()));
    }
    for m in Muscle::ALL {
        for &j in m.joints() {
            header.push(format!("moment_arm_{}_{}_m", m.key(), j.key()));
        }
    }
    for m in Muscle::ALL {
        header.push(format!("k_{}", m.key()));
    }
    for h in [
        "optimal_movements",
        "slope_n_per_kg_per_deg",
        "intercept_n_per_kg",
        "r_squared",
        "normal_mean_peak_hjcf_n_per_kg",
        "min_peak_hjcf_hip_x_cm",
        "min_peak_hjcf_trunk_deg",
        "min_peak_hjcf_seat_off_hip_deg",
        "finding1",
        "finding2",
    ] {
        header.push(h.into());
    }
    let rows = trials.iter().map(|x| {
        let mut row = vec![Cell::from(x.trial), Cell::from(x.objective.key())];
        row.extend(x.pcsa_cm2.iter().map(|&v| Cell::from(v)));
        for m in Muscle::ALL {
            for &j in m.joints() {
                row.push(Cell::from(x.moment_arms_m[j.index()][m.index()]));
            }
        }
        row.extend(x.k.iter().map(|&v| Cell::from(v)));
        row.push(Cell::from(x.optimal_movements));
        row.push(Cell::from(x.slope_n_per_kg_per_deg));
        row.push(Cell::from(x.intercept_n_per_kg));
        row.push(Cell::from(x.r_squared));
        row.push(Cell::from(x.normal_mean_peak_hjcf_n_per_kg));
        row.push(Cell::from(x.min_peak_hjcf_hip_x_cm));
        row.push(Cell::from(x.min_peak_hjcf_trunk_deg));
        row.push(Cell::from(x.min_peak_hjcf_seat_off_hip_deg));
        row.push(Cell::from(x.finding1));
        row.push(Cell::from(x.finding2));
        row
    });
    Table::from_rows(header, rows)
}

fn uncertainty_rows(prepared: &PreparedStudy, run: &SensitivityRun) -> Vec<UncertaintyRow> {
    let mut rows = Vec::with_capacity(run.objectives.len() * prepared.movements());
    for (o, &objective) in run.objectives.iter().enumerate() {
        for k in 0..prepared.movements() {
            let p = prepared.posture(k);
            let q = p.angles.expect("adopted postures are reachable");
            let a = &run.movements[o][k];
            rows.push(UncertaintyRow {
                hip_x_cm: p.hip_x_cm,
                trunk_deg: p.trunk_deg,
                seat_off_hip_deg: seat_off_hip_deg(prepared, k),
                seat_off_knee_deg: q.get(Joint::Knee).to_degrees(),
                seat_off_ankle_deg: q.get(Joint::Ankle).to_degrees(),
                normal: prepared.normal[k],
                objective,
                feasible_fraction: a.feasible_trials as f64 / run.trials.max(1) as f64,
                peak_hjcf_mean_n_per_kg: a.peak_hjcf.mean(),
                peak_hjcf_sd_n_per_kg: a.peak_hjcf.sd(),
                peak_hjcf_p025_n_per_kg: a.p025.value(),
                peak_hjcf_p975_n_per_kg: a.p975.value(),
            });
        }
    }
    rows
}

/// `movements_uncertainty.csv`: per adopted movement and objective, over trials. The columns
/// are [`UncertaintyRow`]'s fields, in order (the file is read back through that type).
pub fn movements_csv(rows: &[UncertaintyRow]) -> Vec<u8> {
    uncertainty_table(rows).to_csv()
}

/// The table of `movements_uncertainty.csv`.
pub fn uncertainty_table(rows: &[UncertaintyRow]) -> Table {
    let header = [
        "hip_x_cm",
        "trunk_deg",
        "seat_off_hip_deg",
        "seat_off_knee_deg",
        "seat_off_ankle_deg",
        "normal",
        "objective",
        "feasible_fraction",
        "peak_hjcf_mean_n_per_kg",
        "peak_hjcf_sd_n_per_kg",
        "peak_hjcf_p025_n_per_kg",
        "peak_hjcf_p975_n_per_kg",
    ]
    .map(String::from)
    .to_vec();
    let cells = rows.iter().map(|r| {
        vec![
            Cell::from(r.hip_x_cm),
            Cell::from(r.trunk_deg),
            Cell::from(r.seat_off_hip_deg),
            Cell::from(r.seat_off_knee_deg),
            Cell::from(r.seat_off_ankle_deg),
            Cell::from(r.normal),
            Cell::from(r.objective.key()),
            Cell::from(r.feasible_fraction),
            Cell::from(r.peak_hjcf_mean_n_per_kg),
            Cell::from(r.peak_hjcf_sd_n_per_kg),
            Cell::from(r.peak_hjcf_p025_n_per_kg),
            Cell::from(r.peak_hjcf_p975_n_per_kg),
        ]
    });
    Table::from_rows(header, cells)
}

/// A file of a sensitivity run that cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("sensitivity results: {0}")]
pub struct SensitivityFileError(pub String);

/// What a sensitivity run left in an output directory, read back through the types that wrote it:
/// `sensitivity.json` and `movements_uncertainty.csv` (either may be missing).
///
/// ```
/// use sitstand::api::{Objective, SavedSensitivity};
///
/// let csv = "hip_x_cm,trunk_deg,seat_off_hip_deg,seat_off_knee_deg,seat_off_ankle_deg,normal,\
///            objective,feasible_fraction,peak_hjcf_mean_n_per_kg,peak_hjcf_sd_n_per_kg,\
///            peak_hjcf_p025_n_per_kg,peak_hjcf_p975_n_per_kg\n\
///            14,11,85.5,91.2,17.4,false,activation_squared,1,15.9,1.2,13.5,18.4\n";
/// let saved = SavedSensitivity {
///     summary: None,
///     movements: SavedSensitivity::parse_movements_csv(csv)?,
///     files: Vec::new(),
/// };
/// let row = saved.row(Objective::ActivationSquared, 14.0, 11.0).unwrap();
/// assert_eq!(row.interval(), Some((13.5, 18.4)));
/// # Ok::<(), sitstand::api::SensitivityFileError>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SavedSensitivity {
    pub summary: Option<SensitivitySummary>,
    pub movements: Vec<UncertaintyRow>,
    /// The run's files as they were read (name → bytes: `sensitivity.json`, `trials.csv`,
    /// `movements_uncertainty.csv`, those present), so that a study's result folder that shows
    /// the run's intervals also holds the run itself (docs/reliability.md, "one run per folder").
    #[serde(skip)]
    pub files: Vec<(String, Vec<u8>)>,
}

impl From<&SensitivityResults> for SavedSensitivity {
    fn from(r: &SensitivityResults) -> Self {
        SavedSensitivity {
            summary: Some(r.summary.clone()),
            movements: r.movements.clone(),
            files: r.files(),
        }
    }
}

impl SavedSensitivity {
    pub fn is_empty(&self) -> bool {
        self.movements.is_empty() && self.summary.is_none()
    }

    /// The study the trials perturbed ([`SensitivitySummary::study_digest`]), when known.
    pub fn study_digest(&self) -> Option<&str> {
        self.summary.as_ref().map(|s| s.study_digest.as_str())
    }

    /// Rows of one objective with a 95 % interval: (seat-off hip deg, p2.5, p97.5, row).
    pub fn band(&self, o: Objective) -> Vec<(f64, f64, f64, &UncertaintyRow)> {
        self.movements
            .iter()
            .filter(|r| r.objective == o)
            .filter_map(|r| r.interval().map(|(lo, hi)| (r.seat_off_hip_deg, lo, hi, r)))
            .collect()
    }

    /// The row of the movement at (hip_x_cm, trunk_deg) for an objective.
    pub fn row(&self, o: Objective, hip_x_cm: f64, trunk_deg: f64) -> Option<&UncertaintyRow> {
        self.movements
            .iter()
            .find(|r| r.objective == o && r.is_at(hip_x_cm, trunk_deg))
    }

    /// The spread of one objective's Fig. 5a slope over the trials.
    pub fn slope_spread(&self, o: Objective) -> Option<Spread> {
        self.summary
            .as_ref()
            .and_then(|s| s.objective(o))
            .and_then(|s| s.slope_n_per_kg_per_deg)
    }

    /// Parses `movements_uncertainty.csv`.
    pub fn parse_movements_csv(text: &str) -> Result<Vec<UncertaintyRow>, SensitivityFileError> {
        let mut r = csv::Reader::from_reader(text.as_bytes());
        r.deserialize()
            .enumerate()
            .map(|(i, row)| {
                row.map_err(|e| {
                    SensitivityFileError(format!("{UNCERTAINTY_CSV}, record {}: {e}", i + 1))
                })
            })
            .collect()
    }

    /// Parses `sensitivity.json`.
    pub fn parse_summary_json(text: &str) -> Result<SensitivitySummary, SensitivityFileError> {
        serde_json::from_str(text)
            .map_err(|e| SensitivityFileError(format!("{SENSITIVITY_JSON}: {e}")))
    }

    /// Reads whatever of the run's files exists in `dir` (through the bounded reader,
    /// [`crate::input::read_text`]); none present is not an error.
    pub fn read(dir: &Path) -> Result<SavedSensitivity, SensitivityFileError> {
        let mut files = Vec::new();
        let mut read = |name: &str| -> Result<Option<String>, SensitivityFileError> {
            let path = dir.join(name);
            match crate::input::read_text(&path, &crate::input::RESULT) {
                Ok(s) => {
                    files.push((name.to_string(), s.clone().into_bytes()));
                    Ok(Some(s))
                }
                Err(e) if e.is_not_found() => Ok(None),
                Err(e) => Err(SensitivityFileError(e.to_string())),
            }
        };
        let summary = read(SENSITIVITY_JSON)?;
        // trials.csv is not parsed, only carried with the run.
        read(TRIALS_CSV)?;
        let movements = read(UNCERTAINTY_CSV)?;
        let movements = match movements {
            Some(text) => Self::parse_movements_csv(&text)?,
            None => Vec::new(),
        };
        let summary = match summary {
            Some(text) => Some(Self::parse_summary_json(&text)?),
            None => None,
        };
        Ok(SavedSensitivity {
            summary,
            movements,
            files,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "hip_x_cm,trunk_deg,seat_off_hip_deg,seat_off_knee_deg,seat_off_ankle_deg,normal,objective,feasible_fraction,peak_hjcf_mean_n_per_kg,peak_hjcf_sd_n_per_kg,peak_hjcf_p025_n_per_kg,peak_hjcf_p975_n_per_kg
14,11,85.5,90,10,false,activation_squared,1,16,1,14,18
14,11,85.5,90,10,false,stress_squared,0.9,14,1,12,16
30,40,130,100,20,false,activation_squared,0,,,,
";

    #[test]
    fn rows_parse_and_empty_cells_mean_no_interval() {
        let rows = SavedSensitivity::parse_movements_csv(CSV).unwrap();
        assert_eq!(rows.len(), 3);
        let s = SavedSensitivity {
            movements: rows,
            summary: None,
            files: Vec::new(),
        };
        assert_eq!(s.band(Objective::ActivationSquared).len(), 1);
        assert_eq!(s.band(Objective::StressSquared)[0].1, 12.0);
        assert!(s.row(Objective::ActivationSquared, 30.0, 40.0).is_some());
        // Written back, the rows give the same text.
        assert_eq!(String::from_utf8(movements_csv(&s.movements)).unwrap(), CSV);
    }

    #[test]
    fn a_malformed_file_is_an_error_naming_the_record() {
        let bad = "hip_x_cm,trunk_deg\n1,x\n";
        let e = SavedSensitivity::parse_movements_csv(bad)
            .unwrap_err()
            .to_string();
        assert!(e.contains("record 1"), "{e}");
        let e = SavedSensitivity::parse_summary_json("{}")
            .unwrap_err()
            .to_string();
        assert!(e.contains(SENSITIVITY_JSON), "{e}");
    }

    #[test]
    fn the_table_writes_what_the_row_type_serialises() {
        let rows = SavedSensitivity::parse_movements_csv(CSV).unwrap();
        let mut w = csv::Writer::from_writer(Vec::new());
        for r in &rows {
            w.serialize(r).unwrap();
        }
        assert_eq!(movements_csv(&rows), w.into_inner().unwrap());
    }

    #[test]
    fn no_rows_still_write_the_header() {
        let text = String::from_utf8(movements_csv(&[])).unwrap();
        assert_eq!(text, CSV.lines().next().unwrap().to_string() + "\n");
    }
}
