//! Fuzzing the command line with proptest (shrinking to a minimal failing argument list): every
//! command with arguments drawn from its own flags and the others', values at and beyond their
//! limits (zero, negative, 2^63, 1e-300, NaN, words, unusable paths and folders), and recordings
//! edited row by row through `analyze`. Each run must
//!
//! - end within [`HANG`] (killed there, the case fails as a hang) without a panic;
//! - exit 0, or exit 2 with a message naming what is wrong (a flag, a key, a file or a line) and
//!   nothing written: the folder it ran in is unchanged, byte for byte;
//! - after exit 0, leave every result folder complete (its manifest lists every file with its
//!   digest) and no temporary file anywhere.
//!
//! Every run uses a small scenario (`tiny.toml`: 5 × 8 postures, 2 trials) unless the case
//! replaces `--config`, so that a run that is accepted finishes in about a second. The test suite
//! runs [`CASES`] cases per target; run longer with
//! `PROPTEST_CASES=2000 cargo test --release -p sitstand-cli --test fuzz_cli` (docs/reliability.md).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

/// Cases per target in the test suite (a case is one process, up to about a second).
const CASES: u32 = 48;
/// A run that takes longer than this hangs (accepted runs on `tiny.toml` take about a second).
const HANG: Duration = Duration::from_secs(120);

fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..Config::default()
    }
}

const TINY: &str =
    "[postures]\nhip_x_step_cm = 10.0\ntrunk_step_deg = 10.0\n[sensitivity]\ntrials = 2\n";

/// Hip flexion (deg) at row `i` of a motion that sits still for 60 rows, rises in 100 rows (the
/// paper's cosine profile from 95°) and stands.
fn rise(i: usize) -> f64 {
    let s = (i.saturating_sub(60).min(100)) as f64 / 100.0;
    95.0 * (1.0 + (std::f64::consts::PI * s).cos()) / 2.0
}

/// A legs-only motion (sitstand's export columns), 250 rows at 100 Hz.
fn legs_motion() -> String {
    let rows = 250;
    let mut s = format!(
        "Coordinates\nversion=1\nnRows={rows}\nnColumns=4\ninDegrees=yes\nendheader\ntime\thip_flexion_r\tknee_angle_r\tankle_angle_r\n"
    );
    for i in 0..rows {
        let a = rise(i);
        s.push_str(&format!(
            "{:?}\t{a}\t{}\t{}\n",
            i as f64 * 0.01,
            -(a * 1.05),
            0.3 * a
        ));
    }
    s
}

/// The files every case starts from.
fn case_folder() -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    std::fs::write(p.join("tiny.toml"), TINY).unwrap();
    std::fs::write(p.join("m.mot"), legs_motion()).unwrap();
    std::fs::write(p.join("broken.toml"), "[body\nmass_kg = 1\n").unwrap();
    std::fs::write(p.join("note.txt"), "not a result\n").unwrap();
    std::fs::create_dir(p.join("recs")).unwrap();
    std::fs::write(p.join("recs/r1.mot"), legs_motion()).unwrap();
    std::fs::create_dir(p.join("foreign")).unwrap();
    std::fs::write(p.join("foreign/keep.txt"), "someone's file\n").unwrap();
    d
}

/// Every file and folder under `dir` with its bytes (folders as `None`).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
    let mut out = BTreeMap::new();
    fn walk(root: &Path, d: &Path, out: &mut BTreeMap<PathBuf, Option<Vec<u8>>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let e = e.unwrap();
            let p = e.path();
            let rel = p.strip_prefix(root).unwrap().to_path_buf();
            if e.file_type().unwrap().is_dir() {
                out.insert(rel, None);
                walk(root, &p, out);
            } else {
                out.insert(rel, Some(std::fs::read(&p).unwrap_or_default()));
            }
        }
    }
    walk(dir, dir, &mut out);
    out
}

/// A result folder is complete: its manifest lists every file in it, each with its digest.
fn complete(dir: &Path) -> Result<(), String> {
    use sha2::{Digest, Sha256};
    let text = std::fs::read_to_string(dir.join("manifest.json"))
        .map_err(|e| format!("{}: no manifest: {e}", dir.display()))?;
    let m: serde_json::Value = serde_json::from_str(&text).map_err(|e| e.to_string())?;
    let files = m["files"].as_array().ok_or("manifest without files")?;
    let on_disk = snapshot(dir).values().filter(|v| v.is_some()).count();
    if on_disk != files.len() + 1 {
        return Err(format!(
            "{}: {on_disk} files on disk, the manifest lists {}",
            dir.display(),
            files.len()
        ));
    }
    for f in files {
        let path = f["path"].as_str().ok_or("a file without its path")?;
        let bytes = std::fs::read(dir.join(path)).map_err(|e| format!("{path}: {e}"))?;
        if format!("{:x}", Sha256::digest(&bytes)) != f["sha256"].as_str().unwrap_or("") {
            return Err(format!("{path}: digest differs from the manifest"));
        }
    }
    Ok(())
}

/// Runs sitstand with `args` in a fresh case folder (after `prepare`) and checks the properties
/// of the module documentation.
fn check(args: &[String], prepare: impl FnOnce(&Path)) -> Result<(), TestCaseError> {
    let d = case_folder();
    prepare(d.path());
    let before = snapshot(d.path());
    let mut child = Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .current_dir(d.path())
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > HANG {
            child.kill().unwrap();
            return Err(TestCaseError::fail(format!(
                "sitstand {} hangs (killed after {HANG:?})",
                args.join(" ")
            )));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let shown = format!("sitstand {}\n--- stderr:\n{err}", args.join(" "));
    // SITSTAND_FUZZ_LOG=FILE: one line per case (exit code, time, arguments), to see what a
    // budget exercised.
    if let Ok(log) = std::env::var("SITSTAND_FUZZ_LOG") {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
            .unwrap();
        let first = err.lines().next().unwrap_or("");
        writeln!(
            f,
            "{:?}\t{:.2}s\t{}\t{first}",
            out.status.code(),
            start.elapsed().as_secs_f64(),
            args.join(" ")
        )
        .unwrap();
    }
    prop_assert!(!err.contains("panicked"), "a panic: {shown}");
    let after = snapshot(d.path());
    let temporaries: Vec<_> = after
        .keys()
        .filter(|p| p.to_string_lossy().contains("sitstand-"))
        .collect();
    prop_assert!(
        temporaries.is_empty(),
        "temporaries {temporaries:?}: {shown}"
    );
    match out.status.code() {
        Some(0) => {
            // Every result folder the run made (`out`, or `out/deeper`) is complete.
            for (p, v) in &after {
                let top = p.components().count() == 1 || p == Path::new("out/deeper");
                if v.is_none() && top && after.contains_key(&p.join("manifest.json")) {
                    complete(&d.path().join(p))
                        .map_err(|e| TestCaseError::fail(format!("{e}: {shown}")))?;
                }
            }
            // What was there before is there still (a run replaces only its own result folder).
            for (p, v) in &before {
                if !p.starts_with("out") {
                    prop_assert_eq!(after.get(p), Some(v), "{} changed: {}", p.display(), shown);
                }
            }
        }
        Some(2) => {
            prop_assert!(
                err.contains("error"),
                "exit 2 without an error message: {shown}"
            );
            // It names what is wrong: a flag or command (clap), a key or file (quoted), a line.
            prop_assert!(
                err.contains("--") || err.contains('\'') || err.contains("line "),
                "exit 2 naming nothing: {shown}"
            );
            prop_assert!(before == after, "a refused run wrote something: {shown}");
        }
        code => prop_assert!(false, "exit {code:?}: {shown}"),
    }
    Ok(())
}

// ---- argument values ---------------------------------------------------------------------------

/// Numbers as a user may type them: ordinary, at the edges, beyond any range, not numbers.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "2",
    "-1",
    "0.5",
    "10",
    "35",
    "90",
    "-70",
    "1.74",
    "73.8",
    "0.4",
    "145",
    "1e-30",
    "1e-300",
    "5e-324",
    "1e308",
    "-1e308",
    "1e309",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "9223372036854775808",
    "18446744073709551616",
    "4294967296",
    "100001",
    "9999999",
    "",
    "abc",
    "1,5",
    "0x10",
    "1e",
    "--",
    "-7",
];

/// Paths: the case's files and folders, missing ones, devices, the folder itself.
const PATHS: &[&str] = &[
    "tiny.toml",
    "broken.toml",
    "missing.toml",
    "m.mot",
    "recs",
    "recs/r1.mot",
    "note.txt",
    "foreign",
    ".",
    "",
    "/dev/zero",
    "/dev/null",
    "/dev/full",
    "note.txt/below",
    "/proc/self/nothing",
];

/// `--out` values: a new folder (most cases), and every kind of unusable one.
const OUTS: &[&str] = &[
    "out",
    "out",
    "out",
    "out/deeper",
    ".",
    "note.txt",
    "foreign",
    "recs",
    "/dev/full",
    "note.txt/below",
    "",
    "/proc/self/nothing",
    "m.mot",
];

const OBJECTIVES: &[&str] = &[
    "activation-squared",
    "stress-squared",
    "j1",
    "",
    "activation_squared",
];

/// Keys for `--param`: ones a sweep steps through, ones it must refuse.
const PARAM_KEYS: &[&str] = &[
    "body.mass_kg",
    "body.height_m",
    "chair.seat_height_m",
    "movement.duration_s",
    "muscles.gluteus_maximus.strength_scale",
    "postures.max_hip_flexion_deg",
    "postures.hip_x_step_cm",
    "sensitivity.trials",
    "optimisation.objectives",
    "body.no_such_key",
    "",
];

const GROUPS: &[&str] = &[
    "all",
    "hip_extensors",
    "knee_extensors",
    "plantarflexors",
    "gluteus_maximus",
    "soleus",
    "nothing",
    "",
];

fn number() -> impl Strategy<Value = String> {
    prop::sample::select(NUMBERS).prop_map(str::to_string)
}

/// `NAME=FROM:TO:STEP`, `NAME=VALUE` or malformed.
fn param() -> impl Strategy<Value = String> {
    (
        prop::sample::select(PARAM_KEYS),
        number(),
        number(),
        number(),
        0..4u8,
    )
        .prop_map(|(k, a, b, c, form)| match form {
            0 => format!("{k}={a}"),
            1 => format!("{k}={a}:{b}"),
            2 => format!("{k}:{a}"),
            _ => format!("{k}={a}:{b}:{c}"),
        })
}

/// One flag and its value (flags of every command: a flag of another command must be refused).
fn flag() -> impl Strategy<Value = Vec<String>> {
    let with = |name: &'static str, value: BoxedStrategy<String>| {
        value.prop_map(move |v| vec![name.to_string(), v])
    };
    let n = || number().boxed();
    let path = || prop::sample::select(PATHS).prop_map(str::to_string).boxed();
    prop_oneof![
        with("--config", path()),
        with(
            "--out",
            prop::sample::select(OUTS).prop_map(str::to_string).boxed()
        ),
        Just(vec!["--overwrite".to_string()]),
        with("--threads", n()),
        with("--trials", n()),
        with("--seed", n()),
        with("--hip-x-cm", n()),
        with("--trunk-deg", n()),
        with("--time-step-s", n()),
        with(
            "--objective",
            prop::sample::select(OBJECTIVES)
                .prop_map(str::to_string)
                .boxed()
        ),
        with("--param", param().boxed()),
        with("--height-m", n()),
        with("--mass-kg", n()),
        with("--seat-height-m", n()),
        with("--max-hip-flexion-deg", n()),
        with(
            "--strength",
            (prop::sample::select(GROUPS), number())
                .prop_map(|(g, v)| format!("{g}={v}"))
                .boxed()
        ),
        with("--fine-step-cm", n()),
        with("--fine-step-deg", n()),
        Just(vec!["--exhaustive".to_string()]),
        Just(vec!["--fixed-hip-offset".to_string()]),
        with("--motion", path()),
        with("--from-motion", path()),
        with("--grf", path()),
        with("--model", path()),
        with("--from-s", n()),
        with("--to-s", n()),
        Just(vec!["--no-figures".to_string()]),
        Just(vec!["--quiet".to_string()]),
        Just(vec!["--json".to_string()]),
        with("--bogus", n()),
        path().prop_map(|p| vec![p]),
    ]
}

/// What each command needs to get past its required arguments in most cases.
fn required(command: &str) -> Vec<String> {
    let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect();
    match command {
        "movement" | "export-opensim" => v(&["--hip-x-cm", "20", "--trunk-deg", "30"]),
        "sweep" => v(&["--param", "body.mass_kg=60:80:10"]),
        "analyze" => v(&["--motion", "m.mot"]),
        _ => Vec::new(),
    }
}

const COMMANDS: &[&str] = &[
    "reproduce",
    "movement",
    "sensitivity",
    "export-opensim",
    "analyze",
    "sweep",
    "advise",
    "config",
    "muscles",
    "bogus",
];

/// The flags each command takes (the others are refused by clap, which the cases check too).
fn own_flags(command: &str) -> &'static [&'static str] {
    const OUT: [&str; 3] = ["--config", "--out", "--overwrite"];
    match command {
        "reproduce" => &["--config", "--out", "--overwrite", "--threads"],
        "movement" => &[
            "--config",
            "--out",
            "--overwrite",
            "--hip-x-cm",
            "--trunk-deg",
            "--objective",
        ],
        "sensitivity" => &[
            "--config",
            "--out",
            "--overwrite",
            "--trials",
            "--seed",
            "--threads",
            "--quiet",
        ],
        "export-opensim" => &[
            "--config",
            "--out",
            "--overwrite",
            "--hip-x-cm",
            "--trunk-deg",
            "--objective",
            "--time-step-s",
        ],
        "analyze" => &[
            "--config",
            "--out",
            "--overwrite",
            "--motion",
            "--grf",
            "--model",
            "--height-m",
            "--mass-kg",
            "--from-s",
            "--to-s",
            "--trials",
            "--no-figures",
            "--objective",
            "--threads",
            "",
        ],
        "sweep" => &[
            "--config",
            "--out",
            "--overwrite",
            "--param",
            "--trials",
            "--threads",
            "--fixed-hip-offset",
            "--quiet",
        ],
        "advise" => &[
            "--config",
            "--out",
            "--overwrite",
            "--from-motion",
            "--model",
            "--height-m",
            "--mass-kg",
            "--seat-height-m",
            "--max-hip-flexion-deg",
            "--strength",
            "--trials",
            "--objective",
            "--fine-step-cm",
            "--fine-step-deg",
            "--exhaustive",
            "--fixed-hip-offset",
            "--threads",
        ],
        "config" => &["--config"],
        "muscles" => &["--config", "--json"],
        _ => &OUT,
    }
}

/// A command line: the command, `--config tiny.toml` and `--out out` for the commands that take
/// them (a case's own `--config`/`--out` comes first, so clap takes it or refuses the repeat),
/// its required arguments in most cases, and up to five flags.
fn command_line() -> impl Strategy<Value = Vec<String>> {
    (
        prop::sample::select(COMMANDS),
        prop::collection::vec(flag(), 0..5),
        any::<bool>(),
        prop::bool::weighted(0.75),
    )
        .prop_map(|(command, mut flags, keep_required, own_only)| {
            // Mostly the command's own flags (positional paths count as analyze's own).
            if own_only {
                let own = own_flags(command);
                flags.retain(|f| {
                    own.contains(&f[0].as_str()) || (!f[0].starts_with("--") && own.contains(&""))
                });
            }
            let mut args = vec![command.to_string()];
            let has = |name: &str| flags.iter().any(|f| f[0] == name);
            for f in &flags {
                args.extend(f.iter().cloned());
            }
            if keep_required || flags.is_empty() {
                for r in required(command).chunks(2) {
                    if !has(&r[0]) {
                        args.extend(r.iter().cloned());
                    }
                }
            }
            if command != "bogus" && !has("--config") {
                args.extend(["--config".to_string(), "tiny.toml".to_string()]);
            }
            let writes = !matches!(command, "config" | "muscles" | "bogus");
            if writes && !has("--out") {
                args.extend(["--out".to_string(), "out".to_string()]);
            }
            args
        })
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn any_command_line_exits_0_or_2_and_writes_all_or_nothing(args in command_line()) {
        check(&args, |_| {})?;
    }
}

// ---- recordings through analyze ----------------------------------------------------------------

/// Edits of a recording: a value, a time, a label or a header line replaced; rows cut or
/// repeated; a column scaled (radians for degrees, a flipped sign).
fn edited_motion() -> impl Strategy<Value = String> {
    let edit = (
        0..7u8,
        any::<prop::sample::Index>(),
        any::<prop::sample::Index>(),
        prop::sample::select(NUMBERS),
        prop::sample::select(
            &[
                "time",
                "hip_flexion_r",
                "knee_angle_r",
                "ankle_angle_r",
                "pelvis_tilt",
                "x",
                "",
            ][..],
        ),
        prop::sample::select(&[0.0174533, 57.2958, -1.0, 4.0, 0.0, 1e6][..]),
    );
    prop::collection::vec(edit, 1..4).prop_map(|edits| {
        let text = legs_motion();
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let header = 6; // lines before the labels
        for (kind, row, col, number, label, factor) in edits {
            let data = header + 1..lines.len();
            let r = if data.is_empty() {
                0
            } else {
                data.start + row.index(data.len())
            };
            match kind {
                0 if r > 0 => {
                    let mut f: Vec<String> = lines[r].split('\t').map(str::to_string).collect();
                    let c = col.index(f.len());
                    f[c] = number.to_string();
                    lines[r] = f.join("\t");
                }
                1 => {
                    let mut f: Vec<String> =
                        lines[header].split('\t').map(str::to_string).collect();
                    let c = col.index(f.len());
                    f[c] = label.to_string();
                    lines[header] = f.join("\t");
                }
                2 => lines[col.index(header)] = format!("{label}={number}"),
                3 if r > 0 => lines.truncate(r),
                4 if r > 0 => {
                    let copy = lines[r].clone();
                    lines.insert(r, copy);
                }
                5 => {
                    let c = 1 + col.index(3);
                    for line in lines.iter_mut().skip(header + 1) {
                        let mut f: Vec<String> = line.split('\t').map(str::to_string).collect();
                        if let Some(v) = f.get(c).and_then(|v| v.parse::<f64>().ok()) {
                            f[c] = format!("{}", v * factor);
                        }
                        *line = f.join("\t");
                    }
                }
                _ => {
                    // Every time scaled: another sampling rate (or all times equal).
                    for line in lines.iter_mut().skip(header + 1) {
                        let mut f: Vec<String> = line.split('\t').map(str::to_string).collect();
                        if let Some(v) = f.first().and_then(|v| v.parse::<f64>().ok()) {
                            f[0] = format!("{:?}", v * factor);
                        }
                        *line = f.join("\t");
                    }
                }
            }
        }
        let mut s = lines.join("\n");
        s.push('\n');
        s
    })
}

proptest! {
    #![proptest_config(config(CASES / 2))]

    #[test]
    fn any_edited_recording_through_analyze_exits_0_or_2_naming_its_file(
        text in edited_motion(),
        advise in any::<bool>(),
    ) {
        let args: Vec<String> = if advise {
            ["advise", "--from-motion", "e.mot", "--config", "tiny.toml", "--out", "out"]
        } else {
            ["analyze", "--motion", "e.mot", "--config", "tiny.toml", "--out", "out"]
        }
        .iter()
        .map(|s| s.to_string())
        .collect();
        let written = text.clone();
        check(&args, move |d| std::fs::write(d.join("e.mot"), written).unwrap())?;
    }
}

/// The unedited bases are accepted: the edits start from inputs every command takes.
#[test]
fn the_fuzzing_bases_are_accepted() {
    for args in [
        vec![
            "analyze",
            "--motion",
            "m.mot",
            "--config",
            "tiny.toml",
            "--out",
            "out",
        ],
        vec!["reproduce", "--config", "tiny.toml", "--out", "out"],
    ] {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        check(&args, |_| {}).unwrap();
    }
}
