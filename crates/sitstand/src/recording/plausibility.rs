//! A rise's peak hip contact force beside what instrumented hip implants measure, said aloud.
//!
//! Bergmann et al. (2001, J Biomech 34:859–871; the paper's references 25–27) measured the hip
//! contact force of patients with instrumented implants rising from a chair at
//! **1.8–2.2 body weights** (19.2–21.3 N/kg in the paper's Table 2 footnotes). A value above that
//! range is not wrong by itself (younger, faster, lower seats load the hip more), but a model
//! that puts a healthy rise far above it usually has muscles working at their limit; the check
//! names the frames above the range and the muscles near their capacity there.

use serde::{Deserialize, Serialize};

use crate::muscle::Muscle;
use crate::study::detail::MovementDetail;

/// In-vivo sit-to-stand hip contact force, body weights (Bergmann et al. 2001).
pub const IN_VIVO_STS_BODY_WEIGHTS: (f64, f64) = (1.8, 2.2);
/// A muscle at this fraction of its capacity F_MAX or more counts as at its limit.
pub const NEAR_CAPACITY: f64 = 0.9;

/// Where a peak lies against the in-vivo range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InVivo {
    Below,
    Within,
    Above,
}

impl InVivo {
    pub fn key(&self) -> &'static str {
        match self {
            InVivo::Below => "below",
            InVivo::Within => "within",
            InVivo::Above => "above",
        }
    }
}

/// A muscle near its capacity over the frames above the range.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MuscleAtLimit {
    pub muscle: Muscle,
    /// Frames (of those above the range) with F ≥ [`NEAR_CAPACITY`] · F_MAX.
    pub frames: usize,
    /// Its largest F / F_MAX there.
    pub max_fraction: f64,
}

/// One leg's peak against the in-vivo range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plausibility {
    pub peak_body_weights: f64,
    pub in_vivo_body_weights: (f64, f64),
    pub verdict: InVivo,
    /// The solved frames above the range: their count and first and last times (s).
    pub frames_above: usize,
    pub above_from_s: Option<f64>,
    pub above_to_s: Option<f64>,
    /// Muscles at their limit in those frames, most frames first.
    pub muscles_at_limit: Vec<MuscleAtLimit>,
}

impl Plausibility {
    /// The check of `detail`'s solved frames from `from_s` on, for a body of `weight_n`.
    pub fn of(detail: &MovementDetail, from_s: f64, weight_n: f64) -> Option<Plausibility> {
        let (lo, hi) = IN_VIVO_STS_BODY_WEIGHTS;
        let frames: Vec<_> = detail
            .frames
            .iter()
            .filter(|f| f.time_s >= from_s - 1e-9 && f.feasible())
            .collect();
        let peak = frames
            .iter()
            .map(|f| f.hjcf_magnitude_n)
            .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))))?
            / weight_n;
        let above: Vec<_> = frames
            .iter()
            .filter(|f| f.hjcf_magnitude_n / weight_n > hi)
            .collect();
        let mut muscles: Vec<MuscleAtLimit> = Muscle::ALL
            .iter()
            .filter_map(|&m| {
                let i = m.index();
                let fr: Vec<f64> = above
                    .iter()
                    .filter(|f| f.max_forces_n[i] > 0.0)
                    .map(|f| f.forces_n[i] / f.max_forces_n[i])
                    .collect();
                let n = fr.iter().filter(|&&x| x >= NEAR_CAPACITY).count();
                (n > 0).then(|| MuscleAtLimit {
                    muscle: m,
                    frames: n,
                    max_fraction: fr.iter().fold(0.0f64, |a, &b| a.max(b)),
                })
            })
            .collect();
        muscles.sort_by_key(|m| std::cmp::Reverse(m.frames));
        Some(Plausibility {
            peak_body_weights: peak,
            in_vivo_body_weights: IN_VIVO_STS_BODY_WEIGHTS,
            verdict: if peak > hi {
                InVivo::Above
            } else if peak < lo {
                InVivo::Below
            } else {
                InVivo::Within
            },
            frames_above: above.len(),
            above_from_s: above.first().map(|f| f.time_s),
            above_to_s: above.last().map(|f| f.time_s),
            muscles_at_limit: muscles,
        })
    }

    /// The warning of a peak above the range: the frames and the muscles behind it.
    pub fn warning(&self, rise: usize, side: &str) -> Option<String> {
        if self.verdict != InVivo::Above {
            return None;
        }
        let (lo, hi) = self.in_vivo_body_weights;
        let muscles = if self.muscles_at_limit.is_empty() {
            "no muscle is at its limit there".to_string()
        } else {
            let names: Vec<String> = self
                .muscles_at_limit
                .iter()
                .map(|m| {
                    format!(
                        "{} ({} frames, up to {:.0} % of its capacity)",
                        m.muscle.key().replace('_', " "),
                        m.frames,
                        100.0 * m.max_fraction
                    )
                })
                .collect();
            format!("at their limit there: {}", names.join(", "))
        };
        Some(format!(
            "rise {rise}, {side} hip: peak contact force {:.2} body weights, above the {lo}–{hi} that instrumented implants measure rising from a chair (Bergmann et al. 2001), in {} frames from {:.2} to {:.2} s; {muscles}",
            self.peak_body_weights,
            self.frames_above,
            self.above_from_s.unwrap_or(f64::NAN),
            self.above_to_s.unwrap_or(f64::NAN),
        ))
    }
}
