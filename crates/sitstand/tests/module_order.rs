//! Data flows one way (lib.rs): a module uses only modules earlier in the pipeline (or of its own
//! rank), and no modules import each other in a cycle — checked on the source itself. Every
//! `crate::a::b` and `super::x` path outside comments is an edge from the file's module to the
//! module it names.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The pipeline, earliest first; modules of one rank may use each other (without a cycle).
/// Keep in step with the crate documentation in lib.rs.
const ORDER: &[&[&str]] = &[
    // Shared leaves: identifiers, the paper's numbers, run control, how tables are written, how
    // input files are read.
    &[
        "joint",
        "muscle_id",
        "paper",
        "control",
        "csv_format",
        "table",
        "input",
    ],
    &["config"],
    &["body"],
    &["posture"],
    &["trajectory"],
    &["dynamics"],
    &["muscle", "optim"],
    &["contact"],
    &["study"],
    &["sensitivity", "whatif"],
    &["output", "interop"],
    &["recording"],
    &["api"],
];

/// Edges known to break the order, each with the change that removes it. An exception no longer
/// needed fails the test, so that it is deleted.
const EXCEPTIONS: &[(&str, &str, &str)] = &[];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rs_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rs_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// `src/a/b.rs` → ["a", "b"]; `src/a/mod.rs` → ["a"]; `src/lib.rs` → [].
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src()).unwrap();
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_str().unwrap().to_string())
        .collect();
    let last = parts.pop().unwrap();
    let stem = last.trim_end_matches(".rs");
    if stem != "mod" && stem != "lib" {
        parts.push(stem.to_string());
    }
    parts
}

fn ident_at(s: &str) -> Option<&str> {
    let end = s
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    (end > 0).then(|| &s[..end])
}

/// The code of a line without its comment.
fn code(line: &str) -> &str {
    let t = line.trim_start();
    if t.starts_with("//") {
        return "";
    }
    match line.find(" //") {
        Some(i) => &line[..i],
        None => line,
    }
}

/// The first two segments of a path (`a::b::C` → [a, b]).
fn segments(path: &str) -> Option<Vec<&str>> {
    let a = ident_at(path)?;
    let mut segs = vec![a];
    if let Some(b) = path[a.len()..].strip_prefix("::").and_then(ident_at) {
        segs.push(b);
    }
    Some(segs)
}

/// The items of a `{…}` group at the start of `s` (top-level commas only).
fn group_items(s: &str) -> Vec<&str> {
    let mut depth = 0;
    let mut start = 1;
    let mut items = Vec::new();
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    items.push(s[start..i].trim());
                    break;
                }
            }
            ',' if depth == 1 => {
                items.push(s[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    items
        .into_iter()
        .filter(|x| !x.is_empty() && *x != "self")
        .collect()
}

/// Paths after `prefix` (`crate::` or `super::`) in `code`, as (byte offset, first two segments);
/// a group `prefix{a::X, b}` gives one path per item.
fn paths_after<'a>(code: &'a str, prefix: &str) -> Vec<(usize, Vec<&'a str>)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = code[from..].find(prefix) {
        let at = from + i;
        let before = code[..at].chars().last();
        let after = &code[at + prefix.len()..];
        from = at + prefix.len();
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
            continue; // `sitstand_crate::`, or the second `super::` of `super::super::`
        }
        if after.starts_with('{') {
            for item in group_items(after) {
                out.extend(segments(item).map(|s| (at, s)));
            }
        } else if let Some(s) = segments(after) {
            out.push((at, s));
        }
    }
    out
}

struct Graph {
    modules: BTreeSet<Vec<String>>,
    /// (from module, to module, the file and line that make the edge).
    edges: Vec<(Vec<String>, Vec<String>, String)>,
}

fn graph() -> Graph {
    let mut files = Vec::new();
    rs_files(&src(), &mut files);
    files.sort();
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(f)).collect();
    // The longest module path a sequence of segments names.
    let resolve = |segs: &[String]| -> Vec<String> {
        (0..=segs.len())
            .rev()
            .map(|n| segs[..n].to_vec())
            .find(|p| modules.contains(p))
            .unwrap()
    };
    let mut edges = Vec::new();
    for f in &files {
        let from = module_of(f);
        let is_mod_file = f.ends_with("mod.rs") || f.ends_with("lib.rs");
        // `super` of a file `a/b.rs` is `a`; of `a/mod.rs` it is the crate root.
        let parent: Vec<String> = if is_mod_file {
            from[..from.len().saturating_sub(1)].to_vec()
        } else {
            from[..from.len() - 1].to_vec()
        };
        let text: String = std::fs::read_to_string(f)
            .unwrap()
            .lines()
            .map(|l| format!("{}\n", code(l)))
            .collect();
        let at = |offset: usize| {
            let line = text[..offset].matches('\n').count() + 1;
            format!("{}:{line}", f.strip_prefix(src()).unwrap().display())
        };
        for (offset, segs) in paths_after(&text, "crate::") {
            let segs: Vec<String> = segs.iter().map(|s| s.to_string()).collect();
            edges.push((from.clone(), resolve(&segs), at(offset)));
        }
        for (offset, segs) in paths_after(&text, "super::") {
            let mut p = parent.clone();
            p.push(segs[0].to_string());
            edges.push((from.clone(), resolve(&p), at(offset)));
        }
    }
    Graph { modules, edges }
}

fn rank(top: &str) -> usize {
    ORDER
        .iter()
        .position(|r| r.contains(&top))
        .unwrap_or_else(|| panic!("module `{top}` has no place in ORDER (tests/module_order.rs): add it where it belongs in the pipeline, and to lib.rs"))
}

#[test]
fn no_module_uses_one_later_in_the_pipeline() {
    let g = graph();
    let mut violations = Vec::new();
    let mut used_exceptions = BTreeSet::new();
    for (from, to, at) in &g.edges {
        let (Some(a), Some(b)) = (from.first(), to.first()) else {
            continue; // the crate root declares the modules
        };
        if a == b {
            continue;
        }
        if rank(b) > rank(a) {
            if let Some(e) = EXCEPTIONS.iter().find(|e| e.0 == a && e.1 == b) {
                used_exceptions.insert(e.0);
                continue;
            }
            violations.push(format!("{at}: `{a}` uses `{b}`, which comes later"));
        }
    }
    for top in g.modules.iter().filter_map(|m| m.first()) {
        rank(top);
    }
    assert!(violations.is_empty(), "{}", violations.join("\n"));
    for (a, b, why) in EXCEPTIONS {
        assert!(
            used_exceptions.contains(a),
            "the exception `{a}` → `{b}` ({why}) is no longer needed: delete it"
        );
    }
}

/// Strongly connected components of size > 1 (Tarjan).
fn cycles(
    nodes: &[Vec<String>],
    next: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
) -> Vec<Vec<Vec<String>>> {
    struct T<'a> {
        next: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        index: BTreeMap<Vec<String>, usize>,
        low: BTreeMap<Vec<String>, usize>,
        stack: Vec<Vec<String>>,
        on: BTreeSet<Vec<String>>,
        out: Vec<Vec<Vec<String>>>,
    }
    fn visit(t: &mut T, v: &Vec<String>) {
        let i = t.index.len();
        t.index.insert(v.clone(), i);
        t.low.insert(v.clone(), i);
        t.stack.push(v.clone());
        t.on.insert(v.clone());
        for w in t.next.get(v).cloned().unwrap_or_default() {
            if !t.index.contains_key(&w) {
                visit(t, &w);
                let l = t.low[&w].min(t.low[v]);
                t.low.insert(v.clone(), l);
            } else if t.on.contains(&w) {
                let l = t.index[&w].min(t.low[v]);
                t.low.insert(v.clone(), l);
            }
        }
        if t.low[v] == t.index[v] {
            let mut comp = Vec::new();
            loop {
                let w = t.stack.pop().unwrap();
                t.on.remove(&w);
                let done = &w == v;
                comp.push(w);
                if done {
                    break;
                }
            }
            if comp.len() > 1 {
                t.out.push(comp);
            }
        }
    }
    let mut t = T {
        next,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in nodes {
        if !t.index.contains_key(v) {
            visit(&mut t, v);
        }
    }
    t.out
}

#[test]
fn no_modules_import_each_other() {
    let g = graph();
    // A module and its own submodules are one unit (a `mod.rs` declares and re-exports them).
    let related = |a: &[String], b: &[String]| a.starts_with(b) || b.starts_with(a);
    let excepted = |a: &[String], b: &[String]| {
        EXCEPTIONS
            .iter()
            .any(|e| a.first().is_some_and(|x| x == e.0) && b.first().is_some_and(|x| x == e.1))
    };
    let mut files: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    let mut tops: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for (from, to, _) in &g.edges {
        if from.is_empty() || to.is_empty() || related(from, to) || excepted(from, to) {
            continue;
        }
        files.entry(from.clone()).or_default().insert(to.clone());
        tops.entry(from[..1].to_vec())
            .or_default()
            .insert(to[..1].to_vec());
    }
    let nodes: Vec<Vec<String>> = g.modules.iter().cloned().collect();
    let mut found: Vec<String> = cycles(&nodes, &files)
        .into_iter()
        .chain(cycles(&nodes, &tops))
        .map(|c| {
            c.iter()
                .map(|m| m.join("::"))
                .collect::<Vec<_>>()
                .join(" ↔ ")
        })
        .collect();
    found.sort();
    found.dedup();
    assert!(found.is_empty(), "import cycles: {}", found.join("; "));
}

#[test]
fn the_check_sees_edges() {
    // Guards the parser: known edges are found, comments are not code.
    let g = graph();
    let has = |a: &str, b: &str| {
        g.edges
            .iter()
            .any(|(f, t, _)| f.join("::") == a && t.join("::") == b)
    };
    assert!(has("study::solve", "optim"));
    assert!(has("whatif::summary", "whatif::advice"));
    assert!(has("api", "config"));
    assert!(!has("posture", "trajectory"), "a doc link is not an import");
    assert_eq!(code("    // crate::x"), "");
    assert_eq!(
        paths_after("use crate::study::solve::X;", "crate::"),
        vec![(4, vec!["study", "solve"])]
    );
    let grouped = paths_after("use super::{a::X, b, self};", "super::");
    assert_eq!(grouped, vec![(4, vec!["a", "X"]), (4, vec!["b"])]);
}
