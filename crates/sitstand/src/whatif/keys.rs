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
