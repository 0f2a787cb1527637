//! The coordinates of the model `sitstand export-opensim` writes, and how sitstand's joint
//! angles and moments map onto them.
//!
//! sitstand's angles are hip flexion, knee flexion and ankle dorsiflexion, positive, zero in
//! upright standing ([`crate::joint`]). The exported model uses gait10dof18musc's names and signs
//! ([`EXPORT_COORDINATES`]: `knee_angle_r` **negative** in flexion, as in gait2392; Rajagopal's
//! models have it positive), so its motions read back as the `legs` or `gait10dof18musc`
//! coordinate sets of a recording ([`crate::recording::coordinates`], which also holds the
//! signs of every supported model).

use crate::joint::{Joint, JointAngles};

/// A coordinate of the exported model: its name without the side suffix and its sign
/// (coordinate value = sign × sitstand angle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExportCoordinate {
    pub joint: Joint,
    pub stem: &'static str,
    pub sign: f64,
}

/// The exported model's coordinates, in [`Joint::ALL`] order: gait10dof18musc's names and signs.
pub const EXPORT_COORDINATES: [ExportCoordinate; 3] = [
    ExportCoordinate {
        joint: Joint::Hip,
        stem: "hip_flexion",
        sign: 1.0,
    },
    ExportCoordinate {
        joint: Joint::Knee,
        stem: "knee_angle",
        sign: -1.0,
    },
    ExportCoordinate {
        joint: Joint::Ankle,
        stem: "ankle_angle",
        sign: 1.0,
    },
];

/// Body sides of the exported model.
pub const SIDES: [&str; 2] = ["r", "l"];

impl ExportCoordinate {
    /// The coordinate's name on one side (`hip_flexion_r`).
    pub fn name(&self, side: &str) -> String {
        format!("{}_{side}", self.stem)
    }

    /// Coordinate value (rad) of sitstand's joint angles `q`.
    pub fn value(&self, q: &JointAngles) -> f64 {
        self.sign * q.get(self.joint)
    }

    /// OpenSim's generalized force along this coordinate from sitstand's joint moment (hip
    /// extension, knee extension, ankle plantarflexion positive): Q = −sign × M.
    ///
    /// Both describe the same power: OpenSim's Σ Q_j q̇_j equals sitstand's Σ M_j (−θ̇_j) (the
    /// moments resist flexion), and q_j = sign_j θ_j, so Q_j = −sign_j M_j. Hence
    /// `hip_flexion_moment` = −hip extension, `knee_angle_moment` = +knee extension and
    /// `ankle_angle_moment` = −ankle plantarflexion.
    pub fn generalized_force(&self, moments_nm: &[f64; 3]) -> f64 {
        -self.sign * moments_nm[self.joint.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generalized_forces_carry_the_same_power() {
        let m = [60.0, 45.0, -5.0];
        let qd = JointAngles::new(-1.0, -0.7, -0.2);
        let sitstand: f64 = Joint::ALL.iter().map(|j| m[j.index()] * -qd.get(*j)).sum();
        let opensim: f64 = EXPORT_COORDINATES
            .iter()
            .map(|c| c.generalized_force(&m) * c.value(&qd))
            .sum();
        assert!((sitstand - opensim).abs() < 1e-12);
    }
}
