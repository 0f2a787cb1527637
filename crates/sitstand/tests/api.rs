//! The front door: run control (cancellation, progress), one error type whose kind tells bad input
//! from cancellation, and results that match the modules behind it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use sitstand::api::{
    self, AdviceRequest, Control, Error, ErrorKind, MovementRequest, Objective, Scenario,
    SensitivityRequest, SweepRequest,
};

fn small() -> Scenario {
    Scenario::from_overrides_str(
        "[postures]\nhip_x_step_cm = 4\ntrunk_step_deg = 4\n",
        "test",
    )
    .unwrap()
}

/// Runs `f` with a control whose flag is raised at the first progress report; returns the reports.
fn cancelled_at_first_report<T: std::fmt::Debug>(
    f: impl FnOnce(&Control) -> Result<T, Error>,
) -> (Result<T, Error>, Vec<(u64, u64)>) {
    let stop = AtomicBool::new(false);
    let seen = Mutex::new(Vec::new());
    let progress = |d: u64, t: u64| {
        seen.lock().unwrap().push((d, t));
        stop.store(true, Ordering::Relaxed);
    };
    let control = Control::default()
        .with_cancel(&stop)
        .with_progress(&progress);
    let r = f(&control);
    (r, seen.into_inner().unwrap())
}

#[test]
fn a_raised_flag_cancels_every_long_call() {
    let s = small();
    let stop = AtomicBool::new(true);
    let c = Control::default().with_cancel(&stop);
    let kinds = [
        api::run_study(&s, &c).map(|_| ()),
        api::run_sensitivity(&s, &SensitivityRequest::default(), &c).map(|_| ()),
        api::run_sweep(&s, &SweepRequest::new(&["movement.duration_s=1:2:1"]), &c).map(|_| ()),
        api::advise(&s, &AdviceRequest::default(), &c).map(|_| ()),
    ]
    .map(|r| r.unwrap_err().kind());
    assert_eq!(kinds, [ErrorKind::Cancelled; 4]);
}

#[test]
fn cancelling_midway_returns_cancelled_not_a_partial_result() {
    let s = small();
    let (r, seen) = cancelled_at_first_report(|c| {
        api::run_sensitivity(
            &s,
            &SensitivityRequest {
                trials: Some(64),
                seed: None,
            },
            c,
        )
    });
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
    assert_eq!(seen.len(), 1, "stopped at the next check: {seen:?}");
    assert!(seen[0].0 < 64);
    let (r, _) = cancelled_at_first_report(|c| {
        api::run_sweep(&s, &SweepRequest::new(&["movement.duration_s=1:2:0.5"]), c)
    });
    assert!(matches!(r, Err(Error::Cancelled)));
    let (r, _) = cancelled_at_first_report(|c| api::run_study(&s, c));
    assert!(matches!(r, Err(Error::Cancelled)));
    let (r, _) = cancelled_at_first_report(|c| api::advise(&s, &AdviceRequest::default(), c));
    assert!(matches!(r, Err(Error::Cancelled)));
}

#[test]
fn progress_rises_to_its_total() {
    let s = small();
    for run in [
        Box::new(|c: &Control| api::run_study(&s, c).map(|_| ())) as Box<dyn Fn(&Control) -> _>,
        Box::new(|c: &Control| {
            api::run_sensitivity(
                &s,
                &SensitivityRequest {
                    trials: Some(20),
                    seed: None,
                },
                c,
            )
            .map(|_| ())
        }),
        Box::new(|c: &Control| {
            api::run_sweep(
                &s,
                &SweepRequest::new(&["chair.seat_height_m=0.4:0.5:0.05"]),
                c,
            )
            .map(|_| ())
        }),
        Box::new(|c: &Control| api::advise(&s, &AdviceRequest::default(), c).map(|_| ())),
    ] {
        let seen = Mutex::new(Vec::new());
        let progress = |d: u64, t: u64| seen.lock().unwrap().push((d, t));
        run(&Control::default().with_progress(&progress)).unwrap();
        let seen = seen.into_inner().unwrap();
        assert!(!seen.is_empty());
        assert!(seen.windows(2).all(|w| w[0].0 <= w[1].0), "{seen:?}");
        let (done, total) = *seen.last().unwrap();
        assert_eq!(done, total, "{seen:?}");
    }
}

#[test]
fn bad_input_is_an_input_error_naming_what_is_wrong() {
    let mut s = Scenario::paper_default();
    // A scenario edited field by field is validated again.
    s.optimisation.objectives = vec![Objective::StressSquared, Objective::StressSquared];
    let e = api::run_study(&s, &Control::default()).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Input);
    assert!(e.to_string().contains("optimisation.objectives"), "{e}");
    s = Scenario::paper_default();
    s.body.mass_kg = -1.0;
    let e = api::run_movement(&s, &MovementRequest::new(14.0, 11.0)).unwrap_err();
    assert!(e.to_string().contains("body.mass_kg"), "{e}");
    let s = Scenario::paper_default();
    let mut two = MovementRequest::new(14.0, 11.0);
    two.objectives = vec![Objective::ActivationSquared; 2];
    let e = api::run_movement(&s, &two).unwrap_err();
    assert_eq!(e.argument(), Some("objectives"));
    let e = api::run_movement(&s, &MovementRequest::new(150.0, 11.0)).unwrap_err();
    assert!(matches!(e, Error::Unreachable { .. }), "{e}");
    let e = api::run_sensitivity(
        &s,
        &SensitivityRequest {
            trials: Some(0),
            seed: None,
        },
        &Control::default(),
    )
    .unwrap_err();
    assert_eq!((e.kind(), e.argument()), (ErrorKind::Input, Some("trials")));
    assert!(e.to_string().contains("sensitivity.trials"), "{e}");
    let e = api::advise(
        &s,
        &AdviceRequest {
            fine_step_cm: Some(2.0),
            ..AdviceRequest::default()
        },
        &Control::default(),
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "fine_step_cm 2 is out of range; allowed: [0.1, 1] (1/10 of the scenario grid's step postures.hip_x_step_cm = 1, up to that step)"
    );
    let bad = api::MotionInput {
        name: "x.mot".into(),
        text: "nothing".into(),
    };
    let subject = api::subject(&s, &api::PersonRequest::default()).unwrap();
    let e = api::analyze_motion(
        &subject,
        &api::RecordingRequest::of(bad),
        &api::RecordingOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.kind(), api::ErrorKind::Input);
    assert!(e.to_string().starts_with("motion file 'x.mot'"), "{e}");
}

#[test]
fn a_movement_under_both_objectives_is_each_alone() {
    let s = Scenario::paper_default();
    let mut both = MovementRequest::new(14.0, 11.0);
    both.objectives = vec![Objective::StressSquared, Objective::ActivationSquared];
    let m = api::run_movement(&s, &both).unwrap();
    for (d, o) in m.details.iter().zip(&both.objectives) {
        let alone =
            api::run_movement(&s, &MovementRequest::new(14.0, 11.0).with_objective(*o)).unwrap();
        assert_eq!(d, alone.first());
    }
}

#[test]
fn sensitivity_of_another_study_is_left_out_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let s = small();
    let r = api::run_sensitivity(
        &s,
        &SensitivityRequest {
            trials: Some(2),
            seed: None,
        },
        &Control::default(),
    )
    .unwrap();
    let mut json = serde_json::to_vec_pretty(&r.summary).unwrap();
    json.push(b'\n');
    std::fs::write(dir.path().join("sensitivity.json"), json).unwrap();
    std::fs::write(
        dir.path().join("movements_uncertainty.csv"),
        r.movements_csv(),
    )
    .unwrap();
    let same = api::saved_sensitivity_for(dir.path(), &s);
    assert!(same.warning.is_none());
    assert_eq!(same.sensitivity.unwrap().movements, r.movements);
    let other = api::saved_sensitivity_for(dir.path(), &Scenario::paper_default());
    assert!(other.sensitivity.is_none());
    assert!(other.warning.unwrap().contains("another study"));
    std::fs::write(dir.path().join("sensitivity.json"), "{").unwrap();
    let broken = api::saved_sensitivity_for(dir.path(), &s);
    assert!(broken.sensitivity.is_none() && broken.warning.is_some());
}
