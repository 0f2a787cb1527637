//! The data the report's script needs: every adopted movement's seat-off posture and peaks, and,
//! for the feasible ones, their contact-force and hip-extensor curves at a coarse frame step
//! (recorded by the study while it solved).

use rayon::prelude::*;
use serde_json::{json, Value};
use sitstand::muscle::Muscle;
use sitstand::trajectory::CosineProfile;

use crate::view::StudyView;
use crate::StudyInputs;

fn round(v: f64, decimals: i32) -> Value {
    if !v.is_finite() {
        return Value::Null;
    }
    let f = 10f64.powi(decimals);
    json!((v * f).round() / f)
}

/// The report's data object.
pub fn report_data(inputs: &StudyInputs, view: &StudyView) -> Value {
    let p = inputs.results;
    let mass = p.body.mass_kg;
    let curves = &p.curves;
    let times = &curves.times_s;
    let profile = CosineProfile {
        duration_s: p.scenario.movement.duration_s,
    };
    let objectives: Vec<Value> = view
        .objectives
        .iter()
        .map(|o| json!({"key": o.key(), "symbol": o.symbol(), "label": crate::style::objective_label(*o)}))
        .collect();
    let movements: Vec<Value> = view
        .movements
        .par_iter()
        .map(|m| {
            let curves: Vec<Value> = (0..view.objectives.len())
                .map(|i| {
                    if m.peaks[i].is_none() {
                        return Value::Null;
                    }
                    let Some(c) = &curves.movements[m.k][i] else {
                        return Value::Null;
                    };
                    let v = |xs: &[f64]| -> Vec<Value> {
                        xs.iter().map(|&x| round(x / mass, 1)).collect()
                    };
                    json!([v(&c.hjcf_n), v(&c.gluteus_maximus_n), v(&c.hamstrings_n)])
                })
                .collect();
            let band: Vec<Value> = view
                .objectives
                .iter()
                .map(|&o| {
                    inputs
                        .sensitivity
                        .row(o, m.hip_x_cm, m.trunk_deg)
                        .and_then(|r| r.interval())
                        .map_or(Value::Null, |(lo, hi)| json!([round(lo, 2), round(hi, 2)]))
                })
                .collect();
            json!({
                "k": m.k,
                "x": m.hip_x_cm,
                "trunk": m.trunk_deg,
                "q": m.seat_off_deg.map(|v| round(v, 2)),
                "normal": m.normal,
                "moment": round(m.peak_hip_moment_nm_per_kg, 3),
                "peaks": m.peaks.iter().map(|p| p.map_or(Value::Null, |p| json!([round(p.hjcf_n_per_kg, 2), round(p.hip_extensor_n_per_kg, 2)]))).collect::<Vec<_>>(),
                "band": band,
                "curves": curves,
            })
        })
        .collect();
    let b = &p.body;
    json!({
        "body": {
            "shank_m": b.shank.length_m,
            "thigh_m": b.thigh.length_m,
            "hat_m": b.hat.length_m,
            "ankle_height_m": b.foot.ankle_height_m,
            "heel_x_m": b.foot.heel_x_m,
            "toe_x_m": b.foot.toe_x_m,
        },
        "times_s": times.iter().map(|&t| round(t, 4)).collect::<Vec<_>>(),
        "profile": times.iter().map(|&t| round(profile.at(t).0, 5)).collect::<Vec<_>>(),
        "objectives": objectives,
        "curve_muscles": [Muscle::GluteusMaximus.label(), Muscle::Hamstrings.label()],
        "movements": movements,
    })
}

/// JSON for a `<script type="application/json">` element (no `</` inside).
pub fn script_json(v: &Value) -> String {
    serde_json::to_string(v)
        .expect("report data serialises")
        .replace("</", "<\\/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_json_cannot_close_the_script() {
        let s = script_json(&json!({"a": "</script>"}));
        assert!(!s.contains("</"));
    }
}
