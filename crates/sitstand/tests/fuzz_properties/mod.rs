//! What every fuzz target asserts about a loader, for any input text: it returns (no panic; the
//! callers add the time limit), what it accepts is usable, and what it refuses is refused with a
//! message naming the key, field or line at fault (the CLI turns each of these errors into exit
//! code 2; `crates/sitstand-cli/tests/fuzz_cli.rs` checks that end to end).
//!
//! One definition for both kinds of fuzzing: the proptest targets of the test suite
//! (`crates/sitstand/tests/fuzz_loaders.rs`) and the cargo-fuzz targets (`fuzz/fuzz_targets/`)
//! include this file. A property that fails panics with the reason; both harnesses report the
//! input (proptest shrunk to a minimal one). See docs/reliability.md.
#![allow(dead_code)]

use sitstand::api::{self, MovementRequest, Objective};
use sitstand::config::{
    posture_count, warnings, ConfigError, Scenario, DEFAULT_TOML, MAX_FRAMES, MAX_POSTURES,
};
use sitstand::interop::sto::{StoLimits, StoTable, TIME_STEP_RANGE_S};
use sitstand::joint::{Joint, JointAngles};
use sitstand::muscle::table::{MuscleTable, MuscleTableError};
use sitstand::muscle::Muscle;

/// Every dotted key of the embedded default scenario (`body.mass_kg`, `muscles.vastus.pcsa_cm2`).
pub fn default_keys() -> Vec<String> {
    fn walk(t: &toml::Table, prefix: &str, out: &mut Vec<String>) {
        for (k, v) in t {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            if let toml::Value::Table(inner) = v {
                walk(inner, &key, out);
            }
            out.push(key);
        }
    }
    let table: toml::Table = DEFAULT_TOML.parse().expect("the default is TOML");
    let mut out = Vec::new();
    walk(&table, "", &mut out);
    out
}

/// Whether `message` gives a 1-based line number ("line 3", "at line 3 column 7").
pub fn names_a_line(message: &str) -> bool {
    message.match_indices("line ").any(|(i, m)| {
        message[i + m.len()..]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit())
    })
}

/// The scenario loader on override text: accepted scenarios are valid, bounded, read back as
/// themselves and compute a movement without panicking; refusals name a key (or, for TOML
/// syntax, a line).
pub fn scenario(text: &str) {
    match Scenario::from_overrides_str(text, "fuzz.toml") {
        Ok(s) => accepted_scenario(&s),
        Err(e) => refused_scenario(text, &e),
    }
}

fn accepted_scenario(s: &Scenario) {
    let postures = posture_count(&s.postures).expect("an accepted grid has a posture count");
    assert!(
        (1..=MAX_POSTURES).contains(&postures),
        "{postures} postures accepted"
    );
    let frames = s.movement.frames();
    assert!(
        (2..=MAX_FRAMES).contains(&frames),
        "{frames} frames accepted"
    );
    for w in warnings(s) {
        assert!(
            w.to_string().contains("plausible"),
            "warning without its range: {w}"
        );
    }
    // The effective scenario (what `sitstand config --config FILE` prints) reads back as itself.
    let text = s.to_toml_string();
    let back = Scenario::from_overrides_str(&text, "effective")
        .unwrap_or_else(|e| panic!("the effective scenario does not read back: {e}\n{text}"));
    assert_eq!(
        back.digest(),
        s.digest(),
        "the effective scenario reads back changed"
    );

    // One movement through the whole chain (body, inverse dynamics, muscles, contact): an
    // accepted scenario may fail to reach a posture (an error), but never panics or answers NaN.
    let mut s = s.clone();
    s.muscles.table.clear(); // a path the fuzzer wrote is not a file of this test
    let request = MovementRequest {
        hip_x_cm: (s.postures.hip_x_min_cm + s.postures.hip_x_max_cm) / 2.0,
        trunk_deg: (s.postures.trunk_min_deg + s.postures.trunk_max_deg) / 2.0,
        objectives: vec![Objective::ActivationSquared, Objective::StressSquared],
    };
    if s.movement.frames() > 2_000 {
        return; // fine sampling is valid, but too slow for a fuzz case
    }
    match api::run_movement(&s, &request) {
        Ok(r) => {
            for d in &r.details {
                let peaks = d.peak_moments_nm.iter().chain(&d.peak_static_moments_nm);
                assert!(
                    peaks.clone().all(|m| m.is_finite()),
                    "{:?}",
                    d.peak_moments_nm
                );
            }
        }
        Err(e) => {
            assert_ne!(e.kind(), api::ErrorKind::Cancelled);
            assert!(!e.to_string().is_empty());
        }
    }
}

fn refused_scenario(text: &str, e: &ConfigError) {
    let message = e.to_string();
    let keys = default_keys();
    let known = |k: &str| keys.iter().any(|d| d == k);
    match e {
        ConfigError::Io { .. } => panic!("text loading cannot fail on a file: {message}"),
        ConfigError::Parse { message: m, .. } => {
            // TOML syntax: a line; a value that does not fit: its key.
            assert!(
                names_a_line(m)
                    || keys
                        .iter()
                        .any(|k| m.contains(&format!("`{k}`")) || m.contains(&format!("'{k}'"))),
                "a parse error names neither a line nor a key: {message}\n--- input:\n{text}"
            );
        }
        ConfigError::UnknownKey { key, allowed } => {
            assert!(!known(key), "known key '{key}' reported unknown");
            assert!(!allowed.is_empty() || !key.contains('.'), "{message}");
        }
        ConfigError::TypeMismatch { key, .. } | ConfigError::Invalid { key, .. } => {
            assert!(known(key), "error names '{key}', not a key: {message}");
        }
        ConfigError::NonFinite { key, allowed, .. }
        | ConfigError::OutOfRange { key, allowed, .. } => {
            assert!(known(key), "error names '{key}', not a key: {message}");
            assert!(!allowed.is_empty(), "no allowed range: {message}");
        }
        ConfigError::MinAboveMax {
            min_key, max_key, ..
        } => {
            assert!(known(min_key) && known(max_key), "{message}");
        }
        ConfigError::Relation { key, with, .. } => {
            assert!(known(key), "error names '{key}', not a key: {message}");
            assert!(with.iter().all(|(k, _)| known(k)), "{message}");
        }
    }
}

/// The motion-file reader (`.mot`/`.sto`) within a motion's limits: what it accepts is a
/// rectangular table of finite values whose time increases by steps in [`TIME_STEP_RANGE_S`];
/// what it refuses names a line of the text.
pub fn motion(text: &str) {
    let lines = text.split('\n').count();
    match StoTable::parse_limited(text, &StoLimits::MOTION) {
        Ok((t, layout)) => {
            assert!(t.rows() <= StoLimits::MOTION.max_rows);
            assert!(t.labels.len() < StoLimits::MOTION.max_columns);
            assert_eq!(t.columns.len(), t.labels.len());
            assert!(t.columns.iter().all(|c| c.len() == t.rows()));
            assert!(t
                .time
                .iter()
                .chain(t.columns.iter().flatten())
                .all(|v| v.is_finite()));
            for w in t.time.windows(2) {
                let step = w[1] - w[0];
                assert!(
                    (TIME_STEP_RANGE_S.0..=TIME_STEP_RANGE_S.1).contains(&step),
                    "time step {step} accepted"
                );
            }
            assert!(layout.first_row_line <= lines + 1);
            // What it writes back, it reads back the same.
            if let Ok(written) = t.to_sto_string() {
                let back = StoTable::parse(&written)
                    .unwrap_or_else(|e| panic!("its own output does not read back: {e}"));
                assert_eq!(back.time, t.time);
                assert_eq!(back.columns, t.columns);
            }
        }
        Err(e) => {
            assert!(
                (1..=lines + 1).contains(&e.line),
                "line {} of a text of {lines} lines: {e}",
                e.line
            );
            assert!(
                e.to_string().starts_with(&format!("line {}", e.line)),
                "{e}"
            );
        }
    }
}

/// The force-file reader and the plates' assignment: an accepted file has at least one loaded
/// plate, every plate's columns as long as the file and finite, a centre of pressure for each
/// loaded plate and none for an empty one; its plates are then assigned (feet at x = 0, hips
/// 0.4 m behind, pelvis at z = 0) without a panic: each plate given a place, or an error naming
/// one of the file's plates. A refused file names its line.
pub fn grf(text: &str) {
    use sitstand::interop::grf::ground_reactions;
    use sitstand::recording::coordinates::Side;
    use sitstand::recording::plate_assignment::{assign, Placement};
    let lines = text.split('\n').count();
    let Ok((t, layout)) = StoTable::parse_limited(text, &StoLimits::FORCE) else {
        return; // the table reader's own properties: `motion`
    };
    match ground_reactions(&t, &layout) {
        Ok(g) => {
            assert!(!g.plates.is_empty());
            assert!(g.loaded().count() >= 1, "no loaded plate accepted");
            for p in &g.plates {
                for c in [&p.force_x_n, &p.force_y_n, &p.moment_z_nm] {
                    assert_eq!(c.len(), t.rows(), "{}", p.prefix);
                    assert!(c.iter().all(|v| v.is_finite()), "{}", p.prefix);
                }
                assert!(p.peak_force_n.is_finite() && p.peak_force_n >= 0.0);
                assert_eq!(p.empty, p.centre_of_pressure_m.is_none(), "{}", p.prefix);
                if let Some([x, y]) = p.centre_of_pressure_m {
                    assert!(x.abs() <= 10.0 && y.abs() <= 10.0, "{}", p.prefix);
                }
            }
            let n = t.rows();
            let place = Placement {
                ankles_x_m: vec![(Side::Right, vec![0.0; n]), (Side::Left, vec![0.0; n])],
                hip_x_m: vec![-0.4; n],
                pelvis_z_m: Some(vec![0.0; n]),
                heel_x_m: -0.05,
                toe_x_m: 0.2,
            };
            let fy: Vec<Vec<f64>> = g.plates.iter().map(|p| p.force_y_n.clone()).collect();
            match assign(&g, &fy, &place, &[]) {
                Ok(a) => {
                    assert_eq!(a.len(), g.plates.len());
                    for (p, a) in g.plates.iter().zip(&a) {
                        assert_eq!(p.prefix, a.prefix);
                        assert_eq!(p.empty, a.rule == sitstand::api::PlateRule::Empty);
                    }
                }
                Err(e) => {
                    assert!(
                        g.plates.iter().any(|p| p.prefix == e.prefix()),
                        "an error about no plate of the file: {e}"
                    );
                    assert!(
                        e.to_string()
                            .starts_with(&format!("plate '{}'", e.prefix())),
                        "{e}"
                    );
                }
            }
        }
        Err(e) => {
            let m = e.to_string();
            assert!(names_a_line(&m), "{m}");
            let line: usize = m["line ".len()..]
                .split(|c: char| !c.is_ascii_digit())
                .next()
                .and_then(|d| d.parse().ok())
                .unwrap_or_else(|| panic!("{m}"));
            assert!(
                (1..=lines + 1).contains(&line),
                "line {line} of {lines}: {m}"
            );
        }
    }
}

/// The muscle-table loader (JSON): an accepted table evaluates to finite fibre lengths over its
/// fit domain; a refusal names the JSON position, or the group and field at fault.
pub fn muscle_table(text: &str) {
    match MuscleTable::from_json_str("fuzz.json", text) {
        Ok(table) => {
            let mut corners = Vec::new();
            for j in Joint::ALL {
                let (lo, hi) = table.fit_domain_rad(j);
                assert!(
                    lo.is_finite() && hi.is_finite() && lo < hi,
                    "{j:?} domain {lo}..{hi}"
                );
                corners.push([lo, (lo + hi) / 2.0, hi]);
            }
            for a in 0..3 {
                for b in 0..3 {
                    for c in 0..3 {
                        let angles = JointAngles::new(corners[0][a], corners[1][b], corners[2][c]);
                        for m in Muscle::ALL {
                            let l = table.fibre_length_ratio(m, &angles);
                            assert!(l.is_finite(), "{m:?} L̃ = {l} at {angles:?}");
                        }
                    }
                }
            }
        }
        Err(MuscleTableError::Io { .. }) => panic!("text loading cannot fail on a file"),
        Err(e @ MuscleTableError::Json { .. }) => {
            let m = e.to_string();
            assert!(
                names_a_line(&m) || m.contains("EOF"),
                "a JSON error without its line: {m}"
            );
        }
        Err(e @ MuscleTableError::Invalid { .. }) => {
            let MuscleTableError::Invalid {
                group,
                field,
                message,
                ..
            } = &e
            else {
                unreachable!()
            };
            assert!(
                group.is_some() || field.is_some() || names_a_line(message),
                "an invalid table without the group, field or line at fault: {e}"
            );
        }
    }
}

/// Runs `f` on its own thread and fails when it takes longer than `limit` (a hang); a panic in
/// `f` is passed on as it is.
pub fn within<T: Send + 'static>(
    limit: std::time::Duration,
    what: &str,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    let handle = std::thread::spawn(move || {
        let r = f();
        let _ = tx.send(());
        r
    });
    match rx.recv_timeout(limit) {
        Ok(()) => match handle.join() {
            Ok(r) => r,
            Err(p) => std::panic::resume_unwind(p),
        },
        Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => match handle.join() {
            Ok(_) => unreachable!("the sender sends before returning"),
            Err(p) => std::panic::resume_unwind(p),
        },
        Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
            panic!("{what} hangs: no answer within {limit:?}")
        }
    }
}

/// A video's keypoint file (`sitstand::recording::keypoints::readers`), read at 30 frames/s
/// for OpenPose lines: accepted series hold 33 points per frame at finite, increasing times
/// with visibility in [0, 1]; refused ones say why. An accepted series then either maps to the
/// legs set's motion with finite angles at evenly spaced times or is refused with a reason.
pub fn keypoints(text: &str) {
    use sitstand::body::BodyModel;
    use sitstand::recording::keypoints::{planar_motion, readers, VideoOptions};
    match readers::read(text, Some(30.0)) {
        Ok(series) => {
            assert!(!series.frames.is_empty());
            let mut previous = f64::NEG_INFINITY;
            for f in &series.frames {
                assert_eq!(f.points.len(), 33);
                assert!(f.time_s.is_finite() && f.time_s > previous);
                previous = f.time_s;
                for [x, y, v] in f.points.iter().flatten() {
                    assert!(x.is_finite() && y.is_finite() && (0.0..=1.0).contains(v));
                }
            }
            let body = BodyModel::from_scenario(&Scenario::paper_default());
            match planar_motion(
                &series,
                &body,
                &VideoOptions::default(),
                6.0,
                4,
                (None, None),
            ) {
                Ok(p) => {
                    let t = &p.table;
                    assert!(t.rows() >= 10);
                    assert!(t.time.windows(2).all(|w| w[1] > w[0]));
                    assert!(t.columns.iter().flatten().all(|v| v.is_finite()));
                }
                Err(e) => assert!(!e.to_string().is_empty()),
            }
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}
