//! What limits an advice: the constraints that hold the advised movement where it is, the
//! person's own limits that do not, and the model's limits.
//!
//! A constraint **binds** when relaxing it alone would admit a movement of lower peak hip contact
//! force. The candidates looked at are (a) the coarse grid's postures that this constraint alone
//! rules out and (b) the fine-lattice neighbours of the advised movement (two steps around it,
//! also beyond the scenario's search range) that it alone rules out: the advised movement lies on
//! the edge of the admissible region (docs/whatif.md), and what lies across that edge is what the
//! edge costs. Each such movement is solved with the person's muscles; one ruled out by strength
//! alone (it fits the range and keeps balance, but some frame's moments exceed the muscles) is
//! solved again with every muscle twice as strong and compared with the advised movement solved
//! the same way (a uniform strength factor leaves the J1 and J2 optima unchanged wherever no
//! muscle is at its bound, so the comparison is of like with like).
//!
//! The constraints: the paper's seat-off adoption windows (hip 85–145°, knee 95–120°, ankle
//! 15–45° by default: criteria taken from experiments, not limits of a body), the person's
//! hip-flexion limit, balance (the centre of mass over the feet at every frame), strength, and
//! the search range (the scenario's hip positions and trunk leans). Reach cannot bind a movement
//! of lower force: an unreachable posture has none.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::explain::Constraint;
use super::search::{Candidate, Evaluator, Lattice, Rejecting};
use crate::joint::Joint;
use crate::muscle::{Muscle, MuscleParameters};
use crate::posture::Rejection;

/// The factor every muscle's strength is multiplied by to tell whether strength binds (the
/// messages say "twice as strong").
pub const STRONGER: f64 = 2.0;
/// Fine-lattice steps around the advised movement looked at, in each direction.
pub const NEIGHBOURHOOD_STEPS: i64 = 2;
pub use super::explain::NO_HIP_LIMIT_DEG;

/// The model's limits, said with every advice (docs/whatif.md, "Limits").
pub const MODEL_LIMITS: &str = "Model limits: a 2-D (sagittal) model with both legs alike and no arms; the movement is prescribed — from seat-off, every joint follows a cosine profile to standing in the set time, and nothing before seat-off (the forward lean, the push-off momentum) is modelled; the muscles are a generic model (8 per leg; parameters as the model line says), not measured on you. This is a simulation result, not clinical advice.";

/// A movement of lower peak force that one constraint alone rules out.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExcludedMovement {
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub seat_off_hip_deg: f64,
    /// Its peak HJCF (N, per hip): with the person's muscles, or — when strength rules it out —
    /// with every muscle [`STRONGER`] times as strong.
    pub peak_hjcf_n: f64,
    /// The advised movement's peak under the same muscles (N), for comparison.
    pub advised_peak_hjcf_n: f64,
}

/// A constraint that holds the advice where it is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BindingConstraint {
    pub constraint: Constraint,
    /// The best movement it alone rules out.
    pub excluded: ExcludedMovement,
    /// Plain language: the constraint, its value and what relaxing it would give.
    pub message: String,
}

/// What limits an advice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdviceLimits {
    /// Constraints that bind (relaxing one alone admits a lower-force movement), best first.
    pub binding: Vec<BindingConstraint>,
    /// When nothing binds alone but lower-force movements nearby fail two or more tests: those
    /// tests (each such movement needs all of its own relaxed).
    pub jointly_binding: Vec<Constraint>,
    /// The person's own limits (hip-flexion limit, strength) that do not bind, each with why.
    pub not_binding: Vec<String>,
    /// [`MODEL_LIMITS`].
    pub model: String,
    /// One plain-language paragraph: what binds and what does not.
    pub message: String,
}

/// Every muscle `factor` times as strong.
fn stronger(params: &MuscleParameters, factor: f64) -> MuscleParameters {
    let mut p = params.clone();
    for s in &mut p.strength_scale {
        *s *= factor;
    }
    p
}

/// The constraints a candidate fails (its filters, strength, the search range).
fn failed(c: &Candidate, feasible: bool, in_range: bool) -> Vec<Constraint> {
    let mut v: Vec<Constraint> = Rejection::ALL
        .iter()
        .filter(|&&r| c.rejections.contains(r))
        .map(|&r| Constraint::of(r))
        .collect();
    if c.angles.is_some() && !feasible {
        v.push(Constraint::Strength);
    }
    if !in_range {
        v.push(Constraint::SearchRange);
    }
    v
}

/// What a constraint is, in words, with its value.
pub fn describe(evaluator: &Evaluator, c: Constraint) -> String {
    let p = &evaluator.scenario.postures;
    let window = |j: Joint, name: &str, what: &str| {
        let (lo, hi) = p.window_deg(j);
        format!(
            "the paper's adoption window for seat-off {name} {what} ({lo}–{hi}°, postures.{}_min_deg/_max_deg; a criterion from experiments, not a limit of the body)",
            j.angle_name()
        )
    };
    match c {
        Constraint::Reach => "reach (the legs must reach the seat-off hip height)".into(),
        Constraint::HipWindow => window(Joint::Hip, "hip", "flexion"),
        Constraint::KneeWindow => window(Joint::Knee, "knee", "flexion"),
        Constraint::AnkleWindow => window(Joint::Ankle, "ankle", "dorsiflexion"),
        Constraint::HipFlexionLimit => format!(
            "your hip-flexion limit of {}° (--max-hip-flexion-deg)",
            p.max_hip_flexion_deg
        ),
        Constraint::Balance => {
            "balance (the body's centre of mass must stay over the feet, heel to toe, at every frame)"
                .into()
        }
        Constraint::Strength => strength_words(evaluator),
        Constraint::SearchRange => format!(
            "the search range (hip {}–{} cm behind the ankle, trunk {}–{}° at seat-off: postures.hip_x_min_cm/_max_cm, trunk_min_deg/_max_deg)",
            p.hip_x_min_cm, p.hip_x_max_cm, p.trunk_min_deg, p.trunk_max_deg
        ),
    }
}

/// The person's strength in words: "full strength" or the scaled groups.
fn strength_words(evaluator: &Evaluator) -> String {
    let scaled: Vec<String> = Muscle::ALL
        .iter()
        .filter_map(|&m| {
            let s = evaluator.scenario.muscles.muscle(m).strength_scale;
            (s != 1.0).then(|| format!("{} {:.0} %", m.key().replace('_', " "), 100.0 * s))
        })
        .collect();
    let scales: Vec<f64> = Muscle::ALL
        .iter()
        .map(|&m| evaluator.scenario.muscles.muscle(m).strength_scale)
        .collect();
    if scaled.is_empty() {
        "the muscles' strength (full strength)".into()
    } else if scales.iter().all(|&s| s == scales[0]) {
        format!("your strength (every muscle at {:.0} %)", 100.0 * scales[0])
    } else {
        format!("your strength ({})", scaled.join(", "))
    }
}

/// Whether the person gave a strength other than full.
fn strength_given(evaluator: &Evaluator) -> bool {
    Muscle::ALL
        .iter()
        .any(|&m| evaluator.scenario.muscles.muscle(m).strength_scale != 1.0)
}

struct Look<'a> {
    evaluator: &'a Evaluator<'a>,
    params: &'a MuscleParameters,
    strong: MuscleParameters,
    advised_peak_n: f64,
    advised_strong_peak_n: Option<f64>,
}

impl Look<'_> {
    /// The constraint that alone rules `c` out, with the movement, when it has a lower peak.
    ///
    /// `c` may come from a search that stopped at its first failing filter
    /// ([`Rejecting::UntilFirst`]): its balance, when not yet known, is checked last, and only
    /// for a movement that is lower. Movements are solved against the peak they must beat
    /// ([`Evaluator::solve_below`]), so one that cannot is given up after its first frames; an
    /// adopted candidate's own outcome (solved with the same muscles) is reused.
    fn excluded_alone(
        &self,
        c: &Candidate,
        in_range: bool,
    ) -> Option<(Constraint, ExcludedMovement)> {
        let q = c.angles?;
        let why = failed(c, true, in_range);
        let lower = |peak: f64, advised: f64| peak < advised * (1.0 - 1e-9);
        let (only, peak, advised) = match why.as_slice() {
            // Within every filter and the range: only strength can rule it out.
            [] => {
                let solved = c
                    .outcome
                    .unwrap_or_else(|| self.evaluator.solve(&q, self.params, true));
                if solved.feasible {
                    return None;
                }
                let advised = self.advised_strong_peak_n?;
                let s = self
                    .evaluator
                    .solve_below(&q, &self.strong, advised * (1.0 - 1e-9))?;
                (
                    Constraint::Strength,
                    s.feasible.then_some(s.peak_hjcf_n)?,
                    advised,
                )
            }
            // One test failed: the movement must also be within strength, and lower.
            [only] => {
                let advised = self.advised_peak_n;
                let s = self
                    .evaluator
                    .solve_below(&q, self.params, advised * (1.0 - 1e-9))?;
                (*only, s.feasible.then_some(s.peak_hjcf_n)?, advised)
            }
            _ => return None,
        };
        if !lower(peak, advised) || self.evaluator.complete(c).rejections != c.rejections {
            return None;
        }
        Some((
            only,
            ExcludedMovement {
                hip_x_cm: c.hip_x_cm,
                trunk_deg: c.trunk_deg,
                seat_off_hip_deg: q.hip().to_degrees(),
                peak_hjcf_n: peak,
                advised_peak_hjcf_n: advised,
            },
        ))
    }

    /// Whether `c` has a lower peak than the advised movement once every test it fails is relaxed
    /// (for the tests that bind only together).
    fn lower_if_all_relaxed(&self, c: &Candidate) -> bool {
        let Some(q) = c.angles else { return false };
        let s = self.evaluator.solve(&q, self.params, true);
        if s.feasible {
            return s.peak_hjcf_n < self.advised_peak_n * (1.0 - 1e-9);
        }
        let s = self.evaluator.solve(&q, &self.strong, true);
        s.feasible
            && self
                .advised_strong_peak_n
                .is_some_and(|a| s.peak_hjcf_n < a * (1.0 - 1e-9))
    }
}

/// What limits the advised movement `advised` (a qualifying candidate of `evaluator`'s scenario):
/// `coarse` is the evaluated scenario grid (with every filter, or up to the first failing one:
/// [`Evaluator::complete`] is applied where it matters), `fine` the search lattice.
pub fn advice_limits(
    evaluator: &Evaluator,
    params: &MuscleParameters,
    coarse: &[Candidate],
    fine: &Lattice,
    advised: &Candidate,
) -> AdviceLimits {
    let q = advised.angles.expect("an advised movement is reachable");
    let strong = stronger(params, STRONGER);
    let advised_strong = evaluator.solve(&q, &strong, true);
    let look = Look {
        evaluator,
        params,
        advised_peak_n: advised
            .peak_hjcf_n()
            .expect("an advised movement qualifies"),
        advised_strong_peak_n: advised_strong
            .feasible
            .then_some(advised_strong.peak_hjcf_n),
        strong,
    };
    // (a) the coarse grid's postures one constraint rules out; (b) the advised movement's
    // fine-lattice neighbourhood, beyond the search range too.
    let coarse_out: Vec<&Candidate> = coarse.iter().filter(|c| !c.qualifies()).collect();
    let (ci, cj) = fine.index_of(advised.hip_x_cm, advised.trunk_deg);
    let mut around: Vec<(f64, f64, bool)> = Vec::new();
    for i in ci - NEIGHBOURHOOD_STEPS..=ci + NEIGHBOURHOOD_STEPS {
        for j in cj - NEIGHBOURHOOD_STEPS..=cj + NEIGHBOURHOOD_STEPS {
            if (i, j) != (ci, cj) {
                let (x, t) = fine.at(i, j);
                around.push((x, t, fine.contains(i, j)));
            }
        }
    }
    let near: Vec<(Candidate, bool)> = around
        .par_iter()
        .map(|&(x, t, inside)| (evaluator.posture(x, t, Rejecting::Every), inside))
        .collect();
    let mut found: Vec<(Constraint, ExcludedMovement)> = coarse_out
        .par_iter()
        .filter_map(|c| look.excluded_alone(c, true))
        .chain(
            near.par_iter()
                .filter_map(|(c, inside)| look.excluded_alone(c, *inside)),
        )
        .collect();
    // The lowest excluded movement per constraint, lowest first (ties: grid order).
    found.sort_by(|a, b| {
        a.1.peak_hjcf_n
            .total_cmp(&b.1.peak_hjcf_n)
            .then(a.1.hip_x_cm.total_cmp(&b.1.hip_x_cm))
            .then(a.1.trunk_deg.total_cmp(&b.1.trunk_deg))
    });
    let mut binding: Vec<BindingConstraint> = Vec::new();
    for (c, m) in found {
        if binding.iter().any(|b| b.constraint == c) {
            continue;
        }
        binding.push(BindingConstraint {
            constraint: c,
            excluded: m,
            message: binding_message(evaluator, c, &m),
        });
    }
    let jointly_binding = if binding.is_empty() {
        let mut j: Vec<Constraint> = Vec::new();
        for (c, inside) in &near {
            if look.lower_if_all_relaxed(c) {
                let s = evaluator.solve(&c.angles.expect("solved"), params, true);
                for x in failed(c, s.feasible, *inside) {
                    if !j.contains(&x) {
                        j.push(x);
                    }
                }
            }
        }
        j
    } else {
        Vec::new()
    };
    let not_binding = not_binding(evaluator, &binding, &q);
    let message = message(evaluator, &binding, &jointly_binding, &not_binding);
    AdviceLimits {
        binding,
        jointly_binding,
        not_binding,
        model: MODEL_LIMITS.into(),
        message,
    }
}

fn binding_message(evaluator: &Evaluator, c: Constraint, m: &ExcludedMovement) -> String {
    let what = describe(evaluator, c);
    if c == Constraint::Strength {
        format!(
            "{what}: with every muscle twice as strong, a movement with {:.1}° of hip flexion at lift-off (hip {} cm behind the ankle, trunk {}°) would peak at {:.0} N against the advised movement's {:.0} N with the same muscles",
            m.seat_off_hip_deg, m.hip_x_cm, m.trunk_deg, m.peak_hjcf_n, m.advised_peak_hjcf_n
        )
    } else {
        format!(
            "{what}: relaxing it alone would admit movements of lower force, down to {:.0} N ({:.0} N less) at {:.1}° of hip flexion at lift-off (hip {} cm behind the ankle, trunk {}°)",
            m.peak_hjcf_n,
            m.advised_peak_hjcf_n - m.peak_hjcf_n,
            m.seat_off_hip_deg,
            m.hip_x_cm,
            m.trunk_deg
        )
    }
}

/// The person's own limits that do not bind.
fn not_binding(
    evaluator: &Evaluator,
    binding: &[BindingConstraint],
    q: &crate::joint::JointAngles,
) -> Vec<String> {
    let binds = |c: Constraint| binding.iter().any(|b| b.constraint == c);
    let mut v = Vec::new();
    let limit = evaluator.scenario.postures.max_hip_flexion_deg;
    if limit < NO_HIP_LIMIT_DEG && !binds(Constraint::HipFlexionLimit) {
        v.push(format!(
            "your hip-flexion limit of {limit}° does not bind: the advised movement flexes the hip {:.1}° at lift-off, and no movement of lower force needs more than the limit",
            q.hip().to_degrees()
        ));
    }
    if strength_given(evaluator) && !binds(Constraint::Strength) {
        v.push(format!(
            "{} does not bind: the advised movement is within it, and no movement of lower force is ruled out by it",
            strength_words(evaluator)
        ));
    }
    v
}

fn message(
    evaluator: &Evaluator,
    binding: &[BindingConstraint],
    jointly: &[Constraint],
    not_binding: &[String],
) -> String {
    let mut m = String::from("What limits this advice: ");
    if let Some((first, rest)) = binding.split_first() {
        m.push_str(&first.message);
        for b in rest {
            m.push_str("; also ");
            m.push_str(&b.message);
        }
        m.push('.');
    } else if !jointly.is_empty() {
        let names: Vec<String> = jointly.iter().map(|&c| describe(evaluator, c)).collect();
        m.push_str(&format!(
            "no single constraint; lower-force movements nearby fail several tests at once: {}.",
            names.join("; ")
        ));
    } else {
        m.push_str("no constraint: no movement of lower force was found next to it or on the grid — a minimum of the peak force within the admissible movements.");
    }
    for n in not_binding {
        m.push(' ');
        let mut c = n.chars();
        if let Some(f) = c.next() {
            m.extend(f.to_uppercase());
            m.push_str(c.as_str());
        }
        m.push('.');
    }
    m
}
