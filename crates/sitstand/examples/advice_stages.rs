//! Where one advice's time goes: the stages of `api::advise` timed one by one (least of RUNS runs,
//! each with a different mass so nothing is shared between runs), then the whole call as the
//! server makes it (`POST /api/advice` asks for a 10-trial interval): least and median wall time,
//! and the processor time it takes (all threads, from `getrusage`), which is what bounds how many
//! advices two cores answer per second.
//!
//!     cargo run --release -p sitstand --example advice_stages -- [RUNS] [TRIALS]

use std::time::Instant;

use sitstand::api::{self, AdviceRequest, Control, Scenario};
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::study::detail::movement_detail;
use sitstand::whatif::interval::{movement_interval, trial_parameters};
use sitstand::whatif::limits::advice_limits;
use sitstand::whatif::refine::refine;
use sitstand::whatif::search::{best, Evaluator, Lattice, Rejecting};

fn ms<T>(f: impl FnOnce() -> T) -> (f64, T) {
    let t = Instant::now();
    let v = f();
    (t.elapsed().as_secs_f64() * 1e3, v)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(10);
    let trials: u32 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(10);
    let base = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let names = [
        "coarse grid, every filter",
        "coarse grid, until first",
        "refinement",
        "interval trials",
        "limits",
        "details (2 movements)",
        "api::advise (whole)",
    ];
    let mut best_ms = [f64::INFINITY; 7];
    for r in 0..runs {
        let request = AdviceRequest {
            mass_kg: Some(50.0 + 0.001 * r as f64),
            trials: Some(trials),
            ..AdviceRequest::default()
        };
        let s = request.scenario(&base).unwrap();
        let ev = Evaluator::new(&s, &table, request.objective);
        let params = MuscleParameters::from_scenario(&s);
        let lattice = Lattice::of(&s.postures);
        let fine = Lattice::spanning(&s.postures, 0.25, 0.25, usize::MAX).unwrap();
        let (t0, coarse) = ms(|| ev.evaluate_lattice(&lattice, &params, Rejecting::Every));
        let (t1, _) = ms(|| ev.evaluate_lattice(&lattice, &params, Rejecting::UntilFirst));
        let (t2, refined) = ms(|| refine(&ev, &params, &coarse, &lattice, &fine));
        let found = refined.best.or(best(&coarse).copied()).unwrap();
        let q = found.angles.unwrap();
        let (t3, _) = ms(|| {
            let sets = trial_parameters(&ev, &params, trials);
            movement_interval(&ev, &q, &sets)
        });
        let (t4, _) = ms(|| advice_limits(&ev, &params, &coarse, &fine, &found));
        let (t5, _) = ms(|| {
            (
                movement_detail(
                    &s,
                    &table,
                    found.hip_x_cm,
                    found.trunk_deg,
                    request.objective,
                ),
                movement_detail(&s, &table, 14.0, 30.0, request.objective),
            )
        });
        let (t6, _) = ms(|| api::advise(&base, &request, &Control::default()).unwrap());
        for (b, t) in best_ms.iter_mut().zip([t0, t1, t2, t3, t4, t5, t6]) {
            *b = b.min(t);
        }
    }
    println!(
        "least of {runs} runs, {trials} trials, {} threads:",
        rayon::current_num_threads()
    );
    for (n, t) in names.iter().zip(best_ms) {
        println!("  {n:<28} {t:8.1} ms");
    }
    let mut wall = Vec::new();
    let cpu_before = cpu_s();
    for r in 0..runs {
        let request = AdviceRequest {
            mass_kg: Some(60.0 + 0.001 * r as f64),
            trials: Some(trials),
            ..AdviceRequest::default()
        };
        wall.push(ms(|| api::advise(&base, &request, &Control::default()).unwrap()).0);
    }
    let cpu_ms = 1e3 * (cpu_s() - cpu_before) / runs as f64;
    wall.sort_by(f64::total_cmp);
    println!(
        "api::advise alone, {runs} calls: wall least {:.1} ms, median {:.1} ms; processor time {cpu_ms:.1} ms per advice",
        wall[0],
        wall[wall.len() / 2]
    );
}

/// Processor time of the process so far (user + system, every thread), s.
fn cpu_s() -> f64 {
    // SAFETY: getrusage only fills the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + 1e-6 * v.tv_usec as f64;
    t(u.ru_utime) + t(u.ru_stime)
}
