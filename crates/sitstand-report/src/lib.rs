//! # sitstand-report
//!
//! Figures and the self-contained HTML report of a sitstand study. The science lives in the
//! `sitstand` library, which knows nothing of this crate; this crate is a pure function of the
//! library's typed results ([`sitstand::api::StudyResults`], a sensitivity run's
//! [`sitstand::api::SavedSensitivity`], …): it solves nothing (a test checks what it imports).
//!
//! - [`files`]: the complete file set of each command (`files::reproduce`, `files::movement`,
//!   `files::sensitivity`, `files::sweep`, `files::advise`, `files::export_opensim`,
//!   `files::analyze`), so that every shell over the library writes the same bytes.
//! - [`study_figures`], [`report_html`], [`study_files`]: the study's figures and `report.html`;
//!   [`movement_files`]: the per-movement figures (Figs 4 and 6) of one movement; [`figures`]:
//!   one module per figure family.
//!
//! Figures are drawn as SVG by this crate's own small plotting kit ([`svg`], [`plot`], [`style`])
//! and rendered to PNG by resvg with an embedded DejaVu Sans, so the same inputs give the same
//! bytes on every machine. Every figure carries `data-*` attributes (counts, axis ranges) that
//! tests and the report's script read.

pub mod figures;
pub mod files;
mod html;
pub mod plot;
pub mod png;
pub mod recording_files;
pub mod recordings_page;
pub mod stick;
pub mod style;
pub mod svg;
pub mod view;

use rayon::prelude::*;
use sitstand::api::{
    AdviceResults, FeaturedMovement, MovementDetail, SavedSensitivity, StudyResults,
};
use sitstand::body::BodyModel;

pub use figures::Figure;
pub use view::StudyView;

/// Why a report could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A figure could not be rendered to PNG.
    #[error("cannot render a figure: {0}")]
    Render(String),
    /// An OpenSim file could not be written.
    #[error("cannot write an OpenSim file: {0}")]
    Export(String),
}

/// One output file, relative to the output directory.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputFile {
    pub path: String,
    pub bytes: Vec<u8>,
}

/// What the report of a study shows: the study's results and, optionally, a sensitivity run's.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StudyInputs<'a> {
    pub results: &'a StudyResults,
    pub sensitivity: &'a SavedSensitivity,
}

/// A one-line description of a movement: "hip 14 cm behind the ankle, trunk 11°, seat-off hip
/// 85.5°".
pub fn describe(d: &MovementDetail) -> String {
    match (&d.posture, d.posture.as_ref().and_then(|p| p.angles)) {
        (Some(p), Some(q)) => format!(
            "hip {} cm behind the ankle, trunk {}°, seat-off hip {:.1}°",
            p.hip_x_cm,
            p.trunk_deg,
            q.hip().to_degrees()
        ),
        _ => "movement".into(),
    }
}

fn details(f: &Option<FeaturedMovement>) -> &[MovementDetail] {
    f.as_ref().map_or(&[], |f| f.details.as_slice())
}

/// Every figure of a study, in report order (`sensitivity`: a sensitivity run of the same study,
/// whose intervals Figs 5a and 5b then show).
pub fn study_figures(
    results: &StudyResults,
    sensitivity: Option<&SavedSensitivity>,
) -> Vec<Figure> {
    let none = SavedSensitivity::default();
    let sensitivity = sensitivity.unwrap_or(&none);
    let view = StudyView::of(results);
    let featured = &results.featured;
    let mut figs = vec![figures::fig3::grid(results), figures::fig3::sticks(results)];
    if let Some(d) = details(&featured.normal).first() {
        figs.push(figures::fig4::figure(
            d,
            "fig4_kinematics",
            &format!("the normal movement of Fig. 6a ({})", describe(d)),
        ));
    }
    figs.extend(figures::fig5::figures(&view, &results.summary, sensitivity));
    for (ds, name, label, what) in [
        (
            details(&featured.normal),
            "fig6a_normal",
            "Fig. 6a",
            "Normal movement",
        ),
        (
            details(&featured.min_hjcf),
            "fig6b_min_hjcf",
            "Fig. 6b",
            "Minimum peak contact force",
        ),
        (
            details(&featured.max_hjcf),
            "fig6c_max_hjcf",
            "Fig. 6c",
            "Maximum peak contact force",
        ),
    ] {
        if let Some(d) = ds.first() {
            figs.push(figures::fig6::figure(
                &results.body,
                ds,
                name,
                label,
                &format!("{what} ({})", describe(d)),
            ));
        }
    }
    let label = results.scenario.preset_label();
    figs.into_iter().map(|f| f.labelled(label)).collect()
}

/// Figs 5a–d of a study as `sitstand reproduce` draws them (with `sensitivity`'s intervals when
/// given), labelled under a preset other than the literature's as every figure of the report is.
pub fn fig5_figures(results: &StudyResults, sensitivity: Option<&SavedSensitivity>) -> Vec<Figure> {
    let none = SavedSensitivity::default();
    let view = StudyView::of(results);
    let label = results.scenario.preset_label();
    figures::fig5::figures(&view, &results.summary, sensitivity.unwrap_or(&none))
        .into_iter()
        .map(|f| f.labelled(label))
        .collect()
}

/// The advice figures (`advice_posture`, `advice_movement`) as `sitstand advise` writes them,
/// labelled under a preset other than the literature's.
pub fn advice_figures(results: &AdviceResults) -> Vec<Figure> {
    let label = results.scenario.preset_label();
    figures::advice::advice_figures(
        &results.body,
        &results.advice,
        results.advised.as_ref(),
        results.typical.as_ref(),
    )
    .into_iter()
    .map(|f| f.labelled(label))
    .collect()
}

/// SVG and PNG files of figures, PNGs rendered in parallel (byte-identical whatever the thread
/// count).
pub fn figure_files(figs: &[Figure]) -> Result<Vec<OutputFile>, ReportError> {
    let pngs: Vec<Vec<u8>> = figs
        .par_iter()
        .map(|f| png::render(&f.svg))
        .collect::<Result<_, _>>()?;
    let mut out = Vec::with_capacity(2 * figs.len());
    for (f, png) in figs.iter().zip(pngs) {
        out.push(OutputFile {
            path: format!("figures/{}.svg", f.name),
            bytes: f.svg.clone().into_bytes(),
        });
        out.push(OutputFile {
            path: format!("figures/{}.png", f.name),
            bytes: png,
        });
    }
    Ok(out)
}

/// The self-contained `report.html` of a study, with its figures inline.
pub fn report_html(
    results: &StudyResults,
    sensitivity: Option<&SavedSensitivity>,
    figs: &[Figure],
) -> String {
    let none = SavedSensitivity::default();
    let inputs = StudyInputs {
        results,
        sensitivity: sensitivity.unwrap_or(&none),
    };
    html::report(&inputs, figs)
}

/// `figures/*.svg`, `figures/*.png` and `report.html` of a study.
pub fn study_files(
    results: &StudyResults,
    sensitivity: Option<&SavedSensitivity>,
) -> Result<Vec<OutputFile>, ReportError> {
    let figs = study_figures(results, sensitivity);
    // PNG rendering and the report's page are independent: build them together.
    let (files, report) = rayon::join(
        || figure_files(&figs),
        || report_html(results, sensitivity, &figs),
    );
    let mut out = files?;
    out.push(OutputFile {
        path: "report.html".into(),
        bytes: report.into_bytes(),
    });
    Ok(out)
}

/// The per-movement figures of one movement (`details`: the same movement under one or more
/// objectives): `figures/fig4_kinematics` and `figures/fig6_movement`, SVG and PNG.
pub fn movement_files(
    body: &BodyModel,
    details: &[MovementDetail],
) -> Result<Vec<OutputFile>, ReportError> {
    labelled_movement_files(body, details, None)
}

/// [`movement_files`] with a model label on each figure ([`Figure::labelled`]; `None` for the
/// literature default).
pub fn labelled_movement_files(
    body: &BodyModel,
    details: &[MovementDetail],
    label: Option<&str>,
) -> Result<Vec<OutputFile>, ReportError> {
    let figs: Vec<Figure> = movement_figures(body, details)
        .into_iter()
        .map(|f| f.labelled(label))
        .collect();
    figure_files(&figs)
}

/// The figures of one movement: `fig4_kinematics` and `fig6_movement` (none without details).
pub fn movement_figures(body: &BodyModel, details: &[MovementDetail]) -> Vec<Figure> {
    let Some(d) = details.first() else {
        return Vec::new();
    };
    let what = describe(d);
    vec![
        figures::fig4::figure(d, "fig4_kinematics", &format!("the movement ({what})")),
        figures::fig6::figure(
            body,
            details,
            "fig6_movement",
            "Fig. 6",
            &format!("Movement ({what})"),
        ),
    ]
}
