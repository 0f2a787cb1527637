//! Bottom-up inverse dynamics of one leg from a measured ground reaction, and its difference from
//! sitstand's top-down solution: the model's residual.
//!
//! sitstand solves each leg top-down, from the HAT (half of it per leg) to the ankle, with no
//! ground reaction ([`crate::dynamics`]). With a force plate under the foot the same leg can be
//! solved from the ground up, as OpenSim's InverseDynamicsTool does with ExternalLoads: the foot
//! (fixed, massive, no inertia in sitstand) receives the plate's force F at its moment M_a about
//! the ankle and its weight, so the foot's force and moment on the shank are
//!
//! F_A = F + m_f g,  τ_A = M_a + (c_f − a) × m_f g,
//!
//! and each segment up the chain (shank, thigh) gives the force and torque on the next from
//! Newton–Euler with its own acceleration: F_up = F_down + m (g − a_c),
//! τ_up = τ_down + (p_down − c) × F_down − (p_up − c) × F_up − I ψ̈ (the same equations as the
//! top-down pass, solved for the other end). Moments take sitstand's signs (hip extension
//! τ_hip, knee extension −τ_knee, ankle plantarflexion τ_ankle) and the hip force is the force of
//! the thigh on the HAT, as top-down.
//!
//! For a ground reaction consistent with the model (the one its own motion needs) the two passes
//! agree exactly: their difference at the hip is the whole body's unbalanced external force, the
//! same at every joint, and at each joint the unbalanced moment about it. That difference, per
//! frame, is the **residual** (N, N·m; also relative to body weight m g and to m g × height).
//!
//! The plate's moment about the ankle needs the ankle's place on the plate's (the lab's) frame:
//! M_a = M_O − a_lab × F with M_O the moment about the lab origin (see
//! [`crate::interop::grf`]).

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::body::kinematics::Pose;
use crate::body::BodyModel;
use crate::dynamics::JointLoads;
use crate::study::stats::correlation;

/// The loads of one leg from a ground reaction `force_n` with moment `moment_about_ankle_nm`
/// (about +Z, at the ankle), the leg in `pose` (sitstand's frame, ankle fixed).
pub fn bottom_up(
    body: &BodyModel,
    pose: &Pose,
    force_n: [f64; 2],
    moment_about_ankle_nm: f64,
) -> JointLoads {
    let g = Vector2::new(0.0, -body.gravity_m_per_s2);
    let cross = |a: Vector2<f64>, b: Vector2<f64>| a.perp(&b);
    let f = Vector2::new(force_n[0], force_n[1]);
    let foot = &body.foot;
    // The foot: its weight acts at its centre of mass, X = com_x relative to the ankle.
    let f_ankle = f + foot.mass_kg * g;
    let tau_ankle =
        moment_about_ankle_nm + cross(Vector2::new(foot.com_x_m, 0.0), foot.mass_kg * g);
    // Shank: receives F_A, τ_A from the foot at the ankle, gives F_K, τ_K to the thigh at the knee.
    let s = &body.shank;
    let c = pose.shank_com.pos;
    let f_knee = f_ankle + s.mass_kg * (g - pose.shank_com.acc);
    let tau_knee = tau_ankle + cross(pose.ankle.pos - c, f_ankle)
        - cross(pose.knee.pos - c, f_knee)
        - s.inertia_kg_m2 * pose.shank.accel;
    // Thigh.
    let t = &body.thigh;
    let c = pose.thigh_com.pos;
    let f_hip = f_knee + t.mass_kg * (g - pose.thigh_com.acc);
    let tau_hip = tau_knee + cross(pose.knee.pos - c, f_knee)
        - cross(pose.hip.pos - c, f_hip)
        - t.inertia_kg_m2 * pose.thigh.accel;
    JointLoads {
        moments_nm: [tau_hip, -tau_knee, tau_ankle],
        hip_force_n: [f_hip.x, f_hip.y],
        knee_force_n: [f_knee.x, f_knee.y],
        ankle_force_n: [f_ankle.x, f_ankle.y],
    }
}

/// The ground reaction one leg's motion needs when its foot alone carries it (half the HAT, the
/// thigh, the shank and the still foot), from the whole chain's momentum:
///
/// F = Σ m (a_c − g),  M_a = Σ [(c − a) × m (a_c − g) + I ψ̈]
///
/// (force in N, moment about the ankle `a` in N·m, +Z): with it, [`bottom_up`] reproduces the
/// top-down moments exactly.
pub fn required_ground_reaction(body: &BodyModel, p: &Pose) -> ([f64; 2], f64) {
    let g = Vector2::new(0.0, -body.gravity_m_per_s2);
    let hat = body.hat_per_leg();
    let ankle = p.ankle.pos;
    let mut f = Vector2::zeros();
    let mut m = 0.0;
    for (mass, inertia, c, acc, alpha) in [
        (
            hat.mass_kg,
            hat.inertia_kg_m2,
            p.hat_com.pos,
            p.hat_com.acc,
            p.hat.accel,
        ),
        (
            body.thigh.mass_kg,
            body.thigh.inertia_kg_m2,
            p.thigh_com.pos,
            p.thigh_com.acc,
            p.thigh.accel,
        ),
        (
            body.shank.mass_kg,
            body.shank.inertia_kg_m2,
            p.shank_com.pos,
            p.shank_com.acc,
            p.shank.accel,
        ),
        (
            body.foot.mass_kg,
            0.0,
            ankle + Vector2::new(body.foot.com_x_m, 0.0),
            Vector2::zeros(),
            0.0,
        ),
    ] {
        let d = mass * (acc - g);
        f += d;
        m += (c - ankle).perp(&d) + inertia * alpha;
    }
    ([f.x, f.y], m)
}

/// One frame's residual: bottom-up minus top-down.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Residual {
    pub time_s: f64,
    /// Bottom-up hip extension, knee extension, ankle plantarflexion moments (N·m).
    pub bottom_up_moments_nm: [f64; 3],
    /// Top-down moments (sitstand's), N·m.
    pub top_down_moments_nm: [f64; 3],
    /// The unbalanced force (N): bottom-up minus top-down hip force.
    pub force_n: [f64; 2],
    /// The unbalanced moment at each joint (N·m).
    pub moments_nm: [f64; 3],
}

/// Summary of a leg's residuals over a rise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResidualSummary {
    pub frames: usize,
    /// Largest |unbalanced force| (N) and relative to body weight.
    pub max_force_n: f64,
    pub max_force_body_weights: f64,
    /// Largest |unbalanced moment| per joint (N·m), and relative to body weight × height.
    pub max_moments_nm: [f64; 3],
    pub max_moment_body_weight_heights: f64,
    /// RMS difference bottom-up − top-down per joint (N·m/kg) and correlation of the two.
    pub rms_moment_difference_nm_per_kg: [f64; 3],
    pub correlation: [Option<f64>; 3],
}

impl ResidualSummary {
    pub fn of(residuals: &[Residual], body: &BodyModel) -> ResidualSummary {
        let weight = body.mass_kg * body.gravity_m_per_s2;
        let mut max_force: f64 = 0.0;
        let mut max_m = [0.0f64; 3];
        let mut ss = [0.0; 3];
        for r in residuals {
            max_force = max_force.max(r.force_n[0].hypot(r.force_n[1]));
            for j in 0..3 {
                max_m[j] = max_m[j].max(r.moments_nm[j].abs());
                ss[j] += r.moments_nm[j] * r.moments_nm[j];
            }
        }
        let n = residuals.len().max(1) as f64;
        let corr = [0, 1, 2].map(|j| {
            let a: Vec<f64> = residuals
                .iter()
                .map(|r| r.bottom_up_moments_nm[j])
                .collect();
            let b: Vec<f64> = residuals.iter().map(|r| r.top_down_moments_nm[j]).collect();
            correlation(&a, &b)
        });
        ResidualSummary {
            frames: residuals.len(),
            max_force_n: max_force,
            max_force_body_weights: max_force / weight,
            max_moments_nm: max_m,
            max_moment_body_weight_heights: max_m.iter().fold(0.0f64, |a, &b| a.max(b))
                / (weight * body.height_m),
            rms_moment_difference_nm_per_kg: ss.map(|s| (s / n).sqrt() / body.mass_kg),
            correlation: corr,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::kinematics::pose;
    use crate::config::Scenario;
    use crate::dynamics::{inverse_dynamics, Component};
    use crate::joint::JointAngles;

    #[test]
    fn a_consistent_ground_reaction_closes_the_chain_and_a_perturbation_shows_through() {
        let s = Scenario::paper_default();
        let body = BodyModel::from_scenario(&s);
        let q = JointAngles::new(1.7, 1.9, 0.6);
        let qd = JointAngles::new(-0.8, -0.9, -0.3);
        let qdd = JointAngles::new(-1.1, -1.4, -0.5);
        let p = pose(&body, &q, &qd, &qdd);
        let top = inverse_dynamics(&body, &p, Component::Dynamic);
        let (f, m) = required_ground_reaction(&body, &p);
        let bu = bottom_up(&body, &p, f, m);
        for j in 0..3 {
            assert!(
                (bu.moments_nm[j] - top.moments_nm[j]).abs() < 1e-9,
                "{j}: {bu:?} {top:?}"
            );
        }
        for k in 0..2 {
            assert!((bu.hip_force_n[k] - top.hip_force_n[k]).abs() < 1e-9);
            assert!((bu.knee_force_n[k] - top.knee_force_n[k]).abs() < 1e-9);
        }
        // 30 N more upward push 5 cm ahead of the ankle: the hip force gains exactly 30 N, and
        // each joint's moment the push's moment about it.
        let bu2 = bottom_up(&body, &p, [f[0], f[1] + 30.0], m + 0.05 * 30.0);
        assert!((bu2.hip_force_n[1] - top.hip_force_n[1] - 30.0).abs() < 1e-9);
        assert!((bu2.moments_nm[2] - top.moments_nm[2] - 1.5).abs() < 1e-9);
        let lever_hip = 0.05 - p.hip.pos.x;
        assert!((bu2.moments_nm[0] - top.moments_nm[0] - 30.0 * lever_hip).abs() < 1e-9);
    }
}
