//! Errors of a measured motion (an OpenSim motion or storage table), each naming its line (and
//! column), and the checks every reader of one shares: the units, the length, a uniform time
//! step. The recording analysis ([`crate::recording`]) reads motions with them.

use thiserror::Error;

use super::filter::{FilterError, MIN_SAMPLES};
use super::sto::{Layout, StoTable};

/// Largest relative deviation of a time step from the mean step.
pub const STEP_TOLERANCE: f64 = 0.01;

/// Why a motion cannot be analysed; every variant names its line (and column).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MotionError {
    #[error("line {line}: the header does not say inDegrees=yes or inDegrees=no, so the angles could be degrees or radians; add the line before 'endheader'")]
    UnknownUnits { line: usize },
    #[error("line {line}: the file has {rows} data rows; at least {MIN_SAMPLES} are needed")]
    TooShort { line: usize, rows: usize },
    #[error("line {line}, column 1 (time): time step {step} s differs from the mean step {mean} s by more than {} %; resample the motion uniformly", STEP_TOLERANCE * 100.0)]
    NonUniform { line: usize, step: f64, mean: f64 },
    #[error("line {line}, column {column} ({label}): {value} is {radians:.1} rad, beyond any joint's range (±2π); does the header's inDegrees={in_degrees} match the data?")]
    ImplausibleAngle {
        line: usize,
        column: usize,
        label: String,
        value: f64,
        radians: f64,
        in_degrees: String,
    },
    #[error("line {line}: {source} (configuration keys analyze.lowpass_cutoff_hz, analyze.filter_order)")]
    Filter { line: usize, source: FilterError },
}

/// Whether the table's angles are degrees (`inDegrees=yes`), an error naming the header line when
/// it does not say.
pub fn in_degrees(table: &StoTable, layout: &Layout) -> Result<bool, MotionError> {
    table.in_degrees.ok_or(MotionError::UnknownUnits {
        line: layout.endheader_line,
    })
}

/// The mean time step of a table of at least [`MIN_SAMPLES`] rows whose steps all lie within
/// [`STEP_TOLERANCE`] of it (s); otherwise the error naming the first row at fault.
pub fn uniform_time_step(table: &StoTable, layout: &Layout) -> Result<f64, MotionError> {
    let n = table.rows();
    if n < MIN_SAMPLES {
        return Err(MotionError::TooShort {
            line: layout.labels_line,
            rows: n,
        });
    }
    let t = &table.time;
    let mean = (t[n - 1] - t[0]) / (n - 1) as f64;
    for i in 1..n {
        let step = t[i] - t[i - 1];
        if (step - mean).abs() > STEP_TOLERANCE * mean {
            return Err(MotionError::NonUniform {
                line: layout.row_line(i),
                step,
                mean,
            });
        }
    }
    Ok(mean)
}
