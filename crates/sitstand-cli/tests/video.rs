//! `sitstand analyze` and `advise --from-motion` on a video's keypoint files, recognised by
//! content: sitstand's CSV, a folder of OpenPose BODY_25 frames, a Sports2D `.trc` — each made
//! from sitstand's own movement filmed side-on (`recording::keypoints::synthetic`) — and the
//! errors of bad ones (exit 2, nothing written).

mod common;
use common::*;

use std::path::Path;

use sitstand::api::{self, KeypointSeries, MovementRequest, Scenario};
use sitstand::recording::keypoints::landmarks::index_of;
use sitstand::recording::keypoints::synthetic::{film, repeated_rises, Camera};

fn filmed() -> KeypointSeries {
    let m = api::run_movement(
        &Scenario::paper_default(),
        &MovementRequest::new(16.0, 17.0),
    )
    .unwrap();
    let d = m.first();
    let t: Vec<f64> = d.frames.iter().map(|f| f.time_s).collect();
    let q: Vec<[f64; 3]> = d.frames.iter().map(|f| f.angles_rad.0).collect();
    let (times, angles) = repeated_rises(&t, &q, 2, 1.0, 1.0, 30.0);
    let camera = Camera {
        noise_px: 1.0,
        roll_deg: 2.0,
        ..Camera::default()
    };
    film(&m.body, &times, &angles, &camera, 5)
}

/// The series as OpenPose would write it: one `*_keypoints.json` per frame (BODY_25).
fn write_openpose(s: &KeypointSeries, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let body25 = [
        (2, "right_shoulder"),
        (5, "left_shoulder"),
        (9, "right_hip"),
        (12, "left_hip"),
        (10, "right_knee"),
        (13, "left_knee"),
        (11, "right_ankle"),
        (14, "left_ankle"),
        (24, "right_heel"),
        (21, "left_heel"),
        (22, "right_foot_index"),
        (19, "left_foot_index"),
    ];
    for (i, f) in s.frames.iter().enumerate() {
        let mut flat = vec![0.0; 75];
        for (k, name) in body25 {
            let [x, y, v] = f.points[index_of(name).unwrap()].unwrap();
            flat[3 * k..3 * k + 3].copy_from_slice(&[x, y, v]);
        }
        let text = format!("{{\"version\":1.3,\"people\":[{{\"person_id\":[-1],\"pose_keypoints_2d\":{flat:?}}}]}}");
        std::fs::write(dir.join(format!("video_{i:012}_keypoints.json")), text).unwrap();
    }
}

/// The series as a Sports2D `.trc` (metres-free pixels, Y up).
fn write_trc(s: &KeypointSeries, path: &Path) {
    let markers = [
        ("LShoulder", "left_shoulder"),
        ("LHip", "left_hip"),
        ("LKnee", "left_knee"),
        ("LAnkle", "left_ankle"),
        ("LHeel", "left_heel"),
        ("LBigToe", "left_foot_index"),
    ];
    let mut out = format!(
        "PathFileType\t4\t(X/Y/Z)\tvideo.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n30\t30\t{}\t{}\tpx\nFrame#\tTime",
        s.frames.len(),
        markers.len()
    );
    for (m, _) in markers {
        out.push_str(&format!("\t{m}\t\t"));
    }
    out.push_str("\n\t");
    for k in 1..=markers.len() {
        out.push_str(&format!("\tX{k}\tY{k}\tZ{k}"));
    }
    out.push_str("\n\n");
    for (i, f) in s.frames.iter().enumerate() {
        out.push_str(&format!("{}\t{}", i + 1, f.time_s));
        for (_, name) in markers {
            let [x, y, _] = f.points[index_of(name).unwrap()].unwrap();
            out.push_str(&format!("\t{x}\t{}\t0", -y));
        }
        out.push('\n');
    }
    std::fs::write(path, out).unwrap();
}

fn rises(out: &Path) -> usize {
    json(&out.join("recording.json"))["rises"]
        .as_array()
        .unwrap()
        .len()
}

#[test]
fn keypoint_csv_openpose_folder_and_trc_are_analysed() {
    let tmp = tempfile::tempdir().unwrap();
    let s = filmed();
    let csv = tmp.path().join("video.csv");
    std::fs::write(&csv, s.to_csv()).unwrap();
    let out = tmp.path().join("csv_out");
    let o = ok(&[
        "analyze",
        "--motion",
        p(&csv),
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    assert!(
        text(&o.stdout).contains("video: left side"),
        "{}",
        text(&o.stdout)
    );
    assert_eq!(rises(&out), 2);
    let v = &json(&out.join("recording.json"))["video"];
    assert_eq!(v["side"], "left");
    assert!((v["roll_deg"].as_f64().unwrap() + 2.0).abs() < 1.0, "{v}");

    let frames = tmp.path().join("openpose");
    write_openpose(&s, &frames);
    let out = tmp.path().join("openpose_out");
    ok(&[
        "analyze",
        "--motion",
        p(&frames),
        "--frame-rate-hz",
        "30",
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    assert_eq!(rises(&out), 2);
    // without the frame rate: refused, naming what is missing, nothing written
    let out2 = tmp.path().join("openpose_no_rate");
    let o = sitstand(&["analyze", "--motion", p(&frames), "--out", p(&out2)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("frame_rate_hz"), "{}", stderr(&o));
    assert!(!out2.exists());

    let trc = tmp.path().join("video.trc");
    write_trc(&s, &trc);
    let out = tmp.path().join("trc_out");
    ok(&[
        "analyze",
        "--motion",
        p(&trc),
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    assert_eq!(rises(&out), 2);

    // a folder holding the CSV, the .trc and the OpenPose folder: three recordings
    let batch = tmp.path().join("batch_out");
    let inputs = tmp.path().join("inputs");
    std::fs::create_dir_all(&inputs).unwrap();
    std::fs::copy(&csv, inputs.join("phone.csv")).unwrap();
    std::fs::copy(&trc, inputs.join("sports2d.trc")).unwrap();
    write_openpose(&s, &inputs.join("openpose"));
    let o = sitstand(&[
        "analyze",
        p(&inputs),
        "--frame-rate-hz",
        "30",
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&batch),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for name in ["phone", "sports2d", "openpose"] {
        assert!(batch.join(name).join("recording.json").is_file(), "{name}");
    }
}

#[test]
fn advice_from_a_keypoint_file() {
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("video.csv");
    std::fs::write(&csv, filmed().to_csv()).unwrap();
    let out = tmp.path().join("advice");
    ok(&["advise", "--from-motion", p(&csv), "--out", p(&out)]);
    assert!(out.join("from_motion.json").is_file());
}

#[test]
fn bad_keypoint_files_are_refused_naming_the_fault() {
    let tmp = tempfile::tempdir().unwrap();
    for (name, content, says) in [
        (
            "unknown.csv",
            "time_s,left_hip_x_px,left_hip_y_px,elbow_x_px\n0,1,2,3\n".to_string(),
            "unknown column(s) elbow_x_px",
        ),
        (
            "nan.csv",
            "time_s,left_hip_x_px,left_hip_y_px\n0,1,2\n0.1,oops,2\n".to_string(),
            "line 3",
        ),
        (
            "nobody.csv",
            {
                let mut s = filmed();
                for f in &mut s.frames {
                    f.points.iter_mut().for_each(|p| *p = None);
                }
                s.to_csv()
            },
            "no person",
        ),
    ] {
        let f = tmp.path().join(name);
        std::fs::write(&f, content).unwrap();
        let out = tmp.path().join(format!("{name}_out"));
        let o = sitstand(&["analyze", "--motion", p(&f), "--out", p(&out)]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{name}: {}", stderr(&o));
        assert!(!out.exists(), "{name}");
    }
}

/// Regression: a bad `--keypoint-cutoff-hz` was reported as `--lowpass-cutoff-hz`, a flag that
/// does not exist, and one above Nyquist named the library's field with a long float.
#[test]
fn keypoint_cutoff_errors_name_the_flag() {
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("video.csv");
    std::fs::write(&csv, filmed().to_csv()).unwrap();
    for (value, says) in [
        ("0", "--keypoint-cutoff-hz 0 is out of range"),
        (
            "100",
            "keypoint_cutoff_hz 100 is out of range; allowed (0, 15.00) Hz",
        ),
    ] {
        let out = tmp.path().join(format!("out_{value}"));
        let o = sitstand(&[
            "analyze",
            "--motion",
            p(&csv),
            "--keypoint-cutoff-hz",
            value,
            "--out",
            p(&out),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains(says), "{}", stderr(&o));
        assert!(!out.exists());
    }
}

/// Regression: in a folder, a keypoint CSV named as the browser's download names it
/// (`NAME_keypoints.csv`) was skipped as if it were an OpenPose frame.
#[test]
fn a_downloaded_keypoints_csv_in_a_folder_is_a_recording() {
    let tmp = tempfile::tempdir().unwrap();
    let inputs = tmp.path().join("inputs");
    std::fs::create_dir_all(&inputs).unwrap();
    std::fs::write(inputs.join("clip_keypoints.csv"), filmed().to_csv()).unwrap();
    let out = tmp.path().join("out");
    let o = sitstand(&[
        "analyze",
        p(&inputs),
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(out.join("clip_keypoints").join("recording.json").is_file());
}
