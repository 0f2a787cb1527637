//! `sitstand.Scenario`: every parameter of a study, the embedded default overridden key by key.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString, PyTuple};
use sitstand::api::{self, Scenario};

use crate::errors::{argument, config, to_py};

/// A scenario: every parameter of a study (body, chair, postures, movement, muscles,
/// optimisation, contact, sensitivity, analysis). Immutable: `with_` returns a new scenario.
#[pyclass(name = "Scenario", module = "sitstand", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyScenario {
    pub inner: Scenario,
}

/// Whether a string passed to `from_toml` is TOML text rather than a path: it has a newline, an
/// `=` or a `[`, or is empty.
fn looks_like_toml(s: &str) -> bool {
    s.trim().is_empty() || s.contains('\n') || s.contains('=') || s.trim_start().starts_with('[')
}

#[pymethods]
impl PyScenario {
    /// The paper's study (the embedded default scenario), or it under a named preset
    /// (`"literature"`, the default, or `"paper-calibrated"`: the CLI's `--preset`, labelled as
    /// calibrated in every result and file). An unknown name is an `ArgumentError` naming
    /// `preset` and the allowed names.
    #[staticmethod]
    #[pyo3(signature = (preset=None))]
    fn default(preset: Option<&str>) -> PyResult<Self> {
        let Some(name) = preset else {
            return Ok(PyScenario {
                inner: Scenario::paper_default(),
            });
        };
        let preset = api::Preset::parse(name).ok_or_else(|| {
            let allowed: Vec<&str> = api::Preset::ALL.iter().map(|p| p.key()).collect();
            argument(
                "preset",
                format!("unknown preset {name:?}; allowed: {}", allowed.join(", ")),
            )
        })?;
        Ok(PyScenario {
            inner: api::load_scenario_with_preset(None, Some(preset)).map_err(to_py)?,
        })
    }

    /// The preset the scenario starts from (`"literature"` or `"paper-calibrated"`).
    #[getter]
    fn preset(&self) -> &'static str {
        self.inner.preset.key()
    }

    /// A scenario from a TOML file (a `str` or `os.PathLike` path) or from TOML text (a `str`
    /// with a newline, `=` or `[`): any subset of the default's keys, as `sitstand --config`
    /// reads. Errors (`ConfigError`, a `ValueError`) name the file, the key and what is allowed,
    /// exactly as the command line's.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path_or_str: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = path_or_str.cast::<PyString>().ok().map(|s| s.to_string());
        let inner = match text {
            Some(t) if looks_like_toml(&t) => {
                Scenario::from_overrides_str(&t, "<TOML text>").map_err(config)?
            }
            _ => {
                let os = py.import("os")?;
                let path: String = os.call_method1("fspath", (path_or_str,))?.extract()?;
                api::load_scenario(Some(std::path::Path::new(&path))).map_err(to_py)?
            }
        };
        Ok(PyScenario { inner })
    }

    /// A copy with values replaced by dotted key, e.g.
    /// `s.with_(**{"body.mass_kg": 60, "chair.seat_height_m": 0.45})`; each value of the key's
    /// type (a number, a string, a bool, a list), the whole scenario validated.
    #[pyo3(signature = (**overrides))]
    fn with_(&self, py: Python<'_>, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut s = self.inner.clone();
        let json = py.import("json")?;
        for (k, v) in overrides.into_iter().flat_map(|d| d.iter()) {
            let key: String = k.extract()?;
            s = if v.is_instance_of::<PyBool>() {
                let b: bool = v.extract()?;
                s.with_toml_value(&key, if b { "true" } else { "false" })
            } else if v.is_instance_of::<PyInt>() || v.is_instance_of::<PyFloat>() {
                s.with_number(&key, v.extract::<f64>()?)
            } else {
                let literal: String = json.call_method1("dumps", (&v,))?.extract()?;
                s.with_toml_value(&key, &literal)
            }
            .map_err(config)?;
        }
        Ok(PyScenario { inner: s })
    }

    /// The scenario as TOML text (every key): what `from_toml` (or `sitstand --config`) needs to
    /// give exactly this scenario.
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// The number at a dotted key, e.g. `s.get("body.mass_kg")`.
    fn get(&self, key: &str) -> PyResult<f64> {
        self.inner.number(key).map_err(config)
    }

    /// SHA-256 of the scenario's TOML: identifies the parameters of a run.
    #[getter]
    fn digest(&self) -> String {
        self.inner.digest()
    }

    /// SHA-256 of everything but `[sensitivity]`: identifies the study a sensitivity run perturbs.
    #[getter]
    fn study_digest(&self) -> String {
        self.inner.study_digest()
    }

    fn __repr__(&self) -> String {
        format!("<sitstand.Scenario {}>", &self.inner.digest()[..12])
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let cls = py.get_type::<PyScenario>();
        let restore = cls.getattr("from_toml")?;
        (restore, (self.inner.to_toml_string(),)).into_pyobject(py)
    }
}

/// The scenario of an optional `scenario=` argument (the paper's when `None`).
pub fn or_default(s: Option<&PyScenario>) -> Scenario {
    s.map_or_else(Scenario::paper_default, |s| s.inner.clone())
}
