//! Which foot — or the seat — each force plate is under, decided by position: the plate's
//! centre of pressure ([`crate::interop::grf`]) against the feet and hips the kinematics put in
//! the lab ([`super::plates`]).
//!
//! Rules (docs/measured.md §"Measured forces and the residual"), for each loaded plate, over the
//! motion frames at which it is loaded (F_y ≥ [`LOADED_FRACTION`] of its peak over the motion):
//! 1. **Under the feet** when its centre of pressure x lies within the feet's base of support,
//!    heel to toe of either foot ([`crate::body::Foot`]'s `heel_x_m`, `toe_x_m` from each ankle's
//!    median x) widened by [`FOOT_MARGIN_M`] on both sides.
//! 2. **Under the seat** when it lies behind both heels by more than [`FOOT_MARGIN_M`] and is
//!    nearer the hips (median hip-centre x) than the heels: under the pelvis.
//! 3. Anything else (ahead of the toes, or behind the heels but nearer them than the hips) is
//!    **undecided**.
//! 4. A plate under the feet is under the **right** foot when its centre of pressure z lies more
//!    than [`LATERAL_M`] along +Z from the pelvis (`pelvis_tz`, median over its loaded frames;
//!    OpenSim's +Z is the model's right when it faces +X), the **left** foot when more than
//!    [`LATERAL_M`] along −Z, and under **both** feet in between. Without `pelvis_tz` the
//!    midline is halfway between the outermost foot plates' z (when they are more than
//!    2·[`LATERAL_M`] apart; otherwise each is under both feet). Without any z, a single foot
//!    plate is under both feet, and several are undecided.
//! 5. A name that says right, left or seat ([`PlateLabel`]) must agree: a right/left name on a
//!    plate found under the other foot or the seat, or a seat name on a plate under the feet, is
//!    an error naming the plate. A right/left name on a plate found between the feet, or any
//!    name on an undecided plate, decides.
//! 6. Several plates under one foot (or the seat) are summed. A plate under both feet beside a
//!    plate under one foot is undecided (which share is whose?).
//! 7. An empty plate is ignored. A plate given by the caller (`PREFIX=right|left|seat|both|
//!    ignore`) takes what it is given, whatever its position or name.

use serde::{Deserialize, Serialize};

use super::coordinates::Side;
use crate::interop::grf::{
    GroundReactions, Plate, PlateLabel, EMPTY_PLATE_FRACTION, EMPTY_PLATE_N,
};
use crate::study::stats::median;

pub use crate::interop::grf::LOADED_FRACTION;

/// Margin around the feet's base of support within which a centre of pressure is under the
/// feet, and beyond which behind the heels it may be under the seat (m): half a shoe's width
/// beyond the model's heel and toe, for the soft tissue and shoe the model's foot leaves out.
pub const FOOT_MARGIN_M: f64 = 0.05;
/// Lateral distance from the pelvis beyond which a centre of pressure is under one foot (m):
/// half the hip joints' half-width of an adult (≈ 0.08 m in the Rajagopal and gait2392 models),
/// so a plate centred between feet at hip width is under both.
pub const LATERAL_M: f64 = 0.04;

/// Where a plate goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlateRole {
    Right,
    Left,
    /// Both feet on one plate (each leg takes half).
    Both,
    Seat,
    /// Not used: empty, or ignored by the caller.
    Ignored,
}

impl PlateRole {
    /// The values an assignment option takes.
    pub const ALLOWED: &'static str = "right|left|seat|both|ignore";

    pub fn key(self) -> &'static str {
        match self {
            PlateRole::Right => "right",
            PlateRole::Left => "left",
            PlateRole::Both => "both",
            PlateRole::Seat => "seat",
            PlateRole::Ignored => "ignore",
        }
    }

    /// What the role means, for a printout ("right foot", "seat", "ignored").
    pub fn describe(self) -> &'static str {
        match self {
            PlateRole::Right => "right foot",
            PlateRole::Left => "left foot",
            PlateRole::Both => "both feet",
            PlateRole::Seat => "seat",
            PlateRole::Ignored => "ignored",
        }
    }

    /// Parses an option value (`right`, `left`, `seat`, `both`, `ignore`).
    pub fn parse(value: &str) -> Option<PlateRole> {
        Some(match value.trim().to_ascii_lowercase().as_str() {
            "right" | "r" => PlateRole::Right,
            "left" | "l" => PlateRole::Left,
            "both" => PlateRole::Both,
            "seat" | "chair" => PlateRole::Seat,
            "ignore" | "ignored" | "none" => PlateRole::Ignored,
            _ => return None,
        })
    }
}

/// A plate's place given by the caller (`--plate PREFIX=ROLE`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlateChoice {
    pub prefix: String,
    pub role: PlateRole,
}

impl PlateChoice {
    /// Parses `PREFIX=ROLE`; the error says what is allowed.
    pub fn parse(text: &str) -> Result<PlateChoice, String> {
        let Some((p, r)) = text.split_once('=') else {
            return Err(format!(
                "'{text}' is not PREFIX=ROLE (e.g. ground_force_3=seat); ROLE is {}",
                PlateRole::ALLOWED
            ));
        };
        let prefix = p.trim();
        if prefix.is_empty() {
            return Err(format!("'{text}': the plate's prefix is empty"));
        }
        let role = PlateRole::parse(r).ok_or_else(|| {
            format!(
                "'{text}': '{}' is not a place for a plate; allowed: {}",
                r.trim(),
                PlateRole::ALLOWED
            )
        })?;
        Ok(PlateChoice {
            prefix: prefix.to_string(),
            role,
        })
    }
}

/// How a plate's place was decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlateRule {
    /// Its centre of pressure against the feet and hips (its name, if any, agrees).
    Position,
    /// Its name, where its position does not decide.
    Named,
    /// No load on it.
    Empty,
    /// Given by the caller.
    Given,
}

impl PlateRule {
    pub fn key(self) -> &'static str {
        match self {
            PlateRule::Position => "position",
            PlateRule::Named => "named",
            PlateRule::Empty => "empty",
            PlateRule::Given => "given",
        }
    }
}

/// One plate's place, stored and printed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlateAssignment {
    pub prefix: String,
    /// Where it goes (`right`, `left`, `both`, `seat`, `ignored`).
    pub side: PlateRole,
    pub rule: PlateRule,
    /// Why, in words ("centre of pressure 0.05 m ahead of the right ankle, 0.16 m right of the
    /// pelvis").
    pub reason: String,
    /// What its name says, if anything.
    pub label: Option<PlateLabel>,
    pub peak_force_n: f64,
    /// Median centre of pressure over its loaded rows (x, y, z; m, ground; z when recorded).
    pub centre_of_pressure_m: Option<[Option<f64>; 3]>,
}

/// The feet and hips in the lab at the motion's frames (m, ground).
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// Each leg's ankle-centre x.
    pub ankles_x_m: Vec<(Side, Vec<f64>)>,
    /// The hip centres' x (mean of the legs).
    pub hip_x_m: Vec<f64>,
    /// `pelvis_tz` as recorded, when the file has it.
    pub pelvis_z_m: Option<Vec<f64>>,
    /// The base of support from the ankle: heel (negative) and toe x (m).
    pub heel_x_m: f64,
    pub toe_x_m: f64,
}

/// Why plates cannot be assigned. Each names the plate; the caller adds its own option's
/// spelling to settle it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlateError {
    #[error(
        "plate '{prefix}' (given a place) is not in the force file, whose plates are: {plates}"
    )]
    Unknown { prefix: String, plates: String },
    #[error("plate '{prefix}' is named for the {label} but lies under the {found}: {reason}")]
    Contradicts {
        prefix: String,
        label: &'static str,
        found: &'static str,
        reason: String,
    },
    #[error("plate '{prefix}': cannot tell where it is: {reason}")]
    Undecided { prefix: String, reason: String },
}

impl PlateError {
    /// The plate at fault.
    pub fn prefix(&self) -> &str {
        match self {
            PlateError::Unknown { prefix, .. }
            | PlateError::Contradicts { prefix, .. }
            | PlateError::Undecided { prefix, .. } => prefix,
        }
    }
}

/// What the position alone says about a loaded plate.
enum Found {
    Feet {
        reason: String,
        ankle_dx: Vec<(Side, f64)>,
    },
    Seat(String),
    Undecided(String),
}

/// The frames at which a plate is loaded (F_y ≥ [`LOADED_FRACTION`] of its peak over the
/// motion); every frame when it is loaded at none of them.
fn loaded_frames(fy: &[f64]) -> Vec<usize> {
    let peak = fy
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let f: Vec<usize> = (0..fy.len())
        .filter(|&i| peak > 0.0 && fy[i] >= LOADED_FRACTION * peak)
        .collect();
    if f.is_empty() {
        (0..fy.len()).collect()
    } else {
        f
    }
}

fn sagittal(plate: &Plate, frames: &[usize], place: &Placement) -> Found {
    let Some([cx, _]) = plate.centre_of_pressure_m else {
        return Found::Undecided("it has no centre of pressure".into());
    };
    let at = |v: &[f64]| {
        median(frames.iter().filter_map(|&i| v.get(i).copied()).collect()).unwrap_or(f64::NAN)
    };
    let ankles: Vec<(Side, f64)> = place.ankles_x_m.iter().map(|(s, v)| (*s, at(v))).collect();
    let hip = at(&place.hip_x_m);
    let heel = ankles
        .iter()
        .map(|a| a.1 + place.heel_x_m)
        .fold(f64::INFINITY, f64::min);
    let toe = ankles
        .iter()
        .map(|a| a.1 + place.toe_x_m)
        .fold(f64::NEG_INFINITY, f64::max);
    if !(heel.is_finite() && toe.is_finite()) {
        return Found::Undecided("the feet have no place in the lab".into());
    }
    let ahead = |d: f64| {
        if d >= 0.0 {
            format!("{d:.2} m ahead of")
        } else {
            format!("{:.2} m behind", -d)
        }
    };
    if cx >= heel - FOOT_MARGIN_M && cx <= toe + FOOT_MARGIN_M {
        return Found::Feet {
            reason: format!("centre of pressure x {cx:.2} m, within the feet (heel {heel:.2} to toe {toe:.2} m)"),
            ankle_dx: ankles.iter().map(|(s, a)| (*s, cx - a)).collect(),
        };
    }
    let mean_ankle = ankles.iter().map(|a| a.1).sum::<f64>() / ankles.len() as f64;
    if cx < heel - FOOT_MARGIN_M && hip.is_finite() && (cx - hip).abs() <= (cx - heel).abs() {
        return Found::Seat(format!(
            "centre of pressure {} the ankles, {:.2} m from the hips (x {cx:.2} m; hips {hip:.2} m)",
            ahead(cx - mean_ankle),
            (cx - hip).abs()
        ));
    }
    Found::Undecided(format!(
        "its centre of pressure (x {cx:.2} m) is {} the ankles: {}",
        ahead(cx - mean_ankle),
        if cx > toe {
            format!(
                "{:.2} m ahead of the toes, under neither foot nor the pelvis",
                cx - toe
            )
        } else if hip.is_finite() {
            format!(
                "{:.2} m behind the heels but nearer them than the hips ({:.2} m), neither under a foot nor under the pelvis",
                heel - cx,
                (cx - hip).abs()
            )
        } else {
            format!(
                "{:.2} m behind the heels, and the hips have no place",
                heel - cx
            )
        }
    ))
}

/// Assigns every plate of `grf`. `fy_at_frames[k]` is plate k's F_y at the motion's frames.
pub fn assign(
    grf: &GroundReactions,
    fy_at_frames: &[Vec<f64>],
    place: &Placement,
    given: &[PlateChoice],
) -> Result<Vec<PlateAssignment>, PlateError> {
    for g in given {
        if !grf.plates.iter().any(|p| p.prefix == g.prefix) {
            return Err(PlateError::Unknown {
                prefix: g.prefix.clone(),
                plates: grf
                    .plates
                    .iter()
                    .map(|p| p.prefix.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
    }
    let largest = grf
        .plates
        .iter()
        .map(|p| p.peak_force_n)
        .fold(0.0f64, f64::max);
    // First pass: given, empty, seat or feet (with the loaded frames' pelvis z and CoP z).
    struct Pending {
        k: usize,
        reason: String,
        ankle_dx: Vec<(Side, f64)>,
        dz: Option<f64>,
        z: Option<f64>,
    }
    let mut out: Vec<Option<PlateAssignment>> = vec![None; grf.plates.len()];
    let mut feet: Vec<Pending> = Vec::new();
    let mut undecided: Vec<(usize, String)> = Vec::new();
    for (k, p) in grf.plates.iter().enumerate() {
        let cop = p
            .centre_of_pressure_m
            .map(|[x, y]| [Some(x), Some(y), p.centre_of_pressure_z_m]);
        let mk = |side, rule, reason: String| PlateAssignment {
            prefix: p.prefix.clone(),
            side,
            rule,
            reason,
            label: p.label,
            peak_force_n: p.peak_force_n,
            centre_of_pressure_m: cop,
        };
        if let Some(g) = given.iter().rev().find(|g| g.prefix == p.prefix) {
            out[k] = Some(mk(
                g.role,
                PlateRule::Given,
                format!("given: {}={}", p.prefix, g.role.key()),
            ));
            continue;
        }
        if p.empty {
            out[k] = Some(mk(
                PlateRole::Ignored,
                PlateRule::Empty,
                format!(
                    "peak |F| {:.1} N, below {EMPTY_PLATE_N} N and {:.0} % of the largest plate's {:.0} N",
                    p.peak_force_n,
                    100.0 * EMPTY_PLATE_FRACTION,
                    largest
                ),
            ));
            continue;
        }
        let frames = loaded_frames(fy_at_frames.get(k).map_or(&[][..], |v| v.as_slice()));
        match sagittal(p, &frames, place) {
            Found::Seat(reason) => match p.label {
                Some(l @ (PlateLabel::Right | PlateLabel::Left)) => {
                    return Err(PlateError::Contradicts {
                        prefix: p.prefix.clone(),
                        label: if l == PlateLabel::Right {
                            "right foot"
                        } else {
                            "left foot"
                        },
                        found: "seat",
                        reason,
                    })
                }
                _ => out[k] = Some(mk(PlateRole::Seat, PlateRule::Position, reason)),
            },
            Found::Feet { reason, ankle_dx } => {
                if p.label == Some(PlateLabel::Seat) {
                    return Err(PlateError::Contradicts {
                        prefix: p.prefix.clone(),
                        label: "seat",
                        found: "feet",
                        reason,
                    });
                }
                let dz = match (&place.pelvis_z_m, p.centre_of_pressure_z_m) {
                    (Some(pz), Some(z)) => {
                        let m = median(frames.iter().filter_map(|&i| pz.get(i).copied()).collect())
                            .unwrap_or(f64::NAN);
                        m.is_finite().then_some(z - m)
                    }
                    _ => None,
                };
                feet.push(Pending {
                    k,
                    reason,
                    ankle_dx,
                    dz,
                    z: p.centre_of_pressure_z_m,
                });
            }
            Found::Undecided(reason) => match p.label {
                Some(l) => {
                    let side = match l {
                        PlateLabel::Right => PlateRole::Right,
                        PlateLabel::Left => PlateRole::Left,
                        PlateLabel::Seat => PlateRole::Seat,
                    };
                    out[k] = Some(mk(
                        side,
                        PlateRule::Named,
                        format!("named; its position does not decide: {reason}"),
                    ))
                }
                None => undecided.push((k, reason)),
            },
        }
    }
    if let Some((k, reason)) = undecided.into_iter().next() {
        return Err(PlateError::Undecided {
            prefix: grf.plates[k].prefix.clone(),
            reason,
        });
    }
    // Lateral: the midline is the pelvis when recorded, else halfway between the outermost
    // foot plates (when they are apart).
    let zs: Vec<f64> = feet.iter().filter_map(|f| f.z).collect();
    let relative_mid = (zs.len() >= 2 && zs.len() == feet.len()).then(|| {
        0.5 * (zs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            + zs.iter().copied().fold(f64::INFINITY, f64::min))
    });
    let n_feet = feet.len();
    for f in feet {
        let p = &grf.plates[f.k];
        let (offset, from) = match (f.dz, relative_mid, f.z) {
            (Some(d), _, _) => (Some(d), "the pelvis"),
            (None, Some(m), Some(z)) => (Some(z - m), "the feet plates' midline"),
            _ => (None, ""),
        };
        let found = match offset {
            Some(d) if d > LATERAL_M => PlateRole::Right,
            Some(d) if d < -LATERAL_M => PlateRole::Left,
            _ => PlateRole::Both,
        };
        let lateral = match offset {
            Some(d) if d.abs() > LATERAL_M => format!(
                ", {:.2} m {} of {from}",
                d.abs(),
                if d > 0.0 { "right" } else { "left" }
            ),
            Some(d) => format!(", {:.2} m from {from}: between the feet", d.abs()),
            None => ", no lateral position (no centre of pressure z or pelvis_tz)".into(),
        };
        let side_dx = |side: Side| {
            f.ankle_dx.iter().find(|(s, _)| *s == side).map(|(_, d)| {
                format!(
                    "centre of pressure {:.2} m {} the {} ankle",
                    d.abs(),
                    if *d >= 0.0 { "ahead of" } else { "behind" },
                    side.key()
                )
            })
        };
        // Without any lateral position, several foot plates cannot be told apart by position.
        let named = p.label.and_then(|l| match l {
            PlateLabel::Right => Some(PlateRole::Right),
            PlateLabel::Left => Some(PlateRole::Left),
            PlateLabel::Seat => None,
        });
        let (side, rule, reason) = match (found, named) {
            (PlateRole::Both, Some(n)) => (
                n,
                PlateRule::Named,
                format!("named; {}{lateral}", f.reason),
            ),
            (PlateRole::Both, None) if offset.is_none() && n_feet > 1 => {
                return Err(PlateError::Undecided {
                    prefix: p.prefix.clone(),
                    reason: format!(
                        "{n_feet} plates under the feet and no lateral position to tell them apart (a plate without a centre of pressure z, and no pelvis_tz)"
                    ),
                })
            }
            (PlateRole::Both, None) => (
                PlateRole::Both,
                PlateRule::Position,
                format!("{}{lateral}", f.reason),
            ),
            (s, Some(n)) if s != n => {
                return Err(PlateError::Contradicts {
                    prefix: p.prefix.clone(),
                    label: if n == PlateRole::Right { "right foot" } else { "left foot" },
                    found: if s == PlateRole::Right { "right foot" } else { "left foot" },
                    reason: format!("{}{lateral}", f.reason),
                })
            }
            (s, _) => {
                let side = if s == PlateRole::Right { Side::Right } else { Side::Left };
                (
                    s,
                    PlateRule::Position,
                    format!(
                        "{}{lateral}",
                        side_dx(side).unwrap_or_else(|| f.reason.clone())
                    ),
                )
            }
        };
        debug_assert!(side != PlateRole::Seat);
        out[f.k] = Some(PlateAssignment {
            prefix: p.prefix.clone(),
            side,
            rule,
            reason,
            label: p.label,
            peak_force_n: p.peak_force_n,
            centre_of_pressure_m: p
                .centre_of_pressure_m
                .map(|[x, y]| [Some(x), Some(y), p.centre_of_pressure_z_m]),
        });
    }
    let out: Vec<PlateAssignment> = out
        .into_iter()
        .map(|a| a.expect("every plate assigned"))
        .collect();
    // A plate under both feet beside one under a single foot: whose share is whose?
    if let Some(both) = out
        .iter()
        .find(|a| a.side == PlateRole::Both && a.rule != PlateRule::Given)
    {
        if let Some(one) = out
            .iter()
            .find(|a| matches!(a.side, PlateRole::Right | PlateRole::Left))
        {
            return Err(PlateError::Undecided {
                prefix: both.prefix.clone(),
                reason: format!(
                    "it lies between the feet ({}) while plate '{}' is under the {} alone",
                    both.reason,
                    one.prefix,
                    one.side.describe()
                ),
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
#[path = "plate_assignment_tests.rs"]
mod tests;
