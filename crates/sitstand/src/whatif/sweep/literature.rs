//! What the literature says a sweep should show, and whether it does.
//!
//! Two sweeps can be judged against measurements (VALIDATION.md §5, which quotes the sources):
//!
//! - **movement time** (`movement.duration_s`): Inai, Takabayashi, Edama & Kubo 2018a (20
//!   subjects, their kinematics re-timed from 0.5 to 4.0 s) found the peak hip extension moment
//!   *increasing* as the movement gets faster and the hip moment impulse *decreasing*;
//! - **seat height** (`chair.seat_height_m`): Yoshioka, Nagano, Hay & Fukashiro 2014 (eight
//!   subjects, seats 10–60 cm) found the peak hip (and knee) moments *increasing as the seat
//!   lowers from 60 to 40 cm* (and invariant below 40 cm).
//!
//! Each check reads the normal movements' mean peak hip extension moment (and, for movement
//! time, their mean impulse) along the swept value — at every value of the other parameter of a
//! two-parameter sweep — and says whether it moves the way the literature reports: **agrees**
//! (every step in the reported direction), **agrees overall** (first to last in the reported
//! direction, not every step), **disagrees** (first to last the other way), or **untested**
//! (fewer than two values with normal movements in the range the study covers).

use serde::{Deserialize, Serialize};

use super::{PointResult, SweepParameter};
use crate::whatif::keys::SEAT_HEIGHT;

/// How a swept quantity moves against the literature.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Agrees,
    AgreesOverall,
    Disagrees,
    Untested,
}

/// One comparison of a sweep with a published finding.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LiteratureCheck {
    /// The swept key.
    pub key: String,
    /// The quantity compared (a `sweep.csv` column).
    pub quantity: String,
    /// At which value of the other parameter (two-parameter sweeps).
    pub at: Option<(String, f64)>,
    /// The publication.
    pub source: String,
    /// What it found, in words.
    pub finding: String,
    pub verdict: Verdict,
    /// One plain-language sentence with the numbers.
    pub message: String,
}

/// Which way a quantity moves as the swept value grows.
#[derive(Clone, Copy, PartialEq)]
enum Direction {
    Rises,
    Falls,
}

struct Expectation {
    key: &'static str,
    quantity: &'static str,
    words: &'static str,
    unit: &'static str,
    /// The swept value's unit.
    x_unit: &'static str,
    value: fn(&PointResult) -> Option<f64>,
    /// The range of the swept value the finding covers.
    range: (f64, f64),
    direction: Direction,
    source: &'static str,
    finding: &'static str,
    /// Why the model may disagree (said with a disagreement).
    cause: &'static str,
}

const INAI_2018A: &str = "Inai, Takabayashi, Edama & Kubo 2018a (BioMed Eng OnLine 17)";
const YOSHIOKA_2014: &str = "Yoshioka, Nagano, Hay & Fukashiro 2014 (BioMed Eng OnLine 13:27)";

const EXPECTATIONS: [Expectation; 3] = [
    Expectation {
        key: "movement.duration_s",
        quantity: "normal_mean_peak_hip_extension_moment_nm_per_kg",
        words: "the normal movements' peak hip extension moment",
        unit: "N·m/kg",
        x_unit: "s",
        value: |p| p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean),
        range: (0.5, 4.0),
        direction: Direction::Falls,
        source: INAI_2018A,
        finding: "the peak hip extension moment increases as the movement time decreases (0.5–4.0 s)",
        cause: "the model's movement is a cosine profile from seat-off in a fixed time, not a re-timed measured movement",
    },
    Expectation {
        key: "movement.duration_s",
        quantity: "normal_mean_hip_extension_impulse_nms_per_kg",
        words: "the normal movements' hip moment impulse",
        unit: "N·m·s/kg",
        x_unit: "s",
        value: |p| p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.mean),
        range: (0.5, 4.0),
        direction: Direction::Rises,
        source: INAI_2018A,
        finding: "the hip moment impulse decreases as the movement time decreases (0.5–4.0 s)",
        cause: "the model's movement is a cosine profile from seat-off in a fixed time, not a re-timed measured movement",
    },
    Expectation {
        key: SEAT_HEIGHT,
        quantity: "normal_mean_peak_hip_extension_moment_nm_per_kg",
        words: "the normal movements' peak hip extension moment",
        unit: "N·m/kg",
        x_unit: "m",
        value: |p| p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean),
        range: (0.40, 0.60),
        direction: Direction::Falls,
        source: YOSHIOKA_2014,
        finding: "the peak hip moment increases as the seat lowers from 0.60 to 0.40 m (and is invariant below 0.40 m)",
        cause: "the paper's \"normal\" movements are a fixed window of seat-off hip flexion (93 ± 8°): on a higher seat the thighs slope down more, so the same hip flexion needs more trunk lean and a longer lever for the trunk's weight, whereas people lean less on a higher seat — a choice the model has no rule for; the seat-off joint windows also fit a 0.40 m seat only (VALIDATION.md §5)",
    },
];

/// The checks that apply to a sweep (none for keys the literature above does not cover).
pub fn checks(parameters: &[SweepParameter], points: &[PointResult]) -> Vec<LiteratureCheck> {
    let mut out = Vec::new();
    for (axis, p) in parameters.iter().enumerate() {
        let other = (parameters.len() == 2).then(|| 1 - axis);
        let others: Vec<Option<f64>> = match other {
            None => vec![None],
            Some(b) => parameters[b].values.iter().map(|&v| Some(v)).collect(),
        };
        for e in EXPECTATIONS.iter().filter(|e| e.key == p.key) {
            for &o in &others {
                let line: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|pt| o.is_none_or(|v| pt.values[other.unwrap_or(0)] == v))
                    .filter(|pt| {
                        let x = pt.values[axis];
                        x >= e.range.0 - 1e-9 && x <= e.range.1 + 1e-9
                    })
                    .filter_map(|pt| (e.value)(pt).map(|y| (pt.values[axis], y)))
                    .collect();
                let at = other.zip(o).map(|(b, v)| (parameters[b].key.clone(), v));
                out.push(check(e, p, &line, at));
            }
        }
    }
    out
}

fn check(
    e: &Expectation,
    p: &SweepParameter,
    line: &[(f64, f64)],
    at: Option<(String, f64)>,
) -> LiteratureCheck {
    let along = match e.direction {
        Direction::Rises => 1.0,
        Direction::Falls => -1.0,
    };
    let unit = e.x_unit;
    let where_ = at
        .as_ref()
        .map_or(String::new(), |(k, v)| format!(" (at {k} = {v})"));
    let (verdict, message) = match (line.first(), line.last()) {
        (Some(&(x0, y0)), Some(&(x1, y1))) if line.len() >= 2 => {
            let steps_agree = line.windows(2).all(|w| along * (w[1].1 - w[0].1) > 0.0);
            let overall = along * (y1 - y0);
            let moves = if y1 > y0 { "rises" } else { "falls" };
            let numbers = format!(
                "{} {moves} from {y0:.3} to {y1:.3} {} between {x0} and {x1} {unit}{where_}",
                e.words, e.unit
            );
            if steps_agree {
                (
                    Verdict::Agrees,
                    format!("Agrees with the literature: {numbers}; {} found that {}.", e.source, e.finding),
                )
            } else if overall > 0.0 {
                (
                    Verdict::AgreesOverall,
                    format!(
                        "Agrees overall with the literature, not at every step: {numbers}; {} found that {}.",
                        e.source, e.finding
                    ),
                )
            } else {
                (
                    Verdict::Disagrees,
                    format!(
                        "Disagrees with the literature: {numbers}, whereas {} found that {}. Why: {}.",
                        e.source, e.finding, e.cause
                    ),
                )
            }
        }
        _ => (
            Verdict::Untested,
            format!(
                "Not comparable with the literature{where_}: fewer than two values between {} and {} {unit} have normal movements ({} found that {}).",
                e.range.0, e.range.1, e.source, e.finding
            ),
        ),
    };
    LiteratureCheck {
        key: p.key.clone(),
        quantity: e.quantity.to_string(),
        at,
        source: e.source.to_string(),
        finding: e.finding.to_string(),
        verdict,
        message,
    }
}
