//! The report is a pure function of results: it reads the library's typed results through the
//! front door (`sitstand::api`) and uses only the library's leaves (identifiers, body geometry
//! for stick figures, the paper's numbers) and file writers — nothing that solves (the study's
//! preparation and solver, static optimisation, contact force, the what-if search).

use std::path::{Path, PathBuf};

/// What the report may use of the library.
const ALLOWED: &[&str] = &[
    "sitstand::api",
    "sitstand::body",   // segment geometry for stick figures
    "sitstand::config", // Objective and other configuration types
    "sitstand::joint",  // joint identifiers
    "sitstand::muscle::Muscle",
    "sitstand::paper",                     // the paper's numbers, for comparison
    "sitstand::trajectory::CosineProfile", // the movement's time profile, for the animation
    "sitstand::output",                    // file writers of results
    "sitstand::whatif::output",
    "sitstand::interop::export",
    "sitstand::sensitivity::results::", // file names of a sensitivity run
    "sitstand::posture::seat_off_angles", // unit tests: stick figures of seat-off postures
];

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

#[test]
fn the_report_reads_results_and_solves_nothing() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rs_files(&src, &mut files);
    let mut seen = 0;
    let mut bad = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            let mut rest = line;
            while let Some(i) = rest.find("sitstand::") {
                let path = &rest[i..];
                let before = rest[..i].chars().last();
                rest = &rest[i + "sitstand::".len()..];
                if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
                    continue;
                }
                seen += 1;
                if !ALLOWED.iter().any(|a| path.starts_with(a)) {
                    let end = path
                        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                        .unwrap_or(path.len());
                    bad.push(format!(
                        "{}:{}: {}",
                        f.strip_prefix(&src).unwrap().display(),
                        n + 1,
                        &path[..end]
                    ));
                }
            }
        }
    }
    assert!(seen > 10, "the scan finds the report's imports");
    assert!(
        bad.is_empty(),
        "the report reaches past the results:\n{}",
        bad.join("\n")
    );
}
