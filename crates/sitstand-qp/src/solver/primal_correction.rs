//! Step 2 of the method (lib.rs, *Method*): the primal correction that finishes a cold Newton run
//! stalled just short of the tolerance.

use super::active_set::step_to_first_bound;
use super::linalg::{chol_solve, within};
use super::scaled::Scaled;
use crate::Problem;

/// Primal correction of a Newton iterate that stalled just short of the tolerance (typically
/// because the optimal multipliers are huge and `Âᵀλ` has lost digits): move the strictly free
/// variables by the least-norm `δ` with `Â_F δ = b̂ − Â z`, directly in the primal, and accept
/// if the bounds still hold and the equalities now meet the tolerance. Stationarity then holds
/// up to `2√w δ`, negligible against the (large) multiplier terms.
pub(super) fn primal_polish<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    lam: &[f64; M],
) -> Option<[f64; N]> {
    let u = sc.at(lam);
    let mut z = sc.clip(&u);
    let mut free = [false; N];
    for i in 0..N {
        free[i] = sc.movable[i] && u[i] > sc.lo[i] && u[i] < sc.hi[i];
    }
    // Each pass either meets the equalities or pins one more variable at the bound it would
    // cross.
    let mut passes = 0;
    'outer: while passes < N + 2 {
        passes += 1;
        let mut h = [[0.0; M]; M];
        for j in 0..M {
            if !sc.active[j] {
                h[j][j] = 1.0;
            }
        }
        for i in 0..N {
            if free[i] {
                for j in 0..M {
                    for l in 0..=j {
                        h[j][l] += sc.a[j][i] * sc.a[l][i];
                    }
                }
            }
        }
        let az = sc.a_mul(&z);
        let mut r = [0.0; M];
        for j in 0..M {
            if sc.active[j] {
                r[j] = sc.b[j] - az[j];
            }
        }
        let nu = chol_solve(&h, &r)?;
        let dz = sc.at(&nu);
        // Largest step ≤ 1 keeping the free variables within their bounds.
        let block = step_to_first_bound(sc, &free, &mut z, &dz);
        if block == usize::MAX {
            if passes >= 2 {
                break 'outer;
            }
        } else {
            free[block] = false;
            z[block] = if dz[block] > 0.0 {
                sc.hi[block]
            } else {
                sc.lo[block]
            };
        }
    }
    // Back to natural units, keeping the bound values exact.
    let mut x = sc.x_of(p, &u);
    for i in 0..N {
        if sc.movable[i] {
            x[i] = if z[i] <= sc.lo[i] {
                p.lower[i]
            } else if z[i] >= sc.hi[i] {
                p.upper[i]
            } else {
                (z[i] / sc.sw[i]).max(p.lower[i]).min(p.upper[i])
            };
        }
    }
    if within(&p.residual(&x), &sc.tol_nat, Some(&sc.active)) {
        Some(x)
    } else {
        None
    }
}
