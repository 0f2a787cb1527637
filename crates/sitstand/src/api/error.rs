//! The one error type of the front door.

use crate::config::ConfigError;
use crate::control::Cancelled;
use crate::muscle::table::MuscleTableError;
use crate::output::OutputError;
use crate::whatif::sweep::SweepError;

/// What kind of failure an [`Error`] is: what the CLI's exit code (2, 1, 130), the Python
/// package's exception (`ValueError`, `RuntimeError`, `KeyboardInterrupt`) and the web server's
/// status (4xx, 500, 503/504) follow.
///
/// ```
/// use sitstand::api::{Error, ErrorKind};
///
/// assert_eq!(Error::Cancelled.kind(), ErrorKind::Cancelled);
/// assert_eq!(Error::Runtime("disk full".into()).kind(), ErrorKind::Runtime);
/// let e = Error::Argument { argument: "trials", message: "must be positive".into() };
/// assert_eq!((e.kind(), e.argument()), (ErrorKind::Input, Some("trials")));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The input is wrong: a configuration value, an argument, a file. Nothing was computed.
    Input,
    /// Something failed while running.
    Runtime,
    /// The run was cancelled through its [`crate::control::Control`].
    Cancelled,
}

/// Why a front-door call failed. Every input error names what is wrong and what is allowed.
///
/// ```
/// use sitstand::api::{self, Error, ErrorKind, MovementRequest, Scenario};
///
/// let e = api::run_movement(
///     &Scenario::paper_default(),
///     &MovementRequest::new(500.0, 11.0),
/// )
/// .unwrap_err();
/// assert_eq!(e.kind(), ErrorKind::Input);
/// assert_eq!(e.to_string(), "hip_x_cm 500 is out of range; allowed: [-100, 200]");
/// assert!(matches!(e, Error::OutOfRange { argument: "hip_x_cm", .. }));
/// ```
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The scenario (a configuration file or value) is not valid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The scenario's muscle table cannot be read or is not valid.
    #[error(transparent)]
    MuscleTable(#[from] MuscleTableError),
    /// A request argument (named as the request field, e.g. `hip_x_cm`) is out of range.
    #[error("{argument} {value} is out of range; allowed: {allowed}")]
    OutOfRange {
        argument: &'static str,
        value: String,
        allowed: String,
    },
    /// A request argument is not valid for another reason.
    #[error("{argument}: {message}")]
    Argument {
        argument: &'static str,
        message: String,
    },
    /// A sweep's parameter specifications are not valid.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// The leg cannot reach the requested seat-off hip position.
    #[error(
        "the leg cannot reach a hip {hip_x_cm} cm behind the ankle at {hip_height_m:.3} m height"
    )]
    Unreachable { hip_x_cm: f64, hip_height_m: f64 },
    /// A file (`what`: motion, force, model) cannot be read or analysed (`file` as the caller
    /// named it); `message` names the line where it applies.
    #[error("{what} file '{file}'{}{message}", if message.starts_with("line ") { ", " } else { ": " })]
    File {
        what: &'static str,
        file: String,
        message: String,
    },
    /// A plate of a force file (`file`) whose place cannot be decided, or whose name contradicts
    /// its position: `message` names the plate (`prefix`); the request's `plates` settles it.
    #[error("force file '{file}': {message}; give its place with plates {prefix}=right|left|seat|both|ignore")]
    Plate {
        file: String,
        prefix: String,
        message: String,
    },
    /// The result folder cannot be written where asked (an input error: a file, a read-only
    /// folder, another run's results…), or writing it failed (a runtime error).
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A failure while running.
    #[error("{0}")]
    Runtime(String),
    /// Cancelled before it finished; nothing was produced.
    #[error("cancelled before it finished")]
    Cancelled,
}

impl From<Cancelled> for Error {
    fn from(_: Cancelled) -> Self {
        Error::Cancelled
    }
}

impl Error {
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Runtime(_) => ErrorKind::Runtime,
            Error::Cancelled | Error::Output(OutputError::Cancelled) => ErrorKind::Cancelled,
            Error::Output(e) if !e.is_input() => ErrorKind::Runtime,
            _ => ErrorKind::Input,
        }
    }

    /// The request argument the error is about, if any (e.g. `"trials"`).
    pub fn argument(&self) -> Option<&'static str> {
        match self {
            Error::OutOfRange { argument, .. } | Error::Argument { argument, .. } => Some(argument),
            Error::Plate { .. } => Some("plates"),
            _ => None,
        }
    }
}
