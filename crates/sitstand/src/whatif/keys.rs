//! Which configuration values a what-if study may change, and how a change is applied.
//!
//! Every numeric key of the scenario (a float or an integer in the TOML) can be set; the
//! scenario is validated as a whole after each change, so a value out of range is the
//! configuration's own error, naming the key and its allowed range.
//!
//! Seat height and the seat-off hip height: the hip joint at seat-off is
//! `y_hip = chair.seat_height_m + chair.hip_above_seat_m` (0.40 + 0.113 = 0.513 m in the paper,
//! after Yoshioka et al. 2007). A seat-height change moves the hip by the same amount; the offset
//! (the distance from the seat surface to the hip-joint centre of a seated person: ischial
//! tuberosity to hip centre, plus compressed soft tissue) belongs to the body, not the chair.
//! sitstand's choice \[I\]: the offset scales with body height like every other length of the body
//! model (all are fractions of height), `hip_above_seat' = hip_above_seat · H' / H`, whenever a
//! what-if study changes `body.height_m` and does not set the offset itself
//! ([`HipOffsetRule::ScaleWithHeight`], the default). It does not scale with body mass (soft
//! tissue thickness is not modelled). [`HipOffsetRule::Fixed`] holds it constant.

use serde::{Deserialize, Serialize};
use toml::Value;

use crate::config::{ConfigError, Scenario};

/// Dotted key of the body height.
pub const BODY_HEIGHT: &str = "body.height_m";
/// Dotted key of the seat height.
pub const SEAT_HEIGHT: &str = "chair.seat_height_m";
/// Dotted key of the seat-surface-to-hip-joint offset.
pub const HIP_ABOVE_SEAT: &str = "chair.hip_above_seat_m";

/// How the hip-above-seat offset follows a change of body height.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HipOffsetRule {
    /// `hip_above_seat' = hip_above_seat · H' / H` (H = the base scenario's height).
    ScaleWithHeight,
    /// The offset stays at the base scenario's value.
    Fixed,
}

/// Every numeric key of a scenario, dotted (`movement.duration_s`), sorted.
pub fn numeric_keys(scenario: &Scenario) -> Vec<String> {
    let table = toml::Table::try_from(scenario).expect("a scenario serialises to a TOML table");
    let mut out = Vec::new();
    collect(&table, "", &mut out);
    out.sort();
    out
}

fn collect(table: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(t) => collect(t, &key, out),
            Value::Float(_) | Value::Integer(_) => out.push(key),
            _ => {}
        }
    }
}

/// Up to `n` keys of `allowed` nearest to a misspelt `key`, nearest first: by the normalised
/// Damerau–Levenshtein similarity of the whole dotted key and of its last part (the better of the
/// two; `strsim`), keys below 0.5 dropped. A key whose last part is exactly the given last part
/// comes first (`seat_height_m` → `chair.seat_height_m`).
pub fn nearest(key: &str, allowed: &[String], n: usize) -> Vec<String> {
    let last = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
    let given_last = last(key);
    let mut scored: Vec<(f64, &String)> = allowed
        .iter()
        .map(|k| {
            let exact_last = !given_last.is_empty() && last(k) == given_last;
            let whole = strsim::normalized_damerau_levenshtein(key, k);
            let tail = strsim::normalized_damerau_levenshtein(&given_last, &last(k));
            let score = if exact_last { 2.0 } else { whole.max(tail) };
            (score, k)
        })
        .filter(|(s, _)| *s >= 0.5)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(b.1)));
    scored.into_iter().take(n).map(|(_, k)| k.clone()).collect()
}

/// A swept key as an axis label, in words with its unit: `chair.seat_height_m` → "seat height
/// (m)". Known keys have their own words; any other is read from its parts (section, name, the
/// unit suffix: `_m`, `_cm`, `_deg`, `_s`, `_kg`, `_hz`, `_n_per_cm2`, …) with the key after it.
pub fn label(key: &str) -> String {
    let known = match key {
        SEAT_HEIGHT => Some("seat height (m)"),
        HIP_ABOVE_SEAT => Some("hip-joint height above the seat (m)"),
        BODY_HEIGHT => Some("body height (m)"),
        "body.mass_kg" => Some("body mass (kg)"),
        "movement.duration_s" => Some("movement time, seat-off to standing (s)"),
        "postures.max_hip_flexion_deg" => Some("hip-flexion limit (deg)"),
        "postures.hip_x_step_cm" => Some("grid step of the hip position (cm)"),
        "postures.trunk_step_deg" => Some("grid step of the trunk lean (deg)"),
        "muscles.force_length.width" => Some("force–length curve width γ"),
        _ => None,
    };
    if let Some(k) = known {
        return k.to_string();
    }
    let parts: Vec<&str> = key.split('.').collect();
    let name = parts.last().copied().unwrap_or(key);
    let units: [(&str, &str); 12] = [
        ("_n_per_cm2", "N/cm²"),
        ("_m_per_s2", "m/s²"),
        ("_per_s", "1/s"),
        ("_deg", "deg"),
        ("_cm2", "cm²"),
        ("_cm", "cm"),
        ("_kg", "kg"),
        ("_hz", "Hz"),
        ("_mm", "mm"),
        ("_m", "m"),
        ("_s", "s"),
        ("_n", "N"),
    ];
    let (stem, unit) = units
        .iter()
        .find_map(|(suffix, unit)| name.strip_suffix(suffix).map(|s| (s, Some(*unit))))
        .unwrap_or((name, None));
    let mut words = stem.replace('_', " ");
    if parts.len() >= 3 && parts[0] == "muscles" {
        words = format!("{} {words}", parts[1].replace('_', " "));
    }
    match unit {
        Some(u) => format!("{words} ({u}; {key})"),
        None => format!("{words} ({key})"),
    }
}

/// The base scenario with each `(key, value)` applied in order (validated after each), and the
/// hip offset adjusted by `rule` when the height changes and the offset is not itself assigned.
pub fn apply(
    base: &Scenario,
    assignments: &[(String, f64)],
    rule: HipOffsetRule,
) -> Result<Scenario, ConfigError> {
    let mut s = base.clone();
    for (key, value) in assignments {
        s = s.with_number(key, *value)?;
    }
    let sets = |k: &str| assignments.iter().any(|(key, _)| key == k);
    if rule == HipOffsetRule::ScaleWithHeight && sets(BODY_HEIGHT) && !sets(HIP_ABOVE_SEAT) {
        let offset = base.chair.hip_above_seat_m * s.body.height_m / base.body.height_m;
        s = s.with_number(HIP_ABOVE_SEAT, offset)?;
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn numeric_keys_cover_the_whatif_parameters_and_nothing_textual() {
        let keys = numeric_keys(&Scenario::paper_default());
        for k in [
            SEAT_HEIGHT,
            HIP_ABOVE_SEAT,
            BODY_HEIGHT,
            "body.mass_kg",
            "movement.duration_s",
            "muscles.gluteus_maximus.strength_scale",
            "postures.max_hip_flexion_deg",
            "postures.hip_x_step_cm",
            "postures.trunk_step_deg",
            "sensitivity.trials",
        ] {
            assert!(keys.iter().any(|x| x == k), "{k} missing");
        }
        assert!(!keys
            .iter()
            .any(|k| k == "muscles.table" || k == "anthropometry.name"));
        assert!(!keys
            .iter()
            .any(|k| k.starts_with("optimisation.objectives")));
    }

    #[test]
    fn a_height_change_scales_the_hip_offset_unless_fixed_or_assigned() {
        let base = Scenario::paper_default();
        let h = vec![(BODY_HEIGHT.to_string(), 1.566)];
        let s = apply(&base, &h, HipOffsetRule::ScaleWithHeight).unwrap();
        assert_relative_eq!(s.chair.hip_above_seat_m, 0.113 * 0.9, epsilon = 1e-12);
        let s = apply(&base, &h, HipOffsetRule::Fixed).unwrap();
        assert_eq!(s.chair.hip_above_seat_m, 0.113);
        let both = vec![
            (BODY_HEIGHT.to_string(), 1.566),
            (HIP_ABOVE_SEAT.to_string(), 0.12),
        ];
        let s = apply(&base, &both, HipOffsetRule::ScaleWithHeight).unwrap();
        assert_eq!(s.chair.hip_above_seat_m, 0.12);
    }

    #[test]
    fn seat_height_moves_the_seat_off_hip_by_the_same_amount() {
        let base = Scenario::paper_default();
        let s = apply(
            &base,
            &[(SEAT_HEIGHT.to_string(), 0.5)],
            HipOffsetRule::ScaleWithHeight,
        )
        .unwrap();
        assert_relative_eq!(s.chair.seat_off_hip_height_m(), 0.613, epsilon = 1e-12);
    }

    #[test]
    fn misspelt_keys_get_the_nearest_keys() {
        let keys = numeric_keys(&Scenario::paper_default());
        assert_eq!(nearest("chair.seat_hight_m", &keys, 3)[0], SEAT_HEIGHT);
        assert_eq!(nearest("seat_height_m", &keys, 3)[0], SEAT_HEIGHT);
        assert_eq!(
            nearest("movement.duraton_s", &keys, 3)[0],
            "movement.duration_s"
        );
        assert_eq!(
            nearest("muscles.gluteus_maximus.strenght_scale", &keys, 3)[0],
            "muscles.gluteus_maximus.strength_scale"
        );
        assert!(nearest("zzzzzzzzzzzzzzzz", &keys, 3).is_empty());
        assert!(nearest("chair.seat_hight_m", &keys, 5).len() <= 5);
    }

    #[test]
    fn axis_labels_say_what_and_which_unit() {
        assert_eq!(label(SEAT_HEIGHT), "seat height (m)");
        assert_eq!(
            label("movement.duration_s"),
            "movement time, seat-off to standing (s)"
        );
        assert_eq!(
            label("muscles.gluteus_maximus.strength_scale"),
            "gluteus maximus strength scale (muscles.gluteus_maximus.strength_scale)"
        );
        assert_eq!(
            label("postures.knee_flexion_min_deg"),
            "knee flexion min (deg; postures.knee_flexion_min_deg)"
        );
        for k in numeric_keys(&Scenario::paper_default()) {
            assert!(!label(&k).is_empty() && !label(&k).starts_with(' '), "{k}");
        }
    }

    #[test]
    fn out_of_range_values_are_the_configurations_error() {
        let base = Scenario::paper_default();
        let e = apply(
            &base,
            &[(SEAT_HEIGHT.to_string(), 5.0)],
            HipOffsetRule::Fixed,
        )
        .unwrap_err();
        assert!(e.to_string().contains("chair.seat_height_m"), "{e}");
    }
}
