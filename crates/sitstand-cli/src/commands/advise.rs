//! `sitstand advise`: the movement of least hip contact force for one person, in plain language.

use sitstand::api::{
    self, AdviceRequest, Control, Destination, HipOffsetRule, MotionInput, RecordingRequest,
    RiseWindow, RunId, StrengthGroup,
};

use crate::args::AdviseArgs;
use crate::common::{
    commit, destination, interrupt_flag, load_scenario, set_threads, warn_implausible, Failure,
    Result,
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
        movement_duration_s: a.movement_duration_s,
        strength: a
            .strength
            .iter()
            .map(|s| strength(s))
            .collect::<Result<Vec<_>>>()?,
        objective: a.objective.objective.into(),
        trials: api::advice_trials(a.trials),
        fine_step_cm: a.fine_step_cm,
        fine_step_deg: a.fine_step_deg,
        exhaustive: a.exhaustive,
        hip_offset: if a.fixed_hip_offset {
            HipOffsetRule::Fixed
        } else {
            HipOffsetRule::ScaleWithHeight
        },
    };
    let shown = |p: &std::path::PathBuf| p.display().to_string();
    let window = RiseWindow {
        from_s: a.from_s,
        to_s: a.to_s,
    };
    let plates = crate::common::plate_choices(&a.plate)?;
    let run = match &a.from_motion {
        None => RunId::new("advise", &base, &request),
        Some(path) => api::motion_advice_run(
            &base,
            &request,
            &shown(path),
            a.model.as_ref().map(shown).as_deref(),
            a.grf.as_ref().map(shown).as_deref(),
            &plates,
            &window,
        ),
    };
    let dest = destination(&a.out.out, a.out.overwrite, run)?;
    set_threads(a.threads.threads)?;
    let cancel = interrupt_flag();
    let control = Control::default().with_cancel(&cancel);
    if let Some(path) = &a.from_motion {
        return from_motion(&a, &base, &dest, path, &request, &window, &control);
    }
    // The person's body (height, mass, strength) is checked for plausibility as a scenario is.
    if let Ok(person) = request.scenario(&base) {
        if person.body != base.body || person.chair != base.chair {
            warn_implausible(&person);
        }
    }
    let results = api::advise(&base, &request, &control)?;
    let files = sitstand_report::files::advise(&results)?;
    commit(&files, &dest)?;
    for line in &results.advice.summary {
        println!("{line}");
    }
    Ok(())
}

/// `advise --from-motion`: advice.json and its figures for the person and seat of the recording,
/// and from_motion.json (each rise beside the advice).
fn from_motion(
    a: &AdviseArgs,
    base: &sitstand::api::Scenario,
    dest: &Destination,
    path: &std::path::Path,
    request: &AdviceRequest,
    window: &RiseWindow,
    control: &Control,
) -> Result<()> {
    let subject =
        super::analyze::the_subject(base, request.height_m, request.mass_kg, a.model.as_deref())?;
    let mut recording = RecordingRequest::of(MotionInput::read_recording(path)?);
    recording.grf = a
        .grf
        .as_deref()
        .map(|g| MotionInput::read_as(g, "force"))
        .transpose()?;
    recording.plates = crate::common::plate_choices(&a.plate)?;
    let results = api::advise_from_motion(
        &subject,
        &recording,
        request,
        window,
        &api::VideoOptions::default(),
        control,
    )?;
    for w in &results.warnings {
        eprintln!("sitstand: warning: {}: {w}", recording.name);
    }
    let files = sitstand_report::files::advise_from_motion(&results)?;
    commit(&files, dest)?;
    let m = &results.from_motion;
    println!(
        "The recording's seat: seat-off hip {:.3} m above the floor, so a seat {:.3} m high.",
        m.seat_off_hip_height_m, m.seat_height_m
    );
    for line in m.summary.iter().chain(&m.advice.summary) {
        println!("{line}");
    }
    Ok(())
}
