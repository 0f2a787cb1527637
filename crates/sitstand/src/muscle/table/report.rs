//! What `sitstand muscles [--json]` shows: a serialisable summary of a table beside the paper's
//! Table 1, and its plain-text rendering.

use std::fmt;

use serde::Serialize;

use super::model::{FitQuality, MuscleTable, PerJoint, PAPER_TABLE1_MOMENT_ARMS_M};
use crate::joint::Joint;
use crate::muscle::{Muscle, MUSCLE_COUNT};

impl MuscleTable {
    /// What `sitstand muscles [--json]` shows: groups, members, fit quality and OpenSim's moment
    /// arms beside the paper's Table 1 ([`PAPER_TABLE1_MOMENT_ARMS_M`]).
    pub fn report(&self) -> MuscleReport {
        self.report_against(&PAPER_TABLE1_MOMENT_ARMS_M)
    }

    /// Like [`MuscleTable::report`], against other reference moment arms (m, sitstand's signs,
    /// `[Muscle::index()][Joint::index()]`).
    pub fn report_against(&self, paper_moment_arms_m: &[[f64; 3]; MUSCLE_COUNT]) -> MuscleReport {
        MuscleReport {
            source_name: self.source_name.clone(),
            digest: self.digest.clone(),
            model_file: self.source.model_file.clone(),
            model_sha256: self.source.model_sha256.clone(),
            opensim_version: self.source.opensim_version.clone(),
            definition: self.definition.clone(),
            variant: self.source.variant.clone(),
            moment_arm_posture_deg: self.moment_arm_posture_deg,
            moment_arm_sign_convention:
                "positive = hip extension, knee extension, ankle plantarflexion",
            groups: self
                .groups
                .iter()
                .map(|g| GroupReport {
                    muscle: g.muscle,
                    label: g.muscle.label(),
                    members: g
                        .members
                        .iter()
                        .map(|m| MemberWeight {
                            name: m.name.clone(),
                            weight: m.weight,
                        })
                        .collect(),
                    joints: g.joints.clone(),
                    terms: g.terms.clone(),
                    coefficients: g.coefficients.clone(),
                    fit_error: g.fit_error,
                    opensim_moment_arms_m: g.opensim_moment_arms_m,
                    paper_moment_arms_m: PerJoint::from_array(
                        paper_moment_arms_m[g.muscle.index()],
                    ),
                })
                .collect(),
        }
    }
}

/// Serialisable summary of a table for the CLI (`sitstand muscles [--json]`); its
/// [`Display`](fmt::Display) is the plain-text table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MuscleReport {
    pub source_name: String,
    pub digest: String,
    pub model_file: String,
    pub model_sha256: String,
    pub opensim_version: String,
    pub definition: String,
    pub variant: String,
    pub moment_arm_posture_deg: PerJoint,
    pub moment_arm_sign_convention: &'static str,
    pub groups: Vec<GroupReport>,
}

/// One group of a [`MuscleReport`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupReport {
    pub muscle: Muscle,
    pub label: &'static str,
    pub members: Vec<MemberWeight>,
    pub joints: Vec<Joint>,
    pub terms: Vec<String>,
    pub coefficients: Vec<f64>,
    pub fit_error: FitQuality,
    /// OpenSim (F0-weighted) at the table's posture, m.
    pub opensim_moment_arms_m: PerJoint,
    /// The paper's Table 1, m.
    pub paper_moment_arms_m: PerJoint,
}

/// A member muscle and its weight in the group.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MemberWeight {
    pub name: String,
    pub weight: f64,
}

impl fmt::Display for MuscleReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "muscle table {} (sha256 {})",
            self.source_name, self.digest
        )?;
        let variant = if self.variant.is_empty() {
            String::new()
        } else {
            format!(", variant {}", self.variant)
        };
        writeln!(
            f,
            "model {} (sha256 {}), OpenSim {}, definition {}{}",
            self.model_file, self.model_sha256, self.opensim_version, self.definition, variant
        )?;
        writeln!(
            f,
            "moment arms in m at hip {}°, knee {}°, ankle {}°; {}",
            self.moment_arm_posture_deg.hip,
            self.moment_arm_posture_deg.knee,
            self.moment_arm_posture_deg.ankle,
            self.moment_arm_sign_convention
        )?;
        writeln!(
            f,
            "fit errors: L~ fit minus model, on the valid range and on the sit-to-stand region"
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "{:<18} {:<6} {:>8} {:>8} {:>8}   {:>8} {:>8} {:>8} {:>8}   members (F0 weight)",
            "muscle", "joint", "OpenSim", "Table 1", "diff", "RMS", "max", "STS RMS", "STS max"
        )?;
        for g in &self.groups {
            let members = g
                .members
                .iter()
                .map(|m| format!("{} {:.2}", m.name, m.weight))
                .collect::<Vec<_>>()
                .join(", ");
            for (i, j) in g.joints.iter().enumerate() {
                let os = g.opensim_moment_arms_m.get(*j);
                let paper = g.paper_moment_arms_m.get(*j);
                let (name, tail) = if i == 0 {
                    let e = &g.fit_error;
                    (
                        g.muscle.key(),
                        format!(
                            "{:>8.4} {:>8.4} {:>8.4} {:>8.4}   {}",
                            e.valid_range.rms,
                            e.valid_range.max_abs,
                            e.sts_region.rms,
                            e.sts_region.max_abs,
                            members
                        ),
                    )
                } else {
                    ("", String::new())
                };
                let line = format!(
                    "{:<18} {:<6} {:>+8.4} {:>+8.4} {:>+8.4}   {}",
                    name,
                    j.key(),
                    os,
                    paper,
                    os - paper,
                    tail
                );
                writeln!(f, "{}", line.trim_end())?;
            }
        }
        Ok(())
    }
}
