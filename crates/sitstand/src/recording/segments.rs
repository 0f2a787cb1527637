//! Segment orientations from a recording's coordinates, and the joint states of sitstand's
//! planar model that reproduce them.
//!
//! Leans are sagittal rotations from vertical, forward positive (rad). For a full-body set
//! (conventions in [`super::coordinates`]):
//!
//! - pelvis P = −`pelvis_tilt`; torso T = P + L with lumbar flexion L = −`lumbar_extension`;
//! - HAT φ: `hat_com` (default) P + w L + c, the direction of the family's head-arms-trunk
//!   centre of mass from the hips ([`super::coordinates::HatFamily`]); `pelvis` P; `torso` T;
//! - thigh α = h − P (h hip flexion: the thigh's forward swing from hanging down), shank
//!   β = k − α (k knee flexion: the knee ahead of the ankle), foot pitch f = d − β (d the recorded
//!   ankle dorsiflexion; toes up positive, 0 = flat as in the model's default pose).
//!
//! sitstand's model has the foot flat and the chain hip–knee–ankle in its own angles, with
//! φ = θ_h − θ_k + θ_a, α = θ_k − θ_a, β = θ_a ([`crate::body::kinematics`]); the segment
//! orientations above are reproduced by θ_a = β, θ_k = k, θ_h = φ + α. The recorded ankle angle
//! then only tells whether the foot is flat (f ≈ 0). For the **legs** set (hip, knee and ankle
//! only) the angles are sitstand's directly and the HAT lean follows from the flat foot.
//!
//! The combinations are linear in the columns, so they are formed first and then filtered and
//! differentiated ([`crate::interop::filter`]) — the same as filtering each column. Each
//! segment's orientation is the sum of the sagittal joint rotations above it; out-of-plane
//! rotations (pelvis list and rotation, hip adduction and rotation, lumbar bending and rotation,
//! subtalar) are ignored, and reported when large.

use serde::{Deserialize, Serialize};

use super::coordinates::{Column, CoordinateSet, HatFamily, Mapping, Side};
use crate::body::kinematics::pose;
use crate::body::BodyModel;
use crate::config::HatReference;
use crate::interop::filter::{smooth_and_differentiate, Differentiated, LowPass};
use crate::interop::measured::{
    check_joint_angles, in_degrees, radians_under_degrees, uniform_time_step, MotionError,
};
use crate::interop::sto::{Layout, StoTable};
use crate::joint::{Joint, JointAngles};
use crate::trajectory::JointState;

/// One leg's kinematics over every frame of the recording.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LegKinematics {
    pub side: Side,
    /// sitstand's joint states (filtered angles, velocities, accelerations).
    pub states: Vec<JointState>,
    /// Foot pitch f = d − β (rad, toes up positive; full-body sets), filtered.
    pub foot_pitch_rad: Option<Vec<f64>>,
    /// Hip joint centre of sitstand's planar leg: height above the floor, its vertical velocity
    /// and acceleration (m, m/s, m/s²), and its distance behind the ankle (m).
    pub hip_height_m: Vec<f64>,
    pub hip_vertical_velocity_m_per_s: Vec<f64>,
    pub hip_vertical_acceleration_m_per_s2: Vec<f64>,
    pub hip_behind_ankle_m: Vec<f64>,
    /// Vertical acceleration of the whole body's centre of mass in this leg's planar model
    /// (HAT, both legs alike, feet still; m/s²).
    pub com_vertical_acceleration_m_per_s2: Vec<f64>,
}

/// A recording's kinematics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    pub time_s: Vec<f64>,
    pub sample_rate_hz: f64,
    /// Samples added by reflection at each end before filtering (0 without a filter).
    pub padding_samples: usize,
    /// Pelvis and torso leans (rad, filtered; full-body sets).
    pub pelvis_lean_rad: Option<Vec<f64>>,
    pub torso_lean_rad: Option<Vec<f64>>,
    /// The HAT's lean φ as sitstand uses it (rad, filtered; the first leg's for the legs set).
    pub hat_lean_rad: Vec<f64>,
    /// `pelvis_tx`, `pelvis_ty` (m, filtered), when present.
    pub pelvis_position_m: Option<[Vec<f64>; 2]>,
    pub legs: Vec<LegKinematics>,
    /// Out-of-plane coordinates present in the file (rad, as recorded).
    pub out_of_plane: Vec<(String, Vec<f64>)>,
    pub warnings: Vec<String>,
}

/// How a recording is read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReadSettings {
    pub hat_reference: HatReference,
    /// `None`: no filtering.
    pub filter: Option<LowPass>,
}

/// The index of a mapped column among the table's data columns.
fn column_index(table: &StoTable, c: &Column) -> usize {
    table
        .labels
        .iter()
        .position(|l| *l == c.column)
        .expect("the mapping only names columns the file has")
}

fn column_values(
    table: &StoTable,
    layout: &Layout,
    c: &Column,
    rotation: bool,
    in_degrees: bool,
) -> Result<Vec<f64>, MotionError> {
    let index = column_index(table, c);
    let raw = &table.columns[index];
    let scale = if rotation && in_degrees {
        c.sign * std::f64::consts::PI / 180.0
    } else {
        c.sign
    };
    let v: Vec<f64> = raw.iter().map(|x| x * scale).collect();
    if rotation {
        if let Some(i) = v.iter().position(|a| a.abs() > std::f64::consts::TAU) {
            return Err(MotionError::ImplausibleAngle {
                line: layout.row_line(i),
                column: index + 2,
                label: c.column.clone(),
                value: raw[i],
                radians: v[i],
                in_degrees: if in_degrees { "yes" } else { "no" }.into(),
            });
        }
    }
    Ok(v)
}

/// The HAT lean of pelvis tilt P and lumbar flexion L under a reference.
pub fn hat_lean(reference: HatReference, family: &HatFamily, p: f64, l: f64) -> f64 {
    match reference {
        HatReference::HatCom => p + family.lumbar_weight * l + family.offset_rad,
        HatReference::Pelvis => p,
        HatReference::Torso => p + l,
    }
}

/// Reads, combines, filters and differentiates a recording's coordinates.
pub fn kinematics(
    table: &StoTable,
    layout: &Layout,
    mapping: &Mapping,
    settings: &ReadSettings,
    body: &BodyModel,
) -> Result<Kinematics, MotionError> {
    let in_degrees = in_degrees(table, layout)?;
    let n = table.rows();
    let dt = uniform_time_step(table, layout)?;
    let t = &table.time;
    let smooth = |x: &[f64]| -> Result<Differentiated, MotionError> {
        smooth_and_differentiate(x, dt, settings.filter.as_ref()).map_err(|source| {
            MotionError::Filter {
                line: layout.first_row_line,
                source,
            }
        })
    };
    let read = |c: &Column| column_values(table, layout, c, true, in_degrees);
    let trunk = match (&mapping.pelvis_forward_tilt, &mapping.lumbar_flexion) {
        (Some(p), Some(l)) => Some((read(p)?, read(l)?)),
        _ => None,
    };
    let family = mapping.set.family();
    let mut warnings = Vec::new();
    let raw: Vec<(&str, &[f64])> = mapping
        .legs
        .iter()
        .flat_map(|leg| leg.joints.iter())
        .map(|c| {
            (
                c.column.as_str(),
                table.columns[column_index(table, c)].as_slice(),
            )
        })
        .collect();
    warnings.extend(radians_under_degrees(in_degrees, &raw));
    let mut legs = Vec::new();
    let mut hat_lean_rad = None;
    for leg in &mapping.legs {
        let h = read(&leg.joints[0])?;
        let k = read(&leg.joints[1])?;
        let d = read(&leg.joints[2])?;
        // Anatomical angles no joint reaches are refused, atypical ones warned about
        // (interop::measured::ANGLE_LIMITS_DEG, TYPICAL_ANGLES_DEG).
        for (joint, values) in Joint::ALL.into_iter().zip([&h, &k, &d]) {
            let c = &leg.joints[joint.index()];
            let column = column_index(table, c) + 2;
            if let Some(w) =
                check_joint_angles(joint, values, layout, column, &c.column, in_degrees)?
            {
                warnings.push(format!("{} {w}", leg.side.key()));
            }
        }
        let (theta, foot) = match (&trunk, family) {
            (Some((p, l)), Some(fam)) => {
                let mut th: Vec<Vec<f64>> = (0..3).map(|_| Vec::with_capacity(n)).collect();
                let mut foot = Vec::with_capacity(n);
                for i in 0..n {
                    let phi = hat_lean(settings.hat_reference, fam, p[i], l[i]);
                    let alpha = h[i] - p[i];
                    let beta = k[i] - alpha;
                    th[0].push(phi + alpha);
                    th[1].push(k[i]);
                    th[2].push(beta);
                    foot.push(d[i] - beta);
                }
                (th, Some(foot))
            }
            _ => (vec![h, k, d], None),
        };
        let diff: Vec<Differentiated> =
            theta.iter().map(|x| smooth(x)).collect::<Result<_, _>>()?;
        let states: Vec<JointState> = (0..n)
            .map(|i| JointState {
                time_s: t[i],
                angles: JointAngles([diff[0].value[i], diff[1].value[i], diff[2].value[i]]),
                velocities: JointAngles([diff[0].first[i], diff[1].first[i], diff[2].first[i]]),
                accelerations: JointAngles([
                    diff[0].second[i],
                    diff[1].second[i],
                    diff[2].second[i],
                ]),
            })
            .collect();
        let mut knee: Vec<f64> = states.iter().map(|s| s.angles.knee()).collect();
        knee.sort_by(f64::total_cmp);
        if knee[n / 2] < 0.0 {
            warnings.push(format!(
                "{} knee flexion is negative in most frames (median {:.1}°): is the knee sign right? The {} set reads {} × {} (gait10dof18musc/gait2392: −1, Rajagopal/OpenCap: +1); override with analyze.coordinate_set or analyze.knee_flexion_sign",
                leg.side.key(),
                knee[n / 2].to_degrees(),
                mapping.set.key(),
                leg.joints[1].sign,
                leg.joints[1].column
            ));
        }
        let mut leg_k = LegKinematics {
            side: leg.side,
            foot_pitch_rad: foot.map(|f| smooth(&f).map(|d| d.value)).transpose()?,
            hip_height_m: Vec::with_capacity(n),
            hip_vertical_velocity_m_per_s: Vec::with_capacity(n),
            hip_vertical_acceleration_m_per_s2: Vec::with_capacity(n),
            hip_behind_ankle_m: Vec::with_capacity(n),
            com_vertical_acceleration_m_per_s2: Vec::with_capacity(n),
            states,
        };
        let hat = body.hat.mass_kg;
        let (mt, ms) = (body.thigh.mass_kg, body.shank.mass_kg);
        let total = body.segments_mass_kg();
        for s in &leg_k.states {
            let p = pose(body, &s.angles, &s.velocities, &s.accelerations);
            leg_k.hip_height_m.push(p.hip.pos.y);
            leg_k.hip_vertical_velocity_m_per_s.push(p.hip.vel.y);
            leg_k.hip_vertical_acceleration_m_per_s2.push(p.hip.acc.y);
            leg_k.hip_behind_ankle_m.push(-p.hip.pos.x);
            leg_k.com_vertical_acceleration_m_per_s2.push(
                (hat * p.hat_com.acc.y + 2.0 * (mt * p.thigh_com.acc.y + ms * p.shank_com.acc.y))
                    / total,
            );
        }
        if hat_lean_rad.is_none() {
            hat_lean_rad = Some(
                leg_k
                    .states
                    .iter()
                    .map(|s| s.angles.hip() - s.angles.knee() + s.angles.ankle())
                    .collect(),
            );
        }
        legs.push(leg_k);
    }
    let (pelvis_lean_rad, torso_lean_rad) = match &trunk {
        Some((p, l)) => {
            let torso: Vec<f64> = p.iter().zip(l).map(|(a, b)| a + b).collect();
            (Some(smooth(p)?.value), Some(smooth(&torso)?.value))
        }
        None => (None, None),
    };
    let translation = |name: &str| -> Result<Option<Vec<f64>>, MotionError> {
        match table.column(name) {
            Some(c) if mapping.set != CoordinateSet::Legs => Ok(Some(smooth(c)?.value)),
            _ => Ok(None),
        }
    };
    let pelvis_position_m = match (translation("pelvis_tx")?, translation("pelvis_ty")?) {
        (Some(x), Some(y)) => Some([x, y]),
        _ => None,
    };
    let mut out_of_plane = Vec::new();
    for name in mapping.set.out_of_plane() {
        if table.column(name).is_some() {
            let c = Column {
                column: name.to_string(),
                sign: 1.0,
            };
            out_of_plane.push((name.to_string(), read(&c)?));
        }
    }
    let sample_rate_hz = 1.0 / dt;
    Ok(Kinematics {
        time_s: t.clone(),
        sample_rate_hz,
        padding_samples: settings
            .filter
            .map_or(0, |f| f.padding_samples(n, sample_rate_hz)),
        pelvis_lean_rad,
        torso_lean_rad,
        hat_lean_rad: hat_lean_rad.expect("a mapping has at least one leg"),
        pelvis_position_m,
        legs,
        out_of_plane,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Scenario;
    use crate::interop::filter::Padding;
    use crate::recording::coordinates::mapping;

    /// A right leg in degrees: hip 0 → 90°, knee 0 → 100° flexion (gait10dof18musc's negative
    /// knee_angle), ankle 0 → 30°, linear over 20 rows at 100 Hz.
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

    fn read(
        t: &StoTable,
        knee_sign: f64,
        filter: Option<LowPass>,
    ) -> Result<Kinematics, MotionError> {
        let mut analyze = Scenario::paper_default().analyze;
        analyze.knee_flexion_sign = knee_sign;
        let map = mapping(&t.labels, &analyze).unwrap();
        let settings = ReadSettings {
            hat_reference: HatReference::HatCom,
            filter,
        };
        kinematics(
            t,
            &layout(),
            &map,
            &settings,
            &BodyModel::from_scenario(&Scenario::paper_default()),
        )
    }

    #[test]
    fn columns_are_read_with_units_and_signs() {
        let k = read(&table(Some(true)), -1.0, None).unwrap();
        let last = k.legs[0].states.last().unwrap();
        assert!((last.angles.knee() - 100f64.to_radians()).abs() < 1e-12);
        assert!((last.angles.hip() - 90f64.to_radians()).abs() < 1e-12);
        // A linear ramp: constant velocity, zero acceleration.
        let v = 100f64.to_radians() / 0.19;
        for s in &k.legs[0].states {
            assert!((s.velocities.knee() - v).abs() < 1e-9);
            assert!(s.accelerations.knee().abs() < 1e-6);
        }
        assert!(k.warnings.is_empty(), "{:?}", k.warnings);
        // Read with Rajagopal's knee sign, the knee bends backwards by 100°, which no knee
        // does: refused, the error naming the sign's key.
        let e = read(&table(Some(true)), 1.0, None).unwrap_err();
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
        // Hyperextended by 20° at most: warnings (beyond the typical range; negative in most
        // frames) that name the sign.
        let mut t = table(Some(true));
        t.columns[1].iter_mut().for_each(|k| *k *= 0.2);
        let k = read(&t, 1.0, None).unwrap();
        assert_eq!(k.warnings.len(), 2, "{:?}", k.warnings);
        assert!(
            k.warnings.iter().all(|w| w.contains("sign")),
            "{:?}",
            k.warnings
        );
    }

    #[test]
    fn degrees_read_as_radians_are_refused_with_line_and_column() {
        // The data are in degrees but the header says radians.
        let e = read(&table(Some(false)), -1.0, None).unwrap_err();
        match &e {
            MotionError::ImplausibleAngle {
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
    fn bad_motions_name_their_line() {
        let e = read(&table(None), -1.0, None).unwrap_err();
        assert_eq!(e, MotionError::UnknownUnits { line: 6 });
        let mut t = table(Some(true));
        t.time[5] += 0.005;
        let e = read(&t, -1.0, None).unwrap_err();
        assert!(matches!(e, MotionError::NonUniform { line: 13, .. }), "{e}");
        let mut t = table(Some(true));
        t.time.truncate(4);
        for c in &mut t.columns {
            c.truncate(4);
        }
        let e = read(&t, -1.0, None).unwrap_err();
        assert!(matches!(e, MotionError::TooShort { rows: 4, .. }));
        // A cutoff above the Nyquist frequency (50 Hz here).
        let high = LowPass {
            cutoff_hz: 60.0,
            order: 4,
            padding: Padding::Even,
        };
        let e = read(&table(Some(true)), -1.0, Some(high)).unwrap_err();
        assert!(matches!(e, MotionError::Filter { line: 8, .. }), "{e}");
    }
}
