//! Shards of a sweep's intervals: the trials `start..stop` of a sweep with `--trials N`, at every
//! point, computed anywhere and merged into exactly the single sweep (the intervals are spreads
//! over the trials' metrics, and trial `t` draws the same parameters in any shard). Every shard
//! also computes the points' nominal values (one study per point, deterministic); the merge
//! checks that they agree and takes them. Written as one JSON file, [`SWEEP_SHARD_JSON`].

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::sweep::{intervals, run_point_trials, SweepPlan, SweepResult};
use crate::control::{Cancelled, Control};
use crate::muscle::table::MuscleTable;
use crate::sensitivity::run::TrialMetrics;
use crate::sensitivity::shard::{check_coverage, TrialsRange};

/// The file a sweep shard is written to (one per output directory).
pub const SWEEP_SHARD_JSON: &str = "sweep_shard.json";

/// What a sweep shard file says it is.
pub const SWEEP_SHARD_FORMAT: &str = "sitstand sweep shard";

/// The trials `range` of a sweep with trials, at every point (`sweep_shard.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepShard {
    /// [`SWEEP_SHARD_FORMAT`].
    pub format: String,
    /// The sitstand version that computed it.
    pub version: String,
    pub muscle_table_digest: String,
    pub range: TrialsRange,
    /// The sweep's nominal values; `trials` is the whole sweep's, no point has intervals yet.
    pub result: SweepResult,
    /// `[point][trial of the range][objective]`.
    pub metrics: Vec<Vec<Vec<TrialMetrics>>>,
    /// The whole sweep as the front door names it in a result folder's manifest (`api::RunId`
    /// as JSON), so that the merged shards are written as the single sweep, manifest included;
    /// `null` until the front door sets it.
    pub run: serde_json::Value,
}

/// Runs the trials `range` of a sweep of `trials` trials at every point of `plan`; progress
/// counts points.
pub fn run_shard(
    plan: &SweepPlan,
    table: &MuscleTable,
    trials: u32,
    range: TrialsRange,
    control: &Control,
) -> Result<SweepShard, Cancelled> {
    let mut points = Vec::with_capacity(plan.points.len());
    let mut metrics = Vec::with_capacity(plan.points.len());
    for (i, p) in plan.points.iter().enumerate() {
        control.check()?;
        let (point, m) = run_point_trials(p, table, Some(range.as_range()), control)?;
        points.push(point);
        metrics.push(m.unwrap_or_default());
        control.report(i as u64 + 1, plan.points.len() as u64);
    }
    Ok(SweepShard {
        format: SWEEP_SHARD_FORMAT.to_string(),
        version: env!("CARGO_PKG_VERSION").to_string(),
        muscle_table_digest: table.digest().to_string(),
        range,
        result: SweepResult {
            parameters: plan.parameters.clone(),
            hip_offset: plan.hip_offset,
            trials: Some(trials),
            seed: plan
                .points
                .first()
                .map_or(0, |p| p.scenario.sensitivity.seed),
            base_configuration_digest: plan.base_digest.clone(),
            preset: plan.preset,
            model: plan.model.clone(),
            // Compared with the literature once merged, with the intervals.
            literature: Vec::new(),
            points,
        },
        metrics,
        run: serde_json::Value::Null,
    })
}

/// The sweep from its shards (any order): exactly the single run's [`SweepResult`]. The shards
/// must be of one sweep (same parameters, base scenario, trials, muscle table, sitstand version
/// and so the same nominal values) and cover its trials without a gap or an overlap.
pub fn merge(shards: &[SweepShard]) -> Result<SweepResult, String> {
    let first = shards.first().ok_or("no shards to merge")?;
    for s in shards {
        let differs = |what: &str| {
            format!(
                "the shard of trials {} is of another sweep than that of trials {} ({what} differs)",
                s.range, first.range
            )
        };
        if s.version != first.version {
            return Err(differs("sitstand version"));
        }
        if s.muscle_table_digest != first.muscle_table_digest {
            return Err(differs("muscle table"));
        }
        if s.result != first.result {
            return Err(differs("the sweep"));
        }
        if s.metrics.len() != s.result.points.len()
            || s.metrics.iter().any(|m| m.len() != s.range.len() as usize)
        {
            return Err(format!(
                "the shard of trials {} does not hold its trials at every point",
                s.range
            ));
        }
    }
    let trials = first
        .result
        .trials
        .ok_or("the shards are of a sweep without trials")?;
    let mut sorted: Vec<&SweepShard> = shards.iter().collect();
    sorted.sort_by_key(|s| s.range.start);
    let ranges: Vec<TrialsRange> = sorted.iter().map(|s| s.range).collect();
    check_coverage(&ranges, trials)?;
    let mut result = first.result.clone();
    for (i, point) in result.points.iter_mut().enumerate() {
        let metrics: Vec<Vec<TrialMetrics>> = sorted
            .iter()
            .flat_map(|s| s.metrics[i].iter().cloned())
            .collect();
        for (o, p) in point.objectives.iter_mut().enumerate() {
            p.intervals = Some(intervals(trials, &metrics, o));
        }
    }
    result.literature = super::sweep::literature::checks(&result.parameters, &result.points);
    Ok(result)
}

impl SweepShard {
    /// The shard as JSON (what [`SWEEP_SHARD_JSON`] holds).
    pub fn to_json(&self) -> Vec<u8> {
        let mut bytes = serde_json::to_vec(self).expect("a shard serialises");
        bytes.push(b'\n');
        bytes
    }

    /// Parses a sweep shard file's text (`name` names it in errors).
    pub fn parse(text: &str, name: &str) -> Result<SweepShard, String> {
        let shard: SweepShard = serde_json::from_str(text)
            .map_err(|e| format!("'{name}' is not a sweep shard: {e}"))?;
        if shard.format != SWEEP_SHARD_FORMAT {
            return Err(format!(
                "'{name}' is not a sweep shard (format '{}')",
                shard.format
            ));
        }
        Ok(shard)
    }

    /// Reads a sweep shard: `path` is the file, or a directory holding [`SWEEP_SHARD_JSON`].
    pub fn read(path: &Path) -> Result<SweepShard, String> {
        let file = if path.is_dir() {
            path.join(SWEEP_SHARD_JSON)
        } else {
            path.to_path_buf()
        };
        let name = file.display().to_string();
        let text = std::fs::read_to_string(&file)
            .map_err(|e| format!("cannot read sweep shard '{name}': {e}"))?;
        SweepShard::parse(&text, &name)
    }
}
