//! Why no movement qualifies: the constraint that rules everything out.
//!
//! Every posture of the search carries all the filters it fails ([`Rejection`]s: reach, the
//! seat-off hip / knee / ankle windows, the patient's hip-flexion limit, balance); an adopted
//! posture that cannot be solved fails on strength, at the joint whose moment falls short
//! ([`crate::study::solve::MovementOutcome::worst_shortfall`]). A constraint "rules everything
//! out" when relaxing it alone would admit movements: the postures it is the only reason to
//! reject are counted, and solved to tell whether they would also be within the patient's
//! strength.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::search::{Candidate, Evaluator, Lattice, Rejecting};
use crate::joint::Joint;
use crate::muscle::MuscleParameters;
use crate::posture::Rejection;

/// A hip-flexion limit at or above this is "no limit" (the default 180°).
pub const NO_HIP_LIMIT_DEG: f64 = 180.0;

/// One constraint a movement must meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Constraint {
    Reach,
    HipWindow,
    KneeWindow,
    AnkleWindow,
    HipFlexionLimit,
    Balance,
    /// The muscles cannot produce the required joint moments.
    Strength,
    /// The scenario's range of seat-off hip positions and trunk leans.
    SearchRange,
}

impl Constraint {
    /// The constraint a posture filter stands for.
    pub fn of(r: Rejection) -> Constraint {
        match r {
            Rejection::Unreachable => Constraint::Reach,
            Rejection::HipWindow => Constraint::HipWindow,
            Rejection::KneeWindow => Constraint::KneeWindow,
            Rejection::AnkleWindow => Constraint::AnkleWindow,
            Rejection::HipFlexionLimit => Constraint::HipFlexionLimit,
            Rejection::Balance => Constraint::Balance,
        }
    }
}

/// A constraint that, relaxed alone, would admit movements.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Blocker {
    pub constraint: Constraint,
    /// Postures rejected for this reason only (for strength: the adopted postures, none solvable).
    pub postures_admitted_if_relaxed: usize,
    /// … of which solvable with the patient's strength (strength itself: 0).
    pub solvable_if_relaxed: usize,
    /// Plain-language statement of the constraint and what it rules out.
    pub message: String,
}

/// Why nothing qualifies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Explanation {
    pub postures: usize,
    pub adopted: usize,
    /// Postures failing each filter (a posture may fail several).
    pub rejected_by: Vec<(String, usize)>,
    pub blockers: Vec<Blocker>,
    /// One plain-language paragraph.
    pub message: String,
}

fn range_deg(cs: &[Candidate], joint: Joint) -> (f64, f64) {
    cs.iter()
        .filter_map(|c| c.angles.map(|q| q.get(joint).to_degrees()))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// The least seat-off hip flexion of a posture that passes every filter but the hip-flexion limit,
/// on the fine lattice `fine` around the grid postures `only` (ruled out by that limit alone) —
/// the same lattice the advice is searched on, so that the number said here is the one an advice
/// without the limit reaches (not the coarse grid's, up to a grid step more). Coarse to fine as in
/// [`super::refine`]: the neighbourhood of the few least-flexed postures, then around the least
/// found, until a round finds none less flexed.
fn least_hip_flexion(evaluator: &Evaluator, only: &[Candidate], fine: &Lattice) -> Option<f64> {
    let mut relaxed = evaluator.scenario.clone();
    relaxed.postures.max_hip_flexion_deg = NO_HIP_LIMIT_DEG;
    let ev = Evaluator::new(&relaxed, evaluator.table, evaluator.objective);
    let p = &evaluator.scenario.postures;
    let (ri, rj) = (
        (p.hip_x_step_cm / fine.hip_x_step_cm - 1e-9).ceil() as i64,
        (p.trunk_step_deg / fine.trunk_step_deg - 1e-9).ceil() as i64,
    );
    let mut centres: Vec<Candidate> = only.to_vec();
    centres.sort_by(|a, b| a.hip_flexion_deg().total_cmp(&b.hip_flexion_deg()));
    centres.truncate(super::refine::SEEDS);
    let mut least = centres.first().map(Candidate::hip_flexion_deg)?;
    let mut seen = std::collections::BTreeSet::new();
    for _ in 0..super::refine::MAX_ROUNDS {
        let mut todo = std::collections::BTreeSet::new();
        for c in &centres {
            let (ci, cj) = fine.index_of(c.hip_x_cm, c.trunk_deg);
            for i in ci - ri..=ci + ri {
                for j in cj - rj..=cj + rj {
                    if fine.contains(i, j) && seen.insert((i, j)) {
                        todo.insert((i, j));
                    }
                }
            }
        }
        let points: Vec<(f64, f64)> = todo.iter().map(|&(i, j)| fine.at(i, j)).collect();
        let round = points
            .par_iter()
            .map(|&(x, t)| ev.posture(x, t, Rejecting::UntilFirst))
            .filter(|c| c.rejections.is_empty())
            .min_by(|a, b| {
                a.hip_flexion_deg()
                    .total_cmp(&b.hip_flexion_deg())
                    .then(a.hip_x_cm.total_cmp(&b.hip_x_cm))
                    .then(a.trunk_deg.total_cmp(&b.trunk_deg))
            });
        match round {
            Some(c) if c.hip_flexion_deg() < least => {
                least = c.hip_flexion_deg();
                centres = vec![c];
            }
            _ => break,
        }
    }
    Some(least)
}

fn describe(evaluator: &Evaluator, r: Rejection, only: &[Candidate], fine: &Lattice) -> String {
    let p = &evaluator.scenario.postures;
    let window = |j: Joint, name: &str, what: &str| {
        let (lo, hi) = p.window_deg(j);
        let (a, b) = range_deg(only, j);
        format!(
            "the model's seat-off {name} window ({lo}–{hi}° {what}, postures.{}_min/max_deg): the otherwise acceptable movements have {a:.1}–{b:.1}°",
            j.angle_name()
        )
    };
    match r {
        Rejection::Unreachable => format!(
            "reach: the legs cannot reach a hip {:.3} m above the floor at seat-off (seat height + hip above seat)",
            evaluator.scenario.chair.seat_off_hip_height_m()
        ),
        Rejection::HipWindow => window(Joint::Hip, "hip", "flexion"),
        Rejection::KneeWindow => window(Joint::Knee, "knee", "flexion"),
        Rejection::AnkleWindow => window(Joint::Ankle, "ankle", "dorsiflexion"),
        Rejection::HipFlexionLimit => {
            let (a, _) = range_deg(only, Joint::Hip);
            let least = least_hip_flexion(evaluator, only, fine).unwrap_or(a);
            format!(
                "the hip-flexion limit of {}° (--max-hip-flexion-deg): every otherwise acceptable movement needs at least {least:.1}° of hip flexion at seat-off (searched on the {} cm × {}° lattice)",
                p.max_hip_flexion_deg, fine.hip_x_step_cm, fine.trunk_step_deg
            )
        }
        Rejection::Balance => "balance: the body's centre of mass leaves the feet (heel to toe) during the movement".into(),
    }
}

fn strength_blocker(adopted: &[Candidate]) -> Blocker {
    let mut by_joint = [0usize; 3];
    let mut least: Option<(Joint, f64)> = None;
    for c in adopted {
        if let Some(w) = c.outcome.and_then(|o| o.worst_shortfall) {
            by_joint[w.joint.index()] += 1;
            if least.is_none_or(|(_, s)| w.shortfall_nm.abs() < s) {
                least = Some((w.joint, w.shortfall_nm.abs()));
            }
        }
    }
    let worst = Joint::ALL
        .into_iter()
        .max_by_key(|j| (by_joint[j.index()], std::cmp::Reverse(j.index())))
        .expect("three joints");
    let mut message = format!(
        "strength: none of the {} movements that fit the range and keep balance can be performed with the given strength; the {} moment falls short in {} of them",
        adopted.len(),
        worst.key(),
        by_joint[worst.index()]
    );
    if let Some((j, s)) = least {
        message.push_str(&format!(
            " (the closest one lacks {s:.1} N·m at the {} per leg)",
            j.key()
        ));
    }
    Blocker {
        constraint: Constraint::Strength,
        postures_admitted_if_relaxed: adopted.len(),
        solvable_if_relaxed: 0,
        message,
    }
}

/// Explains a search in which no candidate qualifies (`candidates`: the coarse grid, evaluated;
/// `fine`: the lattice the advice searched).
pub fn explain(
    evaluator: &Evaluator,
    params: &MuscleParameters,
    candidates: &[Candidate],
    fine: &Lattice,
) -> Explanation {
    let rejected_by: Vec<(String, usize)> = Rejection::ALL
        .iter()
        .map(|&r| {
            (
                r.key().to_string(),
                candidates
                    .iter()
                    .filter(|c| c.rejections.contains(r))
                    .count(),
            )
        })
        .collect();
    let adopted: Vec<&Candidate> = candidates
        .iter()
        .filter(|c| c.rejections.is_empty())
        .collect();
    let mut blockers = Vec::new();
    if !adopted.is_empty() {
        // Solved to the end: the worst shortfall over every frame, not the first one met.
        let full: Vec<Candidate> = adopted
            .par_iter()
            .map(|c| evaluator.solve_anyway(c, params, false))
            .collect();
        blockers.push(strength_blocker(&full));
    }
    for r in Rejection::ALL {
        let only: Vec<Candidate> = candidates
            .iter()
            .copied()
            .filter(|c| c.rejections.iter().eq([r]))
            .collect();
        if only.is_empty() {
            continue;
        }
        let solvable = if r == Rejection::Unreachable {
            0
        } else {
            only.par_iter()
                .map(|c| evaluator.solve_anyway(c, params, true))
                .filter(|c| c.outcome.is_some_and(|o| o.feasible))
                .count()
        };
        // With some movements adopted, only a relaxation that adds solvable ones is a way out.
        if !adopted.is_empty() && solvable == 0 {
            continue;
        }
        blockers.push(Blocker {
            constraint: Constraint::of(r),
            postures_admitted_if_relaxed: only.len(),
            solvable_if_relaxed: solvable,
            message: describe(evaluator, r, &only, fine),
        });
    }
    let message = message(candidates.len(), &adopted, &blockers, &rejected_by);
    Explanation {
        postures: candidates.len(),
        adopted: adopted.len(),
        rejected_by,
        blockers,
        message,
    }
}

fn message(
    postures: usize,
    adopted: &[&Candidate],
    blockers: &[Blocker],
    rejected_by: &[(String, usize)],
) -> String {
    let mut m = format!("No movement qualifies among {postures} seat-off postures. ");
    if blockers.is_empty() {
        let counts: Vec<String> = rejected_by
            .iter()
            .filter(|(_, n)| *n > 0)
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        m.push_str(&format!(
            "No single constraint is to blame: every posture fails at least two tests (postures failing each: {}).",
            counts.join(", ")
        ));
        return m;
    }
    for (i, b) in blockers.iter().enumerate() {
        if i == 0 {
            m.push_str("Ruled out by ");
        } else {
            m.push_str(if adopted.is_empty() {
                " Also: "
            } else {
                " Way out: "
            });
        }
        m.push_str(&b.message);
        if b.constraint != Constraint::Strength {
            m.push_str(&format!(
                "; relaxing it alone would admit {} movement{}, {} of them solvable with the given strength.",
                b.postures_admitted_if_relaxed,
                if b.postures_admitted_if_relaxed == 1 { "" } else { "s" },
                b.solvable_if_relaxed
            ));
        } else {
            m.push('.');
        }
    }
    m
}
