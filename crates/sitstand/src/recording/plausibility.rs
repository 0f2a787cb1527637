//! A rise's peak hip contact force beside what instrumented hip implants measure, said aloud.
//!
//! Bergmann et al. (2001, J Biomech 34:859–871; the paper's references 25–27) measured the hip
//! contact force of patients with instrumented implants rising from a chair at
//! **1.8–2.2 body weights** (19.2–21.3 N/kg in the paper's Table 2 footnotes). A value above that
//! range is not wrong by itself (younger, faster, lower seats load the hip more), but a model
//! that puts a healthy rise far above it usually has muscles working at their limit; the check
//! names the frames above the range and the muscles near their capacity there.

use serde::{Deserialize, Serialize};

use super::coordinates::Side;
use crate::interop::sto::StoTable;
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
    /// The same leg's peak over the same frames in an OpenSim JointReaction result the user
    /// gave (body weights), when given ([`OpensimHipReaction`]).
    #[serde(default)]
    pub opensim_peak_body_weights: Option<f64>,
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
            opensim_peak_body_weights: None,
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

/// The hip joint reaction OpenSim's JointReaction analysis wrote (its `…_ReactionLoads.sto`),
/// for a person's own OpenSim static optimisation beside sitstand's: per side the magnitude of
/// the first force triple `hip_S_on_…_fx/_fy/_fz` (N; any body and frame: the magnitude does not
/// depend on the frame it is expressed in), S = r, l.
#[derive(Debug, Clone, PartialEq)]
pub struct OpensimHipReaction {
    pub time_s: Vec<f64>,
    pub right_n: Option<Vec<f64>>,
    pub left_n: Option<Vec<f64>>,
}

impl OpensimHipReaction {
    /// The hip forces of a JointReaction table; an error naming what is missing.
    pub fn from_table(t: &StoTable) -> Result<OpensimHipReaction, String> {
        let side = |s: &str| -> Option<Vec<f64>> {
            let prefix = format!("hip_{s}_on_");
            let fx = t
                .labels
                .iter()
                .position(|l| l.starts_with(&prefix) && l.ends_with("_fx"))?;
            let stem = &t.labels[fx][..t.labels[fx].len() - 3];
            let col = |c: &str| t.labels.iter().position(|l| *l == format!("{stem}_{c}"));
            let (fy, fz) = (col("fy")?, col("fz")?);
            Some(
                (0..t.time.len())
                    .map(|i| {
                        let (x, y, z) = (t.columns[fx][i], t.columns[fy][i], t.columns[fz][i]);
                        (x * x + y * y + z * z).sqrt()
                    })
                    .collect(),
            )
        };
        let (right_n, left_n) = (side("r"), side("l"));
        if right_n.is_none() && left_n.is_none() {
            return Err("no hip joint reaction: OpenSim's JointReaction result names its forces hip_r_on_BODY_in_FRAME_fx, _fy, _fz (and hip_l_…)".into());
        }
        Ok(OpensimHipReaction {
            time_s: t.time.clone(),
            right_n,
            left_n,
        })
    }

    /// The peak over `from_s..=to_s` on `side` in body weights of `weight_n`; `None` when the
    /// side is not in the file or no row falls in the window.
    pub fn peak_body_weights(
        &self,
        side: Side,
        from_s: f64,
        to_s: f64,
        weight_n: f64,
    ) -> Option<f64> {
        let v = match side {
            Side::Right => self.right_n.as_ref(),
            Side::Left => self.left_n.as_ref(),
        }?;
        self.time_s
            .iter()
            .zip(v)
            .filter(|(t, f)| **t >= from_s - 1e-9 && **t <= to_s + 1e-9 && f.is_finite())
            .map(|(_, f)| *f)
            .fold(None, |m: Option<f64>, f| Some(m.map_or(f, |m| m.max(f))))
            .map(|p| p / weight_n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A JointReaction table with one triple per hip: the magnitude's peak in the window.
    #[test]
    fn the_hip_reaction_of_a_joint_reaction_file_peaks_in_its_window() {
        let text = "ReactionLoads\nversion=1\nnRows=3\nnColumns=7\ninDegrees=no\nendheader\ntime\thip_r_on_femur_r_in_femur_r_fx\thip_r_on_femur_r_in_femur_r_fy\thip_r_on_femur_r_in_femur_r_fz\thip_l_on_pelvis_in_ground_fx\thip_l_on_pelvis_in_ground_fy\thip_l_on_pelvis_in_ground_fz\n0.0\t300\t400\t0\t0\t100\t0\n0.1\t0\t1200\t500\t0\t900\t0\n0.2\t0\t2000\t0\t0\t3000\t0\n";
        let t = StoTable::parse(text).unwrap();
        let r = OpensimHipReaction::from_table(&t).unwrap();
        assert_eq!(
            r.peak_body_weights(Side::Right, 0.0, 0.1, 100.0),
            Some(13.0)
        );
        assert_eq!(r.peak_body_weights(Side::Left, 0.0, 0.15, 100.0), Some(9.0));
        assert_eq!(r.peak_body_weights(Side::Left, 0.5, 0.6, 100.0), None);
        let none = StoTable::parse(
            "x\nversion=1\nnRows=1\nnColumns=2\nendheader\ntime\tknee_r_on_tibia_fx\n0\t1\n",
        )
        .unwrap();
        assert!(OpensimHipReaction::from_table(&none)
            .unwrap_err()
            .contains("hip_r_on_BODY_in_FRAME_fx"));
    }
}
