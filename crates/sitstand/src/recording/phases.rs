//! Rises in a recording: seat-off and the end of each rise, from the kinematics or from the
//! ground reaction under the feet.
//!
//! **Kinematic rule** (after OpenCap's sit-to-stand segmentation, which finds rises in the pelvis
//! height and bounds them where the upward speed crosses 0.1 m/s; see
//! `../shared/design/real-recordings.md`). Signal: the height of the hip joint centre of
//! sitstand's planar leg, y_h(t), from the filtered joint angles (the mean of both legs when both
//! are recorded), with its analytic rate v = ẏ_h and acceleration a = ÿ_h.
//!
//! 1. Candidate rises are the runs of frames with v > v₀ = 0.1 m/s. Two runs are one rise when
//!    the hip does not sink by more than 3 cm between them (a hesitation, not a sit-back).
//! 2. Seat-off is where the upward speed starts: from the up-crossing t_c of v₀ (linear
//!    interpolation between frames), the tangent is followed back to zero speed,
//!    t_so = t_c − v₀ / a(t_c) — exact for a speed that grows linearly from rest, as it does at
//!    the start of the paper's cosine movements (error ≈ ω² t_c³ / 3 ≈ 10⁻³ s) — and clamped to
//!    the last frame at which v ≤ 0 before it (and to the recording's start).
//! 3. The end of the rise is where the body stops moving, not the hip: near standing the hip
//!    barely rises while the joints still turn (the leg straightens under it). From the hip's
//!    last frame above v₀, the end is where the joints' angular speed ω = max over legs of
//!    ‖(θ̇_h, θ̇_k, θ̇_a)‖ falls below ω₀ = 0.2 rad/s (11°/s), followed along its tangent to zero:
//!    t_end = t_c + ω₀ / |ω̇(t_c)| with ω̇ = θ̇·θ̈ / ‖θ̇‖ — exact for joint speeds falling linearly
//!    to rest, as at the end of the paper's cosine movements — clamped to the frame where ω is
//!    least before it rises again (and to the recording's end). The search stops where the hip
//!    starts down again (v < −v₀: the sit-down) or the next rise starts: when the joints do not
//!    fall below ω₀ before then (a brief stand, a person swaying on their feet), the end is the
//!    frame of least ω in between, and the rise says so
//!    ([`Rise::end_least_joint_speed_rad_per_s`]). (Searching on into the sit-down took the end
//!    of a brief stand to the seated frame before the next rise: a "rise" of a few millimetres.)
//! 4. A candidate is a rise when the hip rises by at least 0.12 m from seat-off to its end
//!    (OpenCap's minimum prominence of the pelvis-height peak).
//!
//! Frame indices are those nearest to the times.
//!
//! **Force rule** (when a ground-reaction file is given). The seat's share of the body weight is
//! what the feet do not carry: S(t) = M (g + ÿ_com) − Σ F_y, with M the body mass, ÿ_com the
//! vertical acceleration of the planar model's centre of mass and F_y the plates' vertical forces.
//! Seat-off is where S, falling, crosses 5 % of body weight for the last time before the kinematic
//! seat-off + 0.3 s, followed along its tangent to zero: t_so = t_c + S(t_c) / |Ṡ(t_c)| (exact for
//! a seat unloading linearly). When S never exceeds the threshold in the second before, the
//! kinematic seat-off stands and the rise says so.

use serde::{Deserialize, Serialize};

/// Upward hip speed bounding a rise (m/s; OpenCap's threshold).
pub const RISE_SPEED_M_PER_S: f64 = 0.1;
/// Least rise of the hip from seat-off to standing (m; OpenCap's minimum prominence).
pub const MIN_RISE_M: f64 = 0.12;
/// Joint angular speed below which the body has stopped (rad/s): the end of a rise.
pub const STOP_SPEED_RAD_PER_S: f64 = 0.2;
/// Largest sink of the hip between two upward runs that are still one rise (m).
pub const MAX_HESITATION_SINK_M: f64 = 0.03;
/// Seat share (fraction of body weight) below which the seat is unloaded.
pub const SEAT_SHARE_THRESHOLD: f64 = 0.05;

/// How a rise's seat-off was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeatOffRule {
    /// The hip's upward speed (kinematics).
    HipSpeed,
    /// The seat's share of body weight from the ground reaction.
    SeatShare,
    /// Given (`--from-s`/`--to-s`).
    Given,
}

/// One rise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rise {
    pub seat_off_s: f64,
    pub end_s: f64,
    pub seat_off_frame: usize,
    pub end_frame: usize,
    pub rule: SeatOffRule,
    /// The kinematic seat-off, when another rule decided.
    pub hip_speed_seat_off_s: Option<f64>,
    /// Hip rise from seat-off to the end (m) and the peak upward hip speed (m/s).
    pub hip_rise_m: f64,
    pub peak_hip_speed_m_per_s: f64,
    /// The recording starts or ends inside the rise (its start or end is the recording's).
    pub starts_at_recording_start: bool,
    pub ends_at_recording_end: bool,
    /// When the joints never slow below [`STOP_SPEED_RAD_PER_S`] between the rise and the
    /// sit-down that follows (a brief stand, or swaying): their least speed there (rad/s), where
    /// the rise is taken to end. `None` when they stop (rule step 3).
    #[serde(default)]
    pub end_least_joint_speed_rad_per_s: Option<f64>,
}

/// The largest upward movement of the hip in a recording without a rise (for the message).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NoRise {
    pub largest_hip_rise_m: f64,
    pub peak_hip_speed_m_per_s: f64,
}

fn nearest(time: &[f64], t: f64) -> usize {
    let i = time.partition_point(|&x| x < t);
    if i == 0 {
        0
    } else if i >= time.len() {
        time.len() - 1
    } else if t - time[i - 1] <= time[i] - t {
        i - 1
    } else {
        i
    }
}

fn lerp(a: f64, b: f64, s: f64) -> f64 {
    a + (b - a) * s
}

/// Rises found from the hip's height `y`, upward speed `v` and acceleration `a`, and the joints'
/// angular speed `w` and its rate `wd`, at `time`.
pub fn kinematic_rises(
    time: &[f64],
    y: &[f64],
    v: &[f64],
    a: &[f64],
    w: &[f64],
    wd: &[f64],
) -> Result<Vec<Rise>, NoRise> {
    let n = time.len();
    let v0 = RISE_SPEED_M_PER_S;
    // Runs of v > v0.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < n {
        if v[i] > v0 {
            let start = i;
            while i + 1 < n && v[i + 1] > v0 {
                i += 1;
            }
            runs.push((start, i));
        }
        i += 1;
    }
    // Merge hesitations.
    let mut merged: Vec<(usize, usize)> = Vec::new();
    for r in runs {
        if let Some(last) = merged.last_mut() {
            let sink = y[last.1..=r.0].iter().fold(f64::INFINITY, |m, &x| m.min(x));
            if y[last.1] - sink <= MAX_HESITATION_SINK_M {
                last.1 = r.1;
                continue;
            }
        }
        merged.push(r);
    }
    let mut rises = Vec::new();
    let mut best = NoRise {
        largest_hip_rise_m: 0.0,
        peak_hip_speed_m_per_s: v.iter().fold(0.0f64, |m, &x| m.max(x)),
    };
    let merged_starts: Vec<usize> = merged.iter().map(|r| r.0).collect();
    for (i0, i1) in merged {
        // Seat-off.
        let (start_s, starts_at_start) = if i0 == 0 {
            (time[0], true)
        } else {
            let s = (v0 - v[i0 - 1]) / (v[i0] - v[i0 - 1]);
            let tc = lerp(time[i0 - 1], time[i0], s);
            let ac = lerp(a[i0 - 1], a[i0], s);
            let still = (0..i0)
                .rev()
                .find(|&k| v[k] <= 0.0)
                .map_or(time[0], |k| time[k]);
            let t = if ac > 0.0 { tc - v0 / ac } else { tc };
            (t.max(still).max(time[0]), false)
        };
        // End of the rise: the joints stop — before the hip goes down again (the sit-down).
        let w0 = STOP_SPEED_RAD_PER_S;
        let next_run = merged_starts.iter().copied().find(|&s| s > i1).unwrap_or(n);
        let descent = (i1..next_run.min(n))
            .find(|&k| v[k] < -v0)
            .unwrap_or(next_run.min(n));
        let mut least_speed = None;
        let (end_s, ends_at_end) = match (i1..descent).find(|&k| w[k] < w0) {
            None if descent >= n => (time[n - 1], true),
            None => {
                // The joints never stop while standing (a brief stand, or swaying): the end is
                // where they are slowest before the sit-down.
                let m = (i1..descent)
                    .min_by(|&p, &q| w[p].total_cmp(&w[q]))
                    .expect("the hip moves up at i1, so the descent starts after it");
                least_speed = Some(w[m]);
                (time[m], false)
            }
            Some(0) => (time[0], false),
            Some(k) => {
                let s = (w[k - 1] - w0) / (w[k - 1] - w[k]);
                let tc = lerp(time[k - 1], time[k], s);
                let rate = lerp(wd[k - 1], wd[k], s);
                // The least ω before it rises again.
                let mut m = k;
                while m + 1 < n && w[m + 1] <= w[m] {
                    m += 1;
                }
                let t = if rate < 0.0 { tc + w0 / -rate } else { tc };
                (t.min(time[m]), false)
            }
        };
        let (f0, f1) = (nearest(time, start_s), nearest(time, end_s));
        let rise_m = y[f1] - y[f0];
        let peak = v[i0..=i1].iter().fold(0.0f64, |m, &x| m.max(x));
        best.largest_hip_rise_m = best.largest_hip_rise_m.max(rise_m);
        if rise_m >= MIN_RISE_M {
            rises.push(Rise {
                seat_off_s: start_s,
                end_s,
                seat_off_frame: f0,
                end_frame: f1,
                rule: SeatOffRule::HipSpeed,
                hip_speed_seat_off_s: None,
                hip_rise_m: rise_m,
                peak_hip_speed_m_per_s: peak,
                starts_at_recording_start: starts_at_start,
                ends_at_recording_end: ends_at_end,
                end_least_joint_speed_rad_per_s: least_speed,
            });
        }
    }
    if rises.is_empty() {
        Err(best)
    } else {
        Ok(rises)
    }
}

/// Moves a rise's seat-off to where the seat share `share` (fraction of body weight, per frame)
/// falls to zero (the force rule), when it can be found; returns whether it could.
pub fn seat_off_from_share(rise: &mut Rise, time: &[f64], share: &[f64]) -> bool {
    let th = SEAT_SHARE_THRESHOLD;
    let last = nearest(time, rise.seat_off_s + 0.3);
    let first = nearest(time, rise.seat_off_s - 1.0);
    // The last down-crossing of the threshold in [first, last].
    let Some(i) = (first + 1..=last)
        .rev()
        .find(|&i| share[i - 1] > th && share[i] <= th)
    else {
        return false;
    };
    let s = (share[i - 1] - th) / (share[i - 1] - share[i]);
    let tc = lerp(time[i - 1], time[i], s);
    let slope = (share[i] - share[i - 1]) / (time[i] - time[i - 1]);
    let t = if slope < 0.0 { tc + th / -slope } else { tc };
    let t = t.min(time[last]);
    rise.hip_speed_seat_off_s = Some(rise.seat_off_s);
    rise.seat_off_s = t.max(time[0]);
    rise.seat_off_frame = nearest(time, rise.seat_off_s);
    rise.rule = SeatOffRule::SeatShare;
    true
}

/// One rise between two given times (`--from-s`/`--to-s`).
pub fn given_rise(time: &[f64], y: &[f64], v: &[f64], from_s: f64, to_s: f64) -> Rise {
    let (f0, f1) = (nearest(time, from_s), nearest(time, to_s));
    Rise {
        seat_off_s: time[f0],
        end_s: time[f1],
        seat_off_frame: f0,
        end_frame: f1,
        rule: SeatOffRule::Given,
        hip_speed_seat_off_s: None,
        hip_rise_m: y[f1] - y[f0],
        peak_hip_speed_m_per_s: v[f0..=f1].iter().fold(0.0f64, |m, &x| m.max(x)),
        starts_at_recording_start: f0 == 0,
        ends_at_recording_end: f1 + 1 == time.len(),
        end_least_joint_speed_rad_per_s: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A hip that sits, rises along a cosine from t0 for `dur` s by 0.4 m, stands, sits down;
    /// the joints turn with the same cosine (amplitude 2 rad).
    #[allow(clippy::type_complexity)]
    fn signal(
        t0: f64,
        dur: f64,
        dt: f64,
        n: usize,
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let w = PI / dur;
        let mut time = Vec::new();
        let (mut y, mut v, mut a, mut om, mut omd) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for i in 0..n {
            let t = i as f64 * dt;
            time.push(t);
            let u = t - t0;
            if u <= 0.0 || u >= dur {
                y.push(if u <= 0.0 { 0.5 } else { 0.9 });
                v.push(0.0);
                a.push(0.0);
                om.push(0.0);
                omd.push(0.0);
            } else {
                // The hip's height flattens near standing: y = 0.5 + 0.4 sin²(π u / 2T)^…
                let s = (1.0 - (w * u).cos()) / 2.0;
                y.push(0.5 + 0.4 * (2.0 * s - s * s));
                let sd = w * (w * u).sin() / 2.0;
                let sdd = w * w * (w * u).cos() / 2.0;
                v.push(0.4 * (2.0 - 2.0 * s) * sd);
                a.push(0.4 * ((2.0 - 2.0 * s) * sdd - 2.0 * sd * sd));
                om.push(2.0 * sd.abs());
                omd.push(2.0 * sdd * sd.signum());
            }
        }
        (time, y, v, a, om, omd)
    }

    #[test]
    fn seat_off_and_end_of_a_cosine_rise_within_a_millisecond() {
        let (t, y, v, a, w, wd) = signal(1.0, 1.55, 0.01, 400);
        let r = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap();
        assert_eq!(r.len(), 1);
        assert!((r[0].seat_off_s - 1.0).abs() < 1e-3, "{:?}", r[0]);
        assert!((r[0].end_s - 2.55).abs() < 1e-3, "{:?}", r[0]);
        assert_eq!((r[0].seat_off_frame, r[0].end_frame), (100, 255));
        assert!(!r[0].starts_at_recording_start && !r[0].ends_at_recording_end);
    }

    #[test]
    fn a_rise_from_the_first_frame_to_the_last() {
        let (t, y, v, a, w, wd) = signal(0.0, 1.55, 0.01, 156);
        let r = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap();
        assert_eq!((r[0].seat_off_frame, r[0].end_frame), (0, 155));
    }

    /// Sit (0.5 m) → rise along a cosine over 1 s → stand for `stand` s → sit down along a
    /// cosine over 1 s → sit, twice; the joints never slower than `sway` rad/s (a person
    /// swaying, never still).
    #[allow(clippy::type_complexity)]
    fn cycles(
        stand: f64,
        sway: f64,
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let dt = 0.01;
        let period = 1.0 + 1.0 + stand + 1.0 + 1.0;
        let n = (2.0 * period / dt) as usize;
        let w = PI;
        let mut out: (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) =
            Default::default();
        for i in 0..n {
            let t = i as f64 * dt;
            let u = t % period;
            // (height, speed, acceleration) of a 0.4 m cosine ramp at phase s ∈ [0, 1] of 1 s.
            let ramp = |s: f64, up: bool| {
                let k = if up { 1.0 } else { -1.0 };
                let y = 0.2 * (1.0 - (w * s).cos());
                (
                    if up { 0.5 + y } else { 0.9 - y },
                    k * 0.2 * w * (w * s).sin(),
                    k * 0.2 * w * w * (w * s).cos(),
                )
            };
            let (y, v, a) = if u < 1.0 {
                (0.5, 0.0, 0.0)
            } else if u < 2.0 {
                ramp(u - 1.0, true)
            } else if u < 2.0 + stand {
                (0.9, 0.0, 0.0)
            } else if u < 3.0 + stand {
                ramp(u - 2.0 - stand, false)
            } else {
                (0.5, 0.0, 0.0)
            };
            out.0.push(t);
            out.1.push(y);
            out.2.push(v);
            out.3.push(a);
            out.4.push(sway + 2.0 * v.abs());
            out.5.push(0.0);
        }
        out
    }

    #[test]
    fn regression_a_brief_stand_whose_joints_never_stop_is_a_rise_not_a_few_millimetres() {
        // STSAsym1_ik.mot (opencap_lab_p4): the person stands for ~0.3 s, never still, before
        // sitting down again. The end of the rise was searched on into the sit-down, up to the
        // seated frame before the next rise: "no rise found: the hip rises by at most 0.006 m".
        let (t, y, v, a, w, wd) = cycles(0.3, 0.5);
        let r = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap();
        assert_eq!(r.len(), 2, "{r:?}");
        for (k, rise) in r.iter().enumerate() {
            let start = k as f64 * 4.3;
            assert!((rise.seat_off_s - (start + 1.0)).abs() < 0.02, "{rise:?}");
            // The end lies in the stand, before the sit-down starts.
            assert!(
                rise.end_s > start + 1.9 && rise.end_s < start + 2.35,
                "{rise:?}"
            );
            assert!(rise.hip_rise_m > 0.39, "{rise:?}");
            let least = rise.end_least_joint_speed_rad_per_s.expect("never still");
            assert!((least - 0.5).abs() < 1e-9, "{rise:?}");
            assert!(!rise.ends_at_recording_end);
        }
        // A person who stops: the end where the joints fall below ω₀, as before.
        let (t, y, v, a, w, wd) = cycles(1.0, 0.0);
        let r = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap();
        assert_eq!(r.len(), 2);
        assert!(r
            .iter()
            .all(|x| x.end_least_joint_speed_rad_per_s.is_none()));
    }

    #[test]
    fn no_rise_in_a_small_bob() {
        let (t, mut y, mut v, a, w, wd) = signal(1.0, 1.0, 0.01, 300);
        for i in 0..300 {
            y[i] = 0.5 + (y[i] - 0.5) * 0.2;
            v[i] *= 0.9;
        }
        let e = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap_err();
        assert!(
            e.largest_hip_rise_m < MIN_RISE_M && e.largest_hip_rise_m > 0.05,
            "{e:?}"
        );
    }

    #[test]
    fn the_seat_share_moves_seat_off_to_where_the_seat_unloads() {
        let (t, y, v, a, w, wd) = signal(1.0, 1.55, 0.01, 400);
        let mut r = kinematic_rises(&t, &y, &v, &a, &w, &wd).unwrap()[0];
        // The seat unloads linearly from 60 % of body weight over 0.5 s, to zero at 0.98 s.
        let share: Vec<f64> = t
            .iter()
            .map(|&x| (0.6 * (0.98 - x) / 0.5).clamp(0.0, 0.6))
            .collect();
        assert!(seat_off_from_share(&mut r, &t, &share));
        assert!((r.seat_off_s - 0.98).abs() < 1e-9, "{r:?}");
        assert_eq!(r.rule, SeatOffRule::SeatShare);
        assert_eq!(r.seat_off_frame, 98);
        assert!(r.hip_speed_seat_off_s.is_some());
    }
}
