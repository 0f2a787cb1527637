//! Issue 11's findings, one regression test each, named after the finding: no hang, no panic, no
//! silent nonsense, no half-written results. Every refused run must exit 2 with a message naming
//! the key, flag or line at fault, and write nothing; a hang fails the test at its time limit.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// A run that takes longer than this hangs.
const HANG: Duration = Duration::from_secs(30);

/// Runs sitstand in `dir`, killing it at [`HANG`].
fn sitstand_in(dir: &Path, args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > HANG {
            child.kill().unwrap();
            panic!("sitstand {} hangs", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    child.wait_with_output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A temporary folder with `files` (name, text) in it.
fn folder(files: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    dir
}

/// `args` run in `dir` exit 2, say every one of `expected`, and write no `out` folder (nor any
/// temporary beside it).
fn refused(dir: &Path, args: &[&str], expected: &[&str]) -> String {
    let before: Vec<PathBuf> = entries(dir);
    let o = sitstand_in(dir, args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "sitstand {}: {e}", args.join(" "));
    for x in expected {
        assert!(
            e.contains(x),
            "sitstand {}: expected '{x}' in: {e}",
            args.join(" ")
        );
    }
    assert!(!e.contains("panicked"), "{e}");
    assert_eq!(
        entries(dir),
        before,
        "sitstand {} wrote something",
        args.join(" ")
    );
    e
}

fn entries(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

fn succeeded(dir: &Path, args: &[&str]) -> Output {
    let o = sitstand_in(dir, args);
    assert!(
        o.status.success(),
        "sitstand {}: {}",
        args.join(" "),
        stderr(&o)
    );
    o
}

// Hang.

#[test]
fn one_hip_position_in_the_grid_does_not_hang_reproduce() {
    let d = folder(&[(
        "c.toml",
        "[postures]\nhip_x_min_cm = 10.0\nhip_x_max_cm = 10.0\n",
    )]);
    succeeded(d.path(), &["reproduce", "--config", "c.toml", "--out", "r"]);
    let svg = std::fs::read_to_string(d.path().join("r/figures/fig3a_seat_off_grid.svg")).unwrap();
    assert!(
        svg.contains(">10.0</text>"),
        "the one hip position is a tick"
    );
}

#[test]
fn one_trunk_lean_in_the_grid_does_not_hang_reproduce() {
    let d = folder(&[(
        "c.toml",
        "[postures]\ntrunk_min_deg = 20.0\ntrunk_max_deg = 20.0\n",
    )]);
    succeeded(d.path(), &["reproduce", "--config", "c.toml", "--out", "r"]);
}

// Overflow.

#[test]
fn a_grid_step_of_1e_minus_30_is_refused_not_wrapped_to_zero_postures() {
    let d = folder(&[("c.toml", "[postures]\nhip_x_step_cm = 1e-30\n")]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "postures.hip_x_step_cm",
            "1e-30",
            "at most 20000000 postures",
        ],
    );
}

#[test]
fn grid_counts_multiplying_past_the_posture_limit_are_refused() {
    let d = folder(&[(
        "c.toml",
        "[postures]\nhip_x_step_cm = 0.001\ntrunk_step_deg = 0.001\n",
    )]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "postures.hip_x_step_cm",
            "40001 hip positions × 70001 trunk leans",
        ],
    );
}

#[test]
fn a_sweep_step_of_1e_minus_300_is_refused_not_a_panic() {
    let d = folder(&[]);
    refused(
        d.path(),
        &[
            "sweep",
            "--param",
            "body.mass_kg=10:300:1e-300",
            "--out",
            "s",
        ],
        &["--param body.mass_kg", "1e-300", "at most 2000 points"],
    );
}

#[test]
fn a_sweep_span_overflowing_a_double_is_refused_not_a_panic() {
    let d = folder(&[]);
    refused(
        d.path(),
        &[
            "sweep",
            "--param=body.mass_kg=-1e308:1e308:1e308",
            "--out",
            "s",
        ],
        &["--param body.mass_kg", "-1e308 to 1e308"],
    );
}

#[test]
fn a_sweep_step_below_the_values_precision_is_refused() {
    let d = folder(&[]);
    refused(
        d.path(),
        &[
            "sweep",
            "--param",
            "body.mass_kg=70:70.00000000001:1e-14",
            "--out",
            "s",
        ],
        &["--param body.mass_kg", "below the precision"],
    );
}

#[test]
fn an_advise_fine_step_of_1e_minus_30_is_refused_not_an_empty_search() {
    let d = folder(&[]);
    refused(
        d.path(),
        &["advise", "--fine-step-cm", "1e-30", "--out", "a"],
        &["--fine-step-cm 1e-30 is out of range", "[0.1, 1]"],
    );
}

#[test]
fn advise_on_a_fine_grid_does_not_blame_a_fine_step_never_given() {
    let d = folder(&[(
        "c.toml",
        "[postures]\nhip_x_min_cm = 10.0\nhip_x_max_cm = 20.0\nhip_x_step_cm = 0.2\ntrunk_min_deg = 0.0\ntrunk_max_deg = 40.0\ntrunk_step_deg = 2.0\n",
    )]);
    let o = succeeded(d.path(), &["advise", "--config", "c.toml", "--out", "a"]);
    assert!(!stderr(&o).contains("--fine-step-cm"), "{}", stderr(&o));
    let advice: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.path().join("a/advice.json")).unwrap()).unwrap();
    // The default fine step follows the finer grid.
    assert_eq!(advice["search"]["fine_hip_x_step_cm"], 0.2);
    assert!(advice["search"]["coarse_postures"].as_u64().unwrap() > 0);
}

// Panic.

#[test]
fn a_seed_of_2_pow_63_is_refused_not_a_panic() {
    let d = folder(&[]);
    refused(
        d.path(),
        &["sensitivity", "--seed", "9223372036854775808", "--out", "s"],
        &[
            "--seed 9223372036854775808 is out of range",
            "[0, 9223372036854775807]",
        ],
    );
    let d = folder(&[("c.toml", "[sensitivity]\nseed = 9223372036854775807\n")]);
    let o = sitstand_in(d.path(), &["config", "--config", "c.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

// Unbounded reads.

#[test]
fn a_configuration_from_dev_zero_is_refused() {
    let d = folder(&[]);
    refused(
        d.path(),
        &["reproduce", "--config", "/dev/zero", "--out", "r"],
        &["configuration file '/dev/zero' is a character device"],
    );
}

#[test]
fn a_motion_from_dev_urandom_is_refused() {
    let d = folder(&[]);
    refused(
        d.path(),
        &["analyze", "--motion", "/dev/urandom", "--out", "a"],
        &["motion file '/dev/urandom' is a character device"],
    );
}

#[test]
fn a_muscle_table_at_dev_urandom_is_refused() {
    let d = folder(&[("c.toml", "[muscles]\ntable = \"/dev/urandom\"\n")]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &["muscle table '/dev/urandom' is a character device"],
    );
}

#[test]
fn a_fifo_as_configuration_or_motion_is_refused_without_blocking() {
    let d = folder(&[]);
    let made = Command::new("mkfifo")
        .arg(d.path().join("pipe"))
        .status()
        .unwrap();
    assert!(made.success());
    refused(
        d.path(),
        &[
            "movement",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--config",
            "pipe",
            "--out",
            "m",
        ],
        &["configuration file 'pipe' is a FIFO"],
    );
    refused(
        d.path(),
        &["analyze", "--motion", "pipe", "--out", "a"],
        &["motion file 'pipe' is a FIFO"],
    );
}

#[test]
fn a_configuration_over_its_size_limit_is_refused() {
    let big = format!("# {}\n", "x".repeat(2 << 20));
    let d = folder(&[("c.toml", &big)]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "configuration file 'c.toml'",
            "allowed: at most 1048576 bytes (1 MiB)",
        ],
    );
}

/// A legs-only motion of `rows` rows, `dt` apart, hip flexion `hip(i)` degrees.
fn motion(rows: usize, dt: f64, degrees: bool, angle: impl Fn(usize) -> f64) -> String {
    let mut s = format!(
        "m\nversion=1\nnRows={rows}\nnColumns=4\ninDegrees={}\nendheader\ntime\thip_flexion_r\tknee_angle_r\tankle_angle_r\n",
        if degrees { "yes" } else { "no" }
    );
    for i in 0..rows {
        let a = angle(i);
        s.push_str(&format!("{:?}\t{a}\t{}\t{}\n", i as f64 * dt, -a, 0.4 * a));
    }
    s
}

/// Hip flexion (deg) at row `i` of a motion that sits still for 100 rows, then rises in 150 rows
/// (the paper's cosine profile from 95°) and stands.
fn rise(i: usize) -> f64 {
    let s = (i.saturating_sub(100).min(150)) as f64 / 150.0;
    95.0 * (1.0 + (std::f64::consts::PI * s).cos()) / 2.0
}

#[test]
fn a_motion_of_a_million_rows_is_refused_at_its_row_limit() {
    let d = folder(&[("big.mot", &motion(1_000_000, 0.01, true, rise))]);
    refused(
        d.path(),
        &["analyze", "--motion", "big.mot", "--out", "a"],
        &[
            "motion file 'big.mot', line 200008",
            "allowed: at most 200000",
        ],
    );
}

// Interrupted runs.

/// Verifies a result folder against its manifest: every file listed, present, with its digest.
fn complete(dir: &Path) -> bool {
    use sha2::{Digest, Sha256};
    let Ok(text) = std::fs::read_to_string(dir.join("manifest.json")) else {
        return false;
    };
    let m: serde_json::Value = serde_json::from_str(&text).unwrap();
    let files = m["files"].as_array().unwrap();
    let mut on_disk = 0;
    fn count(d: &Path) -> usize {
        std::fs::read_dir(d)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                if e.file_type().unwrap().is_dir() {
                    count(&e.path())
                } else {
                    1
                }
            })
            .sum()
    }
    on_disk += count(dir);
    on_disk == files.len() + 1
        && files.iter().all(|f| {
            let bytes = std::fs::read(dir.join(f["path"].as_str().unwrap())).unwrap();
            format!("{:x}", Sha256::digest(&bytes)) == f["sha256"].as_str().unwrap()
        })
}

fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("sitstand-"))
        .collect()
}

/// Signals at times spread over a run (computing, staging, swapping): after each, the folder
/// holds the old complete set or the new one, and no temporary file is left.
fn interrupted_at_any_moment(args: &[&str], out: &str, dir: &Path) {
    let started = Instant::now();
    succeeded(dir, args);
    let took = started.elapsed();
    assert!(complete(&dir.join(out)));
    for k in 0..8u32 {
        let at = took.mul_f64(0.25 + 0.12 * k as f64);
        let signal = if k % 2 == 0 { "-INT" } else { "-TERM" };
        let child = Command::new(env!("CARGO_BIN_EXE_sitstand"))
            .current_dir(dir)
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(at);
        let _ = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status();
        let o = child.wait_with_output().unwrap();
        assert!(
            matches!(o.status.code(), Some(0) | Some(130)),
            "{signal} after {at:?}: {:?} {}",
            o.status,
            stderr(&o)
        );
        assert!(complete(&dir.join(out)), "{signal} after {at:?}");
        assert!(
            temporaries(dir).is_empty(),
            "{signal} after {at:?}: {:?}",
            temporaries(dir)
        );
    }
}

#[test]
fn an_interrupted_reproduce_leaves_the_old_or_the_new_set_and_no_partial_files() {
    let d = folder(&[]);
    interrupted_at_any_moment(&["reproduce", "--out", "r"], "r", d.path());
}

#[test]
fn an_interrupted_analyze_leaves_the_old_or_the_new_set_and_no_partial_files() {
    let d = folder(&[("m.mot", &motion(2000, 0.002, true, |i| rise(i / 5)))]);
    interrupted_at_any_moment(
        &["analyze", "--motion", "m.mot", "--out", "a"],
        "a",
        d.path(),
    );
}

#[test]
fn a_killed_run_leaves_temporaries_the_next_run_removes() {
    let d = folder(&[]);
    let dir = d.path();
    // SIGKILL cannot be handled: at most the dead process's staging folder remains.
    for k in 0..4u64 {
        let child = Command::new(env!("CARGO_BIN_EXE_sitstand"))
            .current_dir(dir)
            .args(["reproduce", "--out", "r"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(300 + 250 * k));
        let _ = Command::new("kill")
            .args(["-KILL", &child.id().to_string()])
            .status();
        let _ = child.wait_with_output();
        let r = dir.join("r");
        assert!(!r.exists() || complete(&r));
    }
    succeeded(dir, &["reproduce", "--out", "r"]);
    assert!(complete(&dir.join("r")));
    assert!(temporaries(dir).is_empty(), "{:?}", temporaries(dir));
}

// Late refusals.

#[test]
fn an_unusable_out_is_refused_before_computing() {
    let d = folder(&[("file", "x")]);
    // 200 trials take seconds; each refusal comes before the first.
    let run = |out: &str| {
        let args = ["sensitivity", "--trials", "200", "--quiet", "--out", out];
        let started = Instant::now();
        let e = refused(d.path(), &args, &["--out"]);
        (e, started.elapsed())
    };
    for (out, expected) in [
        ("file", "is a file, not a folder"),
        ("/dev/full", "is a character device, not a folder"),
        ("file/sub", "is under"),
        ("/sys/sitstand-out", "cannot write into '/sys'"),
        (".", "is the current folder"),
    ] {
        let (e, took) = run(out);
        assert!(e.contains(expected), "{out}: {e}");
        assert!(
            took < Duration::from_secs(5),
            "{out}: refused after {took:?}"
        );
    }
    // A read-only folder (root may write there anyway: then the run is allowed).
    let ro = d.path().join("ro");
    std::fs::create_dir(&ro).unwrap();
    let mut p = std::fs::metadata(&ro).unwrap().permissions();
    p.set_readonly(true);
    std::fs::set_permissions(&ro, p).unwrap();
    let writable = std::fs::create_dir(ro.join("probe")).is_ok();
    if !writable {
        let (e, _) = run("ro/out");
        assert!(e.contains("cannot write into"), "{e}");
    }
}

#[test]
fn regression_a_dangling_symlink_out_is_refused_before_computing() {
    // `--out` a symbolic link to nothing used to pass the check and fail at the commit, exit 1,
    // after the work. Every command that takes --out refuses it first, exit 2, naming --out and
    // the link's target, and leaves the link as it was.
    let d = folder(&[("m.mot", &motion(300, 0.01, true, rise))]);
    let link = d.path().join("link");
    std::os::unix::fs::symlink("nowhere/results", &link).unwrap();
    // Shards to merge (small and quick).
    for (range, s, w) in [("0..1", "s1", "w1"), ("1..2", "s2", "w2")] {
        let sens = ["sensitivity", "--trials", "2", "--quiet"];
        let sweep = [
            "sweep",
            "--param",
            "chair.seat_height_m=0.45",
            "--trials",
            "2",
            "--quiet",
        ];
        for (args, out) in [(&sens[..], s), (&sweep[..], w)] {
            let mut a = args.to_vec();
            a.extend(["--trials-range", range, "--out", out]);
            succeeded(d.path(), &a);
        }
    }
    let commands: [&[&str]; 11] = [
        &["reproduce"],
        &["movement", "--hip-x-cm", "16", "--trunk-deg", "17"],
        &["sensitivity", "--trials", "200", "--quiet"],
        &["export-opensim", "--hip-x-cm", "16", "--trunk-deg", "17"],
        &["analyze", "--motion", "m.mot"],
        &["analyze", "m.mot"],
        &["sweep", "--param", "chair.seat_height_m=0.35:0.55:0.05"],
        &["advise", "--seat-height-m", "0.45"],
        &["advise", "--from-motion", "m.mot"],
        &["merge-sensitivity", "s1", "s2"],
        &["merge-sweep", "w1", "w2"],
    ];
    for command in commands {
        let mut args = command.to_vec();
        args.extend(["--out", "link"]);
        let started = Instant::now();
        let e = refused(
            d.path(),
            &args,
            &["--out 'link' is a symbolic link to 'nowhere/results', which does not exist"],
        );
        let took = started.elapsed();
        assert!(
            took < Duration::from_secs(5),
            "{}: refused after {took:?}: {e}",
            command[0]
        );
        assert_eq!(
            std::fs::read_link(&link).unwrap(),
            Path::new("nowhere/results")
        );
    }
    // Under a dangling link too: the link is named.
    let e = refused(d.path(), &["reproduce", "--out", "link/sub"], &["--out"]);
    assert!(
        e.contains("link' is a symbolic link to 'nowhere/results'"),
        "{e}"
    );
}

// Mixed result folders.

#[test]
fn reproduce_of_another_study_into_a_result_folder_is_refused_unless_overwriting() {
    let d = folder(&[("c.toml", "[body]\nmass_kg = 60\n")]);
    let dir = d.path();
    succeeded(
        dir,
        &["sensitivity", "--trials", "2", "--quiet", "--out", "r"],
    );
    succeeded(dir, &["reproduce", "--out", "r"]);
    let e = refused(
        dir,
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &["holds another run's results", "--overwrite"],
    );
    assert!(e.contains("a `reproduce` run"), "{e}");
    succeeded(
        dir,
        &[
            "reproduce",
            "--config",
            "c.toml",
            "--out",
            "r",
            "--overwrite",
        ],
    );
    // The whole set was replaced: no stale sensitivity files of the default study beside it.
    assert!(!dir.join("r/sensitivity.json").exists());
    assert!(complete(&dir.join("r")));
    let body: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("r/body.json")).unwrap()).unwrap();
    assert_eq!(body["body"]["mass_kg"], 60.0);
}

#[test]
fn movement_into_a_reproduce_folder_is_refused() {
    let d = folder(&[]);
    let dir = d.path();
    succeeded(dir, &["reproduce", "--out", "r"]);
    let before = std::fs::read(dir.join("r/body.json")).unwrap();
    let o = sitstand_in(
        dir,
        &[
            "movement",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--out",
            "r",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read(dir.join("r/body.json")).unwrap(), before);
    assert!(dir.join("r/summary.json").exists());
}

// Silent absurdity.

#[test]
fn a_thigh_and_shank_each_as_long_as_the_body_are_refused() {
    let d = folder(&[(
        "c.toml",
        "[anthropometry.thigh]\nlength_fraction = 1.0\n[anthropometry.shank]\nlength_fraction = 1.0\n",
    )]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "anthropometry.thigh.length_fraction",
            "allowed: [0.02, 0.5]",
        ],
    );
    let d = folder(&[(
        "c.toml",
        "[anthropometry.thigh]\nlength_fraction = 0.45\n[anthropometry.shank]\nlength_fraction = 0.45\n",
    )]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "anthropometry.thigh.length_fraction",
            "of the body height; allowed: at most 1",
        ],
    );
}

#[test]
fn a_zero_length_trunk_is_refused() {
    let d = folder(&[("c.toml", "[anthropometry.hat]\nlength_fraction = 5e-324\n")]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "anthropometry.hat.length_fraction",
            "5e-324",
            "allowed: [0.02, 0.6]",
        ],
    );
}

#[test]
fn a_specific_tension_of_5e_minus_324_is_refused() {
    let d = folder(&[("c.toml", "[muscles]\nspecific_tension_n_per_cm2 = 5e-324\n")]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &["muscles.specific_tension_n_per_cm2", "allowed: [1, 200]"],
    );
}

#[test]
fn a_half_metre_300_kg_body_is_refused() {
    let d = folder(&[("c.toml", "[body]\nheight_m = 0.5\nmass_kg = 300\n")]);
    refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "body.mass_kg",
            "body-mass index of 1200.0",
            "allowed: [7, 150]",
        ],
    );
}

#[test]
fn an_implausible_but_possible_body_is_warned_about() {
    let d = folder(&[("c.toml", "[body]\nmass_kg = 160\n")]);
    let o = succeeded(
        d.path(),
        &[
            "movement",
            "--config",
            "c.toml",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--out",
            "m",
        ],
    );
    assert!(
        stderr(&o).contains("warning: configuration key 'body.mass_kg' = 160 is implausible"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn motion_time_steps_of_1e305_and_1e_minus_300_seconds_are_refused() {
    for (dt, shown) in [(1e305, "1e305"), (1e-300, "1e-300")] {
        let d = folder(&[("m.mot", &motion(300, dt, true, rise))]);
        refused(
            d.path(),
            &["analyze", "--motion", "m.mot", "--out", "a"],
            &[
                "motion file 'm.mot', line 9, column 1 (time)",
                shown,
                "allowed: [0.000001, 1] s",
            ],
        );
    }
}

#[test]
fn hip_flexion_of_350_degrees_throughout_is_refused() {
    use sitstand::api::{self, MotionInput, RecordingOptions, RecordingRequest, Scenario};
    let text = motion(300, 0.01, true, |_| 350.0);
    let subject = api::subject(&Scenario::paper_default(), &Default::default()).unwrap();
    let e = api::analyze_motion(
        &subject,
        &RecordingRequest::of(MotionInput {
            name: "m.mot".into(),
            text: text.clone(),
        }),
        &RecordingOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.kind(), api::ErrorKind::Input);
    let e = e.to_string();
    assert!(e.contains("line 8, column 2 (hip_flexion_r)"), "{e}");
    assert!(
        e.contains("350.0° is beyond any human joint's range"),
        "{e}"
    );
}

#[test]
fn radians_under_in_degrees_yes_are_warned_about() {
    use sitstand::api::{self, MotionInput, RecordingOptions, RecordingRequest, Scenario};
    let text = motion(300, 0.01, true, |i| rise(i).to_radians());
    let subject = api::subject(&Scenario::paper_default(), &Default::default()).unwrap();
    let r = api::analyze_motion(
        &subject,
        &RecordingRequest::of(MotionInput {
            name: "m.mot".into(),
            text,
        }),
        // Radians under inDegrees=yes move the hip too little for a rise to be detected: the
        // rise is given.
        &RecordingOptions {
            trials: Some(0),
            from_s: Some(0.5),
            to_s: Some(2.5),
            ..RecordingOptions::default()
        },
    )
    .unwrap();
    let warnings: Vec<String> = r.warnings();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("although the header says inDegrees=yes")),
        "{warnings:?}"
    );
}

#[test]
fn a_negative_shortfall_outside_the_grid_reads_as_a_magnitude_with_its_direction() {
    let d = folder(&[]);
    let o = succeeded(
        d.path(),
        &[
            "movement",
            "--hip-x-cm",
            "60",
            "--trunk-deg",
            "80",
            "--out",
            "m",
        ],
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("not solvable"), "{out}");
    assert!(out.contains("moment falls short by "), "{out}");
    assert!(!out.contains("short by -"), "{out}");
    assert!(
        out.contains("dorsiflexion moment") || out.contains("flexion moment"),
        "{out}"
    );
}

// Messages.

#[test]
fn nan_and_infinite_values_are_refused_with_their_allowed_range() {
    for v in ["nan", "inf", "-inf"] {
        let d = folder(&[("c.toml", &format!("[body]\nmass_kg = {v}\n"))]);
        refused(
            d.path(),
            &["reproduce", "--config", "c.toml", "--out", "r"],
            &[
                "'body.mass_kg'",
                "is not a finite number; allowed: [10, 300]",
            ],
        );
    }
}

#[test]
fn a_mass_fraction_sum_out_of_range_names_the_fraction_changed() {
    let d = folder(&[("c.toml", "[anthropometry.thigh]\nmass_fraction = 0.2\n")]);
    let e = refused(
        d.path(),
        &["reproduce", "--config", "c.toml", "--out", "r"],
        &[
            "configuration key 'anthropometry.thigh.mass_fraction' = 0.2",
            "allowed: [0.95, 1.05]",
        ],
    );
    assert!(!e.contains("key 'anthropometry':"), "{e}");
}

#[test]
fn a_tiny_pcsa_names_the_pcsa_not_its_sd() {
    for v in ["5e-324", "20"] {
        let d = folder(&[("c.toml", &format!("[muscles.soleus]\npcsa_cm2 = {v}\n"))]);
        refused(
            d.path(),
            &["reproduce", "--config", "c.toml", "--out", "r"],
            &["configuration key 'muscles.soleus.pcsa_cm2'"],
        );
    }
}

#[test]
fn negative_numbers_reach_every_numeric_flag() {
    let d = folder(&[]);
    let dir = d.path();
    for (args, expected) in [
        (vec!["advise", "--mass-kg", "-70"], "--mass-kg"),
        (vec!["advise", "--height-m", "-1.7"], "--height-m"),
        (vec!["advise", "--seat-height-m", "-0.4"], "--seat-height-m"),
        (
            vec!["advise", "--max-hip-flexion-deg", "-90"],
            "--max-hip-flexion-deg",
        ),
        (vec!["advise", "--fine-step-cm", "-0.5"], "--fine-step-cm"),
        (vec!["advise", "--fine-step-deg", "-0.5"], "--fine-step-deg"),
        (vec!["advise", "--trials", "-3"], "--trials"),
        (vec!["sensitivity", "--trials", "-3"], "--trials"),
        (vec!["sensitivity", "--seed", "-1"], "--seed"),
        (
            vec!["sweep", "--param", "body.mass_kg=70", "--trials", "-1"],
            "--trials",
        ),
        (
            vec![
                "export-opensim",
                "--hip-x-cm",
                "14",
                "--trunk-deg",
                "11",
                "--time-step-s",
                "-1",
            ],
            "--time-step-s",
        ),
        (vec!["reproduce", "--threads", "-2"], "--threads"),
    ] {
        let mut a = args.clone();
        a.extend(["--out", "x"]);
        let e = refused(dir, &a, &[expected]);
        assert!(
            !e.contains("unexpected argument"),
            "{}: {e}",
            args.join(" ")
        );
    }
}

// Limits documented.

#[test]
fn config_limits_prints_every_keys_range_as_toml_comments() {
    let d = folder(&[]);
    let o = succeeded(d.path(), &["config", "--limits"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text, sitstand::api::limits::LIMITS_TEXT);
    // Comments only: it can follow a scenario in one file.
    assert!(text.parse::<toml::Table>().unwrap().is_empty());
    for (key, _, _) in sitstand::api::limits::numeric_keys() {
        assert!(text.contains(&format!("# {key} ")), "{key} missing");
    }
    for x in [
        "body.mass_kg",
        "allowed [21.1932, 300]; plausible [45.414, 151.38]",
        "muscles.specific_tension_n_per_cm2",
        "allowed [1, 200]; plausible [15, 100]",
        "body-mass index",
        "postures in the grid: at most 20000000",
        "motion file: at most 200000 rows",
        "recorded hip_flexion: allowed [-60, 170]°",
    ] {
        assert!(text.contains(x), "'{x}' missing:\n{text}");
    }
}

// Every command's files bounded: analyze's folders, force and model files, advise --from-motion.

#[test]
fn unreadable_recordings_in_a_folder_are_listed_and_the_others_written() {
    let d = folder(&[("m.mot", &motion(300, 0.01, true, rise))]);
    std::fs::create_dir(d.path().join("recs")).unwrap();
    std::fs::copy(d.path().join("m.mot"), d.path().join("recs/a.mot")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", d.path().join("recs/b.mot")).unwrap();
    assert!(Command::new("mkfifo")
        .arg(d.path().join("recs/c.mot"))
        .status()
        .unwrap()
        .success());
    let o = sitstand_in(
        d.path(),
        &["analyze", "recs", "--trials", "0", "--out", "a"],
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{e}");
    for x in [
        "b: motion file 'recs/b.mot' is a character device, not a regular file",
        "c: motion file 'recs/c.mot' is a FIFO (named pipe), not a regular file",
        "2 of 3 recordings failed",
    ] {
        assert!(e.contains(x), "'{x}' missing: {e}");
    }
    assert!(!e.contains("--motion"), "no --motion was given: {e}");
    assert!(d.path().join("a/a/recording.json").is_file());
    let csv = std::fs::read_to_string(d.path().join("a/recordings.csv")).unwrap();
    assert_eq!(
        csv.lines().filter(|l| l.contains(",failed,")).count(),
        2,
        "{csv}"
    );
    // Only unreadable ones: none analysed, refused, nothing written.
    std::fs::remove_file(d.path().join("recs/a.mot")).unwrap();
    refused(
        d.path(),
        &["analyze", "recs", "--out", "b"],
        &["2 of 2 recordings failed; nothing was written"],
    );
}

#[test]
fn a_bad_force_or_model_file_is_named_by_its_path_not_by_a_flag_that_does_not_exist() {
    let d = folder(&[("m.mot", &motion(300, 0.01, true, rise))]);
    let e = refused(
        d.path(),
        &[
            "analyze",
            "--motion",
            "m.mot",
            "--grf",
            "/dev/zero",
            "--out",
            "a",
        ],
        &["force file '/dev/zero' is a character device"],
    );
    assert!(!e.contains("--force"), "{e}");
    refused(
        d.path(),
        &[
            "analyze",
            "--motion",
            "m.mot",
            "--model",
            "/dev/urandom",
            "--out",
            "a",
        ],
        &["model file '/dev/urandom' is a character device"],
    );
    let e = refused(
        d.path(),
        &["advise", "--from-motion", "/dev/urandom", "--out", "a"],
        &["motion file '/dev/urandom' is a character device"],
    );
    assert!(!e.contains("--motion:"), "the flag is --from-motion: {e}");
}

/// Regression: `advise --from-motion MISSING` said "--motion: cannot read motion file …", a flag
/// `advise` does not have; a file that cannot be read is named by its path alone, whichever flag
/// gave it.
#[test]
fn regression_a_missing_motion_file_is_named_without_a_wrong_flag() {
    let d = folder(&[]);
    for args in [
        &["advise", "--from-motion", "missing.mot", "--out", "a"][..],
        &["analyze", "--motion", "missing.mot", "--out", "a"][..],
        &[
            "analyze",
            "--motion",
            "m.mot",
            "--model",
            "missing.osim",
            "--out",
            "a",
        ][..],
    ] {
        let e = refused(
            d.path(),
            args,
            &["sitstand: error: cannot read ", " file 'missing."],
        );
        assert!(!e.contains("--motion:"), "{args:?}: {e}");
    }
}

#[test]
fn hip_flexion_of_350_degrees_is_refused_by_analyze_and_advise_from_motion() {
    let d = folder(&[("m.mot", &motion(300, 0.01, true, |_| 350.0))]);
    for args in [
        &["analyze", "--motion", "m.mot", "--out", "a"][..],
        &["analyze", "m.mot", "--out", "a"][..],
        &["advise", "--from-motion", "m.mot", "--out", "a"][..],
    ] {
        refused(
            d.path(),
            args,
            &[
                "motion file 'm.mot', line 8, column 2 (hip_flexion_r)",
                "350.0° is beyond any human joint's range; allowed: [-60, 170]°",
            ],
        );
    }
}
