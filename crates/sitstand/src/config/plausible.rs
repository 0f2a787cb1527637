//! What a valid scenario may still get wrong: values possible for a body, its muscles and a
//! movement, but far from any reported one. They are warnings, not errors (a what-if study may
//! mean them); the impossible is refused by [`super::validate`]. Every range is stated in the
//! embedded default's comments (`sitstand config`) and in docs/reliability.md.

use super::defaults::default_number;
use super::scenario::Scenario;
use crate::muscle_id::Muscle;

/// A value outside its plausible range, with that range.
#[derive(Debug, Clone, PartialEq, serde::Serialize, thiserror::Error)]
#[error("configuration key '{key}' = {} is implausible: {message}", crate::csv_format::readable(*value))]
pub struct Warning {
    pub key: String,
    pub value: f64,
    pub message: String,
}

fn outside(out: &mut Vec<Warning>, key: &str, v: f64, lo: f64, hi: f64, what: &str) {
    if v < lo || v > hi {
        out.push(Warning {
            key: key.to_string(),
            value: v,
            message: format!("{what}; plausible: [{lo}, {hi}]"),
        });
    }
}

/// Body-mass index (kg/m²) of adults in the anthropometric literature; beyond it, a warning.
pub const PLAUSIBLE_BMI: (f64, f64) = (15.0, 50.0);
/// How far (factor) a segment fraction or a muscle's PCSA may stray from the default before a
/// warning.
pub const PLAUSIBLE_FACTOR: f64 = 1.3;
/// How far (factor) a PCSA may stray from the paper's (Handsfield et al. 2014 spans about ±2 SD).
pub const PLAUSIBLE_PCSA_FACTOR: f64 = 3.0;

/// The warnings of a (valid) scenario, in key order of the default.
///
/// ```
/// use sitstand::config::{warnings, Scenario};
///
/// assert!(warnings(&Scenario::paper_default()).is_empty());
/// let s = Scenario::from_overrides_str("[muscles]\nspecific_tension_n_per_cm2 = 5\n", "t")?;
/// let w = warnings(&s);
/// assert_eq!(w[0].key, "muscles.specific_tension_n_per_cm2");
/// assert!(w[0].to_string().contains("plausible: [15, 100]"), "{}", w[0]);
/// # Ok::<(), sitstand::config::ConfigError>(())
/// ```
pub fn warnings(s: &Scenario) -> Vec<Warning> {
    let mut w = Vec::new();
    let b = &s.body;
    outside(
        &mut w,
        "body.height_m",
        b.height_m,
        1.2,
        2.1,
        "adults measure 1.2–2.1 m",
    );
    outside(
        &mut w,
        "body.mass_kg",
        b.mass_kg,
        35.0,
        180.0,
        "adults weigh 35–180 kg",
    );
    let bmi = b.mass_kg / (b.height_m * b.height_m);
    if !(PLAUSIBLE_BMI.0..=PLAUSIBLE_BMI.1).contains(&bmi) {
        w.push(Warning {
            key: "body.mass_kg".into(),
            value: b.mass_kg,
            message: format!(
                "with body.height_m = {} the body-mass index is {bmi:.1} kg/m²; plausible: [{}, {}] kg/m²",
                b.height_m, PLAUSIBLE_BMI.0, PLAUSIBLE_BMI.1
            ),
        });
    }
    outside(
        &mut w,
        "body.gravity_m_per_s2",
        b.gravity_m_per_s2,
        9.78,
        9.84,
        "not Earth's surface gravity",
    );

    // Segment fractions: within a factor of the default's (Ae 1992, Drillis & Contini 1966 are
    // typical of every anthropometric table).
    let a = &s.anthropometry;
    let segments = [
        ("hat", a.hat.mass_fraction, a.hat.length_fraction),
        ("thigh", a.thigh.mass_fraction, a.thigh.length_fraction),
        ("shank", a.shank.mass_fraction, a.shank.length_fraction),
        ("foot", a.foot.mass_fraction, a.foot.length_fraction),
    ];
    for (name, mass, length) in segments {
        for (field, v) in [("mass_fraction", mass), ("length_fraction", length)] {
            let key = format!("anthropometry.{name}.{field}");
            if let Some(d) = default_number(&key) {
                let (lo, hi) = (round3(d / PLAUSIBLE_FACTOR), round3(d * PLAUSIBLE_FACTOR));
                outside(
                    &mut w,
                    &key,
                    v,
                    lo,
                    hi,
                    "far from every anthropometric table",
                );
            }
        }
    }

    let leg = a.thigh.length_fraction + a.shank.length_fraction + a.foot.ankle_height_fraction;
    let reach_m = leg * b.height_m;
    if s.chair.seat_off_hip_height_m() >= reach_m {
        w.push(Warning {
            key: "chair.seat_height_m".into(),
            value: s.chair.seat_height_m,
            message: format!(
                "the seat-off hip height {:.3} m is beyond the leg's reach ({reach_m:.3} m: thigh + shank + ankle height); no seat-off posture can be reached",
                s.chair.seat_off_hip_height_m()
            ),
        });
    }

    outside(
        &mut w,
        "movement.duration_s",
        s.movement.duration_s,
        0.6,
        4.0,
        "people rise in 0.6–4 s",
    );

    let mu = &s.muscles;
    outside(
        &mut w,
        "muscles.specific_tension_n_per_cm2",
        mu.specific_tension_n_per_cm2,
        15.0,
        100.0,
        "reported values lie between 15 and 100 N/cm²",
    );
    for m in Muscle::ALL {
        let p = mu.muscle(m);
        let k = |f: &str| format!("muscles.{}.{f}", m.key());
        if let Some(d) = default_number(&k("pcsa_cm2")) {
            outside(
                &mut w,
                &k("pcsa_cm2"),
                p.pcsa_cm2,
                round3(d / PLAUSIBLE_PCSA_FACTOR),
                round3(d * PLAUSIBLE_PCSA_FACTOR),
                &format!("far from the {}'s reported PCSA", m.label()),
            );
        }
        for j in m.joints() {
            let key = k(&format!("moment_arm_{}_m", j.key()));
            let r = p.moment_arm_m(*j);
            if r.abs() > 0.08 {
                w.push(Warning {
                    key: key.clone(),
                    value: r,
                    message: "no leg muscle's moment arm exceeds 8 cm; plausible: [-0.08, 0.08]"
                        .into(),
                });
            }
            if let Some(d) = default_number(&key) {
                if d * r < 0.0 {
                    w.push(Warning {
                        key,
                        value: r,
                        message: format!(
                            "the opposite sign of the paper's {d}: the {} would act the other way at the {}",
                            m.label(),
                            j.key()
                        ),
                    });
                }
            }
        }
        outside(
            &mut w,
            &k("strength_scale"),
            p.strength_scale,
            0.0,
            3.0,
            "more than three times the paper's strength",
        );
    }
    w
}

fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}
