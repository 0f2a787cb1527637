//! `sitstand sweep`: the whole study at each value of one or two configuration values.

use std::time::Instant;

use sitstand::api::{self, Control, HipOffsetRule, RunId, SweepRequest};

use crate::args::SweepArgs;
use crate::common::{
    bar_progress, check_interrupt, commit, destination, interrupt_flag, load_scenario,
    progress_bar, set_threads, Result,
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
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("sweep", &base, &request),
    )?;
    set_threads(a.threads.threads)?;
    let cancel = interrupt_flag();
    let bar = progress_bar("points", a.quiet.quiet);
    let progress = bar_progress(&bar);
    let started = Instant::now();
    let outcome = api::run_sweep(
        &base,
        &request,
        &Control::default()
            .with_cancel(&cancel)
            .with_progress(&progress),
    );
    bar.finish_and_clear();
    let result = outcome?;
    let elapsed = started.elapsed();
    let files = sitstand_report::files::sweep(&result)?;
    check_interrupt(&cancel)?;
    commit(&files, &dest)?;
    print!("{}", api::sweep_table(&result));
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
