//! Fig. 5a–d: the relations among seat-off hip angle, peak hip contact force, peak hip extensor
//! force (gluteus maximus + hamstrings) and peak hip extension moment, one point per feasible
//! movement and objective, with least-squares lines and, when a sensitivity run is present, the
//! 95 % range of each movement's peak contact force (Figs 5a and 5b).
//!
//! Panel assignment follows the paper's text: 5a contact force vs seat-off hip angle (finding 1),
//! 5b contact force vs extension moment (cited in the Discussion); the paper does not say which
//! of c/d is which, so 5c is extensor force and 5d extension moment against seat-off hip angle.

use sitstand::api::Summary;
use sitstand::config::Objective;

use super::{root_attrs, Figure};
use crate::plot::{begin_panel, end_panel, legend, Corner, Labels, LegendEntry, Panel, Swatch};
use crate::style::{objective_label, objective_style};
use crate::svg::{Attrs, Svg};
use crate::view::{MovementRow, Peaks, StudyView};
use sitstand::api::SavedSensitivity as Sensitivity;

/// A least-squares line (as in `summary.json`).
pub use sitstand::api::LinearFit as Fit;

/// One objective's points of a scatter.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub objective: Objective,
    /// (adopted-movement index, x, y).
    pub points: Vec<(usize, f64, f64)>,
    pub fit: Option<Fit>,
    /// (x, low, high) whiskers, only for movements with a nominal point (solvable with the
    /// nominal parameters): a whisker without a point would pass for a value the model does not
    /// give.
    pub band: Vec<(f64, f64, f64)>,
    /// Movements with an interval over the trials but no nominal point (not drawn).
    pub band_without_point: usize,
    /// Fewest trials behind a drawn whisker, and the trials run.
    pub band_trials: Option<(u32, u32)>,
}

/// A scatter figure's text.
#[derive(Debug, Clone, Copy)]
pub struct ScatterText<'a> {
    pub name: &'a str,
    pub label: &'a str,
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// Unit of the slope, e.g. "N/kg per deg".
    pub slope_unit: &'a str,
    pub caption: &'a str,
}

pub const WIDTH: f64 = 600.0;
pub const HEIGHT: f64 = 440.0;
const FRAME: (f64, f64, f64, f64) = (78.0, 36.0, 584.0, 384.0);

/// Draws a scatter of one or more objectives.
pub fn scatter(text: &ScatterText, series: &[Series]) -> Figure {
    let xs = series.iter().flat_map(|s| {
        s.points
            .iter()
            .map(|p| p.1)
            .chain(s.band.iter().map(|b| b.0))
    });
    let ys = series.iter().flat_map(|s| {
        s.points
            .iter()
            .map(|p| p.2)
            .chain(s.band.iter().flat_map(|b| [b.1, b.2]))
    });
    let range = |it: &mut dyn Iterator<Item = f64>| {
        it.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
    };
    let panel = Panel::new(FRAME, range(&mut { xs }), range(&mut { ys }));
    let mut svg = Svg::new(WIDTH, HEIGHT);
    begin_panel(
        &mut svg,
        &panel,
        &Labels {
            title: text.title,
            x: text.x_label,
            y: text.y_label,
        },
        &format!("{}-panel", text.name),
    );
    for s in series {
        if s.band.is_empty() {
            continue;
        }
        let st = objective_style(s.objective).band;
        svg.open_group(
            &Attrs::class("band")
                .set("pointer-events", "none")
                .set("data-objective", s.objective.key())
                .set("data-count", s.band.len()),
        );
        for &(x, lo, hi) in &s.band {
            let (px, p_lo) = panel.at(x, lo);
            let (_, p_hi) = panel.at(x, hi);
            svg.line(px, p_lo, px, p_hi, &st);
        }
        svg.close_group();
    }
    for s in series {
        let st = objective_style(s.objective);
        svg.open_group(
            &Attrs::class("points")
                .set("data-objective", s.objective.key())
                .set("data-count", s.points.len())
                .with(&st.marker.style()),
        );
        for &(k, x, y) in &s.points {
            let (a, b) = panel.at(x, y);
            st.marker.draw_bare(
                &mut svg,
                a,
                b,
                &Attrs::class("pt")
                    .set("data-k", k)
                    .set("data-objective", s.objective.key()),
            );
        }
        svg.close_group();
    }
    for s in series {
        let Some(f) = s.fit else { continue };
        let (lo, hi) = s
            .points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
                (a.0.min(p.1), a.1.max(p.1))
            });
        if !lo.is_finite() {
            continue;
        }
        let st = objective_style(s.objective);
        svg.open_group(
            &Attrs::class("fit")
                .set("pointer-events", "none")
                .set("data-objective", s.objective.key())
                .num("data-slope", f.slope)
                .num("data-intercept", f.intercept)
                .num("data-r2", f.r_squared)
                .set("data-n", f.n),
        );
        let (x1, y1) = panel.at(lo, f.slope * lo + f.intercept);
        let (x2, y2) = panel.at(hi, f.slope * hi + f.intercept);
        svg.line(x1, y1, x2, y2, &st.fit);
        svg.close_group();
    }
    let mut entries = Vec::new();
    for s in series {
        let st = objective_style(s.objective);
        let sym = s.objective.symbol();
        entries.push(LegendEntry::new(
            Swatch::Marker(st.marker),
            format!("{} (n = {})", objective_label(s.objective), s.points.len()),
        ));
        if let Some(f) = s.fit {
            entries.push(LegendEntry::new(
                Swatch::Line(st.fit),
                format!(
                    "{sym} fit: slope {:.3} {}, R² = {:.3}",
                    f.slope, text.slope_unit, f.r_squared
                ),
            ));
        }
        if !s.band.is_empty() {
            let trials = s.band_trials.map_or(String::new(), |(k, n)| {
                if k == n {
                    format!(" ({n} trials)")
                } else {
                    format!(" ({k}–{n} of {n} trials)")
                }
            });
            let omitted = if s.band_without_point > 0 {
                format!("; {} without a point, not drawn", s.band_without_point)
            } else {
                String::new()
            };
            entries.push(LegendEntry::new(
                Swatch::Whisker(st.band),
                format!("{sym} sensitivity 2.5–97.5 %{trials}{omitted}"),
            ));
        }
    }
    legend(&mut svg, &panel, Corner::TopLeft, &entries);
    end_panel(&mut svg);
    Figure::new(
        text.name,
        text.label,
        text.caption,
        svg.finish(&root_attrs(text.name, text.label)),
    )
}

/// The fits of `summary.json`, per objective, for the four relations (a, b, c, d).
fn fits(summary: &Summary, o: Objective) -> [Option<Fit>; 4] {
    let Some(s) = summary.objectives.get(o.key()) else {
        return [None; 4];
    };
    [
        s.fit_peak_hjcf_vs_seat_off_hip.map(|f| Fit {
            slope: f.slope_n_per_kg_per_deg,
            intercept: f.intercept_n_per_kg,
            r_squared: f.r_squared,
            n: f.n,
        }),
        s.fit_peak_hjcf_vs_peak_hip_extension_moment,
        s.fit_peak_hip_extensor_force_vs_seat_off_hip,
        s.fit_peak_hip_extension_moment_vs_seat_off_hip,
    ]
}

type Coord = fn(&MovementRow, &Peaks) -> (f64, f64);

/// The four panels' file names, labels, titles and coordinates.
pub const PANELS: [(&str, &str, &str, &str, &str, &str); 4] = [
    (
        "fig5a_hjcf_vs_seat_off_hip",
        "Fig. 5a",
        "Peak hip contact force vs seat-off hip angle",
        "Seat-off hip flexion (deg)",
        "Peak hip joint contact force (N/kg)",
        "N/kg per deg",
    ),
    (
        "fig5b_hjcf_vs_hip_moment",
        "Fig. 5b",
        "Peak hip contact force vs peak hip extension moment",
        "Peak hip extension moment (N·m/kg)",
        "Peak hip joint contact force (N/kg)",
        "N/kg per N·m/kg",
    ),
    (
        "fig5c_extensor_force_vs_seat_off_hip",
        "Fig. 5c",
        "Peak hip extensor force (GMAX + HAM) vs seat-off hip angle",
        "Seat-off hip flexion (deg)",
        "Peak hip extensor muscle force (N/kg)",
        "N/kg per deg",
    ),
    (
        "fig5d_hip_moment_vs_seat_off_hip",
        "Fig. 5d",
        "Peak hip extension moment vs seat-off hip angle",
        "Seat-off hip flexion (deg)",
        "Peak hip extension moment (N·m/kg)",
        "N·m/kg per deg",
    ),
];

const COORDS: [Coord; 4] = [
    |m, p| (m.seat_off_deg[0], p.hjcf_n_per_kg),
    |m, p| (m.peak_hip_moment_nm_per_kg, p.hjcf_n_per_kg),
    |m, p| (m.seat_off_deg[0], p.hip_extensor_n_per_kg),
    |m, _| (m.seat_off_deg[0], m.peak_hip_moment_nm_per_kg),
];

/// The series of panel `panel` (0 = a … 3 = d).
pub fn series(
    view: &StudyView,
    summary: &Summary,
    sensitivity: &Sensitivity,
    panel: usize,
) -> Vec<Series> {
    view.objectives
        .iter()
        .enumerate()
        .map(|(i, &o)| {
            let (band, band_without_point, band_trials) = band(view, sensitivity, i, o, panel);
            Series {
                objective: o,
                points: view
                    .feasible(i)
                    .map(|(m, p)| {
                        let (x, y) = COORDS[panel](m, &p);
                        (m.k, x, y)
                    })
                    .collect(),
                fit: fits(summary, o)[panel],
                band,
                band_without_point,
                band_trials,
            }
        })
        .collect()
}

/// Whiskers of the sensitivity run where the y axis is the peak contact force (see [`band`]):
/// the whiskers, how many movements have an interval but no nominal point, and the fewest
/// trials behind a drawn whisker with the trials run.
type Band = (Vec<(f64, f64, f64)>, usize, Option<(u32, u32)>);

/// Whiskers of the sensitivity run where the y axis is the peak contact force: at the seat-off
/// hip angle the run reports (5a), or at the movement's nominal peak hip extension moment (5b) —
/// for the movements solvable with the nominal parameters (objective `i` of the view) only.
fn band(view: &StudyView, sensitivity: &Sensitivity, i: usize, o: Objective, panel: usize) -> Band {
    if panel > 1 {
        return (Vec::new(), 0, None);
    }
    let trials = sensitivity.summary.as_ref().map(|s| s.trials);
    let mut whiskers = Vec::new();
    let mut without_point = 0;
    let mut fewest: Option<u32> = None;
    for (x, lo, hi, r) in sensitivity.band(o) {
        let nominal = view
            .feasible(i)
            .find(|(m, _)| r.is_at(m.hip_x_cm, m.trunk_deg))
            .map(|(m, _)| m);
        let Some(m) = nominal else {
            without_point += 1;
            continue;
        };
        if let Some(n) = trials {
            let k = (r.feasible_fraction * n as f64).round() as u32;
            fewest = Some(fewest.map_or(k, |f| f.min(k)));
        }
        whiskers.push(match panel {
            0 => (x, lo, hi),
            _ => (m.peak_hip_moment_nm_per_kg, lo, hi),
        });
    }
    (whiskers, without_point, fewest.zip(trials))
}

/// Figs 5a–d.
pub fn figures(view: &StudyView, summary: &Summary, sensitivity: &Sensitivity) -> Vec<Figure> {
    PANELS
        .iter()
        .enumerate()
        .map(|(i, &(name, label, title, x, y, unit))| {
            let series = series(view, summary, sensitivity, i);
            let omitted: usize = series.iter().map(|s| s.band_without_point).sum();
            let caption = format!(
                "{title}. One point per movement solved at every frame (feasible), per objective \
                 (J1: muscle forces minimising the sum of squared activations; J2: of squared \
                 stresses); lines are least-squares fits over those points.{}",
                if i < 2 && !sensitivity.movements.is_empty() {
                    format!(
                        " Whiskers: 2.5–97.5 % range of the movement's peak contact force over the \
                         sensitivity run's parameter draws in which it is solvable, drawn only for \
                         movements solvable with the nominal parameters{}.",
                        if omitted > 0 {
                            format!(
                                " ({omitted} intervals of movements solvable only under some draws \
                                 have no point and are not drawn; movements_uncertainty.csv lists them)"
                            )
                        } else {
                            String::new()
                        }
                    )
                } else {
                    String::new()
                }
            );
            scatter(
                &ScatterText {
                    name,
                    label,
                    title: &format!("{label}  {title}"),
                    x_label: x,
                    y_label: y,
                    slope_unit: unit,
                    caption: &caption,
                },
                &series,
            )
        })
        .collect()
}
