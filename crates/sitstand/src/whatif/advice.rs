//! What `sitstand advise` answers, as data: the request (one person's constraints and the search
//! settings) and the advice (the movement of least peak hip contact force, a typical normal
//! movement for comparison, what the search did). The search is [`super::advise()`]; the
//! plain-language summary is [`Advice::summary_lines`] ([`super::summary`]).

use serde::{Deserialize, Serialize};

use super::explain::Explanation;
use super::keys::{self, HipOffsetRule};
use super::limits::AdviceLimits;
use crate::config::{ConfigError, Objective, Scenario};
use crate::muscle::Muscle;
use crate::study::stats::{MeanSd, Spread};

/// A set of muscles whose strength is scaled together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrengthGroup {
    Muscle(Muscle),
    /// Gluteus maximus and hamstrings.
    HipExtensors,
    /// Vastus and rectus femoris.
    KneeExtensors,
    /// Soleus and gastrocnemius.
    Plantarflexors,
    /// Every muscle.
    All,
}

impl StrengthGroup {
    /// Names accepted by [`StrengthGroup::parse`].
    pub fn names() -> Vec<&'static str> {
        let mut v = vec!["all", "hip_extensors", "knee_extensors", "plantarflexors"];
        v.extend(Muscle::ALL.iter().map(|m| m.key()));
        v
    }

    pub fn parse(name: &str) -> Option<StrengthGroup> {
        match name {
            "all" => Some(StrengthGroup::All),
            "hip_extensors" => Some(StrengthGroup::HipExtensors),
            "knee_extensors" => Some(StrengthGroup::KneeExtensors),
            "plantarflexors" => Some(StrengthGroup::Plantarflexors),
            _ => Muscle::from_key(name).map(StrengthGroup::Muscle),
        }
    }

    pub fn muscles(self) -> Vec<Muscle> {
        match self {
            StrengthGroup::Muscle(m) => vec![m],
            StrengthGroup::HipExtensors => vec![Muscle::GluteusMaximus, Muscle::Hamstrings],
            StrengthGroup::KneeExtensors => vec![Muscle::Vastus, Muscle::RectusFemoris],
            StrengthGroup::Plantarflexors => vec![Muscle::Soleus, Muscle::Gastrocnemius],
            StrengthGroup::All => Muscle::ALL.to_vec(),
        }
    }
}

/// Random parameter sets behind an advice's interval unless the request says otherwise: enough
/// for its 5th and 95th percentiles to rest on several trials each (about 0.05 s more).
pub const DEFAULT_ADVICE_TRIALS: u32 = 100;

/// One person's constraints and the search settings. `None` keeps the scenario's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdviceRequest {
    pub height_m: Option<f64>,
    pub mass_kg: Option<f64>,
    pub seat_height_m: Option<f64>,
    pub max_hip_flexion_deg: Option<f64>,
    /// Movement time from seat-off to standing, s (`movement.duration_s`).
    pub movement_duration_s: Option<f64>,
    /// Strength scales, applied in order (a later entry overrides an earlier one).
    pub strength: Vec<(StrengthGroup, f64)>,
    pub objective: Objective,
    /// Random parameter sets for the interval of the peak force (`None`: no interval; the
    /// default is [`DEFAULT_ADVICE_TRIALS`]).
    pub trials: Option<u32>,
    /// Steps of the fine search: hip position (cm) and trunk lean (degrees). `None`:
    /// [`DEFAULT_FINE_STEP`], or the scenario grid's step when that is finer
    /// ([`AdviceRequest::fine_steps`]).
    pub fine_step_cm: Option<f64>,
    pub fine_step_deg: Option<f64>,
    /// Evaluate the whole fine lattice instead of refining around the best coarse candidates.
    pub exhaustive: bool,
    pub hip_offset: HipOffsetRule,
}

impl Default for AdviceRequest {
    fn default() -> Self {
        AdviceRequest {
            height_m: None,
            mass_kg: None,
            seat_height_m: None,
            max_hip_flexion_deg: None,
            movement_duration_s: None,
            strength: Vec::new(),
            objective: Objective::ActivationSquared,
            trials: Some(DEFAULT_ADVICE_TRIALS),
            fine_step_cm: None,
            fine_step_deg: None,
            exhaustive: false,
            hip_offset: HipOffsetRule::ScaleWithHeight,
        }
    }
}

/// The fine search's step when none is given (cm and degrees), or the grid's when finer.
pub const DEFAULT_FINE_STEP: f64 = 0.25;
/// The finest fine step, as a fraction of the grid's step (the refinement evaluates up to
/// (2 / fraction + 1)² postures around each of its seeds per round).
pub const FINEST_STEP_FRACTION: f64 = 0.1;

impl AdviceRequest {
    /// The fine search's steps for a grid (cm, degrees): the given ones, or by default
    /// [`DEFAULT_FINE_STEP`] or the grid's own step when that is finer.
    ///
    /// ```
    /// use sitstand::api::{AdviceRequest, Scenario};
    ///
    /// let mut s = Scenario::paper_default();
    /// assert_eq!(AdviceRequest::default().fine_steps(&s.postures), (0.25, 0.25));
    /// s.postures.hip_x_step_cm = 0.1;
    /// assert_eq!(AdviceRequest::default().fine_steps(&s.postures), (0.1, 0.25));
    /// ```
    pub fn fine_steps(&self, grid: &crate::config::PostureConfig) -> (f64, f64) {
        (
            self.fine_step_cm
                .unwrap_or(DEFAULT_FINE_STEP.min(grid.hip_x_step_cm)),
            self.fine_step_deg
                .unwrap_or(DEFAULT_FINE_STEP.min(grid.trunk_step_deg)),
        )
    }

    /// The configuration changes the request makes, as dotted keys.
    pub fn assignments(&self) -> Vec<(String, f64)> {
        let mut a = Vec::new();
        for (key, v) in [
            (keys::BODY_HEIGHT, self.height_m),
            ("body.mass_kg", self.mass_kg),
            (keys::SEAT_HEIGHT, self.seat_height_m),
            ("postures.max_hip_flexion_deg", self.max_hip_flexion_deg),
            ("movement.duration_s", self.movement_duration_s),
        ] {
            if let Some(v) = v {
                a.push((key.to_string(), v));
            }
        }
        for (g, scale) in &self.strength {
            for m in g.muscles() {
                a.push((format!("muscles.{}.strength_scale", m.key()), *scale));
            }
        }
        a
    }

    /// The person's scenario (validated; the hip offset follows the height per `hip_offset`).
    pub fn scenario(&self, base: &Scenario) -> Result<Scenario, ConfigError> {
        keys::apply(base, &self.assignments(), self.hip_offset)
    }
}

/// The inputs as the search used them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Effective {
    pub height_m: f64,
    pub mass_kg: f64,
    pub seat_height_m: f64,
    pub hip_above_seat_m: f64,
    pub seat_off_hip_height_m: f64,
    pub max_hip_flexion_deg: f64,
    pub movement_duration_s: f64,
    pub strength_scale: Vec<(Muscle, f64)>,
}

/// Peak force over the random parameter sets, in N and body weights.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceInterval {
    pub trials: u32,
    pub feasible_trials: u32,
    pub peak_hjcf_n: Option<Spread>,
    pub peak_hjcf_p05_body_weights: Option<f64>,
    pub peak_hjcf_p95_body_weights: Option<f64>,
}

/// One movement as advice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdvisedMovement {
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub seat_off_hip_deg: f64,
    pub seat_off_knee_deg: f64,
    pub seat_off_ankle_deg: f64,
    /// Horizontal distance of the ankle joint in front of the hip joint at seat-off (= x_p).
    pub ankle_in_front_of_hip_cm: f64,
    /// … of the heel (x_p − heel-to-ankle distance; negative = behind the hip).
    pub heel_in_front_of_hip_cm: f64,
    /// Whether the movement meets every constraint (a reference movement may not).
    pub qualifies: bool,
    /// Whether its seat-off posture passes every filter — balance, joint windows, the hip-flexion
    /// limit — whether or not the muscles can perform it.
    pub within_limits: bool,
    pub feasible: bool,
    pub peak_hjcf_n: Option<f64>,
    pub peak_hjcf_n_per_kg: Option<f64>,
    pub peak_hjcf_body_weights: Option<f64>,
    pub peak_hjcf_time_s: Option<f64>,
    pub interval: Option<ForceInterval>,
}

/// What the search did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchStats {
    pub coarse_hip_x_step_cm: f64,
    pub coarse_trunk_step_deg: f64,
    pub coarse_postures: usize,
    pub coarse_adopted: usize,
    pub coarse_qualifying: usize,
    pub fine_hip_x_step_cm: f64,
    pub fine_trunk_step_deg: f64,
    pub exhaustive: bool,
    pub fine_postures_evaluated: usize,
    pub refinement_rounds: usize,
    /// Peak HJCF of the best coarse movement (N), to show what the fine stage gained.
    pub coarse_best_peak_hjcf_n: Option<f64>,
}

/// The answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Advice {
    pub effective: Effective,
    pub objective: Objective,
    pub search: SearchStats,
    /// The movement of least peak HJCF, when one qualifies.
    pub movement: Option<AdvisedMovement>,
    /// A typical normal movement for comparison: among the grid's normal movements (seat-off hip
    /// flexion 93 ± 8°) that pass every filter but possibly the hip-flexion limit and are
    /// solvable with the person's strength, the one of median peak HJCF (the lower median). When
    /// none is solvable, the normal posture nearest 93°, reported as not solvable.
    pub typical_normal: Option<AdvisedMovement>,
    /// Mean (SD) peak HJCF of the qualifying normal movements of the coarse grid, N.
    pub normal_mean_peak_hjcf_n: Option<MeanSd>,
    pub explanation: Option<Explanation>,
    /// What limits the advised movement (when one qualifies): the binding constraints, the
    /// person's limits that do not bind, the model's limits.
    pub limits: Option<AdviceLimits>,
    /// Cautions, e.g. an advised movement the muscles perform in only some of the random
    /// parameter sets.
    pub warnings: Vec<String>,
    /// The plain-language summary, line by line.
    pub summary: Vec<String>,
    /// The scenario's preset (`paper-calibrated` advice is labelled so).
    pub preset: crate::config::Preset,
    /// The model in one line ([`Scenario::model_line`]).
    pub model: String,
    pub configuration_digest: String,
}
