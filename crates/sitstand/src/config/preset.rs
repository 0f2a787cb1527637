//! Named presets: a set of configuration values applied over the embedded default before a
//! user's own overrides, and labelled wherever their results appear.
//!
//! - [`Preset::Literature`] (the default): every parameter from the paper or the literature it
//!   cites or sitstand substitutes (docs/deviations.md); the force–length curve is Thelen 2003's
//!   Gaussian of width γ = 0.45.
//! - [`Preset::PaperCalibrated`]: the same with the force–length curve widened to γ = 0.8, the
//!   width at which sitstand's nominal J1 study gives the paper's normal-movement peak contact
//!   force (26.3 N/kg) and nearly all of its movements solvable (VALIDATION.md §3). It is a
//!   calibration to the paper's outputs, not a published parameter value: results under it are
//!   labelled "paper-calibrated" in every printout, file and figure.

use serde::{Deserialize, Serialize};

/// A named set of configuration values (`--preset`, or `preset = "…"` in a scenario file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// Literature parameter values (sitstand's default).
    #[default]
    Literature,
    /// The force–length curve widened to γ = 0.8, calibrated to reproduce the paper.
    PaperCalibrated,
}

/// The force–length width of [`Preset::PaperCalibrated`].
pub const PAPER_CALIBRATED_WIDTH: f64 = 0.8;

impl Preset {
    pub const ALL: [Preset; 2] = [Preset::Literature, Preset::PaperCalibrated];

    /// The name as written in TOML and on the command line.
    pub fn key(self) -> &'static str {
        match self {
            Preset::Literature => "literature",
            Preset::PaperCalibrated => "paper-calibrated",
        }
    }

    /// Parses [`Preset::key`].
    pub fn parse(name: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.key() == name)
    }

    pub fn is_literature(&self) -> bool {
        *self == Preset::Literature
    }

    /// The overrides the preset applies over the embedded default (TOML).
    pub fn overrides(self) -> String {
        match self {
            Preset::Literature => String::new(),
            Preset::PaperCalibrated => {
                format!("[muscles.force_length]\nwidth = {PAPER_CALIBRATED_WIDTH:?}\n")
            }
        }
    }

    /// What the preset is, in a few words, for labels and captions.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Literature => "literature parameters (sitstand's default)",
            Preset::PaperCalibrated => "PAPER-CALIBRATED preset (force–length γ = 0.8 fitted to the paper, not a published value)",
        }
    }
}
