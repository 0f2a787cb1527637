//! What the command-line tests share: running the binary, reading what it printed and wrote.
//! (Each test file is its own crate and uses a part of this.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `sitstand ARGS…` in the current folder.
pub fn sitstand(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// `sitstand ARGS…`, which must succeed.
pub fn ok(args: &[&str]) -> Output {
    let o = sitstand(args);
    assert!(
        o.status.success(),
        "sitstand {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

pub fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

pub fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// A path as an argument.
pub fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// The recordings OpenSim wrote (tests/fixtures/recordings, from tests/opensim/make_recordings.py).
pub fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/recordings")
}

pub fn fixture(name: &str) -> PathBuf {
    fixtures().join(name)
}

/// `sitstand ARGS…` in `dir` (paths relative to it stay so in what it writes).
pub fn sitstand_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sitstand"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("the binary runs")
}

/// `sitstand ARGS…` in `dir`, which must succeed.
pub fn ok_in(dir: &Path, args: &[&str]) {
    let o = sitstand_in(dir, args);
    assert!(
        o.status.success(),
        "sitstand {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&o.stderr)
    );
}
