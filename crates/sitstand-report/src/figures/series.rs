//! Line series against a swept value: lines broken at missing values, markers, 5–95 % whiskers;
//! the panels of the sweep figures.

use crate::plot::{begin_panel, end_panel, Labels, Panel};
use crate::style::{Marker, GREEN, GREY, MUTED, NAVY, VERMILLION};
use crate::svg::{Anchor, Attrs, Stroke, Svg};

/// A missing value as NaN (a gap in a line).
pub fn nan(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

/// An interval over random parameter sets: 5th and 95th percentile, the median, and the number
/// of sets behind it of those run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Whisker {
    pub lo: f64,
    pub hi: f64,
    pub median: f64,
    pub trials: u32,
    pub of: u32,
}

/// One point of a series: x, y (NaN = missing: no value with the nominal parameters) and an
/// optional whisker. A whisker without a point is drawn dashed with a cross at the trials' median
/// and "k/N" beside it, so that an interval never passes for a nominal value.
pub type SeriesPoint = (f64, f64, Option<Whisker>);

/// A line of points drawn with one style.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub stroke: Stroke,
    pub marker: Marker,
    pub points: Vec<SeriesPoint>,
}

/// Series styles of two-parameter sweeps; none uses fine dots, which mark the "least" series.
pub const PALETTE: [(&str, &str); 6] = [
    (NAVY, ""),
    (VERMILLION, "7 3"),
    (GREEN, "12 4"),
    (GREY, "9 3 2 3"),
    ("#cc79a7", "5 2 5 6"),
    ("#e69f00", "14 3 3 3"),
];

pub fn palette_style(i: usize) -> (Stroke, Marker) {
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
pub fn series_panel(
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
                let (lo, hi) = p.2.map_or((p.1, p.1), |w| (w.lo, w.hi));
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
            &Attrs::new().set("fill", MUTED),
        );
    }
    for s in series {
        let pts: Vec<(f64, f64)> = s.points.iter().map(|p| panel.at(p.0, p.1)).collect();
        svg.polyline(
            &pts,
            &s.stroke,
            &Attrs::class("series").set("data-label", &s.label).set(
                "data-count",
                s.points.iter().filter(|p| p.1.is_finite()).count(),
            ),
        );
        let whisker = Stroke::solid(s.stroke.colour, 1.0);
        let orphan = Stroke::dashed(s.stroke.colour, 1.0, "2 2");
        for p in &s.points {
            if let Some(w) = p.2 {
                let x = panel.x.map(p.0);
                let (y0, y1) = (panel.y.map(w.lo), panel.y.map(w.hi));
                let nominal = p.1.is_finite();
                let st = if nominal { &whisker } else { &orphan };
                svg.open_group(
                    &Attrs::class(if nominal {
                        "whisker"
                    } else {
                        "whisker no-nominal"
                    })
                    .set("data-trials", w.trials)
                    .set("data-of", w.of),
                );
                svg.line(x, y0, x, y1, st);
                svg.line(x - 3.0, y0, x + 3.0, y0, st);
                svg.line(x - 3.0, y1, x + 3.0, y1, st);
                if !nominal {
                    let ym = panel.y.map(w.median);
                    svg.line(x - 3.5, ym - 3.5, x + 3.5, ym + 3.5, &whisker);
                    svg.line(x - 3.5, ym + 3.5, x + 3.5, ym - 3.5, &whisker);
                    svg.text(
                        x + 5.0,
                        y1.min(y0) + 3.0,
                        &format!("{}/{}", w.trials, w.of),
                        8.5,
                        Anchor::Start,
                        &Attrs::new().set("fill", MUTED),
                    );
                }
                svg.close_group();
            }
            if p.1.is_finite() {
                let (x, y) = panel.at(p.0, p.1);
                s.marker.draw(
                    svg,
                    x,
                    y,
                    &Attrs::new().num("data-x", p.0).num("data-y", p.1),
                );
            }
        }
    }
    end_panel(svg);
}
