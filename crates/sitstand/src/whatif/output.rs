//! The files of a sweep: `sweep.csv` (one row per point and objective; stable column names,
//! added to but never renamed; interval columns are empty without `--trials`) and `sweep.json`
//! (the whole [`SweepResult`]); and the table a shell prints ([`table_text`]).

use super::sweep::{PointResult, SweepResult, TrialSpread};
use crate::csv_format::{dec, decimal};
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

/// Columns added after the intervals: the trials behind each interval, and why a point has no
/// movement.
const LATER_COLUMNS: [&str; 2] = ["why_none_adopted", "why_none_solvable"];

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
    for n in INTERVAL_NAMES {
        h.push(format!("{n}_trials"));
    }
    h.extend(LATER_COLUMNS.iter().map(|s| s.to_string()));
    h
}

fn point_cells(p: &PointResult) -> Vec<Cell> {
    let opt = Cell::from;
    let num = Cell::from;
    let mut r: Vec<Cell> = p.values.iter().map(|&v| num(decimal(v))).collect();
    r.extend([
        num(decimal(p.seat_height_m)),
        num(decimal(p.hip_above_seat_m)),
        num(decimal(p.seat_off_hip_height_m)),
        num(decimal(p.body_height_m)),
        num(decimal(p.body_mass_kg)),
        num(decimal(p.movement_duration_s)),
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
                opt(min.map(|m| decimal(m.hip_x_cm))),
                opt(min.map(|m| decimal(m.trunk_deg))),
                opt(min.map(|m| m.seat_off_hip_deg)),
                opt(fit.map(|f| f.slope)),
                opt(fit.map(|f| f.intercept)),
                opt(fit.map(|f| f.r_squared)),
                Cell::from(o.intervals.map(|i| i.trials)),
            ]);
            let spreads: [Option<TrialSpread>; 5] = match &o.intervals {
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
                r.push(opt(s.map(|s| s.spread.p05)));
                r.push(opt(s.map(|s| s.spread.median)));
                r.push(opt(s.map(|s| s.spread.p95)));
            }
            for s in spreads {
                r.push(match (&o.intervals, s) {
                    (None, _) => Cell::from(None::<u32>),
                    (Some(_), None) => Cell::from(Some(0u32)),
                    (Some(_), Some(s)) => Cell::from(Some(s.trials)),
                });
            }
            r.push(Cell::Text(p.why_none_adopted.clone()));
            r.push(Cell::Text(o.why_none_solvable.clone()));
            rows.push(r);
        }
    }
    Table::from_rows(header(&keys), rows)
}

fn fixed(v: Option<f64>, decimals: usize) -> String {
    v.map_or("–".into(), |v| format!("{v:.decimals$}"))
}

/// A nominal value with its interval over the trials: `28.7 [17.4, 37.6] 10/10`; `–` when there
/// is neither; `–† [68.8, 68.8] 1/10` when the nominal parameters give no value but some trials
/// do (the bracket rests on those trials only).
fn with_interval(nominal: Option<f64>, s: Option<TrialSpread>, trials: Option<u32>) -> String {
    let value = fixed(nominal, 1);
    match (trials, s) {
        (None, _) => value,
        (Some(n), None) => format!("{value} 0/{n}"),
        (Some(n), Some(s)) => format!(
            "{} [{:.1}, {:.1}] {}/{n}",
            if nominal.is_some() {
                value
            } else {
                "–†".into()
            },
            s.spread.p05,
            s.spread.p95,
            s.trials
        ),
    }
}

/// The table a shell prints for a sweep: a legend of the columns, one line per point and
/// objective, the reasons for points without movements, and the comparison with the literature.
pub fn table_text(r: &SweepResult) -> String {
    let labels: Vec<String> = r
        .parameters
        .iter()
        .map(|p| format!("{} [{}]", p.label, p.key))
        .collect();
    let mut out = format!(
        "sitstand sweep — {}{}\n{}\n",
        labels.join(" × "),
        r.trials.map_or(String::new(), |n| format!(
            "; {n} random model-parameter sets per value"
        )),
        r.model
    );
    out.push_str(
        "Columns: obj = the static-optimisation objective (J1: muscle forces that minimise the sum of squared activations; J2: of squared stresses); \
         hip y = hip height at seat-off (m); adopted = movements passing the paper's filters; solvable = every frame within the muscles' limits; \
         normal HJCF = mean peak hip joint contact force (per leg, N/kg) of the solvable normal movements (seat-off hip flexion 93 ± 8°); \
         least HJCF = the least peak over the solvable movements, with its seat-off hip flexion; slope, R² = the Fig. 5a line of peak HJCF against seat-off hip flexion (N/kg per deg); \
         M_hip = mean peak hip extension moment of the normal movements (N·m/kg); least M_hip = least over all adopted; impulse = ∫M_hip dt of the normal movements (N·m·s/kg).\n",
    );
    if let Some(n) = r.trials {
        out.push_str(&format!(
            "Intervals: [5th, 95th percentile] over the random parameter sets that have a value, k/{n} = how many do; – = no value; –† = no value with the nominal parameters, the bracket resting on the k sets that have one.\n"
        ));
    }
    out.push_str(&format!(
        "{:<20} {:>4} {:>7} {:>7} {:>8} {:>26} {:>20} {:>7} {:>6} {:>7} {:>11} {:>8}\n",
        "value(s)",
        "obj",
        "hip y",
        "adopted",
        "solvable",
        "normal HJCF",
        "least HJCF (hip°)",
        "slope",
        "R²",
        "M_hip",
        "least M_hip",
        "impulse"
    ));
    for p in &r.points {
        let values = p
            .values
            .iter()
            .map(|&v| dec(v))
            .collect::<Vec<_>>()
            .join(", ");
        for o in &p.objectives {
            let i = o.intervals;
            let normal = with_interval(
                o.normal_peak_hjcf_n_per_kg.map(|m| m.mean),
                i.and_then(|i| i.normal_peak_hjcf_n_per_kg),
                r.trials,
            );
            let least = o.min_peak_hjcf.map_or("–".into(), |m| {
                format!("{:.1} ({:.1}°)", m.peak_hjcf_n_per_kg, m.seat_off_hip_deg)
            });
            out.push_str(&format!(
                "{:<20} {:>4} {:>7.3} {:>7} {:>8} {:>26} {:>20} {:>7} {:>6} {:>7} {:>11} {:>8}\n",
                values,
                o.objective.symbol(),
                p.seat_off_hip_height_m,
                p.movements_adopted,
                o.movements_feasible,
                normal,
                least,
                fixed(o.fit_peak_hjcf_vs_seat_off_hip.map(|f| f.slope), 3),
                fixed(o.fit_peak_hjcf_vs_seat_off_hip.map(|f| f.r_squared), 3),
                fixed(
                    p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean),
                    3
                ),
                fixed(p.min_peak_hip_extension_moment_nm_per_kg, 3),
                fixed(p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.mean), 3),
            ));
        }
    }
    let notes: Vec<String> = r
        .points
        .iter()
        .flat_map(|p| {
            let at = p
                .values
                .iter()
                .map(|&v| dec(v))
                .collect::<Vec<_>>()
                .join(", ");
            let adopted = p
                .why_none_adopted
                .iter()
                .map(move |w| format!("  {at}: {w}"));
            let at2 = p
                .values
                .iter()
                .map(|&v| dec(v))
                .collect::<Vec<_>>()
                .join(", ");
            let solvable = p.objectives.iter().filter_map(move |o| {
                o.why_none_solvable
                    .as_ref()
                    .map(|w| format!("  {at2} ({}): {w}", o.objective.symbol()))
            });
            adopted.chain(solvable).collect::<Vec<_>>()
        })
        .collect();
    if !notes.is_empty() {
        out.push_str("Values without movements:\n");
        for n in notes {
            out.push_str(&n);
            out.push('\n');
        }
    }
    for c in &r.literature {
        out.push_str(&c.message);
        out.push('\n');
    }
    out
}
