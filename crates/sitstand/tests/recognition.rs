//! Recognition that cannot fail silently (issue 19, point 6): the planar model's hip against the
//! recorded `pelvis_ty` (`recording::recognition`), the end of a rise whose joints never stop
//! (`recording::phases`), on OpenSim-written fixtures edited to reproduce each defect, and on the
//! real recordings of `../shared/data` (skipped with one line when it is absent).

use std::path::PathBuf;

use sitstand::api::{self, MotionInput, PersonRequest, RecordingOptions, RecordingRequest};
use sitstand::body::BodyModel;
use sitstand::config::Scenario;
use sitstand::interop::sto::StoTable;
use sitstand::recording::analysis::{joint_speeds, low_pass};
use sitstand::recording::person;
use sitstand::recording::phases::{kinematic_rises, Rise};
use sitstand::recording::recognition::{recognised_kinematics, MIN_CORRELATION};
use sitstand::recording::segments::{LegKinematics, ReadSettings};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/fixtures/recordings")
        .join(name)
}

fn options() -> RecordingOptions {
    RecordingOptions {
        trials: Some(0),
        paper_map: false,
        ..RecordingOptions::default()
    }
}

fn analyse(
    name: &str,
    text: String,
    height_m: Option<f64>,
    mass_kg: Option<f64>,
) -> Result<api::RecordingResults, api::Error> {
    let subject = api::subject(
        &Scenario::paper_default(),
        &PersonRequest {
            height_m,
            mass_kg,
            model: None,
        },
    )?;
    api::analyze_motion(
        &subject,
        &RecordingRequest::of(MotionInput {
            name: name.into(),
            text,
        }),
        &options(),
    )
}

/// The OpenCap fixture with `edit` applied to its table.
fn edited(edit: impl Fn(&mut StoTable)) -> String {
    let text = std::fs::read_to_string(fixture("opencap.mot")).unwrap();
    let mut t = StoTable::parse(&text).unwrap();
    edit(&mut t);
    t.to_sto_string().unwrap()
}

fn column(t: &mut StoTable, label: &str) -> usize {
    t.labels.iter().position(|l| l == label).unwrap()
}

#[test]
fn regression_a_knee_in_the_other_families_sign_is_read_by_pelvis_ty_not_refused() {
    // OpenCap's column names with gait2392's knee convention (knee_angle negative in flexion):
    // read with OpenCap's sign the knee bends backwards by 100° and the file was refused. The
    // planar hip of the reversed sign follows pelvis_ty, so that sign is used, and said.
    let original = analyse(
        "opencap.mot",
        std::fs::read_to_string(fixture("opencap.mot")).unwrap(),
        None,
        None,
    )
    .unwrap();
    let text = edited(|t| {
        for c in ["knee_angle_r", "knee_angle_l"] {
            let i = column(t, c);
            for v in &mut t.columns[i] {
                *v = -*v;
            }
        }
    });
    let r = analyse("gait_knee.mot", text, None, None).unwrap();
    let m = &r.analysis.mapping;
    assert!(
        m.chosen_by.contains("knee sign") && m.chosen_by.contains("pelvis_ty"),
        "{}",
        m.chosen_by
    );
    assert_eq!(m.legs[0].joints[1].sign, -1.0);
    assert!(m.pelvis_check.unwrap().holds());
    assert!(
        r.warnings()
            .iter()
            .any(|w| w.contains("the knee is read with the sign -1 × knee_angle_r")),
        "{:?}",
        r.warnings()
    );
    // The same rises as the file as OpenSim wrote it.
    assert_eq!(r.analysis.rises.len(), original.analysis.rises.len());
    for (a, b) in r.analysis.rises.iter().zip(&original.analysis.rises) {
        assert!((a.phase.seat_off_s - b.phase.seat_off_s).abs() < 1e-9);
        assert!((a.phase.end_s - b.phase.end_s).abs() < 1e-9);
    }
    // Named by the scenario, the sign is the user's: refused as before.
    let forced =
        Scenario::from_overrides_str("[analyze]\ncoordinate_set = \"opencap\"\n", "t").unwrap();
    let subject = api::subject(&forced, &PersonRequest::default()).unwrap();
    let text = edited(|t| {
        let i = column(t, "knee_angle_r");
        for v in &mut t.columns[i] {
            *v = -*v;
        }
    });
    let e = api::analyze_motion(
        &subject,
        &RecordingRequest::of(MotionInput {
            name: "gait_knee.mot".into(),
            text,
        }),
        &options(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("knee"), "{e}");
}

#[test]
fn regression_a_pelvis_ty_that_disagrees_with_the_planar_hip_is_named_not_silent() {
    // pelvis_ty that falls when the planar hip rises (here the fixture's own, mirrored about its
    // mean: a vertical axis pointing down). The recording is refused, naming pelvis_ty, the
    // coordinates behind the planar hip, what each did and the keys that settle it.
    let text = edited(|t| {
        let i = column(t, "pelvis_ty");
        let c = &mut t.columns[i];
        let mean = c.iter().sum::<f64>() / c.len() as f64;
        for v in c.iter_mut() {
            *v = 2.0 * mean - *v;
        }
    });
    let Err(e) = analyse("mixed.mot", text.clone(), None, None) else {
        panic!("a pelvis_ty falling as the hip rises was not refused");
    };
    let m = e.to_string();
    for x in [
        "motion file 'mixed.mot'",
        "disagrees with the recorded pelvis_ty",
        "pelvis_tilt, hip_flexion_r, knee_angle_r, ankle_angle_r",
        "correlation",
        "with the knee sign reversed",
        "analyze.coordinate_set",
    ] {
        assert!(m.contains(x), "'{x}' missing: {m}");
    }
    assert_eq!(e.kind(), api::ErrorKind::Input);
    // Naming the set analyses it as it is, with a warning.
    let forced =
        Scenario::from_overrides_str("[analyze]\ncoordinate_set = \"opencap\"\n", "t").unwrap();
    let subject = api::subject(&forced, &PersonRequest::default()).unwrap();
    let r = api::analyze_motion(
        &subject,
        &RecordingRequest::of(MotionInput {
            name: "mixed.mot".into(),
            text,
        }),
        &options(),
    )
    .unwrap();
    assert!(
        r.warnings()
            .iter()
            .any(|w| w.contains("disagrees with the recorded pelvis_ty")),
        "{:?}",
        r.warnings()
    );
}

/// `../shared/data/recordings/opencap_lab_p4` (relative to the workspace root), or `None` after
/// one printed line.
fn shared_recordings() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/recordings/opencap_lab_p4");
    if d.is_dir() {
        Some(d)
    } else {
        println!(
            "skipped: {} is absent (the real recordings, ../shared/data)",
            d.display()
        );
        None
    }
}

/// The rises `phases::kinematic_rises` finds in a file, as the analysis calls it (mean hip of
/// the legs; the joints' largest angular speed and its rate).
fn rises_in(path: &std::path::Path) -> Vec<Rise> {
    let text = std::fs::read_to_string(path).unwrap();
    let (table, layout) = StoTable::parse_with_layout(&text).unwrap();
    let p = person(&Scenario::paper_default(), Some(1.68), Some(62.6), None).unwrap();
    let settings = ReadSettings {
        hat_reference: p.scenario.analyze.hat_reference,
        filter: low_pass(&p),
    };
    let body = BodyModel::from_scenario(&p.scenario);
    let (_, kin) =
        recognised_kinematics(&table, &layout, &p.scenario.analyze, &settings, &body).unwrap();
    let n = kin.time_s.len();
    let mean = |f: &dyn Fn(&LegKinematics) -> &Vec<f64>| -> Vec<f64> {
        (0..n)
            .map(|i| kin.legs.iter().map(|l| f(l)[i]).sum::<f64>() / kin.legs.len() as f64)
            .collect()
    };
    let (w, wd) = joint_speeds(&kin);
    kinematic_rises(
        &kin.time_s,
        &mean(&|l| &l.hip_height_m),
        &mean(&|l| &l.hip_vertical_velocity_m_per_s),
        &mean(&|l| &l.hip_vertical_acceleration_m_per_s2),
        &w,
        &wd,
    )
    .unwrap_or_else(|e| panic!("{}: {e:?}", path.display()))
}

#[test]
fn real_trials_each_give_five_rises_and_their_planar_hip_follows_pelvis_ty() {
    // STSAsym1 (both IKs) gave "no rise found … at most 0.006 m": the person stands only
    // briefly, never still, between rises, and the end of each rise was searched for on into
    // the sit-down.
    let Some(dir) = shared_recordings() else {
        return;
    };
    for trial in ["STS1", "STSweakLegs1", "STSAsym1"] {
        for ik in ["ik", "manual_scaling_ik"] {
            let path = dir.join(format!("ik/{trial}_{ik}.mot"));
            let rises = rises_in(&path);
            for p in &rises {
                println!(
                    "{trial} {ik}: {:.2}–{:.2} s, {:.3} m, {:?}",
                    p.seat_off_s, p.end_s, p.hip_rise_m, p.end_least_joint_speed_rad_per_s
                );
            }
            assert_eq!(rises.len(), 5, "{trial} {ik}: {rises:#?}");
            for (k, p) in rises.iter().enumerate() {
                assert!(
                    p.hip_rise_m > 0.3 && p.end_s - p.seat_off_s > 0.5,
                    "{trial} {ik}: {p:?}"
                );
                assert!(!p.ends_at_recording_end, "{trial} {ik}: {p:?}");
                if let Some(next) = rises.get(k + 1) {
                    assert!(
                        p.end_s + 0.5 < next.seat_off_s,
                        "{trial} {ik}: {p:?} {next:?}"
                    );
                }
            }
            let result = analyse(
                &path.display().to_string(),
                std::fs::read_to_string(&path).unwrap(),
                Some(1.68),
                Some(62.6),
            );
            match (trial, result) {
                (_, Ok(r)) => {
                    let a = &r.analysis;
                    let check = a.mapping.pelvis_check.expect("the file has pelvis_ty");
                    assert!(
                        check.holds() && check.correlation > MIN_CORRELATION + 0.15,
                        "{trial} {ik}: {check:?}"
                    );
                    assert_eq!(a.mapping.chosen_by, "recognised from the column names");
                    assert_eq!(a.rises.len(), 5, "{trial} {ik}");
                }
                // The asymmetric trial's left heel is off the floor (toes down 20–35°): the
                // flat-foot model refuses it, saying so, not "no rise".
                ("STSAsym1", Err(e)) => {
                    assert!(e.to_string().contains("left foot far from flat"), "{e}")
                }
                (_, Err(e)) => panic!("{trial} {ik}: {e}"),
            }
        }
    }
}
