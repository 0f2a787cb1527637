//! # sitstand-serve
//!
//! `sitstand serve`: a local web application over the library's front door (`sitstand::api`)
//! for people who will not use a command line — a person's advice, the paper's study explored
//! live, a recording analysed — and the JSON API under `/api/` behind every page, described by
//! the OpenAPI document it serves (`/api/openapi.json`). docs/serve.md says how to run it for a
//! clinic.
//!
//! The server is a thin shell: each request's JSON becomes a front-door request
//! ([`inputs`]), the call runs under a [`sitstand::api::Control`] whose cancel flag a timer
//! raises at the request's time limit ([`gate`]), and the typed result goes back as JSON
//! ([`views`]: the same values the CLI writes, with the report crate's figures). Nothing is
//! stored on disk and no file-system path ever comes from a request: uploads arrive as text.
//!
//! Safe by default ([`Limits`]): loopback only unless told otherwise; request bodies limited in
//! size; a bounded number of computations at once (one per core) behind a bounded queue, the
//! rest answered `503` with `Retry-After`; a time limit per request; every bad input a `4xx`
//! with the message the CLI gives for it.

pub mod assets;
pub mod cache;
pub mod error;
pub mod gate;
pub mod inputs;
pub mod openapi;
pub mod pose;
pub mod routes;
pub mod views;

use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;

pub use routes::{router, AppState};

/// The server's limits (docs/serve.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Computations running at once (default: one per core).
    pub workers: usize,
    /// Requests waiting for a worker beyond those running; more are answered `503`.
    pub queue: usize,
    /// Time limit of one request, waiting included.
    pub time_limit: Duration,
    /// Largest JSON body of the advice and study requests, bytes.
    pub max_body_bytes: usize,
    /// Largest recording upload (motion and force files together, as JSON), bytes.
    pub max_upload_bytes: usize,
    /// Memory for cached answers to identical requests, bytes (0: no cache).
    pub cache_bytes: usize,
    /// Largest `POST /api/keypoints` body, bytes: [`inputs::MAX_KEYPOINT_FRAMES`] frames of 33
    /// points (see [`inputs::KEYPOINTS_BODY_BYTES`]).
    pub max_keypoints_bytes: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            workers: std::thread::available_parallelism().map_or(1, |n| n.get()),
            queue: 32,
            time_limit: Duration::from_secs(20),
            max_body_bytes: 64 * 1024,
            max_upload_bytes: 32 * 1024 * 1024,
            cache_bytes: 64 * 1024 * 1024,
            max_keypoints_bytes: inputs::KEYPOINTS_BODY_BYTES,
        }
    }
}

/// Where to listen and how.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeConfig {
    pub bind: IpAddr,
    pub port: u16,
    pub limits: Limits,
    /// Where the recording page's pose estimator is read from ([`pose`]).
    pub pose: pose::PoseAssets,
}

impl Default for ServeConfig {
    fn default() -> Self {
        ServeConfig {
            bind: IpAddr::from([127, 0, 0, 1]),
            port: 8080,
            limits: Limits::default(),
            pose: pose::PoseAssets::default(),
        }
    }
}

/// Why the server could not run.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: SocketAddr,
        source: std::io::Error,
    },
    #[error("{0}")]
    Limits(String),
    #[error("the server failed: {0}")]
    Io(#[from] std::io::Error),
}

impl ServeConfig {
    /// The limits checked: each must be positive.
    pub fn check(&self) -> Result<(), ServeError> {
        let l = &self.limits;
        for (name, v) in [
            ("workers", l.workers),
            ("max_body_bytes", l.max_body_bytes),
            ("max_upload_bytes", l.max_upload_bytes),
            ("max_keypoints_bytes", l.max_keypoints_bytes),
        ] {
            if v == 0 {
                return Err(ServeError::Limits(format!("{name} must be at least 1")));
            }
        }
        if l.time_limit.is_zero() {
            return Err(ServeError::Limits("the time limit must be positive".into()));
        }
        Ok(())
    }

    /// Whether the address is reachable from other machines (anything but loopback).
    pub fn is_exposed(&self) -> bool {
        !self.bind.is_loopback()
    }
}

/// Binds, calls `ready` with the address it listens on, and serves until `shutdown` completes
/// (requests in progress are finished first).
pub async fn serve_until(
    config: &ServeConfig,
    ready: impl FnOnce(SocketAddr),
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> Result<(), ServeError> {
    config.check()?;
    let addr = SocketAddr::new(config.bind, config.port);
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|source| ServeError::Bind { addr, source })?;
    let local = listener.local_addr()?;
    let state = Arc::new(AppState::new(config.limits).with_pose(config.pose.clone()));
    if config.limits.cache_bytes > 0 {
        tokio::spawn(routes::prewarm(state.clone()));
    }
    let app = router(state);
    ready(local);
    axum::serve(listener, app)
        .with_graceful_shutdown(shutdown)
        .await?;
    Ok(())
}

/// Runs the server on its own Tokio runtime until Ctrl-C (SIGINT) or SIGTERM, printing its URL
/// (and a warning when it listens beyond this machine) to standard error.
pub fn run(config: &ServeConfig) -> Result<(), ServeError> {
    config.check()?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let exposed = config.is_exposed();
    match &config.pose.dir {
        Some(d) => eprintln!(
            "sitstand serve: videos' pose estimator (@mediapipe/pose) from {} ({})",
            d.display(),
            config.pose.source
        ),
        None => eprintln!(
            "sitstand serve: no pose estimator for videos: {}; the recording page takes motion and keypoint files only (scripts/pose-assets.sh installs it; docs/video.md)",
            config.pose.source
        ),
    }
    let shutdown = {
        let _inside = runtime.enter();
        shutdown_signal()?
    };
    runtime.block_on(serve_until(
        config,
        |addr| {
            if exposed {
                eprintln!(
                    "sitstand: warning: listening on {addr}, reachable from other machines; \
                     sitstand has no log-in and no encryption: use it only on a network you trust \
                     (docs/serve.md)"
                );
            }
            let host = if addr.ip().is_unspecified() {
                "localhost".to_string()
            } else {
                match addr {
                    SocketAddr::V4(a) => a.ip().to_string(),
                    SocketAddr::V6(a) => format!("[{}]", a.ip()),
                }
            };
            println!(
                "sitstand serve: open http://{host}:{}/ (Ctrl-C stops)",
                addr.port()
            );
        },
        shutdown,
    ))?;
    eprintln!("sitstand serve: stopped");
    Ok(())
}

/// Ctrl-C (SIGINT) or SIGTERM, its handlers installed now (inside the runtime), before the
/// server prints its URL: a signal sent as soon as the URL is read then stops the server. (A
/// handler installed at the future's first poll left a window in which the signal took its
/// inherited disposition — ignored, for a server started as a background job of a script, so
/// the server never stopped.)
#[cfg(unix)]
fn shutdown_signal() -> std::io::Result<impl std::future::Future<Output = ()> + Send + 'static> {
    use tokio::signal::unix::{signal, SignalKind};
    let mut interrupt = signal(SignalKind::interrupt())?;
    let mut terminate = signal(SignalKind::terminate())?;
    Ok(async move {
        tokio::select! {
            _ = interrupt.recv() => {},
            _ = terminate.recv() => {},
        }
    })
}

#[cfg(not(unix))]
fn shutdown_signal() -> std::io::Result<impl std::future::Future<Output = ()> + Send + 'static> {
    Ok(async {
        let _ = tokio::signal::ctrl_c().await;
    })
}
