//! Validation of a deserialised table: every range and consistency check, with errors naming the
//! file, the group and the field (a dotted path relative to the group); then the table is
//! assembled, its groups in [`Muscle::ALL`] order and their quadratics built.

use super::load::{MuscleTableError, TableFile, FORMAT_NAME, FORMAT_VERSION};
use super::model::{FitError, GroupFit, MuscleTable, Quadratic};
use crate::joint::Joint;
use crate::muscle::{Muscle, MUSCLE_COUNT};

type Result<T, E = MuscleTableError> = std::result::Result<T, E>;

/// Largest maximum isometric force of a group or member (N): the largest group of the
/// Rajagopal models, the vastus, has 9594 N; ten times that is no human muscle.
pub const MAX_FORCE_N: f64 = 1e5;
/// Largest optimal fibre length or tendon slack length (m): the longest human muscle-tendon
/// units (sartorius, hamstrings) are about half a metre.
pub const MAX_LENGTH_M: f64 = 1.0;
/// Largest maximum contraction velocity (optimal fibre lengths per second; the models use 10).
pub const MAX_VELOCITY_LO_PER_S: f64 = 100.0;
/// Largest foot rotation per radian of the ankle coordinate (Rajagopal: 0.983).
pub const MAX_ANKLE_SAGITTAL_FACTOR: f64 = 2.0;
/// The fit domain of every joint lies within ±π rad: no joint turns further.
pub const DOMAIN_LIMIT_RAD: f64 = std::f64::consts::PI;
/// Largest |L̃| a group's quadratic may reach over its fit domain. The fits of the Rajagopal
/// models stay within [-0.04, 1.93] (the rectus femoris extrapolates slightly below zero in a
/// corner of the domain); a fit reaching 5 optimal fibre lengths is no fit of a muscle.
pub const MAX_FIT_ABS: f64 = 5.0;

/// Error context: the file and, inside a group, the group's key.
#[derive(Clone, Copy)]
struct Ctx<'a> {
    source: &'a str,
    group: Option<&'a str>,
}

impl Ctx<'_> {
    fn err(&self, field: Option<&str>, message: impl Into<String>) -> MuscleTableError {
        MuscleTableError::Invalid {
            source_name: self.source.to_owned(),
            group: self.group.map(str::to_owned),
            field: field.map(str::to_owned),
            message: message.into(),
        }
    }

    fn positive(&self, field: &str, x: f64) -> Result<()> {
        if x > 0.0 {
            Ok(())
        } else {
            Err(self.err(Some(field), format!("must be positive, found {x}")))
        }
    }

    fn non_negative(&self, field: &str, x: f64) -> Result<()> {
        if x >= 0.0 {
            Ok(())
        } else {
            Err(self.err(Some(field), format!("must not be negative, found {x}")))
        }
    }

    /// A positive value of at most `max` (the largest any human muscle has, with a margin:
    /// [`MAX_FORCE_N`] and the others below).
    fn positive_at_most(&self, field: &str, x: f64, max: f64) -> Result<()> {
        self.positive(field, x)?;
        if x <= max {
            Ok(())
        } else {
            Err(self.err(
                Some(field),
                format!("found {x}; allowed: (0, {max}] (no human muscle has more)"),
            ))
        }
    }

    /// A pennation angle in [0, π/2).
    fn pennation(&self, field: &str, a: f64) -> Result<()> {
        self.non_negative(field, a)?;
        if a < std::f64::consts::FRAC_PI_2 {
            Ok(())
        } else {
            Err(self.err(Some(field), format!("must be below pi/2, found {a}")))
        }
    }
}

fn joint_list(joints: &[Joint]) -> String {
    let keys: Vec<&str> = joints.iter().map(|j| j.key()).collect();
    format!("[{}]", keys.join(", "))
}

/// Expected term names for the group's joints, in coefficient order (module docs).
pub(super) fn expected_terms(joints: &[Joint]) -> Vec<String> {
    match joints {
        [x] => vec!["1".into(), x.key().into(), format!("{}^2", x.key())],
        [x, y] => vec![
            "1".into(),
            x.key().into(),
            y.key().into(),
            format!("{}^2", x.key()),
            format!("{}^2", y.key()),
            format!("{}*{}", x.key(), y.key()),
        ],
        _ => Vec::new(),
    }
}

impl TableFile {
    /// Checks every value and assembles the table (groups in [`Muscle::ALL`] order); the digest
    /// is left empty for the caller.
    pub(super) fn validate(self, source_name: &str) -> Result<MuscleTable> {
        let ctx = Ctx {
            source: source_name,
            group: None,
        };
        if self.format != FORMAT_NAME {
            return Err(ctx.err(
                Some("format"),
                format!("expected '{FORMAT_NAME}', found '{}'", self.format),
            ));
        }
        if self.format_version != FORMAT_VERSION {
            return Err(ctx.err(
                Some("format_version"),
                format!(
                    "this sitstand reads version {FORMAT_VERSION}, found {}",
                    self.format_version
                ),
            ));
        }
        let definition = self.definition.name;
        if definition != "equilibrium" && definition != "rigid_tendon" {
            return Err(ctx.err(
                Some("definition.name"),
                format!("expected 'equilibrium' or 'rigid_tendon', found '{definition}'"),
            ));
        }
        let angles = self.angles;
        if angles.units != "rad" {
            return Err(ctx.err(
                Some("angles.units"),
                format!("expected 'rad', found '{}'", angles.units),
            ));
        }
        if angles.ankle_mapping != "coordinate" && angles.ankle_mapping != "sagittal" {
            return Err(ctx.err(
                Some("angles.ankle_mapping"),
                format!(
                    "expected 'coordinate' or 'sagittal', found '{}'",
                    angles.ankle_mapping
                ),
            ));
        }
        ctx.positive_at_most(
            "angles.ankle_sagittal_factor",
            angles.ankle_sagittal_factor,
            MAX_ANKLE_SAGITTAL_FACTOR,
        )?;

        let d = self.fit.domain_rad;
        let mut fit_domain_rad = [[0.0; 2]; 3];
        for (j, v) in Joint::ALL.into_iter().zip([d.hip, d.knee, d.ankle]) {
            match v[..] {
                [lo, hi] if lo < hi && lo >= -DOMAIN_LIMIT_RAD && hi <= DOMAIN_LIMIT_RAD => {
                    fit_domain_rad[j.index()] = [lo, hi]
                }
                [lo, hi] if lo < hi => {
                    return Err(ctx.err(
                        Some(&format!("fit.domain_rad.{}", j.key())),
                        format!(
                            "found {v:?}; allowed: within [-{DOMAIN_LIMIT_RAD:.4}, {DOMAIN_LIMIT_RAD:.4}] rad (no joint turns further)"
                        ),
                    ))
                }
                _ => {
                    return Err(ctx.err(
                        Some(&format!("fit.domain_rad.{}", j.key())),
                        format!("expected [low, high] with low < high, found {v:?}"),
                    ))
                }
            }
        }

        let mut slots: [Option<(GroupFit, Quadratic)>; MUSCLE_COUNT] = Default::default();
        for (i, group) in self.groups.into_iter().enumerate() {
            let m = group.muscle;
            let gctx = Ctx {
                source: source_name,
                group: Some(m.key()),
            };
            if slots[m.index()].is_some() {
                return Err(gctx.err(
                    None,
                    format!("appears more than once in 'groups' (again at groups[{i}])"),
                ));
            }
            let quadratic = validate_group(gctx, &group)?;
            fit_within_bounds(gctx, &group.joints, &quadratic, &fit_domain_rad)?;
            slots[m.index()] = Some((group, quadratic));
        }
        let mut groups = Vec::with_capacity(MUSCLE_COUNT);
        let mut fits = [Quadratic::One { x: 0, c: [0.0; 3] }; MUSCLE_COUNT];
        for (m, slot) in Muscle::ALL.into_iter().zip(slots) {
            let Some((g, q)) = slot else {
                return Err(Ctx {
                    source: source_name,
                    group: Some(m.key()),
                }
                .err(
                    None,
                    "missing from 'groups' (a table needs all eight groups)",
                ));
            };
            fits[m.index()] = q;
            groups.push(g);
        }

        Ok(MuscleTable {
            source_name: source_name.to_owned(),
            digest: String::new(),
            source: self.source,
            definition,
            ankle_mapping: angles.ankle_mapping,
            ankle_sagittal_factor: angles.ankle_sagittal_factor,
            fit_domain_rad,
            moment_arm_posture_deg: self.moment_arms.posture_deg,
            groups,
            fits,
            moment_arms: None,
        })
    }
}

fn validate_fit_error(ctx: Ctx, path: &str, e: &FitError) -> Result<()> {
    ctx.non_negative(&format!("{path}.rms"), e.rms)?;
    ctx.non_negative(&format!("{path}.max_abs"), e.max_abs)?;
    if e.points == 0 {
        return Err(ctx.err(Some(&format!("{path}.points")), "must be at least 1"));
    }
    if e.rms > e.max_abs * (1.0 + 1e-9) {
        return Err(ctx.err(
            Some(&format!("{path}.rms")),
            format!("exceeds max_abs {}", e.max_abs),
        ));
    }
    Ok(())
}

/// Checks one group (field paths relative to it) and returns its quadratic.
fn validate_group(ctx: Ctx, g: &GroupFit) -> Result<Quadratic> {
    let expected_joints = g.muscle.joints();
    if g.joints != expected_joints {
        return Err(ctx.err(
            Some("joints"),
            format!(
                "expected {} for {}, found {}",
                joint_list(expected_joints),
                g.muscle.key(),
                joint_list(&g.joints)
            ),
        ));
    }
    let n_terms = if g.joints.len() == 1 { 3 } else { 6 };
    if g.coefficients.len() != n_terms {
        return Err(ctx.err(
            Some("coefficients"),
            format!(
                "expected {n_terms} terms for joints {}, found {}",
                joint_list(&g.joints),
                g.coefficients.len()
            ),
        ));
    }
    let want = expected_terms(&g.joints);
    if g.terms != want {
        return Err(ctx.err(
            Some("terms"),
            format!(
                "expected {want:?} (the coefficient order), found {:?}",
                g.terms
            ),
        ));
    }
    let quadratic = Quadratic::new(&g.joints, &g.coefficients)
        .ok_or_else(|| ctx.err(Some("joints"), "expected one or two joints"))?;

    validate_fit_error(ctx, "fit_error.valid_range", &g.fit_error.valid_range)?;
    validate_fit_error(ctx, "fit_error.sts_region", &g.fit_error.sts_region)?;

    for (i, c) in g.check_points.iter().enumerate() {
        if c.angles_rad.len() != g.joints.len() {
            return Err(ctx.err(
                Some(&format!("check_points[{i}].angles_rad")),
                format!(
                    "expected {} angles for joints {}, found {}",
                    g.joints.len(),
                    joint_list(&g.joints),
                    c.angles_rad.len()
                ),
            ));
        }
        ctx.positive(&format!("check_points[{i}].model"), c.model)?;
    }

    for (i, m) in g.members.iter().enumerate() {
        let at = |key: &str| format!("members[{i}].{key}");
        if m.name.is_empty() {
            return Err(ctx.err(Some(&at("name")), "must not be empty"));
        }
        if g.members[..i].iter().any(|o| o.name == m.name) {
            return Err(ctx.err(Some(&at("name")), format!("'{}' is listed twice", m.name)));
        }
        ctx.positive(&at("weight"), m.weight)?;
        if m.weight > 1.0 {
            return Err(ctx.err(
                Some(&at("weight")),
                format!("must not exceed 1, found {}", m.weight),
            ));
        }
        ctx.positive_at_most(
            &at("max_isometric_force_n"),
            m.max_isometric_force_n,
            MAX_FORCE_N,
        )?;
        ctx.positive_at_most(
            &at("optimal_fibre_length_m"),
            m.optimal_fibre_length_m,
            MAX_LENGTH_M,
        )?;
        ctx.positive_at_most(
            &at("tendon_slack_length_m"),
            m.tendon_slack_length_m,
            MAX_LENGTH_M,
        )?;
        ctx.pennation(
            &at("pennation_angle_at_optimal_rad"),
            m.pennation_angle_at_optimal_rad,
        )?;
        ctx.positive_at_most(
            &at("max_contraction_velocity_lo_per_s"),
            m.max_contraction_velocity_lo_per_s,
            MAX_VELOCITY_LO_PER_S,
        )?;
    }
    if g.members.is_empty() {
        return Err(ctx.err(Some("members"), "a group needs at least one member"));
    }
    let weight_sum: f64 = g.members.iter().map(|m| m.weight).sum();
    if (weight_sum - 1.0).abs() > 1e-6 {
        return Err(ctx.err(
            Some("members"),
            format!("weights must sum to 1, found {weight_sum}"),
        ));
    }

    ctx.positive_at_most(
        "optimal_fibre_length_m",
        g.optimal_fibre_length_m,
        MAX_LENGTH_M,
    )?;
    ctx.positive_at_most(
        "tendon_slack_length_m",
        g.tendon_slack_length_m,
        MAX_LENGTH_M,
    )?;
    ctx.positive_at_most(
        "max_isometric_force_n",
        g.max_isometric_force_n,
        MAX_FORCE_N,
    )?;
    ctx.pennation(
        "pennation_angle_at_optimal_rad",
        g.pennation_angle_at_optimal_rad,
    )?;
    ctx.positive_at_most(
        "max_contraction_velocity_lo_per_s",
        g.max_contraction_velocity_lo_per_s,
        MAX_VELOCITY_LO_PER_S,
    )?;
    Ok(quadratic)
}

/// The group's fibre-length ratio stays within ±[`MAX_FIT_ABS`] on a 9 × 9 lattice of its fit
/// domain (its joints' ranges). Nine values per joint determine a quadratic, so one bounded on
/// the lattice is bounded over the domain, within a small factor; huge coefficients would
/// otherwise give infinite fibre lengths and forces.
fn fit_within_bounds(
    ctx: Ctx,
    joints: &[Joint],
    q: &Quadratic,
    domain: &[[f64; 2]; 3],
) -> Result<()> {
    const N: usize = 8;
    let at = |j: Joint, k: usize| {
        let [lo, hi] = domain[j.index()];
        lo + (hi - lo) * k as f64 / N as f64
    };
    let (first, second) = (joints[0], joints.get(1).copied());
    for a in 0..=N {
        for b in 0..=if second.is_some() { N } else { 0 } {
            let mut angles = [0.0; 3];
            angles[first.index()] = at(first, a);
            if let Some(s) = second {
                angles[s.index()] = at(s, b);
            }
            let l = q.value(&angles);
            if !l.is_finite() || l.abs() > MAX_FIT_ABS {
                let where_ = joints
                    .iter()
                    .map(|j| format!("{} {:.4}", j.key(), angles[j.index()]))
                    .collect::<Vec<_>>()
                    .join(", ");
                return Err(ctx.err(
                    Some("coefficients"),
                    format!(
                        "the fit gives a fibre-length ratio of {l:e} at {where_} rad, inside the fit domain; allowed: within ±{MAX_FIT_ABS}"
                    ),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_message_names_file_group_and_field() {
        let e = Ctx {
            source: "x.json",
            group: Some("vastus"),
        }
        .err(
            Some("coefficients"),
            "expected 3 terms for joints [knee], found 6",
        );
        assert_eq!(
            e.to_string(),
            "muscle table 'x.json': group 'vastus': field 'coefficients': expected 3 terms for joints [knee], found 6"
        );
    }
}
