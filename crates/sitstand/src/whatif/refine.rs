//! Coarse-to-fine search for the movement of least peak contact force.
//!
//! Stage 1 is the scenario's own grid (the paper's 1 cm × 1°). Stage 2 evaluates, on a finer
//! lattice (0.25 cm × 0.25° by default), every point within one coarse step of the best few
//! coarse candidates; then it repeats around the best point found so far until a round no longer
//! improves it. The minimum peak force sits on the edge of the admissible region (in the paper's
//! model, at the least hip flexion the windows and the balance filter allow), which a coarse grid
//! misses by up to one step; the fine stage recovers it at a few hundred extra movements instead
//! of the tens of thousands of an exhaustive fine grid. When no coarse posture is solvable, the
//! seeds are the adopted postures with the smallest shortfall, so a solvable movement between
//! grid points is still found.
//!
//! Determinism: points are visited in lattice order, evaluated in parallel and collected in
//! order, and candidates are ranked by a total order ([`Candidate::better_than`]).
//!
//! Cost: each round's points are solved against the best peak found before the round (branch
//! and bound, [`Evaluator::evaluate_below`]). The peak of a rise comes within its first frames,
//! so a point that cannot win is given up after a few of its 156 frames; the rounds, the points
//! they visit and the best found are exactly those of solving every point to the end.

use std::collections::{BTreeSet, HashSet};

use serde::{Deserialize, Serialize};

use super::search::{best, Candidate, Evaluator, Lattice, Rejecting};
use crate::muscle::MuscleParameters;

/// Coarse candidates refined around.
pub const SEEDS: usize = 8;
/// Refinement rounds at most (each one re-centred on the best point so far).
pub const MAX_ROUNDS: usize = 20;

/// What the fine stage did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Refinement {
    /// The best qualifying candidate over the coarse and the fine points.
    pub best: Option<Candidate>,
    /// Fine points evaluated (not counting coarse points).
    pub evaluated: usize,
    pub rounds: usize,
    /// The fine points evaluated, in order. An adopted point whose contact force exceeded the
    /// best peak found before its round is left unsolved (`outcome: None`): it could not win.
    #[serde(skip)]
    pub fine: Vec<Candidate>,
}

fn seeds(coarse: &[Candidate]) -> Vec<Candidate> {
    let mut qualifying: Vec<Candidate> = coarse.iter().copied().filter(|c| c.qualifies()).collect();
    if !qualifying.is_empty() {
        qualifying.sort_by(|a, b| {
            if a.better_than(b) {
                std::cmp::Ordering::Less
            } else if b.better_than(a) {
                std::cmp::Ordering::Greater
            } else {
                std::cmp::Ordering::Equal
            }
        });
        qualifying.truncate(SEEDS);
        return qualifying;
    }
    let shortfall = |c: &Candidate| {
        c.outcome
            .and_then(|o| o.worst_shortfall)
            .map_or(f64::INFINITY, |w| w.shortfall_nm.abs())
    };
    let mut near: Vec<Candidate> = coarse
        .iter()
        .copied()
        .filter(|c| c.rejections.is_empty() && c.outcome.is_some())
        .collect();
    near.sort_by(|a, b| {
        shortfall(a)
            .total_cmp(&shortfall(b))
            .then(a.hip_x_cm.total_cmp(&b.hip_x_cm))
            .then(a.trunk_deg.total_cmp(&b.trunk_deg))
    });
    near.truncate(SEEDS);
    near
}

/// Refines the coarse candidates (evaluated on `coarse_lattice`) on `fine`.
pub fn refine(
    evaluator: &Evaluator,
    params: &MuscleParameters,
    coarse: &[Candidate],
    coarse_lattice: &Lattice,
    fine: &Lattice,
) -> Refinement {
    let radius_i = (coarse_lattice.hip_x_step_cm / fine.hip_x_step_cm - 1e-9).ceil() as i64;
    let radius_j = (coarse_lattice.trunk_step_deg / fine.trunk_step_deg - 1e-9).ceil() as i64;
    let mut seen: HashSet<(i64, i64)> = HashSet::new();
    for c in coarse {
        let (i, j) = fine.index_of(c.hip_x_cm, c.trunk_deg);
        let (x, t) = fine.at(i, j);
        if (x - c.hip_x_cm).abs() < 1e-9 && (t - c.trunk_deg).abs() < 1e-9 {
            seen.insert((i, j));
        }
    }
    let mut found: Vec<Candidate> = Vec::new();
    let mut current = best(coarse).copied();
    let mut centres = seeds(coarse);
    let mut rounds = 0;
    while rounds < MAX_ROUNDS && !centres.is_empty() {
        let mut todo: BTreeSet<(i64, i64)> = BTreeSet::new();
        for c in &centres {
            let (ci, cj) = fine.index_of(c.hip_x_cm, c.trunk_deg);
            for i in ci - radius_i..=ci + radius_i {
                for j in cj - radius_j..=cj + radius_j {
                    if fine.contains(i, j) && !seen.contains(&(i, j)) {
                        todo.insert((i, j));
                    }
                }
            }
        }
        if todo.is_empty() {
            break;
        }
        rounds += 1;
        let points: Vec<(f64, f64)> = todo.iter().map(|&(i, j)| fine.at(i, j)).collect();
        seen.extend(todo);
        // Branch and bound: a point whose contact force exceeds the best peak so far at some
        // frame cannot be better than it (nor be this round's best if that is better), so it is
        // left unsolved from that frame on; the round's best, hence every result, is unchanged.
        let bound_n = current
            .and_then(|c| c.peak_hjcf_n())
            .unwrap_or(f64::INFINITY);
        let evaluated =
            evaluator.evaluate_all_below(&points, params, Rejecting::UntilFirst, bound_n);
        let round_best = best(&evaluated).copied();
        found.extend(evaluated);
        let improved = match (round_best, current) {
            (Some(r), Some(c)) => r.better_than(&c),
            (Some(_), None) => true,
            _ => false,
        };
        if !improved {
            break;
        }
        current = round_best;
        centres = round_best.into_iter().collect();
    }
    Refinement {
        best: current,
        evaluated: found.len(),
        rounds,
        fine: found,
    }
}
