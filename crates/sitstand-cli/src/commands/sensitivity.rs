//! `sitstand sensitivity`: N random parameter sets through the whole study, both objectives.

use std::time::Instant;

use sitstand::api::{self, SensitivityRequest};

use crate::args::SensitivityArgs;
use crate::common::{
    commit, destination, load_scenario, set_threads, trials_range, with_progress, Result,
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
    let started = Instant::now();
    if let Some(range) = range {
        let shard = with_progress("trials", a.quiet.quiet, |control| {
            api::run_sensitivity_shard(&scenario, &request, range, control)
        })?;
        commit(&sitstand_report::files::sensitivity_shard(&shard), &dest)?;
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
    let results = with_progress("trials", a.quiet.quiet, |control| {
        api::run_sensitivity(&scenario, &request, control)
    })?;
    let elapsed = started.elapsed();
    commit(&sitstand_report::files::sensitivity(&results), &dest)?;
    print_summary(&results, &scenario.model_line());
    eprintln!(
        "{} trials in {:.2} s",
        results.summary.trials,
        elapsed.as_secs_f64()
    );
    Ok(())
}

/// The printed summary of a sensitivity run (also after a merge): the library's text
/// ([`api::text::sensitivity_text`]) for the model `model_line` names.
pub fn print_summary(results: &api::SensitivityResults, model_line: &str) {
    print!(
        "{}",
        api::text::sensitivity_text(&results.summary, model_line)
    );
}
