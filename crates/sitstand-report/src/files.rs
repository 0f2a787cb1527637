//! The complete set of output files of each command, built from its typed results by one function
//! per command — so the command line, the Python package and the web server write the same bytes.
//! A shell calls the front door (`sitstand::api`), passes the results here, and commits the set
//! ([`OutputSet::commit`]: every file complete or none).

use sitstand::api::{
    self, AdviceResults, MotionAdviceResults, MovementResults, OpenSimExport, OutputSet,
    RecordingResults, SavedSensitivity, SensitivityResults, SensitivityShard, StudyResults,
    SweepResult, SweepShard, Table,
};
use sitstand::output::{body_json, frames_csv, movement_json, movements_csv, muscles_json};

pub use crate::recording_files::RiseRow;
use crate::{figure_files, labelled_movement_files, study_files, OutputFile, ReportError};

fn add_all(files: &mut OutputSet, more: Vec<OutputFile>) {
    for f in more {
        files.add(f.path, f.bytes);
    }
}

/// `sitstand reproduce`: `summary.json`, `movements.csv`, `comparison.json`, `body.json`,
/// `muscles.json`, `scenario.toml`, the figures (SVG and PNG) and `report.html`; `sensitivity`,
/// a sensitivity run of the same study, adds its intervals to Figs 5a–b and the report, and its
/// files (`sensitivity.json`, `trials.csv`, `movements_uncertainty.csv`) to the set.
pub fn reproduce(
    results: &StudyResults,
    sensitivity: Option<&SavedSensitivity>,
) -> Result<OutputSet, ReportError> {
    let mut files = OutputSet::new();
    files.add_json("summary.json", &results.summary);
    files.add("movements.csv", movements_csv(results));
    files.add_json("comparison.json", &results.comparison);
    files.add_json("body.json", &body_json(&results.scenario, &results.body));
    files.add_json(
        "muscles.json",
        &muscles_json(
            &results.params,
            &results.contact,
            &results.muscle_table,
            &results.muscle_table_digest,
        ),
    );
    files.add(
        "scenario.toml",
        results.scenario.to_toml_string().into_bytes(),
    );
    add_all(&mut files, study_files(results, sensitivity)?);
    // The sensitivity run whose intervals the figures show belongs to the folder too.
    for (name, bytes) in sensitivity.map_or(&[][..], |s| s.files.as_slice()) {
        files.add(name, bytes.clone());
    }
    Ok(files)
}

/// `sitstand movement`: `frames.csv`, `body.json`, `muscles.json`, `movement.json` and the
/// movement's figures (Figs 4 and 6), for the first requested objective.
pub fn movement(m: &MovementResults) -> Result<OutputSet, ReportError> {
    let detail = m.first();
    let mut files = OutputSet::new();
    files.add("frames.csv", frames_csv(detail));
    files.add_json("body.json", &body_json(&m.scenario, &m.body));
    files.add_json(
        "muscles.json",
        &muscles_json(
            &m.params,
            &m.contact,
            &m.muscle_table,
            &m.muscle_table_digest,
        ),
    );
    let mut json = movement_json(detail, m.body.mass_kg, None);
    if let (false, Some(obj)) = (m.scenario.preset.is_literature(), json.as_object_mut()) {
        obj.insert("preset".into(), serde_json::json!(m.scenario.preset));
        obj.insert("model".into(), serde_json::json!(m.scenario.model_line()));
    }
    files.add_json("movement.json", &json);
    add_all(
        &mut files,
        labelled_movement_files(
            &m.body,
            std::slice::from_ref(detail),
            m.scenario.preset_label(),
        )?,
    );
    Ok(files)
}

/// `sitstand analyze`, one recording (its folder's files, docs/measured.md): `recording.json`,
/// `kinematics.csv`, `body.json`, `muscles.json`, and per rise `rise_K/movement.json`,
/// `rise_K/frames_{right,left}.csv`, `rise_K/residual_*.csv` (with a force file) and, with
/// `figures`, the rise's Figs 4 and 6.
pub fn analyze(results: &RecordingResults, figures: bool) -> Result<OutputSet, ReportError> {
    crate::recording_files::recording_output(results, figures)
}

/// `sitstand analyze FILES_OR_FOLDERS…`: what lies beside the recordings' folders —
/// `recordings.csv` (one row per rise and leg, the rows of [`recording_rows`], and one row per
/// recording that failed, [`RiseRow::failed`]), `recordings.html` and its figures; `warnings` as
/// (recording, warning).
pub fn recordings_page(
    rows: &[RiseRow],
    warnings: &[(String, String)],
) -> Result<OutputSet, ReportError> {
    crate::recordings_page::page(rows, warnings)
}

/// The rows of `recordings.csv` of one recording.
pub fn recording_rows(results: &RecordingResults) -> Vec<RiseRow> {
    crate::recording_files::rows(results)
}

/// The recording's rows of `recordings.csv` as a typed table (one row per rise and leg).
pub fn recording_rows_table(results: &RecordingResults) -> Table {
    RiseRow::table(&recording_rows(results))
}

/// `kinematics.csv` of `sitstand analyze` as a typed table (every frame of the recording).
pub fn kinematics_table(results: &RecordingResults) -> Table {
    crate::recording_files::kinematics_table(&results.analysis)
}

/// `sitstand sensitivity`: `sensitivity.json`, `trials.csv`, `movements_uncertainty.csv`.
pub fn sensitivity(results: &SensitivityResults) -> OutputSet {
    let mut files = OutputSet::new();
    for (name, bytes) in results.files() {
        files.add(name, bytes);
    }
    files
}

/// `sitstand sensitivity --trials-range`: `sensitivity_shard.json` (merged by
/// `sitstand merge-sensitivity` into what [`sensitivity`] writes).
pub fn sensitivity_shard(shard: &SensitivityShard) -> OutputSet {
    let mut files = OutputSet::new();
    files.add(api::SENSITIVITY_SHARD_JSON, shard.to_json());
    files
}

/// `sitstand sweep --trials-range`: `sweep_shard.json` (merged by `sitstand merge-sweep`).
pub fn sweep_shard(shard: &SweepShard) -> OutputSet {
    let mut files = OutputSet::new();
    files.add(api::SWEEP_SHARD_JSON, shard.to_json());
    files
}

/// `sitstand sweep`: `sweep.csv`, `sweep.json` and a figure per swept parameter.
pub fn sweep(results: &SweepResult) -> Result<OutputSet, ReportError> {
    let mut files = OutputSet::new();
    files.add("sweep.csv", sitstand::whatif::output::sweep_csv(results));
    files.add_json("sweep.json", results);
    let label = (!results.preset.is_literature()).then(|| results.preset.label());
    let figures: Vec<crate::figures::Figure> = crate::figures::sweep::sweep_figures(results)
        .into_iter()
        .map(|f| f.labelled(label))
        .collect();
    add_all(&mut files, figure_files(&figures)?);
    Ok(files)
}

/// `sitstand advise`: `advice.json` and the advice figures.
pub fn advise(results: &AdviceResults) -> Result<OutputSet, ReportError> {
    let mut files = OutputSet::new();
    files.add_json("advice.json", &results.advice);
    add_all(&mut files, figure_files(&crate::advice_figures(results))?);
    Ok(files)
}

/// `sitstand advise --from-motion`: what [`advise`] writes for the recording's person and seat,
/// and `from_motion.json` (each rise beside the advice).
pub fn advise_from_motion(results: &MotionAdviceResults) -> Result<OutputSet, ReportError> {
    let mut files = advise(&results.advice)?;
    files.add_json("from_motion.json", &results.from_motion);
    Ok(files)
}

/// `sitstand export-opensim`: `model.osim` (sitstand's body), `motion.mot`,
/// `inverse_dynamics.sto`, `muscle_forces.sto`, `hip_contact_force.sto` and
/// `motion_gait10dof18musc.mot`.
pub fn export_opensim(results: &OpenSimExport) -> Result<OutputSet, ReportError> {
    sitstand::interop::export::opensim_files(
        &results.movement.body,
        results.movement.first(),
        &results.description,
    )
    .map_err(|e| ReportError::Export(e.to_string()))
}
