//! Run control for long calls (a study, a sensitivity analysis, a sweep, an advice search): a
//! cancellation flag, checked regularly, and an optional progress callback.
//!
//! The CLI sets the flag on Ctrl-C; the Python package maps KeyboardInterrupt to it; the web
//! server sets it when a request runs out of time. A cancelled call returns [`Cancelled`] and
//! writes nothing. Progress is reported from the calling thread as `(done, total)` in the call's
//! own unit (movements prepared and solved, trials, sweep points, search stages), with `done`
//! never decreasing.

use std::sync::atomic::{AtomicBool, Ordering};

/// The run was cancelled before it finished (e.g. Ctrl-C, or a time limit).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("cancelled before it finished")]
pub struct Cancelled;

/// A progress callback: `(done, total)`.
pub type Progress<'a> = &'a (dyn Fn(u64, u64) + Sync);

/// How a long call may be stopped and what it reports. `Control::default()` runs to the end
/// silently.
///
/// ```
/// use std::sync::atomic::{AtomicBool, Ordering};
/// use sitstand::control::{Cancelled, Control};
///
/// let stop = AtomicBool::new(false);
/// let seen = std::sync::Mutex::new(Vec::new());
/// let progress = |done: u64, total: u64| seen.lock().unwrap().push((done, total));
/// let control = Control::default().with_cancel(&stop).with_progress(&progress);
/// assert_eq!(control.check(), Ok(()));
/// control.report(1, 4);
/// control.without_progress().report(2, 4); // the part of a call that reports nothing itself
/// stop.store(true, Ordering::Relaxed);
/// assert!(control.is_cancelled());
/// assert_eq!(control.check(), Err(Cancelled));
/// assert_eq!(*seen.lock().unwrap(), vec![(1, 4)]);
/// ```
#[derive(Clone, Copy, Default)]
pub struct Control<'a> {
    cancel: Option<&'a AtomicBool>,
    progress: Option<Progress<'a>>,
}

impl std::fmt::Debug for Control<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Control")
            .field("cancel", &self.cancel)
            .field("progress", &self.progress.is_some())
            .finish()
    }
}

impl<'a> Control<'a> {
    /// Stops the call soon after `flag` becomes true.
    pub fn with_cancel(self, flag: &'a AtomicBool) -> Control<'a> {
        Control {
            cancel: Some(flag),
            ..self
        }
    }

    /// Calls `progress(done, total)` as the call advances.
    pub fn with_progress(self, progress: Progress<'a>) -> Control<'a> {
        Control {
            progress: Some(progress),
            ..self
        }
    }

    /// The same cancellation flag, without the progress callback (for a part of a larger call
    /// that reports its own progress).
    pub fn without_progress(&self) -> Control<'a> {
        Control {
            cancel: self.cancel,
            progress: None,
        }
    }

    /// Whether cancellation was asked for.
    #[inline]
    pub fn is_cancelled(&self) -> bool {
        self.cancel.is_some_and(|f| f.load(Ordering::Relaxed))
    }

    /// `Err(Cancelled)` once cancellation was asked for.
    #[inline]
    pub fn check(&self) -> Result<(), Cancelled> {
        if self.is_cancelled() {
            Err(Cancelled)
        } else {
            Ok(())
        }
    }

    /// Reports progress (does nothing without a callback).
    pub fn report(&self, done: u64, total: u64) {
        if let Some(p) = self.progress {
            p(done, total);
        }
    }
}
