//! Movements from seat-off to standing \[P\]: every joint angle follows the same normalised cosine,
//! θ_j(t) = θ_j,SO · s(t), s(t) = (1 + cos(π t / T)) / 2, so
//! θ̇_j = −θ_j,SO (π / 2T) sin(π t / T) and θ̈_j = −θ_j,SO (π² / 2T²) cos(π t / T)
//! (analytic; paper-spec §4.2). Standing is all angles zero.
//!
//! Also the balance filter, which needs the whole movement: the whole-body centre of mass must
//! stay between heel and toe \[P, after Yoshioka et al. 2007\].

use std::f64::consts::PI;

use rayon::prelude::*;

use crate::body::kinematics::{pose, Pose};
use crate::body::BodyModel;
use crate::config::{BalanceCheck, MovementConfig, Scenario};
use crate::joint::JointAngles;
use crate::posture::{Rejection, SeatOffPosture};

/// The normalised cosine profile s(t) and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosineProfile {
    pub duration_s: f64,
}

impl CosineProfile {
    /// (s, ṡ, s̈) at time t.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let w = PI / self.duration_s;
        let (sin, cos) = (w * t).sin_cos();
        (0.5 * (1.0 + cos), -0.5 * w * sin, -0.5 * w * w * cos)
    }
}

/// Joint angles, velocities and accelerations at one frame of a movement.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JointState {
    pub time_s: f64,
    pub angles: JointAngles,
    pub velocities: JointAngles,
    pub accelerations: JointAngles,
}

/// One movement: a seat-off posture played through the cosine profile, sampled at the scenario's
/// frames.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Movement {
    pub seat_off: JointAngles,
    pub profile: CosineProfile,
    pub timing: FrameTiming,
}

/// The frame times t_i = i·T/n, i = 0..=n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTiming {
    pub duration_s: f64,
    pub intervals: usize,
}

impl FrameTiming {
    pub fn from_config(m: &MovementConfig) -> Self {
        FrameTiming {
            duration_s: m.duration_s,
            intervals: m.intervals(),
        }
    }
    pub fn frames(&self) -> usize {
        self.intervals + 1
    }
    pub fn time_s(&self, i: usize) -> f64 {
        self.duration_s * i as f64 / self.intervals as f64
    }
}

impl Movement {
    pub fn new(seat_off: JointAngles, movement: &MovementConfig) -> Self {
        Movement {
            seat_off,
            profile: CosineProfile {
                duration_s: movement.duration_s,
            },
            timing: FrameTiming::from_config(movement),
        }
    }

    pub fn frames(&self) -> usize {
        self.timing.frames()
    }

    /// Joint state at frame `i`.
    pub fn joint_state(&self, i: usize) -> JointState {
        self.joint_state_at(self.timing.time_s(i))
    }

    /// Joint state at time t (s).
    pub fn joint_state_at(&self, t: f64) -> JointState {
        let (s, sd, sdd) = self.profile.at(t);
        JointState {
            time_s: t,
            angles: self.seat_off.scaled(s),
            velocities: self.seat_off.scaled(sd),
            accelerations: self.seat_off.scaled(sdd),
        }
    }

    /// Full kinematics at frame `i`.
    pub fn pose(&self, body: &BodyModel, i: usize) -> (JointState, Pose) {
        let js = self.joint_state(i);
        let p = pose(body, &js.angles, &js.velocities, &js.accelerations);
        (js, p)
    }
}

/// Adds [`Rejection::Balance`] to every posture whose whole-body centre of mass leaves the base of
/// support (heel to toe, inclusive) — at seat-off only or at any frame, as configured.
pub fn apply_balance_filter(
    scenario: &Scenario,
    body: &BodyModel,
    postures: &mut [SeatOffPosture],
) {
    postures.par_iter_mut().for_each(|p| {
        if let Some(q) = p.angles {
            if !is_balanced(scenario, body, &q) {
                p.rejections.insert(Rejection::Balance);
            }
        }
    });
}

/// Whether the centre of mass stays over the base of support along the movement from `seat_off`.
pub fn is_balanced(scenario: &Scenario, body: &BodyModel, seat_off: &JointAngles) -> bool {
    let movement = Movement::new(*seat_off, &scenario.movement);
    let frames = match scenario.postures.balance_check {
        BalanceCheck::SeatOff => 1,
        BalanceCheck::WholeMovement => movement.frames(),
    };
    let zero = JointAngles::default();
    (0..frames).all(|i| {
        let q = movement.joint_state(i).angles;
        let x = pose(body, &q, &zero, &zero).body_com_x_m(body);
        x >= body.foot.heel_x_m - 1e-12 && x <= body.foot.toe_x_m + 1e-12
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn profile_derivatives_match_finite_differences() {
        let p = CosineProfile { duration_s: 1.55 };
        let h = 1e-6;
        for &t in &[0.1, 0.5, 0.77, 1.2, 1.5] {
            let (s0, sd, sdd) = p.at(t);
            let (sp, sdp, _) = p.at(t + h);
            let (sm, sdm, _) = p.at(t - h);
            assert_relative_eq!((sp - sm) / (2.0 * h), sd, epsilon = 1e-6);
            assert_relative_eq!((sdp - sdm) / (2.0 * h), sdd, epsilon = 1e-5);
            assert!((0.0..=1.0).contains(&s0));
        }
        assert_relative_eq!(p.at(0.0).0, 1.0);
        assert_relative_eq!(p.at(1.55).0, 0.0, epsilon = 1e-15);
        assert_relative_eq!(p.at(0.0).1, 0.0);
    }

    #[test]
    fn frame_timing_covers_the_movement() {
        let s = Scenario::paper_default();
        let t = FrameTiming::from_config(&s.movement);
        assert_eq!(t.frames(), 156);
        assert_relative_eq!(t.time_s(155), 1.55);
    }
}
