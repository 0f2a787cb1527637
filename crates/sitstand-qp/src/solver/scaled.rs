//! The problem in scaled units (lib.rs, *Scaling*): `z = √w ∘ x`, fixed variables moved to the
//! right-hand side, rows of `Â = R⁻¹ A W^{-1/2}` normalised to unit Euclidean norm, so that the
//! problem is the projection `min ½‖z‖²`, `Â z = b̂`, `l ≤ z ≤ h`; and the products with `Â` every
//! method needs.

use crate::Problem;

/// The problem in scaled units: `z = √w ∘ x`, rows of `Â` of unit Euclidean norm over the
/// movable variables, fixed variables (`lo = hi`) moved into the right-hand side.
pub(super) struct Scaled<const M: usize, const N: usize> {
    /// `Â`, zero in fixed columns and inactive rows.
    pub(super) a: [[f64; N]; M],
    /// `b̂` on active rows.
    pub(super) b: [f64; M],
    /// Scaled bounds.
    pub(super) lo: [f64; N],
    pub(super) hi: [f64; N],
    /// `√w` (so `x = z / √w`).
    pub(super) sw: [f64; N],
    pub(super) movable: [bool; N],
    /// A row is inactive when no movable variable has a non-zero coefficient in it.
    pub(super) active: [bool; M],
    /// Row scales `R_j` (1 on inactive rows).
    pub(super) rs: [f64; M],
    /// Scaled per-row equality tolerance (active rows).
    pub(super) tol: [f64; M],
    /// Natural per-row equality tolerance.
    pub(super) tol_nat: [f64; M],
}

impl<const M: usize, const N: usize> Scaled<M, N> {
    pub(super) fn new(p: &Problem<M, N>, eq_tol: f64) -> Self {
        let mut sw = [0.0; N];
        let mut lo = [0.0; N];
        let mut hi = [0.0; N];
        let mut movable = [false; N];
        for i in 0..N {
            sw[i] = p.weights[i].sqrt();
            lo[i] = p.lower[i] * sw[i];
            hi[i] = p.upper[i] * sw[i];
            movable[i] = lo[i] < hi[i];
        }
        let tol_nat = p.tolerance(eq_tol);
        let mut a = [[0.0; N]; M];
        let mut b = [0.0; M];
        let mut active = [false; M];
        let mut rs = [1.0; M];
        let mut tol = [0.0; M];
        for j in 0..M {
            let mut bj = p.b[j];
            let mut amax = 0.0f64;
            for i in 0..N {
                if movable[i] {
                    let c = p.a[j][i] / sw[i];
                    a[j][i] = c;
                    amax = amax.max(c.abs());
                } else {
                    bj -= p.a[j][i] * p.lower[i];
                }
            }
            if amax > 0.0 && amax.is_finite() {
                let mut n2 = 0.0;
                for &c in a[j].iter() {
                    let q = c / amax;
                    n2 += q * q;
                }
                let r = amax * n2.sqrt();
                let inv = 1.0 / r;
                for c in a[j].iter_mut() {
                    *c *= inv;
                }
                active[j] = true;
                rs[j] = r;
                b[j] = bj * inv;
                tol[j] = tol_nat[j] * inv;
            } else {
                a[j] = [0.0; N];
            }
        }
        Scaled {
            a,
            b,
            lo,
            hi,
            sw,
            movable,
            active,
            rs,
            tol,
            tol_nat,
        }
    }

    /// `Âᵀ y`.
    #[inline(always)]
    pub(super) fn at(&self, y: &[f64; M]) -> [f64; N] {
        let mut u = [0.0; N];
        for j in 0..M {
            let yj = y[j];
            for i in 0..N {
                u[i] += self.a[j][i] * yj;
            }
        }
        u
    }

    /// `z(u) = clip(u, lo, hi)` (fixed variables contribute nothing: their columns are zero).
    #[inline(always)]
    pub(super) fn clip(&self, u: &[f64; N]) -> [f64; N] {
        let mut z = [0.0; N];
        for i in 0..N {
            z[i] = u[i].max(self.lo[i]).min(self.hi[i]);
        }
        z
    }

    /// `Â z`.
    #[inline(always)]
    pub(super) fn a_mul(&self, z: &[f64; N]) -> [f64; M] {
        let mut r = [0.0; M];
        for j in 0..M {
            let mut s = 0.0;
            for i in 0..N {
                s += self.a[j][i] * z[i];
            }
            r[j] = s;
        }
        r
    }

    /// Whether `Â z(λ̂)` meets `target` to the scaled tolerance on every active row.
    pub(super) fn meets(&self, target: &[f64; M], lam: &[f64; M]) -> bool {
        let az = self.a_mul(&self.clip(&self.at(lam)));
        (0..M).all(|j| !self.active[j] || (target[j] - az[j]).abs() <= self.tol[j])
    }

    /// The natural primal point `x(λ̂)`, exactly within the natural bounds.
    pub(super) fn x_of(&self, p: &Problem<M, N>, u: &[f64; N]) -> [f64; N] {
        let mut x = [0.0; N];
        for i in 0..N {
            x[i] = if !self.movable[i] || u[i] <= self.lo[i] {
                p.lower[i]
            } else if u[i] >= self.hi[i] {
                p.upper[i]
            } else {
                (u[i] / self.sw[i]).max(p.lower[i]).min(p.upper[i])
            };
        }
        x
    }
}
