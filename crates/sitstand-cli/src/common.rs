//! What every command shares: loading the scenario, thread setup, committing files, Ctrl-C and
//! progress, and failures with their exit codes (2 = bad input, 1 = run-time failure,
//! 130 = interrupted).

use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use indicatif::{ProgressBar, ProgressStyle};

use sitstand::api::{self, ErrorKind, OutputSet, Scenario};
use sitstand_report::ReportError;

/// Why a command failed.
#[derive(Debug)]
pub enum Failure {
    /// Bad input: configuration, arguments or input files. Exit code 2.
    Input(String),
    /// Something failed while running or writing. Exit code 1.
    Runtime(String),
    /// Interrupted by the user (Ctrl-C) before any output was written. Exit code 130.
    Interrupted,
}

impl Failure {
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::Input(_) => 2,
            Failure::Runtime(_) => 1,
            Failure::Interrupted => 130,
        }
    }
    pub fn message(&self) -> String {
        match self {
            Failure::Input(m) | Failure::Runtime(m) => m.clone(),
            Failure::Interrupted => "interrupted; no output was written".into(),
        }
    }
}

/// The command-line flag of a front-door request argument (`hip_x_cm` → `--hip-x-cm`).
fn flag(argument: &str) -> String {
    match argument {
        "objectives" => "--objective".into(),
        "shards" => "shards".into(),
        a => format!("--{}", a.replace('_', "-")),
    }
}

impl From<api::Error> for Failure {
    fn from(e: api::Error) -> Failure {
        let message = match &e {
            api::Error::OutOfRange {
                argument,
                value,
                allowed,
            } => format!(
                "{} {value} is out of range; allowed: {allowed}",
                flag(argument)
            ),
            api::Error::Argument { argument, message } => {
                format!("{}: {message}", flag(argument))
            }
            other => other.to_string(),
        };
        match e.kind() {
            ErrorKind::Input => Failure::Input(message),
            ErrorKind::Runtime => Failure::Runtime(message),
            ErrorKind::Cancelled => Failure::Interrupted,
        }
    }
}

impl From<ReportError> for Failure {
    fn from(e: ReportError) -> Failure {
        match e {
            // Values that cannot be written in OpenSim's format come from the input.
            ReportError::Export(_) => Failure::Input(e.to_string()),
            ReportError::Render(_) => Failure::Runtime(e.to_string()),
        }
    }
}

pub type Result<T> = std::result::Result<T, Failure>;

/// The scenario: the embedded default, overridden by `--config FILE` when given.
pub fn load_scenario(config: Option<&Path>) -> Result<Scenario> {
    Ok(api::load_scenario(config)?)
}

/// `--trials-range START..STOP`, parsed.
pub fn trials_range(arg: Option<&str>) -> Result<Option<api::TrialsRange>> {
    arg.map(|s| {
        s.parse()
            .map_err(|e| Failure::Input(format!("--trials-range: {e}")))
    })
    .transpose()
}

/// Sets the worker-thread count (absent = rayon's default: one per core).
pub fn set_threads(threads: Option<usize>) -> Result<()> {
    if let Some(n) = threads {
        if n == 0 || n > 1024 {
            return Err(Failure::Input(format!(
                "--threads {n} is out of range; allowed: 1..=1024"
            )));
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| Failure::Runtime(format!("cannot start {n} threads: {e}")))?;
    }
    Ok(())
}

/// Writes an output set under `dir`: each file complete or not at all (see `OutputSet::commit`).
pub fn commit(files: &OutputSet, dir: &Path) -> Result<()> {
    files.commit(dir).map_err(|e| {
        Failure::Runtime(format!("cannot write output to '{}': {e}", dir.display()))
    })?;
    for p in files.paths() {
        eprintln!("wrote {}", dir.join(p).display());
    }
    Ok(())
}

/// A flag set by Ctrl-C: long commands stop at their next check and write nothing.
pub fn interrupt_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    // A second handler cannot be installed in the same process; ignore that case.
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
    flag
}

/// Fails with [`Failure::Interrupted`] once Ctrl-C was pressed (checked again before committing,
/// so an interrupt during the last step still writes nothing).
pub fn check_interrupt(flag: &AtomicBool) -> Result<()> {
    if flag.load(Ordering::SeqCst) {
        Err(Failure::Interrupted)
    } else {
        Ok(())
    }
}

/// A progress bar on standard error counting `what` (e.g. "trials"); hidden with `quiet` or when
/// standard error is not a terminal. Its length follows the `total` the call reports.
pub fn progress_bar(what: &str, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    ProgressBar::new(0).with_style(
        ProgressStyle::with_template(&format!(
            "{{spinner}} {what} {{pos}}/{{len}} [{{bar:40}}] {{elapsed_precise}} eta {{eta}}"
        ))
        .expect("a valid progress template")
        .progress_chars("=> "),
    )
}

/// The progress callback of a front-door call that moves `bar`.
pub fn bar_progress(bar: &ProgressBar) -> impl Fn(u64, u64) + Sync + '_ {
    move |done, total| {
        bar.set_length(total);
        bar.set_position(done);
    }
}
