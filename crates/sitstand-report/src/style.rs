//! Colours, line styles and markers. Every pair of things a figure must tell apart differs in
//! more than hue — filled vs open marker, solid vs dashed line, grey level — so the figures stay
//! readable in grey print.

use sitstand::config::Objective;
use sitstand::muscle::Muscle;

use crate::svg::{px, Attrs, Stroke, Svg};

pub const INK: &str = "#222222";
pub const MUTED: &str = "#888888";
pub const NAVY: &str = "#1b3a6b";
pub const VERMILLION: &str = "#d55e00";
pub const GREEN: &str = "#009e73";
pub const GREY: &str = "#6f6f6f";

/// Fig. 3 levels: light → dark grey levels for generated → adopted → normal.
pub const GENERATED_FILL: &str = "#d9d9d9";
pub const ADOPTED_FILL: &str = "#7c95ba";
pub const NORMAL_FILL: &str = NAVY;

/// A point marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Marker {
    /// Filled circle.
    Disc { r: f64, colour: &'static str },
    /// Open upward triangle.
    Triangle { size: f64, colour: &'static str },
    /// Open square.
    Square { size: f64, colour: &'static str },
}

impl Marker {
    /// Fill and stroke attributes of the marker (for an element or a whole group).
    pub fn style(&self) -> Attrs {
        match *self {
            Marker::Disc { colour, .. } => Attrs::new()
                .set("fill", colour)
                .set("fill-opacity", "0.8")
                .set("stroke", colour)
                .set("stroke-width", "0.6"),
            Marker::Triangle { colour, .. } => Attrs::new()
                .set("fill", "#ffffff")
                .set("fill-opacity", "0.4")
                .set("stroke", colour)
                .set("stroke-width", "1.1"),
            Marker::Square { colour, .. } => Attrs::new()
                .set("fill", "#ffffff")
                .set("stroke", colour)
                .set("stroke-width", "1.2"),
        }
    }

    /// Draws the marker centred at (x, y) with its style; `attrs` go on the element too.
    pub fn draw(&self, svg: &mut Svg, x: f64, y: f64, attrs: &Attrs) {
        self.draw_bare(svg, x, y, &self.style().with(attrs));
    }

    /// Draws the shape only, with exactly `attrs` (style inherited from the enclosing group).
    pub fn draw_bare(&self, svg: &mut Svg, x: f64, y: f64, attrs: &Attrs) {
        match *self {
            Marker::Disc { r, .. } => svg.circle(x, y, r, attrs),
            Marker::Triangle { size, .. } => {
                let h = size * 0.866;
                let d = format!(
                    "M{} {}l{} {}h{}z",
                    px(x),
                    px(y - 2.0 * h / 3.0),
                    px(size / 2.0),
                    px(h),
                    px(-size)
                );
                svg.path(&d, attrs);
            }
            Marker::Square { size, .. } => {
                svg.rect(x - size / 2.0, y - size / 2.0, size, size, attrs)
            }
        }
    }
}

/// How an objective is drawn everywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectiveStyle {
    pub colour: &'static str,
    pub marker: Marker,
    pub line: Stroke,
    /// Fit line (thinner than curves).
    pub fit: Stroke,
    pub band: Stroke,
}

pub fn objective_style(o: Objective) -> ObjectiveStyle {
    match o {
        Objective::ActivationSquared => ObjectiveStyle {
            colour: NAVY,
            marker: Marker::Disc {
                r: 2.6,
                colour: NAVY,
            },
            line: Stroke::solid(NAVY, 2.0),
            fit: Stroke::solid(INK, 1.6),
            band: Stroke::solid("#7f8fa8", 0.9).with_opacity(0.7),
        },
        Objective::StressSquared => ObjectiveStyle {
            colour: VERMILLION,
            marker: Marker::Triangle {
                size: 6.5,
                colour: VERMILLION,
            },
            line: Stroke::dashed(VERMILLION, 2.0, "7 3"),
            fit: Stroke::dashed(INK, 1.6, "7 3"),
            band: Stroke::dashed("#e0a070", 0.9, "2 1.5").with_opacity(0.8),
        },
    }
}

/// The objective's name in legends: "J1 (Σ activation²)".
pub fn objective_label(o: Objective) -> String {
    match o {
        Objective::ActivationSquared => "J1 = Σ activation²".into(),
        Objective::StressSquared => "J2 = Σ stress²".into(),
    }
}

/// Joint curves of Fig. 4: hip, knee, ankle.
pub const JOINT_STROKES: [Stroke; 3] = [
    Stroke::solid(NAVY, 2.0),
    Stroke::dashed(VERMILLION, 2.0, "7 3"),
    Stroke::dashed(GREEN, 2.2, "2 2.5"),
];

/// The muscles of the Fig. 6 force curves and how each is drawn.
pub const CURVE_MUSCLES: [(Muscle, Stroke); 4] = [
    (Muscle::GluteusMaximus, Stroke::solid(NAVY, 2.0)),
    (Muscle::Hamstrings, Stroke::dashed(VERMILLION, 2.0, "7 3")),
    (Muscle::Vastus, Stroke::dashed(GREEN, 2.0, "9 3 2 3")),
    (Muscle::RectusFemoris, Stroke::dashed(GREY, 2.2, "2 2.5")),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative luminance (sRGB, WCAG): what a colour becomes in grey print.
    fn luminance(hex: &str) -> f64 {
        let c = |i: usize| {
            let v = u8::from_str_radix(&hex[i..i + 2], 16).unwrap() as f64 / 255.0;
            if v <= 0.04045 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * c(1) + 0.7152 * c(3) + 0.0722 * c(5)
    }

    #[test]
    fn the_objectives_differ_in_grey_print() {
        let [a, b] = Objective::ALL.map(objective_style);
        assert!(
            matches!(a.marker, Marker::Disc { .. }) && matches!(b.marker, Marker::Triangle { .. })
        );
        assert_ne!(a.line.dash, b.line.dash);
        assert_ne!(a.fit.dash, b.fit.dash);
        assert!((luminance(a.colour) - luminance(b.colour)).abs() > 0.1);
    }

    #[test]
    fn curves_of_one_panel_differ_in_dash_pattern() {
        let dashes: Vec<&str> = JOINT_STROKES.iter().map(|s| s.dash).collect();
        assert!(dashes[0] != dashes[1] && dashes[1] != dashes[2] && dashes[0] != dashes[2]);
        let dashes: Vec<&str> = CURVE_MUSCLES.iter().map(|(_, s)| s.dash).collect();
        for i in 0..dashes.len() {
            for j in i + 1..dashes.len() {
                assert_ne!(dashes[i], dashes[j]);
            }
        }
    }

    #[test]
    fn posture_sets_get_darker_grey_levels() {
        let l = [GENERATED_FILL, ADOPTED_FILL, NORMAL_FILL].map(luminance);
        assert!(l[0] - l[1] > 0.15 && l[1] - l[2] > 0.15, "{l:?}");
    }
}
