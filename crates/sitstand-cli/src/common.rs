//! What every command shares: loading the scenario, thread setup, the result folder (checked
//! before the run, committed whole), signals and progress, and failures with their exit codes
//! (2 = bad input, 1 = run-time failure, 3 = some of a batch's recordings failed and the others
//! were written, 130 = interrupted).

use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

use indicatif::{ProgressBar, ProgressStyle};

use sitstand::api::{
    self, Control, Destination, ErrorKind, OutputError, OutputSet, RunId, Scenario,
};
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
    /// Some of a batch's recordings failed (each listed); the others were written completely.
    /// Exit code 3.
    Partial(String),
}

impl Failure {
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::Input(_) => 2,
            Failure::Runtime(_) => 1,
            Failure::Partial(_) => 3,
            Failure::Interrupted => 130,
        }
    }
    pub fn message(&self) -> String {
        match self {
            Failure::Input(m) | Failure::Runtime(m) | Failure::Partial(m) => m.clone(),
            Failure::Interrupted => "interrupted; no output was written".into(),
        }
    }
}

/// The command-line flag of a front-door request argument (`hip_x_cm` → `--hip-x-cm`).
fn flag(argument: &str) -> String {
    match argument {
        "objectives" => "--objective".into(),
        "shards" => "shards".into(),
        "force" => "--grf".into(),
        "plates" => "--plate".into(),
        a => format!("--{}", a.replace('_', "-")),
    }
}

/// The `--plate PREFIX=ROLE` options, parsed.
pub fn plate_choices(values: &[String]) -> Result<Vec<api::PlateChoice>> {
    values
        .iter()
        .map(|v| api::PlateChoice::parse(v).map_err(|m| Failure::Input(format!("--plate {m}"))))
        .collect()
}

/// One line per plate of a recording's force file: where it went and why.
pub fn plate_lines(plates: &[api::PlateAssignment]) -> Vec<String> {
    plates
        .iter()
        .map(|p| {
            let how = match p.rule {
                api::PlateRule::Given => format!("given by --plate {}={}", p.prefix, p.side.key()),
                api::PlateRule::Empty => p.reason.clone(),
                api::PlateRule::Named => {
                    format!("by its name; {}", p.reason.trim_start_matches("named; "))
                }
                api::PlateRule::Position => p.reason.clone(),
            };
            format!(
                "plate {} → {}{}: {how}",
                p.prefix,
                p.side.describe(),
                if p.rule == api::PlateRule::Empty {
                    " (empty)"
                } else {
                    ""
                }
            )
        })
        .collect()
}

/// The message of a destination that cannot be used, naming `--out` (and `--overwrite` when it
/// would help).
fn output_message(e: &OutputError) -> String {
    if e.needs_overwrite() {
        format!("--out {e}; name another folder, or give --overwrite to replace them")
    } else if e.is_input() {
        format!("--out {e}")
    } else {
        e.to_string()
    }
}

impl From<OutputError> for Failure {
    fn from(e: OutputError) -> Failure {
        match e {
            OutputError::Cancelled => Failure::Interrupted,
            e if e.is_input() => Failure::Input(output_message(&e)),
            e => Failure::Runtime(output_message(&e)),
        }
    }
}

impl From<api::Error> for Failure {
    fn from(e: api::Error) -> Failure {
        if let api::Error::Output(o) = e {
            return o.into();
        }
        let message = match &e {
            api::Error::OutOfRange {
                argument,
                value,
                allowed,
            } => format!(
                "{} {value} is out of range; allowed: {allowed}",
                flag(argument)
            ),
            // A file that cannot be read is named by its path (it may come from --motion,
            // --from-motion, --grf, --model or a folder given to analyze: no one flag fits).
            api::Error::Argument { argument, message }
                if message.starts_with(&format!("{argument} file '"))
                    || message.starts_with(&format!("cannot read {argument} file '")) =>
            {
                message.clone()
            }
            api::Error::Argument { argument, message } => {
                format!("{}: {message}", flag(argument))
            }
            api::Error::Plate {
                file,
                prefix,
                message,
            } => format!(
                "force file '{file}': {message}; give its place with --plate {prefix}={}",
                api::PlateRole::ALLOWED
            ),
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

/// The `--preset` of this run (set once from the parsed arguments, before any command runs).
static PRESET: std::sync::OnceLock<Option<api::Preset>> = std::sync::OnceLock::new();

/// Records the `--preset` every command's scenario starts from.
pub fn set_preset(preset: Option<api::Preset>) {
    let _ = PRESET.set(preset);
}

/// The scenario: the embedded default under `--preset` (when given), overridden by
/// `--config FILE` when given; what is implausible in it is printed as warnings.
pub fn load_scenario(config: Option<&Path>) -> Result<Scenario> {
    let preset = PRESET.get().copied().flatten();
    let s = api::load_scenario_with_preset(config, preset)?;
    warn_implausible(&s);
    Ok(s)
}

/// Prints the warnings of a scenario ([`api::warnings`]).
pub fn warn_implausible(s: &Scenario) {
    for w in api::warnings(s) {
        eprintln!("sitstand: warning: {w}");
    }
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

/// Checks `--out` for `run` before anything is computed (see `sitstand::output`).
pub fn destination(out: &Path, overwrite: bool, run: RunId) -> Result<Destination> {
    Ok(Destination::check(out, &run, overwrite)?)
}

/// Writes a command's file set as the result folder `dest`: the whole folder with its manifest,
/// or — after an error or Ctrl-C — the folder as it was.
pub fn commit(files: &OutputSet, dest: &Destination) -> Result<()> {
    let flag = interrupt_flag();
    check_interrupt(&flag)?;
    let manifest = files.commit(dest, &Control::default().with_cancel(&flag))?;
    eprintln!(
        "wrote {} ({} files and {})",
        dest.shown.display(),
        manifest.files.len(),
        api::MANIFEST
    );
    Ok(())
}

/// Set by Ctrl-C, SIGTERM or SIGHUP (see [`install_signal_handler`]).
pub fn interrupt_flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
        .clone()
}

/// On Ctrl-C, SIGTERM or SIGHUP: the flag is set, and the process ends at once (exit 130) unless
/// a result folder is being committed — then the commit either finishes or, before its last step,
/// removes what it wrote, and the command ends at its next check of the flag. Either way the
/// destination holds the old complete folder or the new one, and no temporary file.
pub fn install_signal_handler() {
    let flag = interrupt_flag();
    // A second handler cannot be installed in the same process; ignore that case.
    let _ = ctrlc::set_handler(move || {
        flag.store(true, Ordering::SeqCst);
        api::exit_if_idle(130, "sitstand: interrupted; no output was written");
    });
}

/// Fails with [`Failure::Interrupted`] once interrupted.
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
/// `work` under a run control that Ctrl-C, SIGTERM or SIGHUP cancels and whose progress moves a
/// bar counting `what` ([`progress_bar`]), cleared whatever the outcome.
pub fn with_progress<T>(
    what: &str,
    quiet: bool,
    work: impl FnOnce(&Control) -> std::result::Result<T, api::Error>,
) -> Result<T> {
    let cancel = interrupt_flag();
    let bar = progress_bar(what, quiet);
    let progress = bar_progress(&bar);
    let outcome = work(
        &Control::default()
            .with_cancel(&cancel)
            .with_progress(&progress),
    );
    bar.finish_and_clear();
    Ok(outcome?)
}

pub fn bar_progress(bar: &ProgressBar) -> impl Fn(u64, u64) + Sync + '_ {
    move |done, total| {
        bar.set_length(total);
        bar.set_position(done);
    }
}
