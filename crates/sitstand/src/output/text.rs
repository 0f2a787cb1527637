//! What a shell prints: the same words for the command line, the Python package and the web
//! server. Every abbreviation a printout uses is explained in it ([`GLOSSARY`], [`FINDINGS`]).

use crate::body::BodyModel;
use crate::config::Objective;
use crate::sensitivity::results::SensitivitySummary;
use crate::sensitivity::run::FINDING1_MIN_R_SQUARED;
use crate::study::compare::format_table;
use crate::study::detail::MovementDetail;
use crate::study::results::StudyResults;
use crate::study::stats::Spread;

/// The abbreviations of the printouts.
pub const GLOSSARY: &str = "J1 and J2: the paper's two static-optimisation objectives, the muscle forces that minimise the sum of squared activations Σ (F/F_MAX)² (J1) or of squared stresses Σ (F/PCSA)² (J2). HJCF: hip joint contact force (the paper's Eq. 7, the femoral head on the pelvis). Forces and moments are per leg and divided by body mass; angles at seat-off.";

/// The paper's two findings, as sitstand tests them.
pub const FINDINGS: &str = "Finding 1: the peak HJCF rises linearly with seat-off hip flexion (tested: slope > 0 and R² ≥ 0.5). Finding 2: the movement of least peak HJCF is a normal one (seat-off hip flexion 93 ± 8°).";

/// An objective as printed: "J1 (activations²)".
pub fn objective_name(o: Objective) -> String {
    match o {
        Objective::ActivationSquared => "J1 (activations²)".into(),
        Objective::StressSquared => "J2 (stresses²)".into(),
    }
}

/// `sitstand reproduce`: the paper-vs-sitstand table and, per objective, the findings' numbers.
pub fn study_text(study: &StudyResults) -> String {
    let summary = &study.summary;
    let mut out = format!(
        "sitstand reproduce — Inai et al. 2018, paper vs sitstand\n{}\n{GLOSSARY}\n\n",
        study.scenario.model_line()
    );
    out.push_str(&format_table(&study.comparison));
    for o in summary.objectives.values() {
        out.push_str(&format!(
            "\n{}: {} of {} movements solvable; peak HJCF vs seat-off hip flexion (finding 1): {}\n",
            objective_name(o.objective),
            o.movements_feasible,
            summary.movements_adopted,
            o.fit_peak_hjcf_vs_seat_off_hip
                .map_or("–".into(), |f| format!(
                    "slope {:.3} N/kg per deg, R² {:.3} (n = {})",
                    f.slope_n_per_kg_per_deg, f.r_squared, f.n
                ))
        ));
        if let (Some(min), Some(max)) = (o.min_peak_hjcf, o.max_peak_hjcf) {
            out.push_str(&format!(
                "  least peak HJCF {:.1} N/kg at seat-off hip {:.1}° (hip {} cm behind the ankle, trunk {}°; finding 2: {}); greatest {:.1} N/kg at {:.1}°\n",
                min.peak_hjcf_n_per_kg,
                min.seat_off_hip_deg,
                min.hip_x_cm,
                min.trunk_deg,
                if study.scenario.postures.in_normal_window(min.seat_off_hip_deg, 0.0) {
                    "a normal movement"
                } else {
                    "not a normal movement"
                },
                max.peak_hjcf_n_per_kg,
                max.seat_off_hip_deg
            ));
        }
    }
    out.push_str(&format!("\n{FINDINGS}\n"));
    out
}

/// `sitstand sensitivity`: per objective, the solutions and the spread of the headline numbers.
pub fn sensitivity_text(summary: &SensitivitySummary, model_line: &str) -> String {
    let mut out = format!(
        "sitstand sensitivity — {} random parameter sets (seed {}, {} perturbations, force–length k: {})\n{model_line}\n{GLOSSARY}\nSpreads: median [5th, 95th percentile] over the trials.\n",
        summary.trials,
        summary.seed,
        toml_key(&summary.distribution),
        toml_key(&summary.k_operation)
    );
    for (key, s) in &summary.objectives {
        let name = Objective::ALL
            .into_iter()
            .find(|o| o.key() == key)
            .map_or(key.clone(), objective_name);
        let spread = |x: &Option<Spread>| {
            x.map_or("–".into(), |s| {
                format!("{:.3} [{:.3}, {:.3}]", s.median, s.p05, s.p95)
            })
        };
        out.push_str(&format!(
            "{}: optimal solutions {} of {} ({:.1} %; paper {} of {}); slope {} N/kg per deg; R² {}; normal peak HJCF {} N/kg; finding 1 (slope > 0, R² ≥ {FINDING1_MIN_R_SQUARED}) holds in {:.0} % of trials, finding 2 (least-force movement normal) in {:.0} %\n",
            name,
            s.optimal_solutions,
            s.solutions,
            100.0 * s.optimal_fraction,
            s.paper_optimal_solutions,
            s.paper_solutions,
            spread(&s.slope_n_per_kg_per_deg),
            spread(&s.r_squared),
            spread(&s.normal_mean_peak_hjcf_n_per_kg),
            100.0 * s.finding1_fraction,
            100.0 * s.finding2_fraction,
        ));
    }
    out.push_str(FINDINGS);
    out.push('\n');
    out
}

/// The configuration name of an enum value (as written in TOML).
fn toml_key(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}

/// `sitstand movement`: the seat-off posture, whether the paper's filters adopt it, and the
/// objective's peak contact force or why the movement is not solvable.
pub fn movement_text(detail: &MovementDetail, body: &BodyModel, model_line: &str) -> String {
    let mut out = String::new();
    if let Some(p) = detail.posture {
        if let Some(q) = p.angles {
            out.push_str(&format!(
                "seat-off hip flexion {:.1}°, knee flexion {:.1}°, ankle dorsiflexion {:.1}°; {}{}\n",
                q.hip().to_degrees(),
                q.knee().to_degrees(),
                q.ankle().to_degrees(),
                if p.adopted() {
                    "adopted by the paper's filters".to_string()
                } else {
                    format!(
                        "not adopted by the paper's filters ({})",
                        p.rejections.to_key_string()
                    )
                },
                if detail.normal {
                    ", normal (seat-off hip flexion 93 ± 8°)"
                } else {
                    ""
                }
            ));
        }
    }
    let o = &detail.outcome;
    let name = objective_name(detail.objective);
    if o.feasible {
        out.push_str(&format!(
            "{name}: peak hip joint contact force {:.1} N/kg per leg ({:.2} body weights) at t = {:.2} s after seat-off\n",
            o.peak_hjcf_n / body.mass_kg,
            o.peak_hjcf_n / (body.mass_kg * body.gravity_m_per_s2),
            o.peak_hjcf_time_s
        ));
    } else if let Some(w) = o.worst_shortfall {
        out.push_str(&format!(
            "{name}: not solvable: {} frames infeasible; worst at t = {:.2} s, {} per leg\n",
            o.infeasible_frames,
            w.time_s,
            w.describe()
        ));
    }
    out.push_str(model_line);
    out.push('\n');
    out
}
