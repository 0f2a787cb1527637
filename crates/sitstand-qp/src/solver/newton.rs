//! Step 1 of the method (lib.rs, *Method*): semismooth Newton ascent on the scaled dual, with the
//! damped exact line search along the piecewise-quadratic dual. Also the inner solver of the
//! proximal point ([`super::proximal`](mod@super::proximal)) and of the relaxed problem of an infeasible frame.

use super::linalg::chol_solve;
use super::scaled::Scaled;

/// Levenberg–Marquardt shift added when the generalised Hessian is singular.
const REGULARISATION: f64 = 1e-9;
/// A dual slope remaining beyond the last breakpoint below this fraction of the initial slope
/// is rounding on a flat ray, not unboundedness.
const FLAT_RAY: f64 = 1e-9;
/// Extra Newton steps allowed after the tolerance is met, aiming for `TIGHT` times it.
const EXTRA_STEPS: u32 = 2;
const TIGHT: f64 = 1e-3;

/// Line-search outcome.
enum Step {
    /// Step length maximising along the direction.
    To(f64),
    /// Unbounded beyond this step length.
    Unbounded(f64),
}

/// How a Newton run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Exit {
    Converged,
    /// The line search found the dual unbounded along the Newton direction (a Farkas ray).
    Unbounded,
    MaxIter,
    Stalled,
}

/// Damped exact line search: maximise the concave piecewise-quadratic `φ(t) = G(λ + t d)` over
/// `0 < t ≤ 1`.
///
/// `φ'(t) = φ'(0) − t β − Σ_i v_i (z_i(u_i + t v_i) − z_i(u_i))` is piecewise linear and
/// non-increasing; its slope changes by `∓v_i²` where variable `i` enters or leaves its free
/// interval. The breakpoints are walked in increasing order until `φ'` changes sign. With the
/// right active set the root is exactly `t = 1` (the Newton point). Roots beyond 1 are not
/// taken: past the Newton step the model is stale and the next iteration re-linearises (an
/// unlimited exact search can fly off along an almost flat ray and inflate `λ`).
///
/// If `φ'` stays positive beyond the last breakpoint (only possible with `β = 0`), the dual is
/// unbounded along `d` — unless that remaining slope is negligible against `φ'(0)` (a flat ray,
/// e.g. a target on the boundary of the achievable set, seen through rounding).
#[inline(always)]
fn line_search<const M: usize, const N: usize>(
    sc: &Scaled<M, N>,
    u: &[f64; N],
    v: &[f64; N],
    p0: f64,
    beta: f64,
) -> Step {
    const INF: f64 = f64::INFINITY;
    let mut enter = [INF; N];
    let mut leave = [INF; N];
    let mut s = -beta;
    let mut smag = beta;
    for i in 0..N {
        let vi = v[i];
        if !sc.movable[i] || vi == 0.0 {
            continue;
        }
        let (lo, hi, ui) = (sc.lo[i], sc.hi[i], u[i]);
        let v2 = vi * vi;
        smag += v2;
        if vi > 0.0 {
            if ui < lo {
                enter[i] = (lo - ui) / vi;
                leave[i] = (hi - ui) / vi;
            } else if ui < hi {
                s -= v2;
                leave[i] = (hi - ui) / vi;
            }
        } else if ui > hi {
            enter[i] = (hi - ui) / vi;
            leave[i] = (lo - ui) / vi;
        } else if ui > lo {
            s -= v2;
            leave[i] = (lo - ui) / vi;
        }
    }
    let flat = 1e-14 * smag;
    let thr = FLAT_RAY * p0;
    let mut t = 0.0;
    let mut p = p0;
    loop {
        let mut te = INF;
        let mut idx = usize::MAX;
        let mut is_enter = false;
        for i in 0..N {
            if enter[i] < te {
                te = enter[i];
                idx = i;
                is_enter = true;
            }
            if leave[i] < te {
                te = leave[i];
                idx = i;
                is_enter = false;
            }
        }
        if idx == usize::MAX {
            if s < -flat {
                return Step::To((t - p / s).min(1.0));
            }
            if p <= thr {
                return Step::To(t.min(1.0));
            }
            return Step::Unbounded(t);
        }
        let pe = p + s * (te - t);
        if pe <= 0.0 {
            let root = if s < 0.0 { (t - p / s).min(te) } else { t };
            return Step::To(root.min(1.0));
        }
        t = te;
        p = pe;
        let v2 = v[idx] * v[idx];
        if is_enter {
            s -= v2;
            enter[idx] = INF;
        } else {
            s += v2;
            leave[idx] = INF;
        }
    }
}

/// Semismooth Newton ascent on `G(λ) = linᵀλ − ½ Σ κ_j λ_j² + Σ_i ψ_i((Âᵀλ)_i)` where
/// `ψ_i(u) = min_{lo ≤ z ≤ hi} ½ z² − u z`. Stops when `|∇G_j| ≤ tol_j` on every active row.
#[allow(clippy::too_many_arguments)]
pub(super) fn newton<const M: usize, const N: usize>(
    sc: &Scaled<M, N>,
    lin: &[f64; M],
    kappa: &[f64; M],
    lam: &mut [f64; M],
    tol: &[f64; M],
    max_iter: u32,
    iters: &mut u32,
) -> Exit {
    let mut k = 0u32;
    // Once the tolerance is met, up to `EXTRA_STEPS` more steps aim for `TIGHT · tol` (free when
    // the last step landed exactly, as it does with a non-singular Hessian; it matters when the
    // Hessian is singular, e.g. dependent rows). The iterate that met the tolerance is kept.
    let mut extra = 0u32;
    let mut met: Option<[f64; M]> = None;
    loop {
        let u = sc.at(lam);
        let z = sc.clip(&u);
        let az = sc.a_mul(&z);
        let mut grad = [0.0; M];
        let mut converged = true;
        let mut tight = true;
        for j in 0..M {
            if sc.active[j] {
                grad[j] = lin[j] - kappa[j] * lam[j] - az[j];
                // `!(x <= t)` also catches NaN.
                if !(grad[j].abs() <= tol[j]) {
                    converged = false;
                }
                if !(grad[j].abs() <= TIGHT * tol[j]) {
                    tight = false;
                }
            }
        }
        if !converged {
            if let Some(saved) = met {
                // An extra step made it worse: return the iterate that met the tolerance.
                *lam = saved;
                return Exit::Converged;
            }
        } else if tight || extra >= EXTRA_STEPS || k >= max_iter {
            return Exit::Converged;
        } else {
            extra += 1;
            met = Some(*lam);
        }
        if k >= max_iter {
            return Exit::MaxIter;
        }
        k += 1;
        *iters += 1;

        // Generalised Hessian −∂²G = Â_F Â_Fᵀ + diag(κ); a variable exactly at a kink is free.
        let mut h = [[0.0; M]; M];
        for j in 0..M {
            h[j][j] = if sc.active[j] { kappa[j] } else { 1.0 };
        }
        for i in 0..N {
            if sc.movable[i] && u[i] >= sc.lo[i] && u[i] <= sc.hi[i] {
                for j in 0..M {
                    let aji = sc.a[j][i];
                    if aji != 0.0 {
                        for l in 0..=j {
                            h[j][l] += aji * sc.a[l][i];
                        }
                    }
                }
            }
        }
        let d = match chol_solve(&h, &grad) {
            Some(d) => d,
            None => {
                for j in 0..M {
                    if sc.active[j] {
                        h[j][j] += REGULARISATION;
                    }
                }
                // Still failing (cannot happen for a PSD matrix plus the shift, barring
                // rounding): fall back to the gradient direction.
                chol_solve(&h, &grad).unwrap_or(grad)
            }
        };
        let v = sc.at(&d);
        let mut p0 = 0.0;
        let mut beta = 0.0;
        for j in 0..M {
            p0 += d[j] * grad[j];
            beta += kappa[j] * d[j] * d[j];
        }
        if !(p0 > 0.0) {
            if let Some(saved) = met {
                *lam = saved;
                return Exit::Converged;
            }
            return Exit::Stalled;
        }
        let (t, unbounded) = match line_search(sc, &u, &v, p0, beta) {
            Step::To(t) => (t, false),
            Step::Unbounded(t) => (t, true),
        };
        let mut changed = false;
        for j in 0..M {
            let nl = lam[j] + t * d[j];
            changed |= nl != lam[j];
            lam[j] = nl;
        }
        if unbounded {
            // Beyond the last breakpoint the gradient is constant: converged there or never.
            let z = sc.clip(&sc.at(lam));
            let az = sc.a_mul(&z);
            for j in 0..M {
                if sc.active[j] && !((lin[j] - kappa[j] * lam[j] - az[j]).abs() <= tol[j]) {
                    if let Some(saved) = met {
                        *lam = saved;
                        return Exit::Converged;
                    }
                    return Exit::Unbounded;
                }
            }
            return Exit::Converged;
        }
        if !changed {
            if let Some(saved) = met {
                *lam = saved;
                return Exit::Converged;
            }
            return Exit::Stalled;
        }
    }
}
