//! The advice figures (`sitstand advise`): the advised movement as a Fig. 6-style sequence, and
//! the advised seat-off posture over the typical normal one, with the seat, its front edge, the
//! foot placement and the trunk lean marked.

use sitstand::api::{Advice, AdvisedMovement, MovementDetail};
use sitstand::body::BodyModel;
use sitstand::joint::JointAngles;

use super::series::nan;
use super::{root_attrs, Figure};
use crate::plot::{begin_panel, end_panel, legend_at, legend_size, Labels, LegendEntry, Swatch};
use crate::stick::{bounds, equal_aspect_panel, Stick};
use crate::style::{INK, MUTED, NAVY, VERMILLION};
use crate::svg::{Anchor, Attrs, Stroke, Svg};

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
        &Attrs::class("title")
            .set("font-weight", "bold")
            .set("fill", INK),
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
        &Attrs::class("seat")
            .set("fill", "#ececec")
            .set("stroke", "#9a9a9a")
            .set("stroke-width", "1"),
    );
    svg.text(
        sx1 - 4.0,
        sy + 14.0,
        &format!("seat {:.2} m", seat_y),
        10.5,
        Anchor::End,
        &Attrs::new().set("fill", INK),
    );
    if let Some((t, s)) = &other {
        svg.path(
            &s.path_data(&panel),
            &Attrs::class("stick typical")
                .num("data-hip-x-cm", t.hip_x_cm)
                .set("fill", "none")
                .set("stroke", "#a8a8a8")
                .set("stroke-width", "2.2")
                .set("stroke-dasharray", "6 3")
                .set("stroke-linejoin", "round"),
        );
    }
    svg.path(
        &stick.path_data(&panel),
        &Attrs::class("stick advised")
            .num("data-hip-x-cm", m.hip_x_cm)
            .num("data-trunk-deg", m.trunk_deg)
            .set("fill", "none")
            .set("stroke", NAVY)
            .set("stroke-width", "3")
            .set("stroke-linejoin", "round")
            .set("stroke-linecap", "round"),
    );
    let (hx, hy) = panel.at(stick.head.0, stick.head.1);
    svg.circle(hx, hy, 5.0, &Attrs::new().set("fill", NAVY));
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
        &Attrs::class("foot-placement").set("fill", VERMILLION),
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
        &Attrs::new().set("fill", INK),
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
