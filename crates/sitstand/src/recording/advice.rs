//! What `sitstand advise` would change for the person of a recording (`advise --from-motion`):
//! the advice for their body and for the seat the recording implies, beside each measured rise.
//!
//! The seat is the median over the rises (and legs) of the measured seat-off hip height minus
//! `chair.hip_above_seat_m` ([`super::paper_map::seat_scenario`]), unless the request names a seat
//! height. The advice is [`crate::whatif::advise()`]'s; each rise's seat-off posture (in the paper's
//! terms) is compared with the advised one: how much further forward the ankles go relative to
//! the hips, how much more the trunk leans, and the change of peak contact force.

use serde::{Deserialize, Serialize};

use crate::study::stats::median;

use super::analysis::{MeasuredPosture, RecordingAnalysis};
use super::coordinates::Side;
use super::paper_map::seat_scenario;
use super::person::Person;
use crate::muscle::table::MuscleTable;
use crate::table::{Cell, Table};
use crate::whatif::{advise, Advice, AdviceRequest};

/// One measured rise (one leg) beside the advised movement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RiseBesideAdvice {
    pub rise: usize,
    pub leg: Side,
    pub measured: MeasuredPosture,
    /// Peak contact force of the measured rise (N), when every frame was solved.
    pub measured_peak_hjcf_n: Option<f64>,
    /// Advised minus measured ankle position in front of the hip (cm): positive = feet further
    /// forward.
    pub ankles_forward_cm: Option<f64>,
    /// Advised minus measured trunk lean at seat-off (deg): positive = lean further forward.
    pub trunk_more_deg: Option<f64>,
    /// Advised minus measured peak contact force (N).
    pub peak_hjcf_change_n: Option<f64>,
}

/// The advice for a recording's person.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotionAdvice {
    pub seat_off_hip_height_m: f64,
    pub seat_height_m: f64,
    /// Whether the seat height came from the recording (else from the request).
    pub seat_from_recording: bool,
    pub advice: Advice,
    pub rises: Vec<RiseBesideAdvice>,
    /// Plain-language lines comparing the rises with the advice.
    pub summary: Vec<String>,
}

/// The advice for the person of `analysis` (`person`: their body), with `request`'s other
/// constraints (hip-flexion limit, strength, search settings).
pub fn advise_from_recording(
    person: &Person,
    table: &MuscleTable,
    analysis: &RecordingAnalysis,
    request: &AdviceRequest,
) -> Result<MotionAdvice, String> {
    let heights: Vec<f64> = analysis
        .rises
        .iter()
        .flat_map(|r| r.legs.iter().map(|l| l.seat_off.hip_height_m))
        .collect();
    let Some(seat_off_hip_height_m) = median(heights) else {
        return Err("the recording has no rise".into());
    };
    let base = match request.seat_height_m {
        Some(_) => person.scenario.clone(),
        None => seat_scenario(&person.scenario, seat_off_hip_height_m)?,
    };
    // The person's body is already in `base`.
    let req = AdviceRequest {
        height_m: None,
        mass_kg: None,
        ..request.clone()
    };
    let scenario = req.scenario(&base).map_err(|e| e.to_string())?;
    let advice = advise(&scenario, table, &req);
    let weight = scenario.body.mass_kg * scenario.body.gravity_m_per_s2;
    let mass = scenario.body.mass_kg;
    let mut rises = Vec::new();
    let mut summary = Vec::new();
    for r in &analysis.rises {
        for leg in &r.legs {
            let o = &leg.detail.outcome;
            let measured_peak = o.feasible.then_some(o.peak_hjcf_n);
            let m = advice.movement.as_ref();
            let b = RiseBesideAdvice {
                rise: r.index,
                leg: leg.side,
                measured: leg.seat_off,
                measured_peak_hjcf_n: measured_peak,
                ankles_forward_cm: m.map(|m| m.ankle_in_front_of_hip_cm - leg.seat_off.hip_x_cm),
                trunk_more_deg: m.map(|m| m.trunk_deg - leg.seat_off.trunk_deg),
                peak_hjcf_change_n: m
                    .and_then(|m| m.peak_hjcf_n)
                    .zip(measured_peak)
                    .map(|(a, b)| a - b),
            };
            let peak_text = match measured_peak {
                Some(p) => format!(
                    "peak hip contact force {:.1} N/kg ({:.2} BW)",
                    p / mass,
                    p / weight
                ),
                None => format!(
                    "not solvable by the muscles in {} frames",
                    o.infeasible_frames
                ),
            };
            summary.push(format!(
                "Rise {} ({} leg): ankles {:.1} cm in front of the hip, trunk {:.1}° forward, seat-off hip flexion {:.1}°; {peak_text}.",
                r.index,
                leg.side.key(),
                leg.seat_off.hip_x_cm,
                leg.seat_off.trunk_deg,
                leg.seat_off.hip_flexion_deg
            ));
            if let (Some(df), Some(dt)) = (b.ankles_forward_cm, b.trunk_more_deg) {
                let feet = if df >= 0.0 {
                    format!("ankles {:.1} cm further forward", df)
                } else {
                    format!("ankles {:.1} cm further back", -df)
                };
                let trunk = if dt >= 0.0 {
                    format!("lean {:.1}° more", dt)
                } else {
                    format!("lean {:.1}° less", -dt)
                };
                let change = b.peak_hjcf_change_n.map_or(String::new(), |c| {
                    format!(
                        ": peak hip contact force {:.1} N/kg {} ({:+.0} %)",
                        c.abs() / mass,
                        if c <= 0.0 { "lower" } else { "higher" },
                        100.0 * c / measured_peak.unwrap()
                    )
                });
                summary.push(format!("  advised instead: {feet}, {trunk}{change}."));
            }
            rises.push(b);
        }
    }
    Ok(MotionAdvice {
        seat_off_hip_height_m,
        seat_height_m: scenario.chair.seat_height_m,
        seat_from_recording: request.seat_height_m.is_none(),
        advice,
        rises,
        summary,
    })
}

/// `from_motion.json`'s rises as a table (the Python package's DataFrame): one row per rise and
/// leg, the measured seat-off posture under the names `recordings.csv` gives it
/// (`seat_off_hip_x_cm` hip behind the ankle, cm; `seat_off_trunk_deg` forward lean, deg;
/// `seat_off_hip_height_m`, m; joint angles, deg), the measured peak contact force
/// (`peak_hjcf_n`, N; missing when a frame was not solved), and the advised minus the measured
/// ankle position (`ankles_forward_cm`, cm), trunk lean (`trunk_more_deg`, deg) and peak
/// contact force (`peak_hjcf_change_n`, N), missing without an advised movement.
pub fn rises_table(advice: &MotionAdvice) -> Table {
    let header = [
        "rise",
        "leg",
        "seat_off_hip_x_cm",
        "seat_off_trunk_deg",
        "seat_off_hip_height_m",
        "seat_off_hip_flexion_deg",
        "seat_off_knee_flexion_deg",
        "seat_off_ankle_dorsiflexion_deg",
        "seat_off_in_normal_window",
        "peak_hjcf_n",
        "ankles_forward_cm",
        "trunk_more_deg",
        "peak_hjcf_change_n",
    ]
    .map(String::from)
    .to_vec();
    let rows = advice.rises.iter().map(|b| {
        let m = &b.measured;
        vec![
            Cell::from(b.rise),
            Cell::from(b.leg.key()),
            Cell::from(m.hip_x_cm),
            Cell::from(m.trunk_deg),
            Cell::from(m.hip_height_m),
            Cell::from(m.hip_flexion_deg),
            Cell::from(m.knee_flexion_deg),
            Cell::from(m.ankle_dorsiflexion_deg),
            Cell::from(m.in_normal_window),
            Cell::from(b.measured_peak_hjcf_n),
            Cell::from(b.ankles_forward_cm),
            Cell::from(b.trunk_more_deg),
            Cell::from(b.peak_hjcf_change_n),
        ]
    });
    Table::from_rows(header, rows)
}
