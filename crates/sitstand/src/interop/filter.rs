//! Smoothing and differentiating measured joint angles: a zero-lag Butterworth low-pass filter
//! and fourth-order finite differences.
//!
//! **Filter.** A digital Butterworth low-pass of order N = `order / 2`, designed by the bilinear
//! transform with the cutoff pre-warped (K = tan(π f_c / f_s)), run forward and then backward
//! over the signal (as MATLAB/SciPy `filtfilt`). The two passes cancel each other's phase (no lag)
//! and square the magnitude, so the composite filter has order `order` and the steady-state gain
//!
//! G(f) = 1 / (1 + (tan(π f / f_s) / tan(π f_c / f_s))^order),
//!
//! which is 1 at DC and ½ (−6 dB) at the cutoff — the usual "4th-order zero-lag Butterworth at
//! 6 Hz" of sit-to-stand studies is `order = 4`, `cutoff = 6 Hz`: one 2nd-order pass each way
//! (Winter, *Biomechanics and Motor Control of Human Movement*, §2.2.4.4; no cutoff correction is
//! applied, so the −3 dB point of the composite filter lies a little below f_c). The sections are
//! second-order (plus one first-order section for odd N), poles of the analogue prototype at
//! s_k = exp(iπ(2k + N + 1)/(2N)), i.e. 1/Q_k = 2 sin(π(2k + 1)/(2N)).
//!
//! **Edges.** Before filtering, the signal is extended at each end by P = min(n − 1,
//! max(2, ⌈3 f_s / f_c⌉)) samples (three cutoff periods) by reflection about the end sample:
//! *even* reflection x(−k) = x(k) (the default: sit-to-stand recordings start and end at rest,
//! where the velocity is zero, and the cosine movements of sitstand are exactly even about both
//! ends), or *odd* reflection x(−k) = 2x(0) − x(k) (keeps the end velocity; for recordings cut in
//! mid-movement). Each pass starts in the steady state of its first input sample, so no start-up
//! transient remains. Derivatives are then taken on the extended, filtered signal, so the
//! central stencils reach the first and last real samples, and the extension is discarded.
//!
//! **Derivatives.** Fourth-order finite differences on the uniform grid of step h:
//! f′_i ≈ (f_{i−2} − 8f_{i−1} + 8f_{i+1} − f_{i+2}) / 12h and
//! f″_i ≈ (−f_{i−2} + 16f_{i−1} − 30f_i + 16f_{i+1} − f_{i+2}) / 12h² inside; at the first two
//! samples (mirrored at the last two) the one-sided fourth-order stencils
//! f′_0 ≈ (−25, 48, −36, 16, −3)·f / 12h, f′_1 ≈ (−3, −10, 18, −6, 1)·f_{0..4} / 12h,
//! f″_0 ≈ (45, −154, 214, −156, 61, −10)·f / 12h², f″_1 ≈ (10, −15, −4, 14, −6, 1)·f_{0..5} / 12h².
//! First-derivative stencils are exact for polynomials of degree ≤ 4, second-derivative ones for
//! degree ≤ 5. Unfiltered signals (no low-pass) use the one-sided stencils at their ends.

use std::f64::consts::PI;

use thiserror::Error;

/// How the signal is extended beyond its ends before filtering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Padding {
    /// x(−k) = x(k): zero end velocity (recordings from rest to rest).
    Even,
    /// x(−k) = 2x(0) − x(k): keeps the end velocity.
    Odd,
}

/// A zero-lag Butterworth low-pass filter.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LowPass {
    /// Cutoff f_c (Hz), where the composite gain is ½.
    pub cutoff_hz: f64,
    /// Order of the composite (forward + backward) filter: 2, 4, 6 or 8.
    pub order: u32,
    pub padding: Padding,
}

/// The orders [`LowPass::order`] may take.
pub const FILTER_ORDERS: [u32; 4] = [2, 4, 6, 8];

/// Fewest samples that can be differentiated (the one-sided second-derivative stencil).
pub const MIN_SAMPLES: usize = 6;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum FilterError {
    #[error("filter order {0} is not supported; allowed: 2, 4, 6, 8")]
    Order(u32),
    #[error("the cutoff {cutoff_hz} Hz must be positive and below the Nyquist frequency {nyquist_hz} Hz of the sampling")]
    Cutoff { cutoff_hz: f64, nyquist_hz: f64 },
    #[error("{samples} samples; at least {MIN_SAMPLES} are needed to differentiate")]
    TooShort { samples: usize },
    #[error("the time step {0} s must be positive and finite")]
    Step(f64),
}

impl LowPass {
    /// The steady-state gain G(f) of the composite filter at `f_hz` for sampling at `fs_hz`.
    pub fn gain(&self, f_hz: f64, fs_hz: f64) -> f64 {
        let r = (PI * f_hz / fs_hz).tan() / (PI * self.cutoff_hz / fs_hz).tan();
        1.0 / (1.0 + r.abs().powi(self.order as i32))
    }

    /// Extension P used at each end for `n` samples at `fs_hz` (see the module documentation).
    pub fn padding_samples(&self, n: usize, fs_hz: f64) -> usize {
        let p = (3.0 * fs_hz / self.cutoff_hz).ceil() as usize;
        p.max(2).min(n.saturating_sub(1))
    }

    fn check(&self, fs_hz: f64) -> Result<(), FilterError> {
        if !FILTER_ORDERS.contains(&self.order) {
            return Err(FilterError::Order(self.order));
        }
        let nyquist_hz = 0.5 * fs_hz;
        if !(self.cutoff_hz > 0.0 && self.cutoff_hz < nyquist_hz) {
            return Err(FilterError::Cutoff {
                cutoff_hz: self.cutoff_hz,
                nyquist_hz,
            });
        }
        Ok(())
    }

    /// Filters `x` sampled at `fs_hz`, returning the same number of samples.
    pub fn apply(&self, x: &[f64], fs_hz: f64) -> Result<Vec<f64>, FilterError> {
        let (padded, p) = self.apply_padded(x, fs_hz)?;
        Ok(padded[p..p + x.len()].to_vec())
    }

    /// Filters the extended signal; returns it with the extension length P.
    fn apply_padded(&self, x: &[f64], fs_hz: f64) -> Result<(Vec<f64>, usize), FilterError> {
        self.check(fs_hz)?;
        if x.len() < 2 {
            return Err(FilterError::TooShort { samples: x.len() });
        }
        let p = self.padding_samples(x.len(), fs_hz);
        let mut y = pad(x, p, self.padding);
        let sections = design(self.order / 2, self.cutoff_hz, fs_hz);
        run(&sections, &mut y);
        y.reverse();
        run(&sections, &mut y);
        y.reverse();
        Ok((y, p))
    }
}

/// A signal with its first and second time derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct Differentiated {
    pub value: Vec<f64>,
    pub first: Vec<f64>,
    pub second: Vec<f64>,
}

/// Low-pass filters (when `filter` is given) and differentiates `x`, uniformly sampled at step
/// `dt_s`.
pub fn smooth_and_differentiate(
    x: &[f64],
    dt_s: f64,
    filter: Option<&LowPass>,
) -> Result<Differentiated, FilterError> {
    if !(dt_s > 0.0 && dt_s.is_finite()) {
        return Err(FilterError::Step(dt_s));
    }
    if x.len() < MIN_SAMPLES {
        return Err(FilterError::TooShort { samples: x.len() });
    }
    let n = x.len();
    match filter {
        None => {
            let (first, second) = derivatives(x, dt_s);
            Ok(Differentiated {
                value: x.to_vec(),
                first,
                second,
            })
        }
        Some(f) => {
            let (y, p) = f.apply_padded(x, 1.0 / dt_s)?;
            let (first, second) = derivatives(&y, dt_s);
            Ok(Differentiated {
                value: y[p..p + n].to_vec(),
                first: first[p..p + n].to_vec(),
                second: second[p..p + n].to_vec(),
            })
        }
    }
}

/// First and second derivatives of `f` (uniform step `h`) by the fourth-order stencils of the
/// module documentation.
///
/// # Panics
/// If `f` has fewer than [`MIN_SAMPLES`] samples.
pub fn derivatives(f: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = f.len();
    assert!(n >= MIN_SAMPLES, "at least {MIN_SAMPLES} samples");
    let dot = |c: &[f64], xs: &[f64]| c.iter().zip(xs).map(|(a, b)| a * b).sum::<f64>();
    let (h1, h2) = (12.0 * h, 12.0 * h * h);
    let mut d1 = vec![0.0; n];
    let mut d2 = vec![0.0; n];
    for i in 2..n - 2 {
        let w = &f[i - 2..=i + 2];
        d1[i] = dot(&[1.0, -8.0, 0.0, 8.0, -1.0], w) / h1;
        d2[i] = dot(&[-1.0, 16.0, -30.0, 16.0, -1.0], w) / h2;
    }
    const D1_0: [f64; 5] = [-25.0, 48.0, -36.0, 16.0, -3.0];
    const D1_1: [f64; 5] = [-3.0, -10.0, 18.0, -6.0, 1.0];
    const D2_0: [f64; 6] = [45.0, -154.0, 214.0, -156.0, 61.0, -10.0];
    const D2_1: [f64; 6] = [10.0, -15.0, -4.0, 14.0, -6.0, 1.0];
    let head = &f[..6];
    let tail: Vec<f64> = f[n - 6..].iter().rev().copied().collect();
    d1[0] = dot(&D1_0, head) / h1;
    d1[1] = dot(&D1_1, head) / h1;
    d2[0] = dot(&D2_0, head) / h2;
    d2[1] = dot(&D2_1, head) / h2;
    // Mirrored stencils: the sample order is reversed, so odd derivatives change sign.
    d1[n - 1] = -dot(&D1_0, &tail) / h1;
    d1[n - 2] = -dot(&D1_1, &tail) / h1;
    d2[n - 1] = dot(&D2_0, &tail) / h2;
    d2[n - 2] = dot(&D2_1, &tail) / h2;
    (d1, d2)
}

/// One filter section in transposed direct form II: y = b0 x + z1, z1 ← b1 x − a1 y + z2,
/// z2 ← b2 x − a2 y (a0 = 1). DC gain is 1 for every section.
#[derive(Debug, Clone, Copy)]
struct Section {
    b: [f64; 3],
    a: [f64; 2],
}

/// The sections of an order-`n` Butterworth low-pass at `cutoff_hz` for sampling at `fs_hz`.
fn design(n: u32, cutoff_hz: f64, fs_hz: f64) -> Vec<Section> {
    let k = (PI * cutoff_hz / fs_hz).tan();
    let mut out = Vec::new();
    for j in 0..n / 2 {
        let inv_q = 2.0 * (PI * (2 * j + 1) as f64 / (2 * n) as f64).sin();
        let norm = 1.0 / (1.0 + k * inv_q + k * k);
        let b0 = k * k * norm;
        out.push(Section {
            b: [b0, 2.0 * b0, b0],
            a: [2.0 * (k * k - 1.0) * norm, (1.0 - k * inv_q + k * k) * norm],
        });
    }
    if n % 2 == 1 {
        let b0 = k / (1.0 + k);
        out.push(Section {
            b: [b0, b0, 0.0],
            a: [(k - 1.0) / (k + 1.0), 0.0],
        });
    }
    out
}

/// Runs the sections over `x` in place, each starting in the steady state of `x[0]`.
fn run(sections: &[Section], x: &mut [f64]) {
    for s in sections {
        let c = x[0];
        let (mut z1, mut z2) = ((1.0 - s.b[0]) * c, (s.b[2] - s.a[1]) * c);
        for v in x.iter_mut() {
            let input = *v;
            let y = s.b[0] * input + z1;
            z1 = s.b[1] * input - s.a[0] * y + z2;
            z2 = s.b[2] * input - s.a[1] * y;
            *v = y;
        }
    }
}

/// `x` extended by `p` reflected samples at each end.
fn pad(x: &[f64], p: usize, padding: Padding) -> Vec<f64> {
    let n = x.len();
    let (first, last) = (x[0], x[n - 1]);
    let reflect = |end: f64, v: f64| match padding {
        Padding::Even => v,
        Padding::Odd => 2.0 * end - v,
    };
    let mut out = Vec::with_capacity(n + 2 * p);
    out.extend((1..=p).rev().map(|k| reflect(first, x[k])));
    out.extend_from_slice(x);
    out.extend((1..=p).map(|k| reflect(last, x[n - 1 - k])));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Amplitude and phase of the component at `f` (least squares on sin and cos).
    fn component(y: &[f64], f: f64, fs: f64) -> (f64, f64) {
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (i, v) in y.iter().enumerate() {
            let w = 2.0 * PI * f * i as f64 / fs;
            let (s, c) = w.sin_cos();
            ss += s * s;
            sc += s * c;
            cc += c * c;
            ys += v * s;
            yc += v * c;
        }
        let det = ss * cc - sc * sc;
        let a = (ys * cc - yc * sc) / det;
        let b = (yc * ss - ys * sc) / det;
        (a.hypot(b), b.atan2(a))
    }

    fn lp(cutoff_hz: f64, order: u32) -> LowPass {
        LowPass {
            cutoff_hz,
            order,
            padding: Padding::Even,
        }
    }

    #[test]
    fn a_sinusoid_below_the_cutoff_passes_and_one_above_is_attenuated_as_designed() {
        let fs = 1000.0;
        for order in FILTER_ORDERS {
            let filter = lp(6.0, order);
            for f in [1.0, 3.0, 6.0, 10.0, 20.0] {
                let x: Vec<f64> = (0..8000)
                    .map(|i| (2.0 * PI * f * i as f64 / fs).sin())
                    .collect();
                let y = filter.apply(&x, fs).unwrap();
                // Away from the ends, where the steady state holds.
                let (amp, phase) = component(&y[2000..6000], f, fs);
                let expect = filter.gain(f, fs);
                assert_relative_eq!(amp, expect, max_relative = 2e-3, epsilon = 1e-6);
                assert!(phase.abs() < 1e-6 || amp < 1e-4, "zero lag: {phase}");
            }
        }
        let g = lp(6.0, 4);
        assert_relative_eq!(g.gain(6.0, 1000.0), 0.5, epsilon = 1e-12);
        assert!(g.gain(1.0, 1000.0) > 0.999);
        assert!(g.gain(20.0, 1000.0) < 0.01);
    }

    #[test]
    fn constants_and_even_cosine_movements_pass_unchanged_to_the_edges() {
        let fs = 100.0;
        let c = vec![3.5; 50];
        for v in lp(6.0, 4).apply(&c, fs).unwrap() {
            assert_relative_eq!(v, 3.5, epsilon = 1e-12);
        }
        // θ(t) = θ0 (1 + cos(πt/T))/2 over [0, T]: even about both ends.
        let (t_end, n) = (1.55, 156);
        let x: Vec<f64> = (0..n)
            .map(|i| 2.0 * (1.0 + (PI * i as f64 / (n - 1) as f64).cos()) / 2.0)
            .collect();
        let y = lp(6.0, 4).apply(&x, (n - 1) as f64 / t_end).unwrap();
        for (a, b) in x.iter().zip(&y) {
            assert!((a - b).abs() < 1e-4, "{a} vs {b}");
        }
    }

    #[test]
    fn finite_differences_are_exact_on_quartics_and_converge_on_sines() {
        let p = |t: f64| 1.0 - 2.0 * t + 0.5 * t * t + 3.0 * t.powi(3) - 1.5 * t.powi(4);
        let dp = |t: f64| -2.0 + t + 9.0 * t * t - 6.0 * t.powi(3);
        let ddp = |t: f64| 1.0 + 18.0 * t - 18.0 * t * t;
        let h = 0.05;
        let f: Vec<f64> = (0..12).map(|i| p(i as f64 * h)).collect();
        let (d1, d2) = derivatives(&f, h);
        for i in 0..12 {
            let t = i as f64 * h;
            assert_relative_eq!(d1[i], dp(t), epsilon = 1e-9);
            assert_relative_eq!(d2[i], ddp(t), epsilon = 1e-7);
        }
        // Error falls as h⁴ (factor 16 per halving) on sin(3t).
        let err = |h: f64| {
            let n = (1.0 / h) as usize + 1;
            let f: Vec<f64> = (0..n).map(|i| (3.0 * i as f64 * h).sin()).collect();
            let (d1, d2) = derivatives(&f, h);
            (0..n)
                .map(|i| {
                    let t = i as f64 * h;
                    (d1[i] - 3.0 * (3.0 * t).cos())
                        .abs()
                        .max((d2[i] + 9.0 * (3.0 * t).sin()).abs())
                })
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (err(0.02), err(0.01));
        assert!(e2 < e1 / 10.0, "{e1} → {e2}");
        assert!(e2 < 1e-4);
    }

    #[test]
    fn smoothing_then_differentiating_a_known_signal() {
        // θ = sin(2π·0.5 t) at 200 Hz, filtered at 6 Hz: derivatives within the filter's gain.
        let fs = 200.0;
        let w = 2.0 * PI * 0.5;
        let x: Vec<f64> = (0..800).map(|i| (w * i as f64 / fs).sin()).collect();
        let f = LowPass {
            cutoff_hz: 6.0,
            order: 4,
            padding: Padding::Odd,
        };
        let d = smooth_and_differentiate(&x, 1.0 / fs, Some(&f)).unwrap();
        for i in 100..700 {
            let t = i as f64 / fs;
            assert!((d.first[i] - w * (w * t).cos()).abs() < 1e-3 * w);
            assert!((d.second[i] + w * w * (w * t).sin()).abs() < 1e-3 * w * w);
        }
    }

    #[test]
    fn bad_settings_are_refused() {
        let x = vec![0.0; 20];
        assert_eq!(lp(6.0, 3).apply(&x, 100.0), Err(FilterError::Order(3)));
        assert!(matches!(
            lp(60.0, 4).apply(&x, 100.0),
            Err(FilterError::Cutoff { .. })
        ));
        assert!(matches!(
            smooth_and_differentiate(&x[..4], 0.01, None),
            Err(FilterError::TooShort { samples: 4 })
        ));
        assert!(smooth_and_differentiate(&x, 0.0, None).is_err());
    }
}
