//! Output bytes are a contract: a fixed set of runs of every file-writing command, each output
//! file's SHA-256 compared with the committed digests in `tests/golden/digests.txt`.
//!
//! A refactor must leave every digest unchanged. A change that means to alter an output
//! re-blesses the digests and says so in its commit:
//!
//!     SITSTAND_BLESS=1 cargo test --release -p sitstand-cli --test golden
//!
//! The diff of `digests.txt` then shows exactly which files changed.

mod common;
use common::*;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

const DIGESTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/digests.txt");

/// Every regular file under `dir`, relative path → SHA-256 (hex).
fn digests(dir: &Path, prefix: &str, out: &mut BTreeMap<String, String>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let key = format!("{prefix}/{name}");
        if path.is_dir() {
            digests(&path, &key, out);
        } else {
            let bytes = std::fs::read(&path).unwrap();
            out.insert(key, format!("{:x}", Sha256::digest(&bytes)));
        }
    }
}

/// The fixed runs; each writes into its own folder under `root`.
fn run_all(root: &Path) -> BTreeMap<String, String> {
    // A sensitivity run, then reproduce into the same folder: the report reads its results.
    ok_in(
        root,
        &[
            "sensitivity",
            "--trials",
            "3",
            "--seed",
            "7",
            "--quiet",
            "--out",
            "reproduce",
        ],
    );
    ok_in(root, &["reproduce", "--out", "reproduce"]);
    ok_in(
        root,
        &[
            "movement",
            "--hip-x-cm",
            "14",
            "--trunk-deg",
            "11",
            "--out",
            "movement_j1",
        ],
    );
    ok_in(
        root,
        &[
            "movement",
            "--hip-x-cm",
            "24",
            "--trunk-deg",
            "40",
            "--objective",
            "stress-squared",
            "--out",
            "movement_j2",
        ],
    );
    ok_in(
        root,
        &[
            "sweep",
            "--param",
            "movement.duration_s=1:2:0.5",
            "--trials",
            "2",
            "--quiet",
            "--out",
            "sweep",
        ],
    );
    ok_in(
        root,
        &[
            "sweep",
            "--param",
            "chair.seat_height_m=0.4:0.45:0.05",
            "--param",
            "body.mass_kg=60:70:10",
            "--quiet",
            "--out",
            "sweep2",
        ],
    );
    ok_in(
        root,
        &[
            "advise",
            "--height-m",
            "1.6",
            "--mass-kg",
            "60",
            "--max-hip-flexion-deg",
            "100",
            "--trials",
            "3",
            "--out",
            "advise",
        ],
    );
    ok_in(
        root,
        &[
            "export-opensim",
            "--hip-x-cm",
            "16",
            "--trunk-deg",
            "17",
            "--time-step-s",
            "0.01",
            "--out",
            "export",
        ],
    );
    ok_in(
        root,
        &[
            "analyze",
            "--motion",
            "export/motion.mot",
            "--out",
            "analyze",
        ],
    );
    let mut out = BTreeMap::new();
    for name in [
        "reproduce",
        "movement_j1",
        "movement_j2",
        "sweep",
        "sweep2",
        "advise",
        "export",
        "analyze",
    ] {
        digests(&root.join(name), name, &mut out);
    }
    out
}

fn format(digests: &BTreeMap<String, String>) -> String {
    digests.iter().map(|(k, v)| format!("{v}  {k}\n")).collect()
}

#[test]
fn every_output_file_matches_its_committed_digest() {
    let tmp = tempfile::tempdir().unwrap();
    let now = format(&run_all(tmp.path()));
    if std::env::var("SITSTAND_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(Path::new(DIGESTS).parent().unwrap()).unwrap();
        std::fs::write(DIGESTS, &now).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(DIGESTS)
        .expect("tests/golden/digests.txt exists (bless it with SITSTAND_BLESS=1)");
    if committed != now {
        let parse = |s: &str| -> BTreeMap<String, String> {
            s.lines()
                .filter_map(|l| l.split_once("  "))
                .map(|(d, k)| (k.to_string(), d.to_string()))
                .collect()
        };
        let (a, b) = (parse(&committed), parse(&now));
        let mut diff = Vec::new();
        for k in a
            .keys()
            .chain(b.keys())
            .collect::<std::collections::BTreeSet<_>>()
        {
            if a.get(k) != b.get(k) {
                diff.push(format!(
                    "{k}: committed {} now {}",
                    a.get(k).map_or("(absent)", |s| s.as_str()),
                    b.get(k).map_or("(absent)", |s| s.as_str())
                ));
            }
        }
        panic!(
            "{} output file(s) changed (re-bless with SITSTAND_BLESS=1 only if meant):\n{}",
            diff.len(),
            diff.join("\n")
        );
    }
}
