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
        let h2 = h + 22.0;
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
        svg.text(
            10.0,
            h + 15.0,
            &text,
            10.0,
            crate::svg::Anchor::Start,
            &crate::svg::Attrs::class("model-label")
                .set("fill", crate::style::VERMILLION)
                .set("font-weight", "bold"),
        );
        let label_svg = svg.finish(&crate::svg::Attrs::new());
        let label_element = label_svg
            .lines()
            .find(|l| l.contains("model-label"))
            .expect("the label element")
            .to_string();
        self.svg = format!("{root}{body}{label_element}\n</svg>\n");
        self.caption = format!("{} {text}.", self.caption);
        self
    }
}

/// Root attributes of a figure's SVG element.
pub(crate) fn root_attrs(name: &str, label: &str) -> crate::svg::Attrs {
    crate::svg::Attrs::class("figure")
        .set("data-figure", name)
        .set("role", "img")
        .set("aria-label", label)
}
