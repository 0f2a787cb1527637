//! The algorithm, one module per method, in the order of lib.rs's *Method*:
//!
//! | step | module |
//! |---|---|
//! | scaling `z = √w ∘ x`, unit rows of `Â` | `scaled` |
//! | 3×3 Cholesky, norms, tolerance tests | `linalg` |
//! | 1. semismooth Newton on the dual, exact line search | `newton` |
//! | 2. cold restart (here), primal correction | `primal_correction` |
//! | 3. least violation (Wolfe), face start of the relaxed problem | `least_violation` |
//! | 3. fallbacks: primal active set, then proximal point | `active_set`, `proximal` |
//! | multipliers and the certified status | `assemble` |
//!
//! [`solve`] and [`Solver`] are the entry points; `solve_impl` below runs the steps. Everything
//! lives on the stack; nothing allocates.

mod active_set;
mod assemble;
mod least_violation;
mod linalg;
mod newton;
mod primal_correction;
mod proximal;
mod scaled;

use crate::{Method, Problem, QpError, Settings, Solution};
use active_set::from_active_set;
use assemble::{finish, from_dual, multipliers, zero_multipliers};
use least_violation::{face_start, least_violation, CORRAL};
use newton::{newton, Exit};
use primal_correction::primal_polish;
use proximal::proximal;
use scaled::Scaled;

/// The relaxed problem of an infeasible frame is solved to this fraction of the tolerance, so
/// that the reported residual is the least one to well within tolerance.
const RELAXED_TOL: f64 = 1e-3;

/// Steps 1–3 of lib.rs's *Method* on a validated problem: warm Newton, cold Newton, primal
/// correction; else the least violation, then for a feasible target the active set and the
/// proximal point, for an infeasible one the relaxed problem from the face start (with the same
/// two fallbacks).
fn solve_impl<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    st: &Settings,
    warm: Option<&[f64; M]>,
) -> Solution<M, N> {
    const { assert!(M < CORRAL, "sitstand-qp supports at most 7 equality rows") };
    let sc = Scaled::new(p, st.eq_tol);
    let zero = [0.0; M];
    let mut iters = 0u32;
    let mut lam = [0.0; M];
    let mut method = Method::Newton;
    if let Some(w) = warm {
        for j in 0..M {
            lam[j] = if sc.active[j] {
                0.5 * w[j] * sc.rs[j]
            } else {
                0.0
            };
        }
        if lam.iter().all(|v| v.is_finite())
            && newton(
                &sc,
                &sc.b,
                &zero,
                &mut lam,
                &sc.tol,
                st.max_iter,
                &mut iters,
            ) == Exit::Converged
        {
            return from_dual(p, &sc, &lam, None, iters, method);
        }
        method = Method::NewtonColdRestart;
        lam = [0.0; M];
    }
    if newton(
        &sc,
        &sc.b,
        &zero,
        &mut lam,
        &sc.tol,
        st.max_iter,
        &mut iters,
    ) == Exit::Converged
    {
        return from_dual(p, &sc, &lam, None, iters, method);
    }
    if let Some(x) = primal_polish(p, &sc, &lam) {
        let mu = multipliers(p, &sc, &lam, &sc.at(&lam));
        return finish(p, &sc, x, mu, None, true, iters, method);
    }

    // Newton did not converge: certify feasibility or infeasibility.
    let lv = least_violation(p, &sc, st);
    if lv.feasible {
        // Feasible after all: the exact primal active-set method from the least-violation point,
        // then the proximal point.
        if let Some(sol) = from_active_set(p, &sc, &sc.b, &lv, &mut iters, Method::ActiveSet) {
            return sol;
        }
        if let Some(l) = proximal(&sc, &sc.b, st, &mut iters) {
            return from_dual(p, &sc, &l, Some(&lv), iters, Method::Proximal);
        }
        let x = lv.x;
        return finish(
            p,
            &sc,
            x,
            zero_multipliers(),
            Some(&lv),
            false,
            iters,
            Method::Proximal,
        );
    }
    // Infeasible: among least-violation points, the least-objective one solves the relaxed
    // problem A x = b − r*.
    let mut relaxed = sc.b;
    for j in 0..M {
        if sc.active[j] {
            relaxed[j] -= lv.r[j] / sc.rs[j];
        }
    }
    // Start on the optimal ray: far enough along r* that every variable of the exposed face
    // (c = Aᵀr* ≠ 0) is at its bound, so the gradient has no component along the flat ray.
    let mut l = face_start(p, &sc, &lv.r);
    let tight = sc.tol.map(|t| RELAXED_TOL * t);
    let exit = newton(
        &sc,
        &relaxed,
        &zero,
        &mut l,
        &tight,
        st.max_iter,
        &mut iters,
    );
    if exit == Exit::Converged || sc.meets(&relaxed, &l) {
        return from_dual(p, &sc, &l, Some(&lv), iters, Method::LeastViolation);
    }
    if let Some(sol) = from_active_set(p, &sc, &relaxed, &lv, &mut iters, Method::ActiveSet) {
        return sol;
    }
    if let Some(l) = proximal(&sc, &relaxed, st, &mut iters) {
        return from_dual(p, &sc, &l, Some(&lv), iters, Method::Proximal);
    }
    let x = lv.x;
    finish(
        p,
        &sc,
        x,
        zero_multipliers(),
        Some(&lv),
        false,
        iters,
        Method::Proximal,
    )
}

/// Solves one problem from zero multipliers (no warm start). Validates `settings` and `p`.
///
/// For many problems in sequence prefer a [`Solver`], which validates the settings once and
/// warm-starts from the previous solution.
pub fn solve<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    settings: &Settings,
) -> Result<Solution<M, N>, QpError> {
    settings.validate()?;
    p.validate()?;
    Ok(solve_impl(p, settings, None))
}

/// A reusable solver: validated settings plus the warm-start state (the equality multipliers
/// of the last optimal solve, in natural units). `Copy`, a few dozen bytes, no heap.
#[derive(Debug, Clone, Copy)]
pub struct Solver<const M: usize, const N: usize> {
    settings: Settings,
    warm: Option<[f64; M]>,
}

impl<const M: usize, const N: usize> Solver<M, N> {
    /// Validates the settings.
    pub fn new(settings: Settings) -> Result<Self, QpError> {
        settings.validate()?;
        Ok(Solver {
            settings,
            warm: None,
        })
    }

    /// The settings in force.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Forgets the warm start.
    pub fn reset(&mut self) {
        self.warm = None;
    }

    /// The multipliers the next solve will start from (if warm starts are on).
    pub fn warm_start(&self) -> Option<[f64; M]> {
        self.warm
    }

    /// Sets the equality multipliers (natural units, as in
    /// [`Multipliers::equality`](crate::Multipliers::equality)) the next solve starts from.
    pub fn set_warm_start(&mut self, equality: [f64; M]) {
        self.warm = Some(equality);
    }

    /// Solves `p`. Validates `p` (no allocation, formatting or locking on any path that returns
    /// `Ok`). After an optimal solve its multipliers become the next warm start; after an
    /// infeasible one the warm start is kept as it was.
    pub fn solve(&mut self, p: &Problem<M, N>) -> Result<Solution<M, N>, QpError> {
        p.validate()?;
        let warm = if self.settings.warm_start {
            self.warm.as_ref()
        } else {
            None
        };
        let sol = solve_impl(p, &self.settings, warm);
        if sol.is_optimal() {
            self.warm = Some(sol.multipliers.equality);
        }
        Ok(sol)
    }
}
