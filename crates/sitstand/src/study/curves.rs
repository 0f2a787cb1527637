//! The curves of the report's movement inspector: per adopted movement and objective, the hip
//! contact force and the forces of gluteus maximus and hamstrings (the paper's hip extensors) at
//! about [`CURVE_FRAMES`] frames — recorded while the nominal study solves, so the report draws
//! them without solving anything again.

use serde::{Deserialize, Serialize};

use super::solve::{FrameVisit, Outcomes};
use crate::muscle::Muscle;

/// About this many frames per curve (the figures of the featured movements use every frame).
pub const CURVE_FRAMES: usize = 32;

/// Frame indices of the curves: every `stride`-th frame and the last one.
pub fn curve_frames(frames: usize) -> Vec<usize> {
    if frames == 0 {
        return Vec::new();
    }
    let stride = (frames / CURVE_FRAMES).max(1);
    let mut idx: Vec<usize> = (0..frames).step_by(stride).collect();
    if idx.last() != Some(&(frames - 1)) {
        idx.push(frames - 1);
    }
    idx
}

/// One movement's curves under one objective (N, per leg), at [`StudyCurves::frames`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementCurves {
    /// ‖Eq. 7‖.
    pub hjcf_n: Vec<f64>,
    pub gluteus_maximus_n: Vec<f64>,
    pub hamstrings_n: Vec<f64>,
}

/// The curves of a study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyCurves {
    /// Frame indices the curves sample.
    pub frames: Vec<usize>,
    /// Their times from seat-off (s).
    pub times_s: Vec<f64>,
    /// `[movement][objective]` (adopted-movement order, the study's objective order); `None`
    /// unless the movement is solvable at every frame under that objective.
    pub movements: Vec<Vec<Option<MovementCurves>>>,
}

/// Collects one movement's curves while its frames are solved.
#[derive(Debug, Clone)]
pub struct CurveRecorder<'a> {
    frames: &'a [usize],
    next: usize,
    curves: Vec<MovementCurves>,
}

impl<'a> CurveRecorder<'a> {
    pub fn new(frames: &'a [usize], objectives: usize) -> CurveRecorder<'a> {
        let empty = MovementCurves {
            hjcf_n: Vec::with_capacity(frames.len()),
            gluteus_maximus_n: Vec::with_capacity(frames.len()),
            hamstrings_n: Vec::with_capacity(frames.len()),
        };
        CurveRecorder {
            frames,
            next: 0,
            curves: vec![empty; objectives],
        }
    }

    /// Records a solved frame if it is one of the curves' frames.
    #[inline]
    pub fn visit(&mut self, v: &FrameVisit) {
        if self.frames.get(self.next) != Some(&v.index) {
            return;
        }
        self.next += 1;
        for (c, s) in self.curves.iter_mut().zip(v.solved) {
            let (h, g, m) = match s {
                Some(s) if s.solution.status.is_optimal() => (
                    s.hjcf_n[0].hypot(s.hjcf_n[1]),
                    s.solution.forces_n[Muscle::GluteusMaximus.index()],
                    s.solution.forces_n[Muscle::Hamstrings.index()],
                ),
                _ => (f64::NAN, f64::NAN, f64::NAN),
            };
            c.hjcf_n.push(h);
            c.gluteus_maximus_n.push(g);
            c.hamstrings_n.push(m);
        }
    }

    /// The curves of the objectives under which the movement is solvable.
    pub fn finish(self, outcomes: &Outcomes) -> Vec<Option<MovementCurves>> {
        self.curves
            .into_iter()
            .zip(outcomes.as_slice())
            .map(|(c, o)| o.feasible.then_some(c))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_frames_cover_the_movement() {
        let f = curve_frames(156);
        assert_eq!(f.first(), Some(&0));
        assert_eq!(f.last(), Some(&155));
        assert!(f.len() >= 30 && f.len() <= 40, "{}", f.len());
        assert_eq!(curve_frames(3), vec![0, 1, 2]);
        assert!(curve_frames(0).is_empty());
    }
}
