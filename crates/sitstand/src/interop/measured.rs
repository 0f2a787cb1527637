//! Errors of a measured motion (an OpenSim motion or storage table), each naming its line (and
//! column), and the checks every reader of one shares: the units, the length, a uniform time
//! step. The recording analysis ([`crate::recording`]) reads motions with them.

use thiserror::Error;

use crate::joint::Joint;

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
    #[error("line {line}, column {column} ({label}): {angle} {value_deg:.1}° is beyond any human joint's range; allowed: [{}, {}]° (are the column, its sign — analyze.{angle}_sign — and the header's inDegrees={in_degrees} right?)", allowed_deg.0, allowed_deg.1)]
    AngleBeyondRange {
        line: usize,
        column: usize,
        label: String,
        angle: &'static str,
        value_deg: f64,
        allowed_deg: (f64, f64),
        in_degrees: String,
    },
}

/// Joint angles (deg: hip flexion, knee flexion, ankle dorsiflexion) no human joint reaches:
/// a recording beyond them has a wrong column, sign or unit, and is refused.
pub const ANGLE_LIMITS_DEG: [(f64, f64); 3] = [(-60.0, 170.0), (-30.0, 170.0), (-80.0, 80.0)];
/// Typical ranges of motion (deg); a recording beyond them gets a warning.
pub const TYPICAL_ANGLES_DEG: [(f64, f64); 3] = [(-30.0, 145.0), (-10.0, 160.0), (-50.0, 50.0)];

/// Checks one joint's angles (rad) of a recording against [`ANGLE_LIMITS_DEG`] (an error naming
/// the row's line and the column) and [`TYPICAL_ANGLES_DEG`] (a warning).
pub fn check_joint_angles(
    joint: Joint,
    angles_rad: &[f64],
    layout: &Layout,
    column: usize,
    label: &str,
    in_degrees: bool,
) -> Result<Option<String>, MotionError> {
    let (lo, hi) = ANGLE_LIMITS_DEG[joint.index()];
    if let Some(i) = angles_rad.iter().position(|a| {
        let d = a.to_degrees();
        !(lo..=hi).contains(&d)
    }) {
        return Err(MotionError::AngleBeyondRange {
            line: layout.row_line(i),
            column,
            label: label.to_string(),
            angle: joint.angle_name(),
            value_deg: angles_rad[i].to_degrees(),
            allowed_deg: (lo, hi),
            in_degrees: if in_degrees { "yes" } else { "no" }.into(),
        });
    }
    let (tlo, thi) = TYPICAL_ANGLES_DEG[joint.index()];
    let (min, max) = angles_rad
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x.to_degrees()), b.max(x.to_degrees()))
        });
    Ok((min < tlo || max > thi).then(|| {
        format!(
            "{} ({label}) spans {min:.1}° to {max:.1}°, beyond the typical range of motion [{tlo}, {thi}]°: are the column and its sign right?",
            joint.angle_name().replace('_', " ")
        )
    }))
}

/// A warning when every angle of a recording that says `inDegrees=yes` stays within ±π, as
/// radians would (a rise moves the hip through 60° or more).
pub fn radians_under_degrees(in_degrees: bool, columns: &[(&str, &[f64])]) -> Option<String> {
    if !in_degrees || columns.is_empty() {
        return None;
    }
    let largest = columns
        .iter()
        .map(|(l, v)| (*l, v.iter().fold(0.0f64, |m, x| m.max(x.abs()))))
        .fold(("", 0.0f64), |a, b| if b.1 > a.1 { b } else { a });
    (largest.1 <= std::f64::consts::PI).then(|| {
        format!(
            "every joint angle stays within ±3.14 (largest: {} = {:.3}) although the header says inDegrees=yes: if the values are radians, the header should say inDegrees=no",
            largest.0, largest.1
        )
    })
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
