//! The 2-D sagittal body: head–arms–trunk (HAT), thigh, shank and a foot fixed flat on the floor,
//! both legs alike, scaled from an anthropometric table to any height and mass.
//!
//! Frame \[P\]: X horizontal, positive forward (the model faces +X); Y vertical, positive up; the
//! ankle joint is at X = 0. Segment orientations ψ are measured counter-clockwise from +X.

pub mod kinematics;

use serde::{Deserialize, Serialize};

use crate::config::{Scenario, SegmentFractions};

/// A moving rigid segment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub mass_kg: f64,
    pub length_m: f64,
    /// Distance of the centre of mass from the segment's reference joint (hip for HAT and thigh,
    /// knee for the shank), along the segment axis.
    pub com_from_joint_m: f64,
    /// Radius of gyration about the centre of mass.
    pub gyration_radius_m: f64,
    /// Moment of inertia about the centre of mass (transverse axis), I = m r_g².
    pub inertia_kg_m2: f64,
}

impl Segment {
    fn from_fractions(f: &SegmentFractions, height_m: f64, mass_kg: f64) -> Segment {
        let mass_kg = f.mass_fraction * mass_kg;
        let length_m = f.length_fraction * height_m;
        let gyration_radius_m = f.gyration_fraction * length_m;
        Segment {
            mass_kg,
            length_m,
            com_from_joint_m: f.com_fraction * length_m,
            gyration_radius_m,
            inertia_kg_m2: mass_kg * gyration_radius_m * gyration_radius_m,
        }
    }

    /// The same segment with mass and inertia scaled (e.g. halved: the HAT carried by one leg).
    pub fn scaled_mass(&self, factor: f64) -> Segment {
        Segment {
            mass_kg: self.mass_kg * factor,
            inertia_kg_m2: self.inertia_kg_m2 * factor,
            ..*self
        }
    }
}

/// The foot, flat and fixed on the floor. X positions are relative to the ankle joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Foot {
    pub mass_kg: f64,
    pub length_m: f64,
    pub ankle_height_m: f64,
    /// Horizontal distance from the heel to the ankle joint.
    pub heel_to_ankle_m: f64,
    /// X of the heel, −heel_to_ankle: the rear edge of the base of support.
    pub heel_x_m: f64,
    /// X of the toe tip, length − heel_to_ankle: the front edge of the base of support.
    pub toe_x_m: f64,
    /// X of the foot's centre of mass.
    pub com_x_m: f64,
}

/// Every body parameter as used by the simulation, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyModel {
    pub height_m: f64,
    pub mass_kg: f64,
    pub gravity_m_per_s2: f64,
    /// The whole HAT (both legs carry half of it each; see [`BodyModel::hat_per_leg`]).
    pub hat: Segment,
    pub thigh: Segment,
    pub shank: Segment,
    pub foot: Foot,
}

impl BodyModel {
    /// Scales the scenario's anthropometric table to its height and mass.
    pub fn from_scenario(s: &Scenario) -> BodyModel {
        let (h, m) = (s.body.height_m, s.body.mass_kg);
        let a = &s.anthropometry;
        let f = &a.foot;
        let length_m = f.length_fraction * h;
        let heel_to_ankle_m = f.heel_to_ankle_fraction * h;
        BodyModel {
            height_m: h,
            mass_kg: m,
            gravity_m_per_s2: s.body.gravity_m_per_s2,
            hat: Segment::from_fractions(&a.hat, h, m),
            thigh: Segment::from_fractions(&a.thigh, h, m),
            shank: Segment::from_fractions(&a.shank, h, m),
            foot: Foot {
                mass_kg: f.mass_fraction * m,
                length_m,
                ankle_height_m: f.ankle_height_fraction * h,
                heel_to_ankle_m,
                heel_x_m: -heel_to_ankle_m,
                toe_x_m: length_m - heel_to_ankle_m,
                com_x_m: f.com_fraction * length_m - heel_to_ankle_m,
            },
        }
    }

    /// Half the HAT: the share carried by one leg under the symmetry assumption \[P\].
    pub fn hat_per_leg(&self) -> Segment {
        self.hat.scaled_mass(0.5)
    }

    /// Total mass of the modelled segments (HAT + 2 × (thigh + shank + foot)).
    pub fn segments_mass_kg(&self) -> f64 {
        self.hat.mass_kg + 2.0 * (self.thigh.mass_kg + self.shank.mass_kg + self.foot.mass_kg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn default_body_matches_the_documented_figures() {
        let b = BodyModel::from_scenario(&Scenario::paper_default());
        assert_relative_eq!(b.thigh.length_m, 0.245 * 1.74, epsilon = 1e-12);
        assert_relative_eq!(b.hat.com_from_joint_m, 0.31, epsilon = 2e-3);
        assert_relative_eq!(b.foot.heel_to_ankle_m, 0.055, epsilon = 1e-3);
        assert_relative_eq!(b.segments_mass_kg(), 73.8, epsilon = 1e-9);
        assert_relative_eq!(
            b.hat_per_leg().inertia_kg_m2 * 2.0,
            b.hat.inertia_kg_m2,
            epsilon = 1e-12
        );
    }
}
