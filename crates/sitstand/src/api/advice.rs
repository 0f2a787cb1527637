//! `advise`: the movement of least hip contact force for one person.

use serde::{Deserialize, Serialize};

use super::{inputs, with_trials, Error};
use crate::body::BodyModel;
use crate::config::{Scenario, MAX_POSTURES};
use crate::control::Control;
use crate::muscle::table::MuscleTable;
use crate::study::detail::{movement_detail, MovementDetail};
use crate::whatif::advice::FINEST_STEP_FRACTION;
use crate::whatif::advise::{advise_controlled, Advice, AdviceRequest};
use crate::whatif::search::Lattice;

/// The advice and the two movements it compares, frame by frame.
///
/// ```
/// use sitstand::api::{self, AdviceRequest, Control, Scenario};
///
/// # let small = Scenario::from_overrides_str("[postures]\nhip_x_step_cm = 2\ntrunk_step_deg = 2\n", "doc")?;
/// let request = AdviceRequest { mass_kg: Some(90.0), fine_step_cm: Some(1.0), fine_step_deg: Some(1.0), ..AdviceRequest::default() };
/// let r = api::advise(&small, &request, &Control::default())?;
/// assert_eq!((r.scenario.body.mass_kg, r.body.mass_kg), (90.0, 90.0));
/// let (advised, typical) = (r.advised.unwrap(), r.typical.unwrap());
/// assert!(advised.outcome.peak_hjcf_n <= typical.outcome.peak_hjcf_n);
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdviceResults {
    /// `advice.json`.
    pub advice: Advice,
    /// The person's scenario (the base scenario with the request applied).
    pub scenario: Scenario,
    pub body: BodyModel,
    /// The advised movement, when one qualifies.
    pub advised: Option<MovementDetail>,
    /// The typical normal movement it is compared with.
    pub typical: Option<MovementDetail>,
}

/// [`AdviceRequest::trials`] from a shell's `--trials` (`trials=` in Python, `"trials"` in the
/// API): left out, the default interval ([`AdviceRequest::default`]'s 100 parameter sets); 0, no
/// interval; else that many sets.
///
/// ```
/// use sitstand::api::{advice_trials, AdviceRequest};
///
/// assert_eq!(advice_trials(None), AdviceRequest::default().trials);
/// assert_eq!(advice_trials(Some(0)), None);
/// assert_eq!(advice_trials(Some(7)), Some(7));
/// ```
pub fn advice_trials(given: Option<u32>) -> Option<u32> {
    match given {
        None => AdviceRequest::default().trials,
        Some(0) => None,
        n => n,
    }
}

/// A fine step given by the request: from [`FINEST_STEP_FRACTION`] of the grid's step
/// (`grid_key`) up to that step.
fn fine_step(argument: &'static str, v: f64, coarse: f64, grid_key: &str) -> Result<f64, Error> {
    let lo = coarse * FINEST_STEP_FRACTION;
    if v.is_finite() && v >= lo && v <= coarse {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            argument,
            value: crate::csv_format::readable(v),
            allowed: format!("[{lo}, {coarse}] (1/10 of the scenario grid's step {grid_key} = {coarse}, up to that step)"),
        })
    }
}

/// A configuration error caused by a request value, named by its request field (`mass_kg`:
/// the CLI's `--mass-kg`), its message kept.
fn request_error(request: &AdviceRequest, e: crate::config::ConfigError) -> Error {
    use crate::config::ConfigError;
    let key = match &e {
        ConfigError::OutOfRange { key, .. }
        | ConfigError::NonFinite { key, .. }
        | ConfigError::Relation { key, .. }
        | ConfigError::Invalid { key, .. } => key.as_str(),
        _ => return e.into(),
    };
    let argument = match key {
        "body.height_m" if request.height_m.is_some() => "height_m",
        "body.mass_kg" if request.mass_kg.is_some() => "mass_kg",
        "chair.seat_height_m" if request.seat_height_m.is_some() => "seat_height_m",
        "postures.max_hip_flexion_deg" if request.max_hip_flexion_deg.is_some() => {
            "max_hip_flexion_deg"
        }
        k if k.ends_with(".strength_scale") && !request.strength.is_empty() => "strength",
        _ => return e.into(),
    };
    Error::Argument {
        argument,
        message: e.to_string(),
    }
}

/// Searches the movement space of the paper (seat-off hip position × trunk lean, cosine joint
/// trajectories) for the movement of least peak hip contact force that one person can perform:
/// reachable, within the seat-off joint windows and their hip-flexion limit, balanced, and within
/// their (scaled) strength at every frame. `base` is the scenario the request's body, seat and
/// strength values replace. Progress counts the search's stages; cancellation is checked between
/// them.
///
/// ```
/// use sitstand::api::{self, AdviceRequest, Control, Scenario, StrengthGroup};
///
/// let base = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 2\ntrunk_step_deg = 2\n",
///     "example",
/// )?;
/// let request = AdviceRequest {
///     seat_height_m: Some(0.45),
///     strength: vec![(StrengthGroup::HipExtensors, 0.8)],
///     fine_step_cm: Some(1.0),
///     fine_step_deg: Some(1.0),
///     ..AdviceRequest::default()
/// };
/// let r = api::advise(&base, &request, &Control::default())?;
/// let m = r.advice.movement.as_ref().expect("a movement qualifies");
/// assert!(m.qualifies && m.peak_hjcf_body_weights.unwrap() > 1.0);
/// assert!(r.advice.summary[1].starts_with("Feet:"));
/// assert_eq!(r.advised.as_ref().unwrap().frames.len(), 156);
/// # Ok::<(), api::Error>(())
/// ```
pub fn advise(
    base: &Scenario,
    request: &AdviceRequest,
    control: &Control,
) -> Result<AdviceResults, Error> {
    if let Some(n) = request.trials {
        with_trials(base, n)?;
    }
    crate::config::validate(base)?;
    if let Some(v) = request.fine_step_cm {
        fine_step(
            "fine_step_cm",
            v,
            base.postures.hip_x_step_cm,
            "postures.hip_x_step_cm",
        )?;
    }
    if let Some(v) = request.fine_step_deg {
        fine_step(
            "fine_step_deg",
            v,
            base.postures.trunk_step_deg,
            "postures.trunk_step_deg",
        )?;
    }
    let scenario = request
        .scenario(base)
        .map_err(|e| request_error(request, e))?;
    let (step_cm, step_deg) = request.fine_steps(&scenario.postures);
    if request.exhaustive
        && Lattice::spanning(&scenario.postures, step_cm, step_deg, MAX_POSTURES).is_none()
    {
        // Only the steps given can make it too large (each default is at least the grid's step
        // or 0.25, and the grid holds at most MAX_POSTURES postures).
        let argument = if request.fine_step_cm.is_some() {
            "fine_step_cm"
        } else {
            "fine_step_deg"
        };
        return Err(Error::Argument {
            argument,
            message: format!(
                "an exhaustive search on the fine lattice of {step_cm} cm × {step_deg}° holds more than {MAX_POSTURES} postures; allowed: at most {MAX_POSTURES} (larger fine steps, or no --exhaustive)"
            ),
        });
    }
    let table = inputs(&scenario)?;
    let advice = advise_controlled(&scenario, &table, request, control)?;
    let (advised, typical) = advised_details(&scenario, &table, &advice);
    control.check()?;
    Ok(AdviceResults {
        body: BodyModel::from_scenario(&scenario),
        advice,
        scenario,
        advised,
        typical,
    })
}

/// The advised movement and the typical normal one in full (for the figures), in the scenario
/// the advice was computed in.
pub(super) fn advised_details(
    scenario: &Scenario,
    table: &MuscleTable,
    advice: &Advice,
) -> (Option<MovementDetail>, Option<MovementDetail>) {
    let detail = |m: Option<&crate::whatif::advise::AdvisedMovement>| {
        m.and_then(|m| movement_detail(scenario, table, m.hip_x_cm, m.trunk_deg, advice.objective))
    };
    (
        detail(advice.movement.as_ref()),
        detail(advice.typical_normal.as_ref()),
    )
}
