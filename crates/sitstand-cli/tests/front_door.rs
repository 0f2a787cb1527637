//! Every shell writes the same bytes: what the CLI writes is exactly the file set the front door's
//! results give through `sitstand_report::files` (what the Python package and the web server will
//! call), file for file, for each command.

mod common;
use common::*;

use std::collections::BTreeMap;
use std::path::Path;

use sitstand::api::{
    self, AdviceRequest, Control, ExportRequest, MotionInput, MovementRequest, Objective,
    OutputSet, RunId, Scenario, SensitivityRequest, SweepRequest,
};
use sitstand_report::files;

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

/// `set` as committed for `run` (with its manifest) is exactly what the CLI wrote in `dir/name`.
fn assert_same(dir: &Path, name: &str, set: &OutputSet, run: RunId) {
    let set = &set.with_manifest(&run);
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

    ok_in(d, &["reproduce", "--out", "reproduce"]);
    let study = api::run_study(&s, &none).unwrap();
    assert_same(
        d,
        "reproduce",
        &files::reproduce(&study, None).unwrap(),
        RunId::new("reproduce", &s, &()),
    );

    ok_in(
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
    let request = MovementRequest::new(14.0, 11.0).with_objective(Objective::StressSquared);
    let m = api::run_movement(&s, &request).unwrap();
    assert_same(
        d,
        "movement",
        &files::movement(&m).unwrap(),
        RunId::new("movement", &s, &request),
    );

    ok_in(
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
    let request = SensitivityRequest {
        trials: Some(2),
        seed: Some(3),
    };
    let r = api::run_sensitivity(&s, &request, &none).unwrap();
    assert_same(
        d,
        "sensitivity",
        &files::sensitivity(&r),
        RunId::new("sensitivity", &s, &request),
    );

    ok_in(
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
    let request = SweepRequest::new(&["movement.duration_s=1:2:1"]);
    let w = api::run_sweep(&s, &request, &none).unwrap();
    assert_same(
        d,
        "sweep",
        &files::sweep(&w).unwrap(),
        RunId::new("sweep", &s, &request),
    );

    ok_in(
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
        fine_step_cm: Some(0.5),
        fine_step_deg: Some(0.5),
        ..AdviceRequest::default()
    };
    let a = api::advise(&s, &request, &none).unwrap();
    assert_same(
        d,
        "advise",
        &files::advise(&a).unwrap(),
        RunId::new("advise", &s, &request),
    );

    ok_in(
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
    let request = ExportRequest {
        movement: MovementRequest::new(14.0, 11.0),
        time_step_s: Some(0.01),
    };
    let e = api::export_opensim(&s, &request).unwrap();
    assert_same(
        d,
        "export",
        &files::export_opensim(&e).unwrap(),
        RunId::new("export-opensim", &s, &request),
    );

    // A measured motion: the exported one, read back.
    ok_in(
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
    let options = api::RecordingOptions::default();
    let x = api::analyze_motion(&subject, &api::RecordingRequest::of(motion), &options).unwrap();
    // The run as the CLI names it in the manifest: its arguments.
    let request = serde_json::json!({
        "inputs": [],
        "motion": "export/motion_gait10dof18musc.mot",
        "grf": null,
        "model": null,
        "height_m": null,
        "mass_kg": null,
        "from_s": null,
        "to_s": null,
        "trials": options.trials,
        "objective": options.objective,
        "figures": true,
    });
    assert_same(
        d,
        "analyze",
        &files::analyze(&x, true).unwrap(),
        RunId::new("analyze", &subject.person.scenario, &request),
    );
}
