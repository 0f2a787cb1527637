//! Movements evaluated one at a time, without keeping their frames: the engine of
//! `sitstand advise` and of fine grids far larger than a [`crate::study::PreparedStudy`] could
//! hold (a 1.6·10⁵-posture grid would need ≈ 1.6 GB of prepared frames).
//!
//! For one seat-off posture (hip x_p behind the ankle, trunk lean φ) the evaluator applies the
//! paper's filters — reach, the seat-off joint windows, the patient's hip-flexion limit
//! ([`crate::posture::posture_at`]) and the whole-body centre of mass over the feet
//! ([`crate::trajectory::is_balanced`]) — and, for a posture that passes, plays the cosine
//! movement to standing and solves each frame as soon as it is built: inverse dynamics, fibre
//! lengths and the hip muscles' lines of action exactly as
//! [`crate::study::prepare::prepare_movement`] computes them, then F_MAX (Eqs 5–6), static
//! optimisation (Eqs 1–4) and Eq. 7 through the study's
//! [`crate::study::solve::MovementSolver`]. An outcome here equals the prepared study's outcome
//! for the same posture (tested); an unsolvable movement stops at its first unsolvable frame.
//! Nothing is allocated per movement; postures are evaluated in parallel and collected in input
//! order, so results do not depend on the thread count.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::body::BodyModel;
use crate::config::{Objective, PostureConfig, Scenario};
use crate::contact::HipContactModel;
use crate::joint::JointAngles;
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::posture::{posture_at, Rejection, Rejections};
use crate::study::prepare::prepare_frame;
use crate::study::solve::{MovementOutcome, MovementSolver, ObjectiveSet, Stop};
use crate::trajectory::{is_balanced, Movement};

/// One seat-off posture of a search and what became of it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// Hip joint behind the ankle joint at seat-off, cm.
    pub hip_x_cm: f64,
    /// Trunk lean from vertical at seat-off, forward positive, degrees.
    pub trunk_deg: f64,
    /// Seat-off joint angles (rad); `None` when the leg cannot reach the hip.
    pub angles: Option<JointAngles>,
    /// The filters the posture fails (empty = adopted); all of them, or the first ones found
    /// (see [`Rejecting`]).
    pub rejections: Rejections,
    /// The solved movement, when it was solved.
    pub outcome: Option<MovementOutcome>,
}

impl Candidate {
    /// Adopted and solvable: every frame's moments met within the muscles' limits.
    pub fn qualifies(&self) -> bool {
        self.rejections.is_empty() && self.outcome.is_some_and(|o| o.feasible)
    }

    /// Peak hip joint contact force (N, per leg) of a qualifying candidate.
    pub fn peak_hjcf_n(&self) -> Option<f64> {
        self.qualifies()
            .then(|| self.outcome.map(|o| o.peak_hjcf_n))
            .flatten()
    }

    /// Seat-off hip flexion, degrees (NaN when unreachable).
    pub fn hip_flexion_deg(&self) -> f64 {
        self.angles.map_or(f64::NAN, |q| q.hip().to_degrees())
    }

    /// Whether `self` is a better advice than `other`: lower peak contact force, then smaller
    /// hip distance, then smaller trunk lean (a total order, so the choice is deterministic).
    pub fn better_than(&self, other: &Candidate) -> bool {
        match (self.peak_hjcf_n(), other.peak_hjcf_n()) {
            (Some(a), Some(b)) => a
                .total_cmp(&b)
                .then(self.hip_x_cm.total_cmp(&other.hip_x_cm))
                .then(self.trunk_deg.total_cmp(&other.trunk_deg))
                .is_lt(),
            (Some(_), None) => true,
            _ => false,
        }
    }
}

/// The best qualifying candidate (see [`Candidate::better_than`]).
pub fn best<'a>(candidates: impl IntoIterator<Item = &'a Candidate>) -> Option<&'a Candidate> {
    candidates
        .into_iter()
        .filter(|c| c.qualifies())
        .reduce(|a, b| if b.better_than(a) { b } else { a })
}

/// A rectangular posture lattice: hip x_p = min + i·step (i < n), trunk φ = min + j·step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lattice {
    pub hip_x_min_cm: f64,
    pub hip_x_step_cm: f64,
    pub hip_x_count: usize,
    pub trunk_min_deg: f64,
    pub trunk_step_deg: f64,
    pub trunk_count: usize,
}

impl Lattice {
    /// The scenario's posture grid (the paper's 41 × 71 by default), the same values as
    /// [`crate::posture::generate`]. A grid without a count (only an unvalidated scenario's)
    /// gives an empty lattice.
    pub fn of(p: &PostureConfig) -> Lattice {
        Lattice::spanning(p, p.hip_x_step_cm, p.trunk_step_deg, usize::MAX).unwrap_or(Lattice {
            hip_x_min_cm: p.hip_x_min_cm,
            hip_x_step_cm: p.hip_x_step_cm,
            hip_x_count: 0,
            trunk_min_deg: p.trunk_min_deg,
            trunk_step_deg: p.trunk_step_deg,
            trunk_count: 0,
        })
    }

    /// The scenario's posture range at other steps, or `None` when it holds more than
    /// `max_points` points (or has no finite count: see [`crate::config::grid_count`]).
    pub fn spanning(
        p: &PostureConfig,
        hip_x_step_cm: f64,
        trunk_step_deg: f64,
        max_points: usize,
    ) -> Option<Lattice> {
        let hip_x_count = crate::config::grid_count(p.hip_x_min_cm, p.hip_x_max_cm, hip_x_step_cm)?;
        let trunk_count =
            crate::config::grid_count(p.trunk_min_deg, p.trunk_max_deg, trunk_step_deg)?;
        hip_x_count
            .checked_mul(trunk_count)
            .filter(|&n| n <= max_points)?;
        Some(Lattice {
            hip_x_min_cm: p.hip_x_min_cm,
            hip_x_step_cm,
            hip_x_count,
            trunk_min_deg: p.trunk_min_deg,
            trunk_step_deg,
            trunk_count,
        })
    }

    /// Number of points (the product fits: see [`Lattice::spanning`]).
    pub fn len(&self) -> usize {
        self.hip_x_count * self.trunk_count
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Point `k` (hip outer, trunk inner, as in the paper's grid): (hip x cm, trunk deg).
    pub fn point(&self, k: usize) -> (f64, f64) {
        let (i, j) = (k / self.trunk_count, k % self.trunk_count);
        self.at(i as i64, j as i64)
    }

    /// The point at lattice indices (i, j), which may lie outside the counts.
    pub fn at(&self, i: i64, j: i64) -> (f64, f64) {
        (
            self.hip_x_min_cm + i as f64 * self.hip_x_step_cm,
            self.trunk_min_deg + j as f64 * self.trunk_step_deg,
        )
    }

    /// Whether indices (i, j) lie inside the lattice.
    pub fn contains(&self, i: i64, j: i64) -> bool {
        i >= 0 && j >= 0 && (i as usize) < self.hip_x_count && (j as usize) < self.trunk_count
    }

    /// Nearest lattice indices of a point.
    pub fn index_of(&self, hip_x_cm: f64, trunk_deg: f64) -> (i64, i64) {
        (
            ((hip_x_cm - self.hip_x_min_cm) / self.hip_x_step_cm).round() as i64,
            ((trunk_deg - self.trunk_min_deg) / self.trunk_step_deg).round() as i64,
        )
    }
}

/// Which filters a posture is tested against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rejecting {
    /// Every filter, so that [`Candidate::rejections`] lists all reasons (for explanations).
    Every,
    /// Up to the first failing one (enough to know the posture is out; faster).
    UntilFirst,
}

/// Evaluates seat-off postures of one scenario under one objective.
#[derive(Debug, Clone)]
pub struct Evaluator<'a> {
    pub scenario: &'a Scenario,
    pub table: &'a MuscleTable,
    pub body: BodyModel,
    pub contact: HipContactModel,
    pub objective: Objective,
    /// Whether the searches give up a movement as soon as it cannot beat the best so far
    /// ([`Evaluator::solve_below`]; on by default). Off, every movement is solved to the end:
    /// the reference the tests compare the pruned searches with.
    pub prune: bool,
}

impl<'a> Evaluator<'a> {
    pub fn new(scenario: &'a Scenario, table: &'a MuscleTable, objective: Objective) -> Self {
        Evaluator {
            scenario,
            table,
            body: BodyModel::from_scenario(scenario),
            contact: HipContactModel::from_scenario(scenario),
            objective,
            prune: true,
        }
    }

    /// The posture and the filters it fails, without solving it: all of them
    /// ([`Rejecting::Every`]), or up to the first ([`Rejecting::UntilFirst`]: the balance check,
    /// the costly one, is skipped for a posture the windows already reject).
    pub fn posture(&self, hip_x_cm: f64, trunk_deg: f64, rejecting: Rejecting) -> Candidate {
        let p = posture_at(self.scenario, &self.body, 0, hip_x_cm, trunk_deg);
        let mut rejections = p.rejections;
        let check = rejecting == Rejecting::Every || rejections.is_empty();
        if let (true, Some(q)) = (check, p.angles) {
            if !is_balanced(self.scenario, &self.body, &q) {
                rejections.insert(Rejection::Balance);
            }
        }
        Candidate {
            hip_x_cm,
            trunk_deg,
            angles: p.angles,
            rejections,
            outcome: None,
        }
    }

    /// The posture, solved when it is adopted (stopping at the first unsolvable frame).
    pub fn evaluate(
        &self,
        hip_x_cm: f64,
        trunk_deg: f64,
        params: &MuscleParameters,
        rejecting: Rejecting,
    ) -> Candidate {
        let mut c = self.posture(hip_x_cm, trunk_deg, rejecting);
        if c.rejections.is_empty() {
            let q = c.angles.expect("adopted postures are reachable");
            c.outcome = Some(self.solve(&q, params, true));
        }
        c
    }

    /// [`Evaluator::evaluate`] for a search that only wants movements peaking at or below
    /// `bound_n` (N): an adopted posture whose contact force exceeds the bound at some frame is
    /// left unsolved (`outcome: None`, see [`Evaluator::solve_below`]); every other candidate is
    /// exactly [`Evaluator::evaluate`]'s.
    pub fn evaluate_below(
        &self,
        hip_x_cm: f64,
        trunk_deg: f64,
        params: &MuscleParameters,
        rejecting: Rejecting,
        bound_n: f64,
    ) -> Candidate {
        let mut c = self.posture(hip_x_cm, trunk_deg, rejecting);
        if c.rejections.is_empty() {
            let q = c.angles.expect("adopted postures are reachable");
            c.outcome = self.solve_below(&q, params, bound_n);
        }
        c
    }

    /// A candidate evaluated with [`Rejecting::UntilFirst`] with every filter it fails, as
    /// [`Rejecting::Every`] would have found them: the balance check, skipped for a posture the
    /// cheaper filters already reject, is made now. (On a candidate evaluated with
    /// [`Rejecting::Every`] it changes nothing.)
    pub fn complete(&self, candidate: &Candidate) -> Candidate {
        let mut c = *candidate;
        if let Some(q) = c.angles {
            if !c.rejections.is_empty()
                && !c.rejections.contains(Rejection::Balance)
                && !is_balanced(self.scenario, &self.body, &q)
            {
                c.rejections.insert(Rejection::Balance);
            }
        }
        c
    }

    /// `candidate` solved whatever its rejections (a reachable posture), e.g. to learn whether a
    /// posture ruled out by one filter would otherwise be solvable.
    pub fn solve_anyway(
        &self,
        candidate: &Candidate,
        params: &MuscleParameters,
        stop_at_first_failure: bool,
    ) -> Candidate {
        let mut c = *candidate;
        if let Some(q) = c.angles {
            c.outcome = Some(self.solve(&q, params, stop_at_first_failure));
        }
        c
    }

    /// Evaluates many postures in parallel, results in input order.
    pub fn evaluate_all(
        &self,
        points: &[(f64, f64)],
        params: &MuscleParameters,
        rejecting: Rejecting,
    ) -> Vec<Candidate> {
        points
            .par_iter()
            .map(|&(x, t)| self.evaluate(x, t, params, rejecting))
            .collect()
    }

    /// [`Evaluator::evaluate_below`] of many postures in parallel, results in input order.
    pub fn evaluate_all_below(
        &self,
        points: &[(f64, f64)],
        params: &MuscleParameters,
        rejecting: Rejecting,
        bound_n: f64,
    ) -> Vec<Candidate> {
        points
            .par_iter()
            .map(|&(x, t)| self.evaluate_below(x, t, params, rejecting, bound_n))
            .collect()
    }

    /// Evaluates every point of a lattice in parallel, in lattice order.
    pub fn evaluate_lattice(
        &self,
        lattice: &Lattice,
        params: &MuscleParameters,
        rejecting: Rejecting,
    ) -> Vec<Candidate> {
        self.evaluate_lattice_below(lattice, params, rejecting, f64::INFINITY)
    }

    /// [`Evaluator::evaluate_below`] of every point of a lattice in parallel, in lattice order.
    pub fn evaluate_lattice_below(
        &self,
        lattice: &Lattice,
        params: &MuscleParameters,
        rejecting: Rejecting,
        bound_n: f64,
    ) -> Vec<Candidate> {
        (0..lattice.len())
            .into_par_iter()
            .map(|k| {
                let (x, t) = lattice.point(k);
                self.evaluate_below(x, t, params, rejecting, bound_n)
            })
            .collect()
    }

    /// The movement from seat-off angles `q0`, each frame computed and solved as soon as it is
    /// needed ([`prepare_frame`], [`MovementSolver`]), so an unsolvable movement stops early and
    /// nothing is stored; a fresh solver per movement.
    pub fn solve(
        &self,
        q0: &JointAngles,
        params: &MuscleParameters,
        stop_at_first_failure: bool,
    ) -> MovementOutcome {
        let stop = if stop_at_first_failure {
            Stop::AtFirstFailure
        } else {
            Stop::Never
        };
        let (mut solver, frames) = self.movement(q0);
        solver.solve(frames, params, stop).as_slice()[0]
    }

    /// [`Evaluator::solve`] (stopping at the first unsolvable frame) that gives up as soon as a
    /// frame's peak hip contact force exceeds `bound_n` (N): `None` then, for the movement —
    /// solvable or not — cannot peak at or below the bound. Otherwise exactly
    /// `solve(q0, params, true)` (see [`MovementSolver::solve_bounded`]). The searches use it to
    /// skip, after a few frames, movements that cannot beat the best one found (the peak comes
    /// early in the rise). Without [`Evaluator::prune`] the bound is ignored.
    pub fn solve_below(
        &self,
        q0: &JointAngles,
        params: &MuscleParameters,
        bound_n: f64,
    ) -> Option<MovementOutcome> {
        let bound_n = if self.prune { bound_n } else { f64::INFINITY };
        let (mut solver, frames) = self.movement(q0);
        solver
            .solve_bounded(frames, params, Stop::AtFirstFailure, bound_n)
            .as_slice()[0]
    }

    /// A fresh solver and the frames of the movement from `q0`, computed as they are taken.
    fn movement<'s>(
        &'s self,
        q0: &JointAngles,
    ) -> (
        MovementSolver,
        impl Iterator<Item = crate::study::prepare::PreparedFrame> + 's,
    ) {
        let movement = Movement::new(*q0, &self.scenario.movement);
        let solver = MovementSolver::new(
            &self.scenario.optimisation,
            ObjectiveSet::single(self.objective),
        );
        let frames = (0..movement.frames()).map(move |i| {
            prepare_frame(
                &self.body,
                &self.contact,
                self.table,
                &movement.joint_state(i),
            )
        });
        (solver, frames)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::nominal::{column, solve_all};
    use crate::study::PreparedStudy;

    #[test]
    fn streamed_outcomes_equal_the_prepared_studys() {
        let s = Scenario::paper_default();
        let table = MuscleTable::embedded_default();
        let prepared = PreparedStudy::new(&s, &table);
        let params = MuscleParameters::from_scenario(&s);
        let objective = Objective::ActivationSquared;
        let outcomes = column(
            &solve_all(
                &prepared,
                &params,
                ObjectiveSet::single(objective),
                Stop::AtFirstFailure,
            ),
            0,
        );
        let eval = Evaluator::new(&s, &table, objective);
        let lattice = Lattice::of(&s.postures);
        let all = eval.evaluate_lattice(&lattice, &params, Rejecting::Every);
        assert_eq!(all.len(), prepared.postures.len());
        let adopted: Vec<&Candidate> = all.iter().filter(|c| c.rejections.is_empty()).collect();
        assert_eq!(adopted.len(), prepared.movements());
        let mut infeasible = 0;
        for (k, c) in adopted.iter().enumerate() {
            let p = prepared.posture(k);
            assert_eq!((c.hip_x_cm, c.trunk_deg), (p.hip_x_cm, p.trunk_deg));
            let o = c.outcome.unwrap();
            // The same outcome, solvable or not (same frames, same solver, same stopping rule).
            assert_eq!(o, outcomes[k], "movement {k}");
            if !o.feasible {
                infeasible += 1;
            }
        }
        assert!(
            infeasible > 0,
            "the comparison covers unsolvable movements too"
        );
        for (c, p) in all.iter().zip(&prepared.postures) {
            assert_eq!(c.rejections, p.rejections);
        }
    }

    /// Branch and bound is exact: a bounded solve either gives exactly the unbounded outcome, or
    /// gives up on a movement whose unbounded peak does exceed the bound.
    #[test]
    fn a_bounded_solve_is_the_solve_or_a_movement_above_the_bound() {
        let s = Scenario::paper_default();
        let table = MuscleTable::embedded_default();
        let params = MuscleParameters::from_scenario(&s);
        let eval = Evaluator::new(&s, &table, Objective::ActivationSquared);
        let (mut same, mut given_up) = (0, 0);
        for (x, t) in [
            (14.0, 11.0),
            (10.0, 30.0),
            (18.0, 40.0),
            (22.0, 5.0),
            (6.0, 50.0),
        ] {
            let q = eval.posture(x, t, Rejecting::Every).angles.unwrap();
            let full = eval.solve(&q, &params, true);
            for f in [0.5, 0.9, 0.99, 1.0, 1.01, 2.0] {
                let bound = f * full.peak_hjcf_n;
                match eval.solve_below(&q, &params, bound) {
                    Some(o) => {
                        assert_eq!(o, full, "({x}, {t}) below {bound}");
                        same += 1;
                    }
                    None => {
                        assert!(full.peak_hjcf_n > bound, "({x}, {t}) below {bound}");
                        given_up += 1;
                    }
                }
            }
            let unpruned = Evaluator {
                prune: false,
                ..eval.clone()
            };
            assert_eq!(unpruned.solve_below(&q, &params, 0.0), Some(full));
        }
        assert!(same > 0 && given_up > 0);
    }

    /// Completing a candidate evaluated up to its first failing filter gives every filter's
    /// verdict.
    #[test]
    fn completed_candidates_have_every_rejection() {
        let s = Scenario::paper_default();
        let table = MuscleTable::embedded_default();
        let eval = Evaluator::new(&s, &table, Objective::ActivationSquared);
        let lattice = Lattice::of(&s.postures);
        let mut differ = 0;
        for k in (0..lattice.len()).step_by(7) {
            let (x, t) = lattice.point(k);
            let first = eval.posture(x, t, Rejecting::UntilFirst);
            let every = eval.posture(x, t, Rejecting::Every);
            differ += usize::from(first.rejections != every.rejections);
            assert_eq!(eval.complete(&first), every, "({x}, {t})");
            assert_eq!(eval.complete(&every), every, "({x}, {t})");
        }
        assert!(differ > 0, "some postures' balance was left unchecked");
    }

    #[test]
    fn lattice_points_follow_the_grid() {
        let s = Scenario::paper_default();
        let l = Lattice::of(&s.postures);
        assert_eq!(l.len(), 2911);
        assert_eq!(l.point(71), (1.0, 0.0));
        assert_eq!(l.point(70), (0.0, 70.0));
        let fine = Lattice::spanning(&s.postures, 0.25, 0.25, usize::MAX).unwrap();
        assert_eq!((fine.hip_x_count, fine.trunk_count), (161, 281));
        assert_eq!(fine.index_of(14.0, 11.0), (56, 44));
        assert_eq!(fine.at(56, 44), (14.0, 11.0));
        assert!(!fine.contains(-1, 0) && !fine.contains(161, 0) && fine.contains(160, 280));
    }
}
