//! `sitstand analyze FILES_OR_FOLDERS… --out DIR` and `advise --from-motion` on the recording
//! fixtures OpenSim wrote (tests/fixtures/recordings, from tests/opensim/make_recordings.py).

mod common;
use common::*;

use std::path::{Path, PathBuf};

/// Every file under `dir`, relative, sorted, with its bytes.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<(String, Vec<u8>)>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let path = e.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path.strip_prefix(base).unwrap().display().to_string();
                out.push((rel, std::fs::read(&path).unwrap()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// A folder of a few recordings: OpenCap's (two rises), gait10dof18musc's, and sitstand's own
/// legs-only rise with its force file beside it.
fn folder(tmp: &Path) -> PathBuf {
    let d = tmp.join("in");
    std::fs::create_dir_all(d.join("lab")).unwrap();
    for (f, to) in [
        ("opencap.mot", "opencap.mot"),
        ("gait10dof18musc.mot", "lab/gait10dof18musc.mot"),
        ("legs_rise.mot", "lab/legs.mot"),
        ("legs_rise_grf.mot", "lab/legs_grf.mot"),
    ] {
        std::fs::copy(fixture(f), d.join(to)).unwrap();
    }
    d
}

#[test]
fn many_recordings_give_one_folder_each_a_table_and_a_page_whatever_the_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let input = folder(tmp.path());
    let out1 = tmp.path().join("out1");
    let out2 = tmp.path().join("out2");
    let run = |out: &Path, threads: &str| {
        ok(&[
            "analyze",
            p(&input),
            "--height-m",
            "1.74",
            "--mass-kg",
            "73.8",
            "--trials",
            "3",
            "--threads",
            threads,
            "--out",
            p(out),
        ])
    };
    let o = run(&out1, "1");
    run(&out2, "2");
    assert_eq!(
        tree(&out1),
        tree(&out2),
        "results do not depend on the thread count"
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("opencap: opencap (recognised from the column names)"),
        "{stdout}"
    );
    for f in [
        "recordings.csv",
        "recordings.html",
        "figures/recordings_postures.svg",
        "figures/recordings_fig5a.png",
        "figures/recordings_peaks.svg",
        "opencap/recording.json",
        "opencap/kinematics.csv",
        "opencap/rise_1/frames_right.csv",
        "opencap/rise_2/frames_left.csv",
        "opencap/rise_2/movement.json",
        "gait10dof18musc/rise_2/figures/fig6_movement.png",
        "legs/rise_1/residual_right.csv",
        "legs/rise_1/residual_left.csv",
    ] {
        assert!(out1.join(f).exists(), "{f}");
    }
    assert!(
        !out1.join("legs_grf").exists(),
        "the force file is not a recording"
    );
    let mut r = csv::Reader::from_path(out1.join("recordings.csv")).unwrap();
    let h = r.headers().unwrap().clone();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    // opencap 2 rises × 2 legs, gait10dof18musc 2 × 2, legs 1 × 2.
    assert_eq!(rows.len(), 10);
    let c = |name: &str| h.iter().position(|x| x == name).unwrap();
    let row = rows
        .iter()
        .find(|x| {
            &x[c("recording")] == "opencap" && &x[c("repetition")] == "2" && &x[c("leg")] == "left"
        })
        .unwrap();
    let f = |name: &str| row[c(name)].parse::<f64>().unwrap();
    assert!((f("seat_off_s") - 5.6).abs() <= 0.01);
    assert!((f("seat_off_hip_x_cm") - 17.0).abs() < 0.01);
    assert!((f("seat_off_trunk_deg") - 30.0).abs() < 0.05);
    assert!(f("peak_hjcf_p05_n") <= f("peak_hjcf_p95_n"));
    assert_eq!(&row[c("interval_trials")], "3");
    assert_eq!(&row[c("nearest_synthetic_hip_x_cm")], "17");
    assert!(f("frames_before_seat_off_excluded") > 0.0);
    let legs = rows.iter().find(|x| &x[c("recording")] == "legs").unwrap();
    assert!(
        legs[c("residual_max_force_body_weights")]
            .parse::<f64>()
            .unwrap()
            < 0.05
    );
    let html = std::fs::read_to_string(out1.join("recordings.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("data-figure=\"recordings_postures\""));
    assert_eq!(
        html.matches("class=\"rise\" data-recording").count(),
        10 * 2 + 10
    );
    let rec = json(&out1.join("opencap/recording.json"));
    assert_eq!(rec["coordinate_set"], "opencap");
    assert_eq!(rec["body"]["source"]["kind"], "given");
    assert_eq!(rec["rises"].as_array().unwrap().len(), 2);
    let legs_rec = json(&out1.join("legs/recording.json"));
    assert_eq!(legs_rec["force_plates"].as_array().unwrap().len(), 2);
}

#[test]
fn a_consistent_force_file_leaves_a_residual_below_a_millionth_of_body_weight() {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("raw.toml");
    std::fs::write(&config, "[analyze]\nlowpass_cutoff_hz = 0\n").unwrap();
    let out = tmp.path().join("out");
    ok(&[
        "analyze",
        "--motion",
        p(&fixture("legs_rise.mot")),
        "--grf",
        p(&fixture("legs_rise_grf.mot")),
        "--config",
        p(&config),
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    let m = json(&out.join("rise_1/movement.json"));
    for leg in m["legs"].as_array().unwrap() {
        let s = &leg["residual"]["summary"];
        assert!(s["max_force_body_weights"].as_f64().unwrap() < 1e-6, "{s}");
        assert!(
            s["max_moment_body_weight_heights"].as_f64().unwrap() < 1e-6,
            "{s}"
        );
    }
    assert!(!out.join("rise_1/figures").exists());
    let mut r = csv::Reader::from_path(out.join("rise_1/residual_right.csv")).unwrap();
    assert_eq!(r.records().count(), 156);
}

#[test]
fn a_scaled_model_gives_the_body() {
    let tmp = tempfile::tempdir().unwrap();
    // sitstand's own export for a 1.60 m, 56 kg person is an OpenSim model of that body.
    let config = tmp.path().join("person.toml");
    std::fs::write(&config, "[body]\nheight_m = 1.6\nmass_kg = 56.0\n").unwrap();
    let export = tmp.path().join("export");
    ok(&[
        "export-opensim",
        "--hip-x-cm",
        "15",
        "--trunk-deg",
        "20",
        "--config",
        p(&config),
        "--out",
        p(&export),
    ]);
    let out = tmp.path().join("out");
    ok(&[
        "analyze",
        "--motion",
        p(&export.join("motion.mot")),
        "--model",
        p(&export.join("model.osim")),
        "--trials",
        "0",
        "--out",
        p(&out),
    ]);
    let rec = json(&out.join("recording.json"));
    let b = &rec["body"];
    assert!((b["mass_kg"].as_f64().unwrap() - 56.0).abs() < 1e-9, "{b}");
    assert!((b["height_m"].as_f64().unwrap() - 1.6).abs() < 1e-9, "{b}");
    assert!(
        (b["thigh_length_m"].as_f64().unwrap() - 0.245 * 1.6).abs() < 1e-9,
        "{b}"
    );
    assert_eq!(b["source"]["kind"], "model");
    assert_eq!(b["source"]["height_estimated"], true);
    // … and in each rise's movement.json.
    let m = json(&out.join("rise_1/movement.json"));
    assert_eq!(
        m["body"],
        rec["body"]
            .as_object()
            .map(|o| {
                let mut o = o.clone();
                o.remove("hat_length_m");
                serde_json::Value::Object(o)
            })
            .unwrap()
    );
    // The same body given as height and mass: the same analysis.
    let given = tmp.path().join("given");
    ok(&[
        "analyze",
        "--motion",
        p(&export.join("motion.mot")),
        "--height-m",
        "1.6",
        "--mass-kg",
        "56",
        "--trials",
        "0",
        "--out",
        p(&given),
    ]);
    let peak = |d: &Path| {
        json(&d.join("rise_1/movement.json"))["legs"][0]["peak_hjcf_n_per_kg"]
            .as_f64()
            .unwrap()
    };
    assert!((peak(&out) / peak(&given) - 1.0).abs() < 1e-9);
}

#[test]
fn regression_a_batch_with_a_bad_recording_writes_the_others_and_lists_it() {
    // A bad recording among good ones used to fail the whole batch: "1 of 2 recordings failed;
    // nothing was written". Now every recording that succeeds is written; the bad one has a row
    // of status `failed` with its reason in recordings.csv, is listed in recordings.html and in
    // the printout, and the exit status is 3.
    let tmp = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(fixture("opencap.mot")).unwrap();
    let cases = [
        (
            "no lumbar",
            good.replacen("lumbar_extension", "lumbar_ext", 1),
            "no column 'lumbar_extension'",
        ),
        (
            "no rise",
            {
                // The first 60 rows: seated.
                let (head, body) = good.split_once("endheader\n").unwrap();
                let mut lines = body.lines();
                let labels = lines.next().unwrap();
                let rows: Vec<&str> = lines.take(60).collect();
                format!(
                    "{}endheader\n{labels}\n{}\n",
                    head.replace("nRows=991", "nRows=60"),
                    rows.join("\n")
                )
            },
            "no rise found",
        ),
        (
            "foot far from flat",
            {
                let mut t = sitstand::interop::sto::StoTable::parse(&good).unwrap();
                // Both feet: one foot far from flat leaves its leg out, both refuse the rise.
                for side in ["ankle_angle_r", "ankle_angle_l"] {
                    let i = t.labels.iter().position(|l| l == side).unwrap();
                    t.columns[i]
                        .iter_mut()
                        .for_each(|v| *v += 25f64.to_radians());
                }
                t.to_sto_string().unwrap()
            },
            "right foot far from flat",
        ),
    ];
    for (what, text, expected) in cases {
        let dir = tmp.path().join(what.replace(' ', "_"));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("bad.mot");
        std::fs::write(&bad, text).unwrap();
        std::fs::copy(fixture("gait2392.mot"), dir.join("fine.mot")).unwrap();
        let out = tmp.path().join(format!("out_{}", what.replace(' ', "_")));
        let o = sitstand(&[
            "analyze",
            p(&dir),
            "--trials",
            "0",
            "--no-figures",
            "--out",
            p(&out),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(3), "{what}: {err}");
        assert!(
            err.contains(&format!("bad: motion file '{}'", bad.display())),
            "{what}: {err}"
        );
        assert!(err.contains(expected), "{what}: {err}");
        assert!(
            err.contains("1 of 2 recordings failed (status 'failed' in recordings.csv, listed in recordings.html); the other 1 were written"),
            "{err}"
        );
        let printed = String::from_utf8_lossy(&o.stdout);
        assert!(printed.contains("bad: failed: motion file"), "{printed}");
        assert!(out.join("fine/recording.json").is_file(), "{what}");
        assert!(!out.join("bad").exists(), "{what}");
        let mut csv = csv::Reader::from_path(out.join("recordings.csv")).unwrap();
        let header: Vec<String> = csv.headers().unwrap().iter().map(String::from).collect();
        assert_eq!(
            header[..4],
            ["recording", "motion_file", "status", "reason"]
        );
        let rows: Vec<Vec<String>> = csv
            .records()
            .map(|r| r.unwrap().iter().map(String::from).collect())
            .collect();
        let failed: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == "bad").collect();
        assert_eq!(failed.len(), 1, "{what}: {rows:?}");
        assert_eq!(failed[0][1], bad.display().to_string());
        assert_eq!(failed[0][2], "failed");
        assert!(failed[0][3].contains(expected), "{what}: {:?}", failed[0]);
        assert!(failed[0][4..].iter().all(String::is_empty), "{failed:?}");
        assert!(rows
            .iter()
            .filter(|r| r[0] == "fine")
            .all(|r| r[2] == "ok" && r[3].is_empty() && !r[4].is_empty()));
        let html = std::fs::read_to_string(out.join("recordings.html")).unwrap();
        assert!(html.contains("Failed recordings"), "{what}");
        assert!(html.contains(expected), "{what}");
        let staged = std::fs::read_dir(tmp.path())
            .unwrap()
            .any(|e| e.unwrap().file_name().to_string_lossy().contains("staging"));
        assert!(!staged, "{what}: the staging folder is gone");
        // The bad recording alone: none analysed, exit 2, nothing written.
        let alone = tmp.path().join(format!("alone_{}", what.replace(' ', "_")));
        let o = sitstand(&["analyze", p(&bad), "--trials", "0", "--out", p(&alone)]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(
            err.contains("1 of 1 recordings failed; nothing was written"),
            "{err}"
        );
        assert!(!alone.exists(), "{what}: nothing is written");
    }
    let o = sitstand(&[
        "analyze",
        "--motion",
        p(&fixture("opencap.mot")),
        "--grf",
        p(&fixture("gait2392.mot")),
        "--out",
        p(&tmp.path().join("grf")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(&format!(
            "force file '{}'",
            fixture("gait2392.mot").display()
        )),
        "{err}"
    );
    assert!(err.contains("no force plate columns"), "{err}");
    let o = sitstand(&[
        "analyze",
        p(&tmp.path().join("nothing_here")),
        "--out",
        p(&tmp.path().join("x")),
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn advice_from_a_recording() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("advice");
    let o = ok(&[
        "advise",
        "--from-motion",
        p(&fixture("opencap.mot")),
        "--height-m",
        "1.74",
        "--mass-kg",
        "73.8",
        "--out",
        p(&out),
    ]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("Rise 2 (left leg)"), "{text}");
    assert!(text.contains("advised instead:"), "{text}");
    let m = json(&out.join("from_motion.json"));
    assert!(
        (m["seat_height_m"].as_f64().unwrap() - 0.4).abs() < 1e-3,
        "{m}"
    );
    assert_eq!(m["rises"].as_array().unwrap().len(), 4);
    let advised = &m["advice"]["movement"];
    let first = &m["rises"][0];
    let df = first["ankles_forward_cm"].as_f64().unwrap();
    assert!(
        (advised["ankle_in_front_of_hip_cm"].as_f64().unwrap()
            - first["measured"]["hip_x_cm"].as_f64().unwrap()
            - df)
            .abs()
            < 1e-9
    );
    assert!(
        first["peak_hjcf_change_n"].as_f64().unwrap() < 0.0,
        "the advice lowers the peak"
    );
    assert!(out.join("advice.json").exists());
}

/// `advise --from-motion` reads the recording as `analyze` does: `--from-s`/`--to-s` keep one
/// rise, `--grf` puts seat-off where the force says; each rise beside the advice is the one
/// `analyze` finds with the same flags. Runs without them keep their manifest's request.
#[test]
fn advice_from_a_recording_takes_a_window_and_a_force_file() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = |n: &str| tmp.path().join(n);
    let opencap = fixture("opencap.mot");
    let (window, window_analysis) = (dir("window"), dir("window_analysis"));
    let person = ["--height-m", "1.7", "--mass-kg", "70", "--trials", "0"];
    // The recording's second rise (seat-off 5.60 s, end 7.15 s), given as `analyze` takes it.
    let span = ["--from-s", "5.6", "--to-s", "7.15"];
    let mut args = vec!["advise", "--from-motion", p(&opencap)];
    args.extend(person.iter().chain(&span));
    args.extend(["--out", p(&window)]);
    ok(&args);
    let m = json(&window.join("from_motion.json"));
    let rises: Vec<_> = m["rises"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["rise"].as_u64())
        .collect();
    assert_eq!(rises, vec![Some(1), Some(1)], "one rise, both legs: {m}");
    let mut args = vec!["analyze", "--motion", p(&opencap), "--no-figures"];
    args.extend(person.iter().chain(&span));
    args.extend(["--out", p(&window_analysis)]);
    ok(&args);
    let rise = json(&window_analysis.join("rise_1/movement.json"));
    let seat_off = rise["phase"]["seat_off_s"].as_f64().unwrap();
    assert!(
        (seat_off - 5.6).abs() < 0.05,
        "the recording's second rise: {seat_off}"
    );
    for (r, leg) in m["rises"]
        .as_array()
        .unwrap()
        .iter()
        .zip(rise["legs"].as_array().unwrap())
    {
        assert_eq!(r["measured"], leg["seat_off_posture"], "{}", r["leg"]);
    }
    let manifest = json(&window.join("manifest.json"));
    assert_eq!(manifest["request"]["from_s"], 5.6);
    assert_eq!(manifest["request"]["to_s"], 7.15);

    // With the force file: the seat-off postures of `analyze --grf`.
    let (motion, grf) = (
        fixture("legs_timeline.mot"),
        fixture("legs_timeline_grf.mot"),
    );
    ok(&[
        "advise",
        "--from-motion",
        p(&motion),
        "--grf",
        p(&grf),
        "--trials",
        "0",
        "--out",
        p(&dir("grf")),
    ]);
    ok(&[
        "analyze",
        "--motion",
        p(&motion),
        "--grf",
        p(&grf),
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&dir("grf_analysis")),
    ]);
    let m = json(&dir("grf/from_motion.json"));
    let rise = json(&dir("grf_analysis/rise_1/movement.json"));
    assert_eq!(
        rise["phase"]["rule"], "feet_weight",
        "seat-off from the force: {rise}"
    );
    let rises = m["rises"].as_array().unwrap();
    assert_eq!(rises.len(), 2);
    for (r, leg) in rises.iter().zip(rise["legs"].as_array().unwrap()) {
        assert_eq!(r["leg"], leg["leg"]);
        assert_eq!(r["measured"], leg["seat_off_posture"], "{}", r["leg"]);
    }
    assert_eq!(json(&dir("grf/manifest.json"))["request"]["grf"], p(&grf));
    // Without them, the request names neither (the identity of earlier runs).
    ok(&[
        "advise",
        "--from-motion",
        p(&motion),
        "--trials",
        "0",
        "--out",
        p(&dir("plain")),
    ]);
    let request = &json(&dir("plain/manifest.json"))["request"];
    for k in ["grf", "from_s", "to_s"] {
        assert!(request.get(k).is_none(), "{k}: {request}");
    }
    assert!(request.get("model").is_some_and(|m| m.is_null()));
    // They belong to --from-motion.
    let x = dir("x");
    let o = sitstand(&["advise", "--grf", p(&grf), "--out", p(&x)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--from-motion"));
}

#[test]
fn regression_advise_from_motion_loads_the_configuration_once() {
    // The scenario was loaded (and its warnings printed) once by advise and again for the
    // recording's person.
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("heavy.toml");
    std::fs::write(&config, "[body]\nmass_kg = 180\n").unwrap();
    let o = ok(&[
        "advise",
        "--from-motion",
        p(&fixture("opencap.mot")),
        "--config",
        p(&config),
        "--out",
        p(&tmp.path().join("advice")),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    let warnings: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("sitstand: warning:") && l.contains("body.mass_kg"))
        .collect();
    assert_eq!(warnings.len(), 1, "{stderr}");
}

#[test]
fn regression_the_three_addbiomechanics_trials_together_write_every_one_that_succeeds() {
    // Issue 19: STS1_ik.mot, STSweakLegs1_ik.mot and STSAsym1_ik.mot analysed together gave
    // "STSAsym1_ik.mot: no rise found … at most 0.006 m" and nothing was written for the other
    // two. Every rise is found now, and whatever cannot be analysed is listed, the rest written.
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/recordings/opencap_lab_p4/ik");
    if !dir.is_dir() {
        println!(
            "skipped: {} is absent (the real recordings, ../shared/data)",
            dir.display()
        );
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("b");
    let trials = ["STS1_ik", "STSweakLegs1_ik", "STSAsym1_ik"];
    let files: Vec<String> = trials
        .iter()
        .map(|t| dir.join(format!("{t}.mot")).display().to_string())
        .collect();
    let mut args = vec!["analyze"];
    args.extend(files.iter().map(String::as_str));
    args.extend([
        "--height-m",
        "1.68",
        "--mass-kg",
        "62.6",
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    let o = sitstand(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(matches!(o.status.code(), Some(0) | Some(3)), "{err}");
    assert!(!err.contains("no rise found"), "{err}");
    let mut csv = csv::Reader::from_path(out.join("recordings.csv")).unwrap();
    let rows: Vec<Vec<String>> = csv
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    for t in trials {
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == t).collect();
        if mine.iter().any(|r| r[2] == "failed") {
            assert_eq!(mine.len(), 1, "{t}");
            assert_eq!(o.status.code(), Some(3), "{err}");
            assert!(err.contains(&format!("{t}: motion file")), "{err}");
            assert!(!out.join(t).exists(), "{t}");
        } else {
            // Five rises, both legs — one leg in STSAsym1, whose left foot stands on its toes
            // (that leg is left out, with a warning).
            let legs = if t == "STSAsym1_ik" { 1 } else { 2 };
            assert_eq!(mine.len(), 5 * legs, "{t}: {mine:?}");
            assert!(out.join(t).join("rise_5/movement.json").is_file(), "{t}");
        }
    }
    for t in ["STS1_ik", "STSweakLegs1_ik"] {
        assert!(rows.iter().any(|r| r[0] == t && r[2] == "ok"), "{t}");
    }
}

/// The legs' force file with a chair plate named `prefix` added, 200 N for the first 0.3 s,
/// 0.35 m behind the ankles.
fn with_chair(prefix: &str, to: &Path) {
    let text = std::fs::read_to_string(fixture("legs_rise_grf.mot")).unwrap();
    let mut out = String::new();
    let mut data = false;
    for line in text.lines() {
        if !data {
            out.push_str(line);
            if line.starts_with("time") {
                for s in ["vx", "vy", "vz", "px", "py", "pz"] {
                    out.push_str(&format!("\t{prefix}_{s}"));
                }
                data = true;
            }
        } else {
            let t: f64 = line.split_whitespace().next().unwrap().parse().unwrap();
            let fy = if t < 0.3 { 200.0 } else { 0.0 };
            out.push_str(line);
            out.push_str(&format!("\t0\t{fy}\t0\t-0.35\t0.45\t0"));
        }
        out.push('\n');
    }
    std::fs::write(to, out).unwrap();
}

#[test]
fn regression_a_chair_plate_named_for_a_foot_names_the_plate_and_the_plate_option() {
    let tmp = tempfile::tempdir().unwrap();
    let grf = tmp.path().join("legs_grf.mot");
    with_chair("R_ground_force", &grf);
    let motion = fixture("legs_rise.mot");
    let base = [
        "analyze",
        "--motion",
        p(&motion),
        "--grf",
        p(&grf),
        "--trials",
        "0",
        "--no-figures",
    ];
    let out = tmp.path().join("a");
    let o = sitstand(&[&base[..], &["--out", p(&out)]].concat());
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(&format!("force file '{}'", grf.display())),
        "{err}"
    );
    assert!(
        err.contains("plate 'R_ground_force' is named for the right foot but lies under the seat"),
        "{err}"
    );
    assert!(
        err.contains("--plate R_ground_force=right|left|seat|both|ignore"),
        "{err}"
    );
    assert!(!out.exists());
    // Given its place, it is the seat: printed and stored.
    let o = sitstand(
        &[
            &base[..],
            &["--plate", "R_ground_force=seat", "--out", p(&out)],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("plate ground_force_r → right foot: centre of pressure"),
        "{stdout}"
    );
    assert!(
        stdout.contains("plate R_ground_force → seat: given by --plate R_ground_force=seat"),
        "{stdout}"
    );
    let rec = json(&out.join("recording.json"));
    let plates = rec["force_plates"].as_array().unwrap();
    assert_eq!(plates.len(), 3);
    assert_eq!(plates[2]["side"], "seat");
    assert_eq!(plates[2]["side_rule"], "given");
    assert_eq!(plates[0]["side"], "right");
    assert_eq!(plates[0]["side_rule"], "position");
    // A chair plate named as one is the seat by position; a bad --plate names the flag.
    with_chair("chair_force", &grf);
    let out = tmp.path().join("b");
    let o = sitstand(&[&base[..], &["--out", p(&out)]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("plate chair_force → seat: centre of pressure")
    );
    // The seat's reaction is the chair plate's, measured: its 200 N over the first 0.3 s in
    // body weights, then nothing.
    let rec = json(&out.join("recording.json"));
    assert_eq!(rec["seat_reaction"]["source"], "measured", "{rec}");
    let mut k = csv::Reader::from_path(out.join("kinematics.csv")).unwrap();
    let h = k.headers().unwrap().clone();
    let col = h
        .iter()
        .position(|c| c == "seat_reaction_body_weights")
        .unwrap();
    let seat: Vec<f64> = k
        .records()
        .map(|r| r.unwrap()[col].parse::<f64>().unwrap())
        .collect();
    assert!(seat[0] > 0.1 && seat[0] < 0.5, "{}", seat[0]);
    assert!(
        seat[seat.len() - 1].abs() < 1e-6,
        "{}",
        seat[seat.len() - 1]
    );
    let o = sitstand(
        &[
            &base[..],
            &[
                "--plate",
                "chair_force=hand",
                "--out",
                p(&tmp.path().join("c")),
            ],
        ]
        .concat(),
    );
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--plate 'chair_force=hand'") && err.contains("right|left|seat|both|ignore"),
        "{err}"
    );
}

/// Issue 19, point 5: the person's own OpenSim static optimisation goes beside each peak. A
/// JointReaction file whose right hip pushes 1,500 N and left 1,200 N at one instant of the rise
/// (less elsewhere) gives those peaks in body weights; a file without hip reactions is refused,
/// naming the file and the columns it needs, before anything is written.
#[test]
fn an_opensim_joint_reaction_goes_beside_each_peak() {
    let tmp = tempfile::tempdir().unwrap();
    let mut text = String::from(
        "ReactionLoads\nversion=1\nnRows=301\nnColumns=7\ninDegrees=no\nendheader\ntime\thip_r_on_femur_r_in_femur_r_fx\thip_r_on_femur_r_in_femur_r_fy\thip_r_on_femur_r_in_femur_r_fz\thip_l_on_femur_l_in_femur_l_fx\thip_l_on_femur_l_in_femur_l_fy\thip_l_on_femur_l_in_femur_l_fz\n",
    );
    for i in 0..=300 {
        let t = i as f64 * 0.01;
        let (r, l) = if i == 40 {
            (1500.0, 1200.0)
        } else {
            (900.0, 800.0)
        };
        text.push_str(&format!("{t}\t0\t{r}\t0\t0\t{l}\t0\n"));
    }
    let reaction = tmp.path().join("rise_ReactionLoads.sto");
    std::fs::write(&reaction, text).unwrap();
    let out = tmp.path().join("out");
    ok(&[
        "analyze",
        "--motion",
        p(&fixture("legs_rise.mot")),
        "--opensim-joint-reaction",
        p(&reaction),
        "--height-m",
        "1.74",
        "--mass-kg",
        "73.8",
        "--trials",
        "0",
        "--no-figures",
        "--out",
        p(&out),
    ]);
    let m = json(&out.join("rise_1/movement.json"));
    let weight = 73.8 * 9.8;
    for (leg, force) in m["legs"].as_array().unwrap().iter().zip([1500.0, 1200.0]) {
        let o = leg["plausibility"]["opensim_peak_body_weights"]
            .as_f64()
            .unwrap();
        assert!((o - force / weight).abs() < 1e-9, "{leg}");
    }
    let bad = tmp.path().join("bad.sto");
    std::fs::write(
        &bad,
        "x\nversion=1\nnRows=1\nnColumns=2\nendheader\ntime\tknee_r_on_tibia_r_fx\n0\t1\n",
    )
    .unwrap();
    let out2 = tmp.path().join("out2");
    let o = sitstand(&[
        "analyze",
        "--motion",
        p(&fixture("legs_rise.mot")),
        "--opensim-joint-reaction",
        p(&bad),
        "--out",
        p(&out2),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("bad.sto") && err.contains("hip_r_on_BODY_in_FRAME_fx"),
        "{err}"
    );
    assert!(!out2.exists());
}
