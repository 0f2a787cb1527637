//! A measured rise back on the paper's map: its seat-off posture in the paper's terms (hip joint
//! x_p behind the ankle, trunk lean φ) beside the synthetic movements of the same body and seat.
//!
//! The seat is the one the recording implies: the seat-off hip height measured (of sitstand's
//! planar leg) minus `chair.hip_above_seat_m`. Two synthetic movements (the paper's cosine from a
//! seat-off posture to standing, [`crate::whatif::search::Evaluator`]):
//!
//! - **at the measured posture**: x_p and φ as measured, with the filters it fails (reach,
//!   seat-off windows, balance), solved whatever they are;
//! - **the nearest qualifying one**: the grid posture (the scenario's 1 cm × 1° lattice) nearest to
//!   the measured one — distance in grid steps, √(Δi² + Δj²), ties to the lower index — that passes
//!   every filter and whose every frame the muscles can produce: the nearest movement the paper's
//!   Fig. 5 would show.

use serde::{Deserialize, Serialize};

use crate::config::{Objective, Scenario};
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::whatif::keys::SEAT_HEIGHT;
use crate::whatif::search::{Candidate, Evaluator, Lattice, Rejecting};

/// A synthetic movement as the map shows it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwinMovement {
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub seat_off_hip_flexion_deg: Option<f64>,
    pub adopted: bool,
    pub feasible: bool,
    pub peak_hjcf_n: Option<f64>,
    pub peak_hjcf_n_per_kg: Option<f64>,
    pub peak_hjcf_time_s: Option<f64>,
}

/// The synthetic movements beside a measured rise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SyntheticTwin {
    pub seat_height_m: f64,
    /// The measured posture as a synthetic movement, and the filters it fails (`+`-joined keys).
    pub at_measured_posture: TwinMovement,
    pub measured_posture_rejections: String,
    /// The nearest grid movement that passes every filter and is solvable, when there is one.
    pub nearest_qualifying: Option<TwinMovement>,
    /// Its distance in grid steps.
    pub nearest_distance_steps: Option<f64>,
}

fn twin_of(c: &Candidate, mass: f64) -> TwinMovement {
    let o = c.outcome.filter(|o| o.feasible);
    TwinMovement {
        hip_x_cm: c.hip_x_cm,
        trunk_deg: c.trunk_deg,
        seat_off_hip_flexion_deg: c.angles.map(|q| q.hip().to_degrees()),
        adopted: c.rejections.is_empty(),
        feasible: o.is_some(),
        peak_hjcf_n: o.map(|o| o.peak_hjcf_n),
        peak_hjcf_n_per_kg: o.map(|o| o.peak_hjcf_n / mass),
        peak_hjcf_time_s: o.map(|o| o.peak_hjcf_time_s),
    }
}

/// The scenario whose seat puts the seat-off hip at `seat_off_hip_height_m`.
pub fn seat_scenario(person: &Scenario, seat_off_hip_height_m: f64) -> Result<Scenario, String> {
    let seat = seat_off_hip_height_m - person.chair.hip_above_seat_m;
    person
        .with_number(SEAT_HEIGHT, seat)
        .map_err(|e| format!("the measured seat-off hip height {seat_off_hip_height_m:.3} m implies a seat {seat:.3} m high, which the scenario refuses: {e}"))
}

/// The synthetic movements beside a rise whose seat-off posture is `hip_x_cm`, `trunk_deg` at
/// hip height `seat_off_hip_height_m`, for the person of `person`.
pub fn synthetic_twin(
    person: &Scenario,
    table: &MuscleTable,
    objective: Objective,
    hip_x_cm: f64,
    trunk_deg: f64,
    seat_off_hip_height_m: f64,
) -> Result<SyntheticTwin, String> {
    let scenario = seat_scenario(person, seat_off_hip_height_m)?;
    let ev = Evaluator::new(&scenario, table, objective);
    let params = MuscleParameters::from_scenario(&scenario);
    let mass = scenario.body.mass_kg;
    let at = ev.posture(hip_x_cm, trunk_deg, Rejecting::Every);
    let at = ev.solve_anyway(&at, &params, false);
    let lattice = Lattice::of(&scenario.postures);
    let (fi, fj) = (
        (hip_x_cm - lattice.hip_x_min_cm) / lattice.hip_x_step_cm,
        (trunk_deg - lattice.trunk_min_deg) / lattice.trunk_step_deg,
    );
    let (ci, cj) = lattice.index_of(hip_x_cm, trunk_deg);
    let (ci, cj) = (
        ci.clamp(0, lattice.hip_x_count as i64 - 1),
        cj.clamp(0, lattice.trunk_count as i64 - 1),
    );
    let reach = lattice.hip_x_count.max(lattice.trunk_count) as i64;
    let mut nearest: Option<(f64, Candidate)> = None;
    for r in 0..=reach {
        // Every point of the ring at Chebyshev distance r from (ci, cj).
        let mut ring = Vec::new();
        for i in ci - r..=ci + r {
            for j in cj - r..=cj + r {
                if (i - ci).abs().max((j - cj).abs()) == r && lattice.contains(i, j) {
                    ring.push((i, j));
                }
            }
        }
        for (i, j) in ring {
            let d = ((i as f64 - fi).powi(2) + (j as f64 - fj).powi(2)).sqrt();
            if nearest.as_ref().is_some_and(|(best, _)| *best <= d) {
                continue;
            }
            let (x, t) = lattice.at(i, j);
            let c = ev.evaluate(x, t, &params, Rejecting::UntilFirst);
            if c.qualifies() {
                nearest = Some((d, c));
            }
        }
        // A ring at Chebyshev distance r holds no point nearer than r − 1 (Euclidean).
        if nearest.as_ref().is_some_and(|(d, _)| *d <= r as f64 - 1.0) {
            break;
        }
    }
    Ok(SyntheticTwin {
        seat_height_m: scenario.chair.seat_height_m,
        at_measured_posture: twin_of(&at, mass),
        measured_posture_rejections: at.rejections.to_key_string(),
        nearest_distance_steps: nearest.as_ref().map(|(d, _)| *d),
        nearest_qualifying: nearest.map(|(_, c)| twin_of(&c, mass)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_posture_is_its_own_nearest_twin() {
        let s = Scenario::paper_default();
        let table = MuscleTable::embedded_default();
        let h = s.chair.seat_off_hip_height_m();
        let t = synthetic_twin(&s, &table, Objective::ActivationSquared, 16.0, 17.0, h).unwrap();
        assert!((t.seat_height_m - s.chair.seat_height_m).abs() < 1e-12);
        let n = t.nearest_qualifying.unwrap();
        assert_eq!((n.hip_x_cm, n.trunk_deg), (16.0, 17.0));
        assert_eq!(t.nearest_distance_steps, Some(0.0));
        assert_eq!(t.at_measured_posture.peak_hjcf_n, n.peak_hjcf_n);
        // Off the grid and out of the windows: the nearest qualifying movement is elsewhere.
        let far = synthetic_twin(&s, &table, Objective::ActivationSquared, 2.0, 3.5, h).unwrap();
        assert!(!far.at_measured_posture.adopted);
        assert!(far.nearest_distance_steps.unwrap() > 1.0);
        assert!(far.nearest_qualifying.unwrap().feasible);
    }
}
