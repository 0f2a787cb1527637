//! Measured joint angles from an OpenSim motion or storage table, turned into the joint states
//! (angles, velocities, accelerations) that sitstand's inverse dynamics takes.
//!
//! Steps: pick the three columns named by the mapping; convert degrees to radians when the
//! header says `inDegrees=yes`; apply each column's sign (sitstand angle = sign × value); check
//! that the time steps are uniform; low-pass filter and differentiate each angle
//! ([`super::filter`]); one [`JointState`] per row, at the row's own time.

use thiserror::Error;

use super::filter::{smooth_and_differentiate, FilterError, LowPass, Padding, MIN_SAMPLES};
use super::mapping::ColumnMapping;
use super::sto::{Layout, StoTable};
use crate::config::{AnalyzeConfig, FilterPadding};
use crate::joint::{Joint, JointAngles};
use crate::trajectory::JointState;

/// Largest relative deviation of a time step from the mean step.
pub const STEP_TOLERANCE: f64 = 0.01;

/// How to read a measured motion.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyzeSettings {
    pub mapping: ColumnMapping,
    /// `None` = no filtering.
    pub filter: Option<LowPass>,
}

impl AnalyzeSettings {
    /// The settings of a scenario's `[analyze]` table (`lowpass_cutoff_hz = 0` = no filtering).
    pub fn from_config(c: &AnalyzeConfig) -> Self {
        AnalyzeSettings {
            mapping: ColumnMapping::from_config(c),
            filter: (c.lowpass_cutoff_hz > 0.0).then_some(LowPass {
                cutoff_hz: c.lowpass_cutoff_hz,
                order: c.filter_order,
                padding: match c.filter_padding {
                    FilterPadding::Even => Padding::Even,
                    FilterPadding::Odd => Padding::Odd,
                },
            }),
        }
    }
}

/// The joint states of a measured motion and how they were made.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredMotion {
    pub states: Vec<JointState>,
    /// Mean sampling rate (Hz).
    pub sample_rate_hz: f64,
    /// Samples added by reflection at each end before filtering (0 without a filter).
    pub padding_samples: usize,
    /// Things worth telling the user (e.g. a knee sign that looks wrong).
    pub warnings: Vec<String>,
}

/// Why a motion cannot be analysed; every variant names its line (and column).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MotionError {
    #[error("line {line}: the header does not say inDegrees=yes or inDegrees=no, so the angles could be degrees or radians; add the line before 'endheader'")]
    UnknownUnits { line: usize },
    #[error("line {line}: no column '{column}' (configuration key analyze.{key}); the file has: {available}")]
    MissingColumn {
        line: usize,
        column: String,
        key: String,
        available: String,
    },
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

/// The joint states of `table` (read from a file with `layout`) under `settings`.
pub fn measured_motion(
    table: &StoTable,
    layout: &Layout,
    settings: &AnalyzeSettings,
) -> Result<MeasuredMotion, MotionError> {
    let in_degrees = table.in_degrees.ok_or(MotionError::UnknownUnits {
        line: layout.endheader_line,
    })?;
    let mut angles: Vec<Vec<f64>> = Vec::with_capacity(3);
    let mut early_warnings = Vec::new();
    for j in Joint::ALL {
        let spec = settings.mapping.get(j);
        let col = table
            .column(&spec.column)
            .ok_or_else(|| MotionError::MissingColumn {
                line: layout.labels_line,
                column: spec.column.clone(),
                key: format!("{}_column", j.angle_name()),
                available: std::iter::once("time")
                    .chain(table.labels.iter().map(String::as_str))
                    .collect::<Vec<_>>()
                    .join(", "),
            })?;
        let scale = if in_degrees {
            spec.sign * std::f64::consts::PI / 180.0
        } else {
            spec.sign
        };
        let converted: Vec<f64> = col.iter().map(|v| v * scale).collect();
        let index = table
            .labels
            .iter()
            .position(|l| *l == spec.column)
            .unwrap_or_default();
        if let Some(w) =
            check_joint_angles(j, &converted, layout, index + 2, &spec.column, in_degrees)?
        {
            early_warnings.push(w);
        }
        angles.push(converted);
    }
    let raw: Vec<(&str, &[f64])> = Joint::ALL
        .iter()
        .filter_map(|&j| {
            let c = &settings.mapping.get(j).column;
            table.column(c).map(|v| (c.as_str(), v))
        })
        .collect();
    early_warnings.extend(radians_under_degrees(in_degrees, &raw));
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
    let mut d = Vec::with_capacity(3);
    for a in &angles {
        d.push(
            smooth_and_differentiate(a, mean, settings.filter.as_ref()).map_err(|source| {
                MotionError::Filter {
                    line: layout.first_row_line,
                    source,
                }
            })?,
        );
    }
    let states = (0..n)
        .map(|i| JointState {
            time_s: t[i],
            angles: JointAngles([d[0].value[i], d[1].value[i], d[2].value[i]]),
            velocities: JointAngles([d[0].first[i], d[1].first[i], d[2].first[i]]),
            accelerations: JointAngles([d[0].second[i], d[1].second[i], d[2].second[i]]),
        })
        .collect::<Vec<_>>();
    let mut warnings = early_warnings;
    let mut knee: Vec<f64> = states.iter().map(|s| s.angles.knee()).collect();
    knee.sort_by(f64::total_cmp);
    if knee[n / 2] < 0.0 {
        let spec = settings.mapping.get(Joint::Knee);
        warnings.push(format!(
            "knee flexion is negative in most frames (median {:.1}°): is analyze.knee_flexion_sign = {} right for this model? gait10dof18musc needs -1 (knee_angle_r negative in flexion), Rajagopal models +1",
            knee[n / 2].to_degrees(),
            spec.sign
        ));
    }
    let sample_rate_hz = 1.0 / mean;
    Ok(MeasuredMotion {
        states,
        sample_rate_hz,
        padding_samples: settings
            .filter
            .map_or(0, |f| f.padding_samples(n, sample_rate_hz)),
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(in_degrees: Option<bool>) -> StoTable {
        let mut t = StoTable::new(
            "m",
            in_degrees,
            vec![
                "hip_flexion_r".into(),
                "knee_angle_r".into(),
                "ankle_angle_r".into(),
            ],
        );
        for i in 0..20 {
            let s = i as f64 / 19.0;
            t.push_row(0.01 * i as f64, &[90.0 * s, -100.0 * s, 30.0 * s]);
        }
        t
    }

    fn layout() -> Layout {
        Layout {
            endheader_line: 6,
            labels_line: 7,
            first_row_line: 8,
        }
    }

    fn unfiltered() -> AnalyzeSettings {
        AnalyzeSettings {
            mapping: ColumnMapping::gait10dof18musc(),
            filter: None,
        }
    }

    #[test]
    fn columns_are_mapped_with_units_and_signs() {
        let m = measured_motion(&table(Some(true)), &layout(), &unfiltered()).unwrap();
        let last = m.states.last().unwrap();
        assert!((last.angles.knee() - 100f64.to_radians()).abs() < 1e-12);
        assert!((last.angles.hip() - 90f64.to_radians()).abs() < 1e-12);
        // A linear ramp: constant velocity, zero acceleration.
        let v = 100f64.to_radians() / 0.19;
        for s in &m.states {
            assert!((s.velocities.knee() - v).abs() < 1e-9);
            assert!(s.accelerations.knee().abs() < 1e-6);
        }
        assert!(m.warnings.is_empty());
        let r = AnalyzeSettings {
            mapping: ColumnMapping::rajagopal(),
            filter: None,
        };
        // Rajagopal's knee sign on gait10dof18musc data: a knee flexed by −100°, which no knee
        // reaches; the error points at the sign.
        let e = measured_motion(&table(Some(true)), &layout(), &r).unwrap_err();
        assert!(
            matches!(
                e,
                MotionError::AngleBeyondRange {
                    angle: "knee_flexion",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("analyze.knee_flexion_sign"), "{e}");
        // Hyperextended by 20° only: a warning that the sign looks wrong.
        let mut t = table(Some(true));
        t.columns[1].iter_mut().for_each(|k| *k *= 0.2);
        let m = measured_motion(&t, &layout(), &r).unwrap();
        assert_eq!(m.warnings.len(), 2, "{:?}", m.warnings);
    }

    #[test]
    fn degrees_read_as_radians_are_refused_with_line_and_column() {
        // The data are in degrees but the header says radians.
        let e = measured_motion(&table(Some(false)), &layout(), &unfiltered()).unwrap_err();
        match &e {
            MotionError::AngleBeyondRange {
                line,
                column,
                label,
                ..
            } => {
                assert_eq!((*column, label.as_str()), (2, "hip_flexion_r"));
                assert!(*line > layout().first_row_line);
            }
            other => panic!("unexpected {other}"),
        }
        assert!(e.to_string().contains("inDegrees=no"), "{e}");
    }

    #[test]
    fn the_analyze_configuration_is_validated_and_maps_to_settings() {
        use crate::config::{ConfigError, Scenario};
        let s = AnalyzeSettings::from_config(&Scenario::paper_default().analyze);
        assert_eq!(s.mapping, ColumnMapping::gait10dof18musc());
        assert_eq!(
            s.filter,
            Some(LowPass {
                cutoff_hz: 6.0,
                order: 4,
                padding: Padding::Even
            })
        );
        let off = Scenario::from_overrides_str("[analyze]\nlowpass_cutoff_hz = 0\n", "t").unwrap();
        assert_eq!(AnalyzeSettings::from_config(&off.analyze).filter, None);
        let raj = Scenario::from_overrides_str("[analyze]\nknee_flexion_sign = 1\n", "t").unwrap();
        assert_eq!(
            AnalyzeSettings::from_config(&raj.analyze).mapping,
            ColumnMapping::rajagopal()
        );
        for (text, key) in [
            ("knee_flexion_sign = 0.5", "analyze.knee_flexion_sign"),
            ("filter_order = 3", "analyze.filter_order"),
            (
                "hip_flexion_column = \"hip flexion\"",
                "analyze.hip_flexion_column",
            ),
            ("lowpass_cutoff_hz = -1", "analyze.lowpass_cutoff_hz"),
        ] {
            let e = Scenario::from_overrides_str(&format!("[analyze]\n{text}\n"), "t").unwrap_err();
            let k = match &e {
                ConfigError::Invalid { key, .. } | ConfigError::OutOfRange { key, .. } => key,
                other => panic!("{other}"),
            };
            assert_eq!(k, key, "{e}");
        }
    }

    #[test]
    fn bad_motions_name_their_line() {
        let e = measured_motion(&table(None), &layout(), &unfiltered()).unwrap_err();
        assert_eq!(e, MotionError::UnknownUnits { line: 6 });
        let mut t = table(Some(true));
        t.labels[1] = "knee_flexion".into();
        let e = measured_motion(&t, &layout(), &unfiltered()).unwrap_err();
        assert!(matches!(e, MotionError::MissingColumn { line: 7, .. }));
        assert!(e.to_string().contains("analyze.knee_flexion_column"), "{e}");
        let mut t = table(Some(true));
        t.time[5] += 0.005;
        let e = measured_motion(&t, &layout(), &unfiltered()).unwrap_err();
        assert!(matches!(e, MotionError::NonUniform { line: 13, .. }), "{e}");
        let mut t = table(Some(true));
        t.time.truncate(4);
        for c in &mut t.columns {
            c.truncate(4);
        }
        let e = measured_motion(&t, &layout(), &unfiltered()).unwrap_err();
        assert!(matches!(e, MotionError::TooShort { rows: 4, .. }));
        let s = AnalyzeSettings {
            filter: Some(LowPass {
                cutoff_hz: 60.0,
                order: 4,
                padding: Padding::Even,
            }),
            ..unfiltered()
        };
        let e = measured_motion(&table(Some(true)), &layout(), &s).unwrap_err();
        assert!(matches!(e, MotionError::Filter { line: 8, .. }), "{e}");
    }
}
