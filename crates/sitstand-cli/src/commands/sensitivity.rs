//! `sitstand sensitivity`: N random parameter sets through the whole study, both objectives.

use std::time::Instant;

use sitstand::api::{self, Control, SensitivityRequest, Spread};

use crate::args::SensitivityArgs;
use crate::common::{
    bar_progress, check_interrupt, commit, destination, interrupt_flag, load_scenario,
    progress_bar, set_threads, trials_range, Result,
};

pub fn run(a: SensitivityArgs) -> Result<()> {
    let scenario = load_scenario(a.config.config.as_deref())?;
    let request = SensitivityRequest {
        trials: a.trials,
        seed: a.seed,
    };
    let range = trials_range(a.shard.trials_range.as_deref())?;
    let run = match range {
        Some(r) => api::sensitivity_shard_run(&scenario, &request, r),
        None => api::sensitivity_run(&scenario, &request),
    };
    let dest = destination(&a.out.out, a.out.overwrite, run)?;
    set_threads(a.threads.threads)?;
    let cancel = interrupt_flag();
    let started = Instant::now();
    let bar = progress_bar("trials", a.quiet.quiet);
    let progress = bar_progress(&bar);
    if let Some(range) = range {
        let outcome = api::run_sensitivity_shard(
            &scenario,
            &request,
            range,
            &Control::default()
                .with_cancel(&cancel)
                .with_progress(&progress),
        );
        bar.finish_and_clear();
        let shard = outcome?;
        let files = sitstand_report::files::sensitivity_shard(&shard);
        check_interrupt(&cancel)?;
        commit(&files, &dest)?;
        println!(
            "sitstand sensitivity — trials {range} of {} (seed {}); merge the shards with `sitstand merge-sensitivity`",
            shard.trials,
            request.seed.unwrap_or(scenario.sensitivity.seed)
        );
        eprintln!(
            "{} trials in {:.2} s",
            range.len(),
            started.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let outcome = api::run_sensitivity(
        &scenario,
        &request,
        &Control::default()
            .with_cancel(&cancel)
            .with_progress(&progress),
    );
    bar.finish_and_clear();
    let results = outcome?;
    let elapsed = started.elapsed();
    let files = sitstand_report::files::sensitivity(&results);
    check_interrupt(&cancel)?;
    commit(&files, &dest)?;
    print_summary(&results);
    eprintln!(
        "{} trials in {:.2} s",
        results.summary.trials,
        elapsed.as_secs_f64()
    );
    Ok(())
}

/// The printed summary of a sensitivity run (also after a merge).
pub fn print_summary(results: &api::SensitivityResults) {
    let summary = &results.summary;
    let trials = summary.trials;
    println!(
        "sitstand sensitivity — {} trials (seed {}, {} perturbations, k: {})",
        trials,
        summary.seed,
        key(&summary.distribution),
        key(&summary.k_operation)
    );
    for (key, s) in &summary.objectives {
        let spread = |x: &Option<Spread>| {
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
}

/// The configuration name of an enum value (as written in TOML).
fn key(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}
