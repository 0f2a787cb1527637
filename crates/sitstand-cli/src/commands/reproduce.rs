//! `sitstand reproduce`: the paper's whole study, compared with its numbers.

use std::time::Instant;

use sitstand::api::{self, format_table, Control, RunId};

use crate::args::ReproduceArgs;
use crate::common::{
    check_interrupt, commit, destination, interrupt_flag, load_scenario, set_threads, Result,
};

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
    check_interrupt(&cancel)?;
    commit(&files, &dest)?;

    let summary = &study.summary;
    let rows = &study.comparison;
    println!("sitstand reproduce — Inai et al. 2018, paper vs sitstand\n");
    print!("{}", format_table(rows));
    for (key, o) in &summary.objectives {
        println!(
            "\n[{key}] {} of {} movements solvable; peak HJCF vs seat-off hip: {}",
            o.movements_feasible,
            summary.movements_adopted,
            o.fit_peak_hjcf_vs_seat_off_hip
                .map_or("–".into(), |f| format!(
                    "slope {:.3} N/kg per deg, R² {:.3} (n = {})",
                    f.slope_n_per_kg_per_deg, f.r_squared, f.n
                ))
        );
        if let (Some(min), Some(max)) = (o.min_peak_hjcf, o.max_peak_hjcf) {
            println!(
                "  minimum peak HJCF {:.1} N/kg at seat-off hip {:.1}° (hip {} cm behind ankle, trunk {}°); maximum {:.1} N/kg at {:.1}°",
                min.peak_hjcf_n_per_kg, min.seat_off_hip_deg, min.hip_x_cm, min.trunk_deg, max.peak_hjcf_n_per_kg, max.seat_off_hip_deg
            );
        }
    }
    eprintln!(
        "\nsolved {} frame problems in {:.3} s",
        summary.provenance.frame_problems_solved,
        elapsed.as_secs_f64()
    );
    Ok(())
}
