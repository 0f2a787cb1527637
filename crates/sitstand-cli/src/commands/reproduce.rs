//! `sitstand reproduce`: the paper's whole study, compared with its numbers.

use std::time::Instant;

use sitstand::api::{self, Control, RunId};

use crate::args::ReproduceArgs;
use crate::common::{commit, destination, interrupt_flag, load_scenario, set_threads, Result};

pub fn run(a: ReproduceArgs) -> Result<()> {
    let out = &a.out.out;
    let scenario = load_scenario(a.config.config.as_deref())?;
    // A study may be written over a sensitivity run of itself: it shows its intervals and keeps
    // its files.
    let run = RunId::new("reproduce", &scenario, &()).joining("sensitivity");
    let dest = destination(out, a.out.overwrite, run)?;
    set_threads(a.threads.threads)?;
    let cancel = interrupt_flag();
    let started = Instant::now();
    let study = api::run_study(&scenario, &Control::default().with_cancel(&cancel))?;
    let elapsed = started.elapsed();
    // A sensitivity run's results already in `out` add their band to the figures.
    let found = api::saved_sensitivity_for(out, &scenario);
    if let Some(w) = &found.warning {
        eprintln!("warning: {w}");
    }
    let files = sitstand_report::files::reproduce(&study, found.sensitivity.as_ref())?;
    commit(&files, &dest)?;

    print!("{}", api::text::study_text(&study));
    eprintln!(
        "\nsolved {} frame problems in {:.3} s",
        study.summary.provenance.frame_problems_solved,
        elapsed.as_secs_f64()
    );
    Ok(())
}
