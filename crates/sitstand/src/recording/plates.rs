//! The force plates of a recording at its frames, the feet's place on them, and each leg's
//! bottom-up inverse dynamics and residual over a rise ([`super::bottom_up`]).
//!
//! Each plate's F_x, F_y and moment about the lab origin (linear in the recorded values,
//! [`crate::interop::grf`]) are low-pass filtered at the force file's own rate with the
//! kinematics' filter and interpolated linearly to the motion's frames.

use serde::{Deserialize, Serialize};

use super::bottom_up::{bottom_up, Residual, ResidualSummary};
use super::coordinates::{HatFamily, Side};
use super::person::Person;
use super::segments::{Kinematics, LegKinematics};
use super::RecordingError;
use crate::body::kinematics::pose;
use crate::body::BodyModel;
use crate::dynamics::JointLoads;
use crate::interop::filter::LowPass;
use crate::interop::grf::{GroundReactions, PlateSide};
use crate::interop::measured::MotionError;
use crate::interop::sto::Layout;
use crate::study::prepare::PreparedFrame;

/// Bottom-up inverse dynamics of one leg over a rise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LegResidual {
    pub plate: String,
    /// The plate carried both feet: this leg took half its load.
    pub shared_plate: bool,
    /// The ankle's place in the lab (m), as used, and its spread over the rise (SD, m).
    pub ankle_in_lab_m: [f64; 2],
    pub ankle_in_lab_sd_m: [f64; 2],
    pub frames: Vec<Residual>,
    pub summary: ResidualSummary,
}

/// The ground reaction resampled at the motion's times (NaN outside the force file).
pub struct Plates {
    /// Per plate: side, Fx, Fy, M about the lab origin, at every motion frame.
    pub loads: Vec<(PlateSide, String, Vec<[f64; 3]>)>,
    pub first_s: f64,
    pub last_s: f64,
}

pub fn resample(
    grf: &GroundReactions,
    layout: &Layout,
    filter: Option<&LowPass>,
    times: &[f64],
) -> Result<Plates, RecordingError> {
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
        loads.push((p.side, p.prefix.clone(), at));
    }
    Ok(Plates {
        loads,
        first_s: gt.first().copied().unwrap_or(0.0),
        last_s: gt.last().copied().unwrap_or(0.0),
    })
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
    let (side, prefix, load) = plates.loads.iter().find(|(s, _, _)| {
        *s == PlateSide::Both || (*s == PlateSide::Right) == (leg.side == Side::Right)
    })?;
    let ankles = ankle_in_lab(kin, leg, person, family, body)?;
    let share = if *side == PlateSide::Both { 0.5 } else { 1.0 };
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
            let [fx, fy, mo] = load[i].map(|v| v * share);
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
            plate: prefix.clone(),
            shared_plate: *side == PlateSide::Both,
            ankle_in_lab_m: am,
            ankle_in_lab_sd_m: [sd(0), sd(1)],
            frames,
            summary,
        },
        loads,
    ))
}
