//! Everything of a study that does not depend on muscle parameters or the objective, computed once:
//! the seat-off grid and its filters, and per adopted movement and frame the joint moments (full
//! and static), the hip joint force, the fibre-length ratios and their rates, and the hip
//! muscles' lines of action. Sensitivity trials and both objectives reuse it.

use rayon::prelude::*;

use crate::body::kinematics::pose;
use crate::body::BodyModel;
use crate::config::Scenario;
use crate::contact::HipContactModel;
use crate::control::{Cancelled, Control};
use crate::dynamics::{inverse_dynamics, Component};
use crate::muscle::table::MuscleTable;
use crate::muscle::{Muscle, MUSCLE_COUNT};
use crate::posture::{self, SeatOffPosture};
use crate::study::stats::signed_peak;
use crate::trajectory::{apply_balance_filter, JointState, Movement};

/// Objective-independent data of one frame of one movement (per leg, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedFrame {
    pub time_s: f64,
    /// Hip extension, knee extension, ankle plantarflexion moments (N·m), full dynamics.
    pub moments_nm: [f64; 3],
    /// The same with gravity only.
    pub static_moments_nm: [f64; 3],
    /// Force of the thigh on the HAT (N): v_HJF of Eq. 7.
    pub hip_force_n: [f64; 2],
    /// L̃ per muscle.
    pub fibre_length_ratio: [f64; MUSCLE_COUNT],
    /// dL̃/dt per muscle (optimal fibre lengths per second).
    pub fibre_length_rate_per_s: [f64; MUSCLE_COUNT],
    /// Unit pull directions on the pelvis of the four hip muscles (see [`crate::contact`]).
    pub hip_muscle_directions: [[f64; 2]; 4],
    /// The table's posture-dependent moment arms r(θ) at this frame (m, [`Muscle::CROSSINGS`]
    /// order, f32 to keep frames small; zeros for a table without them). Used only under
    /// `muscles.moment_arms = "posture"` (`MuscleParameters::frame_moment_arms`).
    pub moment_arms_m: [f32; crate::muscle::CROSSING_COUNT],
}

/// Peaks of a movement's joint moments: per joint, the signed value of largest magnitude.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MomentPeaks {
    pub dynamic_nm: [f64; 3],
    pub static_nm: [f64; 3],
}

/// The prepared study: postures with their filters, and the frames of every adopted movement.
#[derive(Debug, Clone)]
pub struct PreparedStudy {
    pub scenario: Scenario,
    pub body: BodyModel,
    pub contact: HipContactModel,
    pub postures: Vec<SeatOffPosture>,
    /// Posture index of each adopted movement, in grid order.
    pub adopted: Vec<usize>,
    /// Whether each adopted movement is "normal".
    pub normal: Vec<bool>,
    pub frames_per_movement: usize,
    frames: Vec<PreparedFrame>,
    peaks: Vec<MomentPeaks>,
}

impl PreparedStudy {
    /// Builds the grid, filters it and prepares every adopted movement (in parallel; the result
    /// does not depend on the thread count).
    pub fn new(scenario: &Scenario, table: &MuscleTable) -> PreparedStudy {
        Self::new_controlled(scenario, table, &Control::default())
            .expect("a preparation without a cancellation flag runs to the end")
    }

    /// [`PreparedStudy::new`], checking for cancellation before each movement.
    pub fn new_controlled(
        scenario: &Scenario,
        table: &MuscleTable,
        control: &Control,
    ) -> Result<PreparedStudy, Cancelled> {
        let body = BodyModel::from_scenario(scenario);
        let contact = HipContactModel::from_scenario(scenario);
        let mut postures = posture::generate(scenario, &body);
        apply_balance_filter(scenario, &body, &mut postures);
        let adopted: Vec<usize> = postures
            .iter()
            .filter(|p| p.adopted())
            .map(|p| p.index)
            .collect();
        let normal = adopted
            .iter()
            .map(|&i| posture::is_normal(scenario, &postures[i]))
            .collect();
        control.check()?;
        let per_movement: Vec<Option<(Vec<PreparedFrame>, MomentPeaks)>> = adopted
            .par_iter()
            .map(|&i| {
                if control.is_cancelled() {
                    return None;
                }
                let q0 = postures[i].angles.expect("adopted postures are reachable");
                let frames = prepare_movement(
                    &body,
                    &contact,
                    table,
                    &Movement::new(q0, &scenario.movement),
                );
                let peaks = moment_peaks(&frames);
                Some((frames, peaks))
            })
            .collect();
        control.check()?;
        let frames_per_movement = scenario.movement.frames();
        let mut frames = Vec::with_capacity(adopted.len() * frames_per_movement);
        let mut peaks = Vec::with_capacity(adopted.len());
        for m in per_movement {
            let (f, p) = m.ok_or(Cancelled)?;
            frames.extend(f);
            peaks.push(p);
        }
        Ok(PreparedStudy {
            scenario: scenario.clone(),
            body,
            contact,
            postures,
            adopted,
            normal,
            frames_per_movement,
            frames,
            peaks,
        })
    }

    /// Number of adopted movements.
    pub fn movements(&self) -> usize {
        self.adopted.len()
    }

    /// Frames of adopted movement `k`.
    pub fn frames(&self, k: usize) -> &[PreparedFrame] {
        &self.frames[k * self.frames_per_movement..(k + 1) * self.frames_per_movement]
    }

    /// Moment peaks of adopted movement `k`.
    pub fn peaks(&self, k: usize) -> &MomentPeaks {
        &self.peaks[k]
    }

    /// Seat-off posture of adopted movement `k`.
    pub fn posture(&self, k: usize) -> &SeatOffPosture {
        &self.postures[self.adopted[k]]
    }
}

/// Objective-independent frames of one movement.
pub fn prepare_movement(
    body: &BodyModel,
    contact: &HipContactModel,
    table: &MuscleTable,
    movement: &Movement,
) -> Vec<PreparedFrame> {
    (0..movement.frames())
        .map(|i| prepare_frame(body, contact, table, &movement.joint_state(i)))
        .collect()
}

/// Objective-independent data of one frame at any joint state (prescribed or measured): inverse
/// dynamics (full and static), fibre-length ratios and rates, the hip muscles' lines of action and
/// the posture-dependent moment arms.
#[inline]
pub fn prepare_frame(
    body: &BodyModel,
    contact: &HipContactModel,
    table: &MuscleTable,
    js: &JointState,
) -> PreparedFrame {
    let pose = pose(body, &js.angles, &js.velocities, &js.accelerations);
    let full = inverse_dynamics(body, &pose, Component::Dynamic);
    let stat = inverse_dynamics(body, &pose, Component::Static);
    let mut ratio = [0.0; MUSCLE_COUNT];
    let mut rate = [0.0; MUSCLE_COUNT];
    for m in Muscle::ALL {
        (ratio[m.index()], rate[m.index()]) =
            table.fibre_length_ratio_rate(m, &js.angles, &js.velocities);
    }
    PreparedFrame {
        time_s: js.time_s,
        moments_nm: full.moments_nm,
        static_moments_nm: stat.moments_nm,
        hip_force_n: full.hip_force_n,
        fibre_length_ratio: ratio,
        fibre_length_rate_per_s: rate,
        hip_muscle_directions: contact.directions(&pose),
        moment_arms_m: table.posture_moment_arms_m(&js.angles),
    }
}

/// Per joint, the signed value of largest magnitude over the frames.
pub fn moment_peaks(frames: &[PreparedFrame]) -> MomentPeaks {
    let mut p = MomentPeaks::default();
    for j in 0..3 {
        p.dynamic_nm[j] = signed_peak(frames.iter().map(|f| f.moments_nm[j])).unwrap_or(0.0);
        p.static_nm[j] = signed_peak(frames.iter().map(|f| f.static_moments_nm[j])).unwrap_or(0.0);
    }
    p
}
