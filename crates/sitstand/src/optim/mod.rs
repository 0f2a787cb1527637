//! Static optimisation of one frame \[P Eqs 1–6\]: the muscle forces F (per leg) that minimise
//!
//! J1 = Σ_m (F_m / F_MAX,m)²  (activations squared)  or  J2 = Σ_m (F_m / PCSA_m)²  (stresses squared)
//!
//! subject to the joint moments M_j = Σ_m r_{j,m} F_m (hip, knee, ankle) and 0 ≤ F_m ≤ F_MAX,m.
//! Solved exactly by [`sitstand_qp`]; a frame whose moments the muscles cannot produce is reported
//! infeasible with the joint that falls short and by how much (the residual of the closest
//! achievable moments), never silently clipped. Optional reserve torques (one per joint, bounded,
//! cost (τ/τ_opt)² in J1, (σ τ/τ_opt)² in J2) make such frames solvable; they are off by default,
//! as in the paper.

use sitstand_qp::{Problem, QpError, Settings, Solution, Solver, Status};

use crate::config::{Objective, OptimisationConfig};
use crate::joint::Joint;
use crate::muscle::{MuscleParameters, MUSCLE_COUNT};

/// Outcome of one frame.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum FrameStatus {
    /// Optimal forces meeting all three moments.
    Optimal,
    /// No forces within 0 ≤ F ≤ F_MAX meet the moments; `joint` is the joint with the largest
    /// unmet moment and `shortfall_nm` that moment (required − achievable, signed, N·m).
    Infeasible { joint: Joint, shortfall_nm: f64 },
    /// The solver hit its iteration limits (not observed in tests); counted as not solved.
    NotConverged { joint: Joint, shortfall_nm: f64 },
}

impl FrameStatus {
    pub fn is_optimal(&self) -> bool {
        matches!(self, FrameStatus::Optimal)
    }
}

/// Solution of one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameSolution {
    /// Contractile-element force per muscle (N); for an infeasible frame, the forces that come
    /// closest to the required moments.
    pub forces_n: [f64; MUSCLE_COUNT],
    /// Reserve torque per joint (N·m; zero when reserves are off).
    pub reserves_nm: [f64; 3],
    pub status: FrameStatus,
    /// The objective's value at `forces_n` (J1 dimensionless; J2 in (N/cm²)²), reserves included.
    pub objective: f64,
}

/// A static optimiser for one objective, keeping solver state (warm starts) between frames.
/// Not shared between threads: make one per worker.
#[derive(Debug, Clone)]
pub struct StaticOptimiser {
    pub objective: Objective,
    reserves: Option<(f64, f64)>,
    muscles: Solver<3, MUSCLE_COUNT>,
    with_reserves: Solver<3, { MUSCLE_COUNT + 3 }>,
}

impl StaticOptimiser {
    pub fn new(config: &OptimisationConfig, objective: Objective) -> StaticOptimiser {
        let settings = Settings {
            eq_tol: config.equality_tolerance,
            max_iter: config.max_newton_iterations,
            ..Settings::default()
        };
        StaticOptimiser {
            objective,
            reserves: config.reserves_enabled.then_some((
                config.reserve_max_torque_nm,
                config.reserve_optimal_torque_nm,
            )),
            muscles: Solver::new(settings).expect("settings validated with the scenario"),
            with_reserves: Solver::new(settings).expect("settings validated with the scenario"),
        }
    }

    /// Solves one frame: `moment_arms_m` the frame's moment-arm matrix r_{j,m} (rows hip / knee /
    /// ankle; `MuscleParameters::frame_moment_arms`), `f_max_n` the muscles' force limits,
    /// `moments_nm` the required moments.
    #[inline]
    pub fn solve(
        &mut self,
        params: &MuscleParameters,
        moment_arms_m: &[[f64; MUSCLE_COUNT]; 3],
        f_max_n: &[f64; MUSCLE_COUNT],
        moments_nm: &[f64; 3],
    ) -> FrameSolution {
        let mut weights = [0.0; MUSCLE_COUNT];
        let mut upper = [0.0; MUSCLE_COUNT];
        for i in 0..MUSCLE_COUNT {
            // A capacity below a nanonewton (e.g. a force–length factor underflowing at an extreme
            // fibre length) is none: the muscle is fixed at zero and 1/F_MAX² cannot overflow.
            upper[i] = if f_max_n[i] >= NEGLIGIBLE_FORCE_N {
                f_max_n[i]
            } else {
                0.0
            };
            weights[i] = match self.objective {
                Objective::ActivationSquared if upper[i] > 0.0 => 1.0 / (upper[i] * upper[i]),
                // A muscle with no capacity is fixed at zero by its bounds; any weight will do.
                Objective::ActivationSquared => 1.0,
                Objective::StressSquared => 1.0 / (params.pcsa_cm2[i] * params.pcsa_cm2[i]),
            };
        }
        match self.reserves {
            None => {
                let problem = Problem {
                    a: *moment_arms_m,
                    b: *moments_nm,
                    weights,
                    lower: [0.0; MUSCLE_COUNT],
                    upper,
                };
                let (x, status, objective) = outcome(self.muscles.solve(&problem), moments_nm);
                FrameSolution {
                    forces_n: x,
                    reserves_nm: [0.0; 3],
                    status,
                    objective,
                }
            }
            Some((max_torque, optimal_torque)) => {
                let mut a = [[0.0; MUSCLE_COUNT + 3]; 3];
                // Reserve cost (τ/τ_opt)² in J1; in J2, whose muscle terms are ≈ σ² times J1's
                // (F/PCSA = σ F/F_MAX at full capacity), (σ τ/τ_opt)², so that a reserve costs the
                // same relative to the muscles under either objective.
                let scale = match self.objective {
                    Objective::ActivationSquared => 1.0,
                    Objective::StressSquared => params.specific_tension_n_per_cm2,
                };
                let mut w = [(scale / optimal_torque).powi(2); MUSCLE_COUNT + 3];
                let mut lo = [-max_torque; MUSCLE_COUNT + 3];
                let mut hi = [max_torque; MUSCLE_COUNT + 3];
                for j in 0..3 {
                    a[j][..MUSCLE_COUNT].copy_from_slice(&moment_arms_m[j]);
                    a[j][MUSCLE_COUNT + j] = 1.0;
                }
                w[..MUSCLE_COUNT].copy_from_slice(&weights);
                lo[..MUSCLE_COUNT].fill(0.0);
                hi[..MUSCLE_COUNT].copy_from_slice(&upper);
                let problem = Problem {
                    a,
                    b: *moments_nm,
                    weights: w,
                    lower: lo,
                    upper: hi,
                };
                let (x, status, objective) =
                    outcome(self.with_reserves.solve(&problem), moments_nm);
                let mut forces_n = [0.0; MUSCLE_COUNT];
                forces_n.copy_from_slice(&x[..MUSCLE_COUNT]);
                FrameSolution {
                    forces_n,
                    reserves_nm: [x[MUSCLE_COUNT], x[MUSCLE_COUNT + 1], x[MUSCLE_COUNT + 2]],
                    status,
                    objective,
                }
            }
        }
    }
}

/// Muscle capacities below this (N) count as none.
pub const NEGLIGIBLE_FORCE_N: f64 = 1e-9;

/// A solve's forces, status and objective. Data the solver refuses (non-finite moments, which
/// validated inputs never produce) is reported as a frame not solved, with nothing achieved,
/// rather than a panic.
fn outcome<const N: usize>(
    result: Result<Solution<3, N>, QpError>,
    moments_nm: &[f64; 3],
) -> ([f64; N], FrameStatus, f64) {
    match result {
        Ok(s) => (s.x, status_of(&s.status), s.objective),
        Err(_) => {
            let (joint, shortfall_nm) = worst_joint(moments_nm);
            (
                [0.0; N],
                FrameStatus::NotConverged {
                    joint,
                    shortfall_nm,
                },
                0.0,
            )
        }
    }
}

fn worst_joint(residual: &[f64; 3]) -> (Joint, f64) {
    let mut best = (Joint::Hip, residual[0]);
    for j in [Joint::Knee, Joint::Ankle] {
        if residual[j.index()].abs() > best.1.abs() {
            best = (j, residual[j.index()]);
        }
    }
    best
}

fn status_of(s: &Status<3>) -> FrameStatus {
    match s {
        Status::Optimal => FrameStatus::Optimal,
        Status::Infeasible { residual, .. } => {
            let (joint, shortfall_nm) = worst_joint(residual);
            FrameStatus::Infeasible {
                joint,
                shortfall_nm,
            }
        }
        Status::NotConverged { residual } => {
            let (joint, shortfall_nm) = worst_joint(residual);
            FrameStatus::NotConverged {
                joint,
                shortfall_nm,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Scenario;

    #[test]
    fn vanishing_capacities_and_bad_moments_never_panic() {
        let s = Scenario::paper_default();
        let params = MuscleParameters::from_scenario(&s);
        for objective in Objective::ALL {
            let mut opt = StaticOptimiser::new(&s.optimisation, objective);
            // F_MAX so small that 1/F_MAX² overflows: the muscle counts as having no capacity.
            let mut f_max = [2000.0; MUSCLE_COUNT];
            f_max[5] = 1e-200;
            let arms = params.moment_arms_m;
            let sol = opt.solve(&params, &arms, &f_max, &[40.0, 60.0, 10.0]);
            assert!(sol.status.is_optimal(), "{:?}", sol.status);
            assert_eq!(sol.forces_n[5], 0.0);
            // Non-finite demands are a frame not solved, not a panic.
            let sol = opt.solve(&params, &arms, &f_max, &[f64::NAN, 0.0, 0.0]);
            assert!(matches!(sol.status, FrameStatus::NotConverged { .. }));
        }
    }
}
