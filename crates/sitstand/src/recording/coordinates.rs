//! Coordinate sets of recordings: which model's coordinates a motion file holds, recognised by
//! its column names, and the columns and signs sitstand reads from it.
//!
//! Signs were measured in OpenSim 4.6 on the models themselves (`tests/opensim/check_conventions.py`:
//! body orientations in ground for poses differing in one coordinate). All sagittal rotations are
//! about the model's Z axis, counter-clockwise seen from the right with the model facing +X:
//! `pelvis_tilt` + tilts the pelvis backward (posterior), `lumbar_extension` + leans the torso
//! backward on the pelvis, `hip_flexion` + swings the thigh forward, `ankle_angle` + is
//! dorsiflexion; `knee_angle` + is **extension** in gait10dof18musc/gait2392 and **flexion** in
//! the Rajagopal / Lai–Uhlrich models (whose walker knee turns the tibia by 1.00–1.015 × the
//! angle).
//!
//! Recognition (in this order; `analyze.coordinate_set` names a set instead):
//! 1. arm coordinates (`arm_flex_r` or `elbow_flex_r`): with wrist coordinates (`wrist_flex_r`)
//!    **rajagopal** (Rajagopal 2015/2016 and RajagopalLaiUhlrich 2023, whose coordinate names are
//!    identical), without **opencap** (OpenCap's Lai–Uhlrich models);
//! 2. otherwise out-of-plane leg or pelvis coordinates (`hip_adduction_r`, `pelvis_list`,
//!    `subtalar_angle_r`): **gait2392**;
//! 3. otherwise `pelvis_tilt` or `lumbar_extension`: **gait10dof18musc**;
//! 4. otherwise hip, knee and ankle only: **legs** (sitstand's own exports).

use serde::{Deserialize, Serialize};

use crate::config::{AnalyzeConfig, CoordinateSetChoice, Scenario};
use crate::joint::Joint;

/// A recognised coordinate set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CoordinateSet {
    Legs,
    Gait10dof18musc,
    Gait2392,
    Rajagopal,
    Opencap,
}

/// The direction of a full-body model family's head-arms-trunk centre of mass seen from the hip
/// joints, as a function of pelvis forward tilt P and lumbar flexion L (rad): φ = P + w L + c.
///
/// Measured in OpenSim 4.6 (`tests/opensim/check_conventions.py`): the mass-weighted centre of the
/// pelvis, torso (with head) and, in Rajagopal models, both arms, relative to the midpoint of the
/// two hip centres, over P, L ∈ {0, 15, 30, 45}°, arms at zero; least-squares fit residual below
/// 0.09°.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HatFamily {
    pub model: &'static str,
    /// ∂φ/∂L: the torso's share.
    pub lumbar_weight: f64,
    /// c: the lean of the centre of mass with pelvis and lumbar at zero (rad; negative = behind
    /// the hips).
    pub offset_rad: f64,
    /// Sagittal geometry of the family's generic model (m, body frames, coordinates zero): hip
    /// centre in the pelvis, knee centre from the hip, ankle centre from the knee.
    pub hip_in_pelvis_m: [f64; 2],
    pub knee_from_hip_m: [f64; 2],
    pub ankle_from_knee_m: [f64; 2],
}

/// gait10dof18musc (and gait2392, whose pelvis and torso it shares): w = 0.6600, c = −7.04°.
pub const GAIT_FAMILY: HatFamily = HatFamily {
    model: "gait10dof18musc",
    lumbar_weight: 0.6600,
    offset_rad: crate::interop::gait10dof18musc::HAT_COM_LEAN_AT_ZERO_RAD,
    hip_in_pelvis_m: [-0.0707, -0.0661],
    knee_from_hip_m: [-0.0045, -0.39582],
    ankle_from_knee_m: [0.0, -0.43],
};

/// Rajagopal 2016 / RajagopalLaiUhlrich 2023: w = 0.5879, c = −9.02°.
pub const RAJAGOPAL_FAMILY: HatFamily = HatFamily {
    model: "Rajagopal2016",
    lumbar_weight: 0.5879,
    offset_rad: -9.02 * std::f64::consts::PI / 180.0,
    hip_in_pelvis_m: [-0.05628, -0.07849],
    knee_from_hip_m: [0.0, -0.40443],
    ankle_from_knee_m: [-0.01, -0.4],
};

impl CoordinateSet {
    pub const ALL: [CoordinateSet; 5] = [
        CoordinateSet::Legs,
        CoordinateSet::Gait10dof18musc,
        CoordinateSet::Gait2392,
        CoordinateSet::Rajagopal,
        CoordinateSet::Opencap,
    ];

    pub fn key(self) -> &'static str {
        match self {
            CoordinateSet::Legs => "legs",
            CoordinateSet::Gait10dof18musc => "gait10dof18musc",
            CoordinateSet::Gait2392 => "gait2392",
            CoordinateSet::Rajagopal => "rajagopal",
            CoordinateSet::Opencap => "opencap",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            CoordinateSet::Legs => "hip, knee and ankle angles only (sitstand's exports)",
            CoordinateSet::Gait10dof18musc => "OpenSim gait10dof18musc",
            CoordinateSet::Gait2392 => "OpenSim gait2392",
            CoordinateSet::Rajagopal => {
                "Rajagopal 2015/2016 or RajagopalLaiUhlrich 2023 (identical coordinate names)"
            }
            CoordinateSet::Opencap => "OpenCap (Lai–Uhlrich model family, arms without wrists)",
        }
    }

    /// sitstand knee flexion = sign × `knee_angle`.
    pub fn knee_flexion_sign(self) -> f64 {
        match self {
            CoordinateSet::Legs | CoordinateSet::Gait10dof18musc | CoordinateSet::Gait2392 => -1.0,
            CoordinateSet::Rajagopal | CoordinateSet::Opencap => 1.0,
        }
    }

    /// The model family of a full-body set (`None` for legs only).
    pub fn family(self) -> Option<&'static HatFamily> {
        match self {
            CoordinateSet::Legs => None,
            CoordinateSet::Gait10dof18musc | CoordinateSet::Gait2392 => Some(&GAIT_FAMILY),
            CoordinateSet::Rajagopal | CoordinateSet::Opencap => Some(&RAJAGOPAL_FAMILY),
        }
    }

    /// Out-of-plane coordinates the set may carry (checked against a limit when present).
    pub fn out_of_plane(self) -> &'static [&'static str] {
        match self {
            CoordinateSet::Legs | CoordinateSet::Gait10dof18musc => &[],
            _ => &[
                "pelvis_list",
                "pelvis_rotation",
                "hip_adduction_r",
                "hip_rotation_r",
                "hip_adduction_l",
                "hip_rotation_l",
                "subtalar_angle_r",
                "subtalar_angle_l",
                "lumbar_bending",
                "lumbar_rotation",
            ],
        }
    }

    fn from_choice(c: CoordinateSetChoice) -> Option<CoordinateSet> {
        match c {
            CoordinateSetChoice::Auto => None,
            CoordinateSetChoice::Legs => Some(CoordinateSet::Legs),
            CoordinateSetChoice::Gait10dof18musc => Some(CoordinateSet::Gait10dof18musc),
            CoordinateSetChoice::Gait2392 => Some(CoordinateSet::Gait2392),
            CoordinateSetChoice::Rajagopal => Some(CoordinateSet::Rajagopal),
            CoordinateSetChoice::Opencap => Some(CoordinateSet::Opencap),
        }
    }

    /// The set a file's labels indicate (see the module documentation).
    pub fn recognise(labels: &[String]) -> Option<CoordinateSet> {
        let has = |l: &str| labels.iter().any(|x| x == l);
        if has("arm_flex_r") || has("elbow_flex_r") {
            Some(if has("wrist_flex_r") {
                CoordinateSet::Rajagopal
            } else {
                CoordinateSet::Opencap
            })
        } else if has("hip_adduction_r") || has("pelvis_list") || has("subtalar_angle_r") {
            Some(CoordinateSet::Gait2392)
        } else if has("pelvis_tilt") || has("lumbar_extension") {
            Some(CoordinateSet::Gait10dof18musc)
        } else if ["hip_flexion", "knee_angle", "ankle_angle"]
            .iter()
            .any(|c| has(&format!("{c}_r")) || has(&format!("{c}_l")))
        {
            Some(CoordinateSet::Legs)
        } else {
            None
        }
    }
}

/// A column and the sign turning it into sitstand's convention (value = sign × column).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    pub column: String,
    pub sign: f64,
}

/// A leg: right or left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    Right,
    Left,
}

impl Side {
    pub const BOTH: [Side; 2] = [Side::Right, Side::Left];

    pub fn key(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }

    pub fn suffix(self) -> &'static str {
        match self {
            Side::Right => "_r",
            Side::Left => "_l",
        }
    }
}

/// The columns of one leg: hip flexion, knee flexion, ankle dorsiflexion (indexed by
/// [`Joint::index`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LegColumns {
    pub side: Side,
    pub joints: [Column; 3],
}

/// Everything read from a recording's columns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mapping {
    pub set: CoordinateSet,
    /// How the set was chosen: "recognised from the column names" or "analyze.coordinate_set".
    pub chosen_by: String,
    /// Pelvis forward tilt P = −`pelvis_tilt` and lumbar flexion L = −`lumbar_extension`
    /// (full-body sets).
    pub pelvis_forward_tilt: Option<Column>,
    pub lumbar_flexion: Option<Column>,
    /// Legs present in the file, right first.
    pub legs: Vec<LegColumns>,
    /// `[analyze]` keys that override the set's columns or signs.
    pub overrides: Vec<String>,
    /// The planar model's hip against the recorded `pelvis_ty`, when the file has it and the
    /// pelvis rises (set by [`super::recognition::recognised_kinematics`]).
    #[serde(default)]
    pub pelvis_check: Option<PelvisAgreement>,
}

/// How well the planar model's hip height follows the recorded pelvis height `pelvis_ty` over a
/// recording: both move with the rises when the columns are read right.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PelvisAgreement {
    /// Pearson correlation of the two heights over every frame.
    pub correlation: f64,
    /// Their ranges (largest minus least, m).
    pub hip_range_m: f64,
    pub pelvis_range_m: f64,
}

/// Why a recording's columns cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MappingError {
    #[error("no coordinate set recognised: no hip_flexion_r/l, knee_angle_r/l or ankle_angle_r/l columns (set analyze.coordinate_set and the analyze.*_column keys for other names); the file has: {available}")]
    Unrecognised { available: String },
    #[error("no column '{column}' ({why}; coordinate set {set}); the file has: {available}")]
    Missing {
        set: &'static str,
        column: String,
        why: String,
        available: String,
    },
}

fn with_suffix(column: &str, side: Side) -> String {
    match side {
        Side::Right => column.to_string(),
        Side::Left => column
            .strip_suffix("_r")
            .map_or_else(|| column.to_string(), |s| format!("{s}_l")),
    }
}

/// The columns of a recording with `labels`, under the scenario's `[analyze]` table.
pub fn mapping(labels: &[String], analyze: &AnalyzeConfig) -> Result<Mapping, MappingError> {
    let available = || {
        std::iter::once("time")
            .chain(labels.iter().map(String::as_str))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (set, chosen_by) = match CoordinateSet::from_choice(analyze.coordinate_set) {
        Some(s) => (s, "analyze.coordinate_set"),
        None => (
            CoordinateSet::recognise(labels).ok_or_else(|| MappingError::Unrecognised {
                available: available(),
            })?,
            "recognised from the column names",
        ),
    };
    let has = |l: &str| labels.iter().any(|x| x == l);
    let default = Scenario::paper_default().analyze;
    let mut overrides = Vec::new();
    let mut right = Vec::new();
    for j in Joint::ALL {
        let (column, sign) = analyze.column(j);
        let (dc, ds) = default.column(j);
        let set_sign = if j == Joint::Knee {
            set.knee_flexion_sign()
        } else {
            1.0
        };
        let stem = j.angle_name();
        if column != dc {
            overrides.push(format!("analyze.{stem}_column"));
        }
        if sign != ds {
            overrides.push(format!("analyze.{stem}_sign"));
        }
        right.push(Column {
            column: if column != dc {
                column.to_string()
            } else {
                dc.to_string()
            },
            sign: if sign != ds { sign } else { set_sign },
        });
    }
    let mut legs = Vec::new();
    for side in Side::BOTH {
        let joints: Vec<Column> = right
            .iter()
            .map(|c| Column {
                column: with_suffix(&c.column, side),
                sign: c.sign,
            })
            .collect();
        if joints.iter().all(|c| has(&c.column)) {
            legs.push(LegColumns {
                side,
                joints: [joints[0].clone(), joints[1].clone(), joints[2].clone()],
            });
        }
    }
    if legs.is_empty() {
        let (j, missing) = Joint::ALL
            .iter()
            .zip(&right)
            .find(|(_, c)| !has(&c.column))
            .map(|(j, c)| (*j, c.column.clone()))
            .unwrap_or((Joint::Hip, right[0].column.clone()));
        return Err(MappingError::Missing {
            set: set.key(),
            column: missing,
            why: format!(
                "configuration key analyze.{}_column; hip, knee and ankle of at least one leg, right (_r) or left (_l), are needed",
                j.angle_name()
            ),
            available: available(),
        });
    }
    let trunk = |column: &str, why: &str| -> Result<Option<Column>, MappingError> {
        if set == CoordinateSet::Legs {
            return Ok(None);
        }
        if !has(column) {
            return Err(MappingError::Missing {
                set: set.key(),
                column: column.to_string(),
                why: why.to_string(),
                available: available(),
            });
        }
        Ok(Some(Column {
            column: column.to_string(),
            sign: -1.0,
        }))
    };
    Ok(Mapping {
        set,
        chosen_by: chosen_by.to_string(),
        pelvis_forward_tilt: trunk(
            "pelvis_tilt",
            "the pelvis orientation, which every segment's starts from",
        )?,
        lumbar_flexion: trunk("lumbar_extension", "the torso orientation, for the HAT's")?,
        legs,
        overrides,
        pelvis_check: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    const LEGS: &str =
        "hip_flexion_r knee_angle_r ankle_angle_r hip_flexion_l knee_angle_l ankle_angle_l";

    #[test]
    fn sets_are_recognised_by_their_columns() {
        let cases = [
            (LEGS.to_string(), CoordinateSet::Legs),
            (format!("pelvis_tilt pelvis_tx pelvis_ty {LEGS} lumbar_extension"), CoordinateSet::Gait10dof18musc),
            (format!("pelvis_tilt pelvis_list pelvis_rotation {LEGS} hip_adduction_r subtalar_angle_r lumbar_extension lumbar_bending"), CoordinateSet::Gait2392),
            (format!("pelvis_tilt {LEGS} lumbar_extension arm_flex_r elbow_flex_r wrist_flex_r"), CoordinateSet::Rajagopal),
            (format!("pelvis_tilt {LEGS} lumbar_extension arm_flex_r elbow_flex_r pro_sup_r"), CoordinateSet::Opencap),
        ];
        let a = Scenario::paper_default().analyze;
        for (l, set) in cases {
            let m = mapping(&labels(&l), &a).unwrap();
            assert_eq!(m.set, set, "{l}");
            assert_eq!(m.legs.len(), 2);
            assert_eq!(m.legs[1].joints[1].column, "knee_angle_l");
            assert_eq!(m.legs[0].joints[1].sign, set.knee_flexion_sign());
            assert_eq!(m.pelvis_forward_tilt.is_some(), set != CoordinateSet::Legs);
            assert!(m.overrides.is_empty());
        }
        assert!(matches!(
            mapping(&labels("time_x a b"), &a),
            Err(MappingError::Unrecognised { .. })
        ));
    }

    #[test]
    fn full_body_sets_need_pelvis_and_lumbar() {
        let a = Scenario::paper_default().analyze;
        let e = mapping(
            &labels(&format!("pelvis_tilt {LEGS} arm_flex_r wrist_flex_r")),
            &a,
        )
        .unwrap_err();
        assert!(
            matches!(&e, MappingError::Missing { set: "rajagopal", column, .. } if column == "lumbar_extension"),
            "{e}"
        );
        let e = mapping(
            &labels(&format!("{LEGS} hip_adduction_r lumbar_extension")),
            &a,
        )
        .unwrap_err();
        assert!(e.to_string().contains("'pelvis_tilt'"), "{e}");
    }

    #[test]
    fn analyze_keys_override_the_recognised_set() {
        let s = Scenario::from_overrides_str(
            "[analyze]\nknee_flexion_sign = 1.0\nhip_flexion_column = \"hip_flex_r\"\n",
            "t",
        )
        .unwrap();
        let m = mapping(
            &labels("pelvis_tilt lumbar_extension hip_flex_r knee_angle_r ankle_angle_r"),
            &s.analyze,
        )
        .unwrap();
        assert_eq!(m.set, CoordinateSet::Gait10dof18musc);
        assert_eq!(m.legs.len(), 1, "only the right leg is complete");
        assert_eq!(m.legs[0].joints[0].column, "hip_flex_r");
        assert_eq!(m.legs[0].joints[1].sign, 1.0);
        assert_eq!(
            m.overrides,
            ["analyze.hip_flexion_column", "analyze.knee_flexion_sign"]
        );
        let forced =
            Scenario::from_overrides_str("[analyze]\ncoordinate_set = \"opencap\"\n", "t").unwrap();
        let m = mapping(
            &labels(&format!("pelvis_tilt lumbar_extension {LEGS}")),
            &forced.analyze,
        )
        .unwrap();
        assert_eq!(
            (m.set, m.chosen_by.as_str()),
            (CoordinateSet::Opencap, "analyze.coordinate_set")
        );
        assert_eq!(m.legs[0].joints[1].sign, 1.0);
    }

    #[test]
    fn export_coordinates_read_back_as_the_legs_set() {
        use crate::interop::mapping::{EXPORT_COORDINATES, SIDES};
        use crate::joint::JointAngles;
        let q = JointAngles::new(2.0, 1.9, 0.6);
        let names: Vec<String> = SIDES
            .iter()
            .flat_map(|s| EXPORT_COORDINATES.iter().map(move |c| c.name(s)))
            .collect();
        let m = mapping(&names, &Scenario::paper_default().analyze).unwrap();
        assert_eq!(m.set, CoordinateSet::Legs);
        for leg in &m.legs {
            for (c, col) in EXPORT_COORDINATES.iter().zip(&leg.joints) {
                assert_eq!(
                    col.column,
                    c.name(leg.side.suffix().trim_start_matches('_'))
                );
                assert_eq!(col.sign * c.value(&q), q.get(c.joint));
            }
        }
    }
}
