//! The results of a nominal study: everything any output of `sitstand reproduce` needs — the
//! postures and their filters, per adopted movement its peaks and per objective its outcome, the
//! summary and the comparison with the paper, the featured movements frame by frame, and the
//! curves the report's movement inspector plays — so that figures and the report are drawn from
//! results alone, without solving anything.
//!
//! The prepared frames (≈ 30 MB for the paper's grid) are not kept: every quantity drawn from them
//! is computed here.

use serde::{Deserialize, Serialize};

use super::compare::{compare, ComparisonRow};
use super::curves::StudyCurves;
use super::detail::{movement_details, MovementDetail};
use super::featured::FeaturedChoice;
use super::nominal::NominalStudy;
use super::solve::{MovementOutcome, ObjectiveSet};
use super::summary::Summary;
use crate::body::BodyModel;
use crate::config::{Objective, Scenario};
use crate::contact::HipContactModel;
use crate::control::{Cancelled, Control};
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::posture::SeatOffPosture;

/// One adopted movement of the study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementResult {
    /// Index of its seat-off posture in [`StudyResults::postures`].
    pub posture: usize,
    /// Seat-off hip flexion within the normal window.
    pub normal: bool,
    /// Per joint, the signed peak moment over the frames (N·m), full dynamics and gravity only.
    pub peak_moments_nm: [f64; 3],
    pub peak_static_moments_nm: [f64; 3],
    /// Per objective of the study ([`StudyResults::objectives`] order).
    pub outcomes: Vec<MovementOutcome>,
}

/// One featured movement: its adopted-movement index and, per objective, every frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FeaturedMovement {
    pub movement: usize,
    pub details: Vec<MovementDetail>,
}

/// The movements of Figs 4 and 6 (see [`FeaturedChoice`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FeaturedMovements {
    pub normal: Option<FeaturedMovement>,
    pub min_hjcf: Option<FeaturedMovement>,
    pub max_hjcf: Option<FeaturedMovement>,
}

/// A finished nominal study, as every output reads it.
///
/// ```
/// use sitstand::api::{self, Control, Scenario};
///
/// let scenario = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n",
///     "example",
/// )?;
/// let study = api::run_study(&scenario, &Control::default())?;
/// // Per adopted movement: its posture, and per objective its outcome.
/// let mass = study.body.mass_kg;
/// for (k, m) in study.movements.iter().enumerate() {
///     let j1 = &m.outcomes[0];
///     if j1.feasible {
///         let hip_deg = study.seat_off_hip_deg(k);
///         assert!(hip_deg > 50.0 && j1.peak_hjcf_n / mass > 5.0);
///     }
/// }
/// // The comparison with the paper, row by row.
/// assert!(study.comparison.iter().any(|r| r.key == "movements_adopted"));
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyResults {
    pub scenario: Scenario,
    pub body: BodyModel,
    pub contact: HipContactModel,
    pub params: MuscleParameters,
    /// Name of the muscle table's source and its SHA-256.
    pub muscle_table: String,
    pub muscle_table_digest: String,
    /// The objectives solved, in configured order.
    pub objectives: Vec<Objective>,
    pub frames_per_movement: usize,
    /// Every generated seat-off posture, in grid order, with the filters it fails.
    pub postures: Vec<SeatOffPosture>,
    /// The adopted movements, in grid order.
    pub movements: Vec<MovementResult>,
    /// `summary.json`.
    pub summary: Summary,
    /// `comparison.json`.
    pub comparison: Vec<ComparisonRow>,
    pub featured: FeaturedMovements,
    pub curves: StudyCurves,
}

impl StudyResults {
    /// Prepares, solves and summarises a (validated) scenario.
    pub fn run(
        scenario: &Scenario,
        table: &MuscleTable,
        control: &Control,
    ) -> Result<StudyResults, Cancelled> {
        let study = NominalStudy::run_controlled(scenario, table, control)?;
        control.check()?;
        Ok(StudyResults::of(study, table))
    }

    /// The results of a finished study (`table`: the one it was run with, for the featured
    /// movements' details).
    pub fn of(study: NominalStudy, table: &MuscleTable) -> StudyResults {
        let summary = Summary::of(&study);
        let comparison = compare(&summary);
        let choice = FeaturedChoice::of(&study);
        let p = &study.prepared;
        let set = ObjectiveSet::new(
            &study
                .objectives
                .iter()
                .map(|o| o.objective)
                .collect::<Vec<_>>(),
        )
        .expect("a study solves each objective once");
        let featured = |k: Option<usize>| {
            let k = k?;
            let post = p.posture(k);
            movement_details(&p.scenario, table, post.hip_x_cm, post.trunk_deg, set).map(
                |details| FeaturedMovement {
                    movement: k,
                    details,
                },
            )
        };
        let featured = FeaturedMovements {
            normal: featured(choice.normal),
            min_hjcf: featured(choice.min_hjcf),
            max_hjcf: featured(choice.max_hjcf),
        };
        let movements = (0..p.movements())
            .map(|k| MovementResult {
                posture: p.adopted[k],
                normal: p.normal[k],
                peak_moments_nm: p.peaks(k).dynamic_nm,
                peak_static_moments_nm: p.peaks(k).static_nm,
                outcomes: study.objectives.iter().map(|o| o.movements[k]).collect(),
            })
            .collect();
        StudyResults {
            scenario: p.scenario.clone(),
            body: p.body.clone(),
            contact: p.contact.clone(),
            params: study.params.clone(),
            muscle_table: study.table_name.clone(),
            muscle_table_digest: study.table_digest.clone(),
            objectives: set.as_slice().to_vec(),
            frames_per_movement: p.frames_per_movement,
            postures: p.postures.clone(),
            movements,
            summary,
            comparison,
            featured,
            curves: study.curves,
        }
    }

    /// The seat-off posture of adopted movement `k`.
    pub fn posture(&self, k: usize) -> &SeatOffPosture {
        &self.postures[self.movements[k].posture]
    }

    /// Seat-off hip flexion of adopted movement `k`, degrees.
    pub fn seat_off_hip_deg(&self, k: usize) -> f64 {
        self.posture(k)
            .angles
            .map_or(f64::NAN, |q| q.hip().to_degrees())
    }

    /// The adopted-movement index of each posture (`None`: rejected).
    pub fn movement_of_posture(&self) -> Vec<Option<usize>> {
        let mut of = vec![None; self.postures.len()];
        for (k, m) in self.movements.iter().enumerate() {
            of[m.posture] = Some(k);
        }
        of
    }

    /// Position of `objective` among the study's objectives.
    pub fn objective_index(&self, objective: Objective) -> Option<usize> {
        self.objectives.iter().position(|&o| o == objective)
    }
}
