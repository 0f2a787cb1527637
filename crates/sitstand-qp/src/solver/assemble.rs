//! From an iterate to a [`Solution`]: the bound and equality multipliers in natural units and
//! the status the point certifies (lib.rs, *KKT conditions*, *README*).

use super::least_violation::LeastViolation;
use super::linalg::{norm, within};
use super::scaled::Scaled;
use crate::{Method, Multipliers, Problem, Solution, Status};

/// Multipliers from the scaled dual point (see [`Multipliers`] for the convention).
pub(super) fn multipliers<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    lam: &[f64; M],
    u: &[f64; N],
) -> Multipliers<M, N> {
    let mut equality = [0.0; M];
    for j in 0..M {
        if sc.active[j] {
            equality[j] = 2.0 * lam[j] / sc.rs[j];
        }
    }
    let mut lower = [0.0; N];
    let mut upper = [0.0; N];
    for i in 0..N {
        if sc.movable[i] {
            if u[i] > sc.hi[i] {
                upper[i] = 2.0 * (u[i] - sc.hi[i]) * sc.sw[i];
            } else if u[i] < sc.lo[i] {
                lower[i] = 2.0 * (sc.lo[i] - u[i]) * sc.sw[i];
            }
        } else {
            let mut d = 2.0 * p.weights[i] * p.lower[i];
            for j in 0..M {
                d -= p.a[j][i] * equality[j];
            }
            if d >= 0.0 {
                lower[i] = d;
            } else {
                upper[i] = -d;
            }
        }
    }
    Multipliers {
        equality,
        lower,
        upper,
    }
}

/// Assembles the solution at `x` with the given multipliers. `lv`: the least-violation result,
/// when one was computed (it certifies infeasibility).
#[allow(clippy::too_many_arguments)]
pub(super) fn finish<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    x: [f64; N],
    multipliers: Multipliers<M, N>,
    lv: Option<&LeastViolation<M, N>>,
    kkt: bool,
    iterations: u32,
    method: Method,
) -> Solution<M, N> {
    let residual = p.residual(&x);
    let status = if within(&residual, &sc.tol_nat, None) {
        if kkt {
            Status::Optimal
        } else {
            // Feasible to tolerance but not certified optimal: never claim optimality.
            Status::NotConverged { residual }
        }
    } else {
        let (lb, err, closed) = match lv {
            Some(lv) => (lv.lb, lv.lb_err, lv.closed),
            None => {
                // Infeasible only through zero rows (the rest converged): exact certificate.
                let (lb, err) = p.violation_lower_bound(&residual);
                let ub = norm(&residual);
                (lb, err, ub - lb <= 1e-12 * ub + err)
            }
        };
        if closed || lb - err > norm(&sc.tol_nat) {
            Status::Infeasible {
                residual,
                // Conservative: certified even allowing for the rounding of its evaluation.
                lower_bound: (lb - err).max(0.0),
            }
        } else {
            Status::NotConverged { residual }
        }
    };
    Solution {
        x,
        status,
        objective: p.objective(&x),
        iterations,
        multipliers,
        method,
    }
}

/// The solution at the dual point `λ̂` (scaled): `x = x(λ̂)` and its multipliers.
pub(super) fn from_dual<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    lam: &[f64; M],
    lv: Option<&LeastViolation<M, N>>,
    iterations: u32,
    method: Method,
) -> Solution<M, N> {
    let u = sc.at(lam);
    let x = sc.x_of(p, &u);
    let mu = multipliers(p, sc, lam, &u);
    finish(p, sc, x, mu, lv, true, iterations, method)
}

/// All multipliers zero (no certificate: the solution cannot claim optimality).
pub(super) fn zero_multipliers<const M: usize, const N: usize>() -> Multipliers<M, N> {
    Multipliers {
        equality: [0.0; M],
        lower: [0.0; N],
        upper: [0.0; N],
    }
}
