//! The force plates of a recording at its frames, the feet's place on them, and each leg's
//! bottom-up inverse dynamics and residual over a rise ([`super::bottom_up`]).
//!
//! Each plate's F_x, F_y and moment about the lab origin (linear in the recorded values,
//! [`crate::interop::grf`]) are low-pass filtered at the force file's own rate with the
//! kinematics' filter and interpolated linearly to the motion's frames; each is then assigned to
//! a foot, both feet, the seat or nothing by its position ([`super::plate_assignment`]), and the
//! plates under one foot (or the seat) are summed. The seat's load is kept apart
//! ([`Plates::seat`]): the feet's plates alone carry the legs' bottom-up inverse dynamics.

use serde::{Deserialize, Serialize};

use super::bottom_up::{bottom_up, Residual, ResidualSummary};
use super::coordinates::{HatFamily, Side};
use super::person::Person;
use super::plate_assignment::{assign, Placement, PlateAssignment, PlateChoice, PlateRole};
use super::segments::{Kinematics, LegKinematics};
use super::RecordingError;
use crate::body::kinematics::pose;
use crate::body::BodyModel;
use crate::dynamics::JointLoads;
use crate::interop::filter::LowPass;
use crate::interop::grf::GroundReactions;
use crate::interop::measured::MotionError;
use crate::interop::sto::{Layout, StoTable};
use crate::study::prepare::PreparedFrame;

/// Bottom-up inverse dynamics of one leg over a rise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LegResidual {
    /// The plate(s) under this foot, `+`-joined (with those under both feet).
    pub plate: String,
    /// A plate carried both feet: this leg took half its load (beside its own plates' whole).
    pub shared_plate: bool,
    /// The ankle's place in the lab (m), as used, and its spread over the rise (SD, m).
    pub ankle_in_lab_m: [f64; 2],
    pub ankle_in_lab_sd_m: [f64; 2],
    pub frames: Vec<Residual>,
    pub summary: ResidualSummary,
}

/// The plates under one foot (or both feet), summed, at the motion's frames.
#[derive(Debug, Clone, PartialEq)]
pub struct FootLoad {
    /// `Right`, `Left` or `Both` (each leg takes half).
    pub side: PlateRole,
    pub prefixes: Vec<String>,
    /// F_x, F_y (N) and the moment about the lab origin M_z (N·m) at every motion frame.
    pub at: Vec<[f64; 3]>,
}

/// The seat's plates, summed, at the motion's frames: the measured seat reaction.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatLoad {
    pub prefixes: Vec<String>,
    /// F_x, F_y (N) and the moment about the lab origin M_z (N·m) at every motion frame.
    pub at: Vec<[f64; 3]>,
    /// The seat surface's height: the median recorded point y over the plates' loaded rows (m).
    pub surface_height_m: f64,
}

impl SeatLoad {
    /// Below this vertical force (N) the seat's centre of pressure is not defined.
    pub const MIN_FY_N: f64 = crate::interop::grf::EMPTY_PLATE_N;

    /// The seat's centre of pressure x at frame `i` on its surface (m, lab), from
    /// M_z = x F_y − y_s F_x (free torque about the vertical axis left out):
    /// x = (M_z + y_s F_x) / F_y; `None` while F_y < [`SeatLoad::MIN_FY_N`].
    pub fn centre_of_pressure_x_m(&self, i: usize) -> Option<f64> {
        let [fx, fy, m] = *self.at.get(i)?;
        (fy >= Self::MIN_FY_N).then(|| (m + self.surface_height_m * fx) / fy)
    }
}

/// The ground reaction resampled at the motion's times (NaN outside the force file): the feet's
/// plates by foot, and the seat's apart.
#[derive(Debug, Clone, PartialEq)]
pub struct Plates {
    /// Right, left and/or both feet (at most one entry each).
    pub feet: Vec<FootLoad>,
    /// The seat plate(s), when the force file has a loaded one.
    pub seat: Option<SeatLoad>,
    pub first_s: f64,
    pub last_s: f64,
}

impl Plates {
    /// The feet plates' summed vertical force at frame `i` (N; the seat plate not included).
    pub fn feet_vertical_n(&self, i: usize) -> f64 {
        self.feet.iter().map(|f| f.at[i][1]).sum()
    }
}

/// Each plate of `grf` low-pass filtered and interpolated to `times`: F_x, F_y, M_z.
pub fn resample_each(
    grf: &GroundReactions,
    layout: &Layout,
    filter: Option<&LowPass>,
    times: &[f64],
) -> Result<Vec<Vec<[f64; 3]>>, RecordingError> {
    let gt = &grf.time_s;
    let n = gt.len();
    let dt = if n > 1 {
        (gt[n - 1] - gt[0]) / (n - 1) as f64
    } else {
        0.0
    };
    let smooth = |x: &[f64]| -> Result<Vec<f64>, RecordingError> {
        match filter {
            Some(f) => crate::interop::filter::smooth_and_differentiate(x, dt, Some(f))
                .map(|d| d.value)
                .map_err(|e| RecordingError::GrfSignal {
                    line: layout.first_row_line,
                    source: MotionError::Filter {
                        line: layout.first_row_line,
                        source: e,
                    },
                }),
            None => Ok(x.to_vec()),
        }
    };
    let mut loads = Vec::new();
    for p in &grf.plates {
        if p.empty {
            loads.push(vec![[0.0; 3]; times.len()]);
            continue;
        }
        let fx = smooth(&p.force_x_n)?;
        let fy = smooth(&p.force_y_n)?;
        let mz = smooth(&p.moment_z_nm)?;
        let at: Vec<[f64; 3]> = times
            .iter()
            .map(|&t| {
                if n == 0 || t < gt[0] - 1e-9 || t > gt[n - 1] + 1e-9 {
                    return [f64::NAN; 3];
                }
                let k = gt.partition_point(|&x| x <= t).clamp(1, n.max(2) - 1);
                let (t0, t1) = (gt[k - 1], gt[k.min(n - 1)]);
                let s = if t1 > t0 {
                    ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let l = |v: &[f64]| v[k - 1] + (v[k.min(n - 1)] - v[k - 1]) * s;
                [l(&fx), l(&fy), l(&mz)]
            })
            .collect();
        loads.push(at);
    }
    Ok(loads)
}

/// The plates resampled and summed by where they were assigned.
pub fn group(
    grf: &GroundReactions,
    each: &[Vec<[f64; 3]>],
    assignments: &[PlateAssignment],
    frames: usize,
) -> Plates {
    let gt = &grf.time_s;
    let mut feet: Vec<FootLoad> = Vec::new();
    let mut seat: Option<SeatLoad> = None;
    let mut seat_heights = Vec::new();
    for ((p, a), at) in grf.plates.iter().zip(assignments).zip(each) {
        let add = |sum: &mut Vec<[f64; 3]>| {
            for (s, v) in sum.iter_mut().zip(at) {
                for j in 0..3 {
                    s[j] += v[j];
                }
            }
        };
        match a.side {
            PlateRole::Ignored => {}
            PlateRole::Seat => {
                let s = seat.get_or_insert_with(|| SeatLoad {
                    prefixes: Vec::new(),
                    at: vec![[0.0; 3]; frames],
                    surface_height_m: 0.0,
                });
                s.prefixes.push(p.prefix.clone());
                add(&mut s.at);
                if let Some([_, y]) = p.centre_of_pressure_m {
                    seat_heights.push(y);
                }
            }
            side => {
                let i = match feet.iter().position(|f| f.side == side) {
                    Some(i) => i,
                    None => {
                        feet.push(FootLoad {
                            side,
                            prefixes: Vec::new(),
                            at: vec![[0.0; 3]; frames],
                        });
                        feet.len() - 1
                    }
                };
                feet[i].prefixes.push(p.prefix.clone());
                add(&mut feet[i].at);
            }
        }
    }
    if let Some(s) = &mut seat {
        s.surface_height_m = if seat_heights.is_empty() {
            0.0
        } else {
            seat_heights.iter().sum::<f64>() / seat_heights.len() as f64
        };
    }
    Plates {
        feet,
        seat,
        first_s: gt.first().copied().unwrap_or(0.0),
        last_s: gt.last().copied().unwrap_or(0.0),
    }
}

/// The feet and hips in the lab at every frame, for the plates' assignment: each leg's ankle
/// ([`ankle_in_lab`]), the hip centres' x (the ankle's x minus the hip's distance behind it, mean
/// of the legs) and `pelvis_tz` when the motion has it (full-body sets).
pub fn placement(
    kin: &Kinematics,
    motion: &StoTable,
    person: &Person,
    family: Option<&HatFamily>,
    body: &BodyModel,
) -> Option<Placement> {
    let mut ankles = Vec::new();
    let n = kin.time_s.len();
    let mut hip = vec![0.0; n];
    for leg in &kin.legs {
        let a = ankle_in_lab(kin, leg, person, family, body)?;
        for i in 0..n {
            hip[i] += (a[i][0] - leg.hip_behind_ankle_m[i]) / kin.legs.len() as f64;
        }
        ankles.push((leg.side, a.iter().map(|p| p[0]).collect()));
    }
    Some(Placement {
        ankles_x_m: ankles,
        hip_x_m: hip,
        pelvis_z_m: family
            .and_then(|_| motion.column("pelvis_tz"))
            .filter(|c| c.len() == n)
            .map(<[f64]>::to_vec),
        heel_x_m: body.foot.heel_x_m,
        toe_x_m: body.foot.toe_x_m,
    })
}

/// The force file's plates at the motion's frames, each assigned to a foot, both feet, the
/// seat or ignored ([`super::plate_assignment`]), with the assignment as stored.
#[allow(clippy::too_many_arguments)]
pub fn measured_plates(
    grf: &GroundReactions,
    layout: &Layout,
    filter: Option<&LowPass>,
    kin: &Kinematics,
    motion: &StoTable,
    person: &Person,
    family: Option<&HatFamily>,
    body: &BodyModel,
    given: &[PlateChoice],
    set: &'static str,
) -> Result<(Plates, Vec<PlateAssignment>), RecordingError> {
    let each = resample_each(grf, layout, filter, &kin.time_s)?;
    let fy: Vec<Vec<f64>> = each
        .iter()
        .map(|v| v.iter().map(|x| x[1]).collect())
        .collect();
    let place =
        placement(kin, motion, person, family, body).ok_or(RecordingError::GrfUnplaced { set })?;
    let assignments = assign(grf, &fy, &place, given).map_err(RecordingError::Plate)?;
    Ok((
        group(grf, &each, &assignments, kin.time_s.len()),
        assignments,
    ))
}

/// The ankle's place in the lab at each frame of a leg: the legs set puts it at sitstand's own
/// (x = 0, ankle height), as its exported model does; a full-body set walks the model family's
/// (or `--model`'s) sagittal geometry down from `pelvis_tx/ty`.
fn ankle_in_lab(
    kin: &Kinematics,
    leg: &LegKinematics,
    person: &Person,
    family: Option<&HatFamily>,
    body: &BodyModel,
) -> Option<Vec<[f64; 2]>> {
    let Some(fam) = family else {
        return Some(vec![[0.0, body.foot.ankle_height_m]; leg.states.len()]);
    };
    let [px, py] = kin.pelvis_position_m.as_ref()?;
    let pelvis = kin.pelvis_lean_rad.as_ref()?;
    let (hip, knee, ankle) = match person.model() {
        Some(m) => (
            m.hip_in_pelvis_m.unwrap_or(fam.hip_in_pelvis_m),
            m.knee_from_hip_m,
            m.ankle_from_knee_m,
        ),
        None => {
            let len = |v: [f64; 2]| v[0].hypot(v[1]);
            let s = (body.thigh.length_m + body.shank.length_m)
                / (len(fam.knee_from_hip_m) + len(fam.ankle_from_knee_m));
            let sc = |v: [f64; 2]| [v[0] * s, v[1] * s];
            (
                sc(fam.hip_in_pelvis_m),
                sc(fam.knee_from_hip_m),
                sc(fam.ankle_from_knee_m),
            )
        }
    };
    // A body vector v turned by the body's counter-clockwise pitch ψ.
    let rot = |v: [f64; 2], psi: f64| {
        let (s, c) = psi.sin_cos();
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    };
    Some(
        leg.states
            .iter()
            .enumerate()
            .map(|(i, st)| {
                let q = st.angles;
                let (alpha, beta) = (q.knee() - q.ankle(), q.ankle());
                let h = rot(hip, -pelvis[i]);
                let k = rot(knee, alpha);
                let a = rot(ankle, -beta);
                [px[i] + h[0] + k[0] + a[0], py[i] + h[1] + k[1] + a[1]]
            })
            .collect(),
    )
}

/// One leg's bottom-up inverse dynamics over frames `f0..=f1` — its loads per frame — and its
/// residual against the `top_down` frames (`top_down[i]` is frame `f0 + i`), summarised from
/// frame `seat_off` on (before it the seat carries part of the body, which the top-down pass
/// leaves out: the residual there is the seat's reaction); `None` without a plate under that
/// foot or a place for it in the lab.
#[allow(clippy::too_many_arguments)]
pub fn leg_residual(
    plates: &Plates,
    kin: &Kinematics,
    leg: &LegKinematics,
    person: &Person,
    family: Option<&HatFamily>,
    body: &BodyModel,
    top_down: &[PreparedFrame],
    f0: usize,
    f1: usize,
    seat_off: usize,
) -> Option<(LegResidual, Vec<JointLoads>)> {
    // This foot's plates, and half of those under both feet.
    let own = match leg.side {
        Side::Right => PlateRole::Right,
        Side::Left => PlateRole::Left,
    };
    let under: Vec<(&FootLoad, f64)> = plates
        .feet
        .iter()
        .filter_map(|f| match f.side {
            s if s == own => Some((f, 1.0)),
            PlateRole::Both => Some((f, 0.5)),
            _ => None,
        })
        .collect();
    if under.is_empty() {
        return None;
    }
    let shared = under.iter().any(|(f, _)| f.side == PlateRole::Both);
    let prefix = under
        .iter()
        .flat_map(|(f, _)| f.prefixes.iter().map(String::as_str))
        .collect::<Vec<_>>()
        .join("+");
    let load: Vec<[f64; 3]> = (0..kin.time_s.len())
        .map(|i| {
            let mut sum = [0.0; 3];
            for (f, share) in &under {
                for (s, v) in sum.iter_mut().zip(f.at[i]) {
                    *s += share * v;
                }
            }
            sum
        })
        .collect();
    let ankles = ankle_in_lab(kin, leg, person, family, body)?;
    let m = (f1 - f0 + 1) as f64;
    let mean = |c: usize| ankles[f0..=f1].iter().map(|a| a[c]).sum::<f64>() / m;
    let am = [mean(0), mean(1)];
    let sd = |c: usize| {
        (ankles[f0..=f1]
            .iter()
            .map(|a| (a[c] - am[c]).powi(2))
            .sum::<f64>()
            / m)
            .sqrt()
    };
    let mut loads = Vec::with_capacity(f1 + 1 - f0);
    let frames: Vec<Residual> = (f0..=f1)
        .zip(top_down)
        .map(|(i, fd)| {
            let s = &leg.states[i];
            let ps = pose(body, &s.angles, &s.velocities, &s.accelerations);
            let [fx, fy, mo] = load[i];
            // The moment about the ankle: M_a = M_O − a_lab × F.
            let m_ankle = mo - (am[0] * fy - am[1] * fx);
            let bu = bottom_up(body, &ps, [fx, fy], m_ankle);
            loads.push(bu);
            Residual {
                time_s: kin.time_s[i],
                bottom_up_moments_nm: bu.moments_nm,
                top_down_moments_nm: fd.moments_nm,
                force_n: [
                    bu.hip_force_n[0] - fd.hip_force_n[0],
                    bu.hip_force_n[1] - fd.hip_force_n[1],
                ],
                moments_nm: [0, 1, 2].map(|j| bu.moments_nm[j] - fd.moments_nm[j]),
            }
        })
        .collect();
    let summary = ResidualSummary::of(&frames[seat_off.clamp(f0, f1) - f0..], body);
    Some((
        LegResidual {
            plate: prefix,
            shared_plate: shared,
            ankle_in_lab_m: am,
            ankle_in_lab_sd_m: [sd(0), sd(1)],
            frames,
            summary,
        },
        loads,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interop::grf::Plate;
    use crate::recording::plate_assignment::PlateRule;

    fn plate(prefix: &str, fx: f64, fy: f64, x: f64, y: f64) -> Plate {
        Plate {
            prefix: prefix.into(),
            label: None,
            force_x_n: vec![fx; 3],
            force_y_n: vec![fy; 3],
            moment_z_nm: vec![x * fy - y * fx; 3],
            peak_force_n: fx.hypot(fy),
            empty: fy == 0.0,
            loaded_rows: 3,
            centre_of_pressure_m: Some([x, y]),
            centre_of_pressure_z_m: None,
        }
    }

    fn assigned(prefix: &str, side: PlateRole) -> PlateAssignment {
        PlateAssignment {
            prefix: prefix.into(),
            side,
            rule: PlateRule::Given,
            reason: String::new(),
            label: None,
            peak_force_n: 0.0,
            centre_of_pressure_m: None,
        }
    }

    #[test]
    fn plates_are_summed_by_place_and_the_seat_is_kept_apart() {
        let grf = GroundReactions {
            time_s: vec![0.0, 0.01, 0.02],
            plates: vec![
                plate("a", 1.0, 200.0, 0.05, 0.0),
                plate("b", 2.0, 100.0, 0.15, 0.0),
                plate("c", 0.0, 300.0, 0.0, 0.0),
                plate("seat", 10.0, 400.0, -0.4, 0.45),
                plate("x", 0.0, 0.0, 0.0, 0.0),
            ],
        };
        let layout = Layout {
            endheader_line: 1,
            labels_line: 2,
            first_row_line: 3,
        };
        let each = resample_each(&grf, &layout, None, &[0.0, 0.005, 0.02]).unwrap();
        let a = [
            assigned("a", PlateRole::Right),
            assigned("b", PlateRole::Right),
            assigned("c", PlateRole::Left),
            assigned("seat", PlateRole::Seat),
            assigned("x", PlateRole::Ignored),
        ];
        let p = group(&grf, &each, &a, 3);
        assert_eq!(p.feet.len(), 2);
        assert_eq!(p.feet[0].prefixes, ["a", "b"]);
        assert_eq!(p.feet[0].at[1], [3.0, 300.0, 0.05 * 200.0 + 0.15 * 100.0]);
        // Σ F_y of the feet leaves the seat out.
        assert_eq!(p.feet_vertical_n(2), 600.0);
        let s = p.seat.as_ref().unwrap();
        assert_eq!(s.at[0][1], 400.0);
        assert_eq!(s.surface_height_m, 0.45);
        // x = (M + y_s F_x) / F_y recovers the seat's point.
        assert!((s.centre_of_pressure_x_m(0).unwrap() + 0.4).abs() < 1e-12);
    }
}
