//! The nominal study's solve, both objectives in one pass (F_MAX once per frame) against one pass
//! per objective (as before the movement solver was unified), interleaved and timed as the least
//! of 25 runs each, so that the comparison survives a machine shared with other work:
//!
//!     cargo run --release -p sitstand --example one_pass

use std::time::Instant;

use sitstand::config::Scenario;
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::study::nominal::solve_all;
use sitstand::study::solve::{ObjectiveSet, Stop};
use sitstand::study::{NominalStudy, PreparedStudy};

fn time_ms<T>(f: impl FnOnce() -> T) -> f64 {
    let t = Instant::now();
    std::hint::black_box(f());
    t.elapsed().as_secs_f64() * 1e3
}

fn main() {
    let s = Scenario::paper_default();
    let t = MuscleTable::embedded_default();
    let params = MuscleParameters::from_scenario(&s);
    let each: Vec<ObjectiveSet> = s
        .optimisation
        .objectives
        .iter()
        .map(|&o| ObjectiveSet::single(o))
        .collect();
    let mut best = [f64::INFINITY; 3];
    for _ in 0..25 {
        let per_objective = time_ms(|| {
            let p = PreparedStudy::new(&s, &t);
            each.iter()
                .map(|&o| solve_all(&p, &params, o, Stop::Never))
                .collect::<Vec<_>>()
        });
        let one_pass = time_ms(|| {
            let p = PreparedStudy::new(&s, &t);
            solve_all(&p, &params, ObjectiveSet::all(), Stop::Never)
        });
        let nominal = time_ms(|| NominalStudy::run(&s, &t));
        for (b, v) in best.iter_mut().zip([per_objective, one_pass, nominal]) {
            *b = b.min(v);
        }
    }
    println!(
        "prepare + one pass per objective: {:.1} ms; prepare + both objectives in one pass: {:.1} ms; \
         NominalStudy::run (one pass, the report's curves recorded): {:.1} ms",
        best[0], best[1], best[2]
    );
}
