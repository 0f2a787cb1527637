//! `sitstand sweep`: the whole study at each value of one or two configuration values.

use std::time::Instant;

use sitstand::api::{self, Control, HipOffsetRule, Spread, SweepRequest, SweepResult};

use crate::args::SweepArgs;
use crate::common::{
    bar_progress, check_interrupt, commit, destination, interrupt_flag, load_scenario,
    progress_bar, set_threads, trials_range, Result,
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
    let cancel = interrupt_flag();
    let bar = progress_bar("points", a.quiet.quiet);
    let progress = bar_progress(&bar);
    let started = Instant::now();
    if let Some(range) = range {
        let outcome = api::run_sweep_shard(
            &base,
            &request,
            range,
            &Control::default()
                .with_cancel(&cancel)
                .with_progress(&progress),
        );
        bar.finish_and_clear();
        let shard = outcome?;
        let files = sitstand_report::files::sweep_shard(&shard);
        check_interrupt(&cancel)?;
        commit(&files, &dest)?;
        println!(
            "sitstand sweep — trials {range} of {} at {} points; merge the shards with `sitstand merge-sweep`",
            request.trials.unwrap_or(0),
            shard.result.points.len()
        );
        eprintln!("in {:.2} s", started.elapsed().as_secs_f64());
        return Ok(());
    }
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
    print!("{}", table_text(&result));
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

fn opt(v: Option<f64>, decimals: usize) -> String {
    v.map_or("–".into(), |v| format!("{v:.decimals$}"))
}

/// The printed table: one line per point and objective.
pub fn table_text(r: &SweepResult) -> String {
    let keys: Vec<&str> = r.parameters.iter().map(|p| p.key.as_str()).collect();
    let mut out = format!(
        "sitstand sweep — {}{}\n(normal HJCF: mean peak over the solvable normal movements; M_hip: mean peak hip extension moment of the normal movements, N·m/kg; min M_hip: least over all adopted; impulse: ∫M_hip dt of the normal movements, N·m·s/kg)\n",
        keys.join(" × "),
        r.trials.map_or(String::new(), |n| format!(
            " ({n} random parameter sets per value; [5 %, 95 %])"
        ))
    );
    out.push_str(&format!(
        "{:<28} {:>4} {:>8} {:>6} {:>6} {:>22} {:>22} {:>8} {:>8} {:>9} {:>9} {:>9}\n",
        "value(s)",
        "obj",
        "hip y m",
        "adopt",
        "solv",
        "normal HJCF N/kg",
        "min HJCF N/kg (hip°)",
        "slope",
        "R²",
        "M_hip",
        "min M_hip",
        "impulse"
    ));
    for p in &r.points {
        let values = p
            .values
            .iter()
            .map(|v| format!("{v}"))
            .collect::<Vec<_>>()
            .join(", ");
        for o in &p.objectives {
            let band = |s: Option<Spread>| {
                s.map_or(String::new(), |s| format!(" [{:.1}, {:.1}]", s.p05, s.p95))
            };
            let i = o.intervals;
            let normal = format!(
                "{}{}",
                opt(o.normal_peak_hjcf_n_per_kg.map(|m| m.mean), 1),
                band(i.and_then(|i| i.normal_peak_hjcf_n_per_kg))
            );
            let min = o.min_peak_hjcf.map_or("–".into(), |m| {
                format!("{:.1} ({:.1}°)", m.peak_hjcf_n_per_kg, m.seat_off_hip_deg)
            });
            out.push_str(&format!(
                "{:<28} {:>4} {:>8.3} {:>6} {:>6} {:>22} {:>22} {:>8} {:>8} {:>9} {:>9} {:>9}\n",
                values,
                o.objective.symbol(),
                p.seat_off_hip_height_m,
                p.movements_adopted,
                o.movements_feasible,
                normal,
                min,
                opt(o.fit_peak_hjcf_vs_seat_off_hip.map(|f| f.slope), 3),
                opt(o.fit_peak_hjcf_vs_seat_off_hip.map(|f| f.r_squared), 3),
                opt(
                    p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean),
                    3
                ),
                opt(p.min_peak_hip_extension_moment_nm_per_kg, 3),
                opt(p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.mean), 3),
            ));
        }
    }
    out
}
