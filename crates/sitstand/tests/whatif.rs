//! What-if studies: directions that hold by construction, agreement with the single run and the
//! sensitivity analysis, explanations of impossible requests, determinism.

use std::sync::atomic::AtomicBool;

use sitstand::config::{Objective, Scenario};
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::sensitivity::{self, results};
use sitstand::study::detail::movement_detail;
use sitstand::study::{NominalStudy, PreparedStudy, Summary};
use sitstand::whatif::explain::Constraint;
use sitstand::whatif::sweep::{self, SweepError, SweepPlan, SweepResult};
use sitstand::whatif::{advise, AdviceRequest, HipOffsetRule, StrengthGroup};

fn run_sweep(base: &Scenario, specs: &[&str], trials: Option<u32>) -> SweepResult {
    let specs: Vec<String> = specs.iter().map(|s| s.to_string()).collect();
    let plan = SweepPlan::new(base, &specs, HipOffsetRule::ScaleWithHeight).unwrap();
    let table = MuscleTable::embedded_default();
    sweep::run(&plan, &table, trials, &|_| {}, &AtomicBool::new(false)).unwrap()
}

/// The sweep's point equals the nominal study's summary, quantity by quantity.
fn assert_point_is_the_single_run(result: &SweepResult, scenario: &Scenario) {
    let table = MuscleTable::embedded_default();
    let summary = Summary::of(&NominalStudy::run(scenario, &table));
    let p = &result.points[0];
    assert_eq!(p.postures_generated, summary.postures_generated);
    assert_eq!(p.movements_adopted, summary.movements_adopted);
    assert_eq!(p.movements_normal, summary.movements_normal);
    let moment = summary.normal_peak_hip_extension_moment_nm_per_kg.unwrap();
    assert_eq!(
        p.normal_peak_hip_extension_moment_nm_per_kg.unwrap().mean,
        moment.mean
    );
    assert_eq!(p.objectives.len(), summary.objectives.len());
    for o in &p.objectives {
        let s = &summary.objectives[o.objective.key()];
        assert_eq!(o.movements_feasible, s.movements_feasible);
        assert_eq!(o.normal_movements_feasible, s.normal_movements_feasible);
        assert_eq!(
            o.normal_peak_hjcf_n_per_kg.unwrap().mean,
            s.normal_peak_hjcf_n_per_kg.unwrap().mean
        );
        let (a, b) = (o.min_peak_hjcf.unwrap(), s.min_peak_hjcf.unwrap());
        assert_eq!((a.hip_x_cm, a.trunk_deg), (b.hip_x_cm, b.trunk_deg));
        assert_eq!(a.peak_hjcf_n_per_kg, b.peak_hjcf_n_per_kg);
        assert_eq!(
            o.fit_peak_hjcf_vs_seat_off_hip.unwrap().slope,
            s.fit_peak_hjcf_vs_seat_off_hip
                .unwrap()
                .slope_n_per_kg_per_deg
        );
    }
}

#[test]
fn a_sweep_over_one_value_equals_the_single_run() {
    let base = Scenario::paper_default();
    let r = run_sweep(&base, &["chair.seat_height_m=0.4"], None);
    assert_eq!(r.points.len(), 1);
    assert_point_is_the_single_run(&r, &base);
    // … and so does a point inside a longer sweep, at another value.
    let r = run_sweep(&base, &["movement.duration_s=1.05:2.05:0.5"], None);
    assert_eq!(r.points.len(), 3);
    let single = run_sweep(&base, &["movement.duration_s=2.05"], None);
    assert_eq!(r.points[2], single.points[0]);
    let other = base.with_number("movement.duration_s", 2.05).unwrap();
    assert_point_is_the_single_run(&single, &other);
}

#[test]
fn a_strength_scale_of_one_reproduces_the_nominal_study() {
    let base = Scenario::paper_default();
    let r = run_sweep(&base, &["muscles.gluteus_maximus.strength_scale=1"], None);
    assert_point_is_the_single_run(&r, &base);

    let table = MuscleTable::embedded_default();
    let request = AdviceRequest {
        strength: vec![(StrengthGroup::All, 1.0)],
        ..AdviceRequest::default()
    };
    let scenario = request.scenario(&base).unwrap();
    assert_eq!(
        scenario.digest(),
        base.digest(),
        "a scale of 1 changes nothing"
    );
    let a = advise(&scenario, &table, &request);
    let summary = Summary::of(&NominalStudy::run(&base, &table));
    let nominal_min = summary.objectives["activation_squared"]
        .min_peak_hjcf
        .unwrap();
    let coarse_best = a.search.coarse_best_peak_hjcf_n.unwrap() / base.body.mass_kg;
    assert_eq!(coarse_best, nominal_min.peak_hjcf_n_per_kg);
    assert_eq!(a.search.coarse_adopted, summary.movements_adopted);
    assert_eq!(
        a.search.coarse_qualifying,
        summary.objectives["activation_squared"].movements_feasible
    );
}

#[test]
fn a_tighter_hip_flexion_limit_never_lowers_the_minimum_force() {
    let base = Scenario::paper_default();
    let r = run_sweep(&base, &["postures.max_hip_flexion_deg=80:150:5"], None);
    let min = |i: usize| {
        r.points[i].objectives[0]
            .min_peak_hjcf
            .map_or(f64::INFINITY, |m| m.peak_hjcf_n_per_kg)
    };
    for i in 1..r.points.len() {
        assert!(
            min(i) <= min(i - 1),
            "limit {} lowers the minimum",
            r.points[i].values[0]
        );
        assert!(
            r.points[i].objectives[0].movements_feasible
                >= r.points[i - 1].objectives[0].movements_feasible
        );
    }
    assert!(min(0).is_infinite(), "no movement below the 85° hip window");
    assert!(min(r.points.len() - 1).is_finite());

    let table = MuscleTable::embedded_default();
    let mut last = 0.0;
    for limit in [180.0, 120.0, 95.0, 88.0, 85.5, 85.2] {
        let request = AdviceRequest {
            max_hip_flexion_deg: Some(limit),
            ..AdviceRequest::default()
        };
        let a = advise(&request.scenario(&base).unwrap(), &table, &request);
        let f = a
            .movement
            .and_then(|m| m.peak_hjcf_n)
            .unwrap_or(f64::INFINITY);
        assert!(f >= last, "limit {limit}: {f} below {last}");
        last = f;
    }
}

#[test]
fn the_advised_movement_qualifies_and_beats_the_grid() {
    let base = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let request = AdviceRequest {
        trials: Some(3),
        ..AdviceRequest::default()
    };
    let a = advise(&base, &table, &request);
    let m = a
        .movement
        .as_ref()
        .expect("the paper's person has a movement");
    let n = m.peak_hjcf_n.unwrap();
    assert!(m.qualifies && n <= a.search.coarse_best_peak_hjcf_n.unwrap());
    assert!(a.search.fine_postures_evaluated > 0);
    // The movement in full (the stick figure's source) is the same movement.
    let d = movement_detail(
        &base,
        &table,
        m.hip_x_cm,
        m.trunk_deg,
        Objective::ActivationSquared,
    )
    .unwrap();
    assert!(d.posture.unwrap().adopted() && d.outcome.feasible);
    assert!((d.outcome.peak_hjcf_n - n).abs() <= 1e-9 * n);
    // A typical normal movement costs more, and the interval brackets something sensible.
    let t = a.typical_normal.as_ref().unwrap();
    assert!(t.qualifies && (t.seat_off_hip_deg - 93.0).abs() <= 8.0);
    assert!(t.peak_hjcf_n.unwrap() > n);
    // The median normal movement sits near the normal movements' mean.
    let mean = a.normal_mean_peak_hjcf_n.unwrap();
    assert!((t.peak_hjcf_n.unwrap() - mean.mean).abs() < mean.sd);
    let i = m.interval.unwrap();
    assert_eq!(i.trials, 3);
    assert!(a.summary.iter().any(|l| l.contains("body weights")));
}

#[test]
fn refinement_finds_the_exhaustive_fine_optimum() {
    // A small posture window around the optimum keeps the exhaustive search cheap.
    let base = Scenario::from_overrides_str(
        "[postures]\nhip_x_min_cm = 8.0\nhip_x_max_cm = 20.0\ntrunk_min_deg = 0.0\ntrunk_max_deg = 20.0\n",
        "test",
    )
    .unwrap();
    let table = MuscleTable::embedded_default();
    let refined = advise(&base, &table, &AdviceRequest::default());
    let request = AdviceRequest {
        exhaustive: true,
        ..AdviceRequest::default()
    };
    let exhaustive = advise(&base, &table, &request);
    assert_eq!(exhaustive.search.fine_postures_evaluated, 49 * 81);
    let (a, b) = (refined.movement.unwrap(), exhaustive.movement.unwrap());
    assert_eq!((a.hip_x_cm, a.trunk_deg), (b.hip_x_cm, b.trunk_deg));
    assert!(refined.search.fine_postures_evaluated < exhaustive.search.fine_postures_evaluated / 4);
}

#[test]
fn an_impossible_request_gets_the_explanation() {
    let base = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let cases: [(AdviceRequest, Constraint, &str); 3] = [
        (
            AdviceRequest {
                max_hip_flexion_deg: Some(60.0),
                ..AdviceRequest::default()
            },
            Constraint::HipFlexionLimit,
            "hip-flexion limit of 60°",
        ),
        (
            AdviceRequest {
                strength: vec![(StrengthGroup::All, 0.3)],
                ..AdviceRequest::default()
            },
            Constraint::Strength,
            "strength",
        ),
        (
            AdviceRequest {
                seat_height_m: Some(1.0),
                ..AdviceRequest::default()
            },
            Constraint::Reach,
            "cannot reach",
        ),
    ];
    for (request, constraint, words) in cases {
        let a = advise(&request.scenario(&base).unwrap(), &table, &request);
        assert!(a.movement.is_none());
        let e = a.explanation.expect("an explanation, not an empty result");
        assert!(
            e.blockers.iter().any(|b| b.constraint == constraint),
            "{constraint:?} not named: {}",
            e.message
        );
        assert!(e.message.contains(words), "{}", e.message);
        assert!(a.summary.iter().any(|l| l.contains(words)));
    }
}

#[test]
fn parameter_errors_name_the_parameter_and_what_is_allowed() {
    let base = Scenario::paper_default();
    let plan = |s: &str| SweepPlan::new(&base, &[s.to_string()], HipOffsetRule::Fixed);
    let e = plan("chair.seat_hieght_m=0.3:0.5:0.1").unwrap_err();
    assert!(matches!(e, SweepError::UnknownKey { .. }));
    let msg = e.to_string();
    assert!(
        msg.contains("chair.seat_hieght_m") && msg.contains("chair.seat_height_m"),
        "{msg}"
    );
    let e = plan("chair.seat_height_m=0.3-0.5").unwrap_err().to_string();
    assert!(e.contains("NAME=FROM:TO:STEP"), "{e}");
    let e = plan("chair.seat_height_m=0.3:2.0:0.1")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("chair.seat_height_m") && e.contains("[0.1, 1.2]"),
        "{e}"
    );
    let e = plan("movement.duration_s=2:1:0.1").unwrap_err().to_string();
    assert!(e.contains("exceeds"), "{e}");
    let three: Vec<String> = [
        "body.mass_kg=70",
        "body.height_m=1.7",
        "chair.seat_height_m=0.4",
    ]
    .map(String::from)
    .to_vec();
    assert!(matches!(
        SweepPlan::new(&base, &three, HipOffsetRule::Fixed),
        Err(SweepError::TooManyParameters { given: 3 })
    ));
}

#[test]
fn sweep_values_are_clean_and_two_parameters_make_a_grid() {
    let base = Scenario::paper_default();
    let specs = [
        "chair.seat_height_m=0.3:0.5:0.1",
        "body.height_m=1.6:1.8:0.2",
    ]
    .map(String::from);
    let plan = SweepPlan::new(&base, &specs, HipOffsetRule::ScaleWithHeight).unwrap();
    assert_eq!(plan.parameters[0].values, vec![0.3, 0.4, 0.5]);
    assert_eq!(plan.points.len(), 6);
    assert_eq!(plan.points[1].values, vec![0.3, 1.8]);
    let s = &plan.points[1].scenario;
    assert!((s.chair.hip_above_seat_m - 0.113 * 1.8 / 1.74).abs() < 1e-12);
    assert!((s.chair.seat_off_hip_height_m() - (0.3 + 0.113 * 1.8 / 1.74)).abs() < 1e-12);
}

#[test]
fn sweep_intervals_are_the_sensitivity_analysis_trials() {
    let base = Scenario::paper_default();
    let r = run_sweep(&base, &["chair.seat_height_m=0.4"], Some(4));
    let table = MuscleTable::embedded_default();
    let prepared = PreparedStudy::new(&base, &table);
    let run = sensitivity::run(
        &prepared,
        &MuscleParameters::from_scenario(&base),
        4,
        &|_| {},
        &AtomicBool::new(false),
    )
    .unwrap();
    let s = results::summary(&prepared, &run);
    for o in &r.points[0].objectives {
        let i = o.intervals.unwrap();
        let x = &s.objectives[o.objective.key()];
        let spread = |t: Option<sitstand::api::TrialSpread>| t.map(|t| t.spread);
        assert_eq!(spread(i.slope_n_per_kg_per_deg), x.slope_n_per_kg_per_deg);
        assert_eq!(
            spread(i.normal_peak_hjcf_n_per_kg),
            x.normal_mean_peak_hjcf_n_per_kg
        );
        assert_eq!(
            spread(i.min_peak_hjcf_seat_off_hip_deg),
            x.min_peak_hjcf_seat_off_hip_deg
        );
        let optimal: f64 = i.movements_feasible.map_or(0.0, |m| m.spread.median);
        assert!(optimal > 0.0);
        // Every interval says how many trials it rests on (at a 0.40 m seat, all of them).
        assert_eq!(i.trials, 4);
        assert_eq!(i.normal_peak_hjcf_n_per_kg.unwrap().trials, 4);
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let base = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let go = || {
        let r = run_sweep(&base, &["body.mass_kg=60:90:30"], Some(2));
        let request = AdviceRequest {
            trials: Some(2),
            ..AdviceRequest::default()
        };
        (r, advise(&base, &table, &request))
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    assert_eq!(one.install(go), three.install(go));
}

/// What limits an advice is checked by relaxing it: each binding constraint's excluded movement
/// fails that constraint alone, so the advice with the constraint relaxed is at most as high as
/// that movement (hip window: widened by --config; strength: every muscle twice as strong).
#[test]
fn relaxing_a_binding_constraint_admits_the_lower_movement_it_names() {
    let table = MuscleTable::embedded_default();
    let person = AdviceRequest {
        height_m: Some(1.60),
        mass_kg: Some(90.0),
        strength: vec![(StrengthGroup::All, 0.7)],
        trials: None,
        ..AdviceRequest::default()
    };
    let base = Scenario::paper_default();
    let a = advise(&person.scenario(&base).unwrap(), &table, &person);
    let limits = a.limits.as_ref().expect("a movement qualifies");
    let peak = a.movement.as_ref().unwrap().peak_hjcf_n.unwrap();
    let find = |c: Constraint| limits.binding.iter().find(|b| b.constraint == c);
    let window = find(Constraint::HipWindow).expect("the hip window binds");
    assert!(window.excluded.peak_hjcf_n < peak);
    assert!(window.excluded.seat_off_hip_deg < base.postures.hip_flexion_min_deg);
    let mut wide = base.clone();
    wide.postures.hip_flexion_min_deg = 40.0;
    let relaxed = advise(&person.scenario(&wide).unwrap(), &table, &person);
    let relaxed_peak = relaxed.movement.unwrap().peak_hjcf_n.unwrap();
    assert!(
        relaxed_peak <= window.excluded.peak_hjcf_n + 1e-6,
        "{relaxed_peak} > {}",
        window.excluded.peak_hjcf_n
    );
    // Strength binds at 70 %; at twice that (140 %) the advice is at most the movement it named.
    let strong = find(Constraint::Strength).expect("strength binds at 70 %");
    assert!(strong.excluded.peak_hjcf_n < strong.excluded.advised_peak_hjcf_n);
    let stronger = AdviceRequest {
        strength: vec![(StrengthGroup::All, 1.4)],
        ..person.clone()
    };
    let b = advise(&stronger.scenario(&base).unwrap(), &table, &stronger);
    assert!(b.movement.unwrap().peak_hjcf_n.unwrap() <= strong.excluded.peak_hjcf_n + 1e-6);
    // A limit the person gave that lies above the advised hip flexion does not bind.
    let limited = AdviceRequest {
        max_hip_flexion_deg: Some(95.0),
        ..person.clone()
    };
    let c = advise(&limited.scenario(&base).unwrap(), &table, &limited);
    let l = c.limits.unwrap();
    assert!(l
        .binding
        .iter()
        .all(|b| b.constraint != Constraint::HipFlexionLimit));
    assert!(l.not_binding[0].contains("hip-flexion limit of 95° does not bind"));
}
