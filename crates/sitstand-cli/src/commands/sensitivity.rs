//! `sitstand sensitivity`: N random parameter sets through the whole study, both objectives.

use std::time::Instant;

use sitstand::api::{self, Control, RunId, SensitivityRequest};

use crate::args::SensitivityArgs;
use crate::common::{
    bar_progress, check_interrupt, commit, destination, interrupt_flag, load_scenario,
    progress_bar, set_threads, Result,
};

pub fn run(a: SensitivityArgs) -> Result<()> {
    let scenario = load_scenario(a.config.config.as_deref())?;
    let request = SensitivityRequest {
        trials: a.trials,
        seed: a.seed,
    };
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("sensitivity", &scenario, &request),
    )?;
    set_threads(a.threads.threads)?;
    let cancel = interrupt_flag();
    let started = Instant::now();
    let bar = progress_bar("trials", a.quiet.quiet);
    let progress = bar_progress(&bar);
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

    print!(
        "{}",
        api::text::sensitivity_text(&results.summary, &scenario.model_line())
    );
    let trials = results.summary.trials;
    eprintln!("{} trials in {:.2} s", trials, elapsed.as_secs_f64());
    Ok(())
}
