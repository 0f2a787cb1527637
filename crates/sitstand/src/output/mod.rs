//! Output files: a command's complete set, assembled in memory ([`OutputSet`]) or streamed
//! ([`Staging`]), and written as one result folder under one policy (docs/reliability.md):
//!
//! - the destination is checked before anything is computed ([`Destination::check`]);
//! - a folder holds one run, named by its `manifest.json` ([`Manifest`]: the command, the
//!   scenario's digest, the request, every file with its SHA-256);
//! - a folder holding another run is replaced only when asked (`overwrite`), as a whole; one
//!   holding files sitstand did not write is never replaced;
//! - at any moment — an error, a cancellation, Ctrl-C, a kill — the destination holds the old
//!   complete set or the new complete set, and no temporary file is left
//!   ([`Staging::commit`]).

mod destination;
mod live;
mod run;
mod staging;
mod tables;
pub mod text;

pub use destination::{Destination, Existing, OutputError};
pub use live::{exit_if_idle, Live};
pub use run::{Manifest, ManifestFile, RunId, MANIFEST};
pub use staging::Staging;
pub use tables::{
    body_json, frames_csv, frames_table, movement_json, movements_csv, movements_table,
    muscles_json,
};

use std::path::{Path, PathBuf};

use crate::control::Control;

/// A set of files to write as one result folder.
///
/// ```
/// use sitstand::api::{OutputSet, RunId, Scenario};
///
/// let mut files = OutputSet::new();
/// files.add("notes/a.txt", b"hello\n".to_vec());
/// files.add_json("b.json", &serde_json::json!({"x": 1}));
/// let dir = std::env::temp_dir().join(format!("sitstand-doc-output-{}", std::process::id()));
/// let run = RunId::new("example", &Scenario::paper_default(), &());
/// files.write(&dir, &run, false)?;
/// assert_eq!(std::fs::read_to_string(dir.join("b.json")).unwrap(), "{\n  \"x\": 1\n}\n");
/// assert!(dir.join("manifest.json").exists());
/// // The same run again replaces the folder; another run is refused unless overwriting.
/// files.write(&dir, &run, false)?;
/// let other = RunId::new("example", &Scenario::paper_default(), &"other");
/// assert!(files.write(&dir, &other, false).unwrap_err().needs_overwrite());
/// files.write(&dir, &other, true)?;
/// # std::fs::remove_dir_all(&dir).unwrap();
/// # Ok::<(), sitstand::api::OutputError>(())
/// ```
#[derive(Debug, Default, Clone)]
pub struct OutputSet {
    files: Vec<(PathBuf, Vec<u8>)>,
}

impl OutputSet {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file at `relative` (may contain subdirectories).
    pub fn add(&mut self, relative: impl Into<PathBuf>, bytes: Vec<u8>) {
        self.files.push((relative.into(), bytes));
    }

    /// Adds `value` as pretty-printed JSON with a final newline.
    pub fn add_json<T: serde::Serialize>(&mut self, relative: impl Into<PathBuf>, value: &T) {
        let mut bytes = serde_json::to_vec_pretty(value).expect("output values serialise to JSON");
        bytes.push(b'\n');
        self.add(relative, bytes);
    }

    /// Relative paths, in the order added.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Bytes of a file, if present.
    pub fn get(&self, relative: &Path) -> Option<&[u8]> {
        self.files
            .iter()
            .find(|(p, _)| p == relative)
            .map(|(_, b)| b.as_slice())
    }

    /// The manifest `run` gives these files.
    pub fn manifest(&self, run: &RunId) -> Manifest {
        Manifest::new(
            run,
            self.files
                .iter()
                .map(|(p, b)| ManifestFile::of(&slashed(p), b))
                .collect(),
        )
    }

    /// The set as committed for `run`: these files and `manifest.json`.
    pub fn with_manifest(&self, run: &RunId) -> OutputSet {
        let mut all = self.clone();
        all.add(MANIFEST, self.manifest(run).to_bytes());
        all
    }

    /// Writes the set as `dest`'s result folder (see [`Staging::commit`]): the destination then
    /// holds these files and their manifest, or — after an error or a cancellation through
    /// `control`, checked before each file and before the folder is put in place — what it held
    /// before. Progress counts the files staged.
    pub fn commit(&self, dest: &Destination, control: &Control) -> Result<Manifest, OutputError> {
        let staging = Staging::begin(dest)?;
        let total = self.files.len() as u64;
        for (i, (rel, bytes)) in self.files.iter().enumerate() {
            if control.is_cancelled() {
                return Err(OutputError::Cancelled);
            }
            staging.add(rel, bytes)?;
            control.report(i as u64 + 1, total);
        }
        staging.commit(control)
    }

    /// [`Destination::check`] then [`OutputSet::commit`], for a caller that has computed the
    /// set already (e.g. the Python package's `.write(dir)`).
    pub fn write(&self, dir: &Path, run: &RunId, overwrite: bool) -> Result<Manifest, OutputError> {
        let dest = Destination::check(dir, run, overwrite)?;
        self.commit(&dest, &Control::default())
    }
}

fn slashed(p: &Path) -> String {
    p.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}

pub use crate::csv_format::{csv_bytes, dec, decimal, num};
