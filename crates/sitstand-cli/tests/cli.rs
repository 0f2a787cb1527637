//! The command line as users meet it: outputs, exit codes, determinism, Eq. 7 from the files.

mod common;
use common::*;

use std::path::Path;
use std::process::{Command, Output};

/// Runs `sitstand movement` into a fresh temporary folder (kept alive by the returned guard) and
/// checks that it succeeded.
fn movement(hip_x_cm: f64, trunk_deg: f64) -> (tempfile::TempDir, std::path::PathBuf, Output) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    let o = sitstand(&[
        "movement",
        "--hip-x-cm",
        &hip_x_cm.to_string(),
        "--trunk-deg",
        &trunk_deg.to_string(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    (dir, out, o)
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn reproduce_writes_the_contract_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = sitstand(&["reproduce", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "postures_generated",
        "movements_adopted",
        "movements_normal",
        "mean_seat_off_angles_deg",
        "normal_peak_hip_extension_moment_nm_per_kg",
        "table2_static",
        "objectives",
        "provenance",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    for obj in ["activation_squared", "stress_squared"] {
        let o = &summary["objectives"][obj];
        for key in [
            "movements_feasible",
            "normal_peak_hjcf_n_per_kg",
            "fit_peak_hjcf_vs_seat_off_hip",
            "min_peak_hjcf",
            "max_peak_hjcf",
            "mean_peak_muscle_force_n_per_kg",
        ] {
            assert!(o.get(key).is_some(), "{obj} lacks {key}");
        }
        assert!(o["fit_peak_hjcf_vs_seat_off_hip"]["slope_n_per_kg_per_deg"].is_number());
        assert!(o["mean_peak_muscle_force_n_per_kg"]["normal"]["extensor_sum"].is_number());
    }
    let (header, rows) = read_csv(&out.join("movements.csv"));
    assert_eq!(rows.len(), 2911);
    for col in [
        "hip_x_cm",
        "trunk_deg",
        "seat_off_hip_deg",
        "adopted",
        "normal",
        "reject_reason",
        "feasible_activation_squared",
        "peak_hjcf_activation_squared_n_per_kg",
        "feasible_stress_squared",
        "peak_hjcf_stress_squared_n_per_kg",
        "peak_hip_extension_moment_nm_per_kg",
    ] {
        assert!(header.iter().any(|h| h == col), "movements.csv lacks {col}");
    }
    let adopted = header.iter().position(|h| h == "adopted").unwrap();
    let reason = header.iter().position(|h| h == "reject_reason").unwrap();
    let n_adopted = rows.iter().filter(|r| r[adopted] == "true").count();
    assert_eq!(
        n_adopted as u64,
        summary["movements_adopted"].as_u64().unwrap()
    );
    // Every rejected posture says why; no adopted one has a reason.
    assert!(rows
        .iter()
        .all(|r| (r[adopted] == "true") == r[reason].is_empty()));
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (out, threads) in [(&a, "1"), (&b, "2")] {
        let o = sitstand(&[
            "reproduce",
            "--out",
            out.to_str().unwrap(),
            "--threads",
            threads,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    for f in ["summary.json", "movements.csv", "comparison.json"] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} differs between 1 and 2 threads"
        );
    }
}

#[test]
fn bad_configuration_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "unknown.toml",
            "[movement]\nduration = 1\n",
            "movement.duration",
        ),
        ("range.toml", "[body]\nheight_m = 9\n", "body.height_m"),
        (
            "order.toml",
            "[postures]\nhip_flexion_min_deg = 150\n",
            "postures.hip_flexion_min_deg",
        ),
        ("nan.toml", "[body]\nmass_kg = nan\n", "body.mass_kg"),
        ("syntax.toml", "[body\n", "line 1"),
        (
            "table.toml",
            "[muscles]\ntable = \"no-such-table.json\"\n",
            "no-such-table.json",
        ),
    ];
    for (name, text, needle) in cases {
        let cfg = dir.path().join(name);
        std::fs::write(&cfg, text).unwrap();
        let out = dir.path().join(format!("out-{name}"));
        let o = sitstand(&[
            "reproduce",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{name}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{name}: {}", stderr(&o));
        assert!(!out.exists(), "{name}: output was written");
    }
    let o = sitstand(&[
        "reproduce",
        "--config",
        "/nonexistent.toml",
        "--out",
        dir.path().join("x").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = sitstand(&[
        "movement",
        "--hip-x-cm",
        "nan",
        "--trunk-deg",
        "10",
        "--out",
        dir.path().join("y").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!dir.path().join("y").exists());
}

#[test]
fn config_prints_the_embedded_default() {
    let o = sitstand(&["config"]);
    assert!(o.status.success());
    assert_eq!(
        String::from_utf8(o.stdout).unwrap(),
        sitstand::config::DEFAULT_TOML
    );
}

/// Eq. 7 reassembled from `frames.csv`: HJCF = v_HJF − Σ F_n e_n over the hip muscles.
#[test]
fn movement_frames_reassemble_eq7() {
    let (_dir, out, _) = movement(20.0, 30.0);
    let (h, rows) = read_csv(&out.join("frames.csv"));
    assert_eq!(rows.len(), 156);
    let col = |name: &str| {
        h.iter()
            .position(|x| x == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let f = |r: &Vec<String>, name: &str| r[col(name)].parse::<f64>().unwrap();
    for r in &rows {
        let mut x = f(r, "hip_intersegmental_force_x_n");
        let mut y = f(r, "hip_intersegmental_force_y_n");
        for m in [
            "iliopsoas",
            "gluteus_maximus",
            "rectus_femoris",
            "hamstrings",
        ] {
            let force = f(r, &format!("force_{m}_n"));
            x -= force * f(r, &format!("line_of_action_{m}_x"));
            y -= force * f(r, &format!("line_of_action_{m}_y"));
        }
        assert!((x - f(r, "hip_contact_force_x_n")).abs() < 1e-6 * (1.0 + x.abs()));
        assert!((y - f(r, "hip_contact_force_y_n")).abs() < 1e-6 * (1.0 + y.abs()));
        assert!((x.hypot(y) - f(r, "hip_contact_force_n")).abs() < 1e-6 * (1.0 + x.hypot(y)));
        // Moments from the muscle forces and the signed moment arms of muscles.json.
        for m in ["vastus", "soleus"] {
            assert!(f(r, &format!("force_{m}_n")) <= f(r, &format!("fmax_{m}_n")) + 1e-9);
        }
    }
    for file in ["body.json", "muscles.json", "movement.json"] {
        assert!(out.join(file).exists(), "{file}");
    }
}

#[test]
fn sensitivity_output_is_identical_for_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (out, threads) in [(&a, "1"), (&b, "2")] {
        let o = sitstand(&[
            "sensitivity",
            "--trials",
            "4",
            "--seed",
            "7",
            "--threads",
            threads,
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    for f in [
        "sensitivity.json",
        "trials.csv",
        "movements_uncertainty.csv",
    ] {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f}"
        );
    }
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(a.join("sensitivity.json")).unwrap()).unwrap();
    assert_eq!(s["trials"], 4);
    assert_eq!(s["seed"], 7);
    for obj in ["activation_squared", "stress_squared"] {
        for key in [
            "solutions",
            "optimal_solutions",
            "slope_n_per_kg_per_deg",
            "r_squared",
            "finding1_fraction",
            "finding2_fraction",
            "normal_mean_peak_hjcf_n_per_kg",
        ] {
            assert!(s["objectives"][obj].get(key).is_some(), "{obj}.{key}");
        }
    }
    let o = sitstand(&[
        "sensitivity",
        "--trials",
        "0",
        "--out",
        dir.path().join("c").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!dir.path().join("c").exists());
}

/// A movement the muscles cannot perform says, frame by frame, which joint falls short and by how much.
#[test]
fn an_unsolvable_movement_names_the_joint_and_the_shortfall() {
    let (_dir, out, o) = movement(18.0, 67.0);
    assert!(String::from_utf8_lossy(&o.stdout).contains("not solvable"));
    let (h, rows) = read_csv(&out.join("frames.csv"));
    let col = |name: &str| h.iter().position(|x| x == name).unwrap();
    let infeasible: Vec<_> = rows
        .iter()
        .filter(|r| r[col("feasible")] == "false")
        .collect();
    assert!(!infeasible.is_empty());
    for r in &infeasible {
        assert_eq!(r[col("unmet_joint")], "hip");
        assert!(r[col("unmet_moment_nm")].parse::<f64>().unwrap() > 0.0);
    }
    assert!(rows
        .iter()
        .filter(|r| r[col("feasible")] == "true")
        .all(|r| r[col("unmet_joint")].is_empty()));
}

/// Ctrl-C during a long sensitivity run: exit code 130 and nothing written.
#[test]
fn an_interrupted_sensitivity_run_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let child = Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .args([
            "sensitivity",
            "--trials",
            "100000",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(stderr(&o).contains("interrupted"));
    assert!(!out.exists(), "an interrupted run wrote output");
}

/// Filters that reject every posture give an empty study, not a crash.
#[test]
fn a_study_that_adopts_nothing_still_reports() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("none.toml");
    std::fs::write(
        &cfg,
        "[postures]\nhip_flexion_min_deg = 175\nhip_flexion_max_deg = 180\n",
    )
    .unwrap();
    let out = dir.path().join("r");
    let o = sitstand(&[
        "reproduce",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["movements_adopted"], 0);
    assert!(s["mean_seat_off_angles_deg"]["hip"].is_null());
    assert!(out.join("report.html").exists());
}

/// A sensitivity run in the output folder adds its band to the report of the same study only.
#[test]
fn sensitivity_bands_are_used_only_for_their_own_study() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = sitstand(&[
        "sensitivity",
        "--trials",
        "2",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = sitstand(&["reproduce", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("another study"), "{}", stderr(&o));
    // The folder now holds the study and its sensitivity run, listed by its manifest.
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(
        manifest.contains("\"path\": \"sensitivity.json\""),
        "{manifest}"
    );
    // Another study is refused, before it runs, unless --overwrite replaces the whole folder.
    let cfg = dir.path().join("heavier.toml");
    std::fs::write(&cfg, "[body]\nmass_kg = 90\n").unwrap();
    let heavier = |extra: &[&str]| {
        let mut args = vec![
            "reproduce",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        sitstand(&args)
    };
    let o = heavier(&[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--overwrite"), "{}", stderr(&o));
    assert!(out.join("sensitivity.json").exists());
    let o = heavier(&["--overwrite"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("another study"), "{}", stderr(&o));
    assert!(
        !out.join("sensitivity.json").exists(),
        "the stale run is gone"
    );
    assert!(!out.join("movements_uncertainty.csv").exists());
}

/// Issue 13, point 6: Fig. 5a draws a sensitivity whisker only for a movement with a nominal
/// point; the intervals of movements solvable only under some draws are counted, not drawn.
#[test]
fn fig5a_draws_whiskers_only_where_there_is_a_nominal_point() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = sitstand(&[
        "sensitivity",
        "--trials",
        "10",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = sitstand(&["reproduce", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Movements with an interval, with and without a nominal (J1) point.
    let feasible: std::collections::HashSet<(String, String)> =
        csv::Reader::from_path(out.join("movements.csv"))
            .unwrap()
            .deserialize::<std::collections::HashMap<String, String>>()
            .map(|r| r.unwrap())
            .filter(|r| r["feasible_activation_squared"] == "true")
            .map(|r| (r["hip_x_cm"].clone(), r["trunk_deg"].clone()))
            .collect();
    let (mut with, mut without) = (0, 0);
    for r in csv::Reader::from_path(out.join("movements_uncertainty.csv"))
        .unwrap()
        .deserialize::<std::collections::HashMap<String, String>>()
    {
        let r = r.unwrap();
        if r["objective"] != "activation_squared" || r["peak_hjcf_p025_n_per_kg"].is_empty() {
            continue;
        }
        if feasible.contains(&(r["hip_x_cm"].clone(), r["trunk_deg"].clone())) {
            with += 1;
        } else {
            without += 1;
        }
    }
    assert!(without > 0, "the case the issue names exists");
    let svg = std::fs::read_to_string(out.join("figures/fig5a_hjcf_vs_seat_off_hip.svg")).unwrap();
    let band = svg.split("class=\"band\"").nth(1).expect("a band group");
    let count: usize = band
        .split("data-count=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(count, with, "whiskers = movements with a nominal point");
    assert!(svg.contains(&format!("{without} without a point, not drawn")));
}

/// Issue 13, point 9 (regression): an out-of-grid movement whose unmet moment is negative (the
/// ankle must pull in dorsiflexion) printed "the ankle plantarflexion moment falls short by
/// -54.0 N·m"; the printout names the moment's direction by its sign and its size unsigned,
/// while frames.csv keeps the signed value (docs/outputs.md).
#[test]
fn regression_negative_shortfall_is_named_by_its_direction() {
    let (_dir, out, o) = movement(30.0, 0.0);
    let s = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(s.contains("not solvable"), "{s}");
    assert!(!s.contains("by -"), "{s}");
    let (h, rows) = read_csv(&out.join("frames.csv"));
    let col = |name: &str| h.iter().position(|x| x == name).unwrap();
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("movement.json")).unwrap()).unwrap();
    let w = &m["worst_shortfall"];
    let (joint, nm) = (
        w["joint"].as_str().unwrap(),
        w["shortfall_nm"].as_f64().unwrap(),
    );
    assert!(nm < 0.0, "the case the issue names: {w}");
    let direction = match joint {
        "hip" => "hip flexion",
        "knee" => "knee flexion",
        _ => "ankle dorsiflexion",
    };
    assert!(
        s.contains(&format!(
            "the {direction} moment falls short by {:.1} N·m",
            nm.abs()
        )),
        "{s}"
    );
    assert!(rows
        .iter()
        .any(|r| r[col("unmet_joint")] == joint && r[col("unmet_moment_nm")].starts_with('-')));
}
