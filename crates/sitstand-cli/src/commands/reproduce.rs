//! `sitstand reproduce`: the paper's whole study, compared with its numbers.

use std::path::Path;
use std::time::Instant;

use sitstand::control::Control;
use sitstand::output::{body_json, movements_csv, muscles_json, OutputSet};
use sitstand::sensitivity::results::SavedSensitivity;
use sitstand::study::compare::format_table;
use sitstand::study::StudyResults;

use crate::common::{commit, load_scenario, load_table, set_threads, Failure, Result};

pub fn run(config: Option<&Path>, out: &Path, threads: Option<usize>) -> Result<()> {
    let scenario = load_scenario(config)?;
    let table = load_table(&scenario)?;
    set_threads(threads)?;
    let started = Instant::now();
    let study = StudyResults::run(&scenario, &table, &Control::default())
        .map_err(|_| Failure::Interrupted)?;
    let elapsed = started.elapsed();
    let summary = &study.summary;
    let rows = &study.comparison;

    let mut files = OutputSet::new();
    files.add_json("summary.json", summary);
    files.add("movements.csv", movements_csv(&study));
    files.add_json("comparison.json", rows);
    files.add_json("body.json", &body_json(&scenario, &study.body));
    files.add_json(
        "muscles.json",
        &muscles_json(
            &study.params,
            &study.contact,
            &study.muscle_table,
            &study.muscle_table_digest,
        ),
    );
    files.add("scenario.toml", scenario.to_toml_string().into_bytes());
    // Figures and report.html; a sensitivity run's results already in `out` add its band.
    let sensitivity = SavedSensitivity::read(out).unwrap_or_else(|e| {
        eprintln!("warning: {e}; the figures show no sensitivity band");
        SavedSensitivity::default()
    });
    let sensitivity = match sensitivity.study_digest() {
        Some(d) if d != scenario.study_digest() => {
            eprintln!(
                "warning: the sensitivity results in '{}' belong to another study (different parameters); the figures show no sensitivity band",
                out.display()
            );
            SavedSensitivity::default()
        }
        _ => sensitivity,
    };
    for f in sitstand_report::study_files(&study, Some(&sensitivity))
        .map_err(|e| Failure::Runtime(e.to_string()))?
    {
        files.add(f.path, f.bytes);
    }
    commit(&files, out)?;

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
