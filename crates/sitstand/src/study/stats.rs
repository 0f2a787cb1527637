//! Descriptive statistics used by the summaries: mean and sample SD, least-squares lines,
//! percentiles. All are computed in a fixed order, so results do not depend on thread count.

use serde::{Deserialize, Serialize};

/// Mean and sample standard deviation (n − 1 in the denominator; 0 when n < 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanSd {
    pub mean: f64,
    pub sd: f64,
    pub n: usize,
}

impl MeanSd {
    /// `None` for an empty sample.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<MeanSd> {
        let v: Vec<f64> = values.into_iter().collect();
        if v.is_empty() {
            return None;
        }
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n as f64;
        let sd = if n < 2 {
            0.0
        } else {
            (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
        };
        Some(MeanSd { mean, sd, n })
    }
}

/// Ordinary least-squares line y = intercept + slope · x, with the coefficient of determination
/// R² = 1 − SS_res / SS_tot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearFit {
    pub slope: f64,
    pub intercept: f64,
    pub r_squared: f64,
    pub n: usize,
}

impl LinearFit {
    /// `None` with fewer than two points or no spread in x.
    pub fn of(points: impl IntoIterator<Item = (f64, f64)>) -> Option<LinearFit> {
        let p: Vec<(f64, f64)> = points.into_iter().collect();
        let n = p.len();
        if n < 2 {
            return None;
        }
        let mx = p.iter().map(|q| q.0).sum::<f64>() / n as f64;
        let my = p.iter().map(|q| q.1).sum::<f64>() / n as f64;
        let sxx: f64 = p.iter().map(|q| (q.0 - mx) * (q.0 - mx)).sum();
        let sxy: f64 = p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
        let syy: f64 = p.iter().map(|q| (q.1 - my) * (q.1 - my)).sum();
        if sxx <= 0.0 {
            return None;
        }
        let slope = sxy / sxx;
        let intercept = my - slope * mx;
        let ss_res: f64 = p
            .iter()
            .map(|q| {
                let r = q.1 - intercept - slope * q.0;
                r * r
            })
            .sum();
        let r_squared = if syy > 0.0 { 1.0 - ss_res / syy } else { 1.0 };
        Some(LinearFit {
            slope,
            intercept,
            r_squared,
            n,
        })
    }
}

/// The five-number summary used for sensitivity results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub min: f64,
    pub p05: f64,
    pub median: f64,
    pub p95: f64,
    pub max: f64,
}

impl Spread {
    /// `None` for an empty sample. Percentiles interpolate linearly between order statistics
    /// (the "type 7" definition of R and NumPy's default).
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Spread> {
        let mut v: Vec<f64> = values.into_iter().collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        Some(Spread {
            min: v[0],
            p05: percentile_sorted(&v, 0.05),
            median: percentile_sorted(&v, 0.5),
            p95: percentile_sorted(&v, 0.95),
            max: v[v.len() - 1],
        })
    }
}

/// Percentile `q` ∈ [0, 1] of sorted values, linear interpolation between order statistics.
pub fn percentile_sorted(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = h.ceil() as usize;
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The signed value of largest magnitude (the "peak" of a moment that may change sign); the
/// first one wins ties. `None` for an empty sample.
/// Pearson's correlation of two series of equal length; `None` when either is constant.
pub fn correlation(a: &[f64], b: &[f64]) -> Option<f64> {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// The median of the finite values of `v`; `None` when there are none (the mean of the two
/// middle values for an even count).
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    let n = v.len();
    (n > 0).then(|| {
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    })
}

pub fn signed_peak(values: impl IntoIterator<Item = f64>) -> Option<f64> {
    values
        .into_iter()
        .fold(None, |best: Option<f64>, v| match best {
            Some(b) if b.abs() >= v.abs() => Some(b),
            _ => Some(v),
        })
}

/// Running mean and variance (Welford 1962): constant memory, fixed update order.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Running {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Running {
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }
    pub fn count(&self) -> u64 {
        self.n
    }
    /// `None` when empty.
    pub fn mean(&self) -> Option<f64> {
        (self.n > 0).then_some(self.mean)
    }
    /// Sample SD (n − 1); `None` with fewer than two values.
    pub fn sd(&self) -> Option<f64> {
        (self.n > 1).then(|| (self.m2 / (self.n - 1) as f64).sqrt())
    }
}

/// Streaming estimate of one quantile in constant memory: the P² algorithm of Jain & Chlamtac
/// (1985, Commun. ACM 28:1076). Exact (type-7 interpolation) while it has seen five values or
/// fewer; afterwards five markers track the quantile by piecewise-parabolic interpolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct P2Quantile {
    p: f64,
    count: usize,
    heights: [f64; 5],
    positions: [f64; 5],
    desired: [f64; 5],
    increments: [f64; 5],
}

impl P2Quantile {
    /// Tracks quantile `p` ∈ (0, 1).
    pub fn new(p: f64) -> Self {
        P2Quantile {
            p,
            count: 0,
            heights: [0.0; 5],
            positions: [1.0, 2.0, 3.0, 4.0, 5.0],
            desired: [1.0, 1.0 + 2.0 * p, 1.0 + 4.0 * p, 3.0 + 2.0 * p, 5.0],
            increments: [0.0, p / 2.0, p, (1.0 + p) / 2.0, 1.0],
        }
    }

    pub fn push(&mut self, x: f64) {
        if self.count < 5 {
            self.heights[self.count] = x;
            self.count += 1;
            if self.count == 5 {
                self.heights.sort_by(f64::total_cmp);
            }
            return;
        }
        self.count += 1;
        let q = &mut self.heights;
        let k = if x < q[0] {
            q[0] = x;
            0
        } else if x >= q[4] {
            q[4] = x;
            3
        } else {
            (0..4).find(|&i| x < q[i + 1]).unwrap_or(3)
        };
        for i in k + 1..5 {
            self.positions[i] += 1.0;
        }
        for i in 0..5 {
            self.desired[i] += self.increments[i];
        }
        for i in 1..4 {
            let d = self.desired[i] - self.positions[i];
            let n = self.positions;
            if (d >= 1.0 && n[i + 1] - n[i] > 1.0) || (d <= -1.0 && n[i - 1] - n[i] < -1.0) {
                let s = d.signum();
                let parabolic = q[i]
                    + s / (n[i + 1] - n[i - 1])
                        * ((n[i] - n[i - 1] + s) * (q[i + 1] - q[i]) / (n[i + 1] - n[i])
                            + (n[i + 1] - n[i] - s) * (q[i] - q[i - 1]) / (n[i] - n[i - 1]));
                q[i] = if q[i - 1] < parabolic && parabolic < q[i + 1] {
                    parabolic
                } else {
                    let j = if s > 0.0 { i + 1 } else { i - 1 };
                    q[i] + s * (q[j] - q[i]) / (n[j] - n[i])
                };
                self.positions[i] += s;
            }
        }
    }

    /// The current estimate; `None` when empty.
    pub fn value(&self) -> Option<f64> {
        match self.count {
            0 => None,
            1..=5 => {
                let mut v = self.heights[..self.count].to_vec();
                v.sort_by(f64::total_cmp);
                Some(percentile_sorted(&v, self.p))
            }
            _ => Some(self.heights[2]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn linear_fit_recovers_a_line_and_r_squared() {
        let f = LinearFit::of((0..10).map(|i| (i as f64, 2.0 + 0.5 * i as f64))).unwrap();
        assert_relative_eq!(f.slope, 0.5, epsilon = 1e-12);
        assert_relative_eq!(f.intercept, 2.0, epsilon = 1e-12);
        assert_relative_eq!(f.r_squared, 1.0, epsilon = 1e-12);
        // Symmetric noise: R² = 1 − SS_res/SS_tot by hand.
        let f = LinearFit::of([(0.0, 0.0), (1.0, 2.0), (2.0, 1.0), (3.0, 3.0)]).unwrap();
        assert_relative_eq!(f.slope, 0.8, epsilon = 1e-12);
        assert_relative_eq!(f.r_squared, 0.64, epsilon = 1e-12);
        assert!(LinearFit::of([(1.0, 1.0), (1.0, 2.0)]).is_none());
    }

    #[test]
    fn mean_sd_and_percentiles() {
        let m = MeanSd::of([1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_relative_eq!(m.mean, 2.5);
        assert_relative_eq!(m.sd, (5.0f64 / 3.0).sqrt());
        let s = Spread::of((1..=101).map(f64::from)).unwrap();
        assert_relative_eq!(s.p05, 6.0);
        assert_relative_eq!(s.median, 51.0);
        assert_relative_eq!(s.p95, 96.0);
        assert_eq!(signed_peak([0.1, -0.3, 0.2]), Some(-0.3));
    }

    #[test]
    fn running_moments_match_the_two_pass_formulas() {
        let xs = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0];
        let mut r = Running::default();
        xs.iter().for_each(|&x| r.push(x));
        let m = MeanSd::of(xs).unwrap();
        assert_relative_eq!(r.mean().unwrap(), m.mean, epsilon = 1e-12);
        assert_relative_eq!(r.sd().unwrap(), m.sd, epsilon = 1e-12);
    }

    #[test]
    fn p_square_tracks_tail_quantiles() {
        // A deterministic, irregular sample: a logistic map.
        let mut x = 0.3_f64;
        let mut values = Vec::new();
        let (mut lo, mut hi) = (P2Quantile::new(0.025), P2Quantile::new(0.975));
        for _ in 0..2000 {
            x = 3.99 * x * (1.0 - x);
            values.push(x);
            lo.push(x);
            hi.push(x);
        }
        values.sort_by(f64::total_cmp);
        let exact_lo = percentile_sorted(&values, 0.025);
        let exact_hi = percentile_sorted(&values, 0.975);
        assert!(
            (lo.value().unwrap() - exact_lo).abs() < 0.01,
            "{:?} vs {exact_lo}",
            lo.value()
        );
        assert!(
            (hi.value().unwrap() - exact_hi).abs() < 0.01,
            "{:?} vs {exact_hi}",
            hi.value()
        );
        // Exact for five values or fewer.
        let mut q = P2Quantile::new(0.5);
        [5.0, 1.0, 3.0].iter().for_each(|&v| q.push(v));
        assert_eq!(q.value(), Some(3.0));
    }
}
