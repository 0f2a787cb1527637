//! The files of a sweep: `sweep.csv` (one row per point and objective; stable column names,
//! added to but never renamed; interval columns are empty without `--trials`) and `sweep.json`
//! (the whole [`SweepResult`]).

use super::sweep::{PointResult, SweepResult};
use crate::study::stats::Spread;
use crate::table::{Cell, Table};

const POINT_COLUMNS: [&str; 17] = [
    "seat_height_m",
    "hip_above_seat_m",
    "seat_off_hip_height_m",
    "body_height_m",
    "body_mass_kg",
    "movement_duration_s",
    "postures_generated",
    "movements_adopted",
    "movements_normal",
    "normal_mean_peak_hip_extension_moment_nm_per_kg",
    "normal_sd_peak_hip_extension_moment_nm_per_kg",
    "normal_mean_hip_extension_impulse_nms_per_kg",
    "normal_sd_hip_extension_impulse_nms_per_kg",
    "adopted_mean_peak_hip_extension_moment_nm_per_kg",
    "adopted_sd_peak_hip_extension_moment_nm_per_kg",
    "min_peak_hip_extension_moment_nm_per_kg",
    "objective",
];

const OBJECTIVE_COLUMNS: [&str; 12] = [
    "movements_feasible",
    "normal_movements_feasible",
    "normal_mean_peak_hjcf_n_per_kg",
    "normal_sd_peak_hjcf_n_per_kg",
    "min_peak_hjcf_n_per_kg",
    "min_peak_hjcf_hip_x_cm",
    "min_peak_hjcf_trunk_deg",
    "min_peak_hjcf_seat_off_hip_deg",
    "slope_n_per_kg_per_deg",
    "intercept_n_per_kg",
    "r_squared",
    "trials",
];

/// Quantities with intervals, each written as `<name>_p05`, `<name>_median`, `<name>_p95`.
const INTERVAL_NAMES: [&str; 5] = [
    "movements_feasible",
    "normal_mean_peak_hjcf_n_per_kg",
    "min_peak_hjcf_n_per_kg",
    "min_peak_hjcf_seat_off_hip_deg",
    "slope_n_per_kg_per_deg",
];

/// The header of `sweep.csv` for the swept keys.
pub fn header(keys: &[String]) -> Vec<String> {
    let mut h: Vec<String> = keys.to_vec();
    h.extend(POINT_COLUMNS.iter().map(|s| s.to_string()));
    h.extend(OBJECTIVE_COLUMNS.iter().map(|s| s.to_string()));
    for n in INTERVAL_NAMES {
        for q in ["p05", "median", "p95"] {
            h.push(format!("{n}_{q}"));
        }
    }
    h
}

fn point_cells(p: &PointResult) -> Vec<Cell> {
    let opt = Cell::from;
    let num = Cell::from;
    let mut r: Vec<Cell> = p.values.iter().map(|&v| num(v)).collect();
    r.extend([
        num(p.seat_height_m),
        num(p.hip_above_seat_m),
        num(p.seat_off_hip_height_m),
        num(p.body_height_m),
        num(p.body_mass_kg),
        num(p.movement_duration_s),
        Cell::from(p.postures_generated),
        Cell::from(p.movements_adopted),
        Cell::from(p.movements_normal),
        opt(p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean)),
        opt(p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.sd)),
        opt(p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.mean)),
        opt(p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.sd)),
        opt(p
            .adopted_peak_hip_extension_moment_nm_per_kg
            .map(|m| m.mean)),
        opt(p.adopted_peak_hip_extension_moment_nm_per_kg.map(|m| m.sd)),
        opt(p.min_peak_hip_extension_moment_nm_per_kg),
    ]);
    r
}

/// `sweep.csv`.
pub fn sweep_csv(result: &SweepResult) -> Vec<u8> {
    sweep_table(result).to_csv()
}

/// The table of `sweep.csv`.
pub fn sweep_table(result: &SweepResult) -> Table {
    let opt = Cell::from;
    let keys: Vec<String> = result.parameters.iter().map(|p| p.key.clone()).collect();
    let mut rows = Vec::new();
    for p in &result.points {
        for o in &p.objectives {
            let mut r = point_cells(p);
            let fit = o.fit_peak_hjcf_vs_seat_off_hip;
            let min = o.min_peak_hjcf;
            r.extend([
                Cell::from(o.objective.key()),
                Cell::from(o.movements_feasible),
                Cell::from(o.normal_movements_feasible),
                opt(o.normal_peak_hjcf_n_per_kg.map(|m| m.mean)),
                opt(o.normal_peak_hjcf_n_per_kg.map(|m| m.sd)),
                opt(min.map(|m| m.peak_hjcf_n_per_kg)),
                opt(min.map(|m| m.hip_x_cm)),
                opt(min.map(|m| m.trunk_deg)),
                opt(min.map(|m| m.seat_off_hip_deg)),
                opt(fit.map(|f| f.slope)),
                opt(fit.map(|f| f.intercept)),
                opt(fit.map(|f| f.r_squared)),
                Cell::from(o.intervals.map(|i| i.trials)),
            ]);
            let spreads: [Option<Spread>; 5] = match &o.intervals {
                Some(i) => [
                    i.movements_feasible,
                    i.normal_peak_hjcf_n_per_kg,
                    i.min_peak_hjcf_n_per_kg,
                    i.min_peak_hjcf_seat_off_hip_deg,
                    i.slope_n_per_kg_per_deg,
                ],
                None => [None; 5],
            };
            for s in spreads {
                r.push(opt(s.map(|s| s.p05)));
                r.push(opt(s.map(|s| s.median)));
                r.push(opt(s.map(|s| s.p95)));
            }
            rows.push(r);
        }
    }
    Table::from_rows(header(&keys), rows)
}
