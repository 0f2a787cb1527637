//! The temporary folders of commits that exist now (staging folders, old sets, probes), so that
//! a shell ending the process on a signal can tell whether that would leave one behind
//! ([`exit_if_idle`]).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// Temporary folders (staging, old sets, probes) that exist now.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
static SERIAL: AtomicU64 = AtomicU64::new(0);

pub(super) fn next_serial() -> u64 {
    SERIAL.fetch_add(1, Ordering::Relaxed)
}

fn live() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|p| p.into_inner())
}

/// A registered temporary folder: removed (with its content) and unregistered when dropped.
#[derive(Debug)]
pub struct Live {
    path: PathBuf,
    keep: bool,
}

impl Live {
    /// Registers `path` (before it is created).
    pub fn register(path: PathBuf) -> Live {
        live().push(path.clone());
        Live { path, keep: false }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Unregisters without removing (the folder became the destination).
    pub(super) fn release(mut self) {
        self.keep = true;
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        if !self.keep {
            let _ = std::fs::remove_dir_all(&self.path);
        }
        let mut l = live();
        if let Some(i) = l.iter().position(|p| p == &self.path) {
            l.swap_remove(i);
        }
    }
}

/// Ends the process with `code`, after printing `message` to standard error, when no temporary
/// folder of a commit exists (keeping any from being created meanwhile); returns when one exists:
/// the run then stops at its next check of the cancellation flag and removes its own. For a
/// shell's signal handler.
pub fn exit_if_idle(code: i32, message: &str) {
    let l = live();
    if l.is_empty() {
        eprintln!("{message}");
        let _ = std::io::stderr().flush();
        std::process::exit(code);
    }
    drop(l);
}
