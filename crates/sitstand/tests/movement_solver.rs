//! The one movement solver: solving every objective in one pass (F_MAX once per frame) gives
//! exactly what solving each objective alone gives, under either stopping rule; the nominal study,
//! its curves and the per-movement details all agree with it.

use std::sync::OnceLock;

use sitstand::config::{Objective, Scenario};
use sitstand::muscle::table::MuscleTable;
use sitstand::study::detail::movement_details;
use sitstand::study::nominal::{column, solve_all};
use sitstand::study::solve::{frame_max_forces, MovementSolver, ObjectiveSet, Stop};
use sitstand::study::{NominalStudy, PreparedStudy};

fn study() -> &'static (Scenario, MuscleTable, NominalStudy) {
    static S: OnceLock<(Scenario, MuscleTable, NominalStudy)> = OnceLock::new();
    S.get_or_init(|| {
        let s = Scenario::paper_default();
        let t = MuscleTable::embedded_default();
        let n = NominalStudy::run(&s, &t);
        (s, t, n)
    })
}

#[test]
fn one_pass_over_both_objectives_equals_each_objective_alone() {
    let (_, _, study) = study();
    let p: &PreparedStudy = &study.prepared;
    for stop in [Stop::Never, Stop::AtFirstFailure] {
        let both = solve_all(p, &study.params, ObjectiveSet::all(), stop);
        for (o, &objective) in Objective::ALL.iter().enumerate() {
            let alone = column(
                &solve_all(p, &study.params, ObjectiveSet::single(objective), stop),
                0,
            );
            assert_eq!(column(&both, o), alone, "{objective:?}, {stop:?}");
            if stop == Stop::Never {
                assert_eq!(study.outcomes(objective).unwrap(), alone.as_slice());
            }
        }
    }
    // The order of the set is the order of the outcomes.
    let reversed =
        ObjectiveSet::new(&[Objective::StressSquared, Objective::ActivationSquared]).unwrap();
    let r = solve_all(p, &study.params, reversed, Stop::Never);
    assert_eq!(
        column(&r, 0),
        study.outcomes(Objective::StressSquared).unwrap()
    );
}

#[test]
fn stopping_early_stops_each_objective_at_its_own_first_failure() {
    let (_, _, study) = study();
    let p = &study.prepared;
    let k = (0..p.movements())
        .find(|&k| !study.objectives[0].movements[k].feasible)
        .expect("the nominal study has unsolvable movements");
    let mut frames_seen = 0;
    let out = MovementSolver::new(&p.scenario.optimisation, ObjectiveSet::all()).solve_visiting(
        p.frames(k),
        &study.params,
        Stop::AtFirstFailure,
        |_| frames_seen += 1,
    );
    let first_failure = out
        .as_slice()
        .iter()
        .map(|o| o.worst_shortfall.unwrap().frame as usize)
        .max()
        .unwrap();
    // Feasibility does not depend on the objective: both stop at the same frame.
    assert_eq!(frames_seen, first_failure + 1);
    for o in out.as_slice() {
        assert!(!o.feasible);
        assert_eq!(o.infeasible_frames, 1);
    }
}

#[test]
fn the_studys_curves_are_its_solutions_at_the_curve_frames() {
    let (s, t, study) = study();
    let p = &study.prepared;
    let c = &study.curves;
    assert_eq!(c.movements.len(), p.movements());
    let mass = p.body.mass_kg;
    // Featured-size sample: a handful of feasible movements, re-solved frame by frame in full.
    let picks: Vec<usize> = (0..p.movements())
        .filter(|&k| study.objectives.iter().all(|o| o.movements[k].feasible))
        .step_by(97)
        .collect();
    assert!(picks.len() >= 3);
    for k in picks {
        let post = p.posture(k);
        let details =
            movement_details(s, t, post.hip_x_cm, post.trunk_deg, ObjectiveSet::all()).unwrap();
        for (o, d) in details.iter().enumerate() {
            assert_eq!(d.outcome, study.objectives[o].movements[k]);
            let curve = c.movements[k][o]
                .as_ref()
                .expect("feasible movements have curves");
            for (j, &fi) in c.frames.iter().enumerate() {
                let f = &d.frames[fi];
                assert_eq!(f.time_s, c.times_s[j]);
                assert!((f.hjcf_magnitude_n - curve.hjcf_n[j]).abs() / mass < 1e-9);
            }
        }
    }
    // Infeasible movements have none.
    for (k, m) in c.movements.iter().enumerate() {
        for (o, curve) in m.iter().enumerate() {
            assert_eq!(curve.is_some(), study.objectives[o].movements[k].feasible);
        }
    }
}

#[test]
fn details_carry_the_limits_the_solver_used() {
    let (s, t, study) = study();
    let d = &movement_details(s, t, 14.0, 11.0, ObjectiveSet::all()).unwrap();
    let p = &study.prepared;
    let k = (0..p.movements())
        .find(|&k| p.posture(k).hip_x_cm == 14.0 && p.posture(k).trunk_deg == 11.0)
        .unwrap();
    for (i, frame) in p.frames(k).iter().enumerate() {
        let f_max = frame_max_forces(&study.params, frame);
        assert_eq!(d[0].frames[i].max_forces_n, f_max);
        assert_eq!(d[1].frames[i].max_forces_n, f_max);
    }
}
