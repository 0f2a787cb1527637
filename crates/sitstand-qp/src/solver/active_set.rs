//! The exact primal active-set method (lib.rs, *Method*, step 3: the first fallback for a
//! problem Newton could not finish), from the least-violation point, and the ratio test it
//! shares with the primal correction.

use super::assemble::{finish, multipliers};
use super::least_violation::LeastViolation;
use super::linalg::psd_solve;
use super::scaled::Scaled;
use crate::{Method, Problem, Solution, Status};

/// Primal active-set method (Nocedal & Wright §16.5) on the scaled problem
/// `min ½‖z‖², Â z = target, lo ≤ z ≤ hi`, from a box-feasible `x0` that meets the equalities
/// (to tolerance). Exact and finite; works in the primal, so huge multipliers cost no digits of
/// `x`. Returns the natural `x` and the scaled multipliers `λ̂`.
fn active_set<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    target: &[f64; M],
    x0: &[f64; N],
    iters: &mut u32,
) -> Option<([f64; N], [f64; M])> {
    let mut z = [0.0; N];
    let mut free = [false; N];
    let mut zmax = 1.0f64;
    for i in 0..N {
        z[i] = (x0[i] * sc.sw[i]).max(sc.lo[i]).min(sc.hi[i]);
        if sc.movable[i] {
            if x0[i] <= p.lower[i] {
                z[i] = sc.lo[i];
            } else if x0[i] >= p.upper[i] {
                z[i] = sc.hi[i];
            }
            free[i] = z[i] > sc.lo[i] && z[i] < sc.hi[i];
            zmax = zmax.max(sc.lo[i].abs()).max(sc.hi[i].abs());
        }
    }
    let mult_tol = 1e-11 * zmax;
    for _ in 0..(4 * N + 16) {
        *iters += 1;
        // EQP on the free set: z_F = Â_Fᵀ ν with (Â_F Â_Fᵀ) ν = target − Â_W z_W.
        let mut g = [[0.0; M]; M];
        let mut c = [0.0; M];
        for j in 0..M {
            if !sc.active[j] {
                g[j][j] = 1.0;
                continue;
            }
            c[j] = target[j];
            for i in 0..N {
                if free[i] {
                    for l in 0..=j {
                        g[j][l] += sc.a[j][i] * sc.a[l][i];
                    }
                } else {
                    c[j] -= sc.a[j][i] * z[i];
                }
            }
        }
        for j in 0..M {
            for l in 0..j {
                g[l][j] = g[j][l];
            }
        }
        let nu = psd_solve(&g, &c);
        let u = sc.at(&nu);
        let mut step = [0.0; N];
        let mut big = 0.0f64;
        for i in 0..N {
            if free[i] {
                step[i] = u[i] - z[i];
                big = big.max(step[i].abs());
            }
        }
        if big <= 1e-9 * zmax {
            // Stationary up to rounding (an ill-conditioned free set on the boundary of the
            // achievable set gives steps of pure noise): apply the tiny step, clamped, and test
            // the multipliers.
            for i in 0..N {
                if free[i] {
                    z[i] = (z[i] + step[i]).max(sc.lo[i]).min(sc.hi[i]);
                }
            }
            // Stationary on this working set: check the bound multipliers' signs.
            let mut worst = mult_tol;
            let mut drop = usize::MAX;
            for i in 0..N {
                if sc.movable[i] && !free[i] {
                    let viol = if z[i] <= sc.lo[i] {
                        u[i] - sc.lo[i]
                    } else {
                        sc.hi[i] - u[i]
                    };
                    if viol > worst {
                        worst = viol;
                        drop = i;
                    }
                }
            }
            if drop == usize::MAX {
                let mut x = [0.0; N];
                for i in 0..N {
                    x[i] = if !sc.movable[i] || z[i] <= sc.lo[i] {
                        p.lower[i]
                    } else if z[i] >= sc.hi[i] {
                        p.upper[i]
                    } else {
                        (z[i] / sc.sw[i]).max(p.lower[i]).min(p.upper[i])
                    };
                }
                return Some((x, nu));
            }
            free[drop] = true;
            continue;
        }
        // Step towards the EQP solution, stopping at the first bound.
        let block = step_to_first_bound(sc, &free, &mut z, &step);
        if block != usize::MAX {
            free[block] = false;
            z[block] = if step[block] > 0.0 {
                sc.hi[block]
            } else {
                sc.lo[block]
            };
        }
    }
    None
}

/// Runs the active-set fallback and assembles the solution if it certifies optimality.
pub(super) fn from_active_set<const M: usize, const N: usize>(
    p: &Problem<M, N>,
    sc: &Scaled<M, N>,
    target: &[f64; M],
    lv: &LeastViolation<M, N>,
    iters: &mut u32,
    method: Method,
) -> Option<Solution<M, N>> {
    let (x, nu) = active_set(p, sc, target, &lv.x, iters)?;
    let u = sc.at(&nu);
    // Bound multipliers from the working set: z at a bound takes the multiplier of that bound.
    let mut mu = multipliers(p, sc, &nu, &u);
    for i in 0..N {
        if sc.movable[i] {
            if x[i] == p.lower[i] {
                mu.upper[i] = 0.0;
                mu.lower[i] = (2.0 * (sc.lo[i] - u[i]) * sc.sw[i]).max(0.0);
            } else if x[i] == p.upper[i] {
                mu.lower[i] = 0.0;
                mu.upper[i] = (2.0 * (u[i] - sc.hi[i]) * sc.sw[i]).max(0.0);
            } else {
                mu.lower[i] = 0.0;
                mu.upper[i] = 0.0;
            }
        }
    }
    let sol = finish(p, sc, x, mu, Some(lv), true, *iters, method);
    match sol.status {
        Status::NotConverged { .. } => None,
        _ => Some(sol),
    }
}

/// Moves the free variables of `z` along `dz` by the largest step α ≤ 1 that keeps them within
/// their bounds (the ratio test of an active-set step), clamping for rounding. Returns the index
/// of the variable that blocked the step, or `usize::MAX` when the full step was taken.
#[inline]
pub(super) fn step_to_first_bound<const M: usize, const N: usize>(
    sc: &Scaled<M, N>,
    free: &[bool; N],
    z: &mut [f64; N],
    dz: &[f64; N],
) -> usize {
    let mut alpha = 1.0f64;
    let mut block = usize::MAX;
    for i in 0..N {
        if free[i] && dz[i] != 0.0 {
            let room = if dz[i] > 0.0 {
                sc.hi[i] - z[i]
            } else {
                sc.lo[i] - z[i]
            };
            let a = room / dz[i];
            if a < alpha {
                alpha = a.max(0.0);
                block = i;
            }
        }
    }
    for i in 0..N {
        if free[i] {
            z[i] = (z[i] + alpha * dz[i]).max(sc.lo[i]).min(sc.hi[i]);
        }
    }
    block
}
