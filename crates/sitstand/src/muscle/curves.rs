//! Normalised force–length and force–velocity curves of the contractile element \[P Eq. 5\].

use crate::config::{ForceLengthCurve, ForceVelocityConfig, ForceVelocityCurve};

/// Active force–length curve f_ce(L̃). The paper's source (its ref. 30) is not identified; the
/// default is the Gaussian of Thelen (2003), f_ce = exp(−(L̃ − 1)² / γ), γ = 0.45.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ForceLength {
    pub curve: ForceLengthCurve,
    /// γ of the Gaussian.
    pub width: f64,
}

impl ForceLength {
    /// f_ce at fibre-length ratio L̃ (fibre length / optimal fibre length).
    #[inline]
    pub fn at(&self, ratio: f64) -> f64 {
        match self.curve {
            ForceLengthCurve::Gaussian => {
                let d = ratio - 1.0;
                (-d * d / self.width).exp()
            }
            ForceLengthCurve::Constant => 1.0,
        }
    }
}

/// Force–velocity curve f_v(ṽ) after Zajac (1989), ṽ = (dL̃/dt) / v_max (negative when
/// shortening). Shortening: Hill's hyperbola f_v = (1 + ṽ) / (1 − ṽ / A), A the concentric
/// curvature, zero at ṽ ≤ −1. Lengthening: f_v = (f_ecc ṽ + c) / (ṽ + c), rising from 1 towards
/// f_ecc, with c = (f_ecc − 1) / (s (1 + 1/A)) so that its slope at ṽ = 0 is s times the
/// concentric slope 1 + 1/A.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ForceVelocity {
    pub curve: ForceVelocityCurve,
    /// v_max, in optimal fibre lengths per second.
    pub max_velocity_lo_per_s: f64,
    concentric_curvature: f64,
    eccentric_force_max: f64,
    eccentric_c: f64,
}

impl ForceVelocity {
    pub fn from_config(c: &ForceVelocityConfig) -> Self {
        let a = c.concentric_curvature;
        ForceVelocity {
            curve: c.curve,
            max_velocity_lo_per_s: c.max_contraction_velocity_lo_per_s,
            concentric_curvature: a,
            eccentric_force_max: c.eccentric_force_max,
            eccentric_c: (c.eccentric_force_max - 1.0).max(1e-12)
                / (c.eccentric_slope_factor * (1.0 + 1.0 / a)),
        }
    }

    /// f_v at fibre-length-ratio rate dL̃/dt (1/s).
    #[inline]
    pub fn at(&self, ratio_rate_per_s: f64) -> f64 {
        if self.curve == ForceVelocityCurve::Constant {
            return 1.0;
        }
        let v = ratio_rate_per_s / self.max_velocity_lo_per_s;
        if v <= -1.0 {
            0.0
        } else if v < 0.0 {
            (1.0 + v) / (1.0 - v / self.concentric_curvature)
        } else {
            (self.eccentric_force_max * v + self.eccentric_c) / (v + self.eccentric_c)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Scenario;
    use approx::assert_relative_eq;

    fn fv() -> ForceVelocity {
        ForceVelocity::from_config(&Scenario::paper_default().muscles.force_velocity)
    }

    #[test]
    fn force_velocity_is_continuous_and_bounded() {
        let f = fv();
        assert_relative_eq!(f.at(0.0), 1.0);
        assert_relative_eq!(f.at(-1e-9), 1.0, epsilon = 1e-7);
        assert_eq!(f.at(-10.0), 0.0);
        assert_eq!(f.at(-20.0), 0.0);
        assert!(f.at(1e6) < 1.8 && f.at(1e6) > 1.79);
        // Monotone increasing in velocity.
        let mut last = -1.0;
        for i in -200..=200 {
            let y = f.at(i as f64 * 0.1);
            assert!(y >= last);
            last = y;
        }
    }

    #[test]
    fn eccentric_slope_is_the_configured_multiple_of_the_concentric_slope() {
        let f = fv();
        let h = 1e-7;
        let vmax = f.max_velocity_lo_per_s;
        let conc = (f.at(0.0) - f.at(-h * vmax)) / h;
        let ecc = (f.at(h * vmax) - f.at(0.0)) / h;
        assert_relative_eq!(conc, 1.0 + 1.0 / 0.25, epsilon = 1e-4);
        assert_relative_eq!(ecc / conc, 2.0, epsilon = 1e-4);
    }

    #[test]
    fn gaussian_force_length_peaks_at_optimal_length() {
        let fl = ForceLength {
            curve: ForceLengthCurve::Gaussian,
            width: 0.45,
        };
        assert_eq!(fl.at(1.0), 1.0);
        assert_relative_eq!(fl.at(1.5), (-0.25f64 / 0.45).exp());
        assert_relative_eq!(fl.at(0.7), fl.at(1.3), epsilon = 1e-15);
    }
}
