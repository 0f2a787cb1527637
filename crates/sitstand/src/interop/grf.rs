//! Ground reactions from an OpenSim external-loads file (`.mot`/`.sto`): one or two force
//! plates, found by OpenSim's column conventions.
//!
//! A plate is a set of columns sharing a prefix `P`: the force `P_vx`, `P_vy`, `P_vz` (N, in
//! ground), its point of application `P_px`, `P_py`, `P_pz` (m, in ground) and, optionally, a free
//! torque — `P'_x`, `P'_y`, `P'_z` with `P'` the prefix with `force` replaced by `torque` or
//! `moment` (`ground_torque_x`, `1_ground_torque_x`), or `P_mx`, `P_my`, `P_mz`. Prefixes seen in
//! practice: `ground_force`, `1_ground_force`, `R_ground_force`, `ground_force_r`,
//! `ground_force_calcn_r` (AddBiomechanics). OpenSim binds plates to bodies in an ExternalLoads
//! XML, which sitstand does not read; the side is taken from the prefix instead — a `_`-separated
//! token `r`/`R`/`right` or `l`/`L`/`left` — or, for two unnamed plates, from the centre of
//! pressure: the plate further along +Z (OpenSim's Z points to the right) is the right foot's.
//!
//! sitstand's model is sagittal: each plate is kept as its force (F_x, F_y) and its moment about
//! the ground origin, M_z = p_x F_y − p_y F_x + T_z (N·m), quantities that are linear in the
//! recorded values and so can be filtered and interpolated safely even where F_y and hence the
//! centre of pressure vanish.

use thiserror::Error;

use super::sto::{Layout, StoTable};

/// Which foot a plate is under.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlateSide {
    Right,
    Left,
    /// Both feet on one plate.
    Both,
}

/// One plate's sagittal load over the file's rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Plate {
    pub prefix: String,
    pub side: PlateSide,
    /// How the side was decided ("named", "centre of pressure z", "one plate: both feet").
    pub side_rule: &'static str,
    pub force_x_n: Vec<f64>,
    pub force_y_n: Vec<f64>,
    /// Moment about the ground origin, about +Z (N·m).
    pub moment_z_nm: Vec<f64>,
}

/// The plates of a force file.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundReactions {
    pub time_s: Vec<f64>,
    pub plates: Vec<Plate>,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum GrfError {
    #[error("line {line}: no force plate columns (a prefix P with P_vx, P_vy, P_px, P_py: e.g. ground_force_vx … ground_force_py); the file has: {available}")]
    NoPlates { line: usize, available: String },
    #[error("line {line}: plate '{prefix}' has {missing} but not all of _vx, _vy, _px, _py")]
    Incomplete {
        line: usize,
        prefix: String,
        missing: String,
    },
    #[error("line {line}: {count} plates ({prefixes}); sitstand reads one or two")]
    TooMany {
        line: usize,
        count: usize,
        prefixes: String,
    },
    #[error("line {line}: plates '{a}' and '{b}' are both named for the {side} foot")]
    SameSide {
        line: usize,
        a: String,
        b: String,
        side: &'static str,
    },
    #[error("line {line}, column {column} ({label}): centre of pressure {value} m is beyond 10 m; are the points in millimetres? OpenSim expects metres")]
    Millimetres {
        line: usize,
        column: usize,
        label: String,
        value: f64,
    },
}

fn side_of(prefix: &str) -> Option<PlateSide> {
    let mut side = None;
    for t in prefix.split('_') {
        match t {
            "r" | "R" | "right" | "Right" => side = Some(PlateSide::Right),
            "l" | "L" | "left" | "Left" => side = Some(PlateSide::Left),
            _ => {}
        }
    }
    side
}

/// Reads the plates of a force table.
pub fn ground_reactions(table: &StoTable, layout: &Layout) -> Result<GroundReactions, GrfError> {
    let line = layout.labels_line;
    let col = |l: &str| table.column(l);
    let mut prefixes: Vec<String> = table
        .labels
        .iter()
        .filter_map(|l| l.strip_suffix("_vx"))
        .map(str::to_string)
        .collect();
    // Also plates with only _px etc. (incomplete) are reported.
    for l in &table.labels {
        if let Some(p) = l.strip_suffix("_px") {
            if !prefixes.iter().any(|q| q == p) {
                prefixes.push(p.to_string());
            }
        }
    }
    if prefixes.is_empty() {
        return Err(GrfError::NoPlates {
            line,
            available: std::iter::once("time")
                .chain(table.labels.iter().map(String::as_str))
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    if prefixes.len() > 2 {
        return Err(GrfError::TooMany {
            line,
            count: prefixes.len(),
            prefixes: prefixes.join(", "),
        });
    }
    let n = table.rows();
    let mut plates = Vec::new();
    let mut mean_z = Vec::new();
    for p in &prefixes {
        let need = ["vx", "vy", "px", "py"];
        let got: Vec<Option<&[f64]>> = need.iter().map(|s| col(&format!("{p}_{s}"))).collect();
        if got.iter().any(Option::is_none) {
            let missing = need
                .iter()
                .zip(&got)
                .filter(|(_, g)| g.is_none())
                .map(|(s, _)| format!("no {p}_{s}"))
                .collect::<Vec<_>>()
                .join(", ");
            return Err(GrfError::Incomplete {
                line,
                prefix: p.clone(),
                missing,
            });
        }
        let (fx, fy, px, py) = (
            got[0].unwrap(),
            got[1].unwrap(),
            got[2].unwrap(),
            got[3].unwrap(),
        );
        for label in [format!("{p}_px"), format!("{p}_py"), format!("{p}_pz")] {
            if let Some(c) = col(&label) {
                if let Some(i) = c.iter().position(|v| v.abs() > 10.0) {
                    return Err(GrfError::Millimetres {
                        line: layout.row_line(i),
                        column: table.labels.iter().position(|l| *l == label).unwrap() + 2,
                        label,
                        value: c[i],
                    });
                }
            }
        }
        let torque = [
            p.replacen("force", "torque", 1) + "_z",
            p.replacen("force", "moment", 1) + "_z",
            format!("{p}_mz"),
        ]
        .into_iter()
        .filter(|l| l != &format!("{p}_z"))
        .find_map(|l| col(&l));
        let mz: Vec<f64> = (0..n)
            .map(|i| px[i] * fy[i] - py[i] * fx[i] + torque.map_or(0.0, |t| t[i]))
            .collect();
        let z = col(&format!("{p}_pz")).map(|pz| {
            let loaded: Vec<f64> = (0..n).filter(|&i| fy[i] > 20.0).map(|i| pz[i]).collect();
            if loaded.is_empty() {
                0.0
            } else {
                loaded.iter().sum::<f64>() / loaded.len() as f64
            }
        });
        mean_z.push(z.unwrap_or(0.0));
        plates.push(Plate {
            prefix: p.clone(),
            side: side_of(p).unwrap_or(PlateSide::Both),
            side_rule: "named",
            force_x_n: fx.to_vec(),
            force_y_n: fy.to_vec(),
            moment_z_nm: mz,
        });
    }
    let named: Vec<Option<PlateSide>> = prefixes.iter().map(|p| side_of(p)).collect();
    match plates.len() {
        1 => {
            if named[0].is_none() {
                plates[0].side = PlateSide::Both;
                plates[0].side_rule = "one unnamed plate: both feet";
            }
        }
        _ => match (named[0], named[1]) {
            (Some(a), Some(b)) if a == b => {
                return Err(GrfError::SameSide {
                    line,
                    a: prefixes[0].clone(),
                    b: prefixes[1].clone(),
                    side: if a == PlateSide::Right {
                        "right"
                    } else {
                        "left"
                    },
                })
            }
            (Some(_), Some(_)) => {}
            _ => {
                // Unnamed (or half-named): the plate further along +Z is the right foot's.
                let right = usize::from(mean_z[1] > mean_z[0]);
                plates[right].side = PlateSide::Right;
                plates[1 - right].side = PlateSide::Left;
                for p in &mut plates {
                    p.side_rule = "centre of pressure z (+Z is right)";
                }
            }
        },
    }
    Ok(GroundReactions {
        time_s: table.time.clone(),
        plates,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(labels: &[&str], rows: &[Vec<f64>]) -> (StoTable, Layout) {
        let mut t = StoTable::new(
            "grf",
            Some(false),
            labels.iter().map(|s| s.to_string()).collect(),
        );
        for (i, r) in rows.iter().enumerate() {
            t.push_row(i as f64 * 0.01, r);
        }
        (
            t,
            Layout {
                endheader_line: 5,
                labels_line: 6,
                first_row_line: 7,
            },
        )
    }

    #[test]
    fn opensim_classic_names_and_cop_sides() {
        let labels = [
            "ground_force_vx",
            "ground_force_vy",
            "ground_force_vz",
            "ground_force_px",
            "ground_force_py",
            "ground_force_pz",
            "1_ground_force_vx",
            "1_ground_force_vy",
            "1_ground_force_vz",
            "1_ground_force_px",
            "1_ground_force_py",
            "1_ground_force_pz",
            "ground_torque_x",
            "ground_torque_y",
            "ground_torque_z",
            "1_ground_torque_x",
            "1_ground_torque_y",
            "1_ground_torque_z",
        ];
        let row = vec![
            10.0, 300.0, 0.0, 0.1, 0.0, -0.1, -5.0, 320.0, 0.0, 0.12, 0.0, 0.09, 0.0, 0.0, 2.0,
            0.0, 0.0, -1.0,
        ];
        let (t, l) = table(&labels, &[row.clone(), row]);
        let g = ground_reactions(&t, &l).unwrap();
        assert_eq!(g.plates.len(), 2);
        // "1_ground_force" sits at +z: the right foot.
        assert_eq!(g.plates[1].side, PlateSide::Right);
        assert_eq!(g.plates[0].side, PlateSide::Left);
        // M = p_x F_y − p_y F_x + T_z.
        assert!((g.plates[0].moment_z_nm[0] - (0.1 * 300.0 + 2.0)).abs() < 1e-12);
        assert!((g.plates[1].moment_z_nm[0] - (0.12 * 320.0 - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn addbiomechanics_names_say_the_side() {
        let labels = [
            "ground_force_calcn_r_vx",
            "ground_force_calcn_r_vy",
            "ground_force_calcn_r_px",
            "ground_force_calcn_r_py",
            "ground_force_calcn_r_mz",
            "ground_force_calcn_l_vx",
            "ground_force_calcn_l_vy",
            "ground_force_calcn_l_px",
            "ground_force_calcn_l_py",
        ];
        let (t, l) = table(
            &labels,
            &[vec![1.0, 100.0, 0.2, 0.0, 3.0, 2.0, 90.0, 0.1, 0.0]],
        );
        let g = ground_reactions(&t, &l).unwrap();
        assert_eq!(g.plates[0].side, PlateSide::Right);
        assert_eq!(g.plates[1].side, PlateSide::Left);
        assert!((g.plates[0].moment_z_nm[0] - (20.0 + 3.0)).abs() < 1e-12);
    }

    #[test]
    fn bad_force_files_say_what_is_wrong() {
        let (t, l) = table(&["knee_angle_r"], &[vec![1.0]]);
        assert!(matches!(
            ground_reactions(&t, &l),
            Err(GrfError::NoPlates { line: 6, .. })
        ));
        let (t, l) = table(&["f_vx", "f_vy", "f_px"], &[vec![1.0, 2.0, 3.0]]);
        let e = ground_reactions(&t, &l).unwrap_err();
        assert!(e.to_string().contains("no f_py"), "{e}");
        let (t, l) = table(
            &["f_vx", "f_vy", "f_px", "f_py"],
            &[vec![1.0, 2.0, 0.1, 0.0], vec![1.0, 2.0, 120.0, 0.0]],
        );
        let e = ground_reactions(&t, &l).unwrap_err();
        assert!(
            matches!(
                e,
                GrfError::Millimetres {
                    line: 8,
                    column: 4,
                    ..
                }
            ),
            "{e}"
        );
        let (t, l) = table(
            &[
                "r_f_vx", "r_f_vy", "r_f_px", "r_f_py", "R_g_vx", "R_g_vy", "R_g_px", "R_g_py",
            ],
            &[vec![0.0; 8]],
        );
        assert!(matches!(
            ground_reactions(&t, &l),
            Err(GrfError::SameSide { .. })
        ));
        let (t, l) = table(&["f_vx", "f_vy", "f_px", "f_py"], &[vec![0.0; 4]]);
        assert_eq!(
            ground_reactions(&t, &l).unwrap().plates[0].side,
            PlateSide::Both
        );
    }
}
