//! Where a run's files go, checked before anything is computed.
//!
//! [`Destination::check`] decides, from the path alone and what is there now, whether a run may
//! write its result folder there:
//!
//! - the path must name a folder, existing or not: not a file or a device (`/dev/full`), not a
//!   path under a file, not the current folder or one of its ancestors (the folder is replaced
//!   as a whole), not a mount point (it cannot be replaced by a rename);
//! - no part of the path may be a symbolic link to nothing (a dangling link cannot be replaced by
//!   the result folder, nor created under);
//! - the folder that will hold the staging area (the destination's parent, or its nearest
//!   existing ancestor) and the destination itself when it exists must be writable: checked by
//!   creating and removing a probe folder, so that a read-only file system, missing permissions
//!   or a pseudo file system (`/proc`, `/sys`) are found before the run, not after it;
//! - an existing folder must be empty, or hold one sitstand run (a [`Manifest`] listing every
//!   file in it): the same run again or one the new run joins ([`RunId::may_follow`]), or any
//!   other run when the caller asks to overwrite. A folder holding files no manifest lists is
//!   never replaced, even when asked to overwrite.
//!
//! The same rules are checked again just before the folder is replaced
//! ([`super::Staging::commit`]).

use std::path::{Component, Path, PathBuf};

use super::run::{Manifest, RunId, MANIFEST};
use crate::input::{read_text, RESULT};

/// Why a run's files cannot be written where asked. [`OutputError::is_input`] tells the
/// caller's mistakes (the CLI's exit code 2) from failures while writing (exit code 1).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum OutputError {
    #[error("'{path}' is {kind}, not a folder")]
    NotAFolder { path: String, kind: &'static str },
    #[error("'{path}' is under '{file}', which is {kind}, not a folder")]
    UnderAFile {
        path: String,
        file: String,
        kind: &'static str,
    },
    #[error("'{path}' is a symbolic link to '{target}', which does not exist; name a folder, or create the link's target first")]
    DanglingLink { path: String, target: String },
    #[error("'{path}' is the current folder or contains it; the result folder is replaced as a whole, so name a folder inside it (e.g. '{}')", Path::new(path).join("results").display())]
    CurrentFolder { path: String },
    #[error("'{path}' is a mount point, which cannot be replaced as a whole; name a folder inside it (e.g. '{}')", Path::new(path).join("results").display())]
    MountPoint { path: String },
    #[error("cannot write into '{path}': {message}")]
    NotWritable { path: String, message: String },
    #[error("'{path}' holds another run's results ({existing})")]
    HoldsOtherRun { path: String, existing: String },
    #[error("'{path}' holds files that sitstand did not write there (e.g. {}); sitstand only replaces a folder of its own results: name another folder, or empty this one", examples.join(", "))]
    HoldsForeignFiles { path: String, examples: Vec<String> },
    #[error("cannot write the results to '{path}': {message}")]
    Write { path: String, message: String },
    #[error("cancelled before the results were written")]
    Cancelled,
}

impl OutputError {
    /// A mistake in the destination (exit code 2), not a failure while writing.
    pub fn is_input(&self) -> bool {
        !matches!(self, OutputError::Write { .. } | OutputError::Cancelled)
    }

    /// The folder holds another run, which overwriting would replace.
    pub fn needs_overwrite(&self) -> bool {
        matches!(self, OutputError::HoldsOtherRun { .. })
    }
}

/// What replacing the destination means.
#[derive(Debug, Clone, PartialEq)]
pub enum Existing {
    /// Nothing there (or an empty folder).
    Nothing,
    /// A run the new one may follow (the same run again, or one it joins).
    Follows(Manifest),
    /// Another run, replaced because the caller asked to overwrite it.
    Overwritten(Manifest),
}

/// A checked destination: where the run's folder goes, and what it replaces.
#[derive(Debug, Clone, PartialEq)]
pub struct Destination {
    /// The path as the caller gave it (for messages).
    pub shown: PathBuf,
    /// The absolute path, without `.` or `..`.
    pub path: PathBuf,
    pub run: RunId,
    pub overwrite: bool,
    pub existing: Existing,
}

fn shown(p: &Path) -> String {
    p.display().to_string()
}

/// The kind of a file that is not a folder, as messages name it.
fn kind(t: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_file() {
        "a file"
    } else {
        "not a folder"
    }
}

/// `path` made absolute, `.` dropped and `..` resolved against the canonical form of what exists.
fn absolute(path: &Path) -> Result<PathBuf, OutputError> {
    let joined = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .map_err(|e| OutputError::NotWritable {
                path: shown(path),
                message: format!("the current folder is not readable: {e}"),
            })?
            .join(path)
    };
    let mut out = PathBuf::new();
    for c in joined.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                // Resolve what exists so far (symbolic links included), then go up.
                if let Ok(canonical) = out.canonicalize() {
                    out = canonical;
                }
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    Ok(out)
}

/// Creates and removes a probe folder in `dir`: whether the run could write there.
fn probe(dir: &Path) -> Result<(), OutputError> {
    let guard = super::live::Live::register(dir.join(format!(
        ".sitstand-probe-{}-{}",
        std::process::id(),
        super::live::next_serial()
    )));
    std::fs::create_dir(guard.path()).map_err(|e| OutputError::NotWritable {
        path: shown(dir),
        message: e.to_string(),
    })?;
    drop(guard);
    Ok(())
}

/// Every file under `dir`, relative, `/`-separated, sorted; at most `limit` of them.
fn files_under(dir: &Path, limit: usize) -> std::io::Result<Vec<String>> {
    let mut out = Vec::new();
    let mut todo = vec![(dir.to_path_buf(), String::new())];
    while let Some((d, prefix)) = todo.pop() {
        let mut entries: Vec<_> = std::fs::read_dir(&d)?.collect::<Result<_, _>>()?;
        entries.sort_by_key(|e| e.file_name());
        for e in entries {
            let name = e.file_name().to_string_lossy().into_owned();
            let rel = if prefix.is_empty() {
                name
            } else {
                format!("{prefix}/{name}")
            };
            if e.file_type()?.is_dir() {
                todo.push((e.path(), rel));
            } else {
                out.push(rel);
                if out.len() >= limit {
                    return Ok(out);
                }
            }
        }
    }
    out.sort();
    Ok(out)
}

/// What an existing folder holds: nothing, or one run (its manifest); anything else is an error.
pub(super) fn inspect(dir: &Path, shown_as: &Path) -> Result<Option<Manifest>, OutputError> {
    let manifest = dir.join(MANIFEST);
    let read_error = |e: std::io::Error| OutputError::NotWritable {
        path: shown(shown_as),
        message: e.to_string(),
    };
    let mut entries = std::fs::read_dir(dir).map_err(read_error)?;
    if entries.next().is_none() {
        return Ok(None);
    }
    let parsed = read_text(&manifest, &RESULT)
        .ok()
        .and_then(|t| Manifest::parse(&t));
    let listed: std::collections::BTreeSet<&str> = parsed
        .as_ref()
        .map(|m| m.files.iter().map(|f| f.path.as_str()).collect())
        .unwrap_or_default();
    let limit = listed.len() + 4;
    let present = files_under(dir, limit).map_err(read_error)?;
    let foreign: Vec<String> = present
        .into_iter()
        .filter(|p| p != MANIFEST && !listed.contains(p.as_str()))
        .take(3)
        .map(|p| format!("'{p}'"))
        .collect();
    match parsed {
        Some(m) if foreign.is_empty() => Ok(Some(m)),
        _ => Err(OutputError::HoldsForeignFiles {
            path: shown(shown_as),
            examples: if foreign.is_empty() {
                vec![format!("'{MANIFEST}', which is not a sitstand manifest")]
            } else {
                foreign
            },
        }),
    }
}

/// Whether `run` may replace what `existing` holds (asked to `overwrite` or not).
pub(super) fn decide(
    found: Option<Manifest>,
    run: &RunId,
    overwrite: bool,
    shown_as: &Path,
) -> Result<Existing, OutputError> {
    match found {
        None => Ok(Existing::Nothing),
        Some(m) if run.may_follow(&m.run) => Ok(Existing::Follows(m)),
        Some(m) if overwrite => Ok(Existing::Overwritten(m)),
        Some(m) => Err(OutputError::HoldsOtherRun {
            path: shown(shown_as),
            existing: m.run.describe(),
        }),
    }
}

impl Destination {
    /// Checks that `run`'s result folder may be written at `dir` (see the module documentation);
    /// nothing is left behind (the probe folder is removed at once).
    ///
    /// ```
    /// use sitstand::api::{Destination, OutputError, RunId, Scenario};
    ///
    /// let run = RunId::new("reproduce", &Scenario::paper_default(), &());
    /// let e = Destination::check(std::path::Path::new("/dev/full"), &run, false).unwrap_err();
    /// assert_eq!(e, OutputError::NotAFolder { path: "/dev/full".into(), kind: "a character device" });
    /// assert!(e.is_input());
    /// let tmp = std::env::temp_dir().join(format!("sitstand-doc-destination-{}", std::process::id()));
    /// let d = Destination::check(&tmp.join("results"), &run, false)?;
    /// assert!(!tmp.exists()); // nothing was created
    /// # Ok::<(), OutputError>(())
    /// ```
    pub fn check(dir: &Path, run: &RunId, overwrite: bool) -> Result<Destination, OutputError> {
        let path = absolute(dir)?;
        let shown_as = dir.to_path_buf();
        // The nearest existing ancestor (or the destination itself) must be a folder.
        let mut existing_ancestor = None;
        for a in path.ancestors() {
            match std::fs::metadata(a) {
                Ok(m) if m.is_dir() => {
                    existing_ancestor = Some(a.to_path_buf());
                    break;
                }
                Ok(m) if a == path => {
                    return Err(OutputError::NotAFolder {
                        path: shown(&shown_as),
                        kind: kind(&m.file_type()),
                    })
                }
                Ok(m) => {
                    return Err(OutputError::UnderAFile {
                        path: shown(&shown_as),
                        file: shown(a),
                        kind: kind(&m.file_type()),
                    })
                }
                Err(e)
                    if matches!(
                        e.kind(),
                        std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
                    ) =>
                {
                    // A symbolic link to nothing: the folder cannot be put there (the commit's
                    // rename would fail after the work), so it is refused now.
                    if let Ok(target) = std::fs::read_link(a) {
                        return Err(OutputError::DanglingLink {
                            path: if a == path {
                                shown(&shown_as)
                            } else {
                                shown(a)
                            },
                            target: shown(&target),
                        });
                    }
                    continue;
                }
                Err(e) => {
                    return Err(OutputError::NotWritable {
                        path: shown(a),
                        message: e.to_string(),
                    })
                }
            }
        }
        let ancestor = existing_ancestor.ok_or_else(|| OutputError::NotWritable {
            path: shown(&shown_as),
            message: "no part of the path exists".into(),
        })?;
        let exists = ancestor == path;
        let existing = if exists {
            let canonical = path.canonicalize().map_err(|e| OutputError::NotWritable {
                path: shown(&shown_as),
                message: e.to_string(),
            })?;
            if let Ok(cwd) = std::env::current_dir().and_then(|c| c.canonicalize()) {
                if cwd.starts_with(&canonical) {
                    return Err(OutputError::CurrentFolder {
                        path: shown(&shown_as),
                    });
                }
            }
            let parent = canonical
                .parent()
                .ok_or_else(|| OutputError::CurrentFolder {
                    path: shown(&shown_as),
                })?
                .to_path_buf();
            if is_mount_point(&canonical, &parent) {
                return Err(OutputError::MountPoint {
                    path: shown(&shown_as),
                });
            }
            let found = inspect(&canonical, &shown_as)?;
            let existing = decide(found, run, overwrite, &shown_as)?;
            probe(&parent)?;
            probe(&canonical)?;
            existing
        } else {
            probe(&ancestor)?;
            Existing::Nothing
        };
        Ok(Destination {
            shown: shown_as,
            path,
            run: run.clone(),
            overwrite,
            existing,
        })
    }
}

#[cfg(unix)]
fn is_mount_point(dir: &Path, parent: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(dir), std::fs::metadata(parent)) {
        (Ok(d), Ok(p)) => d.dev() != p.dev() || d.ino() == p.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn is_mount_point(_dir: &Path, _parent: &Path) -> bool {
    false
}
