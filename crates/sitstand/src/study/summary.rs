//! The paper's quantities from a nominal study \[P Results, Fig. 5, Fig. 6, Table 2\]; the
//! serialised form is the stable `summary.json` contract (fields are added, never renamed).
//!
//! Definitions \[I, paper-spec §10–11\]: a movement's "peak" moment is the signed value of largest
//! magnitude over its frames; muscle peaks are maxima. Per objective, statistics use the feasible
//! movements only (every frame solved). Forces and moments are per leg, divided by body mass.
//! SDs are sample SDs. "Quadriceps" is peak vastus + peak rectus femoris; "extensor sum" is
//! peak gluteus maximus + peak hamstrings + quadriceps (Table 2's sums add up exactly so).

use serde::{Deserialize, Serialize};

use super::headline::{seat_off_hip_deg, Headline};
use super::nominal::NominalStudy;
use super::solve::MovementOutcome;
use super::stats::{LinearFit, MeanSd};
use crate::config::Objective;
use crate::joint::Joint;
use crate::muscle::Muscle;
use crate::posture::Rejection;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AnglesDeg {
    pub hip: f64,
    pub knee: f64,
    pub ankle: f64,
}

/// Table 2's static-component rows (N·m/kg).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Table2Static {
    pub min_peak_hip_extension_nm_per_kg: f64,
    pub min_peak_knee_extension_nm_per_kg: f64,
    pub min_peak_ankle_plantarflexion_nm_per_kg: f64,
    pub mean_sum_peak_hip_knee_nm_per_kg: f64,
}

/// Peak contact force against seat-off hip angle, with the contract's names.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HjcfFit {
    pub slope_n_per_kg_per_deg: f64,
    pub intercept_n_per_kg: f64,
    pub r_squared: f64,
    pub n: usize,
}

/// One movement identified by its seat-off posture (Fig. 6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MovementRef {
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub seat_off_hip_deg: f64,
    pub seat_off_knee_deg: f64,
    pub seat_off_ankle_deg: f64,
    pub peak_hjcf_n_per_kg: f64,
}

/// Mean peak muscle forces (N/kg).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExtensorForces {
    pub gluteus_maximus: f64,
    pub hamstrings: f64,
    pub quadriceps: f64,
    pub extensor_sum: f64,
    /// Every muscle's mean peak, keyed by muscle.
    pub per_muscle: [(Muscle, f64); 8],
    pub n: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AllAndNormal<T> {
    pub all: Option<T>,
    pub normal: Option<T>,
}

/// Frames without an optimal solution, each counted at the joint with its largest unmet moment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InfeasibleFrames {
    pub total: u64,
    pub hip: u64,
    pub knee: u64,
    pub ankle: u64,
    /// Movements whose worst shortfall was at each joint.
    pub movements_by_worst_joint: [(Joint, usize); 3],
}

/// The per-objective results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveSummary {
    pub objective: Objective,
    pub symbol: String,
    pub movements_feasible: usize,
    pub movements_infeasible: usize,
    pub normal_movements_feasible: usize,
    pub normal_peak_hjcf_n_per_kg: Option<MeanSd>,
    pub fit_peak_hjcf_vs_seat_off_hip: Option<HjcfFit>,
    /// Fig. 5: peak hip extensor force (peak GMAX + peak HAM, N/kg) against seat-off hip (deg).
    pub fit_peak_hip_extensor_force_vs_seat_off_hip: Option<LinearFit>,
    /// Fig. 5: peak hip extension moment (N·m/kg) against seat-off hip (deg), feasible movements.
    pub fit_peak_hip_extension_moment_vs_seat_off_hip: Option<LinearFit>,
    /// Fig. 5b: peak contact force (N/kg) against peak hip extension moment (N·m/kg).
    pub fit_peak_hjcf_vs_peak_hip_extension_moment: Option<LinearFit>,
    pub min_peak_hjcf: Option<MovementRef>,
    pub max_peak_hjcf: Option<MovementRef>,
    pub mean_peak_muscle_force_n_per_kg: AllAndNormal<ExtensorForces>,
    pub infeasible_frames: InfeasibleFrames,
}

/// `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub postures_generated: usize,
    pub movements_adopted: usize,
    pub movements_normal: usize,
    /// Postures rejected for each reason (a posture may have several).
    pub rejections: Vec<(String, usize)>,
    pub mean_seat_off_angles_deg: AnglesDeg,
    /// Over all normal movements (objective-independent), full dynamics.
    pub normal_peak_hip_extension_moment_nm_per_kg: Option<MeanSd>,
    pub table2_static: Table2Static,
    pub objectives: std::collections::BTreeMap<String, ObjectiveSummary>,
    pub provenance: Provenance,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub program: String,
    pub version: String,
    /// The scenario's preset: `literature` or `paper-calibrated` (calibrated to the paper's
    /// results, not published parameter values).
    pub preset: crate::config::Preset,
    /// The model in one line ([`crate::config::Scenario::model_line`]).
    pub model: String,
    pub configuration_digest: String,
    pub muscle_table: String,
    pub muscle_table_digest: String,
    pub frames_per_movement: usize,
    pub frame_problems_solved: usize,
}

impl Summary {
    pub fn of(study: &NominalStudy) -> Summary {
        let p = &study.prepared;
        let mass = p.body.mass_kg;
        let n = p.movements();
        let deg = |k: usize, j: Joint| {
            p.posture(k)
                .angles
                .map_or(f64::NAN, |q| q.get(j).to_degrees())
        };
        let mean_angle = |j: Joint| (0..n).map(|k| deg(k, j)).sum::<f64>() / n as f64; // NaN (null in JSON) when nothing is adopted
        let normal: Vec<usize> = (0..n).filter(|&k| p.normal[k]).collect();

        let min_abs_static = |j: Joint| {
            (0..n)
                .map(|k| p.peaks(k).static_nm[j.index()])
                .min_by(|a, b| a.abs().total_cmp(&b.abs()))
                .map_or(f64::NAN, |v| v / mass)
        };
        let mean_sum = (0..n)
            .map(|k| (p.peaks(k).static_nm[0] + p.peaks(k).static_nm[1]) / mass)
            .sum::<f64>()
            / n as f64; // NaN (null in JSON) when nothing is adopted

        let mut rejections = Vec::new();
        for r in Rejection::ALL {
            let count = p
                .postures
                .iter()
                .filter(|q| q.rejections.contains(r))
                .count();
            rejections.push((r.key().to_string(), count));
        }

        let objectives = study
            .objectives
            .iter()
            .map(|o| {
                (
                    o.objective.key().to_string(),
                    objective_summary(study, o.objective, &o.movements),
                )
            })
            .collect();

        Summary {
            postures_generated: p.postures.len(),
            movements_adopted: n,
            movements_normal: normal.len(),
            rejections,
            mean_seat_off_angles_deg: AnglesDeg {
                hip: mean_angle(Joint::Hip),
                knee: mean_angle(Joint::Knee),
                ankle: mean_angle(Joint::Ankle),
            },
            normal_peak_hip_extension_moment_nm_per_kg: MeanSd::of(
                normal.iter().map(|&k| p.peaks(k).dynamic_nm[0] / mass),
            ),
            table2_static: Table2Static {
                min_peak_hip_extension_nm_per_kg: min_abs_static(Joint::Hip),
                min_peak_knee_extension_nm_per_kg: min_abs_static(Joint::Knee),
                min_peak_ankle_plantarflexion_nm_per_kg: min_abs_static(Joint::Ankle),
                mean_sum_peak_hip_knee_nm_per_kg: mean_sum,
            },
            objectives,
            provenance: Provenance {
                program: "sitstand".to_string(),
                version: env!("CARGO_PKG_VERSION").to_string(),
                preset: p.scenario.preset,
                model: p.scenario.model_line(),
                configuration_digest: p.scenario.digest(),
                muscle_table: study.table_name.clone(),
                muscle_table_digest: study.table_digest.clone(),
                frames_per_movement: p.frames_per_movement,
                frame_problems_solved: p.frames_per_movement * n * study.objectives.len(),
            },
        }
    }
}

fn fit(points: impl IntoIterator<Item = (f64, f64)>) -> Option<LinearFit> {
    LinearFit::of(points)
}

/// Peak GMAX + peak HAM (N): the paper's "peak hip extensor muscle force".
pub fn peak_hip_extensor_force_n(o: &MovementOutcome) -> f64 {
    o.peak_forces_n[Muscle::GluteusMaximus.index()] + o.peak_forces_n[Muscle::Hamstrings.index()]
}

impl MovementOutcome {
    /// Peak GMAX + peak HAM (N): the paper's "peak hip extensor muscle force".
    pub fn peak_hip_extensor_force_n(&self) -> f64 {
        peak_hip_extensor_force_n(self)
    }
}

fn extensor_forces(outcomes: &[&MovementOutcome], mass: f64) -> Option<ExtensorForces> {
    if outcomes.is_empty() {
        return None;
    }
    let mean = |m: Muscle| {
        outcomes
            .iter()
            .map(|o| o.peak_forces_n[m.index()])
            .sum::<f64>()
            / outcomes.len() as f64
            / mass
    };
    let gmax = mean(Muscle::GluteusMaximus);
    let ham = mean(Muscle::Hamstrings);
    let quad = mean(Muscle::Vastus) + mean(Muscle::RectusFemoris);
    Some(ExtensorForces {
        gluteus_maximus: gmax,
        hamstrings: ham,
        quadriceps: quad,
        extensor_sum: gmax + ham + quad,
        per_muscle: Muscle::ALL.map(|m| (m, mean(m))),
        n: outcomes.len(),
    })
}

fn objective_summary(
    study: &NominalStudy,
    objective: Objective,
    outcomes: &[MovementOutcome],
) -> ObjectiveSummary {
    let p = &study.prepared;
    let mass = p.body.mass_kg;
    let headline = Headline::of(p, outcomes);
    let feasible: Vec<usize> = (0..outcomes.len())
        .filter(|&k| outcomes[k].feasible)
        .collect();
    let feasible_normal: Vec<usize> = feasible.iter().copied().filter(|&k| p.normal[k]).collect();
    let hip_deg = |k: usize| seat_off_hip_deg(p, k);
    let hjcf = |k: usize| outcomes[k].peak_hjcf_n / mass;
    let hip_moment = |k: usize| p.peaks(k).dynamic_nm[0] / mass;
    let movement_ref = |k: usize| {
        let post = p.posture(k);
        let q = post.angles.expect("adopted postures are reachable");
        MovementRef {
            hip_x_cm: post.hip_x_cm,
            trunk_deg: post.trunk_deg,
            seat_off_hip_deg: q.hip().to_degrees(),
            seat_off_knee_deg: q.knee().to_degrees(),
            seat_off_ankle_deg: q.ankle().to_degrees(),
            peak_hjcf_n_per_kg: hjcf(k),
        }
    };

    let mut frames = InfeasibleFrames {
        total: 0,
        hip: 0,
        knee: 0,
        ankle: 0,
        movements_by_worst_joint: [(Joint::Hip, 0), (Joint::Knee, 0), (Joint::Ankle, 0)],
    };
    for o in outcomes {
        frames.total += o.infeasible_frames as u64;
        let [hip, knee, ankle] = o.infeasible_frames_by_joint;
        frames.hip += hip as u64;
        frames.knee += knee as u64;
        frames.ankle += ankle as u64;
        if let Some(w) = o.worst_shortfall {
            frames.movements_by_worst_joint[w.joint.index()].1 += 1;
        }
    }

    let refs = |ks: &[usize]| ks.iter().map(|&k| &outcomes[k]).collect::<Vec<_>>();
    ObjectiveSummary {
        objective,
        symbol: objective.symbol().to_string(),
        movements_feasible: headline.feasible,
        movements_infeasible: outcomes.len() - headline.feasible,
        normal_movements_feasible: headline.normal_feasible,
        normal_peak_hjcf_n_per_kg: headline.normal_peak_hjcf,
        fit_peak_hjcf_vs_seat_off_hip: headline.fit.map(|f| HjcfFit {
            slope_n_per_kg_per_deg: f.slope,
            intercept_n_per_kg: f.intercept,
            r_squared: f.r_squared,
            n: f.n,
        }),
        fit_peak_hip_extensor_force_vs_seat_off_hip: fit(feasible
            .iter()
            .map(|&k| (hip_deg(k), peak_hip_extensor_force_n(&outcomes[k]) / mass))),
        fit_peak_hip_extension_moment_vs_seat_off_hip: fit(feasible
            .iter()
            .map(|&k| (hip_deg(k), hip_moment(k)))),
        fit_peak_hjcf_vs_peak_hip_extension_moment: fit(feasible
            .iter()
            .map(|&k| (hip_moment(k), hjcf(k)))),
        min_peak_hjcf: headline.min_movement.map(movement_ref),
        max_peak_hjcf: headline.max_movement.map(movement_ref),
        mean_peak_muscle_force_n_per_kg: AllAndNormal {
            all: extensor_forces(&refs(&feasible), mass),
            normal: extensor_forces(&refs(&feasible_normal), mass),
        },
        infeasible_frames: frames,
    }
}
