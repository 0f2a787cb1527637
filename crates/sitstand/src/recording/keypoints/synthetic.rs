//! Keypoints with known truth: the planar model's body at given joint angles, filmed by a
//! pinhole camera at any obliquity, roll and pixel noise, as BlazePose would report it. For the
//! tests of the keypoint mapping (`tests/keypoints.rs`), its bench and anyone checking their
//! own pipeline.
//!
//! The body stands in the sagittal plane with both sides `W/2` from it (shoulders 0.21 H apart,
//! hips, knees, ankles and feet 0.14 H: the widths of [`super::camera`]), facing +x; the trunk is
//! 0.30 H from hip to shoulder. The left side faces a side-on camera.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use super::camera::{HIP_WIDTH_PER_HEIGHT, SHOULDER_WIDTH_PER_HEIGHT};
use super::landmarks::{Part, BLAZEPOSE};
use super::series::{KeypointFrame, KeypointSeries};
use crate::body::BodyModel;
use crate::recording::coordinates::Side;

/// A pinhole camera looking horizontally at the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Angle from side-on (deg; positive: turned toward the person's front).
    pub obliquity_deg: f64,
    /// Roll of the image (deg, positive: clockwise on the screen).
    pub roll_deg: f64,
    /// Standard deviation of the pixel noise of each coordinate.
    pub noise_px: f64,
    /// Distance from the point looked at (m), and that point's height (m) — the camera's.
    pub distance_m: f64,
    pub height_m: f64,
    pub focal_px: f64,
    pub image_px: [f64; 2],
    /// Visibility reported for the near (left) side and the far side.
    pub visibility: [f64; 2],
}

impl Default for Camera {
    /// A phone in portrait (1080 × 1920, focal 1500 px) 4 m away at 0.8 m, side-on, level.
    fn default() -> Self {
        Camera {
            obliquity_deg: 0.0,
            roll_deg: 0.0,
            noise_px: 0.0,
            distance_m: 4.0,
            height_m: 0.8,
            focal_px: 1500.0,
            image_px: [1080.0, 1920.0],
            visibility: [0.95, 0.8],
        }
    }
}

/// The body's sagittal points (x forward, y up; m) at joint angles `q` (rad), in the order of
/// [`Part::ALL`]: shoulder, hip, knee, ankle, heel, toe.
pub fn body_points(body: &BodyModel, q: [f64; 3]) -> [[f64; 2]; 6] {
    let (phi, alpha, beta) = (q[0] - q[1] + q[2], q[1] - q[2], q[2]);
    let ankle = [0.0, body.foot.ankle_height_m];
    let knee = [
        ankle[0] + body.shank.length_m * beta.sin(),
        ankle[1] + body.shank.length_m * beta.cos(),
    ];
    let hip = [
        knee[0] - body.thigh.length_m * alpha.sin(),
        knee[1] + body.thigh.length_m * alpha.cos(),
    ];
    let trunk = 0.30 * body.height_m;
    let shoulder = [hip[0] + trunk * phi.sin(), hip[1] + trunk * phi.cos()];
    [
        shoulder,
        hip,
        knee,
        ankle,
        [body.foot.heel_x_m, 0.0],
        [body.foot.toe_x_m, 0.0],
    ]
}

impl Camera {
    /// The image point (px, y down) of a point (x forward, y up, z toward the side-on camera).
    pub fn project(&self, p: [f64; 3]) -> [f64; 2] {
        let psi = self.obliquity_deg.to_radians();
        let target = [0.25, self.height_m, 0.0];
        let eye = [
            target[0] + self.distance_m * psi.sin(),
            target[1],
            target[2] + self.distance_m * psi.cos(),
        ];
        let v = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
        let depth = -v[0] * psi.sin() - v[2] * psi.cos();
        let x = self.focal_px * (v[0] * psi.cos() - v[2] * psi.sin()) / depth;
        let y = -self.focal_px * v[1] / depth;
        let (s, c) = self.roll_deg.to_radians().sin_cos();
        [
            0.5 * self.image_px[0] + c * x - s * y,
            0.5 * self.image_px[1] + s * x + c * y,
        ]
    }
}

/// The keypoints of `body` at the joint angles `angles[i]` (rad) of the frames at `time_s[i]`,
/// filmed by `camera` (noise seeded by `seed`).
pub fn film(
    body: &BodyModel,
    time_s: &[f64],
    angles: &[[f64; 3]],
    camera: &Camera,
    seed: u64,
) -> KeypointSeries {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let h = body.height_m;
    let frames = time_s
        .iter()
        .zip(angles)
        .map(|(t, q)| {
            let p = body_points(body, *q);
            let mut points = vec![None; BLAZEPOSE.len()];
            for (side, z_sign, visibility) in [
                (Side::Left, 1.0, camera.visibility[0]),
                (Side::Right, -1.0, camera.visibility[1]),
            ] {
                for (k, part) in Part::ALL.iter().enumerate() {
                    let half = 0.5
                        * h
                        * if *part == Part::Shoulder {
                            SHOULDER_WIDTH_PER_HEIGHT
                        } else {
                            HIP_WIDTH_PER_HEIGHT
                        };
                    let mut q = camera.project([p[k][0], p[k][1], z_sign * half]);
                    q[0] += camera.noise_px * rng.sample::<f64, _>(StandardNormal);
                    q[1] += camera.noise_px * rng.sample::<f64, _>(StandardNormal);
                    points[part.blazepose_index(side)] = Some([q[0], q[1], visibility]);
                }
            }
            KeypointFrame { time_s: *t, points }
        })
        .collect();
    KeypointSeries {
        model: "blazepose".into(),
        image_width_px: Some(camera.image_px[0]),
        image_height_px: Some(camera.image_px[1]),
        frames,
    }
}

/// A recording to film: `rises` repetitions of the movement `angles` (its frames `time_s`),
/// each held seated `seated_s` before and standing `standing_s` after, then sat down by the
/// same movement reversed; sampled at `rate_hz`. Returns the times and the joint angles.
pub fn repeated_rises(
    time_s: &[f64],
    angles: &[[f64; 3]],
    rises: usize,
    seated_s: f64,
    standing_s: f64,
    rate_hz: f64,
) -> (Vec<f64>, Vec<[f64; 3]>) {
    let span = time_s[time_s.len() - 1] - time_s[0];
    let cycle = seated_s + span + standing_s + span;
    let at = |tm: f64| -> [f64; 3] {
        let tm = tm.clamp(0.0, span) + time_s[0];
        let k = time_s
            .partition_point(|x| *x <= tm)
            .clamp(1, time_s.len() - 1);
        let w = (tm - time_s[k - 1]) / (time_s[k] - time_s[k - 1]);
        std::array::from_fn(|j| angles[k - 1][j] + w * (angles[k][j] - angles[k - 1][j]))
    };
    let total = rises as f64 * cycle + seated_s;
    let n = (total * rate_hz).floor() as usize;
    let times: Vec<f64> = (0..n).map(|i| i as f64 / rate_hz).collect();
    let q = times
        .iter()
        .map(|&t| {
            let c = t % cycle;
            if c < seated_s {
                at(0.0)
            } else if c < seated_s + span {
                at(c - seated_s)
            } else if c < seated_s + span + standing_s {
                at(span)
            } else {
                at(span - (c - seated_s - span - standing_s))
            }
        })
        .collect();
    (times, q)
}
