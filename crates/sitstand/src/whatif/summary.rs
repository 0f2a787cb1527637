//! The plain-language summary of an [`Advice`]: what to do, what it costs, compared with what.

use super::advice::{Advice, AdvisedMovement};
use super::limits::{MODEL_LIMITS, NO_HIP_LIMIT_DEG};
use crate::config::Objective;

fn force(n: f64, weight_n: f64) -> String {
    format!("{n:.0} N per hip ({:.2} body weights)", n / weight_n)
}

fn interval(m: &AdvisedMovement, weight_n: f64) -> Option<String> {
    let i = m.interval?;
    Some(match i.peak_hjcf_n {
        Some(s) => format!(
            "over {} random model-parameter sets it is solvable in {} and peaks at {:.0}–{:.0} N ({:.2}–{:.2} body weights; 5th–95th percentile of those {})",
            i.trials,
            i.feasible_trials,
            s.p05,
            s.p95,
            s.p05 / weight_n,
            s.p95 / weight_n,
            i.feasible_trials
        ),
        None => format!(
            "over {} random model-parameter sets it is solvable in none",
            i.trials
        ),
    })
}

impl Advice {
    /// The plain-language summary, one line per statement (`weight_n`: the person's body weight,
    /// N, to state forces in body weights).
    pub fn summary_lines(&self, weight_n: f64) -> Vec<String> {
        lines(self, weight_n)
    }
}

fn lines(a: &Advice, weight_n: f64) -> Vec<String> {
    let e = &a.effective;
    let hip_limit = if e.max_hip_flexion_deg >= NO_HIP_LIMIT_DEG {
        "no hip-flexion limit".to_string()
    } else {
        format!("hip flexion up to {}°", e.max_hip_flexion_deg)
    };
    let mut out = vec![format!(
        "Sit-to-stand advice ({}: {}): body {:.2} m, {:.1} kg; seat {:.2} m (hip {:.3} m above the floor at lift-off); {hip_limit}; movement time {} s.",
        a.objective.symbol(),
        objective_words(a.objective),
        e.height_m,
        e.mass_kg,
        e.seat_height_m,
        e.seat_off_hip_height_m,
        e.movement_duration_s
    )];
    let Some(m) = &a.movement else {
        if let Some(x) = &a.explanation {
            out.push(x.message.clone());
        }
        out.push(a.model.clone());
        out.push(MODEL_LIMITS.to_string());
        return out;
    };
    out.push(format!(
        "Feet: at the moment you lift off the seat, have your ankles {:.1} cm in front of your hip joints (heels {:.1} cm {}). Sitting near the front of the seat, your hip joints are then roughly above the seat's front edge, so put your heels about {:.1} cm {} the edge.",
        m.ankle_in_front_of_hip_cm,
        m.heel_in_front_of_hip_cm.abs(),
        if m.heel_in_front_of_hip_cm >= 0.0 { "in front" } else { "behind" },
        m.heel_in_front_of_hip_cm.abs(),
        if m.heel_in_front_of_hip_cm >= 0.0 { "in front of" } else { "behind" },
    ));
    out.push(format!(
        "Lean: lean your trunk {:.1}° forward from upright as you lift off (hip flexed {:.1}°, knee {:.1}°, ankle dorsiflexed {:.1}°), then rise smoothly to standing in about {} s.",
        m.trunk_deg, m.seat_off_hip_deg, m.seat_off_knee_deg, m.seat_off_ankle_deg, e.movement_duration_s
    ));
    if let Some(n) = m.peak_hjcf_n {
        let mut line = format!(
            "Expected peak hip joint contact force: {} at {:.2} s after lift-off",
            force(n, weight_n),
            m.peak_hjcf_time_s.unwrap_or(f64::NAN)
        );
        match interval(m, weight_n) {
            Some(i) => line.push_str(&format!("; {i}")),
            None => line.push_str(" (no interval: no random parameter sets were asked for)"),
        }
        line.push('.');
        out.push(line);
    }
    out.extend(a.warnings.iter().cloned());
    if let Some(l) = &a.limits {
        out.push(l.message.clone());
    }
    if let Some(t) = &a.typical_normal {
        let what = format!(
            "A typical normal movement (lift-off hip flexion {:.1}°: ankles {:.0} cm in front of the hips, trunk {:.0}° forward)",
            t.seat_off_hip_deg, t.ankle_in_front_of_hip_cm, t.trunk_deg
        );
        let limit = if t.within_limits {
            String::new()
        } else {
            " — outside your limits —".into()
        };
        match (t.peak_hjcf_n, m.peak_hjcf_n) {
            (Some(tn), Some(n)) => out.push(format!(
                "{what}{limit} peaks at {}; the advised movement is {:.0} % lower.",
                force(tn, weight_n),
                100.0 * (tn - n) / tn
            )),
            _ => out.push(format!(
                "{what}{limit} is not solvable with the given strength."
            )),
        }
    }
    if let Some(mean) = a.normal_mean_peak_hjcf_n {
        out.push(format!(
            "The {} normal movements within your limits (lift-off hip flexion in the normal window) average {} (SD {:.0} N).",
            mean.n,
            force(mean.mean, weight_n),
            mean.sd
        ));
    }
    if let (Some(c), Some(n)) = (a.search.coarse_best_peak_hjcf_n, m.peak_hjcf_n) {
        if c > n {
            out.push(format!(
                "The finer search ({} cm × {}°) lowered the best grid movement's peak by {:.0} N ({:.1} %).",
                a.search.fine_hip_x_step_cm,
                a.search.fine_trunk_step_deg,
                c - n,
                100.0 * (c - n) / c
            ));
        }
    }
    out.push(a.model.clone());
    out.push(MODEL_LIMITS.to_string());
    out
}

/// What an objective minimises, in words.
pub fn objective_words(o: Objective) -> &'static str {
    match o {
        Objective::ActivationSquared => {
            "muscle forces shared to minimise the sum of squared activations"
        }
        Objective::StressSquared => {
            "muscle forces shared to minimise the sum of squared muscle stresses"
        }
    }
}
