//! Seat-off postures \[P §STS movement generation\]: the grid of hip positions × trunk leans, the
//! knee by two-link inverse kinematics, and the joint-angle windows of adoption.
//!
//! The hip joint sits at height y_h (0.513 m) and x_p behind the ankle; with the foot flat, the
//! knee K is where the circles |K − A| = L_shank and |K − P| = L_thigh meet, the anterior of the
//! two solutions. Then shank inclination β₀ = atan2(K_x − A_x, K_y − A_y) (ankle dorsiflexion),
//! thigh inclination α₀ = atan2(K_x − P_x, P_y − K_y), knee flexion α₀ + β₀ and hip flexion
//! φ₀ + α₀ for a trunk lean φ₀ (paper-spec §3.2).

mod rejections;

pub use rejections::{Rejection, Rejections};

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::body::BodyModel;
use crate::config::grid_count;
use crate::config::Scenario;
use crate::joint::{Joint, JointAngles};

/// One seat-off posture of the grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeatOffPosture {
    /// Position in the grid (hip position outer, trunk lean inner).
    pub index: usize,
    /// Horizontal distance of the hip joint behind the ankle joint, in cm (grid value).
    pub hip_x_cm: f64,
    /// Trunk lean from vertical, forward positive, in degrees (grid value).
    pub trunk_deg: f64,
    /// Seat-off joint angles (rad); `None` when the leg cannot reach the hip.
    pub angles: Option<JointAngles>,
    /// Why the posture was rejected (empty = adopted, once the balance filter has run).
    pub rejections: Rejections,
}

impl SeatOffPosture {
    pub fn adopted(&self) -> bool {
        self.rejections.is_empty()
    }
}

/// Two-link inverse kinematics: seat-off joint angles for a hip at `hip_behind_ankle_m` behind
/// the ankle and `hip_height_m` above the floor, with trunk lean `trunk_rad`.
pub fn seat_off_angles(
    body: &BodyModel,
    hip_behind_ankle_m: f64,
    hip_height_m: f64,
    trunk_rad: f64,
) -> Option<JointAngles> {
    let ankle = Vector2::new(0.0, body.foot.ankle_height_m);
    let hip = Vector2::new(-hip_behind_ankle_m, hip_height_m);
    let (ls, lt) = (body.shank.length_m, body.thigh.length_m);
    let d_vec = hip - ankle;
    let d = d_vec.norm();
    if d > ls + lt || d < (ls - lt).abs() || d == 0.0 {
        return None;
    }
    let along = (ls * ls - lt * lt + d * d) / (2.0 * d);
    let h = (ls * ls - along * along).max(0.0).sqrt();
    let unit = d_vec / d;
    let normal = Vector2::new(-unit.y, unit.x);
    let base = ankle + along * unit;
    let (k1, k2) = (base + h * normal, base - h * normal);
    let knee = if k1.x >= k2.x { k1 } else { k2 };
    let beta = (knee.x - ankle.x).atan2(knee.y - ankle.y);
    let alpha = (knee.x - hip.x).atan2(hip.y - knee.y);
    Some(JointAngles::new(trunk_rad + alpha, alpha + beta, beta))
}

/// Generates the seat-off grid and applies the joint-angle windows and the hip-flexion limit
/// (the balance filter needs the movement: [`crate::trajectory::apply_balance_filter`]).
pub fn generate(scenario: &Scenario, body: &BodyModel) -> Vec<SeatOffPosture> {
    let p = &scenario.postures;
    // A validated grid has both counts (config::posture_count); an unvalidated one whose count
    // does not exist generates nothing rather than a wrapped or gigantic count.
    let n_hip = grid_count(p.hip_x_min_cm, p.hip_x_max_cm, p.hip_x_step_cm).unwrap_or(0);
    let n_trunk = grid_count(p.trunk_min_deg, p.trunk_max_deg, p.trunk_step_deg).unwrap_or(0);
    let capacity = n_hip
        .checked_mul(n_trunk)
        .filter(|&n| n <= crate::config::MAX_POSTURES)
        .unwrap_or(0);
    let (n_hip, n_trunk) = if capacity == 0 {
        (0, 0)
    } else {
        (n_hip, n_trunk)
    };
    let mut out = Vec::with_capacity(capacity);
    for i in 0..n_hip {
        let hip_x_cm = p.hip_x_min_cm + i as f64 * p.hip_x_step_cm;
        for j in 0..n_trunk {
            let trunk_deg = p.trunk_min_deg + j as f64 * p.trunk_step_deg;
            out.push(posture_at(scenario, body, out.len(), hip_x_cm, trunk_deg));
        }
    }
    out
}

/// One seat-off posture (on the grid or not) with its window and hip-limit rejections.
pub fn posture_at(
    scenario: &Scenario,
    body: &BodyModel,
    index: usize,
    hip_x_cm: f64,
    trunk_deg: f64,
) -> SeatOffPosture {
    let angles = seat_off_angles(
        body,
        hip_x_cm / 100.0,
        scenario.chair.seat_off_hip_height_m(),
        trunk_deg.to_radians(),
    );
    SeatOffPosture {
        index,
        hip_x_cm,
        trunk_deg,
        angles,
        rejections: window_rejections(scenario, angles.as_ref()),
    }
}

fn window_rejections(scenario: &Scenario, angles: Option<&JointAngles>) -> Rejections {
    let mut r = Rejections::default();
    let Some(q) = angles else {
        r.insert(Rejection::Unreachable);
        return r;
    };
    for (joint, rejection) in [
        (Joint::Hip, Rejection::HipWindow),
        (Joint::Knee, Rejection::KneeWindow),
        (Joint::Ankle, Rejection::AnkleWindow),
    ] {
        let (lo, hi) = scenario.postures.window_deg(joint);
        let deg = q.get(joint).to_degrees();
        if deg < lo - ANGLE_SLACK_DEG || deg > hi + ANGLE_SLACK_DEG {
            r.insert(rejection);
        }
    }
    if q.hip().to_degrees() > scenario.postures.max_hip_flexion_deg + ANGLE_SLACK_DEG {
        r.insert(Rejection::HipFlexionLimit);
    }
    r
}

/// Windows are inclusive; this slack absorbs floating-point rounding of grid values.
const ANGLE_SLACK_DEG: f64 = 1e-9;

/// Whether an adopted posture counts as a "normal" sit-to-stand \[P\]: seat-off hip flexion within
/// the normal window (93 ± 8°), inclusive.
pub fn is_normal(scenario: &Scenario, posture: &SeatOffPosture) -> bool {
    let p = &scenario.postures;
    posture.adopted()
        && posture
            .angles
            .is_some_and(|q| p.in_normal_window(q.hip().to_degrees(), 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn inverse_kinematics_closes_the_chain() {
        let s = Scenario::paper_default();
        let body = BodyModel::from_scenario(&s);
        let q = seat_off_angles(&body, 0.2, 0.513, 0.5).unwrap();
        let pose = crate::body::kinematics::static_pose(&body, &q);
        assert_relative_eq!(pose.hip.pos.x, -0.2, epsilon = 1e-12);
        assert_relative_eq!(pose.hip.pos.y, 0.513, epsilon = 1e-12);
        assert_relative_eq!(
            pose.hat.angle,
            std::f64::consts::FRAC_PI_2 - 0.5,
            epsilon = 1e-12
        );
        assert!(pose.knee.pos.x > 0.0, "knee in front of the ankle");
    }

    #[test]
    fn unreachable_hip_is_rejected() {
        let s = Scenario::paper_default();
        let body = BodyModel::from_scenario(&s);
        assert!(seat_off_angles(&body, 0.0, 2.0, 0.0).is_none());
    }

    #[test]
    fn grid_has_the_papers_size() {
        let s = Scenario::paper_default();
        let body = BodyModel::from_scenario(&s);
        let g = generate(&s, &body);
        assert_eq!(g.len(), 41 * 71);
        assert_eq!(g[71].hip_x_cm, 1.0);
        assert_eq!(g[70].trunk_deg, 70.0);
    }
}
