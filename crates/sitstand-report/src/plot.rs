//! Axes for the figures: linear scales with round ticks, a framed plot area with tick labels,
//! axis titles and units, and legends. Every plot area records its data ranges and pixel frame
//! in `data-*` attributes so tests can check what a figure shows.

use crate::style::{Marker, INK, MUTED};
use crate::svg::{text_width, Anchor, Attrs, Stroke, Svg};

/// A linear map from data values to pixels, with its tick values.
#[derive(Debug, Clone, PartialEq)]
pub struct Scale {
    pub lo: f64,
    pub hi: f64,
    pub px_lo: f64,
    pub px_hi: f64,
    pub ticks: Vec<f64>,
    step: f64,
}

/// Most ticks an axis carries; a step giving more is replaced by a nice step for the range.
pub const MAX_TICKS: usize = 1_000;

/// A round step (1, 2, 2.5 or 5 × 10ⁿ) giving about `target` intervals over `span`. A span that
/// is not positive and finite (one value, no data) gets a step of 1, so that tick loops end.
pub fn nice_step(span: f64, target: f64) -> f64 {
    let raw = span / target;
    if !(raw.is_finite() && raw > f64::MIN_POSITIVE * 1e10) {
        return 1.0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 2.5 {
        2.5
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

impl Scale {
    /// A scale enclosing `[data_lo, data_hi]` on round ticks, mapped onto `[px_lo, px_hi]`
    /// (for a vertical axis pass the bottom pixel as `px_lo`).
    pub fn nice(data_lo: f64, data_hi: f64, px_lo: f64, px_hi: f64) -> Scale {
        let (mut lo, mut hi) = if data_lo.is_finite() && data_hi.is_finite() {
            (data_lo.min(data_hi), data_lo.max(data_hi))
        } else {
            (0.0, 1.0)
        };
        if hi - lo < 1e-12 {
            let pad = if lo.abs() > 1e-12 {
                lo.abs() * 0.1
            } else {
                1.0
            };
            lo -= pad;
            hi += pad;
        }
        let target = ((px_hi - px_lo).abs() / 70.0).clamp(3.0, 8.0);
        let step = nice_step(hi - lo, target);
        // A little air between the data and the frame, then out to the next tick.
        // (Not across zero: data that start or end at zero keep the axis there.)
        let pad = 0.02 * (hi - lo);
        let padded_lo = if lo >= 0.0 {
            (lo - pad).max(0.0)
        } else {
            lo - pad
        };
        let padded_hi = if hi <= 0.0 {
            (hi + pad).min(0.0)
        } else {
            hi + pad
        };
        let lo = (padded_lo / step).floor() * step;
        let hi = (padded_hi / step).ceil() * step;
        Scale::fixed(lo, hi, step, px_lo, px_hi)
    }

    /// A scale over exactly `[lo, hi]` (e.g. a movement's duration), round ticks inside it.
    pub fn exact(lo: f64, hi: f64, px_lo: f64, px_hi: f64) -> Scale {
        let target = ((px_hi - px_lo).abs() / 70.0).clamp(3.0, 8.0);
        let step = nice_step(hi - lo, target);
        let mut s = Scale::fixed(lo, hi, step, px_lo, px_hi);
        s.ticks = ticks_between(lo, hi, s.step);
        s
    }

    /// A scale over exactly `[lo, hi]` with ticks every `step` (a step giving more than
    /// [`MAX_TICKS`] ticks, or none that is finite, is replaced by a nice one for the range).
    pub fn fixed(lo: f64, hi: f64, step: f64, px_lo: f64, px_hi: f64) -> Scale {
        let count = (hi - lo) / step;
        let step = if count.is_finite() && (0.0..=MAX_TICKS as f64).contains(&count) {
            step
        } else {
            nice_step(hi - lo, 5.0)
        };
        let n = ((hi - lo) / step).round().clamp(0.0, MAX_TICKS as f64) as i64;
        let ticks = (0..=n)
            .map(|i| {
                let t = lo + i as f64 * step;
                // Snap float noise (0.30000000000000004) to the step's precision.
                (t / step).round() * step
            })
            .filter(|t| *t >= lo - 1e-9 * step && *t <= hi + 1e-9 * step)
            .collect();
        Scale {
            lo,
            hi,
            px_lo,
            px_hi,
            ticks,
            step,
        }
    }

    pub fn map(&self, v: f64) -> f64 {
        self.px_lo + (v - self.lo) / (self.hi - self.lo) * (self.px_hi - self.px_lo)
    }

    /// Pixels per data unit (signed).
    pub fn px_per_unit(&self) -> f64 {
        (self.px_hi - self.px_lo) / (self.hi - self.lo)
    }

    pub fn contains(&self, v: f64) -> bool {
        v >= self.lo && v <= self.hi
    }

    /// A tick label with as many decimals as the step needs.
    pub fn label(&self, v: f64) -> String {
        let decimals = (0..6)
            .find(|&d| {
                let scaled = self.step * 10f64.powi(d);
                (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
            })
            .unwrap_or(6) as usize;
        let s = format!("{v:.decimals$}");
        if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
            s[1..].to_string()
        } else {
            s.replace('-', "−")
        }
    }
}

/// The multiples of `step` in `[lo, hi]` (with a slack of 1e-9 step), at most [`MAX_TICKS`]
/// of them.
pub fn ticks_between(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let (first, last) = ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor());
    if !(first.is_finite() && last.is_finite()) || last - first > MAX_TICKS as f64 {
        return Vec::new();
    }
    (first as i64..=last as i64)
        .map(|i| i as f64 * step)
        .collect()
}

/// A framed plot area with its two scales.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    pub x: Scale,
    pub y: Scale,
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Panel {
    /// A panel over the pixel frame `(left, top, right, bottom)` enclosing the given data ranges.
    pub fn new(frame: (f64, f64, f64, f64), x: (f64, f64), y: (f64, f64)) -> Panel {
        let (left, top, right, bottom) = frame;
        Panel {
            x: Scale::nice(x.0, x.1, left, right),
            y: Scale::nice(y.0, y.1, bottom, top),
            left,
            top,
            right,
            bottom,
        }
    }

    /// A panel with given scales over the same frame.
    pub fn with_scales(frame: (f64, f64, f64, f64), x: Scale, y: Scale) -> Panel {
        let (left, top, right, bottom) = frame;
        Panel {
            x,
            y,
            left,
            top,
            right,
            bottom,
        }
    }

    /// Pixel position of a data point.
    pub fn at(&self, x: f64, y: f64) -> (f64, f64) {
        (self.x.map(x), self.y.map(y))
    }

    /// Data attributes describing the panel (ranges and frame).
    pub fn data_attrs(&self) -> Attrs {
        Attrs::new()
            .num("data-x-min", self.x.lo)
            .num("data-x-max", self.x.hi)
            .num("data-y-min", self.y.lo)
            .num("data-y-max", self.y.hi)
            .px("data-left", self.left)
            .px("data-top", self.top)
            .px("data-right", self.right)
            .px("data-bottom", self.bottom)
    }
}

/// Titles of a panel.
#[derive(Debug, Clone, Copy)]
pub struct Labels<'a> {
    pub title: &'a str,
    /// Axis title with its unit, e.g. "Seat-off hip flexion (deg)".
    pub x: &'a str,
    pub y: &'a str,
}

pub const TICK_FONT: f64 = 11.0;
pub const LABEL_FONT: f64 = 12.5;
pub const TITLE_FONT: f64 = 13.5;

/// Draws grid, frame, ticks, tick labels and titles of a panel. Opens a group that the caller
/// fills with the data and closes with [`end_panel`].
pub fn begin_panel(svg: &mut Svg, panel: &Panel, labels: &Labels, id: &str) {
    let grid = Stroke::solid("#e3e3e3", 0.8);
    let frame = Stroke::solid(INK, 1.0);
    let tick = Stroke::solid(INK, 1.0);
    svg.open_group(
        &Attrs::class("panel")
            .set("id", id)
            .with(&panel.data_attrs()),
    );
    svg.open_group(&Attrs::class("axes"));
    let ink = Attrs::new().set("fill", INK);
    for &t in &panel.x.ticks {
        let x = panel.x.map(t);
        svg.line(x, panel.top, x, panel.bottom, &grid);
        svg.line(x, panel.bottom, x, panel.bottom + 4.0, &tick);
        svg.text(
            x,
            panel.bottom + 16.0,
            &panel.x.label(t),
            TICK_FONT,
            Anchor::Middle,
            &ink,
        );
    }
    let mut widest: f64 = 0.0;
    for &t in &panel.y.ticks {
        let y = panel.y.map(t);
        svg.line(panel.left, y, panel.right, y, &grid);
        svg.line(panel.left - 4.0, y, panel.left, y, &tick);
        let label = panel.y.label(t);
        widest = widest.max(text_width(&label, TICK_FONT));
        svg.text(
            panel.left - 7.0,
            y + 4.0,
            &label,
            TICK_FONT,
            Anchor::End,
            &ink,
        );
    }
    svg.rect(
        panel.left,
        panel.top,
        panel.right - panel.left,
        panel.bottom - panel.top,
        &Attrs::new()
            .set("fill", "none")
            .set("stroke", frame.colour)
            .px("stroke-width", frame.width),
    );
    let cx = 0.5 * (panel.left + panel.right);
    svg.text(
        cx,
        panel.bottom + 34.0,
        labels.x,
        LABEL_FONT,
        Anchor::Middle,
        &Attrs::class("x-label").set("fill", INK),
    );
    svg.vertical_text(
        panel.left - widest - 16.0,
        0.5 * (panel.top + panel.bottom),
        labels.y,
        LABEL_FONT,
        &Attrs::class("y-label").set("fill", INK),
    );
    if !labels.title.is_empty() {
        svg.text(
            panel.left,
            panel.top - 9.0,
            labels.title,
            TITLE_FONT,
            Anchor::Start,
            &Attrs::class("title")
                .set("font-weight", "bold")
                .set("fill", INK),
        );
    }
    svg.close_group();
}

/// Closes the group opened by [`begin_panel`].
pub fn end_panel(svg: &mut Svg) {
    svg.close_group();
}

/// What a legend entry shows beside its label.
#[derive(Debug, Clone, Copy)]
pub enum Swatch {
    Marker(Marker),
    Line(Stroke),
    /// Line with a marker on it.
    LineMarker(Stroke, Marker),
    /// A filled square.
    Fill(&'static str),
    /// A vertical whisker (uncertainty band).
    Whisker(Stroke),
}

#[derive(Debug, Clone)]
pub struct LegendEntry {
    pub swatch: Swatch,
    pub label: String,
}

impl LegendEntry {
    pub fn new(swatch: Swatch, label: impl Into<String>) -> LegendEntry {
        LegendEntry {
            swatch,
            label: label.into(),
        }
    }
}

pub const LEGEND_FONT: f64 = 11.0;
const LEGEND_ROW: f64 = 16.0;
const SWATCH_W: f64 = 26.0;

/// Size of a legend box for `entries`.
pub fn legend_size(entries: &[LegendEntry]) -> (f64, f64) {
    let w = entries
        .iter()
        .map(|e| text_width(&e.label, LEGEND_FONT))
        .fold(0.0, f64::max);
    (w + SWATCH_W + 18.0, entries.len() as f64 * LEGEND_ROW + 8.0)
}

/// Where to put a legend inside a panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    TopLeft,
    TopRight,
    BottomRight,
    BottomLeft,
}

/// Draws a legend box in a corner of `panel`.
pub fn legend(svg: &mut Svg, panel: &Panel, corner: Corner, entries: &[LegendEntry]) {
    let (w, h) = legend_size(entries);
    let (x, y) = match corner {
        Corner::TopLeft => (panel.left + 8.0, panel.top + 8.0),
        Corner::TopRight => (panel.right - 8.0 - w, panel.top + 8.0),
        Corner::BottomRight => (panel.right - 8.0 - w, panel.bottom - 8.0 - h),
        Corner::BottomLeft => (panel.left + 8.0, panel.bottom - 8.0 - h),
    };
    legend_at(svg, x, y, entries);
}

/// Draws a legend box with its top-left corner at (x, y).
pub fn legend_at(svg: &mut Svg, x: f64, y: f64, entries: &[LegendEntry]) {
    let (w, h) = legend_size(entries);
    // Legends let the pointer through to the points beneath (the report's hover).
    svg.open_group(&Attrs::class("legend").set("pointer-events", "none"));
    svg.rect(
        x,
        y,
        w,
        h,
        &Attrs::new()
            .set("fill", "#ffffff")
            .set("fill-opacity", "0.92")
            .set("stroke", MUTED)
            .set("stroke-width", "0.8"),
    );
    for (i, e) in entries.iter().enumerate() {
        let cy = y + 4.0 + LEGEND_ROW * (i as f64 + 0.5);
        let sx = x + 6.0;
        match e.swatch {
            Swatch::Marker(m) => m.draw(svg, sx + SWATCH_W / 2.0, cy, &Attrs::new()),
            Swatch::Line(s) => svg.line(sx, cy, sx + SWATCH_W, cy, &s),
            Swatch::LineMarker(s, m) => {
                svg.line(sx, cy, sx + SWATCH_W, cy, &s);
                m.draw(svg, sx + SWATCH_W / 2.0, cy, &Attrs::new());
            }
            Swatch::Fill(c) => svg.rect(
                sx + SWATCH_W / 2.0 - 5.0,
                cy - 5.0,
                10.0,
                10.0,
                &Attrs::new()
                    .set("fill", c)
                    .set("stroke", INK)
                    .set("stroke-width", "0.5"),
            ),
            Swatch::Whisker(s) => {
                let xm = sx + SWATCH_W / 2.0;
                svg.line(xm, cy - 6.0, xm, cy + 6.0, &s);
                svg.line(xm - 3.0, cy - 6.0, xm + 3.0, cy - 6.0, &s);
                svg.line(xm - 3.0, cy + 6.0, xm + 3.0, cy + 6.0, &s);
            }
        }
        svg.text(
            sx + SWATCH_W + 6.0,
            cy + 4.0,
            &e.label,
            LEGEND_FONT,
            Anchor::Start,
            &Attrs::new().set("fill", INK),
        );
    }
    svg.close_group();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_scale_encloses_the_data_on_round_ticks() {
        let s = Scale::nice(83.2, 141.7, 0.0, 400.0);
        assert!(s.lo <= 83.2 && s.hi >= 141.7);
        assert_eq!(s.ticks.first().copied(), Some(s.lo));
        assert_eq!(s.ticks.last().copied(), Some(s.hi));
        for t in &s.ticks {
            assert_eq!(t % 10.0, 0.0, "{t}");
        }
        assert_eq!(s.map(s.lo), 0.0);
        assert_eq!(s.map(s.hi), 400.0);
    }

    #[test]
    fn tick_labels_have_the_steps_decimals() {
        let s = Scale::fixed(0.0, 1.0, 0.25, 0.0, 100.0);
        assert_eq!(s.label(0.5), "0.50");
        assert_eq!(s.label(0.25), "0.25");
        let s = Scale::fixed(-1.0, 1.0, 0.5, 0.0, 100.0);
        assert_eq!(s.label(-0.5), "−0.5");
        assert_eq!(s.label(0.0), "0.0");
        let s = Scale::fixed(0.0, 100.0, 20.0, 0.0, 100.0);
        assert_eq!(s.label(40.0), "40");
    }

    #[test]
    fn a_zero_span_gets_a_step_and_a_bounded_number_of_ticks() {
        assert_eq!(nice_step(0.0, 5.0), 1.0);
        assert_eq!(nice_step(f64::NAN, 5.0), 1.0);
        let s = Scale::fixed(9.5, 10.5, 2.5e-308, 0.0, 100.0);
        assert!(s.ticks.len() <= MAX_TICKS, "{}", s.ticks.len());
        assert!(ticks_between(0.0, 1.0, 1e-300).is_empty());
    }

    #[test]
    fn degenerate_ranges_still_give_a_scale() {
        let s = Scale::nice(5.0, 5.0, 0.0, 100.0);
        assert!(s.lo < 5.0 && s.hi > 5.0);
        let s = Scale::nice(f64::NAN, f64::NAN, 0.0, 100.0);
        assert!(s.hi > s.lo);
    }
}
