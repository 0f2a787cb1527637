//! Recognition checked against the recording itself: the planar model's hip height, built from
//! the mapped rotations (`pelvis_tilt`, `hip_flexion`, `knee_angle`, `ankle_angle`), against the
//! pelvis height the file records (`pelvis_ty`), which no mapping touches.
//!
//! When the columns are read right, both heights go up and down together with every rise: on
//! the given OpenCap-lab trials (6 files, 3 per IK) their correlation is 0.985–0.992 and their
//! ranges agree within 7 % (0.39–0.43 m against 0.41–0.42 m). A wrong knee sign folds the leg the
//! wrong way and the hip's height no longer follows the pelvis.
//!
//! The rule, when the file has `pelvis_ty` and it moves by at least [`MIN_RISE_M`] (a rise):
//!
//! - the heights **agree** when their correlation r ≥ [`MIN_CORRELATION`] and the hip's range is
//!   within a factor [`MAX_RANGE_RATIO`] of the pelvis's;
//! - when they do not, and the set was recognised from the column names (no `[analyze]` key
//!   chose it), the one convention that differs between the recognised model families — the
//!   knee's sign (gait10dof18musc/gait2392 −1, Rajagopal/OpenCap +1) — is tried reversed: if the
//!   heights agree with it, it is used, and `Mapping::chosen_by` and a warning say why. The same
//!   when the recognised sign gives knee angles no knee reaches (refused otherwise: a knee
//!   bending backwards), so that a file of one family under another's names is read, not refused;
//! - otherwise the recording is refused, naming `pelvis_ty`, the coordinates behind the planar
//!   hip and what each did (correlation, ranges), and the keys that settle it;
//! - a mapping the `[analyze]` table chose is kept; a disagreement is a warning.

use super::coordinates::{mapping, Mapping, MappingError, PelvisAgreement};
use super::phases::MIN_RISE_M;
use super::segments::{kinematics, Kinematics, ReadSettings};
use crate::body::BodyModel;
use crate::config::{AnalyzeConfig, CoordinateSetChoice};
use crate::interop::measured::MotionError;
use crate::interop::sto::{Layout, StoTable};

/// Least correlation of the planar hip's height with `pelvis_ty` for the two to agree.
pub const MIN_CORRELATION: f64 = 0.8;
/// Largest ratio (either way) of the two heights' ranges for the two to agree.
pub const MAX_RANGE_RATIO: f64 = 2.0;

impl PelvisAgreement {
    /// Whether the two heights agree ([`MIN_CORRELATION`], [`MAX_RANGE_RATIO`]).
    pub fn holds(&self) -> bool {
        let ratio = self.hip_range_m / self.pelvis_range_m;
        self.correlation >= MIN_CORRELATION
            && (1.0 / MAX_RANGE_RATIO..=MAX_RANGE_RATIO).contains(&ratio)
    }

    fn describe(&self) -> String {
        format!(
            "correlation {:.2}, the hip moving over {:.3} m and pelvis_ty over {:.3} m",
            self.correlation, self.hip_range_m, self.pelvis_range_m
        )
    }
}

/// Why a recording's columns cannot be read, or do not describe one body.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecognitionError {
    #[error("line {line}: {source}")]
    Columns { line: usize, source: MappingError },
    #[error("{0}")]
    Motion(MotionError),
    #[error("the planar model's hip, from {coordinates} (coordinate set {set}), disagrees with the recorded pelvis_ty: {found}{alternative} (they agree at correlation ≥ {MIN_CORRELATION} and ranges within a factor {MAX_RANGE_RATIO}). A column, sign or unit is wrong: check the knee sign (analyze.knee_flexion_sign) and the columns (analyze.*_column), or name the set (analyze.coordinate_set) to analyse it as it is")]
    Inconsistent {
        set: &'static str,
        coordinates: String,
        found: String,
        alternative: String,
    },
}

/// Pearson's correlation, 0 when either series is constant (no agreement to speak of).
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    crate::study::stats::correlation(a, b).unwrap_or(0.0)
}

fn range(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    hi - lo
}

/// The planar hip (mean of the legs) against `pelvis_ty`, when the file has it and it moves by
/// at least [`MIN_RISE_M`].
pub fn pelvis_agreement(kin: &Kinematics) -> Option<PelvisAgreement> {
    let pelvis = &kin.pelvis_position_m.as_ref()?[1];
    let pelvis_range_m = range(pelvis);
    if pelvis_range_m.is_nan() || pelvis_range_m < MIN_RISE_M {
        return None;
    }
    let n = kin.time_s.len();
    let hip: Vec<f64> = (0..n)
        .map(|i| kin.legs.iter().map(|l| l.hip_height_m[i]).sum::<f64>() / kin.legs.len() as f64)
        .collect();
    Some(PelvisAgreement {
        correlation: correlation(&hip, pelvis),
        hip_range_m: range(&hip),
        pelvis_range_m,
    })
}

/// The mapping with the knee's sign reversed (the other model families' convention).
fn knee_reversed(map: &Mapping) -> Mapping {
    let mut m = map.clone();
    for l in &mut m.legs {
        l.joints[1].sign = -l.joints[1].sign;
    }
    m
}

/// The recording's mapping and kinematics, checked against `pelvis_ty` (see the module
/// documentation). A recognised mapping whose angles are refused (a knee bending backwards) is
/// also tried with the knee's sign reversed, and used when that agrees with `pelvis_ty`.
pub fn recognised_kinematics(
    table: &StoTable,
    layout: &Layout,
    analyze: &AnalyzeConfig,
    settings: &ReadSettings,
    body: &BodyModel,
) -> Result<(Mapping, Kinematics), RecognitionError> {
    let mut map = mapping(&table.labels, analyze).map_err(|source| RecognitionError::Columns {
        line: layout.labels_line,
        source,
    })?;
    let forced = analyze.coordinate_set != CoordinateSetChoice::Auto || !map.overrides.is_empty();
    let leg = map.legs[0].clone();
    let knee = &leg.joints[1];
    let coordinates = std::iter::once("pelvis_tilt")
        .chain(leg.joints.iter().map(|c| c.column.as_str()))
        .collect::<Vec<_>>()
        .join(", ");
    // The knee's sign reversed, when its planar hip agrees with pelvis_ty.
    let reversed = |map: &Mapping| {
        let m = knee_reversed(map);
        kinematics(table, layout, &m, settings, body)
            .ok()
            .and_then(|k| pelvis_agreement(&k).map(|a| (m, k, a)))
    };
    let adopt = |(mut m, mut k, a): (Mapping, Kinematics, PelvisAgreement), why: String| {
        m.chosen_by = format!("recognised from the column names; {why}");
        m.pelvis_check = Some(a);
        k.warnings.push(format!(
            "the knee is read with the sign {} × {}: {why} (set analyze.knee_flexion_sign to choose)",
            -knee.sign, knee.column
        ));
        (m, k)
    };
    let mut kin = match kinematics(table, layout, &map, settings, body) {
        Ok(k) => k,
        Err(e) if forced => return Err(RecognitionError::Motion(e)),
        Err(e) => {
            return match reversed(&map) {
                Some(r) if r.2.holds() => {
                    let why = format!(
                        "{}'s knee sign ({} × {}) gives angles no knee reaches ({e}); the other families' knee sign ({} × {}) gives a planar hip that agrees with pelvis_ty ({})",
                        map.set.key(),
                        knee.sign,
                        knee.column,
                        -knee.sign,
                        knee.column,
                        r.2.describe()
                    );
                    Ok(adopt(r, why))
                }
                _ => Err(RecognitionError::Motion(e)),
            };
        }
    };
    let found = pelvis_agreement(&kin);
    map.pelvis_check = found;
    let Some(found) = found.filter(|a| !a.holds()) else {
        return Ok((map, kin));
    };
    if forced {
        let chosen = if map.overrides.is_empty() {
            "analyze.coordinate_set".to_string()
        } else {
            map.overrides.join(", ")
        };
        kin.warnings.push(format!(
            "the planar model's hip, from {coordinates}, disagrees with the recorded pelvis_ty ({}); the columns and signs set by {chosen} are kept",
            found.describe()
        ));
        return Ok((map, kin));
    }
    match reversed(&map) {
        Some(r) if r.2.holds() => {
            let why = format!(
                "{}'s knee sign ({} × {}) gives a planar hip that disagrees with pelvis_ty ({}); the other families' knee sign ({} × {}) agrees ({})",
                map.set.key(),
                knee.sign,
                knee.column,
                found.describe(),
                -knee.sign,
                knee.column,
                r.2.describe()
            );
            Ok(adopt(r, why))
        }
        other => Err(RecognitionError::Inconsistent {
            set: map.set.key(),
            coordinates,
            found: found.describe(),
            alternative: match other {
                Some((_, _, a)) => format!(
                    "; with the knee sign reversed ({} × {}), {}",
                    -knee.sign,
                    knee.column,
                    a.describe()
                ),
                None => format!(
                    "; with the knee sign reversed ({} × {}) the angles are not a human's",
                    -knee.sign, knee.column
                ),
            },
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn correlation_and_range() {
        let a = [0.0, 1.0, 2.0, 3.0];
        assert!((correlation(&a, &[1.0, 3.0, 5.0, 7.0]) - 1.0).abs() < 1e-12);
        assert!((correlation(&a, &[7.0, 5.0, 3.0, 1.0]) + 1.0).abs() < 1e-12);
        assert_eq!(correlation(&a, &[1.0; 4]), 0.0);
        assert_eq!(range(&[0.5, -0.25, 2.0]), 2.25);
        let agree = |r, h, p| {
            PelvisAgreement {
                correlation: r,
                hip_range_m: h,
                pelvis_range_m: p,
            }
            .holds()
        };
        assert!(agree(0.99, 0.40, 0.42));
        assert!(!agree(0.5, 0.40, 0.42));
        assert!(!agree(0.99, 0.15, 0.42), "a hip that moves a third as far");
        assert!(!agree(0.99, 0.90, 0.42));
    }
}
