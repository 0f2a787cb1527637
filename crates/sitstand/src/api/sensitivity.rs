//! `run_sensitivity`: random parameter sets through the whole study.

use serde::Serialize;

use super::{inputs, with_trials, Error};
use crate::config::{Scenario, MAX_SEED};
use crate::control::Control;
use crate::muscle::MuscleParameters;
use crate::sensitivity::results::SensitivityResults;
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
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
