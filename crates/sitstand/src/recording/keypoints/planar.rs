//! Keypoints → the planar model's joint angles, as a motion table of the **legs** coordinate set
//! (`hip_flexion`, `knee_angle`, `ankle_angle` of the side nearer the camera, in degrees), for
//! the recording analysis unchanged ([`crate::recording::analysis`]).
//!
//! In the levelled frame ([`super::camera`]: X right, Y up, the floor horizontal) with `fwd` the
//! component along the way the person faces and `up` the vertical one, the segments' leans are
//! (rad, forward positive; the conventions of [`crate::recording::segments`]):
//!
//! - HAT φ = atan2(fwd(shoulder − hip), up(shoulder − hip)): the hip → shoulder line stands for
//!   the head-arms-trunk segment's axis;
//! - thigh α = atan2(fwd(knee − hip), −up(knee − hip)): its forward swing from hanging down;
//! - shank β = atan2(fwd(knee − ankle), up(knee − ankle)): the knee ahead of the ankle;
//! - foot pitch f = atan2(up(toe − heel), fwd(toe − heel)) (toes up positive; only checked: the
//!   model's foot is flat).
//!
//! sitstand's joint angles reproducing them (flat foot): θ_a = β, θ_k = α + β, θ_h = φ + α
//! ([`crate::body::kinematics`]: φ = θ_h − θ_k + θ_a). The legs set's knee column is
//! −θ_k ([`crate::recording::coordinates::CoordinateSet::knee_flexion_sign`]).
//!
//! Before that: frames where the side's shoulder, hip, knee or ankle is not seen
//! (visibility < [`super::camera::MIN_VISIBILITY`]) are dropped at the ends and interpolated
//! inside up to [`MAX_GAP_S`]; a longer gap is refused, naming its span. Irregular frame times
//! are resampled to the median interval. The noise of each segment's angle is measured on the
//! still frames against the low-pass filter ([`VIDEO_CUTOFF_HZ`] unless given).

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

use super::camera::{
    choose_side, expected_errors, facing, floor_roll, level, obliquity, side_visibility, slot,
    standing_roll, up, Point, HIP_WIDTH_PER_HEIGHT, MIN_VISIBILITY, SHOULDER_WIDTH_PER_HEIGHT,
};
use super::landmarks::Part;
use super::series::{KeypointError, KeypointSeries};
use crate::body::BodyModel;
use crate::interop::filter::{smooth_and_differentiate, LowPass, Padding};
use crate::interop::sto::StoTable;
use crate::recording::coordinates::Side;
use crate::study::stats::median;

/// Longest run of unseen frames that is interpolated (s).
pub const MAX_GAP_S: f64 = 0.25;

/// The low-pass cutoff for keypoints (Hz) unless given: sit-to-stand's joint angles carry
/// little above 3 Hz (a rise lasts ≈ 1–2 s), while a pose estimator's jitter is broadband and
/// its acceleration grows with the cutoff to the power 2.5 — the reason 6 Hz, right for
/// markers, is too high for video.
pub const VIDEO_CUTOFF_HZ: f64 = 4.0;

/// Fewest frames with the side seen.
pub const MIN_SEEN_FRAMES: usize = 10;

/// Angular speed (rad/s) below which every segment counts as still (for the noise).
pub const STILL_RAD_PER_S: f64 = 0.25;

/// Obliquity (deg) beyond which the expected angle error is warned about.
pub const OBLIQUITY_WARNING_DEG: f64 = 20.0;

/// Obliquity (deg) from which the camera counts as facing the person: the bound exceeds 30°.
pub const FACING_DEG: f64 = 45.0;

/// How a keypoint series is read.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VideoOptions {
    /// The side to analyse (`None`: the one nearer the camera, by visibility).
    pub side: Option<Side>,
    /// Frame rate of frames that carry no time (OpenPose), Hz.
    pub frame_rate_hz: Option<f64>,
    /// Low-pass cutoff of the keypoints' angles (Hz; `None`: [`VIDEO_CUTOFF_HZ`], or the
    /// scenario's `analyze.lowpass_cutoff_hz` or 0.4 × the frame rate when lower).
    pub lowpass_cutoff_hz: Option<f64>,
}

/// Measured noise of each segment's angle (deg, standard deviation of one frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SegmentNoise {
    pub trunk_deg: f64,
    pub thigh_deg: f64,
    pub shank_deg: f64,
    /// Frames it was measured on, and whether they were still (else: every frame, an upper
    /// bound).
    pub frames: usize,
    pub still: bool,
}

/// One rise's peak contact force under the keypoints' noise (filled by the front door).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RiseNoise {
    pub rise: usize,
    pub side: Side,
    /// Re-analyses with the noise added, and how many found this rise solvable.
    pub trials: u32,
    pub solved: u32,
    /// Standard deviation of the peak hip contact force (N) and of seat-off (s) over them.
    pub peak_hjcf_sd_n: Option<f64>,
    pub seat_off_sd_s: Option<f64>,
    /// The parameter interval before it was widened by the noise (N).
    pub parameter_p05_p95_n: Option<[f64; 2]>,
}

/// What was read from the video's keypoints, and how well.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VideoSummary {
    pub model: String,
    pub side: Side,
    pub side_chosen_by: String,
    /// Frames in the series, and those where the side's shoulder, hip, knee and ankle are seen.
    pub frames: usize,
    pub seen_frames: usize,
    /// Time span analysed (s) and its frame rate (Hz, after resampling when `resampled`).
    pub from_s: f64,
    pub to_s: f64,
    pub frame_rate_hz: f64,
    pub resampled: bool,
    /// Spans of unseen frames that were interpolated ([from, to] s).
    pub interpolated_s: Vec<[f64; 2]>,
    /// Camera roll (deg, anticlockwise positive) and what it was found from.
    pub roll_deg: f64,
    pub roll_from: String,
    /// "right" or "left" in the image.
    pub facing: String,
    pub scale_m_per_px: f64,
    /// The camera's angle from side-on (deg), when both sides' shoulders or hips are seen.
    pub obliquity_deg: Option<f64>,
    /// The largest error of a segment's and of a joint's angle expected from it (deg;
    /// [`super::camera::expected_errors`]: a camera at hip height at least 3 m away).
    pub expected_segment_error_deg: f64,
    pub expected_joint_error_deg: f64,
    pub lowpass_cutoff_hz: f64,
    pub noise: SegmentNoise,
    /// Foot pitch (deg, toes up positive): median, min, max over the frames it is seen.
    pub foot_pitch_deg: Option<[f64; 3]>,
    #[serde(default)]
    pub rise_noise: Vec<RiseNoise>,
    pub warnings: Vec<String>,
}

/// The motion table of the legs set and the summary; the raw segment leans (rad) on the
/// table's times for re-analyses with noise ([`PlanarMotion::with_noise`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarMotion {
    pub table: StoTable,
    pub summary: VideoSummary,
    pub time_s: Vec<f64>,
    pub leans_rad: [Vec<f64>; 3],
}

/// The legs-set table of one side from the HAT, thigh and shank leans (rad).
pub fn legs_table(side: Side, time_s: &[f64], leans: &[Vec<f64>; 3]) -> StoTable {
    let s = side.suffix();
    let mut table = StoTable::new(
        "keypoints",
        Some(true),
        vec![
            format!("hip_flexion{s}"),
            format!("knee_angle{s}"),
            format!("ankle_angle{s}"),
        ],
    );
    for (i, t) in time_s.iter().enumerate() {
        let (phi, alpha, beta) = (leans[0][i], leans[1][i], leans[2][i]);
        table.push_row(
            *t,
            &[
                (phi + alpha).to_degrees(),
                -(alpha + beta).to_degrees(),
                beta.to_degrees(),
            ],
        );
    }
    table
}

impl PlanarMotion {
    /// The table with independent Gaussian noise of the measured size added to each lean, frame
    /// by frame (seeded: the same `seed`, the same table).
    pub fn with_noise(&self, seed: u64) -> StoTable {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = &self.summary.noise;
        let sd = [n.trunk_deg, n.thigh_deg, n.shank_deg].map(f64::to_radians);
        let leans: [Vec<f64>; 3] = std::array::from_fn(|j| {
            self.leans_rad[j]
                .iter()
                .map(|v| v + sd[j] * rng.sample::<f64, _>(StandardNormal))
                .collect()
        });
        legs_table(self.summary.side, &self.time_s, &leans)
    }
}

/// The six points of `side` in frame `f`, with visibility.
fn side_points(series: &KeypointSeries, f: usize, side: Side) -> [Option<[f64; 3]>; 6] {
    Part::ALL.map(|p| series.frames[f].points[p.blazepose_index(side)])
}

fn seen(p: Option<[f64; 3]>) -> Option<[f64; 3]> {
    p.filter(|q| q[2] >= MIN_VISIBILITY)
}

fn interpolate(a: f64, b: f64, w: f64) -> f64 {
    a + (b - a) * w
}

/// The keypoints of `series` as the legs set's motion. `height_m` and `body` give the scale
/// and the widths behind the obliquity; `window` keeps the frames between two times (s).
pub fn planar_motion(
    series: &KeypointSeries,
    body: &BodyModel,
    options: &VideoOptions,
    scenario_cutoff_hz: f64,
    filter_order: u32,
    window: (Option<f64>, Option<f64>),
) -> Result<PlanarMotion, KeypointError> {
    series.check()?;
    let mut warnings = Vec::new();
    let in_window = |t: f64| window.0.is_none_or(|a| t >= a) && window.1.is_none_or(|b| t <= b);
    let frames: Vec<usize> = (0..series.frames.len())
        .filter(|&f| in_window(series.frames[f].time_s))
        .collect();
    if frames.is_empty() {
        return Err(KeypointError::Unusable(
            "no frame between from_s and to_s".into(),
        ));
    }
    let both: [Vec<[Option<[f64; 3]>; 6]>; 2] =
        Side::BOTH.map(|s| frames.iter().map(|&f| side_points(series, f, s)).collect());
    let (side, side_chosen_by) = choose_side(
        side_visibility(&both[0]),
        side_visibility(&both[1]),
        options.side,
    );
    let mine = &both[if side == Side::Right { 0 } else { 1 }];
    let time: Vec<f64> = frames.iter().map(|&f| series.frames[f].time_s).collect();
    let chain_seen: Vec<bool> = mine
        .iter()
        .map(|p| Part::CHAIN.iter().all(|c| seen(p[slot(*c)]).is_some()))
        .collect();
    let seen_frames = chain_seen.iter().filter(|s| **s).count();
    if seen_frames < MIN_SEEN_FRAMES {
        return Err(KeypointError::Unusable(format!(
            "no person: the {} shoulder, hip, knee and ankle are seen (visibility ≥ {MIN_VISIBILITY}) \
             in {seen_frames} of {} frames; at least {MIN_SEEN_FRAMES} are needed — film the whole \
             body from the side (docs/video.md)",
            side.key(),
            chain_seen.len()
        )));
    }
    let first = chain_seen.iter().position(|s| *s).expect("some seen");
    let last = chain_seen.iter().rposition(|s| *s).expect("some seen");
    if first > 0 || last + 1 < chain_seen.len() {
        warnings.push(format!(
            "the {} side is not seen before {:.2} s or after {:.2} s: those frames are left out",
            side.key(),
            time[first],
            time[last]
        ));
    }

    // Scale and obliquity from distances in the image (the roll does not change them).
    let dist = |a: Point, b: Point| (a[0] - b[0]).hypot(a[1] - b[1]);
    let raw = |p: Option<[f64; 3]>| seen(p).map(up);
    let leg_px = median(
        mine.iter()
            .zip(&chain_seen)
            .filter(|(_, s)| **s)
            .filter_map(|(p, _)| {
                let (h, k, a) = (
                    raw(p[slot(Part::Hip)])?,
                    raw(p[slot(Part::Knee)])?,
                    raw(p[slot(Part::Ankle)])?,
                );
                Some(dist(h, k) + dist(k, a))
            })
            .collect(),
    )
    .filter(|v| *v > 0.0)
    .ok_or_else(|| {
        KeypointError::Unusable("the hip, knee and ankle coincide in every frame".into())
    })?;
    let scale = (body.thigh.length_m + body.shank.length_m) / leg_px;
    let mut separations = Vec::new();
    for (right, left) in both[0][first..=last].iter().zip(&both[1][first..=last]) {
        for (part, width) in [
            (Part::Shoulder, SHOULDER_WIDTH_PER_HEIGHT),
            (Part::Hip, HIP_WIDTH_PER_HEIGHT),
        ] {
            // the horizontal separation: a camera roll of ρ shortens it by cos ρ only
            if let (Some(r), Some(l)) = (raw(right[slot(part)]), raw(left[slot(part)])) {
                separations.push(((r[0] - l[0]).abs() * scale, width));
            }
        }
    }
    let psi = obliquity(&separations, body.height_m);
    let oblique = psi.is_some_and(|p| p.to_degrees() > OBLIQUITY_WARNING_DEG);

    // Roll: the standing frames' ankle → hip line (vertical lines stay vertical when a level
    // camera turns; a person stands within a few degrees of it), else the floor line (heel →
    // toe, tilted by perspective when the view is oblique or the feet point at the camera, and
    // by the estimator's heel and toe points: 6° on the given side video, whose camera is
    // level), else level.
    let feet = both.iter().flat_map(|s| {
        s.iter().filter_map(|p| {
            Some((
                up(seen(p[slot(Part::Heel)])?),
                up(seen(p[slot(Part::Toe)])?),
            ))
        })
    });
    let floor = floor_roll(feet);
    let standing_chain: Vec<(Point, Point)> = mine
        .iter()
        .filter_map(|p| Some((raw(p[slot(Part::Ankle)])?, raw(p[slot(Part::Hip)])?)))
        .collect();
    let standing = standing_roll(&standing_chain);
    let (roll, roll_from) = match (standing, floor) {
        (Some(s), f) => {
            if let Some(f) = f.filter(|f| (f - s).abs().to_degrees() > 5.0 && !oblique) {
                warnings.push(format!(
                    "the standing frames give a camera roll of {:.1}°, the floor line {:.1}°: the standing frames are used (check that the camera is level)",
                    s.to_degrees(),
                    f.to_degrees()
                ));
            }
            (s, "the standing frames (ankle → hip vertical)".to_string())
        }
        (None, Some(f)) => {
            warnings.push(
                "no standing frame: the camera's roll is taken from the floor line (heel → toe)"
                    .into(),
            );
            (f, "the floor line (heel → toe)".to_string())
        }
        (None, None) => {
            warnings.push("no standing frame nor foot seen: the camera is taken as level".into());
            (0.0, "none found: taken as level".to_string())
        }
    };
    if roll.to_degrees().abs() > 10.0 {
        warnings.push(format!(
            "the camera is rolled by {:.1}° (from {roll_from}): corrected, but a level camera is more accurate",
            roll.to_degrees()
        ));
    }

    // The chain's levelled points on the seen span, gaps interpolated.
    let lv = |p: Option<[f64; 3]>| seen(p).map(|q| level(up(q), roll));
    let mut chain: Vec<[Point; 4]> = Vec::with_capacity(last - first + 1);
    let mut interpolated = Vec::new();
    let mut longest_gap_s: f64 = 0.0;
    let mut i = first;
    while i <= last {
        if chain_seen[i] {
            chain.push(Part::CHAIN.map(|c| lv(mine[i][slot(c)]).expect("seen")));
            i += 1;
            continue;
        }
        let gap_end = (i..=last).find(|&j| chain_seen[j]).expect("last is seen");
        let (t0, t1) = (time[i - 1], time[gap_end]);
        if t1 - t0 > MAX_GAP_S {
            return Err(KeypointError::Unusable(format!(
                "the {} shoulder, hip, knee or ankle is not seen from {:.2} s to {:.2} s ({:.2} s; gaps \
                 of up to {MAX_GAP_S} s are interpolated): analyse the part before or after it \
                 (from_s, to_s) or film again with the whole body in view",
                side.key(),
                time[i],
                time[gap_end - 1],
                t1 - t0
            )));
        }
        let a = chain[chain.len() - 1];
        let b = Part::CHAIN.map(|c| lv(mine[gap_end][slot(c)]).expect("seen"));
        for &t in &time[i..gap_end] {
            let w = (t - t0) / (t1 - t0);
            chain.push(std::array::from_fn(|k| {
                [
                    interpolate(a[k][0], b[k][0], w),
                    interpolate(a[k][1], b[k][1], w),
                ]
            }));
        }
        interpolated.push([time[i], time[gap_end - 1]]);
        longest_gap_s = longest_gap_s.max(t1 - t0);
        i = gap_end;
    }
    let span_time = &time[first..=last];
    if !interpolated.is_empty() {
        warnings.push(format!(
            "{} span(s) of unseen frames interpolated (longest {longest_gap_s:.2} s)",
            interpolated.len()
        ));
    }

    // Facing, scale, obliquity.
    let feet_x: Vec<f64> = mine[first..=last]
        .iter()
        .filter_map(|p| Some(lv(p[slot(Part::Toe)])?[0] - lv(p[slot(Part::Heel)])?[0]))
        .collect();
    let knee_x: Vec<f64> = chain.iter().map(|c| c[2][0] - c[1][0]).collect();
    let forward = facing(&feet_x, &knee_x).unwrap_or(1.0);
    let (seg_err, joint_err) = expected_errors(psi.unwrap_or(0.0));
    if let Some(p) = psi.filter(|p| p.to_degrees() >= FACING_DEG) {
        warnings.push(format!(
            "the camera is ≈ {:.0}° from side-on — it nearly faces the person: sagittal joint angles cannot be read from this view \
             (errors of tens of degrees; the left–right separation of the shoulders and hips gives the angle, ±30 %) — film from the side",
            p.to_degrees()
        ));
    } else if let Some(p) = psi.filter(|p| p.to_degrees() > OBLIQUITY_WARNING_DEG) {
        warnings.push(format!(
            "the camera is ≈ {:.0}° from side-on (from the left–right separation of the shoulders and hips, ±30 %): \
             segment angles may be off by up to {:.1}°, joint angles by up to {:.1}° — film from the side",
            p.to_degrees(),
            seg_err.to_degrees(),
            joint_err.to_degrees()
        ));
    }

    // Foot pitch (checked only).
    let pitch: Vec<f64> = mine[first..=last]
        .iter()
        .filter_map(|p| {
            let (h, t) = (lv(p[slot(Part::Heel)])?, lv(p[slot(Part::Toe)])?);
            Some((t[1] - h[1]).atan2(forward * (t[0] - h[0])).to_degrees())
        })
        .collect();
    let foot_pitch_deg = median(pitch.clone()).map(|m| {
        [
            m,
            pitch.iter().copied().fold(f64::INFINITY, f64::min),
            pitch.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ]
    });

    // Uniform times.
    let steps: Vec<f64> = span_time.windows(2).map(|w| w[1] - w[0]).collect();
    let dt = median(steps.clone()).unwrap_or(0.0);
    if dt.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
        || span_time.len() < MIN_SEEN_FRAMES
    {
        return Err(KeypointError::Unusable(format!(
            "{} frames with the side seen; at least {MIN_SEEN_FRAMES} are needed",
            span_time.len()
        )));
    }
    let resampled = steps.iter().any(|s| (s - dt).abs() > 0.05 * dt);
    let (time_s, chain) = if resampled {
        let n = ((span_time[span_time.len() - 1] - span_time[0]) / dt + 1e-9).floor() as usize + 1;
        let mut j = 0;
        let mut out = Vec::with_capacity(n);
        let mut ts = Vec::with_capacity(n);
        for k in 0..n {
            let t = span_time[0] + k as f64 * dt;
            while j + 2 < span_time.len() && span_time[j + 1] < t {
                j += 1;
            }
            let w = ((t - span_time[j]) / (span_time[j + 1] - span_time[j])).clamp(0.0, 1.0);
            let (a, b) = (chain[j], chain[j + 1]);
            out.push(std::array::from_fn(|p| {
                [
                    interpolate(a[p][0], b[p][0], w),
                    interpolate(a[p][1], b[p][1], w),
                ]
            }));
            ts.push(t);
        }
        warnings.push(format!(
            "frame times are uneven: resampled to {:.2} frames/s (the median interval)",
            1.0 / dt
        ));
        (ts, out)
    } else {
        (span_time.to_vec(), chain)
    };
    let rate = 1.0 / dt;
    if rate < 15.0 {
        warnings.push(format!(
            "{rate:.1} frames/s: accelerations (and so moments) of a rise are poorly sampled below 15 frames/s"
        ));
    }

    // Leans.
    let fwd = |v: Point| forward * v[0];
    let leans: [Vec<f64>; 3] = [
        chain
            .iter()
            .map(|c| {
                let v = [c[0][0] - c[1][0], c[0][1] - c[1][1]];
                fwd(v).atan2(v[1])
            })
            .collect(),
        chain
            .iter()
            .map(|c| {
                let v = [c[2][0] - c[1][0], c[2][1] - c[1][1]];
                fwd(v).atan2(-v[1])
            })
            .collect(),
        chain
            .iter()
            .map(|c| {
                let v = [c[2][0] - c[3][0], c[2][1] - c[3][1]];
                fwd(v).atan2(v[1])
            })
            .collect(),
    ];

    // Filter and noise.
    // The default adapts to a slow video (at most 0.4 of the frame rate: a 5 frames/s video
    // is filtered at 2 Hz, and warned about above); a cutoff given must lie below Nyquist.
    let cutoff = match options.lowpass_cutoff_hz {
        Some(c) => {
            if !(c > 0.0 && c < 0.5 * rate) {
                return Err(KeypointError::Unusable(format!(
                    "keypoint_cutoff_hz {c} is out of range; allowed (0, {:.2}) Hz, below the Nyquist frequency of the video's {rate:.2} frames/s",
                    0.5 * rate
                )));
            }
            c
        }
        None => {
            let scenario = if scenario_cutoff_hz > 0.0 {
                scenario_cutoff_hz
            } else {
                VIDEO_CUTOFF_HZ
            };
            VIDEO_CUTOFF_HZ.min(scenario).min(0.4 * rate)
        }
    };
    let filter = LowPass {
        cutoff_hz: cutoff,
        order: filter_order,
        padding: Padding::Even,
    };
    let filtered: Vec<_> = leans
        .iter()
        .map(|x| smooth_and_differentiate(x, dt, Some(&filter)))
        .collect::<Result<_, _>>()
        .map_err(|e| KeypointError::Unusable(format!("filtering the keypoints' angles: {e}")))?;
    let still: Vec<usize> = (0..time_s.len())
        .filter(|&i| filtered.iter().all(|d| d.first[i].abs() < STILL_RAD_PER_S))
        .collect();
    let (rows, is_still) = if still.len() >= MIN_SEEN_FRAMES {
        (still, true)
    } else {
        ((0..time_s.len()).collect(), false)
    };
    // White noise keeps the fraction fc/f_nyquist of its power through the filter.
    let kept = 1.0 - cutoff / (0.5 * rate);
    let sd: Vec<f64> = (0..3)
        .map(|j| {
            let ss: f64 = rows
                .iter()
                .map(|&i| (leans[j][i] - filtered[j].value[i]).powi(2))
                .sum();
            (ss / rows.len() as f64 / kept).sqrt().to_degrees()
        })
        .collect();
    let noise = SegmentNoise {
        trunk_deg: sd[0],
        thigh_deg: sd[1],
        shank_deg: sd[2],
        frames: rows.len(),
        still: is_still,
    };
    if let Some([m, lo, hi]) = foot_pitch_deg {
        if m.abs() > 15.0 {
            warnings.push(format!(
                "the foot is pitched {m:.0}° (range {lo:.0}° to {hi:.0}°): the model's foot is flat; heel or toe points may be off"
            ));
        }
    }
    let table = legs_table(side, &time_s, &leans);
    let summary = VideoSummary {
        model: series.model.clone(),
        side,
        side_chosen_by,
        frames: series.frames.len(),
        seen_frames,
        from_s: time_s[0],
        to_s: time_s[time_s.len() - 1],
        frame_rate_hz: rate,
        resampled,
        interpolated_s: interpolated,
        roll_deg: roll.to_degrees(),
        roll_from,
        facing: if forward > 0.0 { "right" } else { "left" }.into(),
        scale_m_per_px: scale,
        obliquity_deg: psi.map(f64::to_degrees),
        expected_segment_error_deg: seg_err.to_degrees(),
        expected_joint_error_deg: joint_err.to_degrees(),
        lowpass_cutoff_hz: cutoff,
        noise,
        foot_pitch_deg,
        rise_noise: Vec::new(),
        warnings,
    };
    Ok(PlanarMotion {
        table,
        summary,
        time_s,
        leans_rad: leans,
    })
}
