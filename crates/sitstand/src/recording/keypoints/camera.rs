//! What the video's camera did, from the keypoints alone: which side of the person faces it,
//! its roll, the pixel scale, the way the person faces, and how far it is from side-on.
//!
//! Points are in the image's pixels, y down; here they are turned into a right-handed frame
//! (X right, Y up) and rotated by the camera's roll so that the floor is horizontal.

use super::landmarks::Part;
use crate::recording::coordinates::Side;
use crate::study::stats::median;

/// Smallest visibility of a point that is used.
pub const MIN_VISIBILITY: f64 = 0.5;

/// A point in the levelled frame (X right, Y up; pixels).
pub type Point = [f64; 2];

/// One side's six points in one frame, `None` when missing or below [`MIN_VISIBILITY`].
pub type SidePoints = [Option<Point>; 6];

/// The index of a part in [`SidePoints`] (the order of [`Part::ALL`]).
pub fn slot(part: Part) -> usize {
    Part::ALL
        .iter()
        .position(|p| *p == part)
        .expect("every part is in ALL")
}

/// Mean over the frames of the smallest visibility of a side's four chain points (0 when one
/// is missing): how well the side is seen.
pub fn side_visibility(frames: &[[Option<[f64; 3]>; 6]]) -> f64 {
    if frames.is_empty() {
        return 0.0;
    }
    let sum: f64 = frames
        .iter()
        .map(|f| {
            Part::CHAIN
                .iter()
                .map(|p| f[slot(*p)].map_or(0.0, |q| q[2]))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    sum / frames.len() as f64
}

/// The side nearer the camera: the better seen ([`side_visibility`]), or the one given.
pub fn choose_side(right: f64, left: f64, given: Option<Side>) -> (Side, String) {
    match given {
        Some(s) => (
            s,
            format!("given (mean chain visibility right {right:.2}, left {left:.2})"),
        ),
        None => {
            let s = if left > right {
                Side::Left
            } else {
                Side::Right
            };
            (
                s,
                format!(
                    "nearer the camera: mean chain visibility {} {:.2} against {:.2}",
                    s.key(),
                    right.max(left),
                    right.min(left)
                ),
            )
        }
    }
}

/// A y-down image point as X right, Y up.
pub fn up(p: [f64; 3]) -> Point {
    [p[0], -p[1]]
}

/// The floor's slope in the image (rad, anticlockwise positive in the X-right, Y-up frame):
/// the median direction of the heel → toe lines of the frames where both are seen (either
/// foot), folded to (−90°, 90°]. `None` without a seen foot.
pub fn floor_roll(feet: impl Iterator<Item = (Point, Point)>) -> Option<f64> {
    let angles: Vec<f64> = feet
        .filter_map(|(heel, toe)| {
            let (dx, dy) = (toe[0] - heel[0], toe[1] - heel[1]);
            if dx.hypot(dy) == 0.0 {
                return None;
            }
            let mut a = dy.atan2(dx);
            if a > std::f64::consts::FRAC_PI_2 {
                a -= std::f64::consts::PI;
            } else if a <= -std::f64::consts::FRAC_PI_2 {
                a += std::f64::consts::PI;
            }
            Some(a)
        })
        .collect();
    median(angles)
}

/// The roll from standing frames instead: the median lean of the ankle → hip line from
/// vertical (rad, anticlockwise positive) over the frames with the hip highest above the
/// ankle (the top 20 %), where a person stands upright.
pub fn standing_roll(chain: &[(Point, Point)]) -> Option<f64> {
    let mut heights: Vec<(f64, f64)> = chain
        .iter()
        .map(|(ankle, hip)| {
            let (dx, dy) = (hip[0] - ankle[0], hip[1] - ankle[1]);
            (dx.hypot(dy), (-dx).atan2(dy))
        })
        .collect();
    if heights.len() < 5 {
        return None;
    }
    heights.sort_by(|a, b| b.0.total_cmp(&a.0));
    let top: Vec<f64> = heights[..heights.len().div_ceil(5)]
        .iter()
        .map(|h| h.1)
        .collect();
    median(top)
}

/// `p` rotated by −`roll` about the origin: the levelled frame.
pub fn level(p: Point, roll_rad: f64) -> Point {
    let (s, c) = roll_rad.sin_cos();
    [c * p[0] + s * p[1], -s * p[0] + c * p[1]]
}

/// +1 when the person faces +X (to the right in the image), −1 when they face −X: the sign of
/// the median heel → toe direction, or else of the median hip → knee direction (the knees are
/// ahead of the hips while seated).
pub fn facing(heel_to_toe_x: &[f64], hip_to_knee_x: &[f64]) -> Option<f64> {
    median(heel_to_toe_x.to_vec())
        .filter(|m| *m != 0.0)
        .or_else(|| median(hip_to_knee_x.to_vec()).filter(|m| *m != 0.0))
        .map(f64::signum)
}

/// Fractions of the height (H) of the left–right distance between the shoulder joints and
/// between the hip landmarks: biacromial breadth ≈ 0.23 H (Drillis & Contini 1966) less the
/// deltoids, BlazePose's hip points ≈ 0.14 H apart (between the hip joint centres, 0.10 H, and
/// the greater trochanters, 0.19 H). Individual values differ by about ±30 %.
pub const SHOULDER_WIDTH_PER_HEIGHT: f64 = 0.21;
pub const HIP_WIDTH_PER_HEIGHT: f64 = 0.14;

/// The camera's angle from side-on (rad), from the left–right separations seen in the image
/// (m, after scaling): a pair of points a width W apart across the body shows W sin ψ. The
/// median over the frames of the shoulders' and the hips' estimates; `None` without a frame
/// where both of a pair are seen.
pub fn obliquity(separations_m: &[(f64, f64)], height_m: f64) -> Option<f64> {
    let estimates: Vec<f64> = separations_m
        .iter()
        .map(|(sep, width_per_height)| (sep / (width_per_height * height_m)).clamp(0.0, 1.0).asin())
        .collect();
    median(estimates)
}

/// The largest error (rad) in a sagittal segment's angle seen from ψ off side-on by a distant
/// (orthographic) camera: the image shortens the forward component by cos ψ, so an angle θ from
/// vertical is seen as atan(tan θ cos ψ); the difference is largest at tan θ = 1/√cos ψ, where
/// it is atan(1/√cos ψ) − atan(√cos ψ) (1.8° at 20°, 4.1° at 30°, 7.6° at 40°).
pub fn segment_angle_error(obliquity_rad: f64) -> f64 {
    let c = obliquity_rad.cos().max(0.0).sqrt();
    if c == 0.0 {
        return std::f64::consts::FRAC_PI_2;
    }
    (1.0 / c).atan() - c.atan()
}

/// Largest vertical reach of a segment's end from the camera's height over the camera's
/// distance, for a camera at hip height (0.5–1.0 m) at least 3 m away (`docs/video.md`).
pub const REACH_OVER_DISTANCE: f64 = 1.0 / 6.0;

/// Largest camera height over distance for the floor line (a camera at most 1 m high, at least
/// 3 m away).
pub const FLOOR_DEPTH_OVER_DISTANCE: f64 = 1.0 / 3.0;

/// Largest lateral offset of the shoulder joints from the hip joints (0.1 m) over the camera's
/// least distance (3 m).
pub const SHOULDER_DEPTH_OVER_DISTANCE: f64 = 0.1 / 3.0;

/// The errors expected at obliquity ψ (rad): (segment, joint), each the largest over the
/// segments and joints.
///
/// - orthographic foreshortening e_o ([`segment_angle_error`]);
/// - perspective: a segment's ends differ in depth by up to L sin ψ, which changes their
///   vertical image scale by that over the distance; with the ends at most
///   [`REACH_OVER_DISTANCE`] × distance above or below the camera, e_p = atan(r sin ψ);
/// - the trunk: BlazePose's shoulders are wider apart than its hips
///   ([`SHOULDER_WIDTH_PER_HEIGHT`] against [`HIP_WIDTH_PER_HEIGHT`]), so the near
///   hip → shoulder line leaves the sagittal plane by half the difference over a trunk of
///   0.30 H: e_t = atan(0.117 sin ψ);
/// - the roll: the floor line lies below the camera, so perspective tilts it toward the
///   vanishing point of the sagittal direction by atan((h/D) tan ψ) ≤ atan(tan ψ / 3); it
///   moves the shank's and trunk's leans (θ_a, φ) and cancels in θ_h and θ_k;
/// - the shoulders' depth, even side-on: the shoulder joints lie up to 0.1 m further out than the
///   hips, so perspective draws them toward the image centre by up to that over the distance
///   times their offset from it; with the trunk within a trunk's length of the optical axis,
///   e_d = atan([`SHOULDER_DEPTH_OVER_DISTANCE`]) (1.9°; measured 1.8–2.4° on the given
///   recording's bodies from 4 m, 1.0–1.6° from 8 m: VALIDATION.md §7).
///
/// Segment: e_o + e_p + e_t + e_d. Joint: the larger of the hip's 2(e_o + e_p) + e_t + e_d
/// (trunk and thigh), the knee's 2(e_o + e_p) and the ankle's e_o + e_p + e_r.
pub fn expected_errors(obliquity_rad: f64) -> (f64, f64) {
    let s = obliquity_rad.sin();
    let e_o = segment_angle_error(obliquity_rad);
    let e_p = (REACH_OVER_DISTANCE * s).atan();
    let half_gap = 0.5 * (SHOULDER_WIDTH_PER_HEIGHT - HIP_WIDTH_PER_HEIGHT) / 0.30;
    let e_t = (half_gap * s).atan();
    let e_r = (FLOOR_DEPTH_OVER_DISTANCE * obliquity_rad.tan()).atan();
    let e_d = SHOULDER_DEPTH_OVER_DISTANCE.atan();
    let joint = (2.0 * (e_o + e_p) + e_t + e_d).max(e_o + e_p + e_r);
    (e_o + e_p + e_t + e_d, joint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn segment_error_matches_the_worst_angle() {
        for psi_deg in [10.0f64, 20.0, 30.0, 40.0, 60.0] {
            let psi = psi_deg.to_radians();
            let worst = (0..9000)
                .map(|i| {
                    let th = (i as f64 / 100.0).to_radians();
                    (th - (th.tan() * psi.cos()).atan()).abs()
                })
                .fold(0.0, f64::max);
            assert_abs_diff_eq!(segment_angle_error(psi), worst, epsilon = 1e-4);
        }
        assert_abs_diff_eq!(
            segment_angle_error(20f64.to_radians()).to_degrees(),
            1.78,
            epsilon = 0.01
        );
    }

    #[test]
    fn roll_is_found_from_the_feet_and_undone() {
        let roll = 7f64.to_radians();
        let rotate = |p: Point| {
            let (s, c) = roll.sin_cos();
            [c * p[0] - s * p[1], s * p[0] + c * p[1]]
        };
        let feet = (0..10).map(|i| {
            let x = i as f64 * 3.0;
            // feet facing either way: the line, not its direction, is the floor
            if i % 2 == 0 {
                (rotate([x, 0.0]), rotate([x + 50.0, 0.0]))
            } else {
                (rotate([x + 50.0, 0.0]), rotate([x, 0.0]))
            }
        });
        let found = floor_roll(feet).unwrap();
        assert_abs_diff_eq!(found, roll, epsilon = 1e-12);
        let p = level(rotate([3.0, 4.0]), found);
        assert_abs_diff_eq!(p[0], 3.0, epsilon = 1e-12);
        assert_abs_diff_eq!(p[1], 4.0, epsilon = 1e-12);
    }

    #[test]
    fn obliquity_inverts_the_projected_width() {
        let h = 1.7;
        let psi = 25f64.to_radians();
        let seps = [
            (
                SHOULDER_WIDTH_PER_HEIGHT * h * psi.sin(),
                SHOULDER_WIDTH_PER_HEIGHT,
            ),
            (HIP_WIDTH_PER_HEIGHT * h * psi.sin(), HIP_WIDTH_PER_HEIGHT),
        ];
        assert_abs_diff_eq!(obliquity(&seps, h).unwrap(), psi, epsilon = 1e-12);
    }
}
