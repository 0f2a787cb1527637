//! `run_sweep`: the whole study at each value of one or two configuration values.

use serde::{Deserialize, Serialize};

use super::{inputs, with_trials, Error};
use crate::config::Scenario;
use crate::control::Control;
use crate::output::RunId;
use crate::sensitivity::shard::TrialsRange;
use crate::whatif::sweep::{self, SweepPlan, SweepResult};
use crate::whatif::sweep_shard::{self, SweepShard};
use crate::whatif::HipOffsetRule;

/// What to sweep.
///
/// ```
/// use sitstand::api::{HipOffsetRule, SweepRequest};
///
/// let mut r = SweepRequest::new(&["body.height_m=1.5:1.9:0.1"]);
/// r.trials = Some(20);
/// r.hip_offset = HipOffsetRule::Fixed; // keep chair.hip_above_seat_m as configured
/// assert_eq!(r.parameters.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRequest {
    /// One or two `NAME=FROM:TO:STEP` (or `NAME=VALUE`), `NAME` any numeric configuration key,
    /// e.g. `chair.seat_height_m=0.35:0.55:0.05`; two give a grid (the first outermost).
    pub parameters: Vec<String>,
    /// Random parameter sets per point (as in the sensitivity analysis), for intervals.
    pub trials: Option<u32>,
    /// How `chair.hip_above_seat_m` follows `body.height_m`.
    pub hip_offset: HipOffsetRule,
}

impl SweepRequest {
    /// A sweep of `parameters` without trials, the hip offset scaling with height.
    pub fn new(parameters: &[&str]) -> SweepRequest {
        SweepRequest {
            parameters: parameters.iter().map(|s| s.to_string()).collect(),
            trials: None,
            hip_offset: HipOffsetRule::ScaleWithHeight,
        }
    }
}

/// The whole study at each point of the sweep (every point's scenario is built and validated
/// before anything runs), summarised by the paper's headline quantities, with intervals over
/// random parameter sets when `trials` is given. Progress counts points; cancellation is checked
/// between points and inside each point's trials.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SweepRequest};
///
/// let base = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n",
///     "example",
/// )?;
/// let r = api::run_sweep(
///     &base,
///     &SweepRequest::new(&["chair.seat_height_m=0.40:0.50:0.05"]),
///     &Control::default(),
/// )?;
/// assert_eq!(r.points.len(), 3);
/// assert_eq!(r.points[2].seat_height_m, 0.5);
/// // A key that is not a configuration value is an input error naming it.
/// let e = api::run_sweep(&base, &SweepRequest::new(&["chair.height=1:2:1"]), &Control::default())
///     .unwrap_err();
/// assert!(e.to_string().contains("chair.height"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_sweep(
    scenario: &Scenario,
    request: &SweepRequest,
    control: &Control,
) -> Result<SweepResult, Error> {
    if let Some(n) = request.trials {
        with_trials(scenario, n)?;
    }
    let plan = SweepPlan::new(scenario, &request.parameters, request.hip_offset)?;
    let table = inputs(scenario)?;
    Ok(sweep::run_controlled(
        &plan,
        &table,
        request.trials,
        control,
    )?)
}

/// The trials `range` of a sweep with `request.trials` trials, at every point, to be merged with
/// the other shards by [`merge_sweep`]. Each shard also computes the points' nominal values.
/// Progress counts points.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SweepRequest, TrialsRange};
///
/// # let small = Scenario::from_overrides_str("[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n", "doc")?;
/// let mut request = SweepRequest::new(&["movement.duration_s=1.5:2:0.5"]);
/// request.trials = Some(3);
/// let c = Control::default();
/// let shard = |a, b| api::run_sweep_shard(&small, &request, TrialsRange::new(a, b).unwrap(), &c);
/// let parts = [shard(0, 2)?, shard(2, 3)?];
/// assert_eq!(api::merge_sweep(&parts)?, api::run_sweep(&small, &request, &c)?);
/// // A sweep without trials has no shards.
/// request.trials = None;
/// let e = api::run_sweep_shard(&small, &request, TrialsRange::new(0, 1).unwrap(), &c).unwrap_err();
/// assert_eq!(e.argument(), Some("trials_range"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_sweep_shard(
    scenario: &Scenario,
    request: &SweepRequest,
    range: TrialsRange,
    control: &Control,
) -> Result<SweepShard, Error> {
    let range_error = |message: String| Error::Argument {
        argument: "trials_range",
        message,
    };
    let trials = request
        .trials
        .ok_or_else(|| range_error("a sweep's shards divide its trials; give trials".into()))?;
    with_trials(scenario, trials)?;
    range.check(trials).map_err(range_error)?;
    let plan = SweepPlan::new(scenario, &request.parameters, request.hip_offset)?;
    let table = inputs(scenario)?;
    let mut shard = sweep_shard::run_shard(&plan, &table, trials, range, control)?;
    shard.run =
        serde_json::to_value(sweep_run(scenario, request)).expect("a run identity serialises");
    Ok(shard)
}

/// The run `request` on `scenario` is, as its result folder's manifest names it (the command
/// line's `sitstand sweep`; the Python package's `Sweep.write`).
pub fn sweep_run(scenario: &Scenario, request: &SweepRequest) -> RunId {
    RunId::new("sweep", scenario, request)
}

/// The result folder of the shard `range` of that sweep: its request with the range.
pub fn sweep_shard_run(scenario: &Scenario, request: &SweepRequest, range: TrialsRange) -> RunId {
    super::sensitivity::shard_run(&sweep_run(scenario, request), range)
}

/// The result folder of a computed (or read) sweep shard.
pub fn sweep_shard_folder_run(shard: &SweepShard) -> Result<RunId, Error> {
    Ok(super::sensitivity::shard_run(
        &super::sensitivity::named_run(&shard.run, shard.range)?,
        shard.range,
    ))
}

/// The run merged sweep shards are, for their result folder: the one the shard of trial 0 names.
pub fn merged_sweep_run(shards: &[SweepShard]) -> Result<RunId, Error> {
    let first = shards
        .iter()
        .min_by_key(|s| s.range.start)
        .ok_or_else(|| super::sensitivity::shard_error("no shards to merge".into()))?;
    super::sensitivity::named_run(&first.run, first.range)
}

/// The sweep from its shards (any order): exactly what [`run_sweep`] gives for the whole sweep
/// (byte-identical files). The shards must be of one sweep and cover its trials without a gap or
/// an overlap.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SweepRequest, TrialsRange};
///
/// # let small = Scenario::from_overrides_str("[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n", "doc")?;
/// let mut request = SweepRequest::new(&["body.mass_kg=70"]);
/// request.trials = Some(2);
/// let shard = api::run_sweep_shard(&small, &request, TrialsRange::new(0, 1).unwrap(), &Control::default())?;
/// let e = api::merge_sweep(&[shard]).unwrap_err();
/// assert!(e.to_string().contains("trials 1..2 are in no shard"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn merge_sweep(shards: &[SweepShard]) -> Result<SweepResult, Error> {
    let first_version = shards.first().map(|s| s.version.clone());
    if let Some(v) = first_version.filter(|v| v != env!("CARGO_PKG_VERSION")) {
        return Err(Error::Argument {
            argument: "shards",
            message: format!(
                "the shards were computed by sitstand {v}, this is {}",
                env!("CARGO_PKG_VERSION")
            ),
        });
    }
    sweep_shard::merge(shards).map_err(|message| Error::Argument {
        argument: "shards",
        message,
    })
}
