//! Figures of the what-if commands: one figure per swept parameter (`sitstand sweep`) and the
//! advised movement (`sitstand advise`), drawn with this crate's plotting kit.
//!
//! Sweep figure: six panels against the swept value — peak hip contact force (normal-movement mean
//! and the minimum, i.e. the Fig. 6b movement), movement counts, the Fig. 5a slope, the seat-off
//! hip flexion of the minimum-force movement, and the normal movements' peak hip extension moment
//! and its impulse. One sweep parameter: one series per objective, with 5–95 % whiskers over the
//! random parameter sets when the sweep ran trials. Two parameters: one figure per parameter with
//! one series per value of the other, first objective only.
//!
//! Advice figure: the advised seat-off posture over the typical normal one, with the seat, its
//! front edge, the foot placement and the trunk lean marked.

use sitstand::api::{
    Advice, AdvisedMovement, MovementDetail, ObjectivePoint, PointResult, Spread, SweepResult,
};
use sitstand::body::BodyModel;
use sitstand::joint::JointAngles;

use crate::figures::{root_attrs, Figure};
use crate::plot::{
    begin_panel, end_panel, legend_at, legend_size, Labels, LegendEntry, Panel, Swatch,
};
use crate::stick::{bounds, equal_aspect_panel, Stick};
use crate::style::{
    objective_label, objective_style, Marker, GREEN, GREY, INK, MUTED, NAVY, VERMILLION,
};
use crate::svg::{datum, Anchor, Stroke, Svg};

/// One point of a series: x, y (NaN = missing) and an optional whisker (low, high).
pub type SeriesPoint = (f64, f64, Option<(f64, f64)>);

/// A line of points drawn with one style.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub stroke: Stroke,
    pub marker: Marker,
    pub points: Vec<SeriesPoint>,
}

/// Series styles of two-parameter sweeps; none uses fine dots, which mark the "least" series.
const PALETTE: [(&str, &str); 6] = [
    (NAVY, ""),
    (VERMILLION, "7 3"),
    (GREEN, "12 4"),
    (GREY, "9 3 2 3"),
    ("#cc79a7", "5 2 5 6"),
    ("#e69f00", "14 3 3 3"),
];

fn palette_style(i: usize) -> (Stroke, Marker) {
    let (colour, dash) = PALETTE[i % PALETTE.len()];
    let stroke = if dash.is_empty() {
        Stroke::solid(colour, 1.8)
    } else {
        Stroke::dashed(colour, 1.8, dash)
    };
    let marker = match i % 3 {
        0 => Marker::Disc { r: 2.8, colour },
        1 => Marker::Triangle { size: 7.0, colour },
        _ => Marker::Square { size: 5.5, colour },
    };
    (stroke, marker)
}

/// Draws a panel of series (lines broken at missing values, markers, whiskers); a panel without
/// any finite value shows a note instead.
fn series_panel(
    svg: &mut Svg,
    frame: (f64, f64, f64, f64),
    labels: &Labels,
    id: &str,
    series: &[Series],
) {
    let finite = |v: &f64| v.is_finite();
    let xs: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .filter(finite)
        .collect();
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|s| {
            s.points.iter().flat_map(|p| {
                let (lo, hi) = p.2.unwrap_or((p.1, p.1));
                [p.1, lo, hi]
            })
        })
        .filter(finite)
        .collect();
    let range = |v: &[f64]| {
        v.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            })
    };
    let panel = Panel::new(frame, range(&xs), range(&ys));
    begin_panel(svg, &panel, labels, id);
    if ys.is_empty() {
        svg.text(
            0.5 * (panel.left + panel.right),
            0.5 * (panel.top + panel.bottom),
            "no value (no movement qualifies)",
            11.0,
            Anchor::Middle,
            &format!(r#"fill="{MUTED}""#),
        );
    }
    for s in series {
        let pts: Vec<(f64, f64)> = s.points.iter().map(|p| panel.at(p.0, p.1)).collect();
        svg.polyline(
            &pts,
            &s.stroke,
            &format!(
                r#"class="series" data-label="{}" data-count="{}""#,
                crate::svg::escape(&s.label),
                s.points.iter().filter(|p| p.1.is_finite()).count()
            ),
        );
        let whisker = Stroke::solid(s.stroke.colour, 1.0);
        for p in &s.points {
            if let Some((lo, hi)) = p.2 {
                let x = panel.x.map(p.0);
                let (y0, y1) = (panel.y.map(lo), panel.y.map(hi));
                svg.line(x, y0, x, y1, &whisker);
                svg.line(x - 3.0, y0, x + 3.0, y0, &whisker);
                svg.line(x - 3.0, y1, x + 3.0, y1, &whisker);
            }
            if p.1.is_finite() {
                let (x, y) = panel.at(p.0, p.1);
                s.marker.draw(
                    svg,
                    x,
                    y,
                    &format!(r#"data-x="{}" data-y="{}""#, datum(p.0), datum(p.1)),
                );
            }
        }
    }
    end_panel(svg);
}

fn nan(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

/// The six quantities of a sweep figure, for one objective at one point.
fn quantity(q: usize, p: &PointResult, o: &ObjectivePoint) -> (f64, Option<(f64, f64)>) {
    let i = o.intervals;
    let band = |s: Option<Spread>| s.map(|s| (s.p05, s.p95));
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
    let label = format!("Sweep of {}", param.key);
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
                label: format!("{} = {v}", result.parameters[b].key),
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
    let x_label = param.key.as_str();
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
            format!("5–95 % over {n} random parameter sets"),
        ));
    }
    let (_, legend_h) = legend_size(&entries);
    let top = 38.0 + legend_h + 40.0;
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
        &format!(r#"class="title" font-weight="bold" fill="{INK}""#),
    );
    legend_at(&mut svg, 78.0, 38.0, &entries);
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
    let caption = format!(
        "The study repeated for each value of {}: peak hip joint contact force (series line: \
         mean over the solvable normal movements; fine dots: the least over all solvable \
         movements), solvable movements, the slope of peak contact force against seat-off hip \
         flexion, the seat-off hip flexion of the least-force movement, the peak hip extension \
         moment (series line: mean over the normal movements; fine dots: the least over all \
         adopted movements; black: the same for every objective) and the normal movements' hip \
         moment impulse ∫M dt (per leg, divided by body mass).",
        param.key
    );
    Figure::new(
        &name,
        &label,
        caption,
        svg.finish(&format!(
            r#"{} data-points="{}""#,
            root_attrs(&name, &label),
            result.points.len()
        )),
    )
}

/// One figure per swept parameter.
pub fn sweep_figures(result: &SweepResult) -> Vec<Figure> {
    (0..result.parameters.len())
        .map(|axis| sweep_figure(result, axis))
        .collect()
}

/// The advised seat-off posture (and the typical normal one, when given) with the seat and the
/// foot placement marked. `advised` and `typical` are the seat-off angles of those movements.
pub fn advice_posture_figure(
    body: &BodyModel,
    advice: &Advice,
    advised: (&AdvisedMovement, &JointAngles),
    typical: Option<(&AdvisedMovement, &JointAngles)>,
) -> Figure {
    let name = "advice_posture";
    let label = "Advised seat-off posture";
    let (m, q) = advised;
    let stick = Stick::of(body, q);
    let other = typical.map(|(t, q)| (t, Stick::of(body, q)));
    let seat_y = advice.effective.seat_height_m;
    let edge_x = stick.hip.0;
    let seat_back = edge_x - 0.45;
    let mut sticks = vec![stick];
    if let Some((_, s)) = &other {
        sticks.push(*s);
    }
    let (x_lo, x_hi, y_lo, y_hi) = bounds(&sticks);
    let b = (x_lo.min(seat_back), x_hi, y_lo, y_hi.max(seat_y));
    let (w, h) = (640.0, 520.0);
    let frame = (70.0, 60.0, w - 24.0, h - 56.0);
    let panel = equal_aspect_panel(frame, b, 0.2);
    let mut svg = Svg::new(w, h);
    svg.text(
        70.0,
        26.0,
        &format!(
            "{label}: ankles {:.1} cm in front of the hips, trunk {:.1}° forward",
            m.ankle_in_front_of_hip_cm, m.trunk_deg
        ),
        13.5,
        Anchor::Start,
        &format!(r#"class="title" font-weight="bold" fill="{INK}""#),
    );
    begin_panel(
        &mut svg,
        &panel,
        &Labels {
            title: "",
            x: "Forward from the ankle joint (m)",
            y: "Height (m)",
        },
        name,
    );
    // Floor and seat (its front edge under the advised hip).
    let (fx0, fy) = panel.at(panel.x.lo, 0.0);
    let (fx1, _) = panel.at(panel.x.hi, 0.0);
    svg.line(fx0, fy, fx1, fy, &Stroke::solid(INK, 1.2));
    let (sx0, sy) = panel.at(seat_back, seat_y);
    let (sx1, _) = panel.at(edge_x, seat_y);
    svg.rect(
        sx0,
        sy,
        sx1 - sx0,
        fy - sy,
        r##"class="seat" fill="#ececec" stroke="#9a9a9a" stroke-width="1""##,
    );
    svg.text(
        sx1 - 4.0,
        sy + 14.0,
        &format!("seat {:.2} m", seat_y),
        10.5,
        Anchor::End,
        &format!(r#"fill="{INK}""#),
    );
    if let Some((t, s)) = &other {
        svg.path(
            &s.path_data(&panel),
            &format!(
                r##"class="stick typical" data-hip-x-cm="{}" fill="none" stroke="#a8a8a8" stroke-width="2.2" stroke-dasharray="6 3" stroke-linejoin="round""##,
                datum(t.hip_x_cm)
            ),
        );
    }
    svg.path(
        &stick.path_data(&panel),
        &format!(
            r#"class="stick advised" data-hip-x-cm="{}" data-trunk-deg="{}" fill="none" stroke="{NAVY}" stroke-width="3" stroke-linejoin="round" stroke-linecap="round""#,
            datum(m.hip_x_cm),
            datum(m.trunk_deg)
        ),
    );
    let (hx, hy) = panel.at(stick.head.0, stick.head.1);
    svg.circle(hx, hy, 5.0, &format!(r#"fill="{NAVY}""#));
    // Foot placement: hip → ankle distance, drawn between the seat's edge and the shin with
    // guides down to the floor and up to the hip.
    let dim = Stroke::solid(VERMILLION, 1.3);
    let guide = Stroke::dashed(VERMILLION, 0.8, "3 3");
    let (ax, ay) = panel.at(0.0, body.foot.ankle_height_m);
    let (hx_px, hy_px) = panel.at(stick.hip.0, stick.hip.1);
    let (_, y) = panel.at(0.0, 0.2);
    svg.line(hx_px, hy_px, hx_px, y, &guide);
    svg.line(ax, ay, ax, y, &guide);
    svg.line(hx_px, y, ax, y, &dim);
    svg.line(hx_px, y - 5.0, hx_px, y + 5.0, &dim);
    svg.line(ax, y - 5.0, ax, y + 5.0, &dim);
    svg.text(
        0.5 * (hx_px + ax),
        y - 8.0,
        &format!("{:.1} cm", m.ankle_in_front_of_hip_cm),
        10.5,
        Anchor::Middle,
        &format!(r#"class="foot-placement" fill="{VERMILLION}""#),
    );
    // Trunk lean from vertical.
    let (hipx, hipy) = panel.at(stick.hip.0, stick.hip.1);
    let up = panel.at(stick.hip.0, stick.hip.1 + 0.25);
    svg.line(hipx, hipy, up.0, up.1, &Stroke::dashed(MUTED, 1.0, "3 3"));
    svg.text(
        hipx - 6.0,
        up.1 + 12.0,
        &format!("{:.1}°", m.trunk_deg),
        10.5,
        Anchor::End,
        &format!(r#"fill="{INK}""#),
    );
    let mut entries = vec![LegendEntry::new(
        Swatch::Line(Stroke::solid(NAVY, 3.0)),
        format!(
            "advised: peak {:.0} N per hip ({:.2} BW)",
            nan(m.peak_hjcf_n),
            nan(m.peak_hjcf_body_weights)
        ),
    )];
    if let Some((t, _)) = &other {
        entries.push(LegendEntry::new(
            Swatch::Line(Stroke::dashed("#a8a8a8", 2.2, "6 3")),
            match t.peak_hjcf_n {
                Some(n) => format!(
                    "typical normal (hip {:.0}°): {:.0} N ({:.2} BW)",
                    t.seat_off_hip_deg,
                    n,
                    nan(t.peak_hjcf_body_weights)
                ),
                None => format!(
                    "typical normal (hip {:.0}°): not solvable",
                    t.seat_off_hip_deg
                ),
            },
        ));
    }
    let (lw, _) = legend_size(&entries);
    legend_at(&mut svg, panel.right - lw - 8.0, panel.top + 8.0, &entries);
    end_panel(&mut svg);
    let caption = format!(
        "Seat-off posture of the advised movement (solid) and of a typical normal movement \
         (dashed), the ankle joint at 0; the seat's front edge is drawn under the advised hip \
         joint (the model has no seat depth). Feet: ankles {:.1} cm in front of the hip joints; \
         trunk {:.1}° forward of vertical.",
        m.ankle_in_front_of_hip_cm, m.trunk_deg
    );
    Figure::new(name, label, caption, svg.finish(&root_attrs(name, label)))
}

/// The figures of an advice: the advised movement as a Fig. 6-style sequence
/// (`advice_movement`) and its seat-off posture beside a typical normal one (`advice_posture`).
/// `advised` and `typical` are those movements in full; nothing is drawn without an advised
/// movement.
pub fn advice_figures(
    body: &BodyModel,
    advice: &Advice,
    advised: Option<&MovementDetail>,
    typical: Option<&MovementDetail>,
) -> Vec<Figure> {
    let (Some(m), Some(d)) = (advice.movement.as_ref(), advised) else {
        return Vec::new();
    };
    let Some(q) = d.posture.and_then(|p| p.angles) else {
        return Vec::new();
    };
    let typical = advice
        .typical_normal
        .as_ref()
        .zip(typical.and_then(|t| t.posture).and_then(|p| p.angles));
    let what = format!(
        "The advised movement (ankles {:.1} cm in front of the hips, trunk {:.1}°, seat-off hip {:.1}°)",
        m.ankle_in_front_of_hip_cm, m.trunk_deg, m.seat_off_hip_deg
    );
    vec![
        crate::figures::fig6::figure(
            body,
            std::slice::from_ref(d),
            "advice_movement",
            "Advice.",
            &what,
        ),
        advice_posture_figure(
            body,
            advice,
            (m, &q),
            typical.as_ref().map(|(t, q)| (*t, q)),
        ),
    ]
}
