//! The front door's errors as Python exceptions: input errors are `ValueError`s (subclasses
//! naming what kind), run-time failures `RuntimeError`, a cancelled run `KeyboardInterrupt`.
//! Messages are the front door's: a configuration error reads exactly as the CLI's; a request
//! argument is named by its keyword (`hip_x_cm 500 is out of range; allowed: [-100, 200]`).

use pyo3::create_exception;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use sitstand::api::{self, ErrorKind};

create_exception!(
    sitstand,
    InputError,
    PyValueError,
    "Bad input (a configuration value, an argument, a file): nothing was computed."
);
create_exception!(
    sitstand,
    ConfigError,
    InputError,
    "A scenario that cannot be used: the message names the key and what is allowed."
);
create_exception!(
    sitstand,
    ArgumentError,
    InputError,
    "A function argument out of range or invalid: the message names the keyword and what is allowed."
);

/// The Python exception of a front-door error.
pub fn to_py(e: api::Error) -> PyErr {
    let message = e.to_string();
    match e.kind() {
        ErrorKind::Cancelled => PyKeyboardInterrupt::new_err(message),
        ErrorKind::Runtime => PyRuntimeError::new_err(message),
        ErrorKind::Input => match e {
            api::Error::Config(_) | api::Error::MuscleTable(_) => ConfigError::new_err(message),
            api::Error::OutOfRange { .. } | api::Error::Argument { .. } => {
                ArgumentError::new_err(message)
            }
            _ => InputError::new_err(message),
        },
    }
}

/// A scenario error.
pub fn config(e: api::ConfigError) -> PyErr {
    ConfigError::new_err(e.to_string())
}

/// An argument error naming `argument`.
pub fn argument(argument: &str, message: impl std::fmt::Display) -> PyErr {
    ArgumentError::new_err(format!("{argument}: {message}"))
}

/// A result folder that cannot be written (as the command line's `--out` errors, naming
/// `overwrite=True` where the CLI names `--overwrite`): a destination that cannot be used is an
/// `InputError`, a failure while writing a `RuntimeError`, a cancellation `KeyboardInterrupt`.
pub fn output(e: api::OutputError) -> PyErr {
    if e.needs_overwrite() {
        InputError::new_err(format!(
            "dir {e}; name another folder, or pass overwrite=True to replace them"
        ))
    } else if matches!(e, api::OutputError::Cancelled) {
        PyKeyboardInterrupt::new_err(e.to_string())
    } else if e.is_input() {
        InputError::new_err(format!("dir {e}"))
    } else {
        PyRuntimeError::new_err(e.to_string())
    }
}

/// A failure drawing figures or files.
pub fn report(e: sitstand_report::ReportError) -> PyErr {
    match e {
        sitstand_report::ReportError::Export(_) => InputError::new_err(e.to_string()),
        sitstand_report::ReportError::Render(_) => PyRuntimeError::new_err(e.to_string()),
    }
}
