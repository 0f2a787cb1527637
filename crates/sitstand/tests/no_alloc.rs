//! The library's hot loops allocate nothing: a counting global allocator sees no allocation while
//! a movement's frames go through the movement solver (every objective, either stopping rule,
//! solvable and unsolvable movements) and while the what-if evaluator computes, filters and
//! solves seat-off postures one at a time (the engine of `sitstand advise` and of fine grids).
//! Allocations are counted per thread, so other tests running in parallel do not interfere.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use sitstand::config::Scenario;
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::study::solve::{MovementSolver, ObjectiveSet, Stop};
use sitstand::study::PreparedStudy;
use sitstand::whatif::search::{Evaluator, Rejecting};

struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made on this thread by `f`.
fn allocations<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let before = ALLOCS.with(|n| n.get());
    let out = f();
    (ALLOCS.with(|n| n.get()) - before, out)
}

#[test]
fn the_counter_counts() {
    let (n, v) = allocations(|| vec![1u8; 10]);
    assert_eq!((n, v.len()), (1, 10));
}

#[test]
fn the_movement_solver_does_not_allocate() {
    let s = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let prepared = PreparedStudy::new(&s, &table);
    // The paper's constant moment arms, and the posture model's r(θ) of each frame.
    let posture = s
        .with_toml_value("muscles.moment_arms", "\"posture\"")
        .unwrap();
    let (mut feasible, mut infeasible) = (0, 0);
    for (params, k) in [&s, &posture].into_iter().flat_map(|sc| {
        let params = MuscleParameters::from_scenario(sc);
        (0..prepared.movements())
            .step_by(23)
            .map(move |k| (params.clone(), k))
    }) {
        for set in [
            ObjectiveSet::all(),
            ObjectiveSet::single(s.optimisation.objectives[1]),
        ] {
            for stop in [Stop::Never, Stop::AtFirstFailure] {
                let (n, _) = allocations(|| {
                    MovementSolver::new(&s.optimisation, set).solve_bounded(
                        prepared.frames(k),
                        &params,
                        stop,
                        1000.0,
                    )
                });
                assert_eq!(
                    n, 0,
                    "movement {k}, {set:?}, {stop:?}, bounded: {n} allocations"
                );
                let mut frames_seen = 0;
                let (n, out) = allocations(|| {
                    MovementSolver::new(&s.optimisation, set).solve_visiting(
                        prepared.frames(k),
                        &params,
                        stop,
                        |v| frames_seen += v.solved.len(),
                    )
                });
                assert_eq!(n, 0, "movement {k}, {set:?}, {stop:?}: {n} allocations");
                assert!(frames_seen > 0);
                if out.as_slice()[0].feasible {
                    feasible += 1;
                } else {
                    infeasible += 1;
                }
            }
        }
    }
    assert!(
        feasible > 0 && infeasible > 0,
        "both kinds of movement are covered"
    );
}

#[test]
fn the_what_if_evaluator_does_not_allocate() {
    let s = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let params = MuscleParameters::from_scenario(&s);
    let eval = Evaluator::new(&s, &table, s.optimisation.objectives[0]);
    let (mut solvable, mut unsolvable, mut rejected) = (0, 0, 0);
    // Off-grid postures across the whole range: rejected, adopted and solvable, adopted and not.
    for i in 0..40 {
        for j in 0..35 {
            let (x, t) = (0.37 + i as f64, 0.61 + 2.0 * j as f64);
            for rejecting in [Rejecting::Every, Rejecting::UntilFirst] {
                let (n, c) = allocations(|| eval.evaluate(x, t, &params, rejecting));
                assert_eq!(n, 0, "posture ({x}, {t}), {rejecting:?}: {n} allocations");
                // The branch-and-bound searches' solve, given up early or not, and the late
                // balance check.
                for bound_n in [500.0, f64::INFINITY] {
                    let (n, _) =
                        allocations(|| eval.evaluate_below(x, t, &params, rejecting, bound_n));
                    assert_eq!(
                        n, 0,
                        "posture ({x}, {t}) below {bound_n} N: {n} allocations"
                    );
                }
                let (n, _) = allocations(|| eval.complete(&c));
                assert_eq!(n, 0, "completing ({x}, {t}): {n} allocations");
                match c.outcome {
                    None => rejected += 1,
                    Some(o) if o.feasible => solvable += 1,
                    Some(_) => unsolvable += 1,
                }
            }
        }
    }
    assert!(solvable > 0 && unsolvable > 0 && rejected > 0);
}
