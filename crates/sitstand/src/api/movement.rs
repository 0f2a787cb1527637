//! `run_movement` and `export_opensim`: one movement, frame by frame.

use serde::{Deserialize, Serialize};

use super::{inputs, within, Error};
use crate::body::BodyModel;
use crate::config::{Objective, Scenario};
use crate::contact::HipContactModel;
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::study::detail::{movement_details, MovementDetail};
use crate::study::solve::ObjectiveSet;

/// Which movement: the seat-off posture (on the scenario's grid or not) and the objectives.
///
/// ```
/// use sitstand::api::{MovementRequest, Objective};
///
/// let r = MovementRequest::new(14.0, 11.0);
/// assert_eq!(r.objectives, vec![Objective::ActivationSquared]);
/// let r = r.with_objective(Objective::StressSquared);
/// assert_eq!((r.hip_x_cm, r.objectives[0]), (14.0, Objective::StressSquared));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementRequest {
    /// Hip joint behind the ankle at seat-off, cm; allowed [-100, 200].
    pub hip_x_cm: f64,
    /// Trunk lean from vertical at seat-off, degrees, forward positive; allowed [-90, 120].
    pub trunk_deg: f64,
    /// Each at most once, solved together; the first is the one `movement.json` reports.
    pub objectives: Vec<Objective>,
}

impl MovementRequest {
    /// The movement at (`hip_x_cm`, `trunk_deg`) under J1.
    pub fn new(hip_x_cm: f64, trunk_deg: f64) -> MovementRequest {
        MovementRequest {
            hip_x_cm,
            trunk_deg,
            objectives: vec![Objective::ActivationSquared],
        }
    }

    /// The same movement under `objective`.
    pub fn with_objective(self, objective: Objective) -> MovementRequest {
        MovementRequest {
            objectives: vec![objective],
            ..self
        }
    }
}

/// One movement in full, with the model it was computed with.
///
/// ```
/// use sitstand::api::{self, MovementRequest, Objective, Scenario};
///
/// let mut request = MovementRequest::new(18.0, 67.0);
/// request.objectives = vec![Objective::ActivationSquared, Objective::StressSquared];
/// let m = api::run_movement(&Scenario::paper_default(), &request)?;
/// assert_eq!(m.details.len(), 2);
/// // Feasibility does not depend on the objective; this movement asks too much of the hip.
/// assert!(m.details.iter().all(|d| !d.outcome.feasible));
/// let worst = m.first().outcome.worst_shortfall.unwrap();
/// assert!(worst.shortfall_nm.abs() > 0.0);
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementResults {
    pub scenario: Scenario,
    pub body: BodyModel,
    pub contact: HipContactModel,
    pub params: MuscleParameters,
    pub muscle_table: String,
    pub muscle_table_digest: String,
    /// One per requested objective, in request order, each with every frame.
    pub details: Vec<MovementDetail>,
}

impl MovementResults {
    pub(super) fn new(
        scenario: &Scenario,
        table: &MuscleTable,
        details: Vec<MovementDetail>,
    ) -> MovementResults {
        MovementResults {
            scenario: scenario.clone(),
            body: BodyModel::from_scenario(scenario),
            contact: HipContactModel::from_scenario(scenario),
            params: MuscleParameters::from_scenario(scenario),
            muscle_table: table.source_name.clone(),
            muscle_table_digest: table.digest().to_string(),
            details,
        }
    }

    /// The detail of the first requested objective.
    pub fn first(&self) -> &MovementDetail {
        &self.details[0]
    }
}

fn objectives(list: &[Objective]) -> Result<ObjectiveSet, Error> {
    ObjectiveSet::new(list).map_err(|e| Error::Argument {
        argument: "objectives",
        message: e.to_string(),
    })
}

/// The movement from one seat-off posture, frame by frame: kinematics, inverse dynamics, muscle
/// forces and hip contact force under each requested objective (in one pass). A posture the
/// paper's filters reject is still computed, its rejections recorded; a posture the leg cannot
/// reach is an error.
///
/// ```
/// use sitstand::api::{self, MovementRequest, Objective, Scenario};
///
/// let m = api::run_movement(
///     &Scenario::paper_default(),
///     &MovementRequest::new(14.0, 11.0).with_objective(Objective::StressSquared),
/// )?;
/// let d = m.first();
/// assert_eq!(d.objective, Objective::StressSquared);
/// assert_eq!(d.frames.len(), 156);
/// assert!(d.outcome.feasible);
/// // Peak hip contact force per leg, in body weights.
/// let bw = d.outcome.peak_hjcf_n / (m.body.mass_kg * m.body.gravity_m_per_s2);
/// assert!(bw > 1.0 && bw < 5.0);
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_movement(
    scenario: &Scenario,
    request: &MovementRequest,
) -> Result<MovementResults, Error> {
    within("hip_x_cm", request.hip_x_cm, -100.0, 200.0)?;
    within("trunk_deg", request.trunk_deg, -90.0, 120.0)?;
    let set = objectives(&request.objectives)?;
    let table = inputs(scenario)?;
    let details = movement_details(scenario, &table, request.hip_x_cm, request.trunk_deg, set)
        .ok_or(Error::Unreachable {
            hip_x_cm: request.hip_x_cm,
            hip_height_m: scenario.chair.seat_off_hip_height_m(),
        })?;
    Ok(MovementResults::new(scenario, &table, details))
}

/// Default frame spacing of an OpenSim export (s). Finer than the study's 0.01 s because
/// OpenSim's inverse-dynamics tool differentiates the coordinates through natural quintic
/// splines, whose end conditions (third and fourth derivatives zero) bias the accelerations of
/// the first and last frames of a cosine movement: the moments then differ from sitstand's by up
/// to ~1e-3 N·m at 10 ms and ~1.5e-5 N·m at 1 ms (the error falls as the step squared;
/// docs/opensim.md).
///
/// ```
/// assert_eq!(sitstand::api::DEFAULT_EXPORT_TIME_STEP_S, 0.001);
/// ```
pub const DEFAULT_EXPORT_TIME_STEP_S: f64 = 0.001;

/// Which movement to export.
///
/// ```
/// use sitstand::api::{ExportRequest, MovementRequest, DEFAULT_EXPORT_TIME_STEP_S};
///
/// let r = ExportRequest { movement: MovementRequest::new(14.0, 11.0), time_step_s: None };
/// assert_eq!(r.time_step_s.unwrap_or(DEFAULT_EXPORT_TIME_STEP_S), 0.001);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExportRequest {
    pub movement: MovementRequest,
    /// Frame spacing (s), replacing the scenario's `movement.time_step_s`; `None`:
    /// [`DEFAULT_EXPORT_TIME_STEP_S`].
    pub time_step_s: Option<f64>,
}

/// A movement ready for OpenSim.
///
/// ```
/// use sitstand::api::{self, ExportRequest, MovementRequest, Scenario};
///
/// let request = ExportRequest { movement: MovementRequest::new(14.0, 11.0), time_step_s: Some(0.01) };
/// let e = api::export_opensim(&Scenario::paper_default(), &request)?;
/// assert_eq!((e.time_step_s, e.movement.scenario.movement.time_step_s), (0.01, 0.01));
/// assert!(!e.description.contains('='));
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OpenSimExport {
    pub movement: MovementResults,
    pub time_step_s: f64,
    /// One line identifying the movement in every file's header.
    pub description: String,
}

/// One movement sampled finely for OpenSim (see [`DEFAULT_EXPORT_TIME_STEP_S`]); the files
/// (model, motion, inverse dynamics, muscle forces, contact force, the motion on
/// gait10dof18musc) are built from it by `sitstand_report::files::export_opensim`.
///
/// ```
/// use sitstand::api::{self, ExportRequest, MovementRequest, Scenario};
///
/// let e = api::export_opensim(
///     &Scenario::paper_default(),
///     &ExportRequest { movement: MovementRequest::new(14.0, 11.0), time_step_s: Some(0.005) },
/// )?;
/// assert_eq!(e.movement.first().frames.len(), 311);
/// assert!(e.description.starts_with("seat-off hip 14 cm behind the ankle"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn export_opensim(
    scenario: &Scenario,
    request: &ExportRequest,
) -> Result<OpenSimExport, Error> {
    within("hip_x_cm", request.movement.hip_x_cm, -100.0, 200.0)?;
    within("trunk_deg", request.movement.trunk_deg, -90.0, 120.0)?;
    let time_step_s = request.time_step_s.unwrap_or(DEFAULT_EXPORT_TIME_STEP_S);
    let scenario = scenario
        .with_number("movement.time_step_s", time_step_s)
        .map_err(|e| Error::Argument {
            argument: "time_step_s",
            message: e.to_string(),
        })?;
    let movement = run_movement(&scenario, &request.movement)?;
    let d = movement.first();
    let q = d
        .posture
        .and_then(|p| p.angles)
        .expect("run_movement sets a reachable posture");
    let description = format!(
        "seat-off hip {} cm behind the ankle, trunk {} deg forward (hip flexion {:.3}, knee flexion {:.3}, ankle dorsiflexion {:.3} deg), duration {} s, {} frames",
        request.movement.hip_x_cm,
        request.movement.trunk_deg,
        q.hip().to_degrees(),
        q.knee().to_degrees(),
        q.ankle().to_degrees(),
        scenario.movement.duration_s,
        d.frames.len()
    );
    Ok(OpenSimExport {
        movement,
        time_step_s,
        description,
    })
}
