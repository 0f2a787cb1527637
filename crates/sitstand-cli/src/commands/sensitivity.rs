//! `sitstand sensitivity`: N random parameter sets through the whole study, both objectives.

use std::path::Path;
use std::sync::atomic::Ordering;
use std::time::Instant;

use sitstand::muscle::MuscleParameters;
use sitstand::output::OutputSet;
use sitstand::sensitivity::{self, results};
use sitstand::study::PreparedStudy;

use crate::common::{
    commit, interrupt_flag, load_scenario, load_table, progress_bar, set_threads, Failure, Result,
};

pub struct Options<'a> {
    pub config: Option<&'a Path>,
    pub trials: Option<u32>,
    pub seed: Option<u64>,
    pub threads: Option<usize>,
    pub out: &'a Path,
    pub quiet: bool,
}

pub fn run(o: Options) -> Result<()> {
    let mut scenario = load_scenario(o.config)?;
    if let Some(n) = o.trials {
        scenario = scenario
            .with_number("sensitivity.trials", n as f64)
            .map_err(|e| Failure::Input(format!("--trials: {e}")))?;
    }
    if let Some(seed) = o.seed {
        scenario.sensitivity.seed = seed;
    }
    let table = load_table(&scenario)?;
    set_threads(o.threads)?;
    let cancel = interrupt_flag();

    let started = Instant::now();
    let prepared = PreparedStudy::new(&scenario, &table);
    let nominal = MuscleParameters::from_scenario(&scenario);
    let trials = scenario.sensitivity.trials;
    let bar = progress_bar("trials", trials as u64, o.quiet);
    let outcome = sensitivity::run(
        &prepared,
        &nominal,
        trials,
        &|done| bar.set_position(done as u64),
        &cancel,
    );
    bar.finish_and_clear();
    let run = outcome.map_err(|_| Failure::Interrupted)?;
    let elapsed = started.elapsed();

    let res = results::SensitivityResults::of(&prepared, &run);
    let summary = &res.summary;
    let mut files = OutputSet::new();
    files.add_json("sensitivity.json", summary);
    files.add("trials.csv", res.trials_csv());
    files.add("movements_uncertainty.csv", res.movements_csv());
    if cancel.load(Ordering::SeqCst) {
        return Err(Failure::Interrupted);
    }
    commit(&files, o.out)?;

    println!(
        "sitstand sensitivity — {} trials (seed {}, {} perturbations, k: {})",
        trials,
        summary.seed,
        key(&summary.distribution),
        key(&summary.k_operation)
    );
    for (key, s) in &summary.objectives {
        let spread = |x: &Option<sitstand::study::stats::Spread>| {
            x.map_or("–".into(), |s| {
                format!("{:.3} [{:.3}, {:.3}]", s.median, s.p05, s.p95)
            })
        };
        println!(
            "[{key}] optimal solutions {} of {} ({:.1} %; paper {} of {}); slope {} N/kg/deg; R² {}; normal peak HJCF {} N/kg; finding 1 in {:.0} %, finding 2 in {:.0} % of trials",
            s.optimal_solutions,
            s.solutions,
            100.0 * s.optimal_fraction,
            s.paper_optimal_solutions,
            s.paper_solutions,
            spread(&s.slope_n_per_kg_per_deg),
            spread(&s.r_squared),
            spread(&s.normal_mean_peak_hjcf_n_per_kg),
            100.0 * s.finding1_fraction,
            100.0 * s.finding2_fraction,
        );
    }
    eprintln!("{} trials in {:.2} s", trials, elapsed.as_secs_f64());
    Ok(())
}

/// The configuration name of an enum value (as written in TOML).
fn key(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}
