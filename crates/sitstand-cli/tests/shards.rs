//! A sensitivity run or a sweep's trials split into shards (`--trials-range START..STOP`) and
//! merged (`merge-sensitivity`, `merge-sweep`) give exactly the single run's files, byte for
//! byte; shards of different runs, gaps and overlaps are refused with exit code 2.

mod common;
use common::*;

use std::collections::BTreeMap;
use std::path::Path;

const SMALL: &str = "[postures]\nhip_x_step_cm = 4\ntrunk_step_deg = 4\n";

/// Exit code 2 with a message containing `expected`.
fn refused(dir: &Path, args: &[&str], expected: &str) {
    let o = sitstand_in(dir, args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(
        o.status.code(),
        Some(2),
        "sitstand {}: {err}",
        args.join(" ")
    );
    assert!(err.contains(expected), "sitstand {}: {err}", args.join(" "));
}

/// Every file under `dir` (recursively), relative path → bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(dir: &Path, prefix: &str, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let name = format!("{prefix}{}", p.file_name().unwrap().to_string_lossy());
            if p.is_dir() {
                walk(&p, &format!("{name}/"), out);
            } else {
                out.insert(name, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, "", &mut out);
    out
}

#[test]
fn merged_sensitivity_shards_are_the_single_run_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(d.join("small.toml"), SMALL).unwrap();
    let common = [
        "--config",
        "small.toml",
        "--trials",
        "37",
        "--seed",
        "5",
        "--quiet",
    ];
    fn with<'a>(common: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        [common, extra].concat()
    }
    let with = |extra: &[&'static str]| with(&common, extra);
    ok_in(
        d,
        &[&["sensitivity"][..], &with(&["--out", "single"])].concat(),
    );
    // Uneven shards, not at chunk boundaries, one of a single trial.
    for (range, out) in [("0..10", "s0"), ("10..11", "s1"), ("11..37", "s2")] {
        ok_in(
            d,
            &[
                &["sensitivity"][..],
                &with(&["--trials-range", range, "--out", out]),
            ]
            .concat(),
        );
        assert_eq!(
            files(&d.join(out)).keys().collect::<Vec<_>>(),
            ["manifest.json", "sensitivity_shard.json"]
        );
    }
    // In any order, directories or shard files.
    ok_in(
        d,
        &[
            "merge-sensitivity",
            "s2",
            "s0/sensitivity_shard.json",
            "s1",
            "--out",
            "merged",
        ],
    );
    let (single, merged) = (files(&d.join("single")), files(&d.join("merged")));
    assert_eq!(
        single.keys().collect::<Vec<_>>(),
        merged.keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &single {
        assert!(&merged[name] == bytes, "{name} differs after the merge");
    }

    refused(
        d,
        &["merge-sensitivity", "s0", "s2", "--out", "gap"],
        "trials 10..11 are in no shard",
    );
    refused(
        d,
        &[
            "merge-sensitivity",
            "s0",
            "s1",
            "s1",
            "s2",
            "--out",
            "twice",
        ],
        "trials 10..11 are in more than one shard",
    );
    // A shard of another seed is of another run.
    ok_in(
        d,
        &[
            "sensitivity",
            "--config",
            "small.toml",
            "--trials",
            "37",
            "--seed",
            "6",
            "--quiet",
            "--trials-range",
            "10..11",
            "--out",
            "other",
        ],
    );
    refused(
        d,
        &["merge-sensitivity", "s0", "other", "s2", "--out", "mixed"],
        "of another run",
    );
    refused(
        d,
        &[
            &["sensitivity"][..],
            &with(&["--trials-range", "30..40", "--out", "x"]),
        ]
        .concat(),
        "--trials-range: 30..40 reaches beyond the run's 37 trials",
    );
    refused(
        d,
        &[
            &["sensitivity"][..],
            &with(&["--trials-range", "5", "--out", "x"]),
        ]
        .concat(),
        "--trials-range: '5' is not START..STOP",
    );
    refused(
        d,
        &["merge-sensitivity", "nowhere", "--out", "x"],
        "cannot read shard",
    );
    // The merge checks --out first, as every command: a folder of another run (the shard of
    // seed 6) is replaced only with --overwrite, and then holds the single run's files.
    refused(
        d,
        &["merge-sensitivity", "s0", "s1", "s2", "--out", "other"],
        "give --overwrite to replace them",
    );
    ok_in(
        d,
        &[
            "merge-sensitivity",
            "s0",
            "s1",
            "s2",
            "--out",
            "other",
            "--overwrite",
        ],
    );
    assert!(
        files(&d.join("other")) == single,
        "overwritten merge differs"
    );
    for bad in ["gap", "twice", "mixed", "x"] {
        assert!(!d.join(bad).exists(), "{bad} written");
    }
}

#[test]
fn merged_sweep_shards_are_the_single_sweep_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(d.join("small.toml"), SMALL).unwrap();
    let args = |extra: &[&'static str]| -> Vec<&'static str> {
        [
            &[
                "sweep",
                "--config",
                "small.toml",
                "--param",
                "chair.seat_height_m=0.40:0.45:0.05",
                "--trials",
                "9",
                "--quiet",
            ][..],
            extra,
        ]
        .concat()
    };
    ok_in(d, &args(&["--out", "single"]));
    ok_in(d, &args(&["--trials-range", "4..9", "--out", "b"]));
    ok_in(d, &args(&["--trials-range", "0..4", "--out", "a"]));
    ok_in(d, &["merge-sweep", "b", "a", "--out", "merged"]);
    let (single, merged) = (files(&d.join("single")), files(&d.join("merged")));
    assert_eq!(
        single.keys().collect::<Vec<_>>(),
        merged.keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &single {
        assert!(&merged[name] == bytes, "{name} differs after the merge");
    }
    refused(
        d,
        &["merge-sweep", "a", "--out", "x"],
        "trials 4..9 are in no shard",
    );
    refused(
        d,
        &[
            "sweep",
            "--config",
            "small.toml",
            "--param",
            "chair.seat_height_m=0.40",
            "--trials-range",
            "0..4",
            "--out",
            "x",
        ],
        "--trials-range: a sweep's shards divide its trials",
    );
}
