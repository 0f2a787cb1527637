//! Shards of a sensitivity run: the trials `start..stop` of an `N`-trial run, computed anywhere
//! (another process, a cluster node, a Slurm array task) and merged into exactly the single run's
//! results. Trial `t` draws its parameters from its own random stream (see
//! [`super::sampling`]), so a trial computes the same outcome in any shard; the merge folds the
//! per-movement accumulators in trial order, as the single run does, so the percentile
//! estimators — which depend on the order of their inputs — come out identical, bit for bit.
//!
//! A shard is written as one JSON file, [`SHARD_JSON`]; it names the scenario (as TOML), the
//! sitstand version, the muscle table's digest and the range, so that a merge refuses shards of
//! different runs and a range that leaves a gap or overlaps.

use std::ops::Range;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::run::{ShardRun, TrialMetrics, TrialRecord};
use super::sampling::trial;
use crate::config::{Objective, Scenario};
use crate::muscle::MuscleParameters;

/// The file a shard is written to (one per output directory).
pub const SHARD_JSON: &str = "sensitivity_shard.json";

/// What a shard file says it is.
pub const SHARD_FORMAT: &str = "sitstand sensitivity shard";

/// `start..stop`: the trials of a shard (`START..STOP` on the command line).
///
/// ```
/// use sitstand::sensitivity::shard::TrialsRange;
///
/// let r: TrialsRange = "25..50".parse()?;
/// assert_eq!((r.start, r.stop), (25, 50));
/// assert!(r.check(200).is_ok());
/// assert!(r.check(40).unwrap_err().contains("40 trials"));
/// assert!("50..25".parse::<TrialsRange>().is_err());
/// # Ok::<(), String>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TrialsRange {
    pub start: u32,
    pub stop: u32,
}

impl TrialsRange {
    pub fn new(start: u32, stop: u32) -> Result<TrialsRange, String> {
        if start < stop {
            Ok(TrialsRange { start, stop })
        } else {
            Err(format!(
                "{start}..{stop} is empty; expected START..STOP with START < STOP, e.g. 0..25"
            ))
        }
    }

    /// Whether the range lies within a run of `trials` trials (the message says why not).
    pub fn check(&self, trials: u32) -> Result<(), String> {
        if self.stop <= trials {
            Ok(())
        } else {
            Err(format!(
                "{}..{} reaches beyond the run's {trials} trials; allowed: 0 ≤ START < STOP ≤ {trials}",
                self.start, self.stop
            ))
        }
    }

    pub fn as_range(&self) -> Range<u32> {
        self.start..self.stop
    }

    /// Trials in the range.
    pub fn len(&self) -> u32 {
        self.stop - self.start
    }

    pub fn is_empty(&self) -> bool {
        self.start >= self.stop
    }
}

impl std::str::FromStr for TrialsRange {
    type Err = String;
    fn from_str(s: &str) -> Result<TrialsRange, String> {
        let bad = || format!("'{s}' is not START..STOP (e.g. 0..25)");
        let (a, b) = s.split_once("..").ok_or_else(bad)?;
        let start = a.trim().parse().map_err(|_| bad())?;
        let stop = b.trim().parse().map_err(|_| bad())?;
        TrialsRange::new(start, stop)
    }
}

impl std::fmt::Display for TrialsRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}..{}", self.start, self.stop)
    }
}

/// One trial of a shard: its metrics per objective and, per objective and adopted movement, the
/// peak hip contact force (N, per leg) when every frame was solved.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardTrial {
    pub trial: u32,
    pub metrics: Vec<TrialMetrics>,
    pub peak_hjcf_n: Vec<Vec<Option<f64>>>,
}

/// The trials `range` of a sensitivity run of `trials` trials (`sensitivity_shard.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensitivityShard {
    /// [`SHARD_FORMAT`].
    pub format: String,
    /// The sitstand version that computed it (a merge needs one version throughout).
    pub version: String,
    /// The whole run's scenario (`sensitivity.trials` = the run's trials) as TOML.
    pub scenario_toml: String,
    /// [`Scenario::digest`] of that scenario.
    pub configuration_digest: String,
    pub muscle_table_digest: String,
    /// Trials of the whole run.
    pub trials: u32,
    pub range: TrialsRange,
    pub objectives: Vec<Objective>,
    /// Adopted movements of the study.
    pub movements: usize,
    /// One per trial of the range, in order.
    pub records: Vec<ShardTrial>,
    /// The whole run as the front door names it in a result folder's manifest (`api::RunId` as
    /// JSON: the command, the scenario given and the request), so that the merged shards are
    /// written as the single run, manifest included; `null` until the front door sets it.
    pub run: serde_json::Value,
}

impl SensitivityShard {
    /// The shard of a computed range.
    pub fn of(scenario: &Scenario, table_digest: &str, run: &ShardRun, movements: usize) -> Self {
        SensitivityShard {
            format: SHARD_FORMAT.to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            scenario_toml: scenario.to_toml_string(),
            configuration_digest: scenario.digest(),
            muscle_table_digest: table_digest.to_string(),
            trials: scenario.sensitivity.trials,
            range: TrialsRange {
                start: run.range.start,
                stop: run.range.end,
            },
            objectives: run.objectives.clone(),
            movements,
            records: run
                .records
                .iter()
                .zip(&run.peaks_n)
                .map(|(r, peaks)| ShardTrial {
                    trial: r.draw.trial,
                    metrics: r.metrics.clone(),
                    peak_hjcf_n: peaks.clone(),
                })
                .collect(),
            run: serde_json::Value::Null,
        }
    }

    /// The scenario of the run, read back (its digest checked).
    pub fn scenario(&self) -> Result<Scenario, String> {
        let s = Scenario::from_overrides_str(&self.scenario_toml, "the shard's scenario")
            .map_err(|e| e.to_string())?;
        if s.digest() != self.configuration_digest {
            return Err("its scenario does not match its configuration digest".into());
        }
        Ok(s)
    }

    /// The computed range back, the trials' draws rebuilt from the scenario (trial `t` draws the
    /// same numbers wherever it runs).
    pub fn run(&self, scenario: &Scenario) -> ShardRun {
        let nominal = MuscleParameters::from_scenario(scenario);
        ShardRun {
            range: self.range.as_range(),
            objectives: self.objectives.clone(),
            records: self
                .records
                .iter()
                .map(|r| {
                    let (draw, params) = trial(scenario, &nominal, r.trial);
                    TrialRecord {
                        draw,
                        params,
                        metrics: r.metrics.clone(),
                    }
                })
                .collect(),
            peaks_n: self.records.iter().map(|r| r.peak_hjcf_n.clone()).collect(),
        }
    }

    /// The shard as JSON (what [`SHARD_JSON`] holds).
    pub fn to_json(&self) -> Vec<u8> {
        let mut bytes = serde_json::to_vec(self).expect("a shard serialises");
        bytes.push(b'\n');
        bytes
    }

    /// Parses a shard file's text (`name` names it in errors).
    pub fn parse(text: &str, name: &str) -> Result<SensitivityShard, String> {
        let shard: SensitivityShard =
            serde_json::from_str(text).map_err(|e| format!("'{name}' is not a shard: {e}"))?;
        if shard.format != SHARD_FORMAT {
            return Err(format!(
                "'{name}' is not a sensitivity shard (format '{}')",
                shard.format
            ));
        }
        if shard.records.len() != shard.range.len() as usize
            || shard
                .records
                .iter()
                .zip(shard.range.as_range())
                .any(|(r, t)| r.trial != t)
        {
            return Err(format!(
                "'{name}': its trials are not those of its range {}",
                shard.range
            ));
        }
        let (n_obj, n_mov) = (shard.objectives.len(), shard.movements);
        if shard.records.iter().any(|r| {
            r.metrics.len() != n_obj
                || r.peak_hjcf_n.len() != n_obj
                || r.peak_hjcf_n.iter().any(|c| c.len() != n_mov)
        }) {
            return Err(format!(
                "'{name}': a trial does not have {n_obj} objectives × {n_mov} movements"
            ));
        }
        Ok(shard)
    }

    /// Reads a shard: `path` is the file, or a directory holding [`SHARD_JSON`].
    pub fn read(path: &Path) -> Result<SensitivityShard, String> {
        let file = if path.is_dir() {
            path.join(SHARD_JSON)
        } else {
            path.to_path_buf()
        };
        let name = file.display().to_string();
        let text = std::fs::read_to_string(&file)
            .map_err(|e| format!("cannot read shard '{name}': {e}"))?;
        SensitivityShard::parse(&text, &name)
    }
}

/// Checks that `ranges` (sorted by start) cover `0..trials` exactly: no gap, no overlap.
pub fn check_coverage(ranges: &[TrialsRange], trials: u32) -> Result<(), String> {
    let mut next = 0;
    for r in ranges {
        if r.start > next {
            return Err(format!("trials {next}..{} are in no shard", r.start));
        }
        if r.start < next {
            return Err(format!(
                "trials {}..{} are in more than one shard",
                r.start,
                next.min(r.stop)
            ));
        }
        next = r.stop;
    }
    if next != trials {
        return Err(format!("trials {next}..{trials} are in no shard"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(a: u32, b: u32) -> TrialsRange {
        TrialsRange::new(a, b).unwrap()
    }

    #[test]
    fn coverage_names_the_gap_or_the_overlap() {
        assert!(check_coverage(&[r(0, 5), r(5, 10)], 10).is_ok());
        assert_eq!(
            check_coverage(&[r(0, 5), r(6, 10)], 10).unwrap_err(),
            "trials 5..6 are in no shard"
        );
        assert_eq!(
            check_coverage(&[r(0, 5), r(4, 10)], 10).unwrap_err(),
            "trials 4..5 are in more than one shard"
        );
        assert_eq!(
            check_coverage(&[r(0, 5)], 10).unwrap_err(),
            "trials 5..10 are in no shard"
        );
    }

    #[test]
    fn ranges_parse_strictly() {
        assert_eq!("0..25".parse::<TrialsRange>(), Ok(r(0, 25)));
        for bad in ["", "3", "a..b", "5..5", "-1..3", "1...3"] {
            assert!(bad.parse::<TrialsRange>().is_err(), "{bad}");
        }
    }
}
