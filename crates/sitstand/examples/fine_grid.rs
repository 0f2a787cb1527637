//! Benchmark: the whole movement space on a fine grid of the size Yoshioka et al. explored
//! (≈ 1.6·10⁵ movements; their 160,086): hip 0–40 cm behind the ankle in 0.125 cm steps × trunk
//! 0–70° in 0.14° steps = 321 × 501 = 160,821 seat-off postures, each filtered and, when adopted,
//! solved frame by frame (J1) with the streaming evaluator of `sitstand::whatif::search`.
//!
//!     cargo run --release -p sitstand --example fine_grid [-- HIP_STEP_CM TRUNK_STEP_DEG]
//!
//! Prints the wall time of the filters alone (reach, joint windows, hip limit, then balance for
//! the postures the windows admit) and of the full evaluation, and the best movement.

use std::time::Instant;

use sitstand::config::{Objective, Scenario};
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::whatif::search::{best, Evaluator, Lattice, Rejecting};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("steps are numbers"))
        .collect();
    let (hip_step_cm, trunk_step_deg) = match args.as_slice() {
        [a, b] => (*a, *b),
        _ => (0.125, 0.14),
    };
    let scenario = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let params = MuscleParameters::from_scenario(&scenario);
    let evaluator = Evaluator::new(&scenario, &table, Objective::ActivationSquared);
    let lattice = Lattice::spanning(
        &scenario.postures,
        hip_step_cm,
        trunk_step_deg,
        sitstand::config::MAX_POSTURES,
    )
    .expect("steps giving at most 20 million postures");
    println!(
        "fine grid: {} × {} = {} seat-off postures ({hip_step_cm} cm × {trunk_step_deg}°), {} threads",
        lattice.hip_x_count,
        lattice.trunk_count,
        lattice.len(),
        rayon::current_num_threads()
    );

    let t0 = Instant::now();
    let filtered: Vec<_> = {
        use rayon::prelude::*;
        (0..lattice.len())
            .into_par_iter()
            .map(|k| {
                let (x, t) = lattice.point(k);
                evaluator.posture(x, t, Rejecting::UntilFirst)
            })
            .collect()
    };
    let filters_s = t0.elapsed().as_secs_f64();
    let adopted = filtered.iter().filter(|c| c.rejections.is_empty()).count();

    let t0 = Instant::now();
    let all = evaluator.evaluate_lattice(&lattice, &params, Rejecting::UntilFirst);
    let total_s = t0.elapsed().as_secs_f64();
    let solvable = all.iter().filter(|c| c.qualifies()).count();
    let b = best(&all).expect("some movement qualifies");
    println!(
        "filters only: {filters_s:.2} s; full evaluation: {total_s:.2} s ({adopted} adopted, {solvable} solvable; {:.1} µs per posture)",
        1e6 * total_s / lattice.len() as f64
    );
    println!(
        "least peak HJCF: {:.2} N/kg at hip {:.3} cm behind the ankle, trunk {:.2}°, seat-off hip flexion {:.2}°",
        b.peak_hjcf_n().unwrap() / evaluator.body.mass_kg,
        b.hip_x_cm,
        b.trunk_deg,
        b.hip_flexion_deg()
    );
}
