//! Fig. 6: one movement as a stick-figure sequence (each figure placed above its instant on the
//! time axis of the curves beneath), its hip contact force per objective, and the forces of the
//! hip and knee extensors per objective.

use sitstand::api::MovementDetail;
use sitstand::body::BodyModel;

use super::{root_attrs, Figure};
use crate::plot::{
    begin_panel, end_panel, legend, Corner, Labels, LegendEntry, Panel, Scale, Swatch,
};
use crate::stick::Stick;
use crate::style::{objective_label, objective_style, CURVE_MUSCLES, INK};
use crate::svg::{px, Anchor, Attrs, Stroke, Svg};

const WIDTH: f64 = 800.0;
const LEFT: f64 = 78.0;
const RIGHT: f64 = 764.0;
/// Stick figures shown along the movement.
pub const STICKS: usize = 6;

/// Fig. 6 for one movement: `details` holds the same movement under one or more objectives.
pub fn figure(
    body: &BodyModel,
    details: &[MovementDetail],
    name: &str,
    label: &str,
    what: &str,
) -> Figure {
    assert!(!details.is_empty(), "a movement figure needs a movement");
    let mass = body.mass_kg;
    let d0 = &details[0];
    let t_end = d0.frames.last().map_or(1.0, |f| f.time_s);
    let time = Scale::exact(0.0, t_end, LEFT, RIGHT);

    // Stick-figure strip.
    let strip_top = 40.0;
    let strip_h = 210.0;
    let curves_top = strip_top + strip_h + 46.0;
    let ph = 190.0;
    let muscles_top = curves_top + ph + 78.0;
    let height = muscles_top + ph + 56.0;
    let mut svg = Svg::new(WIDTH, height);
    svg.text(
        LEFT,
        strip_top - 14.0,
        &format!("{label}  {what}"),
        13.5,
        Anchor::Start,
        &Attrs::class("title")
            .set("font-weight", "bold")
            .set("fill", INK),
    );
    let picks: Vec<usize> = (0..STICKS)
        .map(|i| ((i * (d0.frames.len() - 1)) as f64 / (STICKS - 1) as f64).round() as usize)
        .collect();
    let sticks: Vec<(f64, Stick)> = picks
        .iter()
        .map(|&i| {
            (
                d0.frames[i].time_s,
                Stick::of(body, &d0.frames[i].angles_rad),
            )
        })
        .collect();
    let top_m = sticks
        .iter()
        .flat_map(|(_, s)| s.points())
        .map(|p| p.1)
        .fold(0.0, f64::max);
    let per_m = (strip_h - 8.0) / top_m.max(0.5);
    let floor_y = strip_top + strip_h;
    svg.open_group(
        &Attrs::class("stick-sequence")
            .set("data-count", sticks.len())
            .num("data-px-per-m", per_m),
    );
    svg.line(LEFT, floor_y, RIGHT, floor_y, &Stroke::solid(INK, 1.0));
    for (n, (t, s)) in sticks.iter().enumerate() {
        let ax = time.map(*t);
        // Light (seat-off) to dark (standing): grey levels order the sequence in grey print.
        let level = 170 - (170 * n / (STICKS - 1).max(1)) as u32;
        let colour = format!("#{level:02x}{level:02x}{level:02x}");
        let map = |(x, y): (f64, f64)| (ax + x * per_m, floor_y - y * per_m);
        let pts = |ps: &[(f64, f64)]| {
            ps.iter()
                .map(|&p| {
                    let (a, b) = map(p);
                    format!("{} {}", px(a), px(b))
                })
                .collect::<Vec<_>>()
        };
        let foot = pts(&[s.heel, s.toe, s.ankle]);
        let leg = pts(&[s.ankle, s.knee, s.hip, s.head]);
        svg.path(
            &format!(
                "M{} L{} L{} Z M{} L{} L{} L{}",
                foot[0], foot[1], foot[2], leg[0], leg[1], leg[2], leg[3]
            ),
            &Attrs::class("stick")
                .num("data-time", *t)
                .set("fill", "none")
                .set("stroke", &colour)
                .set("stroke-width", "2.2")
                .set("stroke-linejoin", "round")
                .set("stroke-linecap", "round"),
        );
        let (hx, hy) = map(s.head);
        svg.circle(hx, hy, 4.0, &Attrs::new().set("fill", &colour));
        svg.text(
            ax,
            floor_y + 14.0,
            &format!("{t:.2} s"),
            10.5,
            Anchor::Middle,
            &Attrs::new().set("fill", INK),
        );
    }
    // Scale bar: 0.5 m.
    let bar_x = LEFT - 58.0;
    svg.line(
        bar_x,
        floor_y,
        bar_x,
        floor_y - 0.5 * per_m,
        &Stroke::solid(INK, 1.5),
    );
    svg.text(
        bar_x,
        floor_y - 0.5 * per_m - 6.0,
        "0.5 m",
        10.5,
        Anchor::Middle,
        &Attrs::new().set("fill", INK),
    );
    svg.close_group();

    // Contact force.
    let hjcf: Vec<Vec<(f64, f64)>> = details
        .iter()
        .map(|d| {
            d.frames
                .iter()
                .map(|f| {
                    let v = if f.feasible() {
                        f.hjcf_magnitude_n / mass
                    } else {
                        f64::NAN
                    };
                    (f.time_s, v)
                })
                .collect()
        })
        .collect();
    let max_f = hjcf
        .iter()
        .flatten()
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let panel = Panel::with_scales(
        (LEFT, curves_top, RIGHT, curves_top + ph),
        time.clone(),
        Scale::nice(0.0, max_f, curves_top + ph, curves_top),
    );
    begin_panel(
        &mut svg,
        &panel,
        &Labels {
            title: "Hip joint contact force",
            x: "Time from seat-off (s)",
            y: "Contact force (N/kg)",
        },
        &format!("{name}-hjcf"),
    );
    let mut entries = Vec::new();
    for (d, pts) in details.iter().zip(&hjcf) {
        let st = objective_style(d.objective);
        let px_pts: Vec<(f64, f64)> = pts.iter().map(|&(t, v)| panel.at(t, v)).collect();
        svg.polyline(
            &px_pts,
            &st.line,
            &Attrs::class("curve hjcf")
                .set("data-objective", d.objective.key())
                .set("data-count", px_pts.len()),
        );
        entries.push(LegendEntry::new(
            Swatch::Line(st.line),
            if d.outcome.feasible {
                format!(
                    "{}: peak {:.1} N/kg at {:.2} s",
                    objective_label(d.objective),
                    d.outcome.peak_hjcf_n / mass,
                    d.outcome.peak_hjcf_time_s
                )
            } else {
                format!(
                    "{}: not solvable at {} frames (gaps)",
                    objective_label(d.objective),
                    d.outcome.infeasible_frames
                )
            },
        ));
    }
    legend(&mut svg, &panel, Corner::TopRight, &entries);
    end_panel(&mut svg);

    // Muscle forces, one panel per objective, common scale.
    let n = details.len() as f64;
    let gap = 76.0;
    let pw = (RIGHT - LEFT - gap * (n - 1.0)) / n;
    let max_m = details
        .iter()
        .flat_map(|d| d.frames.iter().filter(|f| f.feasible()))
        .flat_map(|f| {
            CURVE_MUSCLES
                .iter()
                .map(move |(m, _)| f.forces_n[m.index()] / mass)
        })
        .fold(0.0, f64::max);
    for (i, d) in details.iter().enumerate() {
        let x0 = LEFT + i as f64 * (pw + gap);
        let frame = (x0, muscles_top, x0 + pw, muscles_top + ph);
        let panel = Panel::with_scales(
            frame,
            Scale::exact(0.0, t_end, x0, x0 + pw),
            Scale::nice(0.0, max_m, muscles_top + ph, muscles_top),
        );
        let title = format!("Muscle forces, {}", objective_label(d.objective));
        begin_panel(
            &mut svg,
            &panel,
            &Labels {
                title: &title,
                x: "Time from seat-off (s)",
                y: "Muscle force (N/kg)",
            },
            &format!("{name}-muscles-{}", d.objective.key()),
        );
        for (m, stroke) in CURVE_MUSCLES {
            let pts: Vec<(f64, f64)> = d
                .frames
                .iter()
                .map(|f| {
                    let v = if f.feasible() {
                        f.forces_n[m.index()] / mass
                    } else {
                        f64::NAN
                    };
                    panel.at(f.time_s, v)
                })
                .collect();
            svg.polyline(
                &pts,
                &stroke,
                &Attrs::class("curve muscle")
                    .set("data-objective", d.objective.key())
                    .set("data-muscle", m.key())
                    .set("data-count", pts.len()),
            );
        }
        if i == 0 {
            let entries: Vec<LegendEntry> = CURVE_MUSCLES
                .iter()
                .map(|(m, s)| LegendEntry::new(Swatch::Line(*s), m.label()))
                .collect();
            legend(&mut svg, &panel, Corner::TopRight, &entries);
        }
        end_panel(&mut svg);
    }
    let caption = format!(
        "{what}: stick figures at {STICKS} instants (light = seat-off, dark = standing), each \
         drawn above its instant on the time axis; hip joint contact force per objective; forces of \
         gluteus maximus, hamstrings, vastus and rectus femoris per objective (per leg, divided by \
         body mass; gaps are frames without a solution)."
    );
    Figure::new(name, label, caption, svg.finish(&root_attrs(name, label)))
}
