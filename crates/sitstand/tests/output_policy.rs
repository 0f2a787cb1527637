//! The output policy (docs/reliability.md): a result folder holds one run, named by its
//! manifest; another run's folder is replaced only when asked, and as a whole; files sitstand
//! did not write are never replaced; a cancellation at any point of a commit leaves the old
//! complete folder and no temporary file; the temporaries of a killed process are cleaned by the
//! next commit beside them.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use sitstand::api::{Control, Destination, Existing, OutputError, OutputSet, RunId, Scenario};

fn run(tag: &str) -> RunId {
    RunId::new("test", &Scenario::paper_default(), &tag)
}

fn set(tag: &str, files: usize) -> OutputSet {
    let mut s = OutputSet::new();
    for i in 0..files {
        s.add(
            format!("sub{}/f{i}.txt", i % 3),
            format!("{tag} {i}\n").into_bytes(),
        );
    }
    s
}

/// Every file under `dir`, relative path → bytes.
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(dir: &Path, prefix: &str, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let e = e.unwrap();
            let name = format!("{prefix}{}", e.file_name().to_string_lossy());
            if e.file_type().unwrap().is_dir() {
                walk(&e.path(), &format!("{name}/"), out);
            } else {
                out.insert(name, std::fs::read(e.path()).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, "", &mut out);
    out
}

fn as_tree(s: &OutputSet) -> BTreeMap<String, Vec<u8>> {
    s.paths()
        .map(|p| (p.display().to_string(), s.get(p).unwrap().to_vec()))
        .collect()
}

/// Entries of `dir` that are sitstand's temporaries.
fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("sitstand-"))
        .collect()
}

#[test]
fn a_folder_holds_one_run_with_its_manifest() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a/b/results");
    let files = set("one", 7);
    let m = files.write(&out, &run("one"), false).unwrap();
    assert_eq!(tree(&out), as_tree(&files.with_manifest(&run("one"))));
    assert_eq!(m.files.len(), 7);
    assert_eq!(m.run.command, "test");
    // The manifest lists every file with its digest, sorted.
    let paths: Vec<&str> = m.files.iter().map(|f| f.path.as_str()).collect();
    let mut sorted = paths.clone();
    sorted.sort();
    assert_eq!(paths, sorted);
    assert!(temporaries(out.parent().unwrap()).is_empty());
}

#[test]
fn the_same_run_replaces_its_folder_and_another_needs_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    set("one", 5).write(&out, &run("one"), false).unwrap();
    // The same run again: replaced, and a file the new set no longer has is gone.
    set("one", 3).write(&out, &run("one"), false).unwrap();
    assert_eq!(
        tree(&out),
        as_tree(&set("one", 3).with_manifest(&run("one")))
    );
    // Another run: refused before anything is written, unless overwriting.
    let e = Destination::check(&out, &run("two"), false).unwrap_err();
    assert!(e.needs_overwrite() && e.is_input(), "{e}");
    assert!(e.to_string().contains("a `test` run"), "{e}");
    let d = Destination::check(&out, &run("two"), true).unwrap();
    assert!(matches!(d.existing, Existing::Overwritten(_)));
    set("two", 4).commit(&d, &Control::default()).unwrap();
    assert_eq!(
        tree(&out),
        as_tree(&set("two", 4).with_manifest(&run("two")))
    );
}

#[test]
fn a_run_joins_a_run_of_its_own_study() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let s = Scenario::paper_default();
    set("sens", 2)
        .write(&out, &RunId::new("sensitivity", &s, &3), false)
        .unwrap();
    let study = RunId::new("reproduce", &s, &()).joining("sensitivity");
    let d = Destination::check(&out, &study, false).unwrap();
    assert!(matches!(d.existing, Existing::Follows(_)));
    // …but not one of another study.
    let other = s.with_number("body.mass_kg", 60.0).unwrap();
    let e = Destination::check(
        &out,
        &RunId::new("reproduce", &other, &()).joining("sensitivity"),
        false,
    )
    .unwrap_err();
    assert!(e.needs_overwrite(), "{e}");
}

#[test]
fn files_sitstand_did_not_write_are_never_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("thesis.tex"), "mine").unwrap();
    for overwrite in [false, true] {
        let e = set("one", 1)
            .write(&out, &run("one"), overwrite)
            .unwrap_err();
        assert!(
            matches!(&e, OutputError::HoldsForeignFiles { examples, .. } if examples[0].contains("thesis.tex")),
            "{e}"
        );
    }
    // A run's folder with a file added beside it is not the run's any more.
    let out2 = dir.path().join("r2");
    set("one", 2).write(&out2, &run("one"), false).unwrap();
    std::fs::write(out2.join("sub0/notes.txt"), "mine").unwrap();
    let e = set("one", 2).write(&out2, &run("one"), true).unwrap_err();
    assert!(e.to_string().contains("sub0/notes.txt"), "{e}");
    assert_eq!(std::fs::read(out2.join("sub0/notes.txt")).unwrap(), b"mine");
}

#[test]
fn unusable_destinations_are_input_errors_found_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("file");
    std::fs::write(&file, "x").unwrap();
    let r = run("one");
    let cases: Vec<(std::path::PathBuf, &str)> = vec![
        (file.clone(), "is a file, not a folder"),
        (file.join("under"), "is under"),
        ("/dev/full".into(), "is a character device"),
        ("/sys/sitstand-test".into(), "cannot write into '/sys'"),
        ("/proc/sitstand-test".into(), "cannot write into '/proc'"),
    ];
    for (path, expected) in cases {
        let e = Destination::check(&path, &r, true).unwrap_err();
        assert!(e.is_input(), "{e}");
        assert!(e.to_string().contains(expected), "{}: {e}", path.display());
    }
    let e = Destination::check(Path::new("/"), &r, true).unwrap_err();
    assert!(matches!(e, OutputError::CurrentFolder { .. }), "{e}");
    // Nothing was left by the probes.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn a_cancellation_at_any_file_leaves_the_old_complete_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let old = set("old", 6);
    old.write(&out, &run("x"), false).unwrap();
    let before = tree(&out);
    let new = set("new", 9);
    for stop_after in 0..=9u64 {
        let stop = AtomicBool::new(false);
        let progress = |done: u64, _total: u64| {
            if done >= stop_after {
                stop.store(true, Ordering::SeqCst);
            }
        };
        if stop_after == 0 {
            stop.store(true, Ordering::SeqCst);
        }
        let d = Destination::check(&out, &run("x"), false).unwrap();
        let e = new
            .commit(
                &d,
                &Control::default()
                    .with_cancel(&stop)
                    .with_progress(&progress),
            )
            .unwrap_err();
        assert_eq!(e, OutputError::Cancelled);
        assert_eq!(tree(&out), before, "cancelled after {stop_after} files");
        assert!(
            temporaries(dir.path()).is_empty(),
            "{:?}",
            temporaries(dir.path())
        );
    }
    // Not cancelled: the new complete folder.
    let d = Destination::check(&out, &run("x"), false).unwrap();
    new.commit(&d, &Control::default()).unwrap();
    assert_eq!(tree(&out), as_tree(&new.with_manifest(&run("x"))));
}

#[test]
fn a_killed_commits_temporaries_are_cleaned_and_an_old_folder_put_back() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    set("old", 2).write(&out, &run("x"), false).unwrap();
    let old = tree(&out);
    // A process killed between its two renames (file systems without an atomic exchange): the
    // old folder aside, the destination missing, a staging folder half written. PID 999999999
    // is beyond any system's pid_max: not running.
    let aside = dir.path().join(".r.sitstand-old-0-999999999");
    std::fs::rename(&out, &aside).unwrap();
    let staging = dir.path().join(".r.sitstand-staging-0-999999999");
    std::fs::create_dir(&staging).unwrap();
    std::fs::write(staging.join("half"), "x").unwrap();
    std::fs::create_dir(dir.path().join(".sitstand-probe-999999999-0")).unwrap();
    // The next commit beside it puts the old folder back first (then replaces it by the same
    // run's new one) and removes the rest.
    let d = Destination::check(&out, &run("x"), false).unwrap();
    assert!(matches!(d.existing, Existing::Nothing));
    let e = set("new", 3).commit(&d, &Control::default());
    // The destination re-appeared between the check and the commit: re-checked, it holds the
    // same run, so it is replaced.
    e.unwrap();
    assert_ne!(tree(&out), old);
    assert_eq!(tree(&out), as_tree(&set("new", 3).with_manifest(&run("x"))));
    assert!(
        temporaries(dir.path()).is_empty(),
        "{:?}",
        temporaries(dir.path())
    );
}
