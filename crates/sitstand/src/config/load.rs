//! Reading a scenario: the embedded default, overridden key by key by a user file.
//!
//! The user file is merged into the default as TOML values before anything is deserialised, so
//! that every unknown key and every wrongly typed value is reported with its full dotted name.

use std::path::Path;

use sha2::{Digest, Sha256};
use toml::{Table, Value};

use super::error::ConfigError;
use super::preset::Preset;
use super::scenario::Scenario;
use super::validate::validate;

use super::defaults::default_table;
pub use super::defaults::DEFAULT_TOML;

impl Scenario {
    /// The paper's study, from the embedded default.
    pub fn paper_default() -> Scenario {
        Scenario::from_overrides_str("", "<embedded default>")
            .expect("the embedded default scenario is valid (checked by tests)")
    }

    /// Reads a TOML file overriding any subset of the default's keys.
    pub fn from_file(path: &Path) -> Result<Scenario, ConfigError> {
        Scenario::from_file_with(path, None)
    }

    /// [`Scenario::from_file`] over a preset's values.
    pub fn from_file_with(path: &Path, preset: Option<Preset>) -> Result<Scenario, ConfigError> {
        let text =
            crate::input::read_text(path, &crate::input::CONFIG).map_err(|e| ConfigError::Io {
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
        let mut scenario =
            Scenario::from_preset_and_overrides(preset, &text, &path.display().to_string())?;
        // A relative muscle-table path is relative to the configuration file.
        let table = Path::new(&scenario.muscles.table);
        if !scenario.muscles.table.is_empty() && table.is_relative() {
            if let Some(dir) = path.parent() {
                scenario.muscles.table = dir.join(table).display().to_string();
            }
        }
        Ok(scenario)
    }

    /// Parses override text (`source` names it in errors), merges it into the default and
    /// validates the result.
    pub fn from_overrides_str(text: &str, source: &str) -> Result<Scenario, ConfigError> {
        Scenario::from_preset_and_overrides(None, text, source)
    }

    /// The embedded default, then `preset`'s values (or those of the text's own `preset = "…"`
    /// key), then the override text. A preset given both ways must be the same.
    pub fn from_preset_and_overrides(
        preset: Option<Preset>,
        text: &str,
        source: &str,
    ) -> Result<Scenario, ConfigError> {
        let mut merged = default_table();
        let mut overrides: Table =
            text.parse()
                .map_err(|e: toml::de::Error| ConfigError::Parse {
                    source_name: source.to_string(),
                    message: e.to_string(),
                })?;
        let named = match overrides.remove("preset") {
            None => None,
            Some(Value::String(name)) => {
                Some(Preset::parse(&name).ok_or_else(|| ConfigError::Invalid {
                    key: "preset".into(),
                    message: format!("unknown preset '{name}'; allowed: {}", preset_names()),
                })?)
            }
            Some(v) => {
                return Err(ConfigError::TypeMismatch {
                    key: "preset".into(),
                    expected: "a string".into(),
                    found: v.type_str().to_string(),
                })
            }
        };
        let preset = match (preset, named) {
            (Some(a), Some(b)) if a != b => {
                return Err(ConfigError::Invalid {
                    key: "preset".into(),
                    message: format!(
                        "'{source}' names preset '{}' but '{}' was asked for",
                        b.key(),
                        a.key()
                    ),
                })
            }
            (a, b) => a.or(b).unwrap_or_default(),
        };
        let preset_values: Table = preset
            .overrides()
            .parse()
            .expect("preset overrides are valid TOML");
        merge(&mut merged, preset_values, "")?;
        merge(&mut merged, overrides, "")?;
        if !preset.is_literature() {
            merged.insert("preset".into(), Value::String(preset.key().into()));
        }
        Scenario::from_table(merged, source)
    }

    /// [`Scenario::from_file`] (or the embedded default, without a file) under a preset.
    pub fn load(path: Option<&Path>, preset: Option<Preset>) -> Result<Scenario, ConfigError> {
        match path {
            None => Scenario::from_preset_and_overrides(preset, "", "<embedded default>"),
            Some(p) => Scenario::from_file_with(p, preset),
        }
    }

    /// The scenario's preset and force–length curve, in one line for printouts; under
    /// posture-dependent moment arms (a person's recording) it says so too.
    pub fn model_line(&self) -> String {
        let line = self.preset_model_line();
        match self.muscles.moment_arm_model() {
            super::MomentArmModel::Constant => line,
            super::MomentArmModel::Posture => format!(
                "{line} Moment arms: posture-dependent r(θ) fitted to OpenSim (the muscle table's model), not the paper's Table 1 constants (docs/deviations.md)."
            ),
        }
    }

    fn preset_model_line(&self) -> String {
        let width = self.muscles.force_length.width;
        let curve = match self.muscles.force_length.curve {
            super::ForceLengthCurve::Constant => "no force–length effect (f_ce = 1)".to_string(),
            super::ForceLengthCurve::Gaussian => format!("force–length curve width γ = {width}"),
        };
        match self.preset {
            Preset::PaperCalibrated => format!(
                "Model: PAPER-CALIBRATED preset ({curve}, chosen because it reproduces the paper's normal peak contact force — not a published value; the literature default is γ = 0.45, VALIDATION.md §3)."
            ),
            Preset::Literature if width == 0.45 => format!(
                "Model: literature parameters ({curve}, Thelen 2003; --preset paper-calibrated gives the paper-calibrated γ = 0.8)."
            ),
            Preset::Literature => format!("Model: literature parameters with {curve} from the configuration."),
        }
    }

    /// The label results under this scenario carry in figures and reports: `None` for the
    /// literature default, the preset's label otherwise.
    pub fn preset_label(&self) -> Option<&'static str> {
        (!self.preset.is_literature()).then(|| self.preset.label())
    }

    /// Returns a copy with the numeric value at a dotted key (e.g. `movement.duration_s`)
    /// replaced, validated as a whole. Used by sweeps.
    pub fn with_number(&self, key: &str, value: f64) -> Result<Scenario, ConfigError> {
        let mut table = self.to_table();
        let mut parts = key.split('.').peekable();
        let mut here = &mut table;
        loop {
            let part = parts.next().unwrap_or_default();
            let Some(slot) = here.get_mut(part) else {
                return Err(unknown_key(key));
            };
            if parts.peek().is_none() {
                *slot = match slot {
                    Value::Float(_) => Value::Float(value),
                    Value::Integer(_) if value.fract() == 0.0 && value.abs() < 9.0e15 => {
                        Value::Integer(value as i64)
                    }
                    Value::Integer(_) => {
                        return Err(ConfigError::TypeMismatch {
                            key: key.to_string(),
                            expected: "an integer".into(),
                            found: format!("{value}"),
                        })
                    }
                    _ => {
                        return Err(ConfigError::TypeMismatch {
                            key: key.to_string(),
                            expected: format!("{} (not a number)", slot.type_str()),
                            found: format!("{value}"),
                        })
                    }
                };
                break;
            }
            here = match slot {
                Value::Table(t) => t,
                _ => return Err(unknown_key(key)),
            };
        }
        Scenario::from_table(table, &format!("<scenario with {key} = {value}>"))
    }

    /// Returns a copy with the value at a dotted key replaced by `literal`, a TOML value
    /// (`"stress_squared"`, `["activation_squared"]`, `true`, `0.45`) of the key's type, validated
    /// as a whole (numbers may also go through [`Scenario::with_number`]). Used by the Python
    /// package's `Scenario.with_`.
    ///
    /// ```
    /// use sitstand::api::Scenario;
    ///
    /// let s = Scenario::paper_default();
    /// let j2 = s.with_toml_value("optimisation.objectives", r#"["stress_squared"]"#)?;
    /// assert_eq!(j2.optimisation.objectives.len(), 1);
    /// let e = s.with_toml_value("optimisation.objectives", "3").unwrap_err();
    /// assert!(e.to_string().contains("optimisation.objectives"));
    /// assert!(s.with_toml_value("chair.no_such_key", "1").is_err());
    /// # Ok::<(), sitstand::api::ConfigError>(())
    /// ```
    pub fn with_toml_value(&self, key: &str, literal: &str) -> Result<Scenario, ConfigError> {
        let parsed: Table =
            format!("value = {literal}")
                .parse()
                .map_err(|e: toml::de::Error| ConfigError::Parse {
                    source_name: format!("the value of {key}"),
                    message: e.to_string(),
                })?;
        let value = parsed
            .get("value")
            .cloned()
            .unwrap_or(Value::Boolean(false));
        if let Value::Integer(i) = value {
            return self.with_number(key, i as f64);
        }
        if let Value::Float(f) = value {
            return self.with_number(key, f);
        }
        let mut table = self.to_table();
        let mut parts = key.split('.').peekable();
        let mut here = &mut table;
        loop {
            let part = parts.next().unwrap_or_default();
            // A key left out of the serialised scenario at its default (`muscles.moment_arms`,
            // `analyze.coordinate_set`, …) is still a key: the default's value stands in.
            if parts.peek().is_none() && !here.contains_key(part) {
                if let Some(d) = default_value(key) {
                    here.insert(part.to_string(), d);
                }
            }
            let Some(slot) = here.get_mut(part) else {
                return Err(unknown_key(key));
            };
            if parts.peek().is_none() {
                if slot.type_str() != value.type_str() {
                    return Err(ConfigError::TypeMismatch {
                        key: key.to_string(),
                        expected: slot.type_str().to_string(),
                        found: literal.to_string(),
                    });
                }
                *slot = value;
                break;
            }
            here = match slot {
                Value::Table(t) => t,
                _ => return Err(unknown_key(key)),
            };
        }
        Scenario::from_table(table, &format!("<scenario with {key} = {literal}>"))
    }

    /// Reads the numeric value at a dotted key.
    pub fn number(&self, key: &str) -> Result<f64, ConfigError> {
        let table = self.to_table();
        let mut value: Option<&Value> = None;
        let mut here = &table;
        for part in key.split('.') {
            let v = here.get(part).ok_or_else(|| unknown_key(key))?;
            value = Some(v);
            if let Value::Table(t) = v {
                here = t;
            }
        }
        match value {
            Some(Value::Float(f)) => Ok(*f),
            Some(Value::Integer(i)) => Ok(*i as f64),
            _ => Err(ConfigError::TypeMismatch {
                key: key.to_string(),
                expected: "a number".into(),
                found: "a non-numeric value".into(),
            }),
        }
    }

    /// The scenario as TOML text (every key, no comments): what `--config` would need to give
    /// exactly this scenario.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a scenario always serialises to TOML")
    }

    /// SHA-256 of [`Scenario::to_toml_string`], hex: identifies the parameters of a run.
    pub fn digest(&self) -> String {
        let mut h = Sha256::new();
        h.update(self.to_toml_string().as_bytes());
        format!("{:x}", h.finalize())
    }

    /// SHA-256 of everything but the `[sensitivity]` table: identifies the study a sensitivity
    /// run perturbed, whatever its number of trials or seed.
    pub fn study_digest(&self) -> String {
        let mut s = self.clone();
        s.sensitivity = Scenario::paper_default().sensitivity;
        s.digest()
    }

    fn to_table(&self) -> Table {
        Table::try_from(self).expect("a scenario always serialises to a TOML table")
    }

    fn from_table(table: Table, source: &str) -> Result<Scenario, ConfigError> {
        let scenario: Scenario = Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Parse {
                source_name: source.to_string(),
                message: e.to_string(),
            })?;
        validate(&scenario)?;
        Ok(scenario)
    }
}

fn preset_names() -> String {
    Preset::ALL.map(|p| p.key()).join(", ")
}

fn unknown_key(key: &str) -> ConfigError {
    let (parent, _) = key.rsplit_once('.').unwrap_or(("", key));
    let mut allowed = Vec::new();
    let table = default_table();
    let mut here = Some(&table);
    if !parent.is_empty() {
        for part in parent.split('.') {
            here = here.and_then(|t| t.get(part)).and_then(Value::as_table);
        }
    }
    if let Some(t) = here {
        allowed = t.keys().cloned().collect();
    }
    ConfigError::UnknownKey {
        key: key.to_string(),
        allowed,
    }
}

/// Merges `overrides` into `base`: tables recursively, other values replaced. Every key must exist
/// in `base` with the same type (an integer is accepted where a float is expected).
fn merge(base: &mut Table, overrides: Table, prefix: &str) -> Result<(), ConfigError> {
    for (k, v) in overrides {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        let Some(slot) = base.get_mut(&k) else {
            return Err(ConfigError::UnknownKey {
                key,
                allowed: base.keys().cloned().collect(),
            });
        };
        match (slot, v) {
            (Value::Table(b), Value::Table(o)) => merge(b, o, &key)?,
            (slot @ Value::Float(_), Value::Integer(i)) => *slot = Value::Float(i as f64),
            (slot, v) if std::mem::discriminant(slot) == std::mem::discriminant(&v) => {
                *slot = v;
            }
            (slot, v) => {
                return Err(ConfigError::TypeMismatch {
                    key,
                    expected: slot.type_str().to_string(),
                    found: v.type_str().to_string(),
                })
            }
        }
    }
    Ok(())
}

/// The embedded default's value at a dotted key, if it has one.
fn default_value(key: &str) -> Option<Value> {
    let table = super::defaults::default_table();
    let mut here = &table;
    let mut parts = key.split('.').peekable();
    while let Some(part) = parts.next() {
        let v = here.get(part)?;
        if parts.peek().is_none() {
            return Some(v.clone());
        }
        here = v.as_table()?;
    }
    None
}
