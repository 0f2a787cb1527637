//! The movements the paper's Figs 4 and 6 feature, chosen from a nominal study's outcomes: the
//! normal movement (Fig. 6a, and Fig. 4's kinematics), and the movements of least and greatest
//! peak hip contact force (Figs 6b, 6c).

use serde::{Deserialize, Serialize};

use super::nominal::NominalStudy;

/// Adopted-movement indices of the featured movements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct FeaturedChoice {
    /// The normal movement solvable under every objective whose seat-off hip flexion is nearest
    /// the centre of the normal window (first in grid order on ties).
    pub normal: Option<usize>,
    /// The least peak contact force under the first objective (as in `summary.json`; first in
    /// grid order on ties).
    pub min_hjcf: Option<usize>,
    /// … the greatest.
    pub max_hjcf: Option<usize>,
}

impl FeaturedChoice {
    pub fn of(study: &NominalStudy) -> FeaturedChoice {
        let p = &study.prepared;
        let mass = p.body.mass_kg;
        let centre = p.scenario.postures.normal_hip_flexion_centre_deg;
        let feasible_everywhere =
            |k: usize| study.objectives.iter().all(|o| o.movements[k].feasible);
        let hip_deg = |k: usize| {
            p.posture(k)
                .angles
                .map_or(f64::NAN, |q| q.hip().to_degrees())
        };
        let normal = (0..p.movements())
            .filter(|&k| p.normal[k] && feasible_everywhere(k))
            .min_by(|&a, &b| {
                let d = |k: usize| (hip_deg(k) - centre).abs();
                d(a).total_cmp(&d(b))
            });
        let hjcf = |k: usize| {
            study
                .objectives
                .first()
                .map(|o| &o.movements[k])
                .filter(|m| m.feasible)
                .map(|m| m.peak_hjcf_n / mass)
        };
        let mut min: Option<(usize, f64)> = None;
        let mut max: Option<(usize, f64)> = None;
        for k in 0..p.movements() {
            if let Some(v) = hjcf(k) {
                if min.is_none_or(|(_, b)| v < b) {
                    min = Some((k, v));
                }
                if max.is_none_or(|(_, b)| v > b) {
                    max = Some((k, v));
                }
            }
        }
        FeaturedChoice {
            normal,
            min_hjcf: min.map(|x| x.0),
            max_hjcf: max.map(|x| x.0),
        }
    }
}
