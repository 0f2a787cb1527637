//! The proximal point on the dual, i.e. the augmented-Lagrangian method (lib.rs, *Method*, step
//! 3: the last fallback, after the active-set method), polished by a plain Newton run.

use super::newton::{newton, Exit};
use super::scaled::Scaled;
use crate::Settings;

/// Proximal weight of the fallback, relative to the unit-diagonal scaled dual Hessian.
const KAPPA0: f64 = 1e-4;
/// Newton iterations allowed to polish a proximal solution with the unregularised dual.
const POLISH_ITERS: u32 = 8;
/// Inner (proximal subproblem) tolerance as a fraction of the equality tolerance.
const INNER_TOL: f64 = 0.1;

/// Proximal point on the dual (= augmented Lagrangian on the primal) for a *feasible* target
/// `Â z = lin0`: `λ_{k+1} = argmax G(λ) − ½‖λ − λ_k‖²_K`, each subproblem strongly concave.
/// Returns the multipliers once the equalities hold to tolerance (after a Newton polish).
pub(super) fn proximal<const M: usize, const N: usize>(
    sc: &Scaled<M, N>,
    lin0: &[f64; M],
    st: &Settings,
    iters: &mut u32,
) -> Option<[f64; M]> {
    let mut rmin = f64::INFINITY;
    for j in 0..M {
        if sc.active[j] {
            rmin = rmin.min(sc.rs[j]);
        }
    }
    let mut kappa = [0.0; M];
    let mut inner_tol = [0.0; M];
    for j in 0..M {
        if sc.active[j] {
            let q = rmin / sc.rs[j];
            kappa[j] = KAPPA0 * q * q;
            inner_tol[j] = INNER_TOL * sc.tol[j];
        }
    }
    let zero = [0.0; M];
    let mut lam = [0.0; M];
    for _ in 0..st.max_outer {
        let mut lin = *lin0;
        for j in 0..M {
            lin[j] += kappa[j] * lam[j];
        }
        newton(sc, &lin, &kappa, &mut lam, &inner_tol, st.max_iter, iters);
        if sc.meets(lin0, &lam) {
            // Polish with the unregularised dual (usually one exact Newton step).
            let mut l2 = lam;
            if newton(sc, lin0, &zero, &mut l2, &sc.tol, POLISH_ITERS, iters) == Exit::Converged {
                return Some(l2);
            }
            return Some(lam);
        }
    }
    None
}
