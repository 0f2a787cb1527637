//! Exact, allocation-free solver for the tiny QPs of static optimisation.
//!
//! # The problem
//!
//! One per time frame of a static-optimisation run (millions in a Monte-Carlo study):
//!
//! ```text
//! minimise    f(x) = Σ_i w_i x_i²              (w_i > 0)
//! subject to  A x = b                          (A: M×N, e.g. M = 3 joint moments)
//!             lo ≤ x ≤ hi                      (muscles 0 ≤ F ≤ F_max, reserves −R ≤ τ ≤ R)
//! ```
//!
//! `M` and `N` are const generics ([`Problem<3, 8>`] for the eight muscles of Inai et al. 2018,
//! [`Problem<3, 11>`] with three reserve actuators). Degenerate data are allowed: fixed variables
//! (`lo_i = hi_i`, e.g. `F_max = 0`), zero columns, zero rows (then feasibility needs `b_j = 0`),
//! rank-deficient `A`.
//!
//! # Scaling
//!
//! Internally `z = √w ∘ x` (for `w = 1/F_max²` this is the activation `F/F_max`; for
//! `w = 1/PCSA²` the stress), fixed variables move to the right-hand side, and each row of
//! `Â = R⁻¹ A W^{-1/2}` is normalised to unit Euclidean norm. The problem becomes the projection
//! `min ½‖z‖²`, `Â z = b̂`, `l ≤ z ≤ h`; `Â Âᵀ` has a unit diagonal whatever the units of `A`.
//!
//! # The dual
//!
//! Dualising only the equalities, with `L(x, λ) = f(x) − λᵀ(A x − b)`:
//!
//! ```text
//! g(λ) = λᵀb + Σ_i min_{lo_i ≤ x_i ≤ hi_i} (w_i x_i² − (Aᵀλ)_i x_i),
//! x_i(λ) = clip((Aᵀλ)_i / (2 w_i), lo_i, hi_i),
//! ∇g(λ)  = b − A x(λ).
//! ```
//!
//! `g` is concave, continuously differentiable and piecewise quadratic. Since all constraints
//! are linear, a feasible problem has `max g = f*`, attained, and `x(λ*)` is the unique
//! minimiser. The generalised Hessian is `−A D(λ) Aᵀ` with `D_ii = 1/(2 w_i)` when `x_i(λ)` is
//! free (a variable exactly at a kink counts as free) and `0` when clipped.
//!
//! # KKT conditions
//!
//! With bound multipliers `μ_lo, μ_hi ≥ 0` (see [`Multipliers`]):
//!
//! ```text
//! stationarity     2 w_i x_i − (Aᵀλ)_i − μ_lo,i + μ_hi,i = 0
//! primal           A x = b,  lo ≤ x ≤ hi
//! complementarity  μ_lo,i (x_i − lo_i) = 0,  μ_hi,i (hi_i − x_i) = 0
//! ```
//!
//! Every returned `x = x(λ)` satisfies the bounds, stationarity and complementarity *exactly*
//! (up to rounding) by construction; the solver iterates until `A x = b` holds to
//! [`Settings::eq_tol`].
//!
//! # Infeasibility certificate
//!
//! Let `Z = {A x : lo ≤ x ≤ hi}` (a zonotope) and `σ(c) = Σ_i max(lo_i c_i, hi_i c_i)` the
//! support function of the box. For every `y ≠ 0`, by weak duality,
//!
//! ```text
//! min_{lo ≤ x ≤ hi} ‖A x − b‖₂  ≥  (yᵀb − σ(Aᵀy)) / ‖y‖₂ ,
//! ```
//!
//! with equality at `y = r* = b − Π_Z(b)`, the least-violation residual. A positive right-hand
//! side is a Farkas certificate that `A x = b` has no box-feasible solution; along it the dual
//! grows without bound, `g(λ + t y) ≈ t (yᵀb − σ(Aᵀy))`. A problem is reported
//! [`Status::Infeasible`] only when the least-violation residual (computed, and certified minimal
//! by this bound, see [`Problem::violation_lower_bound`]) misses the tolerance; the reported
//! `residual = b − A x̂` tells the caller e.g. "the hip moment cannot be met by 12.3 N·m".
//!
//! # Method
//!
//! One module per method under `src/solver/` (named in brackets below); `solver/mod.rs` runs
//! the steps in this order, `solver/scaled.rs` holds the scaled problem of *Scaling*,
//! `solver/linalg.rs` the small dense linear algebra (3×3 Cholesky, norms, tolerance tests) and
//! `solver/assemble.rs` turns an iterate into a [`Solution`] with its multipliers and status.
//!
//! 1. **Semismooth Newton** (`solver/newton.rs`) on the scaled dual, from the warm start if
//!    any: solve `(Â_F Â_Fᵀ) d = ∇g` (3×3 Cholesky; a tiny Levenberg–Marquardt shift if
//!    singular, e.g. dependent rows), then a **damped exact line search**: `t ↦ g(λ + t d)` is
//!    concave piecewise quadratic with a piecewise-linear derivative, whose breakpoints are
//!    walked in order to its root, capped at the Newton point `t = 1`. With the right active
//!    set the step lands exactly on the solution: realistic frames converge in 2–5 iterations
//!    to rounding level. If the derivative stays positive past the last breakpoint, the dual is
//!    unbounded along `d` — a Farkas ray, so the problem is probably infeasible: go to 3.
//! 2. If a warm-started run fails, **restart from λ = 0** (`solver/mod.rs`): a warm start never
//!    changes the answer, only the iteration count. If the cold run stalls just short of the
//!    tolerance (huge multipliers lose digits in `Aᵀλ`), a **primal correction**
//!    (`solver/primal_correction.rs`) of the free variables (least-norm `δ` with
//!    `A_F δ = b − A x`) finishes it.
//! 3. **Least violation, certified** (`solver/least_violation.rs`): Wolfe's minimum-norm-point
//!    algorithm (Wolfe 1976) on the polytope `b − Z`, whose linear-minimisation oracle is the
//!    box vertex `x_i = hi_i if (Aᵀy)_i > 0 else lo_i`. Its stopping test `‖y‖² − yᵀv` *is* the
//!    gap of the certificate above, and on the right face the affine step lands exactly, so it
//!    stops finitely with `‖r‖ − lower_bound ≤` [`Settings::residual_gap`]`·‖r‖`. Then:
//!    - the residual meets the tolerance: the problem is feasible after all (Newton failed on it,
//!      typically because `b` sits on the boundary of `Z`): a **primal active-set method**
//!      (`solver/active_set.rs`; exact, finite, working in `x` so huge multipliers cost no
//!      digits) from the least-violation point; failing that, the **proximal point**
//!      (`solver/proximal.rs`) on the dual (the augmented-Lagrangian method:
//!      `λ_{k+1} = argmax g(λ) − ½‖λ − λ_k‖²_K`, strongly concave subproblems, same Newton),
//!      then a Newton polish;
//!    - otherwise infeasible: Newton on the **relaxed problem** `A x = b − r*`, started on the
//!      optimal ray (`face_start` in `solver/least_violation.rs`: far enough along `r*` that
//!      every variable of the exposed face `(Aᵀr*)_i ≠ 0` is at its bound), gives the
//!      least-objective point among the least-violation ones and multipliers that certify it
//!      (with the same active-set and proximal fallbacks).
//!
//! Nothing allocates, formats or locks (a test counts allocations); `Problem`, `Solution` and
//! [`Solver`] are `Copy` stack values.
//!
//! # Example: one frame of the sit-to-stand study
//!
//! ```
//! use sitstand_qp::{Problem, Settings, Solver, Status};
//!
//! // Moment arms (m); rows hip, knee, ankle; columns IL, GMAX, VAS, RF, HAM, TA, SOL, GAS.
//! let a = [
//!     [-0.022, 0.027, 0.0, -0.014, 0.011, 0.0, 0.0, 0.0],
//!     [0.0, 0.0, 0.044, 0.044, -0.028, 0.0, 0.0, -0.022],
//!     [0.0, 0.0, 0.0, 0.0, 0.0, -0.043, 0.026, 0.031],
//! ];
//! let pcsa = [28.9, 46.8, 157.4, 34.8, 73.0, 15.8, 124.1, 73.1]; // cm²
//! let f_max = pcsa.map(|p| p * 60.0); // N
//! let problem = Problem {
//!     a,
//!     b: [40.0, 60.0, 10.0],                      // N·m
//!     weights: f_max.map(|f| 1.0 / (f * f)),      // J1: Σ (F / F_max)²
//!     lower: [0.0; 8],
//!     upper: f_max,
//! };
//! let mut solver = Solver::new(Settings::default())?;
//! let sol = solver.solve(&problem)?;
//! assert_eq!(sol.status, Status::Optimal);
//! let r = problem.residual(&sol.x);
//! assert!(r.iter().all(|v| v.abs() < 1e-6));
//!
//! // A hip moment beyond capacity: reported, with the shortfall, not an error.
//! let too_much = Problem { b: [150.0, 60.0, 10.0], ..problem };
//! let sol = solver.solve(&too_much)?;
//! match sol.status {
//!     Status::Infeasible { residual, lower_bound } => {
//!         assert!(residual[0] > 10.0); // N·m of hip moment that cannot be produced
//!         assert!(lower_bound > 0.0);  // certified: no admissible forces do better
//!     }
//!     other => panic!("{other:?}"),
//! }
//! # Ok::<(), sitstand_qp::QpError>(())
//! ```
//!
//! # README
//!
//! **What you get.** For every well-formed problem, [`Solver::solve`] returns a box-feasible `x`
//! (bounds hold exactly, fixed variables are exactly at their value) and one of:
//!
//! | status | guarantee |
//! |---|---|
//! | [`Status::Optimal`] | `|b_j − (Ax)_j| ≤ eq_tol·max(|b_j|, Σ_i |A_ji| max(|lo_i|,|hi_i|))` per row; KKT with the returned multipliers (stationarity to rounding, exact complementarity) |
//! | [`Status::Infeasible`] | `residual = b − A x` is the least violation `‖b − A x‖₂` over the box up to [`Settings::residual_gap`] (certified by `lower_bound`, a Farkas bound); among those points `x` has the least objective |
//! | [`Status::NotConverged`] | neither could be certified within the iteration limits (see below) |
//!
//! Malformed input (NaN or infinite data, `lo > hi`, `w ≤ 0`) is a [`QpError`], never a panic.
//! Infinite bounds are rejected: use a large finite bound for an effectively free actuator.
//! `M ≤ 7` (checked at compile time); `N` is unrestricted.
//!
//! **Sizes and units.** Const generics: `Problem<3, 8>` (muscles), `Problem<3, 11>` (with
//! reserve torques). Any consistent units; the residual and its tolerance are in the units of
//! `b`. Scaling the weights by a constant changes the multipliers, not `x`.
//!
//! **Measured** (release build on a shared, loaded 2-core machine; realistic frames as in the
//! example above, f ∈ [0.2, 1.2], J1 and J2, 1000 frames per set; `examples/compare_clarabel.rs`):
//!
//! | median per frame | 3×8 (muscles; ~12 % infeasible) | 3×11 (+ reserves ±5–50 N·m) |
//! |---|---|---|
//! | sitstand-qp | ≈ 0.43 µs (optimal 0.43, infeasible 1.7) | ≈ 0.55 µs (optimal 0.54, infeasible 2.0) |
//! | clarabel 0.11, build + solve, default settings | ≈ 43 µs (≈ 100×) | ≈ 57 µs (≈ 100×) |
//!
//! Objectives agree with a tight-tolerance clarabel solve to ≤ 4·10⁻¹⁰ relative on these frames
//! (on random and degenerate problems ours is never higher by more than 10⁻⁹, and is lower
//! where clarabel's solution is less accurate); infeasibility verdicts agree wherever clarabel
//! is conclusive, and our residual equals clarabel's least violation.
//!
//! `cargo run --release -p sitstand-qp --example compare_clarabel` prints these figures;
//! `cargo bench -p sitstand-qp --bench frame_qp` is the criterion version;
//! `cargo run --release -p sitstand-qp --example best_of` the best-of-N timing of the same set
//! (for comparisons on a loaded machine);
//! `cargo run --release -p sitstand-qp --example stress -- 20000` runs the random comparison at
//! scale; `cargo test -p sitstand-qp --release` runs the property tests (fixed seeds).
//!
//! **Known limitation.** `NotConverged` occurs on contrived degenerate data: `b` exactly on a
//! weakly exposed face of `A·box`, where the optimal multipliers are ~10⁷ times their usual size
//! and the dual iteration loses digits (about 1 in 4000 random problems built with half their
//! variables at a bound, 1 in 7000 random degenerate ones; none in 80 000 random sit-to-stand
//! frames). The reported `x` is then
//! box-feasible and meets the equalities, but is not certified optimal. On the same kind of data
//! an `Optimal` answer may be optimal only to ~10⁻⁸ relative in the objective.
//!
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops over the fixed-size rows and columns read like the formulas they implement.
#![allow(clippy::needless_range_loop)]
// `!(a <= b)` is deliberate throughout: unlike `a > b` it is also true when a value is NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod error;
mod problem;
mod settings;
mod solution;
mod solver;

pub use error::{Field, QpError};
pub use problem::Problem;
pub use settings::Settings;
pub use solution::{Method, Multipliers, Solution, Status};
pub use solver::{solve, Solver};
