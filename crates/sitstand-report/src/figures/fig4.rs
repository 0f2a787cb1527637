//! Fig. 4: joint angles, angular velocities and accelerations of one movement (hip flexion, knee
//! flexion, ankle dorsiflexion positive), from seat-off to standing.

use sitstand::api::MovementDetail;
use sitstand::joint::Joint;

use super::{root_attrs, Figure};
use crate::plot::{
    begin_panel, end_panel, legend, Corner, Labels, LegendEntry, Panel, Scale, Swatch,
};
use crate::style::JOINT_STROKES;
use crate::svg::{Attrs, Svg};

/// Which quantity a panel shows.
const QUANTITIES: [(&str, &str); 3] = [
    ("angle", "Joint angle (deg)"),
    ("velocity", "Angular velocity (deg/s)"),
    ("acceleration", "Angular acceleration (deg/s²)"),
];

/// Fig. 4 for `detail` (the objective does not matter: kinematics are prescribed).
pub fn figure(detail: &MovementDetail, name: &str, what: &str) -> Figure {
    let (pw, ph, gap, left, top) = (260.0, 260.0, 84.0, 76.0, 36.0);
    let w = left + 3.0 * pw + 2.0 * gap + 14.0;
    let h = top + ph + 52.0;
    let mut svg = Svg::new(w, h);
    let t: Vec<f64> = detail.frames.iter().map(|f| f.time_s).collect();
    for (qi, &(key, y_label)) in QUANTITIES.iter().enumerate() {
        let series: Vec<Vec<f64>> = Joint::ALL
            .iter()
            .map(|&j| {
                detail
                    .frames
                    .iter()
                    .map(|f| {
                        let v = match qi {
                            0 => f.angles_rad,
                            1 => f.velocities_rad_per_s,
                            _ => f.accelerations_rad_per_s2,
                        };
                        v.get(j).to_degrees()
                    })
                    .collect()
            })
            .collect();
        let (lo, hi) = series
            .iter()
            .flatten()
            .fold((0.0f64, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let x0 = left + qi as f64 * (pw + gap);
        let frame = (x0, top, x0 + pw, top + ph);
        let panel = Panel::with_scales(
            frame,
            Scale::exact(0.0, t.last().copied().unwrap_or(1.0), frame.0, frame.2),
            Scale::nice(lo, hi, frame.3, frame.1),
        );
        let title = match qi {
            0 => "Fig. 4  Angles".to_string(),
            1 => "Velocities".into(),
            _ => "Accelerations".into(),
        };
        begin_panel(
            &mut svg,
            &panel,
            &Labels {
                title: &title,
                x: "Time from seat-off (s)",
                y: y_label,
            },
            &format!("{name}-{key}"),
        );
        for (j, values) in Joint::ALL.iter().zip(&series) {
            let pts: Vec<(f64, f64)> = t
                .iter()
                .zip(values)
                .map(|(&ti, &v)| panel.at(ti, v))
                .collect();
            svg.polyline(
                &pts,
                &JOINT_STROKES[j.index()],
                &Attrs::class("curve")
                    .set("data-joint", j.key())
                    .set("data-quantity", key)
                    .set("data-count", pts.len()),
            );
        }
        if qi == 0 {
            let entries: Vec<LegendEntry> = ["Hip flexion", "Knee flexion", "Ankle dorsiflexion"]
                .iter()
                .zip(JOINT_STROKES)
                .map(|(l, s)| LegendEntry::new(Swatch::Line(s), *l))
                .collect();
            legend(&mut svg, &panel, Corner::TopRight, &entries);
        }
        end_panel(&mut svg);
    }
    Figure::new(
        name,
        "Fig. 4",
        format!(
            "Joint angles, angular velocities and accelerations from seat-off to standing of {what}: \
             each joint follows the same normalised cosine, scaled by its seat-off angle."
        ),
        svg.finish(&root_attrs(name, "Fig. 4")),
    )
}
