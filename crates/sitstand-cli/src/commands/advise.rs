//! `sitstand advise`: the movement of least hip contact force for one person, in plain language.

use sitstand::body::BodyModel;
use sitstand::config::MAX_POSTURES;
use sitstand::output::OutputSet;
use sitstand::study::detail::movement_detail;
use sitstand::whatif::search::Lattice;
use sitstand::whatif::{advise, AdviceRequest, HipOffsetRule, StrengthGroup};

use sitstand::recording::advice::{advise_from_recording, MotionAdvice};
use sitstand::recording::Person;

use crate::args::AdviseArgs;
use crate::common::{commit, input, load_scenario, load_table, set_threads, Failure, Result};

/// Parses `GROUP=SCALE`.
fn strength(spec: &str) -> Result<(StrengthGroup, f64)> {
    let allowed = || StrengthGroup::names().join(", ");
    let (name, value) = spec.split_once('=').ok_or_else(|| {
        Failure::Input(format!(
            "--strength '{spec}': expected GROUP=SCALE, e.g. hip_extensors=0.6; groups: {}",
            allowed()
        ))
    })?;
    let group = StrengthGroup::parse(name.trim()).ok_or_else(|| {
        Failure::Input(format!(
            "--strength '{spec}': unknown group '{name}'; allowed: {}",
            allowed()
        ))
    })?;
    let scale: f64 = value.trim().parse().map_err(|_| {
        Failure::Input(format!(
            "--strength '{spec}': SCALE '{value}' is not a number"
        ))
    })?;
    Ok((group, scale))
}

fn fine_step(name: &str, v: f64, coarse: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 && v <= coarse {
        Ok(v)
    } else {
        Err(Failure::Input(format!(
            "{name} {v} is out of range; allowed: (0, {coarse}] (the scenario grid's step)"
        )))
    }
}

pub fn run(a: AdviseArgs) -> Result<()> {
    let base = load_scenario(a.config.as_deref())?;
    if let Some(n) = a.trials {
        base.with_number("sensitivity.trials", n as f64)
            .map_err(|e| Failure::Input(format!("--trials: {e}")))?;
    }
    let request = AdviceRequest {
        height_m: a.height_m,
        mass_kg: a.mass_kg,
        seat_height_m: a.seat_height_m,
        max_hip_flexion_deg: a.max_hip_flexion_deg,
        strength: a
            .strength
            .iter()
            .map(|s| strength(s))
            .collect::<Result<Vec<_>>>()?,
        objective: a.objective.into(),
        trials: a.trials,
        fine_step_cm: fine_step(
            "--fine-step-cm",
            a.fine_step_cm,
            base.postures.hip_x_step_cm,
        )?,
        fine_step_deg: fine_step(
            "--fine-step-deg",
            a.fine_step_deg,
            base.postures.trunk_step_deg,
        )?,
        exhaustive: a.exhaustive,
        hip_offset: if a.fixed_hip_offset {
            HipOffsetRule::Fixed
        } else {
            HipOffsetRule::ScaleWithHeight
        },
    };
    let scenario = request.scenario(&base).map_err(input)?;
    let fine = Lattice::spanning(
        &scenario.postures,
        request.fine_step_cm,
        request.fine_step_deg,
    );
    if fine.len() > MAX_POSTURES {
        return Err(Failure::Input(format!(
            "--fine-step-cm/--fine-step-deg give {} postures; allowed: at most {MAX_POSTURES}",
            fine.len()
        )));
    }
    set_threads(a.threads)?;
    if let Some(path) = &a.from_motion {
        let (person, table, analysis) =
            super::analyze::recording_for_advice(&base, path, a.model.as_deref(), &request)?;
        let advised = advise_from_recording(&person, &table, &analysis, &request)
            .map_err(|e| Failure::Input(format!("--from-motion '{}': {e}", path.display())))?;
        return write_from_motion(&a, &person, &table, advised);
    }
    let table = load_table(&scenario)?;

    let advice = advise(&scenario, &table, &request);
    let body = BodyModel::from_scenario(&scenario);
    let detail = |m: Option<&sitstand::whatif::advise::AdvisedMovement>| {
        m.and_then(|m| {
            movement_detail(
                &scenario,
                &table,
                m.hip_x_cm,
                m.trunk_deg,
                request.objective,
            )
        })
    };
    let advised = detail(advice.movement.as_ref());
    let typical = detail(advice.typical_normal.as_ref());

    let mut files = OutputSet::new();
    files.add_json("advice.json", &advice);
    let figures =
        sitstand_report::whatif::advice_figures(&body, &advice, advised.as_ref(), typical.as_ref());
    for f in sitstand_report::figure_files(&figures).map_err(|e| Failure::Runtime(e.to_string()))? {
        files.add(f.path, f.bytes);
    }
    commit(&files, &a.out)?;
    for line in &advice.summary {
        println!("{line}");
    }
    Ok(())
}

/// `advise --from-motion`: advice.json and its figures for the person and seat of the recording,
/// and from_motion.json (each rise beside the advice).
fn write_from_motion(
    a: &AdviseArgs,
    person: &Person,
    table: &sitstand::muscle::table::MuscleTable,
    m: MotionAdvice,
) -> Result<()> {
    let scenario =
        sitstand::recording::paper_map::seat_scenario(&person.scenario, m.seat_off_hip_height_m)
            .unwrap_or_else(|_| person.scenario.clone());
    let body = BodyModel::from_scenario(&scenario);
    let detail = |x: Option<&sitstand::whatif::advise::AdvisedMovement>| {
        x.and_then(|x| {
            movement_detail(
                &scenario,
                table,
                x.hip_x_cm,
                x.trunk_deg,
                m.advice.objective,
            )
        })
    };
    let advised = detail(m.advice.movement.as_ref());
    let typical = detail(m.advice.typical_normal.as_ref());
    let mut files = OutputSet::new();
    files.add_json("advice.json", &m.advice);
    files.add_json("from_motion.json", &m);
    let figures = sitstand_report::whatif::advice_figures(
        &body,
        &m.advice,
        advised.as_ref(),
        typical.as_ref(),
    );
    for f in sitstand_report::figure_files(&figures).map_err(|e| Failure::Runtime(e.to_string()))? {
        files.add(f.path, f.bytes);
    }
    commit(&files, &a.out)?;
    println!(
        "The recording's seat: seat-off hip {:.3} m above the floor, so a seat {:.3} m high.",
        m.seat_off_hip_height_m, m.seat_height_m
    );
    for line in m.summary.iter().chain(&m.advice.summary) {
        println!("{line}");
    }
    Ok(())
}
