//! What the figures and the report show of a nominal study, per adopted movement, in the units
//! they are drawn in (degrees, N/kg, N·m/kg).

use sitstand::api::StudyResults;
use sitstand::config::Objective;

/// Peak values of one movement under one objective (feasible movements only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peaks {
    pub hjcf_n_per_kg: f64,
    /// Peak gluteus maximus + peak hamstrings.
    pub hip_extensor_n_per_kg: f64,
}

/// One adopted movement.
#[derive(Debug, Clone, PartialEq)]
pub struct MovementRow {
    /// Adopted-movement index in the study.
    pub k: usize,
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    /// Seat-off hip flexion, knee flexion, ankle dorsiflexion (deg).
    pub seat_off_deg: [f64; 3],
    pub normal: bool,
    /// Peak hip extension moment, full dynamics (objective-independent).
    pub peak_hip_moment_nm_per_kg: f64,
    /// Per objective of the study (same order), `None` when not every frame was solved.
    pub peaks: Vec<Option<Peaks>>,
}

/// The study as the figures see it.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyView {
    pub objectives: Vec<Objective>,
    pub movements: Vec<MovementRow>,
}

impl StudyView {
    pub fn of(study: &StudyResults) -> StudyView {
        let mass = study.body.mass_kg;
        let movements = study
            .movements
            .iter()
            .enumerate()
            .map(|(k, m)| {
                let post = study.posture(k);
                let q = post.angles.expect("adopted postures are reachable");
                MovementRow {
                    k,
                    hip_x_cm: post.hip_x_cm,
                    trunk_deg: post.trunk_deg,
                    seat_off_deg: q.0.map(f64::to_degrees),
                    normal: m.normal,
                    peak_hip_moment_nm_per_kg: m.peak_moments_nm[0] / mass,
                    peaks: m
                        .outcomes
                        .iter()
                        .map(|o| {
                            o.feasible.then(|| Peaks {
                                hjcf_n_per_kg: o.peak_hjcf_n / mass,
                                hip_extensor_n_per_kg: o.peak_hip_extensor_force_n() / mass,
                            })
                        })
                        .collect(),
                }
            })
            .collect();
        StudyView {
            objectives: study.objectives.clone(),
            movements,
        }
    }

    /// Feasible movements of objective number `i`, with their peaks.
    pub fn feasible(&self, i: usize) -> impl Iterator<Item = (&MovementRow, Peaks)> {
        self.movements
            .iter()
            .filter_map(move |m| m.peaks[i].map(|p| (m, p)))
    }

    pub fn feasible_count(&self, i: usize) -> usize {
        self.feasible(i).count()
    }
}
