//! `sitstand sweep` and `sitstand advise` as users meet them: files, exit codes, messages.

mod common;
use common::*;

#[test]
fn sweep_writes_csv_json_and_a_figure_per_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = sitstand(&[
        "sweep",
        "--param",
        "chair.seat_height_m=0.40:0.45:0.05",
        "--param",
        "movement.duration_s=1.55:2.05:0.5",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut r = csv::Reader::from_path(out.join("sweep.csv")).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    for col in [
        "chair.seat_height_m",
        "movement.duration_s",
        "seat_off_hip_height_m",
        "objective",
        "movements_feasible",
        "normal_mean_peak_hjcf_n_per_kg",
        "min_peak_hjcf_n_per_kg",
        "slope_n_per_kg_per_deg",
        "normal_mean_peak_hip_extension_moment_nm_per_kg",
        "normal_mean_peak_hjcf_n_per_kg_p05",
    ] {
        assert!(header.iter().any(|h| h == col), "sweep.csv lacks {col}");
    }
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 2 * 2 * 2, "points × objectives");
    let h = header
        .iter()
        .position(|c| c == "seat_off_hip_height_m")
        .unwrap();
    assert_eq!(&rows[0][h], "0.513");
    let j = json(&out.join("sweep.json"));
    assert_eq!(j["points"].as_array().unwrap().len(), 4);
    for stem in ["sweep_chair_seat_height_m", "sweep_movement_duration_s"] {
        for ext in ["svg", "png"] {
            assert!(
                out.join(format!("figures/{stem}.{ext}")).is_file(),
                "{stem}.{ext}"
            );
        }
    }
    assert!(text(&o.stdout).contains("sitstand sweep"));
}

#[test]
fn sweep_input_errors_exit_2_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = sitstand(&[
        "sweep",
        "--param",
        "chair.height=0.4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("chair.height") && e.contains("chair.seat_height_m"),
        "{e}"
    );
    let o = sitstand(&[
        "sweep",
        "--param",
        "chair.seat_height_m=0.4:3:0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("chair.seat_height_m") && e.contains("allowed"),
        "{e}"
    );
    assert!(!out.exists(), "nothing written");
}

#[test]
fn advise_writes_the_advice_and_its_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let o = sitstand(&[
        "advise",
        "--height-m",
        "1.65",
        "--mass-kg",
        "60",
        "--strength",
        "hip_extensors=0.8",
        "--trials",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    for words in ["Feet:", "Lean:", "body weights", "typical normal movement"] {
        assert!(s.contains(words), "summary lacks '{words}':\n{s}");
    }
    let a = json(&out.join("advice.json"));
    assert_eq!(a["effective"]["height_m"], 1.65);
    assert!(a["movement"]["peak_hjcf_n"].is_number());
    assert!(a["movement"]["interval"]["trials"] == 2);
    for f in ["advice_movement", "advice_posture"] {
        assert!(out.join(format!("figures/{f}.svg")).is_file(), "{f}");
    }
}

#[test]
fn an_impossible_advice_request_is_explained() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let o = sitstand(&[
        "advise",
        "--max-hip-flexion-deg",
        "60",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(
        s.contains("No movement qualifies") && s.contains("hip-flexion limit of 60°"),
        "{s}"
    );
    let a = json(&out.join("advice.json"));
    assert!(a["movement"].is_null());
    assert_eq!(
        a["explanation"]["blockers"][0]["constraint"],
        "hip_flexion_limit"
    );
    assert!(
        !out.join("figures").exists(),
        "no movement, no stick figure"
    );
}

#[test]
fn advise_input_errors_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let o = sitstand(&[
        "advise",
        "--strength",
        "glutes=0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("hip_extensors"));
    let o = sitstand(&[
        "advise",
        "--seat-height-m",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("chair.seat_height_m"));
    assert!(!out.exists());
}

/// Issue 13, point 3: an interval by default, the trials it rests on, and a warning when the
/// advised movement is solvable in only some of them (1.60 m, 90 kg, 70 % strength).
#[test]
fn advise_gives_an_interval_by_default_and_warns_when_only_some_trials_solve_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let o = sitstand(&[
        "advise",
        "--height-m",
        "1.60",
        "--mass-kg",
        "90",
        "--strength",
        "all=0.7",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let a = json(&out.join("advice.json"));
    let i = &a["movement"]["interval"];
    assert_eq!(i["trials"], 100, "the default number of trials");
    let solved = i["feasible_trials"].as_u64().unwrap();
    assert!(0 < solved && solved < 100, "{solved} of 100");
    assert!(
        s.contains(&format!(
            "over 100 random model-parameter sets it is solvable in {solved}"
        )) && s.contains(&format!("5th–95th percentile of those {solved}")),
        "{s}"
    );
    let w = a["warnings"][0].as_str().unwrap();
    assert!(
        w.contains(&format!("only {solved} of 100")) && s.contains(w),
        "{w}"
    );
    // --trials 0: no interval, and the output says so.
    let o = sitstand(&[
        "advise",
        "--trials",
        "0",
        "--overwrite",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("no interval"));
    assert!(json(&out.join("advice.json"))["movement"]["interval"].is_null());
}

/// Issue 13, point 4: the binding constraint named, a given limit that does not bind said so,
/// the model's limits printed.
#[test]
fn advise_names_what_binds_and_what_does_not() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let o = sitstand(&[
        "advise",
        "--max-hip-flexion-deg",
        "90",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let a = json(&out.join("advice.json"));
    let binding: Vec<&str> = a["limits"]["binding"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["constraint"].as_str().unwrap())
        .collect();
    assert_eq!(binding[0], "hip_window", "{binding:?}");
    assert!(!binding.contains(&"hip_flexion_limit"));
    // The excluded movement really is lower, and outside the window.
    let ex = &a["limits"]["binding"][0]["excluded"];
    assert!(ex["peak_hjcf_n"].as_f64() < a["movement"]["peak_hjcf_n"].as_f64());
    assert!(ex["seat_off_hip_deg"].as_f64().unwrap() < 85.0);
    assert!(
        s.contains("What limits this advice: the paper's adoption window for seat-off hip flexion"),
        "{s}"
    );
    assert!(
        s.contains("Your hip-flexion limit of 90° does not bind"),
        "{s}"
    );
    assert!(s.contains("2-D") && s.contains("cosine") && s.contains("not clinical advice"));
    // A limit below the advised movement binds instead.
    let o = sitstand(&[
        "advise",
        "--max-hip-flexion-deg",
        "84",
        "--overwrite",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("No movement qualifies"));
}

/// Issue 13, point 9: the hip-flexion limit's message quotes the fine search's least hip
/// flexion, the one the advice without the limit reaches (85.0°), not the coarse grid's 85.5°.
#[test]
fn the_hip_limit_message_agrees_with_the_advised_hip_flexion() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a");
    let free = sitstand(&["advise", "--trials", "0", "--out", out.to_str().unwrap()]);
    assert!(free.status.success());
    let advised = json(&out.join("advice.json"))["movement"]["seat_off_hip_deg"]
        .as_f64()
        .unwrap();
    let o = sitstand(&[
        "advise",
        "--max-hip-flexion-deg",
        "80",
        "--overwrite",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let s = text(&o.stdout);
    let needs = format!("needs at least {advised:.1}° of hip flexion");
    assert!(s.contains(&needs), "'{needs}' missing:\n{s}");
}

/// Issue 13, point 5: a misspelt key gets the nearest keys, not the whole list.
#[test]
fn a_misspelt_sweep_key_suggests_the_nearest_keys() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = sitstand(&[
        "sweep",
        "--param",
        "chair.seat_hight_m=0.4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(e.contains("did you mean chair.seat_height_m"), "{e}");
    assert!(e.lines().count() == 1 && e.len() < 400, "short: {e}");
    assert!(!e.contains("sensitivity.trials"), "not every key: {e}");
    assert!(!out.exists());
}

/// Issue 13, points 5–7: a seat-height sweep says it disagrees with the literature (output and
/// figure), says which filters removed the values without movements, labels its axis in words.
#[test]
fn a_seat_height_sweep_says_it_disagrees_with_the_literature_and_why_values_are_empty() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = sitstand(&[
        "sweep",
        "--param",
        "chair.seat_height_m=0.40:0.55:0.05",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(
        s.contains("Disagrees with the literature") && s.contains("Yoshioka"),
        "{s}"
    );
    assert!(s.contains("0.55: no movement adopted: the seat-off knee flexion window"));
    assert!(s.contains("J1: muscle forces that minimise the sum of squared activations"));
    let j = json(&out.join("sweep.json"));
    assert_eq!(j["literature"][0]["verdict"], "disagrees");
    assert_eq!(j["parameters"][0]["label"], "seat height (m)");
    let last = &j["points"][3];
    assert_eq!(last["movements_adopted"], 0);
    assert!(last["why_none_adopted"]
        .as_str()
        .unwrap()
        .contains("knee flexion window"));
    let svg = std::fs::read_to_string(out.join("figures/sweep_chair_seat_height_m.svg")).unwrap();
    assert!(svg.contains("Disagrees with the literature"));
    assert!(svg.contains("seat height (m)") && !svg.contains(">chair.seat_height_m<"));
    let mut r = csv::Reader::from_path(out.join("sweep.csv")).unwrap();
    let h = r.headers().unwrap().clone();
    let col = h.iter().position(|c| c == "why_none_adopted").unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert!(rows[0][col].is_empty() && rows[6][col].contains("knee flexion window"));
}

/// Issue 13, point 6: an interval without a nominal value is marked and carries the number of
/// trials behind it (printed, in sweep.csv, and as a dashed whisker in the figure).
#[test]
fn intervals_carry_their_trials_and_mark_a_missing_nominal_value() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = sitstand(&[
        "sweep",
        "--param",
        "movement.duration_s=0.5:0.75:0.25",
        "--trials",
        "10",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    let row = s.lines().find(|l| l.starts_with("0.5 ")).unwrap();
    // No solvable movement with the nominal parameters at 0.5 s: marked, with k/10.
    assert!(row.contains("–† [") && row.contains("/10"), "{row}");
    let row = s.lines().find(|l| l.starts_with("0.75 ")).unwrap();
    assert!(row.contains("10/10"), "{row}");
    let mut r = csv::Reader::from_path(out.join("sweep.csv")).unwrap();
    let h = r.headers().unwrap().clone();
    let at = |name: &str| h.iter().position(|c| c == name).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(&rows[0][at("normal_mean_peak_hjcf_n_per_kg")], "");
    let k: u32 = rows[0][at("normal_mean_peak_hjcf_n_per_kg_trials")]
        .parse()
        .unwrap();
    assert!(k < 10);
    assert_eq!(&rows[2][at("normal_mean_peak_hjcf_n_per_kg_trials")], "10");
    let svg = std::fs::read_to_string(out.join("figures/sweep_movement_duration_s.svg")).unwrap();
    if k > 0 {
        assert!(svg.contains("whisker no-nominal"), "a marked whisker");
        assert!(svg.contains(&format!(">{k}/10<")));
    }
}
