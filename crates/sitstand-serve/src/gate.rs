//! The gate every computation passes: a bounded number running at once (workers), a bounded
//! queue in front of them (more requests are answered busy at once), and a time limit per request
//! that raises the front door's cancel flag ([`sitstand::api::Control`]), so a long computation
//! stops at its next check and frees its worker.
//!
//! A computation holds its queue slot and its worker until it has really stopped — also when
//! the client went away (the request's future is dropped: the flag is raised, the computation
//! ends at its next check) — so the cores are never oversubscribed.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use sitstand::api::{self, Control};
use tokio::sync::Semaphore;

/// Why the gate did not give a result.
#[derive(Debug)]
pub enum Refused {
    /// Every worker busy and the queue full.
    Busy,
    /// The request's time limit passed (waiting or computing).
    TimeLimit(Duration),
    /// The front door's error.
    Failed(api::Error),
}

/// Counts requests admitted (running or waiting).
#[derive(Debug)]
pub struct Gate {
    admitted: Arc<AtomicUsize>,
    capacity: usize,
    workers: Arc<Semaphore>,
    time_limit: Duration,
}

/// A queue slot, released on drop.
struct Slot(Arc<AtomicUsize>);

impl Drop for Slot {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Raises the cancel flag when the request's future is dropped before the result came.
struct CancelOnDrop(Arc<AtomicBool>);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.store(true, Ordering::SeqCst);
    }
}

impl Gate {
    pub fn new(workers: usize, queue: usize, time_limit: Duration) -> Gate {
        Gate {
            admitted: Arc::new(AtomicUsize::new(0)),
            capacity: workers + queue,
            workers: Arc::new(Semaphore::new(workers)),
            time_limit,
        }
    }

    /// Requests admitted now (running or waiting).
    pub fn admitted(&self) -> usize {
        self.admitted.load(Ordering::SeqCst)
    }

    pub fn time_limit(&self) -> Duration {
        self.time_limit
    }

    /// Runs `job` on a blocking thread (its parallel work on rayon's pool) once a worker is
    /// free, under a [`Control`] whose flag is raised at the time limit.
    pub async fn run<T, F>(&self, job: F) -> Result<T, Refused>
    where
        T: Send + 'static,
        F: FnOnce(&Control) -> Result<T, api::Error> + Send + 'static,
    {
        if self.admitted.fetch_add(1, Ordering::SeqCst) >= self.capacity {
            self.admitted.fetch_sub(1, Ordering::SeqCst);
            return Err(Refused::Busy);
        }
        let slot = Slot(self.admitted.clone());
        let deadline = tokio::time::Instant::now() + self.time_limit;
        let permit =
            match tokio::time::timeout_at(deadline, self.workers.clone().acquire_owned()).await {
                Ok(Ok(p)) => p,
                Ok(Err(_)) => return Err(Refused::Busy),
                Err(_) => return Err(Refused::TimeLimit(self.time_limit)),
            };
        let flag = Arc::new(AtomicBool::new(false));
        let cancel = CancelOnDrop(flag.clone());
        let mut handle = tokio::task::spawn_blocking(move || {
            let (_slot, _permit) = (slot, permit);
            let control = Control::default().with_cancel(&flag);
            job(&control)
        });
        let outcome = tokio::select! {
            r = &mut handle => r,
            _ = tokio::time::sleep_until(deadline) => {
                cancel.0.store(true, Ordering::SeqCst);
                // Wait until it has stopped, so that its worker is free again.
                let _ = handle.await;
                return Err(Refused::TimeLimit(self.time_limit));
            }
        };
        drop(cancel);
        match outcome {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(api::Error::Cancelled)) => Err(Refused::TimeLimit(self.time_limit)),
            Ok(Err(e)) => Err(Refused::Failed(e)),
            Err(join) => Err(Refused::Failed(api::Error::Runtime(format!(
                "the computation failed: {join}"
            )))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn a_full_queue_answers_busy_and_frees_its_slots() {
        let gate = Arc::new(Gate::new(1, 1, Duration::from_secs(5)));
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let rx = Arc::new(std::sync::Mutex::new(rx));
        let mut running = Vec::new();
        for _ in 0..2 {
            let (g, rx) = (gate.clone(), rx.clone());
            running.push(tokio::spawn(async move {
                g.run(move |_| {
                    let _ = rx.lock().unwrap().recv();
                    Ok(1)
                })
                .await
            }));
        }
        while gate.admitted() < 2 {
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
        assert!(matches!(gate.run(|_| Ok(0)).await, Err(Refused::Busy)));
        tx.send(()).unwrap();
        tx.send(()).unwrap();
        for r in running {
            assert_eq!(r.await.unwrap().unwrap(), 1);
        }
        assert_eq!(gate.admitted(), 0);
        assert_eq!(gate.run(|_| Ok(2)).await.unwrap(), 2);
    }

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn the_time_limit_raises_the_cancel_flag() {
        let gate = Gate::new(1, 0, Duration::from_millis(50));
        let r: Result<(), _> = gate
            .run(|control| loop {
                control.check()?;
                std::thread::sleep(Duration::from_millis(1));
            })
            .await;
        assert!(matches!(r, Err(Refused::TimeLimit(_))), "{r:?}");
        assert_eq!(gate.admitted(), 0, "the slot is free once it stopped");
    }

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn input_errors_pass_through() {
        let gate = Gate::new(1, 0, Duration::from_secs(1));
        let r: Result<(), _> = gate
            .run(|_| {
                Err(api::Error::Argument {
                    argument: "trials",
                    message: "x".into(),
                })
            })
            .await;
        assert!(matches!(r, Err(Refused::Failed(e)) if e.kind() == api::ErrorKind::Input));
    }
}
