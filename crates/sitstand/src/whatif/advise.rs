//! `sitstand advise`: the sit-to-stand movement of least peak hip contact force for one person —
//! body height and mass, seat height, hip-flexion range and muscle strength — among the movements
//! the paper's model admits: seat-off posture reachable, within the seat-off joint windows and
//! the hip-flexion limit, centre of mass over the feet throughout, and every frame's joint
//! moments producible by the (scaled) muscles.
//!
//! The movement space is the paper's: hip joint x_p behind the ankle at seat-off and trunk lean
//! φ, joint angles following the cosine profile to standing in the configured movement time.
//! Search: the scenario grid, then a finer lattice around the best candidates
//! ([`super::refine`]), or the whole fine lattice with `exhaustive`.
//!
//! Reading the posture as advice \[I\]: the model has no seat depth. At seat-off a person sitting
//! near the front of the seat has the hip joint about above the seat's front edge (the hip sits
//! `chair.hip_above_seat_m` above the seat surface and the thighs slope down from there), so
//! "ankles x_p in front of the hip joint" reads as "ankles about x_p in front of the seat edge".
//! Forces are per hip (the model is symmetric), in N and in body weights (m g).

pub use super::advice::{
    Advice, AdviceRequest, AdvisedMovement, Effective, ForceInterval, SearchStats, StrengthGroup,
};
use super::explain::explain;
use super::interval::{movement_interval, trial_parameters, MovementInterval};
use super::limits::advice_limits;
use super::refine::refine;
use super::search::{best, Candidate, Evaluator, Lattice, Rejecting};
use rayon::prelude::*;

use crate::config::Scenario;
use crate::control::{Cancelled, Control};
use crate::csv_format::decimal;
use crate::muscle::table::MuscleTable;
use crate::muscle::{Muscle, MuscleParameters};
use crate::posture::Rejection;
use crate::study::stats::MeanSd;

struct Context<'a> {
    evaluator: Evaluator<'a>,
    trial_sets: Vec<MuscleParameters>,
    weight_n: f64,
}

impl Context<'_> {
    fn movement(&self, c: &Candidate) -> AdvisedMovement {
        let q = c.angles.expect("advised postures are reachable");
        let heel_cm = 100.0 * self.evaluator.body.foot.heel_to_ankle_m;
        let o = c.outcome.filter(|o| o.feasible);
        let mass = self.evaluator.body.mass_kg;
        let interval = (!self.trial_sets.is_empty()).then(|| {
            let i: MovementInterval = movement_interval(&self.evaluator, &q, &self.trial_sets);
            ForceInterval {
                trials: i.trials,
                feasible_trials: i.feasible_trials,
                peak_hjcf_n: i.peak_hjcf_n,
                peak_hjcf_p05_body_weights: i.peak_hjcf_n.map(|s| s.p05 / self.weight_n),
                peak_hjcf_p95_body_weights: i.peak_hjcf_n.map(|s| s.p95 / self.weight_n),
            }
        });
        AdvisedMovement {
            hip_x_cm: c.hip_x_cm,
            trunk_deg: c.trunk_deg,
            seat_off_hip_deg: q.hip().to_degrees(),
            seat_off_knee_deg: q.knee().to_degrees(),
            seat_off_ankle_deg: q.ankle().to_degrees(),
            ankle_in_front_of_hip_cm: c.hip_x_cm,
            heel_in_front_of_hip_cm: c.hip_x_cm - heel_cm,
            qualifies: c.qualifies(),
            within_limits: c.rejections.is_empty(),
            feasible: o.is_some(),
            peak_hjcf_n: o.map(|o| o.peak_hjcf_n),
            peak_hjcf_n_per_kg: o.map(|o| o.peak_hjcf_n / mass),
            peak_hjcf_body_weights: o.map(|o| o.peak_hjcf_n / self.weight_n),
            peak_hjcf_time_s: o.map(|o| decimal(o.peak_hjcf_time_s)),
            interval,
        }
    }
}

/// Cautions about the advised movement: solvable in only some of the random parameter sets.
fn warnings(m: &AdvisedMovement) -> Vec<String> {
    let mut w = Vec::new();
    if let Some(i) = m.interval {
        if i.feasible_trials < i.trials {
            w.push(format!(
                "Caution: the model's muscles can perform the advised movement in only {} of {} random model-parameter sets (the uncertainty of muscle size, moment arms and force–length properties); in the other {} some frame needs more force than the muscles have, so a real person like you may find it hard. The interval above is over the {} sets that succeed.",
                i.feasible_trials,
                i.trials,
                i.trials - i.feasible_trials,
                i.feasible_trials
            ));
        }
    }
    w
}

/// The typical normal movement of a coarse grid (see [`Advice::typical_normal`]), solved.
fn typical_normal(
    scenario: &Scenario,
    evaluator: &Evaluator,
    params: &MuscleParameters,
    coarse: &[Candidate],
) -> Option<Candidate> {
    let p = &scenario.postures;
    let off_centre = |c: &Candidate| (c.hip_flexion_deg() - p.normal_hip_flexion_centre_deg).abs();
    let normal: Vec<Candidate> = coarse
        .iter()
        .filter(|c| {
            c.rejections.iter().all(|r| r == Rejection::HipFlexionLimit)
                && p.in_normal_window(c.hip_flexion_deg(), 0.0)
        })
        // The grid stopped at the first failing filter: a posture out by the hip-flexion limit
        // still has its balance to pass.
        .map(|c| evaluator.complete(c))
        .filter(|c| c.rejections.iter().all(|r| r == Rejection::HipFlexionLimit))
        .map(|c| match c.outcome {
            Some(_) => c,
            None => evaluator.solve_anyway(&c, params, true),
        })
        .collect();
    let peak = |c: &Candidate| c.outcome.filter(|o| o.feasible).map(|o| o.peak_hjcf_n);
    let mut solvable: Vec<Candidate> = normal
        .iter()
        .copied()
        .filter(|c| peak(c).is_some())
        .collect();
    if solvable.is_empty() {
        // None solvable: the one nearest the normal centre, to say so.
        return normal.into_iter().reduce(|a, b| {
            if off_centre(&b) < off_centre(&a) {
                b
            } else {
                a
            }
        });
    }
    solvable.sort_by(|a, b| {
        peak(a)
            .unwrap()
            .total_cmp(&peak(b).unwrap())
            .then(a.hip_x_cm.total_cmp(&b.hip_x_cm))
            .then(a.trunk_deg.total_cmp(&b.trunk_deg))
    });
    Some(solvable[(solvable.len() - 1) / 2])
}

/// Searches the person's scenario (see [`AdviceRequest::scenario`]) for the movement of least
/// peak hip contact force.
pub fn advise(scenario: &Scenario, table: &MuscleTable, request: &AdviceRequest) -> Advice {
    advise_controlled(scenario, table, request, &Control::default())
        .expect("a search without a cancellation flag runs to the end")
}

/// Search stages [`advise_controlled`] reports as progress.
pub const ADVICE_STAGES: u64 = 4;

/// [`advise`] under run control: cancellation is checked between the search's stages (the grid,
/// the fine search, the typical movement and the intervals, the explanation); progress counts
/// those stages (of [`ADVICE_STAGES`]).
pub fn advise_controlled(
    scenario: &Scenario,
    table: &MuscleTable,
    request: &AdviceRequest,
    control: &Control,
) -> Result<Advice, Cancelled> {
    search(scenario, table, request, control, true)
}

/// The search of [`advise_controlled`]; `prune: false` is the reference it must equal: every
/// posture through every filter, every movement solved to the end.
fn search(
    scenario: &Scenario,
    table: &MuscleTable,
    request: &AdviceRequest,
    control: &Control,
    prune: bool,
) -> Result<Advice, Cancelled> {
    control.check()?;
    let evaluator = Evaluator {
        prune,
        ..Evaluator::new(scenario, table, request.objective)
    };
    let params = MuscleParameters::from_scenario(scenario);
    let trial_sets = request
        .trials
        .map_or(Vec::new(), |n| trial_parameters(&evaluator, &params, n));
    let weight_n = evaluator.body.mass_kg * evaluator.body.gravity_m_per_s2;
    let ctx = Context {
        evaluator,
        trial_sets,
        weight_n,
    };
    let ev = &ctx.evaluator;

    let coarse_lattice = Lattice::of(&scenario.postures);
    let (fine_step_cm, fine_step_deg) = request.fine_steps(&scenario.postures);
    // The front door checks the steps (api::advise); a lattice beyond the posture limit would be
    // refused there, so none is searched here.
    let fine_lattice = Lattice::spanning(
        &scenario.postures,
        fine_step_cm,
        fine_step_deg,
        crate::config::MAX_POSTURES,
    )
    .unwrap_or(coarse_lattice);
    // Each posture up to its first failing filter: the balance check of a posture already out is
    // made later, only where it can change the answer (the limits, the typical movement, the
    // explanation: Evaluator::complete).
    let rejecting = if prune {
        Rejecting::UntilFirst
    } else {
        Rejecting::Every
    };
    let coarse = ev.evaluate_lattice(&coarse_lattice, &params, rejecting);
    let coarse_best = best(&coarse).copied();
    control.check()?;
    control.report(1, ADVICE_STAGES);
    let (found, fine_evaluated, rounds) = if request.exhaustive {
        // Branch and bound: a point above the best grid movement's peak cannot be the best.
        let bound_n = coarse_best
            .and_then(|c| c.peak_hjcf_n())
            .unwrap_or(f64::INFINITY);
        let fine =
            ev.evaluate_lattice_below(&fine_lattice, &params, Rejecting::UntilFirst, bound_n);
        let b = best(fine.iter().chain(&coarse)).copied();
        (b, fine.len(), 1)
    } else {
        let r = refine(ev, &params, &coarse, &coarse_lattice, &fine_lattice);
        (r.best, r.evaluated, r.rounds)
    };

    control.check()?;
    control.report(2, ADVICE_STAGES);
    let normal = |c: &Candidate| scenario.postures.in_normal_window(c.hip_flexion_deg(), 0.0);
    let normal_mean = MeanSd::of(
        coarse
            .iter()
            .filter(|c| normal(c))
            .filter_map(Candidate::peak_hjcf_n),
    );
    let typical = typical_normal(scenario, ev, &params, &coarse).map(|c| ctx.movement(&c));
    let movement = found.as_ref().map(|c| ctx.movement(c));
    control.check()?;
    control.report(3, ADVICE_STAGES);
    let explanation = found.is_none().then(|| {
        let every: Vec<Candidate> = coarse.par_iter().map(|c| ev.complete(c)).collect();
        explain(ev, &params, &every, &fine_lattice)
    });
    let limits = found
        .as_ref()
        .map(|c| advice_limits(ev, &params, &coarse, &fine_lattice, c));
    let warnings = movement.as_ref().map_or(Vec::new(), warnings);

    let s = scenario;
    let effective = Effective {
        height_m: s.body.height_m,
        mass_kg: s.body.mass_kg,
        seat_height_m: s.chair.seat_height_m,
        hip_above_seat_m: decimal(s.chair.hip_above_seat_m),
        seat_off_hip_height_m: decimal(s.chair.seat_off_hip_height_m()),
        max_hip_flexion_deg: s.postures.max_hip_flexion_deg,
        movement_duration_s: s.movement.duration_s,
        strength_scale: Muscle::ALL
            .iter()
            .map(|&m| (m, s.muscles.muscle(m).strength_scale))
            .collect(),
    };
    let search = SearchStats {
        coarse_hip_x_step_cm: coarse_lattice.hip_x_step_cm,
        coarse_trunk_step_deg: coarse_lattice.trunk_step_deg,
        coarse_postures: coarse.len(),
        coarse_adopted: coarse.iter().filter(|c| c.rejections.is_empty()).count(),
        coarse_qualifying: coarse.iter().filter(|c| c.qualifies()).count(),
        fine_hip_x_step_cm: fine_lattice.hip_x_step_cm,
        fine_trunk_step_deg: fine_lattice.trunk_step_deg,
        exhaustive: request.exhaustive,
        fine_postures_evaluated: fine_evaluated,
        refinement_rounds: rounds,
        coarse_best_peak_hjcf_n: coarse_best.and_then(|c| c.peak_hjcf_n()),
    };
    let mut advice = Advice {
        effective,
        objective: request.objective,
        search,
        movement,
        typical_normal: typical,
        normal_mean_peak_hjcf_n: normal_mean,
        explanation,
        limits,
        warnings,
        summary: Vec::new(),
        preset: s.preset,
        model: s.model_line(),
        configuration_digest: s.digest(),
    };
    advice.summary = advice.summary_lines(weight_n);
    control.report(ADVICE_STAGES, ADVICE_STAGES);
    Ok(advice)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Objective;

    /// The pruned search (filters up to the first failing one, movements given up once they
    /// cannot win) gives exactly the advice of the exhaustive reference, for people whose advice
    /// is bound by different constraints, and for people for whom nothing qualifies.
    #[test]
    fn the_pruned_advice_equals_the_reference_search() {
        let paper = Scenario::paper_default();
        let coarse = Scenario::from_overrides_str(
            "[postures]\nhip_x_step_cm = 2\ntrunk_step_deg = 2\n",
            "test",
        )
        .unwrap();
        let table = MuscleTable::embedded_default();
        let request = |f: &dyn Fn(&mut AdviceRequest)| {
            let mut r = AdviceRequest {
                trials: Some(4),
                ..AdviceRequest::default()
            };
            f(&mut r);
            r
        };
        let cases = [
            (&paper, request(&|_| {})),
            (&coarse, request(&|r| r.mass_kg = Some(95.0))),
            (&coarse, request(&|r| r.max_hip_flexion_deg = Some(95.0))),
            (&coarse, request(&|r| r.max_hip_flexion_deg = Some(70.0))),
            (
                &coarse,
                request(&|r| r.strength = vec![(StrengthGroup::All, 0.25)]),
            ),
            (
                &coarse,
                request(&|r| r.strength = vec![(StrengthGroup::KneeExtensors, 0.4)]),
            ),
            (
                &coarse,
                request(&|r| {
                    r.strength = vec![(StrengthGroup::HipExtensors, 0.5)];
                    r.max_hip_flexion_deg = Some(100.0);
                    r.objective = Objective::StressSquared;
                }),
            ),
            (&coarse, request(&|r| r.seat_height_m = Some(0.55))),
            (&coarse, request(&|r| r.movement_duration_s = Some(0.8))),
            (
                &coarse,
                request(&|r| {
                    r.exhaustive = true;
                    r.fine_step_cm = Some(0.5);
                    r.fine_step_deg = Some(0.5);
                    r.mass_kg = Some(60.0);
                }),
            ),
        ];
        let mut explained = 0;
        let mut bound = std::collections::BTreeSet::new();
        for (i, (scenario, r)) in cases.iter().enumerate() {
            let s = r.scenario(scenario).unwrap();
            let pruned = search(&s, &table, r, &Control::default(), true).unwrap();
            let reference = search(&s, &table, r, &Control::default(), false).unwrap();
            assert_eq!(pruned, reference, "case {i}: {r:?}");
            explained += usize::from(pruned.explanation.is_some());
            for b in pruned.limits.iter().flat_map(|l| &l.binding) {
                bound.insert(format!("{:?}", b.constraint));
            }
        }
        assert!(explained > 0, "a case where nothing qualifies");
        assert!(
            bound.len() >= 3,
            "cases bound by several constraints: {bound:?}"
        );
    }
}
