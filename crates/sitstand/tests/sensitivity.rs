//! Sensitivity analysis: reproducible draws, zero-width perturbations reproduce the nominal
//! study exactly, each perturbation changes only what it should, and feasibility does not depend
//! on the objective.

use std::sync::atomic::AtomicBool;
use std::sync::OnceLock;

use sitstand::config::{KOperation, Objective, Scenario};
use sitstand::joint::Joint;
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::{Muscle, MuscleParameters};
use sitstand::sensitivity::{self, apply, draw_trial, results};
use sitstand::study::nominal::{column, solve_all};
use sitstand::study::solve::{ObjectiveSet, Stop};
use sitstand::study::PreparedStudy;

fn prepared() -> &'static PreparedStudy {
    static P: OnceLock<PreparedStudy> = OnceLock::new();
    P.get_or_init(|| {
        PreparedStudy::new(&Scenario::paper_default(), &MuscleTable::embedded_default())
    })
}

fn scenario_with(text: &str) -> Scenario {
    Scenario::from_overrides_str(text, "test").unwrap()
}

fn sd() -> [f64; 8] {
    let s = Scenario::paper_default();
    Muscle::ALL.map(|m| s.muscles.muscle(m).pcsa_sd_cm2)
}

#[test]
fn trial_draws_do_not_depend_on_how_many_trials_are_run() {
    let s = Scenario::paper_default().sensitivity;
    let a = draw_trial(&s, &sd(), 7);
    let b = draw_trial(&s, &sd(), 7);
    assert_eq!(a, b);
    assert_ne!(draw_trial(&s, &sd(), 8).pcsa_offset_cm2, a.pcsa_offset_cm2);
    let mut other = s.clone();
    other.seed += 1;
    assert_ne!(
        draw_trial(&other, &sd(), 7).pcsa_offset_cm2,
        a.pcsa_offset_cm2
    );
}

#[test]
fn draws_stay_within_their_ranges() {
    for dist in ["uniform", "normal"] {
        let s = scenario_with(&format!("[sensitivity]\ndistribution = \"{dist}\"\n")).sensitivity;
        for t in 0..200 {
            let d = draw_trial(&s, &sd(), t);
            for i in 0..8 {
                assert!(d.pcsa_offset_cm2[i].abs() <= sd()[i]);
                assert!(d.k[i].abs() <= 0.5);
                for j in 0..3 {
                    assert!(d.moment_arm_offset_m[j][i].abs() <= 0.01);
                }
            }
        }
    }
}

#[test]
fn each_perturbation_changes_what_it_should_and_nothing_else() {
    let base = Scenario::paper_default();
    let nominal = MuscleParameters::from_scenario(&base);
    let only = |pcsa: f64, arm: f64, k: f64, op: &str| {
        let s = scenario_with(&format!(
            "[sensitivity]\npcsa_range_sd = {pcsa}\nmoment_arm_range_m = {arm}\nforce_length_k_range = {k}\nk_operation = \"{op}\"\n"
        ))
        .sensitivity;
        let d = draw_trial(&s, &sd(), 3);
        apply(&nominal, &d, s.k_operation, s.force_length_shift_scale)
    };
    // PCSA only.
    let p = only(1.0, 0.0, 0.0, "scale_fmax");
    assert_ne!(p.pcsa_cm2, nominal.pcsa_cm2);
    assert_eq!(p.moment_arms_m, nominal.moment_arms_m);
    assert_eq!(p.normalised_force_scale, nominal.normalised_force_scale);
    assert_eq!(p.force_length_width, nominal.force_length_width);
    // Moment arms only, and only on the joints each muscle crosses.
    let p = only(0.0, 0.01, 0.0, "scale_fmax");
    assert_eq!(p.pcsa_cm2, nominal.pcsa_cm2);
    for m in Muscle::ALL {
        for j in Joint::ALL {
            let (a, b) = (
                p.moment_arms_m[j.index()][m.index()],
                nominal.moment_arms_m[j.index()][m.index()],
            );
            if m.joints().contains(&j) {
                assert_ne!(a, b, "{m:?} {j:?}");
                assert!((a - b).abs() <= 0.01);
            } else {
                assert_eq!(a, 0.0);
            }
        }
    }
    // k, under each operation, touches only its own parameter.
    let p = only(0.0, 0.0, 0.5, "scale_fmax");
    assert_eq!(
        (p.pcsa_cm2, p.moment_arms_m),
        (nominal.pcsa_cm2, nominal.moment_arms_m)
    );
    assert!(p
        .normalised_force_scale
        .iter()
        .all(|&x| (0.5..=1.5).contains(&x) && x != 1.0));
    assert_eq!(p.fibre_length_shift, nominal.fibre_length_shift);
    let p = only(0.0, 0.0, 0.5, "shift_fibre_length");
    assert_eq!(p.normalised_force_scale, nominal.normalised_force_scale);
    assert!(p
        .fibre_length_shift
        .iter()
        .all(|&x| x != 0.0 && x.abs() <= 0.5 * 0.2));
    let p = only(0.0, 0.0, 0.5, "scale_width");
    assert_eq!(p.fibre_length_shift, nominal.fibre_length_shift);
    assert!(p
        .force_length_width
        .iter()
        .all(|&w| w != 0.45 && (0.225..=0.675).contains(&w)));
    let _ = KOperation::ScaleFmax;
}

#[test]
fn zero_width_perturbations_reproduce_the_nominal_study_exactly() {
    let s = scenario_with("[sensitivity]\npcsa_range_sd = 0\nmoment_arm_range_m = 0\nforce_length_k_range = 0\ntrials = 3\n");
    let zero = PreparedStudy::new(&s, &MuscleTable::embedded_default());
    let p = &zero;
    let nominal = MuscleParameters::from_scenario(&s);
    let run = sensitivity::run(p, &nominal, 3, &|_| {}, &AtomicBool::new(false)).unwrap();
    for (o, obj) in run.objectives.iter().enumerate() {
        let exact = column(
            &solve_all(p, &nominal, ObjectiveSet::single(*obj), Stop::Never),
            0,
        );
        let feasible = exact.iter().filter(|x| x.feasible).count();
        for r in &run.records {
            assert_eq!(r.params, nominal);
            assert_eq!(r.metrics[o].optimal_movements, feasible);
        }
        for (k, acc) in run.movements[o].iter().enumerate() {
            assert_eq!(acc.feasible_trials, if exact[k].feasible { 3 } else { 0 });
            if exact[k].feasible {
                let v = exact[k].peak_hjcf_n / p.body.mass_kg;
                assert_eq!(acc.peak_hjcf.mean(), Some(v));
                assert_eq!(acc.p975.value(), Some(v));
            }
        }
    }
}

#[test]
fn feasibility_is_the_same_under_both_objectives_and_trials_are_prefix_stable() {
    let p = prepared();
    let nominal = MuscleParameters::from_scenario(&p.scenario);
    let five = sensitivity::run(p, &nominal, 5, &|_| {}, &AtomicBool::new(false)).unwrap();
    let three = sensitivity::run(p, &nominal, 3, &|_| {}, &AtomicBool::new(false)).unwrap();
    assert_eq!(&five.records[..3], &three.records[..]);
    let summary = results::summary(p, &five);
    assert!(summary.feasibility_identical_across_objectives);
    let a = &summary.objectives[Objective::ActivationSquared.key()];
    let b = &summary.objectives[Objective::StressSquared.key()];
    assert_eq!(a.optimal_solutions, b.optimal_solutions);
    assert_eq!(a.solutions, 5 * p.movements() as u64);
    // The CSV of 3 trials is a prefix of that of 5 (after the header).
    let csv5 = String::from_utf8(results::SensitivityResults::of(p, &five).trials_csv()).unwrap();
    let csv3 = String::from_utf8(results::SensitivityResults::of(p, &three).trials_csv()).unwrap();
    assert!(csv5.starts_with(&csv3));
}

#[test]
fn a_cancelled_run_returns_nothing() {
    let p = prepared();
    let nominal = MuscleParameters::from_scenario(&p.scenario);
    assert!(sensitivity::run(p, &nominal, 5, &|_| {}, &AtomicBool::new(true)).is_err());
}

#[test]
fn the_files_read_back_into_the_types_that_wrote_them() {
    let p = prepared();
    let nominal = MuscleParameters::from_scenario(&p.scenario);
    let run = sensitivity::run(p, &nominal, 3, &|_| {}, &AtomicBool::new(false)).unwrap();
    let r = results::SensitivityResults::of(p, &run);
    let dir = tempfile::tempdir().unwrap();
    let mut json = serde_json::to_vec_pretty(&r.summary).unwrap();
    json.push(b'\n');
    std::fs::write(dir.path().join(results::SENSITIVITY_JSON), json).unwrap();
    std::fs::write(dir.path().join(results::UNCERTAINTY_CSV), r.movements_csv()).unwrap();
    let back = results::SavedSensitivity::read(dir.path()).unwrap();
    let want = results::SavedSensitivity::from(&r);
    assert!(back.summary == want.summary, "sensitivity.json reads back");
    let first_difference = back
        .movements
        .iter()
        .zip(&want.movements)
        .find(|(a, b)| a != b);
    assert!(first_difference.is_none(), "{first_difference:?}");
    assert_eq!(back.movements.len(), 2 * p.movements());
    assert_eq!(
        back.study_digest(),
        Some(p.scenario.study_digest().as_str())
    );
    // An empty directory holds no results, which is not an error.
    let empty = tempfile::tempdir().unwrap();
    assert!(results::SavedSensitivity::read(empty.path())
        .unwrap()
        .is_empty());
}
