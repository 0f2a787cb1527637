//! Inverse dynamics of one leg carrying half the HAT [P; equations: paper-spec §5.2], solved
//! top-down so that no ground reaction is needed. For segment i with mass m, inertia I about its
//! centre of mass c, orientation ψ (counter-clockwise), the force F and torque τ it receives from
//! the segment below are
//!
//! F_i = m (a_c − g) + F_{i−1},
//! τ_i = I ψ̈ + τ_{i−1} − (p_up − c) × (−F_{i−1}) − (p_down − c) × F_i,
//!
//! where (F_{i−1}, τ_{i−1}) act on the segment above (zero above the HAT) and × is the planar cross
//! product. Joint moments in sitstand's convention: hip extension = τ_HAT (the thigh's torque on
//! the HAT), knee extension = −τ_thigh, ankle plantarflexion = τ_shank.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::body::kinematics::Pose;
use crate::body::{BodyModel, Segment};

/// Intersegmental loads of one leg at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct JointLoads {
    /// Hip extension, knee extension, ankle plantarflexion moments (N·m), per leg.
    pub moments_nm: [f64; 3],
    /// Force of the thigh on the HAT at the hip (N): the hip joint force v_HJF of Eq. 7.
    pub hip_force_n: [f64; 2],
    /// Force of the shank on the thigh at the knee (N).
    pub knee_force_n: [f64; 2],
    /// Force of the foot on the shank at the ankle (N).
    pub ankle_force_n: [f64; 2],
}

/// Whether accelerations enter the equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// Full inverse dynamics.
    Dynamic,
    /// Gravity only (all velocities and accelerations zero): the paper's "static component".
    Static,
}

/// Inverse dynamics of one leg (half the HAT) in `pose`.
pub fn inverse_dynamics(body: &BodyModel, pose: &Pose, component: Component) -> JointLoads {
    let g = Vector2::new(0.0, -body.gravity_m_per_s2);
    let dynamic = component == Component::Dynamic;
    let acc = |a: Vector2<f64>| if dynamic { a } else { Vector2::zeros() };
    let ang = |a: f64| if dynamic { a } else { 0.0 };
    let cross = |a: Vector2<f64>, b: Vector2<f64>| a.perp(&b);
    let newton = |seg: &Segment, a_c: Vector2<f64>| seg.mass_kg * (acc(a_c) - g);

    // HAT (per leg): receives F_H, τ_H from the thigh at the hip.
    let hat = body.hat_per_leg();
    let c = pose.hat_com.pos;
    let f_hip = newton(&hat, pose.hat_com.acc);
    let tau_hip = hat.inertia_kg_m2 * ang(pose.hat.accel) - cross(pose.hip.pos - c, f_hip);

    // Thigh: receives −F_H, −τ_H from the HAT and F_K, τ_K from the shank.
    let c = pose.thigh_com.pos;
    let f_knee = newton(&body.thigh, pose.thigh_com.acc) + f_hip;
    let tau_knee = body.thigh.inertia_kg_m2 * ang(pose.thigh.accel) + tau_hip
        - cross(pose.hip.pos - c, -f_hip)
        - cross(pose.knee.pos - c, f_knee);

    // Shank: receives −F_K, −τ_K from the thigh and F_A, τ_A from the foot.
    let c = pose.shank_com.pos;
    let f_ankle = newton(&body.shank, pose.shank_com.acc) + f_knee;
    let tau_ankle = body.shank.inertia_kg_m2 * ang(pose.shank.accel) + tau_knee
        - cross(pose.knee.pos - c, -f_knee)
        - cross(pose.ankle.pos - c, f_ankle);

    JointLoads {
        moments_nm: [tau_hip, -tau_knee, tau_ankle],
        hip_force_n: [f_hip.x, f_hip.y],
        knee_force_n: [f_knee.x, f_knee.y],
        ankle_force_n: [f_ankle.x, f_ankle.y],
    }
}

/// Mechanical energy (kinetic + potential, J) of one leg's thigh and shank plus half the HAT; the
/// foot does not move. Used to check the power identity Σ M_j (−θ̇_j) = dE/dt.
pub fn mechanical_energy_j(body: &BodyModel, pose: &Pose) -> f64 {
    let g = body.gravity_m_per_s2;
    let hat = body.hat_per_leg();
    let seg = |s: &Segment, v: Vector2<f64>, y: f64, w: f64| {
        0.5 * s.mass_kg * v.norm_squared() + 0.5 * s.inertia_kg_m2 * w * w + s.mass_kg * g * y
    };
    seg(&hat, pose.hat_com.vel, pose.hat_com.pos.y, pose.hat.rate)
        + seg(
            &body.thigh,
            pose.thigh_com.vel,
            pose.thigh_com.pos.y,
            pose.thigh.rate,
        )
        + seg(
            &body.shank,
            pose.shank_com.vel,
            pose.shank_com.pos.y,
            pose.shank.rate,
        )
}
