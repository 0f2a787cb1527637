//! One movement in full, frame by frame: what `sitstand movement` and `sitstand analyze` write.

use serde::{Deserialize, Serialize};

use super::prepare::{moment_peaks, prepare_frame, PreparedFrame};
use super::solve::{MovementOutcome, MovementSolver, ObjectiveSet, Stop};
use crate::body::BodyModel;
use crate::config::{Objective, Scenario};
use crate::contact::HipContactModel;
use crate::joint::JointAngles;
use crate::muscle::table::MuscleTable;
use crate::muscle::{MuscleParameters, MUSCLE_COUNT};
use crate::optim::FrameStatus;
use crate::posture::{self, Rejection, SeatOffPosture};
use crate::trajectory::{is_balanced, JointState, Movement};

/// One frame, everything included (per leg, SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrameDetail {
    pub time_s: f64,
    pub angles_rad: JointAngles,
    pub velocities_rad_per_s: JointAngles,
    pub accelerations_rad_per_s2: JointAngles,
    pub moments_nm: [f64; 3],
    pub static_moments_nm: [f64; 3],
    pub hip_force_n: [f64; 2],
    pub forces_n: [f64; MUSCLE_COUNT],
    pub max_forces_n: [f64; MUSCLE_COUNT],
    pub fibre_length_ratio: [f64; MUSCLE_COUNT],
    pub fibre_length_rate_per_s: [f64; MUSCLE_COUNT],
    pub reserves_nm: [f64; 3],
    pub hjcf_n: [f64; 2],
    pub hjcf_magnitude_n: f64,
    pub hip_muscle_directions: [[f64; 2]; 4],
    pub status: FrameStatus,
}

impl FrameDetail {
    pub fn feasible(&self) -> bool {
        self.status.is_optimal()
    }
}

/// A movement in full.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementDetail {
    pub posture: Option<SeatOffPosture>,
    pub normal: bool,
    pub objective: Objective,
    pub frames: Vec<FrameDetail>,
    pub outcome: MovementOutcome,
    pub peak_moments_nm: [f64; 3],
    pub peak_static_moments_nm: [f64; 3],
}

/// The movement from the seat-off posture (hip `hip_x_cm` behind the ankle, trunk `trunk_deg`),
/// on the grid or not, under one objective. `None` when the leg cannot reach that hip position; a
/// posture the filters reject is still computed, with its rejections recorded.
pub fn movement_detail(
    scenario: &Scenario,
    table: &MuscleTable,
    hip_x_cm: f64,
    trunk_deg: f64,
    objective: Objective,
) -> Option<MovementDetail> {
    movement_details(
        scenario,
        table,
        hip_x_cm,
        trunk_deg,
        ObjectiveSet::single(objective),
    )
    .map(|mut d| d.remove(0))
}

/// [`movement_detail`] under every objective of a set, solved in one pass (one detail per
/// objective, in the set's order).
pub fn movement_details(
    scenario: &Scenario,
    table: &MuscleTable,
    hip_x_cm: f64,
    trunk_deg: f64,
    objectives: ObjectiveSet,
) -> Option<Vec<MovementDetail>> {
    let body = BodyModel::from_scenario(scenario);
    let mut p = posture::posture_at(scenario, &body, 0, hip_x_cm, trunk_deg);
    let q0 = p.angles?;
    if !is_balanced(scenario, &body, &q0) {
        p.rejections.insert(Rejection::Balance);
    }
    let movement = Movement::new(q0, &scenario.movement);
    let states: Vec<JointState> = (0..movement.frames())
        .map(|i| movement.joint_state(i))
        .collect();
    let mut details = details_from_states(scenario, &body, table, &states, objectives);
    let normal = posture::is_normal(scenario, &p);
    for d in &mut details {
        d.normal = normal;
        d.posture = Some(p);
    }
    Some(details)
}

/// Inverse dynamics, static optimisation and contact force along any sequence of joint states
/// (prescribed cosine movements, or measured kinematics), under one objective.
pub fn detail_from_states(
    scenario: &Scenario,
    body: &BodyModel,
    table: &MuscleTable,
    states: &[JointState],
    objective: Objective,
) -> MovementDetail {
    details_from_states(
        scenario,
        body,
        table,
        states,
        ObjectiveSet::single(objective),
    )
    .remove(0)
}

/// [`detail_from_states`] under every objective of a set, in one pass through the
/// [`MovementSolver`] (one detail per objective, in the set's order).
pub fn details_from_states(
    scenario: &Scenario,
    body: &BodyModel,
    table: &MuscleTable,
    states: &[JointState],
    objectives: ObjectiveSet,
) -> Vec<MovementDetail> {
    let contact = HipContactModel::from_scenario(scenario);
    let prepared: Vec<PreparedFrame> = states
        .iter()
        .map(|js| prepare_frame(body, &contact, table, js))
        .collect();
    details_from_prepared(scenario, states, &prepared, objectives)
}

/// [`details_from_states`] from frames already prepared — e.g. with the joint moments and hip
/// force of a measured ground reaction in place of the top-down ones (`prepared[i]` belongs to
/// `states[i]`).
pub fn details_from_prepared(
    scenario: &Scenario,
    states: &[JointState],
    prepared: &[PreparedFrame],
    objectives: ObjectiveSet,
) -> Vec<MovementDetail> {
    let params = MuscleParameters::from_scenario(scenario);
    let mut frames: Vec<Vec<FrameDetail>> = (0..objectives.len())
        .map(|_| Vec::with_capacity(states.len()))
        .collect();
    let mut solver = MovementSolver::new(&scenario.optimisation, objectives);
    let outcomes = solver.solve_visiting(prepared, &params, Stop::Never, |v| {
        let js = &states[v.index];
        let frame = v.frame;
        for (out, s) in frames.iter_mut().zip(v.solved) {
            let s = s.expect("no objective stops early");
            let (sol, hjcf) = (s.solution, s.hjcf_n);
            out.push(FrameDetail {
                time_s: js.time_s,
                angles_rad: js.angles,
                velocities_rad_per_s: js.velocities,
                accelerations_rad_per_s2: js.accelerations,
                moments_nm: frame.moments_nm,
                static_moments_nm: frame.static_moments_nm,
                hip_force_n: frame.hip_force_n,
                forces_n: sol.forces_n,
                max_forces_n: *v.max_forces_n,
                fibre_length_ratio: frame.fibre_length_ratio,
                fibre_length_rate_per_s: frame.fibre_length_rate_per_s,
                reserves_nm: sol.reserves_nm,
                hjcf_n: hjcf,
                hjcf_magnitude_n: hjcf[0].hypot(hjcf[1]),
                hip_muscle_directions: frame.hip_muscle_directions,
                status: sol.status,
            });
        }
    });
    let peaks = moment_peaks(prepared);
    objectives
        .as_slice()
        .iter()
        .zip(frames)
        .zip(outcomes.as_slice())
        .map(|((&objective, frames), &outcome)| MovementDetail {
            posture: None,
            normal: false,
            objective,
            frames,
            outcome,
            peak_moments_nm: peaks.dynamic_nm,
            peak_static_moments_nm: peaks.static_nm,
        })
        .collect()
}
