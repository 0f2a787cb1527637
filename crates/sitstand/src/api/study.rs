//! `run_study` and what goes with it: loading a scenario, reading back a sensitivity run.

use std::path::Path;

use serde::Serialize;

use super::{inputs, Error};
use crate::config::{Objective, Preset, Scenario};
use crate::control::Control;
use crate::muscle::table::MuscleReport;
use crate::sensitivity::results::SavedSensitivity;
use crate::study::StudyResults;
use crate::whatif::advise::{AdviceRequest, StrengthGroup};
use crate::whatif::{keys, HipOffsetRule};

/// The scenario: the embedded default (the paper's study), overridden by the TOML file at `path`
/// when given. Errors name the file, the key and what is allowed.
///
/// ```
/// use sitstand::api;
///
/// let s = api::load_scenario(None)?;
/// assert_eq!(s, api::Scenario::paper_default());
/// let e = api::load_scenario(Some(std::path::Path::new("/no/such.toml"))).unwrap_err();
/// assert_eq!(e.kind(), api::ErrorKind::Input);
/// # Ok::<(), api::Error>(())
/// ```
pub fn load_scenario(path: Option<&Path>) -> Result<Scenario, Error> {
    load_scenario_with_preset(path, None)
}

/// [`load_scenario`] starting from a named preset instead of the literature values: the
/// embedded default, then the preset's values, then the file's (a file naming another preset is
/// an input error). Results under [`Preset::PaperCalibrated`] are labelled so in every printout,
/// file and figure.
///
/// ```
/// use sitstand::api::{self, Preset};
///
/// let s = api::load_scenario_with_preset(None, Some(Preset::PaperCalibrated))?;
/// assert_eq!(s.preset, Preset::PaperCalibrated);
/// assert_eq!(s.muscles.force_length.width, 0.8);
/// assert!(s.model_line().contains("PAPER-CALIBRATED"));
/// assert!(s.to_toml_string().starts_with("preset = \"paper-calibrated\""));
/// # Ok::<(), api::Error>(())
/// ```
pub fn load_scenario_with_preset(
    path: Option<&Path>,
    preset: Option<Preset>,
) -> Result<Scenario, Error> {
    Ok(Scenario::load(path, preset)?)
}

/// What is possible but implausible in a scenario (a body-mass index of 60, a specific tension
/// of 5 N/cm², a thigh a third longer than any table's…): warnings to show, not errors. The
/// impossible is refused by every call.
///
/// ```
/// use sitstand::api::{self, Scenario};
///
/// assert!(api::warnings(&Scenario::paper_default()).is_empty());
/// let s = Scenario::paper_default().with_number("body.mass_kg", 200.0)?;
/// let w = api::warnings(&s);
/// assert!(w.iter().all(|w| w.key == "body.mass_kg"), "{w:?}");
/// # Ok::<(), api::ConfigError>(())
/// ```
pub fn warnings(scenario: &Scenario) -> Vec<crate::config::Warning> {
    crate::config::warnings(scenario)
}

/// The paper's whole study for `scenario`: the seat-off grid and its filters, every adopted
/// movement solved under every configured objective, the paper's quantities and the comparison
/// with its numbers, the featured movements frame by frame. Progress counts movements (prepared,
/// then solved); cancellation is checked before each movement.
///
/// ```
/// use sitstand::api::{self, Control, Objective, Scenario};
///
/// let scenario = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 4\ntrunk_step_deg = 4\n[optimisation]\nobjectives = [\"activation_squared\"]\n",
///     "example",
/// )?;
/// let study = api::run_study(&scenario, &Control::default())?;
/// assert_eq!(study.objectives, vec![Objective::ActivationSquared]);
/// assert_eq!(study.movements.len(), study.summary.movements_adopted);
/// // The featured normal movement comes frame by frame.
/// let normal = study.featured.normal.as_ref().expect("a normal movement is solvable");
/// assert_eq!(normal.details[0].frames.len(), study.frames_per_movement);
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_study(scenario: &Scenario, control: &Control) -> Result<StudyResults, Error> {
    let table = inputs(scenario)?;
    Ok(StudyResults::run(scenario, &table, control)?)
}

/// The paper's study under other conditions: a person's body, seat, movement time, strength,
/// the force–length curve's width, the objectives and the seat-off grid's resolution (what the
/// web server's explore page changes). `None` keeps the base scenario's value; the changes are
/// applied as the configuration keys they name, in the order of the fields (strength entries in
/// their order, a later one overriding an earlier one for the same muscle), and the hip-above-seat
/// offset follows the height by `hip_offset` as in `sweep` and `advise` (docs/whatif.md).
///
/// ```
/// use sitstand::api::{self, Control, Objective, Scenario, StrengthGroup, StudyRequest};
///
/// let request = StudyRequest {
///     seat_height_m: Some(0.45),
///     strength: vec![(StrengthGroup::HipExtensors, 0.8)],
///     force_length_width: Some(0.6),
///     objectives: Some(vec![Objective::StressSquared]),
///     grid_step: Some((5.0, 5.0)),
///     ..StudyRequest::default()
/// };
/// let scenario = request.scenario(&Scenario::paper_default())?;
/// assert_eq!(scenario.chair.seat_height_m, 0.45);
/// assert_eq!(scenario.muscles.force_length.width, 0.6);
/// assert_eq!(scenario.muscles.hamstrings.strength_scale, 0.8);
/// let study = api::run_study(&scenario, &Control::default())?;
/// assert_eq!(study.objectives, [Objective::StressSquared]);
/// assert_eq!(study.summary.postures_generated, 9 * 15);
/// // A value out of range is the configuration's error, naming the key.
/// let e = StudyRequest { force_length_width: Some(-1.0), ..StudyRequest::default() }
///     .scenario(&Scenario::paper_default())
///     .unwrap_err();
/// assert!(e.to_string().contains("muscles.force_length.width"), "{e}");
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyRequest {
    pub height_m: Option<f64>,
    pub mass_kg: Option<f64>,
    pub seat_height_m: Option<f64>,
    /// Movement time from seat-off to standing, s.
    pub movement_duration_s: Option<f64>,
    /// Strength scales, applied in order (a later entry overrides an earlier one).
    pub strength: Vec<(StrengthGroup, f64)>,
    /// Width of the Gaussian active force–length curve (`muscles.force_length.width`).
    pub force_length_width: Option<f64>,
    /// The static-optimisation objectives, in order (each at most once).
    pub objectives: Option<Vec<Objective>>,
    /// The seat-off grid's steps: hip position (cm) and trunk lean (degrees).
    pub grid_step: Option<(f64, f64)>,
    pub hip_offset: HipOffsetRule,
}

impl Default for StudyRequest {
    fn default() -> Self {
        StudyRequest {
            height_m: None,
            mass_kg: None,
            seat_height_m: None,
            movement_duration_s: None,
            strength: Vec::new(),
            force_length_width: None,
            objectives: None,
            grid_step: None,
            hip_offset: HipOffsetRule::ScaleWithHeight,
        }
    }
}

impl StudyRequest {
    /// The configuration changes the request makes, as dotted keys (the objectives aside).
    pub fn assignments(&self) -> Vec<(String, f64)> {
        let mut a = AdviceRequest {
            height_m: self.height_m,
            mass_kg: self.mass_kg,
            seat_height_m: self.seat_height_m,
            movement_duration_s: self.movement_duration_s,
            strength: self.strength.clone(),
            ..AdviceRequest::default()
        }
        .assignments();
        if let Some(w) = self.force_length_width {
            a.push(("muscles.force_length.width".into(), w));
        }
        if let Some((cm, deg)) = self.grid_step {
            a.push(("postures.hip_x_step_cm".into(), cm));
            a.push(("postures.trunk_step_deg".into(), deg));
        }
        a
    }

    /// The base scenario with the request applied, validated.
    pub fn scenario(&self, base: &Scenario) -> Result<Scenario, Error> {
        let mut s = keys::apply(base, &self.assignments(), self.hip_offset)?;
        if let Some(o) = &self.objectives {
            s.optimisation.objectives = o.clone();
            crate::config::validate(&s)?;
        }
        Ok(s)
    }
}

/// The muscle table a scenario uses, beside the paper's Table 1 (`sitstand muscles`).
///
/// ```
/// let report = sitstand::api::muscle_report(&sitstand::api::Scenario::paper_default())?;
/// assert!(report.to_string().contains("gluteus"));
/// # Ok::<(), sitstand::api::Error>(())
/// ```
pub fn muscle_report(scenario: &Scenario) -> Result<MuscleReport, Error> {
    Ok(inputs(scenario)?.report())
}

/// What a sensitivity run left in a directory, for a study's report.
///
/// ```
/// use sitstand::api::{self, Scenario};
///
/// let dir = std::env::temp_dir().join(format!("sitstand-doc-lookup-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// std::fs::write(dir.join("sensitivity.json"), "not json").unwrap();
/// let found = api::saved_sensitivity_for(&dir, &Scenario::paper_default());
/// assert!(found.sensitivity.is_none());
/// assert!(found.warning.unwrap().contains("sensitivity.json"));
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensitivityLookup {
    /// Results of a run of the same study (`None`: none, unreadable, or of another study).
    pub sensitivity: Option<SavedSensitivity>,
    /// Why results present in the directory are not used.
    pub warning: Option<String>,
}

/// The sensitivity results in `dir` (`sensitivity.json`, `movements_uncertainty.csv`), when they
/// belong to `study` (same [`Scenario::study_digest`]). Results that cannot be read, or that
/// perturb another study, are left out with a warning: the report is then drawn without a band.
///
/// ```
/// use sitstand::api::{self, Scenario};
///
/// let dir = std::env::temp_dir().join("sitstand-doc-saved-sensitivity-none");
/// let found = api::saved_sensitivity_for(&dir, &Scenario::paper_default());
/// assert!(found.sensitivity.is_none() && found.warning.is_none());
/// ```
pub fn saved_sensitivity_for(dir: &Path, study: &Scenario) -> SensitivityLookup {
    match SavedSensitivity::read(dir) {
        Err(e) => SensitivityLookup {
            sensitivity: None,
            warning: Some(format!("{e}; the figures show no sensitivity band")),
        },
        Ok(s) if s.is_empty() => SensitivityLookup {
            sensitivity: None,
            warning: None,
        },
        Ok(s) => match s.study_digest() {
            Some(d) if d != study.study_digest() => SensitivityLookup {
                sensitivity: None,
                warning: Some(format!(
                    "the sensitivity results in '{}' belong to another study (different parameters); the figures show no sensitivity band",
                    dir.display()
                )),
            },
            _ => SensitivityLookup {
                sensitivity: Some(s),
                warning: None,
            },
        },
    }
}
