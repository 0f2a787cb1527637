//! Every limit sitstand applies to its inputs, as `sitstand config --limits` prints it: the
//! allowed and plausible range of each numeric key of a scenario, the counts, and the limits of
//! the files it reads. Hard limits are errors (exit 2); leaving a plausible range is a warning.
//!
//! The key ranges are not written down by hand: [`key_limits`] asks the validator itself
//! ([`Scenario::with_number`], [`crate::config::warnings`]) for the ends of each range, every
//! other key at its default, by bisection. The text is committed ([`LIMITS_TEXT`], so that
//! printing it costs nothing) and a test compares it with a fresh [`limits_text`]; re-bless with
//! `SITSTAND_BLESS=1 cargo test --release -p sitstand --lib limits`.

use crate::config::{
    warnings, Scenario, BMI_RANGE, DEFAULT_TOML, MAX_FRAMES, MAX_POSTURES, MIN_LENGTH_FRACTION,
    MIN_MASS_FRACTION, PCSA_RANGE, SPECIFIC_TENSION_RANGE,
};
use crate::csv_format::readable;

/// The committed output of [`limits_text`].
pub const LIMITS_TEXT: &str = include_str!("limits.txt");

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// Any finite value.
    Unbounded,
    /// This value is allowed.
    Closed(f64),
    /// Values up to this one are allowed, not the value itself.
    Open(f64),
}

/// The values of one key that are allowed, or plausible, with every other key at its default.
#[derive(Debug, Clone, PartialEq)]
pub enum Allowed {
    Range {
        low: End,
        high: End,
    },
    /// A few values only (an integer or sign from a list).
    OneOf(Vec<f64>),
}

/// The limits of one numeric key.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyLimits {
    pub key: String,
    pub default: f64,
    pub allowed: Allowed,
    /// Where no warning is given (equal to `allowed` for keys without warnings).
    pub plausible: Allowed,
}

/// Every numeric key of the embedded default, in key order, with its default and whether it is
/// an integer.
pub fn numeric_keys() -> Vec<(String, f64, bool)> {
    fn walk(t: &toml::Table, prefix: &str, out: &mut Vec<(String, f64, bool)>) {
        for (k, v) in t {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(inner) => walk(inner, &key, out),
                toml::Value::Float(f) => out.push((key, *f, false)),
                toml::Value::Integer(i) => out.push((key, *i as f64, true)),
                _ => {}
            }
        }
    }
    let table: toml::Table = DEFAULT_TOML.parse().expect("the default is TOML");
    let mut out = Vec::new();
    walk(&table, "", &mut out);
    out
}

/// Rounds to 9 significant digits (the ends found by bisection lie within 1e-12 of the limit).
fn round_significant(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let text = format!("{v:.8e}");
    text.parse().unwrap_or(v)
}

/// The end of the accepted values beyond `d` (accepted) in direction `dir` (±1); integers only
/// for an `integer` key.
fn end(accept: &dyn Fn(f64) -> bool, d: f64, dir: f64, integer: bool) -> End {
    if accept(dir * f64::MAX) {
        return End::Unbounded;
    }
    let scale = if d != 0.0 && !integer { d.abs() } else { 1.0 };
    let mut inside = d;
    let mut outside = None;
    let mut k = if integer { 0 } else { -40 };
    while k <= 1030 {
        let x = d + dir * scale * 2f64.powi(k);
        if !x.is_finite() {
            break;
        }
        if accept(x) {
            inside = x;
        } else {
            outside = Some(x);
            break;
        }
        k += 2;
    }
    let Some(mut outside) = outside else {
        return End::Unbounded;
    };
    for _ in 0..80 {
        let mut mid = inside + (outside - inside) / 2.0;
        if integer {
            mid = mid.round();
        }
        if mid == inside || mid == outside {
            break;
        }
        if accept(mid) {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    let mut r = round_significant(inside);
    if r.abs() < scale * 1e-12 {
        r = 0.0;
    }
    if accept(r) {
        End::Closed(r)
    } else {
        End::Open(r)
    }
}

fn allowed(accept: &dyn Fn(f64) -> bool, d: f64, integer: bool) -> Allowed {
    let low = end(accept, d, -1.0, integer);
    let high = end(accept, d, 1.0, integer);
    if low == End::Closed(d) && high == End::Closed(d) {
        // One value near the default: the key takes a few values only.
        let choices: Vec<f64> = (-2..=16).map(f64::from).filter(|&v| accept(v)).collect();
        if !choices.is_empty() {
            return Allowed::OneOf(choices);
        }
    }
    // An integer range with gaps (bisection assumes none) is listed value by value.
    if let (true, End::Closed(lo), End::Closed(hi)) = (integer, low, high) {
        if hi - lo <= 64.0 {
            let values: Vec<f64> = (lo as i64..=hi as i64)
                .map(|v| v as f64)
                .filter(|&v| accept(v))
                .collect();
            if values.len() as f64 != hi - lo + 1.0 {
                return Allowed::OneOf(values);
            }
        }
    }
    Allowed::Range { low, high }
}

/// Keys whose range the bisection cannot find, with their rule: the seed's range is that of a
/// TOML integer, beyond what [`Scenario::with_number`] can set exactly.
const STATED: &[(&str, &str)] = &[("sensitivity.seed", "[0, 2^63 − 1] (an integer)")];

/// The limits of every numeric key but [`STATED`]'s (takes seconds: thousands of validations).
pub fn key_limits() -> Vec<KeyLimits> {
    let base = Scenario::paper_default();
    numeric_keys()
        .into_iter()
        .filter(|(key, _, _)| STATED.iter().all(|(k, _)| k != key))
        .map(|(key, default, integer)| {
            let ok = |v: f64| base.with_number(&key, v).is_ok();
            let plausible = |v: f64| {
                base.with_number(&key, v)
                    .map(|s| warnings(&s).iter().all(|w| w.key != key))
                    .unwrap_or(false)
            };
            KeyLimits {
                allowed: allowed(&ok, default, integer),
                plausible: allowed(&plausible, default, integer),
                key,
                default,
            }
        })
        .collect()
}

fn shown(v: f64) -> String {
    readable(format!("{v:.5e}").parse().unwrap_or(v))
}

fn show(a: &Allowed) -> String {
    match a {
        Allowed::OneOf(v) => v.iter().map(|x| shown(*x)).collect::<Vec<_>>().join(", "),
        Allowed::Range { low, high } => {
            let (l, lb) = match low {
                End::Unbounded => ("-inf".to_string(), '('),
                End::Closed(v) => (shown(*v), '['),
                End::Open(v) => (shown(*v), '('),
            };
            let (h, hb) = match high {
                End::Unbounded => ("inf".to_string(), ')'),
                End::Closed(v) => (shown(*v), ']'),
                End::Open(v) => (shown(*v), ')'),
            };
            format!("{lb}{l}, {h}{hb}")
        }
    }
}

/// The text `sitstand config --limits` prints: TOML comments only, so that it can follow a
/// scenario in one file.
pub fn limits_text() -> String {
    limits_text_of(&key_limits())
}

fn limits_text_of(keys: &[KeyLimits]) -> String {
    use crate::input;
    use crate::interop::measured::{ANGLE_LIMITS_DEG, TYPICAL_ANGLES_DEG};
    use crate::interop::sto::{MAX_COLUMNS, MAX_FORCE_ROWS, MAX_MOTION_ROWS, TIME_STEP_RANGE_S};
    use crate::muscle::table as mt;

    let mut s = String::new();
    let mut line = |t: &str| {
        s.push_str(if t.is_empty() { "#" } else { "# " });
        s.push_str(t);
        s.push('\n');
    };
    line("sitstand's input limits (docs/reliability.md). Beyond an allowed range: an error naming");
    line("the key and the range, exit code 2. Outside a plausible range: a warning, the run goes on.");
    line("");
    line(
        "Each numeric key: allowed and, where it differs, plausible values, every other key at its",
    );
    line("default (found by asking the validator; the relations below narrow a range when other keys");
    line("change). Ends shown to 6 significant digits.");
    line("");
    let width = keys.iter().map(|k| k.key.len()).max().unwrap_or(0);
    for k in keys {
        let allowed = show(&k.allowed);
        let plausible = show(&k.plausible);
        let mut t = format!("{:width$}  allowed {allowed}", k.key);
        if plausible != allowed {
            t.push_str(&format!("; plausible {plausible}"));
        }
        line(&t);
    }
    for (key, rule) in STATED {
        line(&format!("{key:width$}  allowed {rule}"));
    }
    line("");
    line("Relations (errors):");
    line(&format!(
        "  body-mass index (body.mass_kg / body.height_m²) in [{}, {}] kg/m²",
        BMI_RANGE.0, BMI_RANGE.1
    ));
    line(&format!(
        "  each segment length at least {MIN_LENGTH_FRACTION} of the height, each segment mass at least {MIN_MASS_FRACTION} of the mass"
    ));
    line("  ankle height + shank + thigh + HAT lengths at most the height");
    line("  mass fractions hat + 2 × (thigh + shank + foot) in [0.95, 1.05]");
    line("  foot.heel_to_ankle_fraction at most foot.length_fraction");
    line("  sensitivity.pcsa_range_sd × pcsa_sd_cm2 below pcsa_cm2 (a perturbed PCSA stays positive)");
    line("  a moment arm is 0 at a joint the muscle does not cross");
    line("  min ≤ max for every range (postures, joint windows); movement.time_step_s ≤ movement.duration_s");
    line(&format!(
        "  specific tension in [{}, {}] N/cm², PCSA in [{}, {}] cm²",
        SPECIFIC_TENSION_RANGE.0, SPECIFIC_TENSION_RANGE.1, PCSA_RANGE.0, PCSA_RANGE.1
    ));
    line("");
    line("Counts (errors):");
    line(&format!("  postures in the grid: at most {MAX_POSTURES} (a step so small that the count overflows is refused)"));
    line(&format!("  frames per movement: at most {MAX_FRAMES}"));
    line(&format!(
        "  sweep: at most {} parameters and {} values in all",
        crate::whatif::sweep::MAX_PARAMETERS,
        crate::whatif::sweep::MAX_POINTS
    ));
    line(&format!(
        "  analyze and advise --from-motion: at most {} trials",
        super::MAX_RECORDING_TRIALS
    ));
    line(&format!(
        "  advise: fine steps from {} of the grid's step up to the step (default {} cm and °)",
        crate::whatif::advice::FINEST_STEP_FRACTION,
        crate::whatif::advice::DEFAULT_FINE_STEP
    ));
    line("");
    line("Files (errors; regular files only: no folder, device, FIFO or socket):");
    for l in [
        input::CONFIG,
        input::MUSCLE_TABLE,
        input::MOTION,
        input::FORCE,
        input::MODEL,
        input::RESULT,
    ] {
        line(&format!("  {}: at most {} MiB", l.what, l.max_bytes >> 20));
    }
    line(&format!(
        "  motion file: at most {MAX_MOTION_ROWS} rows (force file {MAX_FORCE_ROWS}), {MAX_COLUMNS} columns, time steps in [{}, {}] s",
        readable(TIME_STEP_RANGE_S.0),
        TIME_STEP_RANGE_S.1
    ));
    for (j, ((lo, hi), (tlo, thi))) in crate::joint::Joint::ALL
        .iter()
        .zip(ANGLE_LIMITS_DEG.iter().zip(TYPICAL_ANGLES_DEG.iter()))
    {
        line(&format!(
            "  recorded {}: allowed [{lo}, {hi}]°, plausible [{tlo}, {thi}]° (radians under inDegrees=yes: a warning)",
            j.angle_name()
        ));
    }
    line(&format!(
        "  muscle table: fit domain within ±π rad, |fibre-length ratio| ≤ {} over it, forces ≤ {} N, lengths ≤ {} m, velocities ≤ {} lo/s",
        mt::MAX_FIT_ABS,
        mt::MAX_FORCE_N,
        mt::MAX_LENGTH_M,
        mt::MAX_VELOCITY_LO_PER_S
    ));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed text is what the validator says now (re-bless: module docs), and the
    /// bisection finds the validator's ranges where they are simple.
    #[test]
    fn limits_txt_matches_the_validator() {
        let keys = key_limits();
        let get = |key: &str| keys.iter().find(|l| l.key == key).unwrap().clone();
        let range = |low, high| Allowed::Range { low, high };
        use End::{Closed, Open};
        assert_eq!(
            get("movement.duration_s").allowed,
            range(Closed(0.1), Closed(20.0))
        );
        assert_eq!(
            get("movement.duration_s").plausible,
            range(Closed(0.6), Closed(4.0))
        );
        assert_eq!(
            get("body.gravity_m_per_s2").allowed,
            range(Closed(0.1), Closed(30.0))
        );
        assert_eq!(
            get("sensitivity.trials").allowed,
            range(Closed(1.0), Closed(100_000.0))
        );
        assert_eq!(
            get("optimisation.reserve_max_torque_nm").allowed,
            range(Open(0.0), Closed(1e4))
        );
        assert_eq!(
            get("analyze.filter_order").allowed,
            Allowed::OneOf(vec![2.0, 4.0, 6.0, 8.0])
        );
        assert_eq!(
            get("analyze.hip_flexion_sign").allowed,
            Allowed::OneOf(vec![-1.0, 1.0])
        );
        assert_eq!(
            get("muscles.vastus.moment_arm_hip_m").allowed,
            Allowed::OneOf(vec![0.0])
        );
        // The body-mass index narrows the height at the default mass: 73.8 / 150 = h².
        let Allowed::Range { low: Closed(h), .. } = get("body.height_m").allowed else {
            panic!("{:?}", get("body.height_m"))
        };
        assert!((h - (73.8f64 / 150.0).sqrt()).abs() < 1e-8, "{h}");

        let fresh = limits_text_of(&keys);
        if std::env::var("SITSTAND_BLESS").is_ok_and(|v| v == "1") {
            let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/api/limits.txt");
            std::fs::write(path, &fresh).unwrap();
            return;
        }
        assert_eq!(
            fresh, LIMITS_TEXT,
            "src/api/limits.txt is stale: re-bless with SITSTAND_BLESS=1"
        );
    }
}
