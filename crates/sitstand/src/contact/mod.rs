//! Hip joint contact force \[P Eq. 7\]: HJCF = ‖v_HJF − Σ_{n=1..4} F_CE,n e_n‖ over the four muscles
//! that cross the hip (iliopsoas, gluteus maximus, rectus femoris, hamstrings).
//!
//! Convention: v_HJF is the force of the thigh on the HAT at the hip (from inverse dynamics) and
//! e_n the unit vector of muscle n's pull on the pelvis, from its pelvic point toward its distal
//! point. The HAT's balance at the hip, v_HJF = contact + Σ F e, then gives the force of the
//! femoral head on the pelvis, v_HJF − Σ F e; muscle pulls point downward, so they add to the
//! compression. Lines of action follow the configured path points (OpenSim Rajagopal 2016
//! sagittal points by default — the paper's Hoy et al. 1990 coordinates are not available),
//! fixed in the pelvis, femur or tibia frame and rotated with those segments.

use nalgebra::{Rotation2, Vector2};
use serde::{Deserialize, Serialize};

use crate::body::kinematics::Pose;
use crate::config::{DistalSegment, Scenario};
use crate::muscle::{Muscle, MUSCLE_COUNT};

/// The muscles of Eq. 7, in [`Muscle::ALL`] order.
pub const HIP_MUSCLES: [Muscle; 4] = [
    Muscle::Iliopsoas,
    Muscle::GluteusMaximus,
    Muscle::RectusFemoris,
    Muscle::Hamstrings,
];

/// One hip muscle's line of action in segment frames, scaled to the body (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineOfAction {
    pub muscle: Muscle,
    /// Pelvic point, pelvis frame (x anterior, y superior in standing), relative to the hip centre.
    pub pelvis_point_m: [f64; 2],
    pub distal_segment: DistalSegment,
    /// Distal point, femur frame relative to the hip centre or tibia frame relative to the knee.
    pub distal_point_m: [f64; 2],
}

/// The four lines of action of Eq. 7.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HipContactModel {
    pub lines: [LineOfAction; 4],
    /// Whether the hamstrings' pelvic point was placed at the gluteus maximus via point \[P\].
    pub hamstrings_origin_at_gluteus_maximus_via_point: bool,
}

impl HipContactModel {
    pub fn from_scenario(s: &Scenario) -> Self {
        let c = &s.contact;
        let scale = s.body.height_m / c.model_height_m;
        let gmax = c.line(Muscle::GluteusMaximus).expect("hip muscle");
        let lines = HIP_MUSCLES.map(|m| {
            let l = c
                .line(m)
                .expect("every HIP_MUSCLES entry has a line of action");
            let pelvis =
                if m == Muscle::Hamstrings && c.hamstrings_origin_at_gluteus_maximus_via_point {
                    [gmax.pelvis_x_m, gmax.pelvis_y_m]
                } else {
                    [l.pelvis_x_m, l.pelvis_y_m]
                };
            LineOfAction {
                muscle: m,
                pelvis_point_m: pelvis.map(|v| v * scale),
                distal_segment: l.distal_segment,
                distal_point_m: [l.distal_x_m * scale, l.distal_y_m * scale],
            }
        });
        HipContactModel {
            lines,
            hamstrings_origin_at_gluteus_maximus_via_point: c
                .hamstrings_origin_at_gluteus_maximus_via_point,
        }
    }

    /// Unit vectors e_n of each hip muscle's pull on the pelvis in `pose` (world frame).
    pub fn directions(&self, pose: &Pose) -> [[f64; 2]; 4] {
        use std::f64::consts::FRAC_PI_2;
        // Each frame coincides with the world frame in upright standing.
        let pelvis = Rotation2::new(pose.hat.angle - FRAC_PI_2);
        let femur = Rotation2::new(pose.thigh.angle + FRAC_PI_2);
        let tibia = Rotation2::new(pose.shank.angle - FRAC_PI_2);
        let hip = pose.hip.pos;
        self.lines.map(|l| {
            let origin = hip + pelvis * Vector2::from(l.pelvis_point_m);
            let distal = match l.distal_segment {
                DistalSegment::Femur => hip + femur * Vector2::from(l.distal_point_m),
                DistalSegment::Tibia => pose.knee.pos + tibia * Vector2::from(l.distal_point_m),
            };
            let e = (distal - origin).normalize();
            [e.x, e.y]
        })
    }
}

/// Eq. 7 as a vector: the force of the femoral head on the pelvis, v_HJF − Σ F_n e_n (N).
#[inline]
pub fn contact_force_n(
    hip_force_n: [f64; 2],
    muscle_forces_n: &[f64; MUSCLE_COUNT],
    directions: &[[f64; 2]; 4],
) -> [f64; 2] {
    let mut f = hip_force_n;
    for (k, m) in HIP_MUSCLES.iter().enumerate() {
        let force = muscle_forces_n[m.index()];
        f[0] -= force * directions[k][0];
        f[1] -= force * directions[k][1];
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::kinematics::static_pose;
    use crate::body::BodyModel;
    use crate::joint::JointAngles;
    use approx::assert_relative_eq;

    #[test]
    fn standing_gluteus_maximus_pulls_down_and_forward_from_behind_the_hip() {
        let s = Scenario::paper_default();
        let b = BodyModel::from_scenario(&s);
        let model = HipContactModel::from_scenario(&s);
        let p = static_pose(&b, &JointAngles::default());
        let e = model.directions(&p);
        // gluteus maximus: via point (−0.0781, 0.0176) to femur (−0.045, −0.0584), scaled alike.
        let d = Vector2::new(-0.045 + 0.0781, -0.0584 - 0.0176).normalize();
        assert_relative_eq!(e[1][0], d.x, epsilon = 1e-12);
        assert_relative_eq!(e[1][1], d.y, epsilon = 1e-12);
        for dir in e {
            assert_relative_eq!(dir[0].hypot(dir[1]), 1.0, epsilon = 1e-12);
            assert!(
                dir[1] < 0.0,
                "every hip muscle pulls the pelvis downward in standing"
            );
        }
    }

    #[test]
    fn contact_force_by_hand() {
        let dirs = [[0.0, -1.0], [0.6, -0.8], [0.0, -1.0], [-0.6, -0.8]];
        let mut forces = [0.0; MUSCLE_COUNT];
        forces[Muscle::GluteusMaximus.index()] = 1000.0;
        forces[Muscle::Hamstrings.index()] = 500.0;
        forces[Muscle::Vastus.index()] = 3000.0; // does not cross the hip: no effect
        let f = contact_force_n([10.0, 300.0], &forces, &dirs);
        assert_relative_eq!(f[0], 10.0 - 600.0 + 300.0);
        assert_relative_eq!(f[1], 300.0 + 800.0 + 400.0);
    }

    #[test]
    fn directions_rotate_with_the_segments() {
        // Lean the HAT alone: the pelvic points rotate, the femur points do not.
        let s = Scenario::paper_default();
        let b = BodyModel::from_scenario(&s);
        let model = HipContactModel::from_scenario(&s);
        let upright = model.directions(&static_pose(&b, &JointAngles::default()));
        let leaned = model.directions(&static_pose(&b, &JointAngles::new(0.5, 0.0, 0.0)));
        assert!((upright[1][0] - leaned[1][0]).abs() > 1e-3);
    }
}
