//! Static optimisation and contact force along one movement, for every objective of a study in one
//! pass: the inner loop of every study, sensitivity trial, sweep point, what-if search and
//! per-movement detail. F_MAX (Eqs 5–6) is computed once per frame and shared by the objectives;
//! each objective keeps its own optimiser (warm starts follow the frames of one movement and never
//! cross objectives or movements). It allocates nothing.

use std::borrow::Borrow;

use serde::{Deserialize, Serialize};

use super::prepare::PreparedFrame;
use crate::config::{Objective, OptimisationConfig};
use crate::contact::contact_force_n;
use crate::joint::Joint;
use crate::muscle::{MuscleParameters, MUSCLE_COUNT};
use crate::optim::{FrameSolution, FrameStatus, StaticOptimiser};

/// Number of objectives there are, hence the most one solve can carry.
pub const OBJECTIVE_COUNT: usize = Objective::ALL.len();

/// The objectives solved together: each at most once, in the order given (the configured order).
/// Because an objective cannot repeat, every objective there is fits: no solve ever drops one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ObjectiveSet {
    items: [Objective; OBJECTIVE_COUNT],
    len: usize,
}

/// An objective listed twice (or no objective at all) where a set is needed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ObjectiveSetError {
    #[error("objective '{}' is listed twice; each objective can be solved once", .0.key())]
    Repeated(Objective),
    #[error("no objective given; allowed: one or more of activation_squared, stress_squared")]
    Empty,
}

impl ObjectiveSet {
    /// The objectives of `objectives`, in order; an empty list or a repeated objective is an error.
    pub fn new(objectives: &[Objective]) -> Result<ObjectiveSet, ObjectiveSetError> {
        let mut set = ObjectiveSet {
            items: Objective::ALL,
            len: 0,
        };
        for &o in objectives {
            if set.as_slice().contains(&o) {
                return Err(ObjectiveSetError::Repeated(o));
            }
            // Cannot overflow: there are OBJECTIVE_COUNT distinct objectives.
            set.items[set.len] = o;
            set.len += 1;
        }
        if set.len == 0 {
            return Err(ObjectiveSetError::Empty);
        }
        Ok(set)
    }

    /// One objective.
    pub fn single(objective: Objective) -> ObjectiveSet {
        let mut items = Objective::ALL;
        items[0] = objective;
        ObjectiveSet { items, len: 1 }
    }

    /// Every objective, in [`Objective::ALL`] order.
    pub fn all() -> ObjectiveSet {
        ObjectiveSet {
            items: Objective::ALL,
            len: OBJECTIVE_COUNT,
        }
    }

    /// The configured objectives of a scenario (validated configurations always form a set).
    pub fn of(config: &OptimisationConfig) -> Result<ObjectiveSet, ObjectiveSetError> {
        ObjectiveSet::new(&config.objectives)
    }

    pub fn as_slice(&self) -> &[Objective] {
        &self.items[..self.len]
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Position of `objective` in the set.
    pub fn position(&self, objective: Objective) -> Option<usize> {
        self.as_slice().iter().position(|&o| o == objective)
    }
}

/// The worst unmet moment of a movement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Shortfall {
    pub frame: u32,
    pub time_s: f64,
    pub joint: Joint,
    /// Required minus achievable moment (N·m, signed, sitstand's moment convention: positive
    /// when an extension — plantarflexion — moment falls short, negative when a flexion —
    /// dorsiflexion — moment does).
    pub shortfall_nm: f64,
}

impl Shortfall {
    /// The direction of the moment that falls short: `hip_extension` for a positive shortfall,
    /// `hip_flexion` for a negative one (knee likewise, ankle plantarflexion / dorsiflexion).
    pub fn direction(&self) -> &'static str {
        if self.shortfall_nm >= 0.0 {
            self.joint.moment_name()
        } else {
            self.joint.angle_name()
        }
    }

    /// In words, the amount as a magnitude with its direction: "the hip flexion moment falls
    /// short by 103.6 N·m".
    ///
    /// ```
    /// use sitstand::api::{self, MovementRequest, Scenario};
    ///
    /// let m = api::run_movement(&Scenario::paper_default(), &MovementRequest::new(18.0, 67.0))?;
    /// let w = m.first().outcome.worst_shortfall.unwrap();
    /// assert!(w.describe().starts_with("the hip extension moment falls short by "));
    /// # Ok::<(), api::Error>(())
    /// ```
    pub fn describe(&self) -> String {
        format!(
            "the {} moment falls short by {:.1} N·m",
            self.direction().replace('_', " "),
            self.shortfall_nm.abs()
        )
    }
}

/// What a movement gives under one objective and one parameter set.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MovementOutcome {
    /// Every frame solved to optimality.
    pub feasible: bool,
    /// Frames without an optimal solution (counted up to the first one when stopping early).
    pub infeasible_frames: u32,
    /// … of which the joint with the largest unmet moment was the hip, knee, ankle.
    pub infeasible_frames_by_joint: [u32; 3],
    pub worst_shortfall: Option<Shortfall>,
    /// Peak over frames of ‖Eq. 7‖ (N, per leg).
    pub peak_hjcf_n: f64,
    pub peak_hjcf_time_s: f64,
    /// Peak over frames of each muscle's force (N).
    pub peak_forces_n: [f64; MUSCLE_COUNT],
}

/// F_MAX of every muscle at one frame (Eqs 5–6).
#[inline]
pub fn frame_max_forces(params: &MuscleParameters, frame: &PreparedFrame) -> [f64; MUSCLE_COUNT] {
    let mut f = [0.0; MUSCLE_COUNT];
    for (i, out) in f.iter_mut().enumerate() {
        let n = params.normalised_max_force(
            i,
            frame.fibre_length_ratio[i],
            frame.fibre_length_rate_per_s[i],
        );
        *out = params.max_force_n(i, n);
    }
    f
}

/// Running peaks and failure counts of a movement, fed one solved frame at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OutcomeAccumulator(MovementOutcome);

impl Default for OutcomeAccumulator {
    fn default() -> Self {
        OutcomeAccumulator(MovementOutcome {
            feasible: true,
            infeasible_frames: 0,
            infeasible_frames_by_joint: [0; 3],
            worst_shortfall: None,
            peak_hjcf_n: 0.0,
            peak_hjcf_time_s: 0.0,
            peak_forces_n: [0.0; MUSCLE_COUNT],
        })
    }
}

impl OutcomeAccumulator {
    /// Adds frame `index` at `time_s`; returns whether it was solved to optimality. Peaks are
    /// taken over the optimal frames.
    #[inline]
    fn push(&mut self, index: usize, time_s: f64, solved: &SolvedFrame) -> bool {
        let out = &mut self.0;
        if let FrameStatus::Infeasible {
            joint,
            shortfall_nm,
        }
        | FrameStatus::NotConverged {
            joint,
            shortfall_nm,
        } = solved.solution.status
        {
            out.feasible = false;
            out.infeasible_frames += 1;
            out.infeasible_frames_by_joint[joint.index()] += 1;
            if out
                .worst_shortfall
                .is_none_or(|w| shortfall_nm.abs() > w.shortfall_nm.abs())
            {
                out.worst_shortfall = Some(Shortfall {
                    frame: index as u32,
                    time_s,
                    joint,
                    shortfall_nm,
                });
            }
            return false;
        }
        let h = solved.hjcf_n;
        let magnitude = (h[0] * h[0] + h[1] * h[1]).sqrt();
        if magnitude > out.peak_hjcf_n {
            out.peak_hjcf_n = magnitude;
            out.peak_hjcf_time_s = time_s;
        }
        for (p, f) in out.peak_forces_n.iter_mut().zip(solved.solution.forces_n) {
            *p = p.max(f);
        }
        true
    }
}

/// One frame solved under one objective: the optimal (or closest) forces and Eq. 7's vector (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolvedFrame {
    pub solution: FrameSolution,
    pub hjcf_n: [f64; 2],
}

/// One frame as the solver saw it, handed to a visitor: its index, its prepared data, the muscles'
/// force limits, and per objective of the set (same order) the solution — `None` for an
/// objective that already stopped at an earlier unsolvable frame.
#[derive(Debug, Clone, Copy)]
pub struct FrameVisit<'a> {
    pub index: usize,
    pub frame: &'a PreparedFrame,
    pub max_forces_n: &'a [f64; MUSCLE_COUNT],
    pub solved: &'a [Option<SolvedFrame>],
}

/// Whether an objective stops at its first unsolvable frame (enough to know the movement is not
/// solvable, and cheaper) or solves every frame (peaks over the optimal ones, every shortfall
/// counted).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    AtFirstFailure,
    Never,
}

/// One outcome per objective of a set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcomes {
    objectives: ObjectiveSet,
    outcomes: [MovementOutcome; OBJECTIVE_COUNT],
}

impl Outcomes {
    pub fn objectives(&self) -> ObjectiveSet {
        self.objectives
    }

    /// In the set's order.
    pub fn as_slice(&self) -> &[MovementOutcome] {
        &self.outcomes[..self.objectives.len()]
    }

    /// The outcome of `objective`, if it was in the set.
    pub fn get(&self, objective: Objective) -> Option<&MovementOutcome> {
        self.objectives
            .position(objective)
            .map(|i| &self.outcomes[i])
    }
}

/// The movement solver: one static optimiser per objective of a set. Make one per movement (warm
/// starts never cross movements, so results do not depend on how movements are shared among
/// threads).
#[derive(Debug, Clone)]
pub struct MovementSolver {
    objectives: ObjectiveSet,
    optimisers: [StaticOptimiser; OBJECTIVE_COUNT],
}

impl MovementSolver {
    pub fn new(config: &OptimisationConfig, objectives: ObjectiveSet) -> MovementSolver {
        let all = objectives.items;
        MovementSolver {
            objectives,
            optimisers: all.map(|o| StaticOptimiser::new(config, o)),
        }
    }

    pub fn objectives(&self) -> ObjectiveSet {
        self.objectives
    }

    /// Solves the frames of one movement (a stored slice, or frames computed on the fly, so that a
    /// movement that stops early costs only its first frames) and returns one outcome per
    /// objective.
    #[inline]
    pub fn solve<F: Borrow<PreparedFrame>>(
        &mut self,
        frames: impl IntoIterator<Item = F>,
        params: &MuscleParameters,
        stop: Stop,
    ) -> Outcomes {
        self.solve_visiting(frames, params, stop, |_| {})
    }

    /// [`MovementSolver::solve`], handing every frame to `visit` as soon as it is solved (to keep
    /// frame-by-frame details or curves). The loop ends when every objective has stopped.
    #[inline]
    pub fn solve_visiting<F: Borrow<PreparedFrame>>(
        &mut self,
        frames: impl IntoIterator<Item = F>,
        params: &MuscleParameters,
        stop: Stop,
        visit: impl FnMut(FrameVisit),
    ) -> Outcomes {
        self.run(frames, params, stop, f64::INFINITY, visit).0
    }

    /// [`MovementSolver::solve`] for a search that only wants movements whose peak contact force
    /// stays at or below `bound_n` (branch and bound): an objective stops as soon as one of its
    /// frames' ‖Eq. 7‖ exceeds the bound, and its outcome is `None` — the movement, solvable or
    /// not, cannot peak at or below it. An objective that never exceeds the bound gets exactly
    /// the outcome [`MovementSolver::solve`] gives (the same frames, in the same order, through
    /// the same optimiser).
    #[inline]
    pub fn solve_bounded<F: Borrow<PreparedFrame>>(
        &mut self,
        frames: impl IntoIterator<Item = F>,
        params: &MuscleParameters,
        stop: Stop,
        bound_n: f64,
    ) -> BoundedOutcomes {
        let (all, exceeded) = self.run(frames, params, stop, bound_n, |_| {});
        let mut outcomes = [None; OBJECTIVE_COUNT];
        for (o, out) in outcomes.iter_mut().enumerate() {
            if !exceeded[o] {
                *out = Some(all.outcomes[o]);
            }
        }
        BoundedOutcomes {
            objectives: self.objectives,
            outcomes,
        }
    }

    /// The loop behind every solve: per objective, frames until it stops (its first unsolvable
    /// frame under [`Stop::AtFirstFailure`], or a peak above `bound_n`); whether each exceeded
    /// the bound.
    #[inline]
    fn run<F: Borrow<PreparedFrame>>(
        &mut self,
        frames: impl IntoIterator<Item = F>,
        params: &MuscleParameters,
        stop: Stop,
        bound_n: f64,
        mut visit: impl FnMut(FrameVisit),
    ) -> (Outcomes, [bool; OBJECTIVE_COUNT]) {
        let n = self.objectives.len();
        let mut acc = [OutcomeAccumulator::default(); OBJECTIVE_COUNT];
        let mut running = [false; OBJECTIVE_COUNT];
        let mut exceeded = [false; OBJECTIVE_COUNT];
        running[..n].fill(true);
        for (i, frame) in frames.into_iter().enumerate() {
            let frame = frame.borrow();
            let f_max = frame_max_forces(params, frame);
            // The paper's constants by reference; only the posture model builds a matrix.
            let posture_arms;
            let arms = match params.posture_moment_arms {
                None => &params.moment_arms_m,
                Some(_) => {
                    posture_arms = params.frame_moment_arms(&frame.moment_arms_m);
                    &posture_arms
                }
            };
            let mut solved = [None; OBJECTIVE_COUNT];
            for o in 0..n {
                if !running[o] {
                    continue;
                }
                let solution = self.optimisers[o].solve(params, arms, &f_max, &frame.moments_nm);
                let hjcf_n = contact_force_n(
                    frame.hip_force_n,
                    &solution.forces_n,
                    &frame.hip_muscle_directions,
                );
                let s = SolvedFrame { solution, hjcf_n };
                if !acc[o].push(i, frame.time_s, &s) && stop == Stop::AtFirstFailure {
                    running[o] = false;
                }
                if acc[o].0.peak_hjcf_n > bound_n {
                    running[o] = false;
                    exceeded[o] = true;
                }
                solved[o] = Some(s);
            }
            visit(FrameVisit {
                index: i,
                frame,
                max_forces_n: &f_max,
                solved: &solved[..n],
            });
            if !running[..n].iter().any(|&r| r) {
                break;
            }
        }
        (
            Outcomes {
                objectives: self.objectives,
                outcomes: acc.map(|a| a.0),
            },
            exceeded,
        )
    }
}

/// One outcome per objective of a bounded solve ([`MovementSolver::solve_bounded`]): `None` for
/// an objective whose contact force exceeded the bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundedOutcomes {
    objectives: ObjectiveSet,
    outcomes: [Option<MovementOutcome>; OBJECTIVE_COUNT],
}

impl BoundedOutcomes {
    pub fn objectives(&self) -> ObjectiveSet {
        self.objectives
    }

    /// In the set's order.
    pub fn as_slice(&self) -> &[Option<MovementOutcome>] {
        &self.outcomes[..self.objectives.len()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objective_sets_refuse_repeats_and_emptiness() {
        use Objective::*;
        assert_eq!(
            ObjectiveSet::new(&[StressSquared, StressSquared]),
            Err(ObjectiveSetError::Repeated(StressSquared))
        );
        assert_eq!(ObjectiveSet::new(&[]), Err(ObjectiveSetError::Empty));
        let s = ObjectiveSet::new(&[StressSquared, ActivationSquared]).unwrap();
        assert_eq!(s.as_slice(), &[StressSquared, ActivationSquared]);
        assert_eq!(s.position(ActivationSquared), Some(1));
        assert_eq!(
            ObjectiveSet::single(StressSquared).as_slice(),
            &[StressSquared]
        );
        assert_eq!(ObjectiveSet::all().as_slice(), &Objective::ALL);
    }
}
