//! The figures, each drawn to one SVG document: the paper's (Figs 3–6), the sweep figure and
//! the advice figures, one file per figure family.

pub mod advice;
pub mod fig3;
pub mod fig4;
pub mod fig5;
pub mod fig6;
pub mod series;
pub mod sweep;

/// One finished figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File stem under `figures/` and element id in the report (`fig5a_hjcf_vs_seat_off_hip`).
    pub name: String,
    /// "Fig. 5a".
    pub label: String,
    /// One-paragraph caption (plain text).
    pub caption: String,
    /// The SVG document.
    pub svg: String,
}

impl Figure {
    pub fn new(
        name: impl Into<String>,
        label: impl Into<String>,
        caption: impl Into<String>,
        svg: String,
    ) -> Figure {
        Figure {
            name: name.into(),
            label: label.into(),
            caption: caption.into(),
            svg,
        }
    }
}

impl Figure {
    /// The figure with a model label (e.g. the paper-calibrated preset's) as a footer line in
    /// red and at the end of its caption; unchanged for `None` (the literature default), so that
    /// a calibrated result is never shown without saying so.
    pub fn labelled(mut self, label: Option<&str>) -> Figure {
        let Some(label) = label else { return self };
        let text = format!("Model: {label}");
        let first_end = self.svg.find('\n').expect("an SVG root line");
        let attr = |name: &str| -> Option<f64> {
            let root = &self.svg[..first_end];
            let at = root.find(&format!(" {name}=\""))? + name.len() + 3;
            root[at..].split('"').next()?.parse().ok()
        };
        let (Some(w), Some(h)) = (attr("width"), attr("height")) else {
            return self;
        };
        let lines = wrap_words(&text, label_chars_per_line(w));
        let h2 = h + 8.0 + LABEL_LINE_PX * lines.len() as f64;
        let (ws, hs, h2s) = (crate::svg::px(w), crate::svg::px(h), crate::svg::px(h2));
        let root = self.svg[..first_end]
            .replacen(
                &format!(" height=\"{hs}\""),
                &format!(" height=\"{h2s}\""),
                1,
            )
            .replacen(
                &format!("viewBox=\"0 0 {ws} {hs}\""),
                &format!("viewBox=\"0 0 {ws} {h2s}\""),
                1,
            );
        let rest = self.svg[first_end..].replacen(
            &format!("width=\"{ws}\" height=\"{hs}\" fill=\"#ffffff\""),
            &format!("width=\"{ws}\" height=\"{h2s}\" fill=\"#ffffff\""),
            1,
        );
        let body = rest.trim_end().trim_end_matches("</svg>").to_string();
        let mut svg = crate::svg::Svg::new(w, h2);
        for (i, line) in lines.iter().enumerate() {
            svg.text(
                LABEL_MARGIN_PX,
                h + 15.0 + LABEL_LINE_PX * i as f64,
                line,
                LABEL_FONT_PX,
                crate::svg::Anchor::Start,
                &crate::svg::Attrs::class("model-label")
                    .set("fill", crate::style::VERMILLION)
                    .set("font-weight", "bold"),
            );
        }
        let label_svg = svg.finish(&crate::svg::Attrs::new());
        let label_elements: String = label_svg
            .lines()
            .filter(|l| l.contains("model-label"))
            .map(|l| format!("{l}\n"))
            .collect();
        assert_eq!(
            label_elements.lines().count(),
            lines.len(),
            "one text element per label line"
        );
        self.svg = format!("{root}{body}{label_elements}</svg>\n");
        self.caption = format!("{} {text}.", self.caption);
        self
    }
}

/// The model label's font size, line pitch and left margin (px).
const LABEL_FONT_PX: f64 = 10.0;
const LABEL_LINE_PX: f64 = 14.0;
const LABEL_MARGIN_PX: f64 = 10.0;

/// How many characters of the bold label fit on a line of a figure `width_px` wide, margins on
/// both sides: an average bold sans-serif character is about 0.62 of the font size wide (a
/// conservative figure for DejaVu Sans Bold, the renderer's fallback, whose widest lower-case
/// average is ≈ 0.6 em).
fn label_chars_per_line(width_px: f64) -> usize {
    (((width_px - 2.0 * LABEL_MARGIN_PX) / (0.62 * LABEL_FONT_PX)).floor() as usize).max(16)
}

/// `text` broken at spaces into lines of at most `max_chars` characters (a longer word stands on
/// its own line).
fn wrap_words(text: &str, max_chars: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= max_chars => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Root attributes of a figure's SVG element.
pub(crate) fn root_attrs(name: &str, label: &str) -> crate::svg::Attrs {
    crate::svg::Attrs::class("figure")
        .set("data-figure", name)
        .set("role", "img")
        .set("aria-label", label)
}

#[cfg(test)]
mod label_tests {
    use super::*;

    /// The calibrated label was cut off at the figure's width (one line of ~100 characters on
    /// figures 480–640 px wide): it now wraps at spaces, every line within the width.
    #[test]
    fn regression_a_long_model_label_wraps_within_the_figure() {
        let label = "PAPER-CALIBRATED preset (force–length γ = 0.8 fitted to the paper, not a published value)";
        for width in [320.0, 480.0, 560.0, 640.0, 1200.0] {
            let fig = Figure {
                name: "t".into(),
                label: "Fig. t".into(),
                caption: "A figure.".into(),
                svg: format!(
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"200\" viewBox=\"0 0 {w} 200\">\n<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"200\" fill=\"#ffffff\"/>\n</svg>\n",
                    w = crate::svg::px(width)
                ),
            }
            .labelled(Some(label));
            let texts: Vec<String> = fig
                .svg
                .lines()
                .filter(|l| l.contains("model-label"))
                .map(|l| {
                    let start = l.find('>').unwrap() + 1;
                    let end = l.rfind("</text>").unwrap();
                    l[start..end].to_string()
                })
                .collect();
            let max = label_chars_per_line(width);
            assert!(!texts.is_empty());
            for t in &texts {
                assert!(
                    t.chars().count() <= max,
                    "{width} px: {t:?} longer than {max}"
                );
                assert!(
                    (t.chars().count() as f64) * 0.62 * LABEL_FONT_PX + 2.0 * LABEL_MARGIN_PX
                        <= width,
                    "{width} px: {t:?}"
                );
            }
            assert_eq!(
                texts.join(" "),
                format!("Model: {label}").replace('&', "&amp;")
            );
            let whole = format!("Model: {label}").chars().count();
            assert_eq!(texts.len() > 1, whole > max, "{width} px: {texts:?}");
            let height = 200.0 + 8.0 + LABEL_LINE_PX * texts.len() as f64;
            assert!(fig
                .svg
                .contains(&format!("height=\"{}\"", crate::svg::px(height))));
            assert!(fig.caption.ends_with(&format!("Model: {label}.")));
        }
    }
}
