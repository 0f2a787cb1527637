//! `sitstand sweep`: the whole study at each value of one or two configuration values.

use std::time::Instant;

use sitstand::api::{self, HipOffsetRule, SweepRequest};

use crate::args::SweepArgs;
use crate::common::{
    commit, destination, load_scenario, set_threads, trials_range, with_progress, Result,
};

pub fn run(a: SweepArgs) -> Result<()> {
    let base = load_scenario(a.config.config.as_deref())?;
    let request = SweepRequest {
        parameters: a.params,
        trials: a.trials,
        hip_offset: if a.fixed_hip_offset {
            HipOffsetRule::Fixed
        } else {
            HipOffsetRule::ScaleWithHeight
        },
    };
    let range = trials_range(a.shard.trials_range.as_deref())?;
    let run = match range {
        Some(r) => api::sweep_shard_run(&base, &request, r),
        None => api::sweep_run(&base, &request),
    };
    let dest = destination(&a.out.out, a.out.overwrite, run)?;
    set_threads(a.threads.threads)?;
    let started = Instant::now();
    if let Some(range) = range {
        let shard = with_progress("points", a.quiet.quiet, |control| {
            api::run_sweep_shard(&base, &request, range, control)
        })?;
        commit(&sitstand_report::files::sweep_shard(&shard), &dest)?;
        println!(
            "sitstand sweep — trials {range} of {} at {} points; merge the shards with `sitstand merge-sweep`",
            request.trials.unwrap_or(0),
            shard.result.points.len()
        );
        eprintln!("in {:.2} s", started.elapsed().as_secs_f64());
        return Ok(());
    }
    let result = with_progress("points", a.quiet.quiet, |control| {
        api::run_sweep(&base, &request, control)
    })?;
    let elapsed = started.elapsed();
    commit(&sitstand_report::files::sweep(&result)?, &dest)?;
    print!("{}", api::sweep_text(&result));
    eprintln!(
        "{} points{} in {:.2} s",
        result.points.len(),
        request
            .trials
            .map_or(String::new(), |n| format!(" × {n} trials")),
        elapsed.as_secs_f64()
    );
    Ok(())
}
