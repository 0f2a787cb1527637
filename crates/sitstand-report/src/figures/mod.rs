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

/// Root attributes of a figure's SVG element.
pub(crate) fn root_attrs(name: &str, label: &str) -> crate::svg::Attrs {
    crate::svg::Attrs::class("figure")
        .set("data-figure", name)
        .set("role", "img")
        .set("aria-label", label)
}
