//! Fig. 3: the seat-off postures — every generated one, the adopted ones and the normal ones —
//! (a) on the grid of hip position × trunk lean and (b) as overlaid stick figures.

use sitstand::api::StudyResults;

use super::{root_attrs, Figure};
use crate::plot::{begin_panel, end_panel, legend_at, Labels, LegendEntry, Panel, Scale, Swatch};
use crate::stick::{bounds, equal_aspect_panel, Stick};
use crate::style::{ADOPTED_FILL, GENERATED_FILL, INK, NORMAL_FILL};
use crate::svg::{Attrs, Svg};

/// The three posture sets, lightest first: (key, legend label, fill, member test).
type Set = (
    &'static str,
    &'static str,
    &'static str,
    fn(&StudyResults, &[Option<usize>], usize) -> bool,
);

const SETS: [Set; 3] = [
    ("generated", "generated", GENERATED_FILL, |_, _, _| true),
    ("adopted", "adopted", ADOPTED_FILL, |p, _, i| {
        p.postures[i].adopted()
    }),
    (
        "normal",
        "normal (hip 93 ± 8°)",
        NORMAL_FILL,
        |p, of, i| of[i].is_some_and(|k| p.movements[k].normal),
    ),
];

fn members(p: &StudyResults, set: &Set) -> Vec<usize> {
    let of = p.movement_of_posture();
    (0..p.postures.len())
        .filter(|&i| (set.3)(p, &of, i))
        .collect()
}

/// Fig. 3a: one cell per posture on the hip-position × trunk-lean grid.
pub fn grid(p: &StudyResults) -> Figure {
    let name = "fig3a_seat_off_grid";
    let g = &p.scenario.postures;
    let (w, h) = (730.0, 470.0);
    let frame = (70.0, 36.0, 470.0, 416.0);
    let half_x = 0.5 * g.hip_x_step_cm;
    let half_y = 0.5 * g.trunk_step_deg;
    // Ticks over the cells' extent: one grid value still spans one cell.
    let x_step = crate::plot::nice_step(g.hip_x_max_cm - g.hip_x_min_cm + g.hip_x_step_cm, 5.0);
    let y_step = crate::plot::nice_step(g.trunk_max_deg - g.trunk_min_deg + g.trunk_step_deg, 6.0);
    let sx = Scale::fixed(
        g.hip_x_min_cm - half_x,
        g.hip_x_max_cm + half_x,
        x_step,
        frame.0,
        frame.2,
    );
    let sy = Scale::fixed(
        g.trunk_min_deg - half_y,
        g.trunk_max_deg + half_y,
        y_step,
        frame.3,
        frame.1,
    );
    let mut sx = sx;
    let mut sy = sy;
    sx.ticks = crate::plot::ticks_between(sx.lo, sx.hi, x_step);
    sy.ticks = crate::plot::ticks_between(sy.lo, sy.hi, y_step);
    let panel = Panel::with_scales(frame, sx, sy);
    let mut svg = Svg::new(w, h);
    begin_panel(
        &mut svg,
        &panel,
        &Labels {
            title: "Fig. 3a  Seat-off postures",
            x: "Hip joint behind the ankle (cm)",
            y: "Trunk lean from vertical (deg)",
        },
        "fig3a-panel",
    );
    let mut entries = Vec::new();
    for set in &SETS {
        let m = members(p, set);
        svg.open_group(
            &Attrs::class("cells")
                .set("data-set", set.0)
                .set("data-count", m.len())
                .set("fill", set.2)
                .set("shape-rendering", "crispEdges"),
        );
        for &i in &m {
            let post = &p.postures[i];
            let (x0, y0) = panel.at(post.hip_x_cm - half_x, post.trunk_deg + half_y);
            let (x1, y1) = panel.at(post.hip_x_cm + half_x, post.trunk_deg - half_y);
            svg.rect(x0, y0, x1 - x0, y1 - y0, &Attrs::new());
        }
        svg.close_group();
        entries.push(LegendEntry::new(
            Swatch::Fill(set.2),
            format!("{} ({})", set.1, m.len()),
        ));
    }
    end_panel(&mut svg);
    legend_at(&mut svg, frame.2 + 16.0, frame.1, &entries);
    Figure::new(
        name,
        "Fig. 3a",
        "Seat-off postures on the grid of hip position (behind the ankle) × trunk lean: every \
         generated posture, those adopted by the joint-angle windows, hip-flexion limit and \
         balance filter, and the normal ones (seat-off hip flexion 93 ± 8°).",
        svg.finish(&root_attrs(name, "Fig. 3a")),
    )
}

/// Fig. 3b: the same three sets as overlaid stick figures, side by side.
pub fn sticks(p: &StudyResults) -> Figure {
    let name = "fig3b_seat_off_sticks";
    let sets: Vec<(&Set, Vec<Stick>)> = SETS
        .iter()
        .map(|set| {
            let sticks = members(p, set)
                .into_iter()
                .filter_map(|i| p.postures[i].angles.map(|q| Stick::of(&p.body, &q)))
                .collect();
            (set, sticks)
        })
        .collect();
    let b = bounds(sets.iter().flat_map(|(_, s)| s.iter()));
    let (pw, ph, gap, left, top) = (250.0, 240.0, 62.0, 62.0, 36.0);
    let w = left + 3.0 * pw + 2.0 * gap + 16.0;
    let h = top + ph + 52.0;
    let mut svg = Svg::new(w, h);
    let opacity = |n: usize| (8.0 / (n.max(1) as f64).sqrt()).clamp(0.1, 0.8);
    for (j, (set, sticks)) in sets.iter().enumerate() {
        let x0 = left + j as f64 * (pw + gap);
        let panel = equal_aspect_panel((x0, top, x0 + pw, top + ph), b, 0.5);
        let title = format!(
            "{}  {} ({})",
            if j == 0 { "Fig. 3b" } else { "" },
            set.1,
            sticks.len()
        );
        begin_panel(
            &mut svg,
            &panel,
            &Labels {
                title: title.trim(),
                x: "X (m)",
                y: "Y (m)",
            },
            &format!("fig3b-{}", set.0),
        );
        let (fx0, fy) = panel.at(panel.x.lo, 0.0);
        let (fx1, _) = panel.at(panel.x.hi, 0.0);
        svg.line(fx0, fy, fx1, fy, &crate::svg::Stroke::solid(INK, 1.0));
        let colour = if set.0 == "generated" {
            INK
        } else {
            NORMAL_FILL
        };
        // Legs depend on the hip position only: each distinct leg is drawn once. Trunks are one
        // line each, so overlaps darken where postures crowd.
        svg.open_group(
            &Attrs::class("sticks")
                .set("data-set", set.0)
                .set("data-count", sticks.len())
                .set("fill", "none")
                .set("stroke", colour)
                .set("stroke-width", "0.8")
                .set("stroke-linejoin", "round"),
        );
        let mut legs: Vec<String> = Vec::new();
        for s in sticks {
            let d = s.leg_path_data(&panel);
            if !legs.contains(&d) {
                legs.push(d);
            }
        }
        svg.path(&legs.join(" "), &Attrs::class("legs"));
        svg.open_group(
            // Aliased: thousands of thin translucent lines look the same and render 2× faster.
            &Attrs::class("trunks")
                .num("stroke-opacity", opacity(sticks.len()))
                .set("shape-rendering", "crispEdges"),
        );
        for s in sticks {
            let (a, b) = panel.at(s.hip.0, s.hip.1);
            let (c, d) = panel.at(s.head.0, s.head.1);
            svg.plain_line(a, b, c, d);
        }
        svg.close_group();
        svg.close_group();
        end_panel(&mut svg);
    }
    Figure::new(
        name,
        "Fig. 3b",
        "The seat-off postures of Fig. 3a as stick figures (foot, shank, thigh and head–arms–trunk \
         of one leg; X forward from the ankle), overlaid: generated, adopted, normal.",
        svg.finish(&root_attrs(name, "Fig. 3b")),
    )
}
