//! The three sagittal joints of the model and joint-angle vectors.
//!
//! Sign conventions (used everywhere in sitstand, inside and at the edges):
//! hip **flexion** positive, knee **flexion** positive, ankle **dorsiflexion** positive;
//! all three are zero in upright standing (segments vertical and stacked).
//! Joint *moments* are signed the other way round: hip **extension**, knee **extension** and
//! ankle **plantarflexion** are positive, because those are the moments that hold the body up.

use serde::{Deserialize, Serialize};

/// One of the three sagittal joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Joint {
    Hip,
    Knee,
    Ankle,
}

impl Joint {
    /// All joints, in the order used by every array indexed by joint.
    pub const ALL: [Joint; 3] = [Joint::Hip, Joint::Knee, Joint::Ankle];

    /// Position in arrays indexed by joint.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Lower-case key used in configuration files, tables and CSV headers.
    pub const fn key(self) -> &'static str {
        match self {
            Joint::Hip => "hip",
            Joint::Knee => "knee",
            Joint::Ankle => "ankle",
        }
    }

    /// Parses a key produced by [`Joint::key`].
    pub fn from_key(key: &str) -> Option<Joint> {
        Joint::ALL.into_iter().find(|j| j.key() == key)
    }

    /// Name of the positive joint *angle* direction (hip flexion, …).
    pub const fn angle_name(self) -> &'static str {
        match self {
            Joint::Hip => "hip_flexion",
            Joint::Knee => "knee_flexion",
            Joint::Ankle => "ankle_dorsiflexion",
        }
    }

    /// Name of the positive joint *moment* direction (hip extension, …).
    pub const fn moment_name(self) -> &'static str {
        match self {
            Joint::Hip => "hip_extension",
            Joint::Knee => "knee_extension",
            Joint::Ankle => "ankle_plantarflexion",
        }
    }

    /// Name of the direction of a moment of sign `moment` (N·m, sitstand's convention): the
    /// positive direction ([`Joint::moment_name`]) for a positive or zero moment, the angle's
    /// direction (hip flexion, knee flexion, ankle dorsiflexion) for a negative one.
    pub fn moment_direction(self, moment: f64) -> &'static str {
        if moment < 0.0 {
            self.angle_name()
        } else {
            self.moment_name()
        }
    }
}

/// Hip flexion, knee flexion and ankle dorsiflexion, in radians (or their time derivatives,
/// in rad/s or rad/s², depending on use), indexed by [`Joint::index`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct JointAngles(pub [f64; 3]);

impl JointAngles {
    pub const fn new(hip: f64, knee: f64, ankle: f64) -> Self {
        JointAngles([hip, knee, ankle])
    }
    pub const fn hip(&self) -> f64 {
        self.0[0]
    }
    pub const fn knee(&self) -> f64 {
        self.0[1]
    }
    pub const fn ankle(&self) -> f64 {
        self.0[2]
    }
    pub fn get(&self, joint: Joint) -> f64 {
        self.0[joint.index()]
    }
    /// Scales every component (used by the cosine profile, θ(t) = θ_SO · s(t)).
    pub fn scaled(&self, s: f64) -> Self {
        JointAngles([self.0[0] * s, self.0[1] * s, self.0[2] * s])
    }
}
