//! Ground reactions from an OpenSim external-loads file (`.mot`/`.sto`): any number of force
//! plates, found by the column conventions labs write.
//!
//! **Columns.** A plate is a set of columns sharing a key `P`: its force (N, acting on the body,
//! in ground), its point of application (m, in ground) and, optionally, a free torque about that
//! point (N·m). Recognised labels (suffixes case-sensitive, as OpenSim reads them):
//! - OpenSim's ExternalLoads convention: `P_vx P_vy P_vz` (force), `P_px P_py P_pz` (point),
//!   `P_mx P_my P_mz` (torque) — e.g. `ground_force_vx`, `1_ground_force_vx`,
//!   `ground_force_1_vx`, `R_ground_force_vx`, `ground_force_r_vx`, `ground_force_calcn_r_vx`
//!   (AddBiomechanics, OpenCap), `pelvis_force_vx`, `chair_ground_force_vx`;
//! - torques named apart, `P'_x P'_y P'_z` or `P'_mx …`, with `P'` the key with its first
//!   `force` replaced by `torque` or `moment`: `ground_torque_x`, `1_ground_torque_x`,
//!   `ground_moment_1_mx` (OpenSim's `osimC3D` MATLAB utility, which writes
//!   `ground_force_N_v*`, `ground_force_N_p*`, `ground_moment_N_m*` for plate N of a C3D file);
//! - a C3D file flattened by OpenSim's `C3DFileAdapter` (`f1 m1 p1 f2 …`, the force, moment and
//!   point of each plate) with `TimeSeriesTableVec3::flatten`'s default suffixes `_1 _2 _3` or
//!   the `_x _y _z` its examples use: `f1_1 … p1_3 … m1_3`, `f1_x … m1_z`. The plate is called
//!   `f1`. (The lab's Z-up axes must have been rotated to OpenSim's Y up, as `osimC3D` does.)
//!
//! Needed per plate: the force's x and y and the point's x and y; the z columns are optional
//! (without `P_pz` the plate's side cannot be told from its position).
//!
//! **Names.** A key's `_`-separated tokens (any case) may say where the plate is:
//! `r`/`right` → the right foot, `l`/`left` → the left foot, `chair`/`seat`/`pelvis`/`bench`/
//! `stool` → the seat. A key whose tokens say two different places says nothing. Numbers
//! (`ground_force_1`, `f1`) say nothing. Which foot or seat a plate is under is decided later,
//! from the kinematics (`crate::recording::plate_assignment`); a name must agree with it.
//!
//! **Empty plates.** A plate is *empty* — no one stood or sat on it — when its peak |F| over the
//! file is below [`EMPTY_PLATE_N`] **and** at most [`EMPTY_PLATE_FRACTION`] of the largest
//! plate's peak: both a small load in absolute terms and a negligible one beside the others. A
//! file whose largest plate peaks below [`EMPTY_PLATE_N`] is refused (no one was on it).
//!
//! **Centre of pressure.** Each loaded plate's centre of pressure is the median of its recorded
//! point over its *loaded rows*: the rows whose F_y is at least [`LOADED_FRACTION`] of the plate's
//! peak F_y (robust to the noise of the point where the load is small).
//!
//! sitstand's model is sagittal: each plate is kept as its force (F_x, F_y) and its moment about
//! the ground origin, M_z = p_x F_y − p_y F_x + T_z (N·m), quantities that are linear in the
//! recorded values and so can be filtered and interpolated safely even where F_y and hence the
//! centre of pressure vanish.

use std::collections::BTreeMap;

use thiserror::Error;

use super::sto::{Layout, StoTable};

/// A plate whose peak |F| is below this (N) and at most [`EMPTY_PLATE_FRACTION`] of the largest
/// plate's peak is empty: 20 N is 2 kg, about a tenth of what either foot of a seated adult
/// carries, and ten times the drift of a zeroed plate.
pub const EMPTY_PLATE_N: f64 = 20.0;
/// … the share of the largest plate's peak below which a plate is negligible beside it.
pub const EMPTY_PLATE_FRACTION: f64 = 0.05;
/// Rows whose F_y reaches this share of the plate's peak F_y are its loaded rows (centre of
/// pressure, and the frames at which the plate is placed under a foot or the seat).
pub const LOADED_FRACTION: f64 = 0.25;
/// A recorded point beyond this (m) from the lab origin is taken for millimetres.
pub const MAX_POINT_M: f64 = 10.0;
/// A recorded force (N) or torque (N·m) component beyond this is refused: 10 tonnes, a hundred
/// body weights — another unit, or not a force plate.
pub const MAX_LOAD: f64 = 1e5;

/// Where a plate's name says it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlateLabel {
    Right,
    Left,
    Seat,
}

impl PlateLabel {
    pub fn key(self) -> &'static str {
        match self {
            PlateLabel::Right => "right",
            PlateLabel::Left => "left",
            PlateLabel::Seat => "seat",
        }
    }
}

/// One plate's load over the file's rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Plate {
    /// Its key (`ground_force_1`, `f1`): what the plate is called in messages and options.
    pub prefix: String,
    /// What its name says (`None`: unlabelled, e.g. numbered).
    pub label: Option<PlateLabel>,
    pub force_x_n: Vec<f64>,
    pub force_y_n: Vec<f64>,
    /// Moment about the ground origin, about +Z (N·m).
    pub moment_z_nm: Vec<f64>,
    /// Peak |F| over the file (N; F_z included when recorded).
    pub peak_force_n: f64,
    /// Empty (no load): see the module's rule.
    pub empty: bool,
    /// Rows counted as loaded (F_y ≥ [`LOADED_FRACTION`] of its peak F_y).
    pub loaded_rows: usize,
    /// Median recorded point over the loaded rows: x, y (m, ground); `None` for an empty plate.
    pub centre_of_pressure_m: Option<[f64; 2]>,
    /// … and its z (m; `None` without a `_pz` column or loaded rows). +Z is the model's right
    /// when it faces +X.
    pub centre_of_pressure_z_m: Option<f64>,
}

/// The plates of a force file, in the order of their first column.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundReactions {
    pub time_s: Vec<f64>,
    pub plates: Vec<Plate>,
}

impl GroundReactions {
    /// The plates that carry load.
    pub fn loaded(&self) -> impl Iterator<Item = &Plate> {
        self.plates.iter().filter(|p| !p.empty)
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum GrfError {
    #[error("line {line}: no force plate columns (a plate P needs P_vx, P_vy, P_px, P_py, e.g. ground_force_1_vx … ground_force_1_py, or a flattened C3D table's f1_1, f1_2, p1_1, p1_2); the file has: {available}")]
    NoPlates { line: usize, available: String },
    #[error("line {line}: plate '{prefix}' has {missing} (a plate needs its force's x and y and its point's x and y)")]
    Incomplete {
        line: usize,
        prefix: String,
        missing: String,
    },
    #[error("line {line}: columns '{a}' and '{b}' both give plate '{prefix}''s {what}")]
    Duplicate {
        line: usize,
        prefix: String,
        what: String,
        a: String,
        b: String,
    },
    #[error("line {line}, column {column} ({label}): centre of pressure {value} m is beyond {MAX_POINT_M} m; are the points in millimetres? OpenSim expects metres")]
    Millimetres {
        line: usize,
        column: usize,
        label: String,
        value: f64,
    },
    #[error("line {line}, column {column} ({label}): {value} is beyond {MAX_LOAD} (N or N·m): is it in another unit, or not a force plate's?")]
    TooLarge {
        line: usize,
        column: usize,
        label: String,
        value: f64,
    },
    #[error("line {line}: no plate carries load: the largest peak |F| is {largest_n:.1} N (plates {prefixes}), below {EMPTY_PLATE_N} N; is this the recording's force file?")]
    NoLoad {
        line: usize,
        largest_n: f64,
        prefixes: String,
    },
    #[error("line {line}: plate '{prefix}' carries load (peak |F| {peak_n:.0} N) but its vertical force F_y is never positive (largest {peak_fy_n:.1} N); OpenSim's ground has Y up and the force acts on the body: is the file Z-up, or the force the one on the plate?")]
    NotUpward {
        line: usize,
        prefix: String,
        peak_n: f64,
        peak_fy_n: f64,
    },
}

/// Where the `_`-separated tokens of a key say the plate is (see the module's rule).
pub fn label_of(prefix: &str) -> Option<PlateLabel> {
    let mut found = None;
    for t in prefix.split('_') {
        let l = match t.to_ascii_lowercase().as_str() {
            "r" | "right" => PlateLabel::Right,
            "l" | "left" => PlateLabel::Left,
            "chair" | "seat" | "pelvis" | "bench" | "stool" => PlateLabel::Seat,
            _ => continue,
        };
        match found {
            None => found = Some(l),
            Some(f) if f == l => {}
            Some(_) => return None,
        }
    }
    found
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Quantity {
    Force,
    Point,
    Torque,
}

impl Quantity {
    fn name(self) -> &'static str {
        match self {
            Quantity::Force => "force",
            Quantity::Point => "point",
            Quantity::Torque => "torque",
        }
    }
}

/// A label's plate key (for torques: the key as written, resolved later), quantity and axis.
fn classify(label: &str) -> Option<(String, Quantity, usize)> {
    let axis = |c: char| match c {
        'x' | '1' => Some(0),
        'y' | '2' => Some(1),
        'z' | '3' => Some(2),
        _ => None,
    };
    // C3DFileAdapter, flattened: f1_1, p2_y, m3_z.
    if let Some((head, tail)) = label.rsplit_once('_') {
        let mut hc = head.chars();
        let q = match hc.next() {
            Some('f') => Some(Quantity::Force),
            Some('p') => Some(Quantity::Point),
            Some('m') => Some(Quantity::Torque),
            _ => None,
        };
        let digits = hc.as_str();
        if let (Some(q), true, [c]) = (
            q,
            !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()),
            tail.chars().collect::<Vec<_>>().as_slice(),
        ) {
            if let Some(a) = axis(*c) {
                return Some((format!("f{digits}"), q, a));
            }
        }
    }
    let (stem, tail) = label.rsplit_once('_')?;
    if stem.is_empty() {
        return None;
    }
    let t: Vec<char> = tail.chars().collect();
    match t.as_slice() {
        [q, a @ ('x' | 'y' | 'z')] => {
            let q = match q {
                'v' => Quantity::Force,
                'p' => Quantity::Point,
                'm' => Quantity::Torque,
                _ => return None,
            };
            Some((stem.to_string(), q, axis(*a)?))
        }
        [a @ ('x' | 'y' | 'z')]
            if stem
                .split('_')
                .any(|s| s.eq_ignore_ascii_case("torque") || s.eq_ignore_ascii_case("moment")) =>
        {
            Some((stem.to_string(), Quantity::Torque, axis(*a)?))
        }
        _ => None,
    }
}

/// The plate a torque stem belongs to: the stem itself when it is a plate, else the stem with its
/// first `torque`/`moment` token replaced by `force`.
fn torque_owner(stem: &str, plates: &BTreeMap<String, usize>) -> Option<String> {
    if plates.contains_key(stem) {
        return Some(stem.to_string());
    }
    let tokens: Vec<&str> = stem.split('_').collect();
    let i = tokens
        .iter()
        .position(|s| s.eq_ignore_ascii_case("torque") || s.eq_ignore_ascii_case("moment"))?;
    let mut t: Vec<String> = tokens.iter().map(|s| s.to_string()).collect();
    t[i] = "force".into();
    let owner = t.join("_");
    plates.contains_key(&owner).then_some(owner)
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

/// Reads the plates of a force table (every plate, empty ones marked).
pub fn ground_reactions(table: &StoTable, layout: &Layout) -> Result<GroundReactions, GrfError> {
    let line = layout.labels_line;
    // Plate keys in the order of their first force or point column.
    let classified: Vec<Option<(String, Quantity, usize)>> =
        table.labels.iter().map(|l| classify(l)).collect();
    let mut order: BTreeMap<String, usize> = BTreeMap::new();
    for c in classified.iter().flatten() {
        if c.1 != Quantity::Torque && !order.contains_key(&c.0) {
            order.insert(c.0.clone(), order.len());
        }
    }
    if order.is_empty() {
        return Err(GrfError::NoPlates {
            line,
            available: std::iter::once("time")
                .chain(table.labels.iter().map(String::as_str))
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    // (plate, quantity, axis) → column index.
    let mut slots: BTreeMap<(String, Quantity, usize), usize> = BTreeMap::new();
    for (i, c) in classified.iter().enumerate() {
        let Some((stem, q, a)) = c else { continue };
        let key = if *q == Quantity::Torque {
            match torque_owner(stem, &order) {
                Some(k) => k,
                None => continue,
            }
        } else {
            stem.clone()
        };
        if let Some(&j) = slots.get(&(key.clone(), *q, *a)) {
            return Err(GrfError::Duplicate {
                line,
                what: format!("{} {}", q.name(), ["x", "y", "z"][*a]),
                prefix: key,
                a: table.labels[j].clone(),
                b: table.labels[i].clone(),
            });
        }
        slots.insert((key, *q, *a), i);
    }
    let mut keys: Vec<(&String, &usize)> = order.iter().collect();
    keys.sort_by_key(|(_, i)| **i);
    let n = table.rows();
    let mut plates = Vec::new();
    for (p, _) in keys {
        let col = |q: Quantity, a: usize| {
            slots
                .get(&(p.clone(), q, a))
                .map(|&i| (i, table.columns[i].as_slice()))
        };
        let need = [
            (Quantity::Force, 0, "force x"),
            (Quantity::Force, 1, "force y"),
            (Quantity::Point, 0, "point x"),
            (Quantity::Point, 1, "point y"),
        ];
        let got: Vec<Option<(usize, &[f64])>> = need.iter().map(|(q, a, _)| col(*q, *a)).collect();
        if got.iter().any(Option::is_none) {
            let present = got
                .iter()
                .zip(&need)
                .filter_map(|(g, (_, _, what))| {
                    g.map(|(i, _)| format!("{what} ({})", table.labels[i]))
                })
                .collect::<Vec<_>>();
            let missing = got
                .iter()
                .zip(&need)
                .filter(|(g, _)| g.is_none())
                .map(|(_, (_, _, what))| *what)
                .collect::<Vec<_>>();
            return Err(GrfError::Incomplete {
                line,
                prefix: p.clone(),
                missing: format!(
                    "{} but no {}",
                    if present.is_empty() {
                        "only a torque".to_string()
                    } else {
                        present.join(", ")
                    },
                    missing.join(", no ")
                ),
            });
        }
        let [fx, fy, px, py] = [0, 1, 2, 3].map(|k| got[k].expect("checked above").1);
        let fz = col(Quantity::Force, 2).map(|c| c.1);
        let pz = col(Quantity::Point, 2).map(|c| c.1);
        for a in 0..3 {
            if let Some((ci, c)) = col(Quantity::Point, a) {
                if let Some(i) = c.iter().position(|v| v.abs() > MAX_POINT_M) {
                    return Err(GrfError::Millimetres {
                        line: layout.row_line(i),
                        column: ci + 2,
                        label: table.labels[ci].clone(),
                        value: c[i],
                    });
                }
            }
        }
        for q in [Quantity::Force, Quantity::Torque] {
            for a in 0..3 {
                if let Some((ci, c)) = col(q, a) {
                    if let Some(i) = c.iter().position(|v| v.abs() > MAX_LOAD) {
                        return Err(GrfError::TooLarge {
                            line: layout.row_line(i),
                            column: ci + 2,
                            label: table.labels[ci].clone(),
                            value: c[i],
                        });
                    }
                }
            }
        }
        let torque = col(Quantity::Torque, 2).map(|c| c.1);
        let mz: Vec<f64> = (0..n)
            .map(|i| px[i] * fy[i] - py[i] * fx[i] + torque.map_or(0.0, |t| t[i]))
            .collect();
        let peak = (0..n)
            .map(|i| {
                let z = fz.map_or(0.0, |c| c[i]);
                fx[i].hypot(fy[i]).hypot(z)
            })
            .fold(0.0f64, f64::max);
        plates.push(Plate {
            prefix: p.clone(),
            label: label_of(p),
            force_x_n: fx.to_vec(),
            force_y_n: fy.to_vec(),
            moment_z_nm: mz,
            peak_force_n: peak,
            empty: false,
            loaded_rows: 0,
            centre_of_pressure_m: None,
            centre_of_pressure_z_m: None,
        });
        let plate = plates.last_mut().expect("just pushed");
        let peak_fy = fy.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if peak_fy > 0.0 {
            let rows: Vec<usize> = (0..n)
                .filter(|&i| fy[i] > 0.0 && fy[i] >= LOADED_FRACTION * peak_fy)
                .collect();
            let at = |c: &[f64]| median(rows.iter().map(|&i| c[i]).collect());
            plate.loaded_rows = rows.len();
            plate.centre_of_pressure_m = at(px).zip(at(py)).map(|(x, y)| [x, y]);
            plate.centre_of_pressure_z_m = pz.and_then(at);
        }
    }
    let largest = plates.iter().map(|p| p.peak_force_n).fold(0.0f64, f64::max);
    if largest < EMPTY_PLATE_N {
        return Err(GrfError::NoLoad {
            line,
            largest_n: largest,
            prefixes: plates
                .iter()
                .map(|p| p.prefix.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    for p in &mut plates {
        p.empty =
            p.peak_force_n < EMPTY_PLATE_N && p.peak_force_n <= EMPTY_PLATE_FRACTION * largest;
        if !p.empty && p.centre_of_pressure_m.is_none() {
            return Err(GrfError::NotUpward {
                line,
                prefix: p.prefix.clone(),
                peak_n: p.peak_force_n,
                peak_fy_n: p
                    .force_y_n
                    .iter()
                    .copied()
                    .fold(f64::NEG_INFINITY, f64::max),
            });
        }
        if p.empty {
            p.loaded_rows = 0;
            p.centre_of_pressure_m = None;
            p.centre_of_pressure_z_m = None;
        }
    }
    Ok(GroundReactions {
        time_s: table.time.clone(),
        plates,
    })
}

#[cfg(test)]
mod tests;
