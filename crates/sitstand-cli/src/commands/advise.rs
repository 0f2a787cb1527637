//! `sitstand advise`: the movement of least hip contact force for one person, in plain language.

use sitstand::api::{
    self, AdviceRequest, Control, Destination, HipOffsetRule, RunId, StrengthGroup,
};
use sitstand::body::BodyModel;
use sitstand::recording::advice::{advise_from_recording, MotionAdvice};
use sitstand::recording::Person;
use sitstand::study::detail::movement_detail;

use crate::args::AdviseArgs;
use crate::common::{
    check_interrupt, commit, destination, interrupt_flag, load_scenario, set_threads,
    warn_implausible, Failure, Result,
};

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

pub fn run(a: AdviseArgs) -> Result<()> {
    let base = load_scenario(a.config.config.as_deref())?;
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
        objective: a.objective.objective.into(),
        trials: a.trials,
        fine_step_cm: a.fine_step_cm,
        fine_step_deg: a.fine_step_deg,
        exhaustive: a.exhaustive,
        hip_offset: if a.fixed_hip_offset {
            HipOffsetRule::Fixed
        } else {
            HipOffsetRule::ScaleWithHeight
        },
    };
    let run = match &a.from_motion {
        None => RunId::new("advise", &base, &request),
        Some(path) => RunId::new(
            "advise",
            &base,
            &serde_json::json!({
                "advice": &request,
                "from_motion": path.display().to_string(),
                "model": a.model.as_ref().map(|m| m.display().to_string()),
            }),
        ),
    };
    let dest = destination(&a.out.out, a.out.overwrite, run)?;
    set_threads(a.threads.threads)?;
    if let Some(path) = &a.from_motion {
        let (person, table, analysis) =
            super::analyze::recording_for_advice(&base, path, a.model.as_deref(), &request)?;
        let advised = advise_from_recording(&person, &table, &analysis, &request)
            .map_err(|e| Failure::Input(format!("--from-motion '{}': {e}", path.display())))?;
        return write_from_motion(&dest, &person, &table, advised);
    }
    if let Ok(person) = request.scenario(&base) {
        if person.body != base.body || person.chair != base.chair {
            warn_implausible(&person);
        }
    }
    let cancel = interrupt_flag();
    let results = api::advise(&base, &request, &Control::default().with_cancel(&cancel))?;
    let files = sitstand_report::files::advise(&results)?;
    check_interrupt(&cancel)?;
    commit(&files, &dest)?;
    for line in &results.advice.summary {
        println!("{line}");
    }
    Ok(())
}

/// `advise --from-motion`: advice.json and its figures for the person and seat of the recording,
/// and from_motion.json (each rise beside the advice).
fn write_from_motion(
    dest: &Destination,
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
    let mut files = api::OutputSet::new();
    files.add_json("advice.json", &m.advice);
    files.add_json("from_motion.json", &m);
    let figures = sitstand_report::figures::advice::advice_figures(
        &body,
        &m.advice,
        advised.as_ref(),
        typical.as_ref(),
    );
    for f in sitstand_report::figure_files(&figures)? {
        files.add(f.path, f.bytes);
    }
    commit(&files, dest)?;
    println!(
        "The recording's seat: seat-off hip {:.3} m above the floor, so a seat {:.3} m high.",
        m.seat_off_hip_height_m, m.seat_height_m
    );
    for line in m.summary.iter().chain(&m.advice.summary) {
        println!("{line}");
    }
    Ok(())
}
