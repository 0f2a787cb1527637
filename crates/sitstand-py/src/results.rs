//! Result handles: the front door's typed results held by Python objects. Each hands out its
//! parts as JSON text (dictionaries), its tables as columns ([`crate::tables`]), its figures as
//! SVG text, writes the command's files through `sitstand_report::files` (the CLI's bytes), and
//! pickles as MessagePack of the results themselves (for Dask and multiprocessing).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyList, PyTuple};
use serde::{de::DeserializeOwned, Serialize};
use sitstand::api::{
    self, AdviceResults, MotionAdviceResults, MovementDetail, MovementResults, OutputSet,
    RecordingResults, RunId, SavedSensitivity, SensitivityResults, SensitivityShard, StudyResults,
    SweepResult, SweepShard,
};
use sitstand_report::files;

use crate::errors;
use crate::scenario::PyScenario;
use crate::tables::columns;

pub fn json<T: Serialize>(value: &T) -> String {
    serde_json::to_string(value).expect("results serialise to JSON")
}

fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    rmp_serde::to_vec_named(value).expect("results serialise to MessagePack")
}

fn decode<T: DeserializeOwned>(bytes: &[u8], what: &str) -> PyResult<T> {
    rmp_serde::from_slice(bytes)
        .map_err(|e| PyValueError::new_err(format!("not a pickled sitstand {what}: {e}")))
}

/// Builds (without the GIL) a file set and writes it as the result folder `dir` of `run`, as
/// the command line does (`sitstand::output`: the folder whole with its `manifest.json`, or as it
/// was; a folder of another run replaced only with `overwrite`). Returns the files written.
fn write(
    py: Python<'_>,
    dir: PathBuf,
    run: RunId,
    overwrite: bool,
    build: impl FnOnce() -> Result<OutputSet, sitstand_report::ReportError> + Send,
) -> PyResult<Vec<String>> {
    let built = py.detach(build).map_err(errors::report)?;
    let manifest = py
        .detach(|| built.write(&dir, &run, overwrite))
        .map_err(errors::output)?;
    let mut paths: Vec<String> = manifest.files.into_iter().map(|f| f.path).collect();
    paths.push(api::MANIFEST.to_string());
    Ok(paths)
}

fn svgs(figs: Vec<sitstand_report::Figure>) -> BTreeMap<String, String> {
    figs.into_iter().map(|f| (f.name, f.svg)).collect()
}

/// `(class, (state,))`: how a handle pickles.
fn reduce<'py, T: pyo3::PyTypeInfo>(
    py: Python<'py>,
    state: Vec<u8>,
) -> PyResult<Bound<'py, PyTuple>> {
    let cls = py.get_type::<T>();
    let restore = cls.getattr("_from_state")?;
    (restore, (PyBytes::new(py, &state),)).into_pyobject(py)
}

fn detail_columns<'py>(py: Python<'py>, d: &MovementDetail) -> PyResult<Bound<'py, PyList>> {
    columns(py, api::frames_table(d))
}

/// Declares a result handle: a frozen Python class holding the front door's results (`inner`)
/// and the run that made them (`run`, as its result folder's manifest names it), pickled as
/// MessagePack of `(inner, run)`, with the methods in braces and, when named:
/// - `write = |r| …`: `.write(dir, overwrite=False)`, the result folder of the files the
///   function builds from the results, for the handle's run;
/// - `with __eq__`: `==` compares the results.
///
/// `shard Name(Type, "what")` declares a shard's handle: the results alone (a shard's folder
/// is named by the shard itself), pickled as MessagePack of them.
macro_rules! handle {
    (
        $(#[$doc:meta])*
        shard $name:ident($inner:ty, $what:literal);
        { $($methods:tt)* }
    ) => {
        handle!(@class $(#[$doc])* $name { pub inner: Arc<$inner>, } { $($methods)* });

        impl Pickled for $name {
            fn state(&self) -> Vec<u8> {
                encode(&*self.inner)
            }
            fn restore(state: &[u8]) -> PyResult<Self> {
                Ok($name { inner: Arc::new(decode(state, $what)?) })
            }
        }
    };
    (
        $(#[$doc:meta])*
        $name:ident($inner:ty, $what:literal) $(, write = $files:expr)? $(, with $eq:ident)?;
        { $($methods:tt)* }
    ) => {
        handle!(@class $(#[$doc])* $name {
            pub inner: Arc<$inner>,
            /// The run, as its result folder's manifest names it.
            pub run: RunId,
        } {
            $($methods)*
            $(
                /// Writes the command's files under `dir` as its result folder.
                #[pyo3(signature = (dir, overwrite=false))]
                fn write(&self, py: Python<'_>, dir: PathBuf, overwrite: bool) -> PyResult<Vec<String>> {
                    let build: fn(&$inner) -> Result<OutputSet, sitstand_report::ReportError> = $files;
                    let r = self.inner.clone();
                    write(py, dir, self.run.clone(), overwrite, move || build(&r))
                }
            )?
            $(
                fn $eq(&self, other: &Self) -> bool {
                    self.inner == other.inner
                }
            )?
        });

        impl Pickled for $name {
            fn state(&self) -> Vec<u8> {
                encode(&(&*self.inner, &self.run))
            }
            fn restore(state: &[u8]) -> PyResult<Self> {
                let (inner, run): ($inner, RunId) = decode(state, $what)?;
                Ok($name { inner: Arc::new(inner), run })
            }
        }
    };
    (@class $(#[$doc:meta])* $name:ident { $($fields:tt)* } { $($methods:tt)* }) => {
        $(#[$doc])*
        #[pyclass(module = "sitstand._native", frozen)]
        pub struct $name {
            $($fields)*
        }

        #[pymethods]
        impl $name {
            $($methods)*
            fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
                reduce::<Self>(py, self.state())
            }
            #[staticmethod]
            fn _from_state(state: &[u8]) -> PyResult<Self> {
                Self::restore(state)
            }
        }
    };
}

/// A handle's pickled state, and the handle from it.
trait Pickled: Sized {
    fn state(&self) -> Vec<u8>;
    fn restore(state: &[u8]) -> PyResult<Self>;
}

/// Frames of an advice's `advised` or `typical` movement (`None` when there is none).
fn advice_frames<'py>(
    py: Python<'py>,
    r: &AdviceResults,
    which: &str,
) -> PyResult<Option<Bound<'py, PyList>>> {
    let d = match which {
        "advised" => &r.advised,
        "typical" => &r.typical,
        _ => {
            return Err(errors::argument(
                "which",
                format!("'{which}'; allowed: advised, typical"),
            ))
        }
    };
    d.as_ref().map(|d| detail_columns(py, d)).transpose()
}

/// An advice's figures as its files hold them (labelled with a preset other than the
/// literature's).
fn advice_figures(py: Python<'_>, r: &AdviceResults) -> BTreeMap<String, String> {
    py.detach(|| svgs(sitstand_report::advice_figures(r)))
}

handle! {
    /// A finished study (`sitstand reproduce`).
    StudyHandle(StudyResults, "study");
    {
        fn summary_json(&self) -> String {
            json(&self.inner.summary)
        }
        fn comparison_json(&self) -> String {
            json(&self.inner.comparison)
        }
        fn body_json(&self) -> String {
            json(&self.inner.body)
        }
        /// `movements.csv` as columns.
        fn movements<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            columns(py, api::movements_table(&self.inner))
        }
        /// The featured movements present (`normal`, `min_hjcf`, `max_hjcf`).
        fn featured_names(&self) -> Vec<&'static str> {
            let f = &self.inner.featured;
            [
                ("normal", &f.normal),
                ("min_hjcf", &f.min_hjcf),
                ("max_hjcf", &f.max_hjcf),
            ]
            .into_iter()
            .filter(|(_, m)| m.is_some())
            .map(|(n, _)| n)
            .collect()
        }
        /// Frames of a featured movement under the study's objective `objective` (index).
        fn featured<'py>(
            &self,
            py: Python<'py>,
            name: &str,
            objective: usize,
        ) -> PyResult<Bound<'py, PyList>> {
            let f = &self.inner.featured;
            let m = match name {
                "normal" => &f.normal,
                "min_hjcf" => &f.min_hjcf,
                "max_hjcf" => &f.max_hjcf,
                _ => {
                    return Err(errors::argument(
                        "name",
                        format!(
                            "'{name}' is not a featured movement; allowed: normal, min_hjcf, max_hjcf"
                        ),
                    ))
                }
            };
            let d = m
                .as_ref()
                .and_then(|m| m.details.get(objective))
                .ok_or_else(|| {
                    errors::argument("name", format!("the study has no '{name}' movement"))
                })?;
            detail_columns(py, d)
        }
        fn objectives(&self) -> Vec<&'static str> {
            self.inner.objectives.iter().map(|o| o.key()).collect()
        }
        fn scenario(&self) -> PyScenario {
            PyScenario {
                inner: self.inner.scenario.clone(),
            }
        }
        /// Every figure of the report, name → SVG (with a sensitivity run's intervals when given).
        #[pyo3(signature = (sensitivity=None))]
        fn figures(
            &self,
            py: Python<'_>,
            sensitivity: Option<&SensitivityHandle>,
        ) -> BTreeMap<String, String> {
            let saved = sensitivity.map(|s| SavedSensitivity::from(&*s.inner));
            let study = self.inner.clone();
            py.detach(|| svgs(sitstand_report::study_figures(&study, saved.as_ref())))
        }
        /// Writes `sitstand reproduce`'s files under `dir`; the intervals of `sensitivity`, or else
        /// (as the command line does) of a sensitivity run of the same study found in `dir`. Returns
        /// (files, warning).
        #[pyo3(signature = (dir, sensitivity=None, overwrite=false))]
        fn write(
            &self,
            py: Python<'_>,
            dir: PathBuf,
            sensitivity: Option<&SensitivityHandle>,
            overwrite: bool,
        ) -> PyResult<(Vec<String>, Option<String>)> {
            let (saved, warning) = match sensitivity {
                Some(s) => (Some(SavedSensitivity::from(&*s.inner)), None),
                None => {
                    let found = api::saved_sensitivity_for(&dir, &self.inner.scenario);
                    (found.sensitivity, found.warning)
                }
            };
            let study = self.inner.clone();
            // As `sitstand reproduce`: a study may be written over a sensitivity run of itself.
            let run = self.run.clone().joining("sensitivity");
            let paths = write(py, dir, run, overwrite, move || {
                files::reproduce(&study, saved.as_ref())
            })?;
            Ok((paths, warning))
        }
    }
}

handle! {
    /// One movement frame by frame (`sitstand movement`); its files are those of the first
    /// objective.
    MovementHandle(MovementResults, "movement"), write = |m| files::movement(m);
    {
        /// `movement.json` of the detail `i` (request order).
        fn info_json(&self, i: usize) -> PyResult<String> {
            let d = self.detail(i)?;
            Ok(json(&api::movement_json(d, self.inner.body.mass_kg, None)))
        }
        fn frames<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyList>> {
            detail_columns(py, self.detail(i)?)
        }
        fn objectives(&self) -> Vec<&'static str> {
            self.inner
                .details
                .iter()
                .map(|d| d.objective.key())
                .collect()
        }
        fn body_json(&self) -> String {
            json(&api::body_json(&self.inner.scenario, &self.inner.body))
        }
        fn figures(&self, py: Python<'_>) -> BTreeMap<String, String> {
            let m = self.inner.clone();
            py.detach(|| svgs(sitstand_report::movement_figures(&m.body, &m.details[..1])))
        }
    }
}

impl MovementHandle {
    fn detail(&self, i: usize) -> PyResult<&MovementDetail> {
        self.inner
            .details
            .get(i)
            .ok_or_else(|| errors::argument("i", format!("{i} is beyond the objectives")))
    }
}

handle! {
    /// A sensitivity run (`sitstand sensitivity`).
    SensitivityHandle(SensitivityResults, "sensitivity run"),
        write = |r| Ok(files::sensitivity(r)), with __eq__;
    {
        fn summary_json(&self) -> String {
            json(&self.inner.summary)
        }
        fn trials<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            columns(py, api::trials_table(&self.inner.trials))
        }
        fn movements<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            columns(py, api::uncertainty_table(&self.inner.movements))
        }
    }
}

handle! {
    /// The trials `start..stop` of a sensitivity run.
    shard SensitivityShardHandle(SensitivityShard, "sensitivity shard");
    {
        #[getter]
        fn range(&self) -> (u32, u32) {
            (self.inner.range.start, self.inner.range.stop)
        }
        #[getter]
        fn trials(&self) -> u32 {
            self.inner.trials
        }
        /// Writes `sensitivity_shard.json` under `dir` (what `sitstand sensitivity --trials-range`
        /// writes).
        #[pyo3(signature = (dir, overwrite=false))]
        fn write(&self, py: Python<'_>, dir: PathBuf, overwrite: bool) -> PyResult<Vec<String>> {
            let run = api::sensitivity_shard_folder_run(&self.inner).map_err(errors::to_py)?;
            let s = self.inner.clone();
            write(py, dir, run, overwrite, move || {
                Ok(files::sensitivity_shard(&s))
            })
        }
        /// Reads a shard file (or a directory holding `sensitivity_shard.json`).
        #[staticmethod]
        fn read(path: PathBuf) -> PyResult<Self> {
            Ok(SensitivityShardHandle {
                inner: Arc::new(
                    SensitivityShard::read(&path).map_err(crate::errors::InputError::new_err)?,
                ),
            })
        }
    }
}

handle! {
    /// A sweep (`sitstand sweep`).
    SweepHandle(SweepResult, "sweep"), write = |r| files::sweep(r), with __eq__;
    {
        fn result_json(&self) -> String {
            json(&*self.inner)
        }
        fn table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            columns(py, api::sweep_table(&self.inner))
        }
        fn figures(&self, py: Python<'_>) -> BTreeMap<String, String> {
            let r = self.inner.clone();
            py.detach(|| svgs(sitstand_report::figures::sweep::sweep_figures(&r)))
        }
    }
}

handle! {
    /// The trials `start..stop` of a sweep with trials.
    shard SweepShardHandle(SweepShard, "sweep shard");
    {
        #[getter]
        fn range(&self) -> (u32, u32) {
            (self.inner.range.start, self.inner.range.stop)
        }
        #[pyo3(signature = (dir, overwrite=false))]
        fn write(&self, py: Python<'_>, dir: PathBuf, overwrite: bool) -> PyResult<Vec<String>> {
            let run = api::sweep_shard_folder_run(&self.inner).map_err(errors::to_py)?;
            let s = self.inner.clone();
            write(py, dir, run, overwrite, move || Ok(files::sweep_shard(&s)))
        }
        #[staticmethod]
        fn read(path: PathBuf) -> PyResult<Self> {
            Ok(SweepShardHandle {
                inner: Arc::new(SweepShard::read(&path).map_err(crate::errors::InputError::new_err)?),
            })
        }
    }
}

handle! {
    /// An advice (`sitstand advise`).
    AdviceHandle(AdviceResults, "advice"), write = |r| files::advise(r);
    {
        fn advice_json(&self) -> String {
            json(&self.inner.advice)
        }
        /// Frames of the `advised` or `typical` movement (`None` when there is none).
        fn frames<'py>(&self, py: Python<'py>, which: &str) -> PyResult<Option<Bound<'py, PyList>>> {
            advice_frames(py, &self.inner, which)
        }
        fn scenario(&self) -> PyScenario {
            PyScenario {
                inner: self.inner.scenario.clone(),
            }
        }
        fn figures(&self, py: Python<'_>) -> BTreeMap<String, String> {
            advice_figures(py, &self.inner)
        }
    }
}

handle! {
    /// An advice for the person of a recording (`sitstand advise --from-motion FILE`): the
    /// advice for their body and the recording's seat, beside each measured rise.
    MotionAdviceHandle(MotionAdviceResults, "advice from a motion"),
        write = |r| files::advise_from_motion(r);
    {
        /// `from_motion.json`: the seat, the advice, each rise beside it, the summary.
        fn motion_advice_json(&self) -> String {
            json(&self.inner.from_motion)
        }
        /// `advice.json`.
        fn advice_json(&self) -> String {
            json(&self.inner.advice.advice)
        }
        /// `from_motion.json`'s rises as columns (one row per rise and leg).
        fn rises<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            columns(py, api::from_motion_rises_table(&self.inner.from_motion))
        }
        fn frames<'py>(&self, py: Python<'py>, which: &str) -> PyResult<Option<Bound<'py, PyList>>> {
            advice_frames(py, &self.inner.advice, which)
        }
        /// The scenario the advice was computed in (the person's body and the recording's seat).
        fn scenario(&self) -> PyScenario {
            PyScenario {
                inner: self.inner.advice.scenario.clone(),
            }
        }
        fn figures(&self, py: Python<'_>) -> BTreeMap<String, String> {
            advice_figures(py, &self.inner.advice)
        }
        fn warnings(&self) -> Vec<String> {
            self.inner.warnings.clone()
        }
    }
}

handle! {
    /// One recording analysed (`sitstand analyze --motion FILE`).
    AnalysisHandle(RecordingResults, "recording analysis");
    {
        /// `recording.json`.
        fn recording_json(&self) -> PyResult<String> {
            self.file("recording.json")
        }
        /// `kinematics.csv` as columns.
        fn kinematics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            crate::tables::columns(py, files::kinematics_table(&self.inner))
        }
        /// `rise_N/movement.json`.
        fn rise_json(&self, rise: usize) -> PyResult<String> {
            self.file(&format!("rise_{rise}/movement.json"))
        }
        /// This recording's rows of `recordings.csv` (one per rise and leg), as columns.
        fn rises<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
            crate::tables::columns(py, files::recording_rows_table(&self.inner))
        }
        /// `(rise, leg)` pairs analysed, in order.
        fn legs(&self) -> Vec<(usize, &'static str)> {
            self.inner
                .analysis
                .rises
                .iter()
                .flat_map(|r| r.legs.iter().map(move |l| (r.index, l.side.key())))
                .collect()
        }
        /// `rise_N/frames_{leg}.csv` as columns.
        fn frames<'py>(&self, py: Python<'py>, rise: usize, leg: &str) -> PyResult<Bound<'py, PyList>> {
            detail_columns(py, self.leg(rise, leg)?)
        }
        fn warnings(&self) -> Vec<String> {
            self.inner.warnings()
        }
        /// The video's summary (side, scale, roll, obliquity, noise, …) as JSON, `None` for a
        /// recording that is not keypoints.
        fn video_json(&self) -> Option<String> {
            self.inner.video.as_ref().map(json)
        }
        /// Each rise's figures (those `write` puts under `rise_N/`), `rise_N/NAME` → SVG text.
        fn figures(&self, py: Python<'_>) -> BTreeMap<String, String> {
            let r = self.inner.clone();
            py.detach(move || {
                let a = &r.analysis;
                a.rises
                    .iter()
                    .flat_map(|rise| {
                        sitstand_report::movement_figures(
                            &a.body,
                            std::slice::from_ref(&rise.legs[0].detail),
                        )
                        .into_iter()
                        .map(move |f| (format!("rise_{}/{}", rise.index, f.name), f.svg))
                    })
                    .collect()
            })
        }
        /// Writes `sitstand analyze --motion FILE`'s files under `dir`.
        #[pyo3(signature = (dir, figures=true, overwrite=false))]
        fn write(
            &self,
            py: Python<'_>,
            dir: PathBuf,
            figures: bool,
            overwrite: bool,
        ) -> PyResult<Vec<String>> {
            let mut run = self.run.clone();
            run.request["figures"] = serde_json::Value::Bool(figures);
            let r = self.inner.clone();
            write(py, dir, run, overwrite, move || files::analyze(&r, figures))
        }
    }
}

impl AnalysisHandle {
    fn files(&self) -> PyResult<OutputSet> {
        files::analyze(&self.inner, false).map_err(errors::report)
    }

    fn file(&self, name: &str) -> PyResult<String> {
        let set = self.files()?;
        let bytes = set
            .get(std::path::Path::new(name))
            .ok_or_else(|| errors::argument("rise", format!("no file '{name}'")))?;
        Ok(String::from_utf8_lossy(bytes).into_owned())
    }

    fn leg(&self, rise: usize, side: &str) -> PyResult<&MovementDetail> {
        let r = self
            .inner
            .analysis
            .rises
            .iter()
            .find(|r| r.index == rise)
            .ok_or_else(|| errors::argument("rise", format!("the recording has no rise {rise}")))?;
        r.legs
            .iter()
            .find(|l| l.side.key() == side)
            .map(|l| &l.detail)
            .ok_or_else(|| errors::argument("leg", format!("rise {rise} has no {side} leg")))
    }
}
