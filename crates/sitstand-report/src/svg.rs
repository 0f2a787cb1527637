//! A minimal SVG writer: elements appended to a string, numbers written with one decimal (pixels)
//! so that the same figure always gives the same bytes.

use std::fmt::Write;

/// Font stack of every figure. PNGs are rendered with the embedded DejaVu Sans; browsers use it
/// when installed and a similar sans-serif otherwise.
pub const FONT_FAMILY: &str = "DejaVu Sans, Verdana, Arial, sans-serif";

/// A pixel coordinate or length as written: rounded to 0.1 px, no trailing zeros.
pub fn px(v: f64) -> String {
    let r = (v * 10.0).round() / 10.0;
    let r = if r == 0.0 { 0.0 } else { r }; // no "-0"
    if r.fract() == 0.0 {
        format!("{r:.0}")
    } else {
        format!("{r:.1}")
    }
}

/// A data value as written into `data-*` attributes: 6 significant decimals at most.
pub fn datum(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// Escapes text for element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// The attributes of an SVG element, written in the order given, each value escaped: typed
/// attributes instead of pasted text fragments, so a figure cannot emit a malformed element, and
/// the same figure always gives the same bytes.
///
/// ```
/// use sitstand_report::svg::Attrs;
///
/// let a = Attrs::class("points").set("data-count", 3).num("data-slope", 0.1 + 0.2);
/// assert_eq!(a.to_string(), r#" class="points" data-count="3" data-slope="0.3""#);
/// assert_eq!(Attrs::new().set("data-label", "a < \"b\"").to_string(), r#" data-label="a &lt; &quot;b&quot;""#);
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Attrs(Vec<(&'static str, String)>);

impl Attrs {
    pub fn new() -> Attrs {
        Attrs::default()
    }

    /// `class="…"`.
    pub fn class(class: &str) -> Attrs {
        Attrs::new().set("class", class)
    }

    /// An attribute with any displayable value (text is escaped).
    pub fn set(mut self, name: &'static str, value: impl std::fmt::Display) -> Attrs {
        self.0.push((name, escape(&value.to_string())));
        self
    }

    /// A data value, written with [`datum`].
    pub fn num(self, name: &'static str, value: f64) -> Attrs {
        self.set(name, datum(value))
    }

    /// A pixel length or position, written with [`px`].
    pub fn px(self, name: &'static str, value: f64) -> Attrs {
        self.set(name, px(value))
    }

    /// These attributes followed by `more`.
    pub fn with(mut self, more: &Attrs) -> Attrs {
        self.0.extend(more.0.iter().cloned());
        self
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// Each attribute preceded by a space: ` name="value"`.
impl std::fmt::Display for Attrs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (name, value) in &self.0 {
            write!(f, r#" {name}="{value}""#)?;
        }
        Ok(())
    }
}

/// Attributes of an element that always writes a space before them (`<rect … />`).
fn spaced(attrs: &Attrs) -> String {
    if attrs.is_empty() {
        " ".into()
    } else {
        attrs.to_string()
    }
}

/// Stroke of a line or outline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    pub colour: &'static str,
    pub width: f64,
    /// `stroke-dasharray` in px, empty for solid.
    pub dash: &'static str,
    pub opacity: f64,
}

impl Stroke {
    pub const fn solid(colour: &'static str, width: f64) -> Stroke {
        Stroke {
            colour,
            width,
            dash: "",
            opacity: 1.0,
        }
    }
    pub const fn dashed(colour: &'static str, width: f64, dash: &'static str) -> Stroke {
        Stroke {
            colour,
            width,
            dash,
            opacity: 1.0,
        }
    }
    pub const fn with_opacity(self, opacity: f64) -> Stroke {
        Stroke { opacity, ..self }
    }

    /// The stroke as attributes (no fill).
    pub fn attrs(&self) -> Attrs {
        let mut a = Attrs::new()
            .set("fill", "none")
            .set("stroke", self.colour)
            .px("stroke-width", self.width);
        if !self.dash.is_empty() {
            a = a.set("stroke-dasharray", self.dash);
        }
        if self.opacity < 1.0 {
            a = a.num("stroke-opacity", self.opacity);
        }
        a
    }
}

/// Horizontal anchoring of text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

impl Anchor {
    fn key(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Approximate advance width of `text` in DejaVu Sans at `size` px (for layout only).
pub fn text_width(text: &str, size: f64) -> f64 {
    let em: f64 = text
        .chars()
        .map(|c| match c {
            'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '\'' | '|' | '!' => 0.28,
            ' ' | 'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '-' | '/' => 0.38,
            'm' | 'w' | 'M' | 'W' | '%' => 0.92,
            '0'..='9' => 0.64,
            c if c.is_ascii_uppercase() => 0.70,
            c if c.is_ascii_lowercase() => 0.61,
            _ => 0.70,
        })
        .sum();
    em * size
}

/// An SVG document being written.
#[derive(Debug, Clone)]
pub struct Svg {
    width: f64,
    height: f64,
    body: String,
    depth: usize,
}

impl Svg {
    pub fn new(width: f64, height: f64) -> Svg {
        Svg {
            width,
            height,
            body: String::new(),
            depth: 0,
        }
    }

    pub fn width(&self) -> f64 {
        self.width
    }

    pub fn height(&self) -> f64 {
        self.height
    }

    /// Opens a `<g>` with `attrs`.
    pub fn open_group(&mut self, attrs: &Attrs) {
        let _ = writeln!(self.body, "<g{attrs}>");
        self.depth += 1;
    }

    pub fn close_group(&mut self) {
        assert!(self.depth > 0, "close_group without open_group");
        self.depth -= 1;
        self.body.push_str("</g>\n");
    }

    /// A line without attributes of its own (its stroke set by the enclosing group).
    pub fn plain_line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            px(x1),
            px(y1),
            px(x2),
            px(y2)
        );
    }

    pub fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: &Stroke) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"{}/>"#,
            px(x1),
            px(y1),
            px(x2),
            px(y2),
            stroke.attrs()
        );
    }

    /// A polyline through `points`; NaN points split it into separate runs.
    pub fn polyline(&mut self, points: &[(f64, f64)], stroke: &Stroke, attrs: &Attrs) {
        let d = path_data(points);
        if d.is_empty() {
            return;
        }
        let _ = writeln!(self.body, r#"<path{attrs} d="{d}"{}/>"#, stroke.attrs());
    }

    /// A path with explicit data and attributes.
    pub fn path(&mut self, d: &str, attrs: &Attrs) {
        let _ = writeln!(self.body, r#"<path d="{d}"{attrs}/>"#);
    }

    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, attrs: &Attrs) {
        let _ = writeln!(
            self.body,
            r#"<rect x="{}" y="{}" width="{}" height="{}"{}/>"#,
            px(x),
            px(y),
            px(w),
            px(h),
            spaced(attrs)
        );
    }

    pub fn circle(&mut self, x: f64, y: f64, r: f64, attrs: &Attrs) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{}" cy="{}" r="{}"{}/>"#,
            px(x),
            px(y),
            px(r),
            spaced(attrs)
        );
    }

    /// Text at (x, y) (baseline), escaped.
    pub fn text(&mut self, x: f64, y: f64, text: &str, size: f64, anchor: Anchor, attrs: &Attrs) {
        let _ = writeln!(
            self.body,
            r#"<text x="{}" y="{}" font-size="{}" text-anchor="{}"{attrs}>{}</text>"#,
            px(x),
            px(y),
            px(size),
            anchor.key(),
            escape(text)
        );
    }

    /// Text rotated by −90° about (x, y) (vertical axis titles).
    pub fn vertical_text(&mut self, x: f64, y: f64, text: &str, size: f64, attrs: &Attrs) {
        let _ = writeln!(
            self.body,
            r#"<text x="0" y="0" font-size="{}" text-anchor="middle" transform="translate({} {}) rotate(-90)"{attrs}>{}</text>"#,
            px(size),
            px(x),
            px(y),
            escape(text)
        );
    }

    /// The finished document: root element with `root` attributes (e.g. a `class` and `data-*`
    /// describing the figure).
    pub fn finish(self, root: &Attrs) -> String {
        assert_eq!(self.depth, 0, "unclosed group");
        let mut out = String::with_capacity(self.body.len() + 512);
        let _ = writeln!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT_FAMILY}"{}>"#,
            spaced(root),
            w = px(self.width),
            h = px(self.height),
        );
        let _ = writeln!(
            out,
            r##"<rect x="0" y="0" width="{}" height="{}" fill="#ffffff"/>"##,
            px(self.width),
            px(self.height)
        );
        out.push_str(&self.body);
        out.push_str("</svg>\n");
        out
    }
}

/// SVG path data through `points` (`M x y L x y …`); NaN points break the line.
pub fn path_data(points: &[(f64, f64)]) -> String {
    let mut d = String::new();
    let mut pen_down = false;
    for &(x, y) in points {
        if !(x.is_finite() && y.is_finite()) {
            pen_down = false;
            continue;
        }
        if !d.is_empty() {
            d.push(' ');
        }
        d.push(if pen_down { 'L' } else { 'M' });
        let _ = write!(d, "{} {}", px(x), px(y));
        pen_down = true;
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_stable() {
        assert_eq!(px(12.0), "12");
        assert_eq!(px(12.345), "12.3");
        assert_eq!(px(-0.01), "0");
        assert_eq!(datum(0.1 + 0.2), "0.3");
        assert_eq!(datum(-0.0000001), "0");
        assert_eq!(datum(f64::NAN), "");
    }

    #[test]
    fn text_is_escaped() {
        let mut s = Svg::new(10.0, 10.0);
        s.text(
            1.0,
            2.0,
            "a < b & \"c\"",
            10.0,
            Anchor::Start,
            &Attrs::new(),
        );
        let out = s.finish(&Attrs::new());
        assert!(out.contains("a &lt; b &amp; &quot;c&quot;"));
    }

    #[test]
    fn nan_splits_a_line() {
        let d = path_data(&[
            (0.0, 0.0),
            (1.0, 1.0),
            (f64::NAN, 0.0),
            (2.0, 2.0),
            (3.0, 3.0),
        ]);
        assert_eq!(d, "M0 0 L1 1 M2 2 L3 3");
    }
}
