//! docs/outputs.md is the data dictionary of every output file (issue 13, point 8): every command
//! runs here, and every CSV column and every JSON field it writes must be listed there (and no
//! CSV column listed there may have disappeared).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const DOC: &str = include_str!("../../../docs/outputs.md");

const PLACEHOLDERS: [(&str, &str); 10] = [
    ("<muscle>", "(iliopsoas|gluteus_maximus|vastus|rectus_femoris|hamstrings|tibialis_anterior|soleus|gastrocnemius)"),
    ("<hip_muscle>", "(iliopsoas|gluteus_maximus|rectus_femoris|hamstrings)"),
    ("<objective>", "(activation_squared|stress_squared)"),
    ("<joint>", "(hip|knee|ankle)"),
    ("<angle>", "(hip_flexion|knee_flexion|ankle_dorsiflexion)"),
    ("<moment>", "(hip_extension|knee_extension|ankle_plantarflexion)"),
    ("<key>", "[a-z0-9_]+(\\.[a-z0-9_]+)+"),
    ("<quantity>", "[a-z_]+"),
    ("<coordinate>", "[a-z_]+"),
    ("<…>", ".+"),
];

/// A documented name as a regular expression (anchored).
fn pattern(name: &str) -> regex::Regex {
    let mut p = regex::escape(name);
    for (k, v) in PLACEHOLDERS {
        p = p.replace(&regex::escape(k), v);
    }
    // A trailing `[]` also matches an empty array (written without elements).
    let p = p
        .strip_suffix("\\[\\]")
        .map_or(p.clone(), |s| format!("{s}(\\[\\])?"));
    regex::Regex::new(&format!("^{p}$")).unwrap()
}

/// One documented name and whether it covers its sub-fields (a typed object such as {MeanSd},
/// or a `<…>` path).
struct Entry {
    name: String,
    re: regex::Regex,
    subtree: bool,
}

/// The documented names per file: `### `name`` sections, table rows whose first cell holds
/// backticked names (`.x` continues the previous name's parent).
fn documented() -> BTreeMap<String, Vec<Entry>> {
    let mut out: BTreeMap<String, Vec<Entry>> = BTreeMap::new();
    let mut file: Option<String> = None;
    for line in DOC.lines() {
        if let Some(h) = line.strip_prefix("### ") {
            file = h.split('`').nth(1).map(String::from);
            continue;
        }
        if line.starts_with("## ") {
            file = None;
        }
        let Some(f) = &file else { continue };
        let cells: Vec<&str> = line.split('|').collect();
        if cells.len() < 4 || !cells[1].trim_start().starts_with('`') {
            continue;
        }
        let typed = cells[2].contains('{');
        let mut last = String::new();
        for (i, token) in cells[1].split('`').enumerate() {
            if i % 2 == 0 || token.is_empty() {
                continue;
            }
            let name = match token.strip_prefix('.') {
                Some(rest) => match last.rsplit_once('.') {
                    Some((parent, _)) => format!("{parent}.{rest}"),
                    None => rest.to_string(),
                },
                None => token.to_string(),
            };
            last = name.clone();
            out.entry(f.clone()).or_default().push(Entry {
                re: pattern(&name),
                subtree: typed || name.ends_with("<…>"),
                name,
            });
        }
    }
    out
}

/// Every leaf path of a JSON value (`a.b`, arrays as `[]`, repeated `[]` collapsed).
fn leaves(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                leaves(x, &p, out);
            }
        }
        serde_json::Value::Array(a) if !a.is_empty() => {
            let p = if path.ends_with("[]") {
                path.to_string()
            } else {
                format!("{path}[]")
            };
            for x in a {
                leaves(x, &p, out);
            }
        }
        _ => out.push(path.to_string()),
    }
}

fn covered(entries: &[Entry], path: &str) -> bool {
    entries.iter().any(|e| {
        e.re.is_match(path)
            || (e.subtree
                && path
                    .match_indices('.')
                    .any(|(i, _)| e.re.is_match(&path[..i])))
    })
}

fn run(dir: &Path, args: &[&str]) {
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

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

#[test]
fn every_column_and_field_of_every_output_is_documented() {
    let doc = documented();
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for args in [
        &["reproduce", "--out", "reproduce"][..],
        &[
            "movement",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--out",
            "solvable",
        ],
        // Not solvable: the unmet-moment columns and worst_shortfall are filled.
        &[
            "movement",
            "--hip-x-cm",
            "18",
            "--trunk-deg",
            "67",
            "--out",
            "unsolvable",
        ],
        &[
            "sensitivity",
            "--trials",
            "2",
            "--quiet",
            "--out",
            "sensitivity",
        ],
        &[
            "sweep",
            "--param",
            "movement.duration_s=0.5:1.5:1",
            "--trials",
            "2",
            "--quiet",
            "--out",
            "sweep",
        ],
        &[
            "sweep",
            "--param",
            "chair.seat_height_m=0.55",
            "--quiet",
            "--out",
            "empty",
        ],
        &["advise", "--trials", "3", "--out", "advise"],
        &[
            "advise",
            "--max-hip-flexion-deg",
            "60",
            "--out",
            "impossible",
        ],
    ] {
        run(d, args);
    }
    let mut all = Vec::new();
    files(d, &mut all);
    let mut missing = Vec::new();
    let mut seen_csv: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for path in all {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let ext = path.extension().map(|e| e.to_string_lossy().into_owned());
        match ext.as_deref() {
            Some("csv") => {
                let entries = doc
                    .get(&name)
                    .unwrap_or_else(|| panic!("{name} is not in docs/outputs.md"));
                let mut r = csv::Reader::from_path(&path).unwrap();
                for col in r.headers().unwrap() {
                    // Swept keys (dotted) are the `<key>` columns.
                    if !covered(entries, col) {
                        missing.push(format!("{name}: column {col}"));
                    }
                    seen_csv
                        .entry(name.clone())
                        .or_default()
                        .push(col.to_string());
                }
            }
            Some("json") => {
                let entries = doc
                    .get(&name)
                    .unwrap_or_else(|| panic!("{name} is not in docs/outputs.md"));
                let v: serde_json::Value =
                    serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
                let mut l = Vec::new();
                leaves(&v, "", &mut l);
                l.sort();
                l.dedup();
                for p in l {
                    if !covered(entries, &p) {
                        missing.push(format!("{name}: field {p}"));
                    }
                }
            }
            _ => {}
        }
    }
    missing.sort();
    missing.dedup();
    assert!(
        missing.is_empty(),
        "not in docs/outputs.md:\n{}",
        missing.join("\n")
    );
    // And no documented CSV column has gone.
    for (file, entries) in &doc {
        let Some(cols) = seen_csv.get(file) else {
            continue;
        };
        for e in entries {
            assert!(
                cols.iter().any(|c| e.re.is_match(c)),
                "docs/outputs.md lists {file} column {} that no run wrote",
                e.name
            );
        }
    }
}
