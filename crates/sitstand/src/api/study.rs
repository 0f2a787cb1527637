//! `run_study` and what goes with it: loading a scenario, reading back a sensitivity run.

use std::path::Path;

use super::{inputs, Error};
use crate::config::Scenario;
use crate::control::Control;
use crate::muscle::table::MuscleReport;
use crate::sensitivity::results::SavedSensitivity;
use crate::study::StudyResults;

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
    match path {
        Some(p) => Ok(Scenario::from_file(p)?),
        None => Ok(Scenario::paper_default()),
    }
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
