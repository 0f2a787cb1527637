//! Step 3 of the method (lib.rs, *Method* and *Infeasibility certificate*): the least violation
//! `min ‖A x − b‖₂` over the box by Wolfe's minimum-norm-point algorithm, certified by the Farkas
//! bound [`Problem::violation_lower_bound`], and the start on the optimal ray for the relaxed
//! problem `A x = b − r*` of an infeasible frame.

use super::linalg::{norm, within};
use super::scaled::Scaled;
use crate::{Problem, Settings};

/// Corral capacity of Wolfe's algorithm (`M + 1` affinely independent points in `ℝ^M`).
pub(super) const CORRAL: usize = 8;
/// Barycentric weights below this are treated as zero.
const WOLFE_EPS: f64 = 1e-12;
/// A variable is on the face exposed by the least-violation residual `r` when
/// `|(Aᵀr)_i| > FACE_TOL ‖A_i‖ ‖r‖`.
const FACE_TOL: f64 = 1e-9;

/// Result of the least-violation solve.
pub(super) struct LeastViolation<const M: usize, const N: usize> {
    /// Residual `b − A x` at `x` (natural units).
    pub(super) r: [f64; M],
    /// A box-feasible minimiser (a convex combination of box vertices).
    pub(super) x: [f64; N],
    /// Certified lower bound on the least violation, and its rounding error.
    pub(super) lb: f64,
    pub(super) lb_err: f64,
    /// The residual meets the equality tolerance: the problem is feasible.
    pub(super) feasible: bool,
    /// `‖r‖ − lb` within the gap tolerance: `r` is certified least.
    pub(super) closed: bool,
}

/// The box vertex maximising `yᵀ A x`, and its point `b − A x` of `P = b − Z`.
#[inline(always)]
fn vertex<const M: usize, const N: usize>(p: &Problem<M, N>, y: &[f64; M]) -> ([f64; N], [f64; M]) {
    let mut x = [0.0; N];
    for i in 0..N {
        let mut c = 0.0;
        for j in 0..M {
            c += p.a[j][i] * y[j];
        }
        x[i] = if c > 0.0 { p.upper[i] } else { p.lower[i] };
    }
    (x, p.residual(&x))
}

/// Minimum-norm point of the affine hull of `pts[..m]`: barycentric weights `β` (`Σβ = 1`).
fn affine_min<const M: usize>(pts: &[[f64; M]; CORRAL], m: usize) -> Option<[f64; CORRAL]> {
    let mut beta = [0.0; CORRAL];
    if m == 1 {
        beta[0] = 1.0;
        return Some(beta);
    }
    let k = m - 1;
    // Normal equations of min ‖s_0 + Σ γ_k (s_k − s_0)‖.
    let mut g = [[0.0; CORRAL]; CORRAL];
    let mut rhs = [0.0; CORRAL];
    let mut dmax = 0.0f64;
    for a in 0..k {
        for c in 0..=a {
            let mut s = 0.0;
            for j in 0..M {
                s += (pts[a + 1][j] - pts[0][j]) * (pts[c + 1][j] - pts[0][j]);
            }
            g[a][c] = s;
        }
        dmax = dmax.max(g[a][a]);
        let mut s = 0.0;
        for j in 0..M {
            s -= (pts[a + 1][j] - pts[0][j]) * pts[0][j];
        }
        rhs[a] = s;
    }
    // Cholesky.
    let mut l = [[0.0; CORRAL]; CORRAL];
    for a in 0..k {
        let mut d = g[a][a];
        for c in 0..a {
            d -= l[a][c] * l[a][c];
        }
        if !(d > 1e-13 * dmax) {
            return None;
        }
        let da = d.sqrt();
        l[a][a] = da;
        for b in (a + 1)..k {
            let mut s = g[b][a];
            for c in 0..a {
                s -= l[b][c] * l[a][c];
            }
            l[b][a] = s / da;
        }
    }
    let mut y = [0.0; CORRAL];
    for a in 0..k {
        let mut s = rhs[a];
        for c in 0..a {
            s -= l[a][c] * y[c];
        }
        y[a] = s / l[a][a];
    }
    for a in (0..k).rev() {
        let mut s = y[a];
        for c in (a + 1)..k {
            s -= l[c][a] * y[c];
        }
        y[a] = s / l[a][a];
    }
    let mut sum = 0.0;
    for a in 0..k {
        beta[a + 1] = y[a];
        sum += y[a];
    }
    beta[0] = 1.0 - sum;
    Some(beta)
}

/// Least violation `min_{lo ≤ x ≤ hi} ‖A x − b‖₂` by Wolfe's minimum-norm-point algorithm
/// (Wolfe 1976) on the polytope `P = b − Z`, whose linear-minimisation oracle is the box vertex
/// of [`vertex`]. Its stopping test `‖y‖² − yᵀv` is the gap of the certificate
/// [`Problem::violation_lower_bound`]; on the right face the affine step lands exactly, so it
/// terminates finitely.
pub(super) fn least_violation<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    st: &Settings,
) -> LeastViolation<M, N> {
    let mut pts = [[0.0; M]; CORRAL];
    let mut xs = [[0.0; N]; CORRAL];
    let mut al = [0.0; CORRAL];
    let (x0, p0) = vertex(p, &p.b);
    pts[0] = p0;
    xs[0] = x0;
    al[0] = 1.0;
    let mut m = 1usize;
    let mut y = p0;
    let mut ny = norm(&y);
    let mut closed = false;
    let mut feasible = false;
    let (mut lb, mut lb_err) = (0.0, 0.0);
    for _ in 0..st.max_outer {
        if within(&y, &sc.tol_nat, None) {
            feasible = true;
            break;
        }
        (lb, lb_err) = p.violation_lower_bound(&y);
        if ny - lb <= st.residual_gap * ny + lb_err {
            closed = true;
            break;
        }
        let (xv, v) = vertex(p, &y);
        if m >= CORRAL.min(M + 1) || pts[..m].contains(&v) {
            break; // no progress possible (rounding)
        }
        pts[m] = v;
        xs[m] = xv;
        al[m] = 0.0;
        m += 1;
        // Minor cycle: move to the affine minimiser, dropping points whose weight vanishes.
        for _ in 0..CORRAL {
            let Some(beta) = affine_min(&pts, m) else {
                m -= 1; // the new vertex is affinely dependent: drop it
                break;
            };
            if beta[..m].iter().all(|&b| b > WOLFE_EPS) {
                al[..m].copy_from_slice(&beta[..m]);
                break;
            }
            let mut theta = 1.0f64;
            for k in 0..m {
                if beta[k] <= WOLFE_EPS {
                    let den = al[k] - beta[k];
                    let t = if den > 0.0 { al[k] / den } else { 0.0 };
                    theta = theta.min(t);
                }
            }
            let mut w = 0;
            let mut sum = 0.0;
            for k in 0..m {
                let a = (1.0 - theta) * al[k] + theta * beta[k];
                if a > WOLFE_EPS {
                    pts[w] = pts[k];
                    xs[w] = xs[k];
                    al[w] = a;
                    sum += a;
                    w += 1;
                }
            }
            if w == 0 {
                // Cannot happen in exact arithmetic; keep the best single point.
                w = 1;
                al[0] = 1.0;
                sum = 1.0;
            }
            for a in al[..w].iter_mut() {
                *a /= sum;
            }
            m = w;
        }
        let mut yn = [0.0; M];
        for k in 0..m {
            for j in 0..M {
                yn[j] += al[k] * pts[k][j];
            }
        }
        let nn = norm(&yn);
        if !(nn < ny) {
            break; // no decrease (rounding)
        }
        y = yn;
        ny = nn;
    }
    if !(closed || feasible) {
        (lb, lb_err) = p.violation_lower_bound(&y);
        closed = ny - lb <= st.residual_gap * ny + lb_err;
    }
    let mut x = [0.0; N];
    for k in 0..m {
        for i in 0..N {
            x[i] += al[k] * xs[k][i];
        }
    }
    for i in 0..N {
        x[i] = x[i].max(p.lower[i]).min(p.upper[i]);
    }
    LeastViolation {
        r: p.residual(&x),
        x,
        lb,
        lb_err,
        feasible,
        closed,
    }
}

/// Scaled multipliers `2 t₀ ŷ` along the ray of `r` (natural), with `t₀` the least that puts
/// every variable with `(Aᵀr)_i` clearly non-zero at the bound that `r` exposes.
pub(super) fn face_start<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    r: &[f64; M],
) -> [f64; M] {
    // Natural λ = t r  ⇔  scaled λ̂_j = t r_j R_j / 2, and then û_i = t c_i / (2 √w_i).
    let rnorm = norm(r);
    let mut t0 = 0.0f64;
    for i in 0..N {
        if !sc.movable[i] {
            continue;
        }
        let mut c = 0.0;
        let mut col2 = 0.0;
        for j in 0..M {
            c += p.a[j][i] * r[j];
            col2 += p.a[j][i] * p.a[j][i];
        }
        if !(c.abs() > FACE_TOL * col2.sqrt() * rnorm) {
            continue;
        }
        let cu = c / (2.0 * sc.sw[i]);
        let need = if cu > 0.0 {
            sc.hi[i] / cu
        } else {
            sc.lo[i] / cu
        };
        t0 = t0.max(need);
    }
    let mut lam = [0.0; M];
    if t0.is_finite() {
        for j in 0..M {
            if sc.active[j] {
                lam[j] = t0 * r[j] * sc.rs[j];
            }
        }
    }
    lam
}
