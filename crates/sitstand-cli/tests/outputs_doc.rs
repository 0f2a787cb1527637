//! docs/outputs.md is the data dictionary of every output file (issue 13, point 8): every command
//! runs here, and every CSV column and every JSON field it writes must be listed there (and no
//! CSV column listed there may have disappeared).

mod common;
use common::*;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const DOC: &str = include_str!("../../../docs/outputs.md");

/// A placeholder of a documented name and what it stands for: a list of alternatives, or a
/// character class (one or more characters; `dotted`: two or more such words joined by dots).
#[derive(Clone)]
enum Part {
    Literal(String),
    OneOf(&'static [&'static str]),
    Word { dotted: bool },
    Anything,
}

const MUSCLES: &[&str] = &[
    "iliopsoas",
    "gluteus_maximus",
    "vastus",
    "rectus_femoris",
    "hamstrings",
    "tibialis_anterior",
    "soleus",
    "gastrocnemius",
];

const PLACEHOLDERS: [(&str, Part); 10] = [
    ("<muscle>", Part::OneOf(MUSCLES)),
    (
        "<hip_muscle>",
        Part::OneOf(&[
            "iliopsoas",
            "gluteus_maximus",
            "rectus_femoris",
            "hamstrings",
        ]),
    ),
    (
        "<objective>",
        Part::OneOf(&["activation_squared", "stress_squared"]),
    ),
    ("<joint>", Part::OneOf(&["hip", "knee", "ankle"])),
    (
        "<angle>",
        Part::OneOf(&["hip_flexion", "knee_flexion", "ankle_dorsiflexion"]),
    ),
    (
        "<moment>",
        Part::OneOf(&["hip_extension", "knee_extension", "ankle_plantarflexion"]),
    ),
    ("<key>", Part::Word { dotted: true }),
    ("<quantity>", Part::Word { dotted: false }),
    ("<coordinate>", Part::Word { dotted: false }),
    ("<…>", Part::Anything),
];

/// A documented name with its placeholders (`<muscle>`, `<key>`, …), matched whole; a trailing
/// `[]` also matches an empty array (written without elements). A hand-written matcher: the
/// `regex` crate would build with another feature set here than in the rest of the workspace, and
/// so twice (scripts/check_features.py).
struct Pattern {
    parts: Vec<Part>,
    /// The same name without its trailing `[]`.
    without_brackets: Option<Vec<Part>>,
}

fn parts(name: &str) -> Vec<Part> {
    let mut parts = Vec::new();
    let mut rest = name;
    'outer: while !rest.is_empty() {
        for (k, part) in &PLACEHOLDERS {
            if let Some(r) = rest.strip_prefix(k) {
                parts.push(part.clone());
                rest = r;
                continue 'outer;
            }
        }
        let c = rest.chars().next().unwrap();
        match parts.last_mut() {
            Some(Part::Literal(s)) => s.push(c),
            _ => parts.push(Part::Literal(c.to_string())),
        }
        rest = &rest[c.len_utf8()..];
    }
    parts
}

impl Pattern {
    fn new(name: &str) -> Pattern {
        Pattern {
            parts: parts(name),
            without_brackets: name.strip_suffix("[]").map(parts),
        }
    }

    fn is_match(&self, s: &str) -> bool {
        matches(&self.parts, s)
            || self
                .without_brackets
                .as_ref()
                .is_some_and(|p| matches(p, s))
    }
}

/// Backtracking match of `parts` against the whole of `s`.
fn matches(parts: &[Part], s: &str) -> bool {
    let Some((first, rest)) = parts.split_first() else {
        return s.is_empty();
    };
    match first {
        Part::Literal(l) => s.strip_prefix(l.as_str()).is_some_and(|t| matches(rest, t)),
        Part::OneOf(alts) => alts
            .iter()
            .any(|a| s.strip_prefix(a).is_some_and(|t| matches(rest, t))),
        Part::Word { dotted } => {
            let word = |c: char| {
                c.is_ascii_lowercase() || c == '_' || (*dotted && (c.is_ascii_digit() || c == '.'))
            };
            (1..=s.len()).filter(|&i| s.is_char_boundary(i)).any(|i| {
                let head = &s[..i];
                head.chars().all(word)
                    && (!dotted || (head.contains('.') && head.split('.').all(|w| !w.is_empty())))
                    && matches(rest, &s[i..])
            })
        }
        Part::Anything => (1..=s.len())
            .filter(|&i| s.is_char_boundary(i))
            .any(|i| matches(rest, &s[i..])),
    }
}

/// A documented name as a pattern (anchored).
fn pattern(name: &str) -> Pattern {
    Pattern::new(name)
}

/// One documented name and whether it covers its sub-fields (a typed object such as {MeanSd},
/// or a `<…>` path).
struct Entry {
    name: String,
    re: Pattern,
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

/// Whether a leaf path is documented: by its name, by a typed parent (`subtree`), or — for the
/// elements of an array of numbers (`a.b[]`) — by the array's name (`a.b`, type `[x, y]`).
fn covered(entries: &[Entry], path: &str) -> bool {
    let array = path.strip_suffix("[]");
    entries.iter().any(|e| {
        e.re.is_match(path)
            || array.is_some_and(|a| e.re.is_match(a))
            || (e.subtree
                && path
                    .match_indices('.')
                    .any(|(i, _)| e.re.is_match(&path[..i])))
    })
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
        ok_in(d, args);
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
