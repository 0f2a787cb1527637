//! Long calls: the front door runs on its own thread without the GIL, while the calling thread
//! waits without the GIL too, waking ten times a second to let Python handle signals (Ctrl-C
//! raises `KeyboardInterrupt` here: the run's cancellation flag is raised, the run stops at its
//! next check and produces nothing) and to call the progress callback with the latest
//! `(done, total)`.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use sitstand::api::{self, Control};

use crate::errors::to_py;

/// How often the waiting thread looks at signals and progress.
const TICK: Duration = Duration::from_millis(100);

/// Runs `job` under a [`Control`] whose cancellation flag Ctrl-C (or an exception raised by
/// `progress`) sets, `progress(done, total)` being called from the calling thread.
pub fn run_long<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    job: impl FnOnce(&Control) -> Result<T, api::Error> + Send,
) -> PyResult<T> {
    let cancel = AtomicBool::new(false);
    let done = AtomicU64::new(0);
    let total = AtomicU64::new(0);
    std::thread::scope(|scope| {
        let (finished, mut wait) = mpsc::channel::<()>();
        let (cancel, done, total) = (&cancel, &done, &total);
        let worker = scope.spawn(move || {
            let report = |d: u64, t: u64| {
                total.store(t, Ordering::Relaxed);
                done.store(d, Ordering::Release);
            };
            let control = Control::default()
                .with_cancel(cancel)
                .with_progress(&report);
            let out = job(&control);
            let _ = finished.send(());
            out
        });
        let mut shown = (0, 0);
        let mut failure: Option<PyErr> = None;
        loop {
            // The receiver is `Send`, not `Sync`: it goes into the wait and comes back.
            let (back, over) = py.detach(move || {
                let over = wait.recv_timeout(TICK).is_ok();
                (wait, over)
            });
            wait = back;
            if failure.is_none() {
                if let Err(e) = py.check_signals() {
                    cancel.store(true, Ordering::SeqCst);
                    failure = Some(e);
                }
            }
            if let (None, Some(p)) = (&failure, progress) {
                let now = (done.load(Ordering::Acquire), total.load(Ordering::Relaxed));
                if now != shown && now.1 > 0 {
                    shown = now;
                    if let Err(e) = p.call1(now) {
                        cancel.store(true, Ordering::SeqCst);
                        failure = Some(e);
                    }
                }
            }
            if over {
                break;
            }
        }
        let out = py.detach(|| worker.join());
        if let Some(e) = failure {
            return Err(e);
        }
        match out {
            Ok(result) => result.map_err(to_py),
            Err(_) => Err(PyRuntimeError::new_err(
                "sitstand failed unexpectedly (a panic); please report it",
            )),
        }
    })
}
