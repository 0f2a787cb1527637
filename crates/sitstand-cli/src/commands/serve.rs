//! `sitstand serve`: the local web application (crates/sitstand-serve; docs/serve.md).

use std::time::Duration;

use sitstand_serve::{Limits, ServeConfig};

use crate::args::ServeArgs;
use crate::common::{set_threads, Failure, Result};

pub fn run(a: ServeArgs) -> Result<()> {
    set_threads(a.threads.threads)?;
    let defaults = Limits::default();
    if !(a.time_limit_s.is_finite() && a.time_limit_s > 0.0 && a.time_limit_s <= 3600.0) {
        return Err(Failure::Input(format!(
            "--time-limit-s {} is out of range; allowed: (0, 3600]",
            a.time_limit_s
        )));
    }
    if !(a.max_upload_mb.is_finite() && a.max_upload_mb > 0.0 && a.max_upload_mb <= 1024.0) {
        return Err(Failure::Input(format!(
            "--max-upload-mb {} is out of range; allowed: (0, 1024]",
            a.max_upload_mb
        )));
    }
    if !(a.max_keypoints_mb.is_finite() && a.max_keypoints_mb > 0.0 && a.max_keypoints_mb <= 1024.0)
    {
        return Err(Failure::Input(format!(
            "--max-keypoints-mb {} is out of range; allowed: (0, 1024]",
            a.max_keypoints_mb
        )));
    }
    if !(a.cache_mb.is_finite() && (0.0..=65536.0).contains(&a.cache_mb)) {
        return Err(Failure::Input(format!(
            "--cache-mb {} is out of range; allowed: [0, 65536]",
            a.cache_mb
        )));
    }
    let workers = a
        .workers
        .unwrap_or(a.threads.threads.unwrap_or(defaults.workers));
    if workers == 0 || workers > 1024 {
        return Err(Failure::Input(format!(
            "--workers {workers} is out of range; allowed: 1..=1024"
        )));
    }
    let env = std::env::var(sitstand_serve::pose::ENV).ok();
    let exe = std::env::current_exe().ok();
    let pose = sitstand_serve::pose::PoseAssets::locate(
        a.pose_assets.as_deref(),
        env.as_deref(),
        exe.as_deref(),
    )
    .map_err(|e| Failure::Input(e.to_string()))?;
    let config = ServeConfig {
        bind: a.bind,
        port: a.port,
        limits: Limits {
            workers,
            queue: a.queue,
            time_limit: Duration::from_secs_f64(a.time_limit_s),
            max_upload_bytes: (a.max_upload_mb * 1024.0 * 1024.0) as usize,
            cache_bytes: (a.cache_mb * 1024.0 * 1024.0) as usize,
            max_keypoints_bytes: (a.max_keypoints_mb * 1024.0 * 1024.0) as usize,
            ..defaults
        },
        pose,
    };
    sitstand_serve::run(&config).map_err(|e| match e {
        sitstand_serve::ServeError::Limits(m) => Failure::Input(m),
        other => Failure::Runtime(other.to_string()),
    })
}
