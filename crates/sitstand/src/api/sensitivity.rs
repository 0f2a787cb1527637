//! `run_sensitivity`: random parameter sets through the whole study.

use serde::{Deserialize, Serialize};

use super::{inputs, with_trials, Error};
use crate::config::{Scenario, MAX_SEED};
use crate::control::Control;
use crate::muscle::MuscleParameters;
use crate::output::RunId;
use crate::sensitivity::results::SensitivityResults;
use crate::sensitivity::shard::{check_coverage, SensitivityShard, TrialsRange};
use crate::study::PreparedStudy;

/// How many trials, from which seed (`None`: the scenario's `sensitivity.trials` and
/// `sensitivity.seed`).
///
/// ```
/// use sitstand::api::SensitivityRequest;
///
/// let paper = SensitivityRequest::default(); // the scenario's 10 trials, as in the paper
/// let big = SensitivityRequest { trials: Some(1000), ..paper };
/// assert_eq!((big.trials, big.seed), (Some(1000), None));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SensitivityRequest {
    pub trials: Option<u32>,
    pub seed: Option<u64>,
}

/// The sensitivity analysis \[P §Sensitivity analysis\]: `trials` random parameter sets (PCSA,
/// moment arms, force–length ability) through the whole study, every configured objective, with
/// the spread of every headline number and the fraction of trials in which each of the paper's
/// findings holds. Trial `t` draws the same numbers whatever the trial count and the thread count.
/// Progress counts trials; cancellation is checked between chunks of trials.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SensitivityRequest};
///
/// let scenario = Scenario::from_overrides_str(
///     "[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n",
///     "example",
/// )?;
/// let done = std::sync::atomic::AtomicU64::new(0);
/// let progress = |d: u64, _total: u64| done.store(d, std::sync::atomic::Ordering::Relaxed);
/// let r = api::run_sensitivity(
///     &scenario,
///     &SensitivityRequest { trials: Some(2), seed: Some(7) },
///     &Control::default().with_progress(&progress),
/// )?;
/// assert_eq!(r.summary.trials, 2);
/// assert_eq!(r.trials.len(), 2 * 2); // per trial and objective
/// assert_eq!(done.into_inner(), 2);
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_sensitivity(
    scenario: &Scenario,
    request: &SensitivityRequest,
    control: &Control,
) -> Result<SensitivityResults, Error> {
    let scenario = request_scenario(scenario, request)?;
    let table = inputs(&scenario)?;
    let prepared = PreparedStudy::new_controlled(&scenario, &table, control)?;
    let nominal = MuscleParameters::from_scenario(&scenario);
    let run = crate::sensitivity::run::run_controlled(
        &prepared,
        &nominal,
        scenario.sensitivity.trials,
        control,
    )?;
    Ok(SensitivityResults::of(&prepared, &run))
}

/// The scenario with the request's trials and seed.
fn request_scenario(scenario: &Scenario, request: &SensitivityRequest) -> Result<Scenario, Error> {
    let mut scenario = match request.trials {
        Some(n) => with_trials(scenario, n)?,
        None => scenario.clone(),
    };
    if let Some(seed) = request.seed {
        if seed > MAX_SEED {
            return Err(Error::OutOfRange {
                argument: "seed",
                value: seed.to_string(),
                allowed: format!("[0, {MAX_SEED}]"),
            });
        }
        scenario.sensitivity.seed = seed;
    }
    Ok(scenario)
}

/// The trials `range` of the sensitivity run `request` describes (`request.trials` is the
/// whole run's), to be merged with the other shards by [`merge_sensitivity`]: a run split over
/// processes, machines or a cluster's workers. Progress counts the range's trials.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SensitivityRequest, TrialsRange};
///
/// # let small = Scenario::from_overrides_str("[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n", "doc")?;
/// let request = SensitivityRequest { trials: Some(4), seed: None };
/// let shard = api::run_sensitivity_shard(&small, &request, TrialsRange::new(1, 3).unwrap(), &Control::default())?;
/// assert_eq!((shard.trials, shard.records.len()), (4, 2));
/// assert_eq!(shard.records[0].trial, 1);
/// // A range beyond the run is an input error naming the argument.
/// let e = api::run_sensitivity_shard(&small, &request, TrialsRange::new(2, 9).unwrap(), &Control::default())
///     .unwrap_err();
/// assert_eq!(e.argument(), Some("trials_range"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn run_sensitivity_shard(
    scenario: &Scenario,
    request: &SensitivityRequest,
    range: TrialsRange,
    control: &Control,
) -> Result<SensitivityShard, Error> {
    let given = scenario;
    let scenario = request_scenario(scenario, request)?;
    range
        .check(scenario.sensitivity.trials)
        .map_err(|message| Error::Argument {
            argument: "trials_range",
            message,
        })?;
    let table = inputs(&scenario)?;
    let prepared = PreparedStudy::new_controlled(&scenario, &table, control)?;
    let nominal = MuscleParameters::from_scenario(&scenario);
    let run = crate::sensitivity::run::run_shard(&prepared, &nominal, range.as_range(), control)?;
    let mut shard = SensitivityShard::of(&scenario, table.digest(), &run, prepared.movements());
    shard.run =
        serde_json::to_value(sensitivity_run(given, request)).expect("a run identity serialises");
    Ok(shard)
}

/// The run `request` on `scenario` is, as its result folder's manifest names it (the command
/// line's `sitstand sensitivity`; the Python package's `Sensitivity.write`).
pub fn sensitivity_run(scenario: &Scenario, request: &SensitivityRequest) -> RunId {
    RunId::new("sensitivity", scenario, request)
}

/// The result folder of the shard `range` of that run: the run's request with the range.
pub fn sensitivity_shard_run(
    scenario: &Scenario,
    request: &SensitivityRequest,
    range: TrialsRange,
) -> RunId {
    shard_run(&sensitivity_run(scenario, request), range)
}

/// The result folder of the shard `range` of the run `whole` (a sensitivity run or a sweep):
/// the same command and scenario, its request with `trials_range`.
///
/// ```
/// use sitstand::api::{self, Scenario, SensitivityRequest, TrialsRange};
///
/// let s = Scenario::paper_default();
/// let whole = api::sensitivity_run(&s, &SensitivityRequest { trials: Some(200), seed: None });
/// let part = api::shard_run(&whole, TrialsRange::new(25, 50).unwrap());
/// assert_eq!(part.request["trials"], 200);
/// assert_eq!(part.request["trials_range"]["start"], 25);
/// assert!(!part.same_run(&whole));
/// ```
pub fn shard_run(whole: &RunId, range: TrialsRange) -> RunId {
    let mut run = whole.clone();
    let range = serde_json::to_value(range).expect("a range serialises");
    match &mut run.request {
        serde_json::Value::Object(m) => {
            m.insert("trials_range".into(), range);
        }
        other => {
            *other = serde_json::json!({ "request": other.clone(), "trials_range": range });
        }
    }
    run
}

/// The result folder of a computed (or read) shard: [`shard_run`] of the run it names.
pub fn sensitivity_shard_folder_run(shard: &SensitivityShard) -> Result<RunId, Error> {
    Ok(shard_run(&named_run(&shard.run, shard.range)?, shard.range))
}

/// The run merged shards are, for their result folder: the run the shard of trial 0 names (every
/// shard of one run names it; shards of the same scenario made by equivalent requests merge into
/// the run of trial 0's). Error: no shards, or a shard that names no run.
pub fn merged_sensitivity_run(shards: &[SensitivityShard]) -> Result<RunId, Error> {
    let first = shards
        .iter()
        .min_by_key(|s| s.range.start)
        .ok_or_else(|| shard_error("no shards to merge".into()))?;
    named_run(&first.run, first.range)
}

/// The run a shard names.
pub(super) fn named_run(run: &serde_json::Value, range: TrialsRange) -> Result<RunId, Error> {
    serde_json::from_value(run.clone()).map_err(|_| {
        shard_error(format!(
            "the shard of trials {range} does not name its run (written by an older sitstand?)"
        ))
    })
}

pub(super) fn shard_error(message: String) -> Error {
    Error::Argument {
        argument: "shards",
        message,
    }
}

/// The results of a sensitivity run from its shards (any order): exactly what
/// [`run_sensitivity`] gives for the whole run — the files are byte-identical. The shards must
/// be of one run (same scenario, trials, seed, muscle table and sitstand version) and cover its
/// trials without a gap or an overlap; the study is prepared again (deterministically) for the
/// movements' postures.
///
/// ```
/// use sitstand::api::{self, Control, Scenario, SensitivityRequest, TrialsRange};
///
/// # let small = Scenario::from_overrides_str("[postures]\nhip_x_step_cm = 5\ntrunk_step_deg = 5\n", "doc")?;
/// let request = SensitivityRequest { trials: Some(5), seed: Some(3) };
/// let c = Control::default();
/// let shard = |a, b| api::run_sensitivity_shard(&small, &request, TrialsRange::new(a, b).unwrap(), &c);
/// let parts = [shard(3, 5)?, shard(0, 3)?];
/// assert_eq!(api::merge_sensitivity(&parts, &c)?, api::run_sensitivity(&small, &request, &c)?);
/// // A missing shard is named.
/// let e = api::merge_sensitivity(&parts[..1], &c).unwrap_err();
/// assert!(e.to_string().contains("trials 0..3 are in no shard"));
/// # Ok::<(), api::Error>(())
/// ```
pub fn merge_sensitivity(
    shards: &[SensitivityShard],
    control: &Control,
) -> Result<SensitivityResults, Error> {
    let first = shards
        .first()
        .ok_or_else(|| shard_error("no shards to merge".into()))?;
    for s in shards {
        let differs = |what: &str| {
            shard_error(format!(
                "the shard of trials {} is of another run than that of trials {} ({what} differs)",
                s.range, first.range
            ))
        };
        if s.version != first.version {
            return Err(differs("sitstand version"));
        }
        if s.configuration_digest != first.configuration_digest || s.trials != first.trials {
            return Err(differs("scenario"));
        }
        if s.muscle_table_digest != first.muscle_table_digest {
            return Err(differs("muscle table"));
        }
    }
    if first.version != env!("CARGO_PKG_VERSION") {
        return Err(shard_error(format!(
            "the shards were computed by sitstand {}, this is {}",
            first.version,
            env!("CARGO_PKG_VERSION")
        )));
    }
    let mut sorted: Vec<&SensitivityShard> = shards.iter().collect();
    sorted.sort_by_key(|s| s.range.start);
    let ranges: Vec<TrialsRange> = sorted.iter().map(|s| s.range).collect();
    check_coverage(&ranges, first.trials).map_err(shard_error)?;
    let scenario = first.scenario().map_err(shard_error)?;
    let table = inputs(&scenario)?;
    if table.digest() != first.muscle_table_digest {
        return Err(shard_error(format!(
            "the muscle table '{}' is not the one the shards were computed with",
            table.source_name
        )));
    }
    let prepared = PreparedStudy::new_controlled(&scenario, &table, control)?;
    if prepared.movements() != first.movements {
        return Err(shard_error(format!(
            "the shards have {} movements, the study {}",
            first.movements,
            prepared.movements()
        )));
    }
    let runs: Vec<_> = sorted.iter().map(|s| s.run(&scenario)).collect();
    let refs: Vec<_> = runs.iter().collect();
    let run = crate::sensitivity::run::merge(&prepared, first.trials, &refs);
    control.check()?;
    Ok(SensitivityResults::of(&prepared, &run))
}
