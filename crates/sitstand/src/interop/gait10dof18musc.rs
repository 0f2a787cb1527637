//! A sitstand movement in the coordinates of OpenSim's planar gait10dof18musc model, so that it
//! plays on a model with muscles in the OpenSim GUI.
//!
//! gait10dof18musc's coordinates (all rotations about the model's Z axis, counter-clockwise seen
//! from the right with the model facing +X): `pelvis_tilt`, `pelvis_tx`, `pelvis_ty` (pelvis in
//! ground), `hip_flexion_r/l` (femur in pelvis, + = flexion), `knee_angle_r/l` (tibia in femur,
//! − = flexion), `ankle_angle_r/l` (talus in tibia, + = dorsiflexion), `lumbar_extension` (torso
//! in pelvis, + = extension).
//!
//! sitstand's HAT is one rigid segment from the hip up, so `lumbar_extension` = 0 and the pelvis
//! carries the trunk lean. sitstand's trunk lean φ = θ_hip − θ_knee + θ_ankle is the direction of
//! the HAT's centre of mass seen from the hips; in gait10dof18musc that direction is
//! P + c with P = −`pelvis_tilt` and c = [`HAT_COM_LEAN_AT_ZERO_RAD`] (the model's pelvis and torso
//! put their centre of mass 7.04° behind the pelvis frame's vertical). So `pelvis_tilt` = c − φ
//! and `hip_flexion` = θ_hip − c: the model's head-arms-trunk mass leans as sitstand's does, and
//! `sitstand analyze` with its default HAT reference (the centre of mass) reads the motion back as
//! the exported movement. The femur's absolute angle is `pelvis_tilt` + `hip_flexion` =
//! θ_hip − φ = α (thigh inclination), the tibia's α − θ_knee = −β (shank inclination) and the
//! foot's −β + θ_ankle = 0: flat, as in sitstand.
//!
//! The pelvis translation keeps the talus (ankle joint centre) fixed where it is in the model's
//! default standing pose (all coordinates zero, `pelvis_ty` = 0.95 m), using the model's own
//! geometry — not sitstand's segment lengths, which differ — so the feet do not slide:
//! talus = pelvis + R(θ_p)·h + R(θ_p + θ_h)·k(q_k) + R(θ_p + θ_h + q_k)·a, with h the hip centre
//! in the pelvis, k(q_k) the knee's angle-dependent translation in the femur (the model's two
//! `SimmSpline`s) and a the ankle in the tibia. Geometry values are those of the model file as
//! distributed with OpenSim 4 (gait10dof18musc.osim, derived from Delp et al. 1990 / gait2392).

use crate::joint::JointAngles;

/// Hip joint centre of the right leg in the pelvis frame (m; the left has z mirrored).
pub const HIP_IN_PELVIS_M: [f64; 2] = [-0.0707, -0.0661];
/// Ankle joint centre in the tibia frame (m).
pub const ANKLE_IN_TIBIA_M: [f64; 2] = [0.0, -0.43];
/// `pelvis_ty` of the model's default (standing) pose (m).
pub const DEFAULT_PELVIS_TY_M: f64 = 0.95;
/// c: the lean of the head-arms-trunk centre of mass (pelvis and torso with head) seen from the
/// midpoint of the hip centres, with `pelvis_tilt` and `lumbar_extension` at zero (rad; negative
/// = behind the hips). Measured in OpenSim 4.6 on the model (`tests/opensim/check_recordings.py`
/// fits φ = P + w L + c over P, L ∈ {0, 15, 30, 45}°; residual below 0.09°; docs/measured.md).
pub const HAT_COM_LEAN_AT_ZERO_RAD: f64 = -7.04 * std::f64::consts::PI / 180.0;

// Knot values exactly as in the model file (some are rounded multiples of π; keep them as given).
#[allow(clippy::approx_constant)]
/// Knee translation along the femur's X axis as a function of `knee_angle` (rad): x, y knots.
const KNEE_TX: ([f64; 12], [f64; 12]) = (
    [
        -2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395,
        0.490178, 1.52146, 2.0944,
    ],
    [
        -0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435,
        -0.005574, -0.005435, -0.00525,
    ],
);
#[allow(clippy::approx_constant)]
/// Knee translation along the femur's Y axis as a function of `knee_angle` (rad).
const KNEE_TY: ([f64; 7], [f64; 7]) = (
    [
        -2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944,
    ],
    [
        -0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396,
    ],
);

/// The coordinate labels of a gait10dof18musc motion, in the order [`coordinates`] returns them.
pub const LABELS: [&str; 10] = [
    "pelvis_tilt",
    "pelvis_tx",
    "pelvis_ty",
    "hip_flexion_r",
    "knee_angle_r",
    "ankle_angle_r",
    "hip_flexion_l",
    "knee_angle_l",
    "ankle_angle_l",
    "lumbar_extension",
];

/// Whether each of [`LABELS`] is rotational (radians inside, degrees in a motion file).
pub const ROTATIONAL: [bool; 10] = [true, false, false, true, true, true, true, true, true, true];

/// gait10dof18musc's coordinates (rad for rotations, m for translations) for sitstand's joint
/// angles `q`, both legs alike, in [`LABELS`] order.
pub fn coordinates(q: &JointAngles) -> [f64; 10] {
    let lean = q.hip() - q.knee() + q.ankle();
    let tilt = HAT_COM_LEAN_AT_ZERO_RAD - lean;
    let (hip, knee, ankle) = (q.hip() - HAT_COM_LEAN_AT_ZERO_RAD, -q.knee(), q.ankle());
    let [tx, ty] = pelvis_translation(tilt, hip, knee);
    [tilt, tx, ty, hip, knee, ankle, hip, knee, ankle, 0.0]
}

/// Talus origin in ground for a pelvis at `pelvis` with the given angles (rad).
pub fn talus_position(pelvis: [f64; 2], tilt: f64, hip: f64, knee: f64) -> [f64; 2] {
    let k = knee_translation(knee);
    let r = |a: f64, v: [f64; 2]| {
        let (s, c) = a.sin_cos();
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    };
    let h = r(tilt, HIP_IN_PELVIS_M);
    let kk = r(tilt + hip, k);
    let a = r(tilt + hip + knee, ANKLE_IN_TIBIA_M);
    [
        pelvis[0] + h[0] + kk[0] + a[0],
        pelvis[1] + h[1] + kk[1] + a[1],
    ]
}

/// Talus origin of the default standing pose.
pub fn standing_talus_position() -> [f64; 2] {
    talus_position([0.0, DEFAULT_PELVIS_TY_M], 0.0, 0.0, 0.0)
}

/// (`pelvis_tx`, `pelvis_ty`) that put the talus at its standing position.
pub fn pelvis_translation(tilt: f64, hip: f64, knee: f64) -> [f64; 2] {
    let target = standing_talus_position();
    let here = talus_position([0.0, 0.0], tilt, hip, knee);
    [target[0] - here[0], target[1] - here[1]]
}

/// The knee's translation (m) in the femur frame at `knee_angle` (rad).
pub fn knee_translation(knee_angle: f64) -> [f64; 2] {
    [
        SimmSpline::new(&KNEE_TX.0, &KNEE_TX.1).value(knee_angle),
        SimmSpline::new(&KNEE_TY.0, &KNEE_TY.1).value(knee_angle),
    ]
}

/// OpenSim's `SimmSpline`: the cubic interpolating spline of Forsythe, Malcolm & Moler
/// (*Computer Methods for Mathematical Computations*, 1977, routine `spline`), whose end
/// conditions match the third derivative at each end to that of the cubic through the four end
/// points; linear extrapolation with the end slopes outside the knots.
#[derive(Debug, Clone)]
pub struct SimmSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
}

impl SimmSpline {
    /// The spline through (x_i, y_i); x strictly increasing, at least two knots.
    pub fn new(x: &[f64], y: &[f64]) -> Self {
        let n = x.len();
        assert!(n >= 2 && y.len() == n, "at least two knots, one y per x");
        let mut b = vec![0.0; n];
        let mut c = vec![0.0; n];
        let mut d = vec![0.0; n];
        if n == 2 {
            let slope = (y[1] - y[0]) / (x[1] - x[0]);
            return SimmSpline {
                x: x.to_vec(),
                y: y.to_vec(),
                b: vec![slope; 2],
                c,
                d,
            };
        }
        // Tridiagonal system for σ_i = s''(x_i)/6: diagonal in b, off-diagonal (the interval
        // widths h_i) in d, right-hand side (second divided differences) in c.
        let last = n - 1;
        d[0] = x[1] - x[0];
        c[1] = (y[1] - y[0]) / d[0];
        for i in 1..last {
            d[i] = x[i + 1] - x[i];
            b[i] = 2.0 * (d[i - 1] + d[i]);
            c[i + 1] = (y[i + 1] - y[i]) / d[i];
            c[i] = c[i + 1] - c[i];
        }
        // End conditions: third derivatives from the cubics through the end points.
        b[0] = -d[0];
        b[last] = -d[last - 1];
        c[0] = 0.0;
        c[last] = 0.0;
        if n > 3 {
            let start = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
            let end =
                c[last - 1] / (x[last] - x[last - 2]) - c[last - 2] / (x[last - 1] - x[last - 3]);
            c[0] = start * d[0] * d[0] / (x[3] - x[0]);
            c[last] = -end * d[last - 1] * d[last - 1] / (x[last] - x[last - 3]);
        }
        for i in 1..n {
            let t = d[i - 1] / b[i - 1];
            b[i] -= t * d[i - 1];
            c[i] -= t * c[i - 1];
        }
        c[last] /= b[last];
        for i in (0..last).rev() {
            c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
        }
        // Polynomial coefficients on each interval: y_i + b_i t + c_i t² + d_i t³.
        b[last] =
            (y[last] - y[last - 1]) / d[last - 1] + d[last - 1] * (c[last - 1] + 2.0 * c[last]);
        for i in 0..last {
            b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
            d[i] = (c[i + 1] - c[i]) / d[i];
            c[i] *= 3.0;
        }
        c[last] *= 3.0;
        d[last] = d[last - 1];
        SimmSpline {
            x: x.to_vec(),
            y: y.to_vec(),
            b,
            c,
            d,
        }
    }

    /// s(t).
    pub fn value(&self, t: f64) -> f64 {
        let n = self.x.len();
        if t < self.x[0] {
            return self.y[0] + (t - self.x[0]) * self.b[0];
        }
        if t > self.x[n - 1] {
            return self.y[n - 1] + (t - self.x[n - 1]) * self.b[n - 1];
        }
        // Interval k with x_k ≤ t ≤ x_{k+1}.
        let k = self.x[..n - 1]
            .partition_point(|&xi| xi <= t)
            .saturating_sub(1);
        let dx = t - self.x[k];
        self.y[k] + dx * (self.b[k] + dx * (self.c[k] + dx * self.d[k]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_spline_interpolates_its_knots_and_is_exact_on_cubics() {
        let s = SimmSpline::new(&KNEE_TY.0, &KNEE_TY.1);
        for (x, y) in KNEE_TY.0.iter().zip(KNEE_TY.1) {
            assert_relative_eq!(s.value(*x), y, epsilon = 1e-12);
        }
        // The end conditions reproduce any cubic exactly.
        let f = |t: f64| 0.3 - t + 0.7 * t * t - 0.2 * t.powi(3);
        let xs = [-2.0, -1.3, -0.2, 0.4, 1.1, 2.5];
        let ys = xs.map(f);
        let s = SimmSpline::new(&xs, &ys);
        for t in [-1.9, -0.7, 0.0, 0.9, 2.2] {
            assert_relative_eq!(s.value(t), f(t), epsilon = 1e-12);
        }
    }

    #[test]
    fn the_talus_stays_put_and_the_foot_stays_flat() {
        let standing = standing_talus_position();
        for q in [
            JointAngles::new(2.1, 1.9, 0.6),
            JointAngles::new(1.5, 1.8, 0.5),
            JointAngles::default(),
        ] {
            let c = coordinates(&q);
            let talus = talus_position([c[1], c[2]], c[0], c[3], c[4]);
            assert_relative_eq!(talus[0], standing[0], epsilon = 1e-14);
            assert_relative_eq!(talus[1], standing[1], epsilon = 1e-14);
            // Foot angle = pelvis + hip + knee + ankle = 0.
            assert_relative_eq!(c[0] + c[3] + c[4] + c[5], 0.0, epsilon = 1e-14);
            // The HAT's centre of mass leans P + c = −pelvis_tilt + c as sitstand's trunk.
            let lean = q.hip() - q.knee() + q.ankle();
            assert_relative_eq!(-c[0] + HAT_COM_LEAN_AT_ZERO_RAD, lean, epsilon = 1e-14);
        }
        // Standing upright, the pelvis tilts back by c so that the HAT's mass is over the hips.
        let c = coordinates(&JointAngles::default());
        assert_relative_eq!(c[0], HAT_COM_LEAN_AT_ZERO_RAD, epsilon = 1e-15);
        assert_relative_eq!(c[3], -HAT_COM_LEAN_AT_ZERO_RAD, epsilon = 1e-15);
    }
}
