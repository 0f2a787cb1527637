//! Fuzzing the loaders with proptest (shrinking to a minimal failing input): the scenario TOML
//! loader, the motion-file reader (`.mot`/`.sto`), the force-file reader with its plates'
//! assignment (0–6 plates of every naming style, empty ones, columns dropped or swapped, words
//! and NaN among the values) and the muscle-table loader, each on three
//! kinds of input — structured mutations of a valid file (values at their limits and beyond,
//! wrong types, unknown keys), text mutations of it (bytes deleted, inserted, lines duplicated)
//! and arbitrary text. Each case must satisfy the properties of `fuzz_properties` (accepted
//! input is usable; refused input names its key or line) within a time limit (no hang).
//!
//! The test suite runs a fixed budget per target (`CASES` below); run longer with
//! `PROPTEST_CASES=100000 cargo test --release -p sitstand --test fuzz_loaders`. The same
//! properties run under libFuzzer in `fuzz/` (docs/reliability.md).

mod fuzz_properties;

use std::time::Duration;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

/// Cases per target and input kind in the test suite (each takes well under a millisecond to
/// a few milliseconds).
const CASES: u32 = 256;
/// A single input taking longer than this hangs (the slowest accepted scenario computes one
/// movement in milliseconds).
const HANG: Duration = Duration::from_secs(10);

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

fn scenario(text: String) {
    fuzz_properties::within(HANG, "the scenario loader", move || {
        fuzz_properties::scenario(&text)
    });
}

fn motion(text: String) {
    fuzz_properties::within(HANG, "the motion reader", move || {
        fuzz_properties::motion(&text)
    });
}

fn grf(text: String) {
    fuzz_properties::within(HANG, "the force-file reader", move || {
        fuzz_properties::grf(&text)
    });
}

fn muscle_table(text: String) {
    fuzz_properties::within(HANG, "the muscle-table loader", move || {
        fuzz_properties::muscle_table(&text)
    });
}

// ---- values ------------------------------------------------------------------------------------

/// A TOML float literal of `v` (`nan`, `inf` and `-inf` are TOML's own).
fn float_literal(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{v:?}")
    }
}

/// Numbers at the edges: zero, signs, the smallest and largest doubles, overflowing spans.
const EDGES: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    10.0,
    100.0,
    1e6,
    1e-30,
    5e-324,
    1e-300,
    1e300,
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN_POSITIVE,
    i64::MAX as f64, // 2^63
];

fn edge_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(EDGES),
        any::<f64>(),
        -1000.0..1000.0f64,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
    ]
}

/// Factors applied to a default value: at, just beside and far beyond it.
const FACTORS: &[f64] = &[
    0.0, -1.0, 0.5, 0.9, 0.99, 1.01, 1.1, 2.0, 10.0, 1e3, 1e-3, 1e30, 1e-30,
];

/// String values of the default and others.
const WORDS: &[&str] = &[
    "",
    "gaussian",
    "constant",
    "hill",
    "uniform",
    "normal",
    "chacha8",
    "whole_movement",
    "seat_off",
    "scale_fmax",
    "shift_fibre_length",
    "scale_width",
    "activation_squared",
    "stress_squared",
    "auto",
    "legs",
    "rajagopal",
    "even",
    "odd",
    "hat_com",
    "femur",
    "tibia",
    "GAUSSIAN",
    "/dev/zero",
    "no such table.json",
    "é\u{0}",
];

/// Any TOML value, as text.
fn any_value() -> BoxedStrategy<String> {
    prop_oneof![
        4 => edge_number().prop_map(float_literal),
        2 => any::<i64>().prop_map(|i| i.to_string()),
        1 => (-5i64..300).prop_map(|i| i.to_string()),
        2 => prop::sample::select(WORDS).prop_map(|w| format!("{w:?}")),
        1 => any::<bool>().prop_map(|b| b.to_string()),
        1 => prop::collection::vec(prop::sample::select(WORDS), 0..4)
            .prop_map(|v| format!("{v:?}")),
        1 => prop::collection::vec(edge_number(), 0..3).prop_map(|v| format!(
            "[{}]",
            v.into_iter().map(float_literal).collect::<Vec<_>>().join(", ")
        )),
        1 => Just("{ a = 1 }".to_string()),
        1 => Just("1979-05-27T07:32:00Z".to_string()),
    ]
    .boxed()
}

// ---- the scenario ------------------------------------------------------------------------------

/// Every (dotted key, default value) of the embedded default that is not a table.
fn default_leaves() -> Vec<(String, toml::Value)> {
    let table: toml::Table = sitstand::config::DEFAULT_TOML.parse().unwrap();
    let mut out = Vec::new();
    fn walk(t: &toml::Table, prefix: &str, out: &mut Vec<(String, toml::Value)>) {
        for (k, v) in t {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(inner) => walk(inner, &key, out),
                v => out.push((key, v.clone())),
            }
        }
    }
    walk(&table, "", &mut out);
    out
}

/// One override: a key of the default (or a misspelling of one) and a value for it.
fn assignment() -> impl Strategy<Value = String> {
    let leaves = default_leaves();
    let n = leaves.len();
    (
        0..n,
        0..3u8,
        any_value(),
        prop::sample::select(FACTORS),
        any::<prop::sample::Index>(),
    )
        .prop_map(move |(i, how, value, factor, at)| {
            let (key, default) = &leaves[i];
            match (how, default) {
                // The default scaled: near and far from it.
                (0, toml::Value::Float(d)) => format!("{key} = {}", float_literal(d * factor)),
                (0, toml::Value::Integer(d)) => format!("{key} = {}", (*d as f64 * factor) as i64),
                // A misspelt key.
                (1, _) => {
                    let mut k: Vec<char> = key.chars().collect();
                    let j = at.index(k.len());
                    k[j] = if k[j] == 'x' { 'y' } else { 'x' };
                    format!("{} = {value}", k.into_iter().collect::<String>())
                }
                _ => format!("{key} = {value}"),
            }
        })
}

/// Override files of a few assignments, as dotted keys (TOML allows them at the top level).
fn overrides() -> impl Strategy<Value = String> {
    prop::collection::vec(assignment(), 0..6).prop_map(|v| {
        let mut s = v.join("\n");
        s.push('\n');
        s
    })
}

/// Edits of a text: delete a range, insert a fragment, duplicate a line.
fn mutated(
    base: &'static str,
    fragments: &'static [&'static str],
) -> impl Strategy<Value = String> {
    let edit = (
        0..3u8,
        any::<prop::sample::Index>(),
        0..40usize,
        prop::sample::select(fragments),
    );
    prop::collection::vec(edit, 1..5).prop_map(move |edits| {
        let mut chars: Vec<char> = base.chars().collect();
        for (kind, at, len, fragment) in edits {
            let i = at.index(chars.len() + 1);
            match kind {
                0 => {
                    let end = (i + len).min(chars.len());
                    chars.drain(i..end);
                }
                1 => {
                    chars.splice(i..i, fragment.chars());
                }
                _ => {
                    let start = chars[..i]
                        .iter()
                        .rposition(|&c| c == '\n')
                        .map_or(0, |p| p + 1);
                    let end = chars[i..]
                        .iter()
                        .position(|&c| c == '\n')
                        .map_or(chars.len(), |p| i + p + 1);
                    let line: Vec<char> = chars[start..end].to_vec();
                    chars.splice(end..end, line);
                }
            }
        }
        chars.into_iter().collect()
    })
}

const TOML_FRAGMENTS: &[&str] = &[
    "=",
    "[",
    "]",
    "[[x]]",
    "\"",
    "'",
    "\n",
    "#",
    "1e999",
    "nan",
    "-",
    "0",
    ".",
    "[body]\n",
    "mass_kg = 1e-30\n",
    "\u{feff}",
    "é",
    "\t",
    "\r\n",
    "= [",
    "{",
    "}",
    ",",
];

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn scenario_loader_on_overrides(text in overrides()) {
        scenario(text);
    }

    #[test]
    fn scenario_loader_on_an_edited_default(
        text in mutated(sitstand::config::DEFAULT_TOML, TOML_FRAGMENTS)
    ) {
        scenario(text);
    }

    #[test]
    fn scenario_loader_on_any_text(text in "\\PC{0,200}") {
        scenario(text);
    }
}

// ---- motions -----------------------------------------------------------------------------------

const LABELS: &[&str] = &[
    "time",
    "hip_flexion_r",
    "knee_angle_r",
    "ankle_angle_r",
    "hip_flexion_l",
    "knee_angle_l",
    "ankle_angle_l",
    "pelvis_tilt",
    "pelvis_ty",
    "lumbar_extension",
    "hip_flexion_r",
    "",
    "a b",
];

/// Time steps: the usual, the limits of the reader, and beyond them.
const STEPS: &[f64] = &[
    0.01,
    0.002,
    0.0,
    -0.01,
    1e-6,
    1.0,
    1.0000001,
    9.9e-7,
    1e-300,
    1e305,
    2.0,
    f64::NAN,
];

/// A field of a data row: numbers, edges and words that are not numbers.
fn field() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (-200.0..200.0f64).prop_map(|v| format!("{v}")),
        2 => edge_number().prop_map(|v| format!("{v:e}")),
        1 => prop::sample::select(&["", "nan", "NaN", "inf", "-inf", "1e999", "abc", "1,5", "0x10", "+1", ".5", "1e", "-"][..])
            .prop_map(str::to_string),
    ]
}

/// A motion file: a header (counts right or wrong), labels, and rows with chosen time steps.
fn motion_file() -> impl Strategy<Value = String> {
    (
        prop::sample::select(&["Coordinates", "", "a=b", "endheader"][..]),
        prop::sample::select(&["version=1", "version=2", "", "version=x"][..]),
        prop::option::of(0..400usize),
        prop::option::of(0..12usize),
        prop::sample::select(
            &[
                "inDegrees=yes",
                "inDegrees=no",
                "inDegrees=maybe",
                "",
                "DataType=double",
                "DataType=Vec3",
            ][..],
        ),
        prop::collection::vec(prop::sample::select(LABELS), 0..8),
        0..300usize,
        prop::sample::select(STEPS),
        prop::collection::vec(field(), 1..40),
        any::<prop::sample::Index>(),
        prop::option::of(any::<prop::sample::Index>()),
    )
        .prop_map(
            |(name, version, n_rows, n_cols, degrees, labels, rows, step, fields, time0, blank)| {
                let mut s = format!("{name}\n{version}\n");
                if let Some(n) = n_rows {
                    s.push_str(&format!("nRows={n}\n"));
                }
                if let Some(n) = n_cols {
                    s.push_str(&format!("nColumns={n}\n"));
                }
                s.push_str(&format!("{degrees}\nendheader\n"));
                let mut labels: Vec<&str> = labels;
                if labels.first().is_none_or(|l| *l != "time") && time0.index(4) > 0 {
                    labels.insert(0, "time");
                }
                s.push_str(&labels.join("\t"));
                s.push('\n');
                let t0 = [0.0, -1.0, 1e9, 0.5][time0.index(4)];
                let blank_at = blank.map(|b| b.index(rows.max(1)));
                for r in 0..rows {
                    if blank_at == Some(r) {
                        s.push('\n');
                    }
                    s.push_str(&float_or_word(t0 + r as f64 * step));
                    for c in 1..labels.len() {
                        s.push('\t');
                        s.push_str(&fields[(r * 7 + c) % fields.len()]);
                    }
                    s.push('\n');
                }
                s
            },
        )
}

fn float_or_word(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        format!("{v}")
    }
}

/// A valid legs-only motion: 5 rows at 100 Hz (the base of the text mutations).
const VALID_MOTION: &str = "Coordinates\nversion=1\nnRows=5\nnColumns=4\ninDegrees=yes\nendheader\n\
time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n\
0\t95\t-100\t20\n0.01\t94.5\t-99.5\t19.8\n0.02\t93\t-98\t19.1\n0.03\t90\t-95\t18\n0.04\t86\t-91\t16.5\n";

const MOTION_FRAGMENTS: &[&str] = &[
    "\t",
    "\n",
    "\r\n",
    "=",
    "nan",
    "1e999",
    "-",
    "0",
    ".",
    "e",
    "endheader\n",
    "nRows=",
    "time",
    "inDegrees=no\n",
    " ",
    "é",
];

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn motion_reader_on_generated_files(text in motion_file()) {
        motion(text);
    }

    #[test]
    fn motion_reader_on_an_edited_motion(text in mutated(VALID_MOTION, MOTION_FRAGMENTS)) {
        motion(text);
    }

    #[test]
    fn motion_reader_on_any_text(text in "\\PC{0,200}") {
        motion(text);
    }
}

// ---- force files -------------------------------------------------------------------------------

/// How a plate's columns are named: OpenSim (`P_vx`, with torques `P_mx` or `P'_x`) under
/// each prefix style, or a flattened C3D table (`fN_1`, `fN_x`).
const PLATE_STYLES: &[&str] = &[
    "ground_force_{n}",
    "{n}_ground_force",
    "ground_force_r",
    "ground_force_l",
    "R_ground_force",
    "ground_force_calcn_l",
    "chair_ground_force",
    "pelvis_force",
    "c3d",
    "c3d_xyz",
];

/// One plate: its style, whether it is loaded, where (x, z), a column to drop and whether to
/// give a free torque.
type PlateSpec = (&'static str, bool, f64, f64, Option<usize>, bool);

fn plate_spec() -> impl Strategy<Value = PlateSpec> {
    (
        prop::sample::select(PLATE_STYLES),
        prop::bool::weighted(0.7),
        prop_oneof![3 => -0.8..0.6f64, 1 => prop::sample::select(&[0.0, 11.0, -400.0, 1e-300][..])],
        -0.3..0.3f64,
        prop::option::weighted(0.15, 0..9usize),
        any::<bool>(),
    )
}

/// A force file: 0–6 plates of any naming style, loaded or empty, columns dropped, shuffled,
/// or words and NaN among the values.
fn grf_file() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(plate_spec(), 0..7),
        1..40usize,
        any::<prop::sample::Index>(),
        prop::option::weighted(0.1, (any::<prop::sample::Index>(), field())),
        any::<bool>(),
    )
        .prop_map(|(plates, rows, shuffle, bad, upside_down)| {
            let mut labels: Vec<String> = Vec::new();
            let mut cols: Vec<Vec<f64>> = Vec::new();
            for (k, (style, loaded, x, z, drop, torque)) in plates.iter().enumerate() {
                let n = k + 1;
                let names: Vec<String> = match *style {
                    "c3d" => ["f", "p", "m"]
                        .iter()
                        .flat_map(|q| (1..=3).map(move |a| format!("{q}{n}_{a}")))
                        .collect(),
                    "c3d_xyz" => ["f", "p", "m"]
                        .iter()
                        .flat_map(|q| ["x", "y", "z"].map(|a| format!("{q}{n}_{a}")))
                        .collect(),
                    s => {
                        let p = s.replace("{n}", &n.to_string());
                        let mut v: Vec<String> = ["vx", "vy", "vz", "px", "py", "pz"]
                            .iter()
                            .map(|q| format!("{p}_{q}"))
                            .collect();
                        let t = if *torque {
                            p.replacen("force", "torque", 1)
                        } else {
                            p.clone()
                        };
                        v.extend(["x", "y", "z"].map(|a| {
                            if *torque {
                                format!("{t}_{a}")
                            } else {
                                format!("{p}_m{a}")
                            }
                        }));
                        v
                    }
                };
                // Force, point, torque: x, y, z each.
                let fy = if *loaded { 300.0 } else { 0.0 }
                    * if upside_down && k == 0 { -1.0 } else { 1.0 };
                let values = [0.0, fy, 0.0, *x, 0.0, *z, 0.0, 0.0, 0.5];
                for (i, name) in names.iter().enumerate() {
                    if Some(i) == *drop {
                        continue;
                    }
                    labels.push(name.clone());
                    cols.push(
                        (0..rows)
                            .map(|r| values[i] * (1.0 + 0.01 * r as f64))
                            .collect(),
                    );
                }
            }
            // Swap two columns' labels.
            if labels.len() >= 2 {
                let i = shuffle.index(labels.len());
                let j = (i + 1) % labels.len();
                labels.swap(i, j);
            }
            let mut s = format!(
                "forces\nversion=1\nnRows={rows}\nnColumns={}\ninDegrees=yes\nendheader\ntime",
                labels.len() + 1
            );
            for l in &labels {
                s.push('\t');
                s.push_str(l);
            }
            s.push('\n');
            let bad_at = bad
                .as_ref()
                .map(|(i, f)| (i.index(rows * cols.len().max(1)), f.clone()));
            for r in 0..rows {
                s.push_str(&format!("{:?}", r as f64 * 0.01));
                for (c, col) in cols.iter().enumerate() {
                    s.push('\t');
                    match &bad_at {
                        Some((at, f)) if *at == r * cols.len() + c => s.push_str(f),
                        _ => s.push_str(&format!("{:?}", col[r])),
                    }
                }
                s.push('\n');
            }
            s
        })
}

/// A valid three-plate force file, the lab's layout (the base of the text mutations).
const VALID_GRF: &str = "forces\nversion=1\nnRows=2\nnColumns=15\ninDegrees=yes\nendheader\n\
time\tground_force_1_vx\tground_force_1_vy\tground_force_1_px\tground_force_1_py\tground_force_1_pz\t\
ground_force_2_vx\tground_force_2_vy\tground_force_2_px\tground_force_2_py\tground_force_2_pz\t\
ground_force_3_vx\tground_force_3_vy\tground_force_3_px\tground_force_3_py\n\
0\t-3\t300\t0.05\t0.006\t0.15\t-3\t310\t0.05\t0.006\t-0.15\t0\t0\t0\t0\n\
0.01\t-3\t305\t0.05\t0.006\t0.15\t-3\t305\t0.05\t0.006\t-0.15\t0\t0\t0\t0\n";

const GRF_FRAGMENTS: &[&str] = &[
    "\t",
    "\n",
    "_vx",
    "_px",
    "_py",
    "_mz",
    "ground_force_",
    "chair_",
    "f1_1",
    "_r",
    "nan",
    "1e999",
    "-",
    "0",
    "12",
    ".",
    "endheader\n",
];

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn grf_reader_on_generated_files(text in grf_file()) {
        grf(text);
    }

    #[test]
    fn grf_reader_on_an_edited_file(text in mutated(VALID_GRF, GRF_FRAGMENTS)) {
        grf(text);
    }

    #[test]
    fn grf_reader_on_any_text(text in "\\PC{0,200}") {
        grf(text);
    }
}

// ---- muscle tables -----------------------------------------------------------------------------

/// A JSON value to put somewhere in a table.
fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::{json, Value};
    prop_oneof![
        4 => edge_number().prop_map(|v| serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)),
        1 => any::<i64>().prop_map(|i| json!(i)),
        1 => (-3i64..30).prop_map(|i| json!(i)),
        1 => prop::sample::select(WORDS).prop_map(|w| json!(w)),
        1 => Just(Value::Null),
        1 => any::<bool>().prop_map(|b| json!(b)),
        1 => Just(json!([])),
        1 => Just(json!({})),
        1 => Just(json!([1.0, 2.0, 3.0])),
        1 => Just(json!({"hip": 0.0, "knee": 0.0, "ankle": 0.0})),
    ]
}

/// Edits of the embedded table's JSON tree: a value replaced, a key removed or added, an array
/// element removed; `path` choices walk down from the top.
fn table_edit() -> impl Strategy<Value = String> {
    let base: serde_json::Value =
        serde_json::from_str(sitstand::muscle::table::EMBEDDED_DEFAULT_JSON).unwrap();
    let edit = (
        prop::collection::vec(any::<prop::sample::Index>(), 1..8),
        0..4u8,
        json_value(),
    );
    prop::collection::vec(edit, 1..4).prop_map(move |edits| {
        let mut doc = base.clone();
        for (path, kind, value) in edits {
            edit_at(&mut doc, &path, kind, value);
        }
        serde_json::to_string_pretty(&doc).unwrap()
    })
}

fn edit_at(
    node: &mut serde_json::Value,
    path: &[prop::sample::Index],
    kind: u8,
    value: serde_json::Value,
) {
    use serde_json::Value;
    let Some((step, rest)) = path.split_first() else {
        *node = value;
        return;
    };
    let descend = !rest.is_empty();
    match node {
        Value::Object(map) if !map.is_empty() => {
            let key = map.keys().nth(step.index(map.len())).unwrap().clone();
            let child_is_container = matches!(map[&key], Value::Object(_) | Value::Array(_));
            if descend && child_is_container {
                edit_at(map.get_mut(&key).unwrap(), rest, kind, value);
            } else {
                match kind {
                    0 => {
                        map.remove(&key);
                    }
                    1 => {
                        map.insert(format!("{key}_x"), value);
                    }
                    _ => {
                        map.insert(key, value);
                    }
                }
            }
        }
        Value::Array(items) if !items.is_empty() => {
            let i = step.index(items.len());
            let child_is_container = matches!(items[i], Value::Object(_) | Value::Array(_));
            if descend && child_is_container {
                edit_at(&mut items[i], rest, kind, value);
            } else {
                match kind {
                    0 => {
                        items.remove(i);
                    }
                    1 => items.push(value),
                    _ => items[i] = value,
                }
            }
        }
        leaf => *leaf = value,
    }
}

const JSON_FRAGMENTS: &[&str] = &[
    "{", "}", "[", "]", ",", ":", "\"", "null", "1e999", "-", "0", "NaN", "\\u0000", " ", "\n",
];

proptest! {
    // Each case reads a 60 kB table.
    #![proptest_config(config(CASES / 2))]

    #[test]
    fn muscle_table_loader_on_edited_tables(text in table_edit()) {
        muscle_table(text);
    }

    #[test]
    fn muscle_table_loader_on_an_edited_text(
        text in mutated(sitstand::muscle::table::EMBEDDED_DEFAULT_JSON, JSON_FRAGMENTS)
    ) {
        muscle_table(text);
    }

    #[test]
    fn muscle_table_loader_on_any_text(text in "\\PC{0,200}") {
        muscle_table(text);
    }
}

/// The valid bases really are valid: the mutations start from accepted inputs.
#[test]
fn the_fuzzing_bases_are_accepted() {
    sitstand::config::Scenario::from_overrides_str("", "empty").unwrap();
    sitstand::interop::sto::StoTable::parse(VALID_MOTION).unwrap();
    let (t, l) = sitstand::interop::sto::StoTable::parse_with_layout(VALID_GRF).unwrap();
    let g = sitstand::interop::grf::ground_reactions(&t, &l).unwrap();
    assert_eq!(g.plates.len(), 3);
    assert!(g.plates[2].empty);
    // The cargo-fuzz target's seeds are force files it reads.
    let seeds = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/seeds/grf_file");
    let mut n = 0;
    for e in std::fs::read_dir(&seeds).unwrap() {
        let path = e.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let (t, l) = sitstand::interop::sto::StoTable::parse_with_layout(&text).unwrap();
        sitstand::interop::grf::ground_reactions(&t, &l)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        fuzz_properties::grf(&text);
        n += 1;
    }
    assert!(n >= 5, "{n} seeds");
    sitstand::muscle::table::MuscleTable::from_json_str(
        "embedded",
        sitstand::muscle::table::EMBEDDED_DEFAULT_JSON,
    )
    .unwrap();
    assert!(default_leaves().len() > 100);
}
