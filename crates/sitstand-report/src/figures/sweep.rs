//! The sweep figure (`sitstand sweep`): one figure per swept parameter, six panels against the
//! swept value — peak hip contact force (normal-movement mean and the minimum, i.e. the Fig. 6b
//! movement), movement counts, the Fig. 5a slope, the seat-off hip flexion of the minimum-force
//! movement, and the normal movements' peak hip extension moment and its impulse. One sweep
//! parameter: one series per objective, with 5–95 % whiskers over the random parameter sets when
//! the sweep ran trials. Two parameters: one figure per parameter with one series per value of
//! the other, first objective only.

use sitstand::api::{ObjectivePoint, PointResult, SweepResult, TrialSpread, Verdict};

use super::series::{nan, palette_style, series_panel, Series, Whisker};
use super::{root_attrs, Figure};
use crate::plot::{legend_at, legend_size, Labels, LegendEntry, Swatch};
use crate::style::{objective_label, objective_style, Marker, INK, VERMILLION};
use crate::svg::{text_width, Anchor, Attrs, Stroke, Svg};

/// The six quantities of a sweep figure, for one objective at one point.
fn quantity(q: usize, p: &PointResult, o: &ObjectivePoint) -> (f64, Option<Whisker>) {
    let i = o.intervals;
    let of = i.map_or(0, |i| i.trials);
    let band = |s: Option<TrialSpread>| {
        s.map(|s| Whisker {
            lo: s.spread.p05,
            hi: s.spread.p95,
            median: s.spread.median,
            trials: s.trials,
            of,
        })
    };
    match q {
        0 => (
            nan(o.normal_peak_hjcf_n_per_kg.map(|m| m.mean)),
            i.and_then(|i| band(i.normal_peak_hjcf_n_per_kg)),
        ),
        1 => (
            nan(o.min_peak_hjcf.map(|m| m.peak_hjcf_n_per_kg)),
            i.and_then(|i| band(i.min_peak_hjcf_n_per_kg)),
        ),
        2 => (
            o.movements_feasible as f64,
            i.and_then(|i| band(i.movements_feasible)),
        ),
        3 => (
            nan(o.fit_peak_hjcf_vs_seat_off_hip.map(|f| f.slope)),
            i.and_then(|i| band(i.slope_n_per_kg_per_deg)),
        ),
        4 => (
            nan(o.min_peak_hjcf.map(|m| m.seat_off_hip_deg)),
            i.and_then(|i| band(i.min_peak_hjcf_seat_off_hip_deg)),
        ),
        5 => (
            nan(p.normal_peak_hip_extension_moment_nm_per_kg.map(|m| m.mean)),
            None,
        ),
        7 => (nan(p.min_peak_hip_extension_moment_nm_per_kg), None),
        _ => (
            nan(p.normal_hip_extension_impulse_nms_per_kg.map(|m| m.mean)),
            None,
        ),
    }
}

const WIDTH: f64 = 860.0;
const PANEL_W: f64 = 300.0;
const PANEL_H: f64 = 190.0;

/// The figure of parameter `axis` of a sweep.
pub fn sweep_figure(result: &SweepResult, axis: usize) -> Figure {
    let param = &result.parameters[axis];
    let other = (result.parameters.len() == 2).then(|| 1 - axis);
    let name = format!("sweep_{}", param.key.replace('.', "_"));
    let label = format!("Sweep of {}", param.label);
    // Series = objectives (one parameter) or values of the other parameter (two).
    struct Line {
        label: String,
        style: (Stroke, Marker),
        objective: usize,
        other_value: Option<f64>,
    }
    let objectives = &result.points[0].objectives;
    let lines: Vec<Line> = match other {
        None => objectives
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let st = objective_style(o.objective);
                Line {
                    label: objective_label(o.objective),
                    style: (st.line, st.marker),
                    objective: k,
                    other_value: None,
                }
            })
            .collect(),
        Some(b) => result.parameters[b]
            .values
            .iter()
            .enumerate()
            .map(|(k, &v)| Line {
                label: format!("{} = {v}", result.parameters[b].label),
                style: palette_style(k),
                objective: 0,
                other_value: Some(v),
            })
            .collect(),
    };
    let series_of = |q: usize, line: &Line, stroke: Stroke| -> Series {
        let points = result
            .points
            .iter()
            .filter(|p| {
                line.other_value
                    .is_none_or(|v| p.values[other.unwrap_or(0)] == v)
            })
            .map(|p| {
                let (y, band) = quantity(q, p, &p.objectives[line.objective]);
                (p.values[axis], y, band)
            })
            .collect();
        Series {
            label: line.label.clone(),
            stroke,
            marker: line.style.1,
            points,
        }
    };
    let x_label = param.label.as_str();
    let panels: [(&str, &str, Vec<usize>); 6] = [
        ("Peak hip contact force", "Peak HJCF (N/kg)", vec![0, 1]),
        ("Solvable movements", "Movements", vec![2]),
        ("Fig. 5a slope", "N/kg per deg", vec![3]),
        (
            "Least-force movement",
            "Seat-off hip flexion (deg)",
            vec![4],
        ),
        ("Peak hip extension moment", "Moment (N·m/kg)", vec![5, 7]),
        (
            "Hip moment impulse, normal movements",
            "Impulse (N·m·s/kg)",
            vec![6],
        ),
    ];

    let mut entries: Vec<LegendEntry> = lines
        .iter()
        .map(|l| LegendEntry::new(Swatch::LineMarker(l.style.0, l.style.1), l.label.clone()))
        .collect();
    entries.push(LegendEntry::new(
        Swatch::Line(Stroke::solid(INK, 1.8)),
        "series line: mean over the normal movements",
    ));
    entries.push(LegendEntry::new(
        Swatch::Line(Stroke::dashed(INK, 1.2, "2 3")),
        "fine dots: least over the movements (HJCF: the Fig. 6b movement)",
    ));
    if let Some(n) = result.trials {
        entries.push(LegendEntry::new(
            Swatch::Whisker(Stroke::solid(INK, 1.0)),
            format!("5–95 % over the random parameter sets that have a value (of {n})"),
        ));
        let orphans = result.points.iter().any(|p| {
            (0..6).any(|q| {
                p.objectives.iter().any(|o| {
                    let (y, w) = quantity(q, p, o);
                    !y.is_finite() && w.is_some()
                })
            })
        });
        if orphans {
            entries.push(LegendEntry::new(
                Swatch::Whisker(Stroke::dashed(INK, 1.0, "2 2")),
                "dashed, × at the median, k/N: no value with the nominal parameters; only k of the N sets have one",
            ));
        }
    }
    let (_, legend_h) = legend_size(&entries);
    let notes = figure_notes(result, axis);
    let note_lines: Vec<(String, bool)> = notes
        .iter()
        .flat_map(|(text, warn)| {
            wrap(text, WIDTH - 100.0, 10.5)
                .into_iter()
                .map(move |l| (l, *warn))
        })
        .collect();
    let notes_h = if note_lines.is_empty() {
        0.0
    } else {
        8.0 + 14.0 * note_lines.len() as f64
    };
    let top = 38.0 + legend_h + notes_h + 40.0;
    let height = top + 3.0 * (PANEL_H + 86.0);
    let mut svg = Svg::new(WIDTH, height);
    svg.text(
        78.0,
        26.0,
        &format!(
            "{label}{}",
            other.map_or(String::new(), |b| format!(
                " (one line per {}; {})",
                result.parameters[b].key,
                objective_label(objectives[0].objective)
            ))
        ),
        13.5,
        Anchor::Start,
        &Attrs::class("title")
            .set("font-weight", "bold")
            .set("fill", INK),
    );
    legend_at(&mut svg, 78.0, 38.0, &entries);
    for (k, (line, warn)) in note_lines.iter().enumerate() {
        svg.text(
            78.0,
            38.0 + legend_h + 18.0 + 14.0 * k as f64,
            line,
            10.5,
            Anchor::Start,
            &Attrs::class(if *warn { "note disagrees" } else { "note" })
                .set("fill", if *warn { VERMILLION } else { INK }),
        );
    }
    for (n, (title, y_label, quantities)) in panels.iter().enumerate() {
        let (col, row) = (n % 2, n / 2);
        let left = 78.0 + col as f64 * (PANEL_W + 120.0);
        let ptop = top + row as f64 * (PANEL_H + 86.0);
        let mut series = Vec::new();
        for (li, line) in lines.iter().enumerate() {
            for &q in quantities {
                // Moments and impulses do not depend on the objective: one series will do.
                let independent = q >= 5 && other.is_none();
                if independent && li > 0 {
                    continue;
                }
                let colour = if independent {
                    INK
                } else {
                    line.style.0.colour
                };
                let stroke = if q == 1 || q == 7 {
                    Stroke::dashed(colour, 1.2, "2 3")
                } else if independent {
                    Stroke::solid(INK, 1.8)
                } else {
                    line.style.0
                };
                let mut s = series_of(q, line, stroke);
                if independent {
                    s.marker = Marker::Disc {
                        r: 2.6,
                        colour: INK,
                    };
                    s.label = "all objectives".into();
                }
                series.push(s);
            }
        }
        series_panel(
            &mut svg,
            (left, ptop, left + PANEL_W, ptop + PANEL_H),
            &Labels {
                title,
                x: x_label,
                y: y_label,
            },
            &format!("{name}-{n}"),
            &series,
        );
    }
    let literature: String = notes.iter().map(|(t, _)| format!(" {t}")).collect();
    let caption = format!(
        "The study repeated for each value of {}: peak hip joint contact force (series line: \
         mean over the solvable normal movements; fine dots: the least over all solvable \
         movements), solvable movements, the slope of peak contact force against seat-off hip \
         flexion, the seat-off hip flexion of the least-force movement, the peak hip extension \
         moment (series line: mean over the normal movements; fine dots: the least over all \
         adopted movements; black: the same for every objective) and the normal movements' hip \
         moment impulse ∫M dt (per leg, divided by body mass). J1 and J2: the two \
         static-optimisation objectives (muscle forces minimising the sum of squared activations, \
         of squared stresses).{literature}",
        param.label
    );
    Figure::new(
        &name,
        &label,
        caption,
        svg.finish(&root_attrs(&name, &label).set("data-points", result.points.len())),
    )
}

/// The notes a sweep figure carries: the comparisons with the literature along its axis
/// (`true`: a disagreement, drawn in red) and the values without adopted movements.
fn figure_notes(result: &SweepResult, axis: usize) -> Vec<(String, bool)> {
    let key = &result.parameters[axis].key;
    let mut notes: Vec<(String, bool)> = result
        .literature
        .iter()
        .filter(|c| &c.key == key)
        .map(|c| (c.message.clone(), c.verdict == Verdict::Disagrees))
        .collect();
    let empty: Vec<String> = result
        .points
        .iter()
        .filter(|p| p.why_none_adopted.is_some())
        .map(|p| {
            p.values
                .iter()
                .map(|&v| sitstand::output::dec(v))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    if !empty.is_empty() {
        notes.push((
            format!(
                "No movement adopted at {} (gaps in the lines): sweep.csv's why_none_adopted says which filters removed them.",
                empty.join("; ")
            ),
            false,
        ));
    }
    notes
}

/// Words of `text` in lines no wider than `width` px at `size` px.
fn wrap(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if text_width(&candidate, size) > width && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
            line = word.to_string();
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// One figure per swept parameter.
pub fn sweep_figures(result: &SweepResult) -> Vec<Figure> {
    (0..result.parameters.len())
        .map(|axis| sweep_figure(result, axis))
        .collect()
}
