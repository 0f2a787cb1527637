//! Every shell writes the same bytes: what the CLI writes is exactly the file set the front door's
//! results give through `sitstand_report::files` (what the Python package and the web server will
//! call), file for file, for each command.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use sitstand::api::{
    self, AdviceRequest, Control, ExportRequest, MotionInput, MovementRequest, Objective,
    OutputSet, Scenario, SensitivityRequest, SweepRequest,
};
use sitstand_report::files;

fn cli(dir: &Path, args: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(
        o.status.success(),
        "sitstand {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Every file under `dir`, relative path → bytes.
fn read_tree(dir: &Path, prefix: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let rel = prefix.join(p.file_name().unwrap());
        if p.is_dir() {
            read_tree(&p, &rel, out);
        } else {
            out.insert(rel.display().to_string(), std::fs::read(&p).unwrap());
        }
    }
}

fn assert_same(dir: &Path, name: &str, set: &OutputSet) {
    let mut written = BTreeMap::new();
    read_tree(&dir.join(name), Path::new(""), &mut written);
    let built: BTreeMap<String, Vec<u8>> = set
        .paths()
        .map(|p| (p.display().to_string(), set.get(p).unwrap().to_vec()))
        .collect();
    assert_eq!(
        written.keys().collect::<Vec<_>>(),
        built.keys().collect::<Vec<_>>(),
        "{name}: the same files"
    );
    for (path, bytes) in &built {
        assert!(&written[path] == bytes, "{name}/{path} differs");
    }
}

#[test]
fn the_cli_writes_exactly_the_front_doors_file_sets() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let s = Scenario::paper_default();
    let none = Control::default();

    cli(d, &["reproduce", "--out", "reproduce"]);
    let study = api::run_study(&s, &none).unwrap();
    assert_same(d, "reproduce", &files::reproduce(&study, None).unwrap());

    cli(
        d,
        &[
            "movement",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--objective",
            "stress-squared",
            "--out",
            "movement",
        ],
    );
    let m = api::run_movement(
        &s,
        &MovementRequest::new(14.0, 11.0).with_objective(Objective::StressSquared),
    )
    .unwrap();
    assert_same(d, "movement", &files::movement(&m).unwrap());

    cli(
        d,
        &[
            "sensitivity",
            "--trials",
            "2",
            "--seed",
            "3",
            "--quiet",
            "--out",
            "sensitivity",
        ],
    );
    let r = api::run_sensitivity(
        &s,
        &SensitivityRequest {
            trials: Some(2),
            seed: Some(3),
        },
        &none,
    )
    .unwrap();
    assert_same(d, "sensitivity", &files::sensitivity(&r));

    cli(
        d,
        &[
            "sweep",
            "--param",
            "movement.duration_s=1:2:1",
            "--quiet",
            "--out",
            "sweep",
        ],
    );
    let w = api::run_sweep(
        &s,
        &SweepRequest::new(&["movement.duration_s=1:2:1"]),
        &none,
    )
    .unwrap();
    assert_same(d, "sweep", &files::sweep(&w).unwrap());

    cli(
        d,
        &[
            "advise",
            "--seat-height-m",
            "0.45",
            "--fine-step-cm",
            "0.5",
            "--fine-step-deg",
            "0.5",
            "--out",
            "advise",
        ],
    );
    let request = AdviceRequest {
        seat_height_m: Some(0.45),
        fine_step_cm: 0.5,
        fine_step_deg: 0.5,
        ..AdviceRequest::default()
    };
    let a = api::advise(&s, &request, &none).unwrap();
    assert_same(d, "advise", &files::advise(&a).unwrap());

    cli(
        d,
        &[
            "export-opensim",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--time-step-s",
            "0.01",
            "--out",
            "export",
        ],
    );
    let e = api::export_opensim(
        &s,
        &ExportRequest {
            movement: MovementRequest::new(14.0, 11.0),
            time_step_s: Some(0.01),
        },
    )
    .unwrap();
    assert_same(d, "export", &files::export_opensim(&e).unwrap());

    // A measured motion: the exported one, read back.
    cli(
        d,
        &[
            "analyze",
            "--motion",
            "export/motion_gait10dof18musc.mot",
            "--out",
            "analyze",
        ],
    );
    let motion = MotionInput {
        name: "export/motion_gait10dof18musc.mot".into(),
        text: std::fs::read_to_string(d.join("export/motion_gait10dof18musc.mot")).unwrap(),
    };
    let subject = api::subject(&s, &api::PersonRequest::default()).unwrap();
    let x = api::analyze_motion(
        &subject,
        &api::RecordingRequest::of(motion),
        &api::RecordingOptions::default(),
    )
    .unwrap();
    assert_same(d, "analyze", &files::analyze(&x, true).unwrap());
}
