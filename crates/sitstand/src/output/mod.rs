//! Output files: assembled in memory, then written beside their destination and renamed into
//! place. A file is never left half-written: if anything fails while writing, no destination has
//! been touched; the renames that follow are atomic one by one (a failure among them — rare: the
//! directory became unwritable — is reported with the files already replaced).

mod tables;

pub use tables::{
    body_json, frames_csv, frames_table, movement_json, movements_csv, movements_table,
    muscles_json,
};

use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A set of files to write under one directory.
///
/// ```
/// use sitstand::api::OutputSet;
///
/// let mut files = OutputSet::new();
/// files.add("notes/a.txt", b"hello\n".to_vec());
/// files.add_json("b.json", &serde_json::json!({"x": 1}));
/// let dir = std::env::temp_dir().join(format!("sitstand-doc-output-{}", std::process::id()));
/// files.commit(&dir)?;
/// assert_eq!(std::fs::read_to_string(dir.join("b.json"))?, "{\n  \"x\": 1\n}\n");
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), std::io::Error>(())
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

    /// Writes every file under `dir` (created if missing): first all to hidden temporary files,
    /// then renamed into place. If writing fails, the temporaries are removed and no destination
    /// file has been touched.
    pub fn commit(&self, dir: &Path) -> io::Result<()> {
        std::fs::create_dir_all(dir)?;
        let tag = format!(".sitstand-partial-{}", std::process::id());
        let mut staged: Vec<(PathBuf, PathBuf)> = Vec::with_capacity(self.files.len());
        let result = (|| -> io::Result<()> {
            for (rel, bytes) in &self.files {
                let dest = dir.join(rel);
                if let Some(parent) = dest.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                let name = dest
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let tmp = dest.with_file_name(format!(".{name}{tag}"));
                let mut f = std::fs::File::create(&tmp)?;
                staged.push((tmp, dest));
                f.write_all(bytes)?;
                f.sync_all()?;
            }
            Ok(())
        })();
        if let Err(e) = result {
            for (tmp, _) in &staged {
                let _ = std::fs::remove_file(tmp);
            }
            return Err(e);
        }
        for (done, (tmp, dest)) in staged.iter().enumerate() {
            if let Err(e) = std::fs::rename(tmp, dest) {
                for (tmp, _) in &staged[done..] {
                    let _ = std::fs::remove_file(tmp);
                }
                let replaced: Vec<String> = staged[..done]
                    .iter()
                    .map(|(_, d)| d.display().to_string())
                    .collect();
                return Err(io::Error::new(
                    e.kind(),
                    format!(
                        "{e} while renaming into '{}' (already replaced: {})",
                        dest.display(),
                        if replaced.is_empty() {
                            "none".into()
                        } else {
                            replaced.join(", ")
                        }
                    ),
                ));
            }
        }
        Ok(())
    }
}

pub use crate::csv_format::{csv_bytes, num};
