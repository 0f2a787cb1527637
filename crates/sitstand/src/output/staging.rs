//! Writing a result folder so that, whatever happens, the destination holds either the old
//! complete set or the new complete set, and no temporary file is left.
//!
//! 1. A staging folder beside the destination, `.NAME.sitstand-staging-PID`, receives every file
//!    ([`Staging::add`]; callable from many threads), then `manifest.json`.
//! 2. The files reach the disk (`syncfs` on Linux, `sync` elsewhere), the rules of
//!    [`super::Destination::check`] are checked once more, and the cancellation flag: a run
//!    cancelled up to here removes its staging folder and leaves the destination untouched.
//! 3. One atomic step puts the new folder in place: `rename` when nothing is there, or an atomic
//!    exchange of the two folders (`renameat2(RENAME_EXCHANGE)` on Linux). Where the file system
//!    cannot exchange, the old folder is first renamed aside (`.NAME.sitstand-old-PID`) and the
//!    new one renamed in.
//! 4. The old folder, now at the staging name, is removed.
//!
//! Every temporary folder is registered while it exists ([`Live`]); a shell that ends the process
//! on a signal calls [`exit_if_idle`], which ends it only when none exists (otherwise the run
//! stops at its next check and removes its own). A process killed outright (`SIGKILL`, power
//! loss) cannot clean up: the next commit beside the same destination removes the temporaries of
//! processes that no longer run, first putting back an old folder renamed aside whose new one
//! never arrived.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use super::destination::{decide, inspect, Destination, OutputError};
use super::live::{next_serial, Live};
use super::run::{Manifest, ManifestFile, MANIFEST};
use crate::control::Control;

/// The result folder being written: files land in its staging folder until [`Staging::commit`].
#[derive(Debug)]
pub struct Staging {
    dest: Destination,
    dir: Live,
    files: Mutex<Vec<ManifestFile>>,
}

fn write_error(path: &Path, e: impl std::fmt::Display) -> OutputError {
    OutputError::Write {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn pid_of(name: &str) -> Option<u32> {
    name.rsplit('-').next()?.parse().ok()
}

#[cfg(unix)]
fn running(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    // 0 and negative values address process groups, not a process.
    if pid == 0 || pid > i32::MAX as u32 {
        return false;
    }
    // SAFETY: kill with signal 0 only checks whether the process exists.
    let r = unsafe { libc::kill(pid as libc::pid_t, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

#[cfg(not(unix))]
fn running(pid: u32) -> bool {
    pid == std::process::id()
}

/// Removes the temporaries beside `dest` left by processes that no longer run; an old folder
/// renamed aside whose destination is missing is put back first.
fn clean_stale(parent: &Path, name: &str, dest: &Path) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    let staging = format!(".{name}.sitstand-staging-");
    let old = format!(".{name}.sitstand-old-");
    let mut stale: Vec<(PathBuf, bool)> = Vec::new();
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        let is_old = n.starts_with(&old);
        let ours = is_old || n.starts_with(&staging) || n.starts_with(".sitstand-probe-");
        let pid = if n.starts_with(".sitstand-probe-") {
            n.trim_start_matches(".sitstand-probe-")
                .split('-')
                .next()
                .and_then(|p| p.parse().ok())
        } else {
            pid_of(&n)
        };
        if ours && pid.is_some_and(|p| !running(p)) {
            stale.push((e.path(), is_old));
        }
    }
    for (path, is_old) in stale {
        if is_old && !dest.exists() && std::fs::rename(&path, dest).is_ok() {
            continue;
        }
        let _ = std::fs::remove_dir_all(&path);
    }
}

#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> std::io::Result<bool> {
    use std::os::unix::ffi::OsStrExt;
    let c =
        |p: &Path| std::ffi::CString::new(p.as_os_str().as_bytes()).map_err(std::io::Error::other);
    let (a, b) = (c(a)?, c(b)?);
    // SAFETY: two valid NUL-terminated paths, relative to the current folder (they are absolute).
    let r = unsafe {
        libc::renameat2(
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    if r == 0 {
        return Ok(true);
    }
    let e = std::io::Error::last_os_error();
    match e.raw_os_error() {
        // The file system or the C library cannot exchange: fall back to two renames.
        Some(libc::EINVAL) | Some(libc::ENOSYS) | Some(libc::ENOTSUP) => Ok(false),
        _ => Err(e),
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_a: &Path, _b: &Path) -> std::io::Result<bool> {
    Ok(false)
}

fn sync_files(dir: &Path) {
    #[cfg(target_os = "linux")]
    {
        if let Ok(f) = std::fs::File::open(dir) {
            use std::os::unix::io::AsRawFd;
            // SAFETY: a valid open file descriptor.
            unsafe { libc::syncfs(f.as_raw_fd()) };
            return;
        }
    }
    #[cfg(unix)]
    // SAFETY: no arguments.
    unsafe {
        libc::sync()
    };
    let _ = dir;
}

fn sync_dir(dir: &Path) {
    if let Ok(f) = std::fs::File::open(dir) {
        let _ = f.sync_all();
    }
}

impl Staging {
    /// Starts writing `dest`'s folder: creates the destination's parent folders and the staging
    /// folder beside it (removing stale temporaries of earlier runs there first).
    pub fn begin(dest: &Destination) -> Result<Staging, OutputError> {
        let parent = dest
            .path
            .parent()
            .ok_or_else(|| OutputError::CurrentFolder {
                path: dest.shown.display().to_string(),
            })?
            .to_path_buf();
        let name = dest
            .path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let dir = Live::register(parent.join(format!(
            ".{name}.sitstand-staging-{}-{}",
            next_serial(),
            std::process::id()
        )));
        std::fs::create_dir_all(&parent).map_err(|e| write_error(&parent, e))?;
        clean_stale(&parent, &name, &dest.path);
        std::fs::create_dir(dir.path()).map_err(|e| write_error(&dest.shown, e))?;
        Ok(Staging {
            dest: dest.clone(),
            dir,
            files: Mutex::new(Vec::new()),
        })
    }

    /// Writes one file of the set at `relative` (`/`-separated; subfolders are created). Safe to
    /// call from many threads for different files.
    pub fn add(&self, relative: &Path, bytes: &[u8]) -> Result<(), OutputError> {
        let rel = relative_name(relative).ok_or_else(|| OutputError::Write {
            path: relative.display().to_string(),
            message: "not a relative path inside the result folder".into(),
        })?;
        if rel == MANIFEST {
            return Err(OutputError::Write {
                path: rel,
                message: "the manifest is written by the commit".into(),
            });
        }
        let path = self.dir.path().join(&rel);
        if let Some(p) = path.parent() {
            std::fs::create_dir_all(p).map_err(|e| write_error(&self.dest.shown.join(&rel), e))?;
        }
        std::fs::write(&path, bytes).map_err(|e| write_error(&self.dest.shown.join(&rel), e))?;
        self.files
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(ManifestFile::of(&rel, bytes));
        Ok(())
    }

    /// Writes the manifest and puts the folder in place (see the module documentation); when
    /// `control` is cancelled before that, nothing changes and [`OutputError::Cancelled`] is
    /// returned.
    pub fn commit(self, control: &Control) -> Result<Manifest, OutputError> {
        let files = std::mem::take(&mut *self.files.lock().unwrap_or_else(|p| p.into_inner()));
        let mut seen = std::collections::BTreeSet::new();
        for f in &files {
            if !seen.insert(f.path.as_str()) {
                return Err(OutputError::Write {
                    path: f.path.clone(),
                    message: "the file is in the set twice".into(),
                });
            }
        }
        let manifest = Manifest::new(&self.dest.run, files);
        std::fs::write(self.dir.path().join(MANIFEST), manifest.to_bytes())
            .map_err(|e| write_error(&self.dest.shown.join(MANIFEST), e))?;
        sync_files(self.dir.path());
        if control.is_cancelled() {
            return Err(OutputError::Cancelled);
        }
        let dest = &self.dest.path;
        let exists = dest.exists();
        if exists {
            // The rules again: the folder may have changed since the run was checked.
            let found = inspect(dest, &self.dest.shown)?;
            decide(found, &self.dest.run, self.dest.overwrite, &self.dest.shown)?;
        }
        let swap_error = |e: std::io::Error| write_error(&self.dest.shown, e);
        if !exists {
            std::fs::rename(self.dir.path(), dest).map_err(swap_error)?;
            self.dir.release();
        } else if exchange(self.dir.path(), dest).map_err(swap_error)? {
            // The staging name now holds the old folder; dropping `dir` removes it.
            drop(self.dir);
        } else {
            let aside = Live::register(dest.with_file_name(format!(
                ".{}.sitstand-old-{}-{}",
                dest.file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default(),
                next_serial(),
                std::process::id()
            )));
            std::fs::rename(dest, aside.path()).map_err(swap_error)?;
            if let Err(e) = std::fs::rename(self.dir.path(), dest) {
                let _ = std::fs::rename(aside.path(), dest);
                aside.release();
                return Err(swap_error(e));
            }
            self.dir.release();
            drop(aside);
        }
        if let Some(parent) = dest.parent() {
            sync_dir(parent);
        }
        Ok(manifest)
    }
}

/// `relative` as a `/`-separated name inside the folder, if it stays inside.
fn relative_name(relative: &Path) -> Option<String> {
    let mut parts = Vec::new();
    for c in relative.components() {
        match c {
            std::path::Component::Normal(s) => parts.push(s.to_str()?.to_string()),
            std::path::Component::CurDir => {}
            _ => return None,
        }
    }
    (!parts.is_empty()).then(|| parts.join("/"))
}
