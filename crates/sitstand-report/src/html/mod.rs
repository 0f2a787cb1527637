//! `report.html`: one self-contained page (inline SVG, data, style and script; nothing loaded
//! from anywhere) — paper vs sitstand, the figures with the Fig. 5 movement inspector, the
//! deviations from the paper, and provenance.

mod data;
pub mod markdown;
mod tables;

use std::fmt::Write;

use crate::figures::Figure;
use crate::svg::escape;
use crate::view::StudyView;
use crate::StudyInputs;

/// docs/deviations.md, embedded at build time.
const DEVIATIONS_MD: &str = include_str!("../../../../docs/deviations.md");
const CSS: &str = include_str!("report.css");
const JS: &str = include_str!("report.js");

fn figure_html(f: &Figure, extra_class: &str) -> String {
    format!(
        "<figure class=\"fig {extra_class}\" id=\"{id}\" data-figure=\"{id}\">\n{svg}<figcaption><strong>{label}.</strong> {caption} <a href=\"figures/{id}.png\">PNG</a> · <a href=\"figures/{id}.svg\">SVG</a></figcaption>\n</figure>\n",
        id = escape(&f.name),
        svg = f.svg,
        label = escape(&f.label),
        caption = escape(&f.caption),
    )
}

const INSPECTOR: &str = r#"<aside id="inspector" aria-live="polite">
<h3>Movement inspector</h3>
<p id="inspector-hint">Hover a point of Fig. 5 to see that movement's seat-off posture and values; click it to play the movement with its force curves.</p>
<div id="hover-card" hidden>
<p><strong id="hover-title"></strong></p>
<svg id="hover-stick" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 240 240" role="img" aria-label="Seat-off posture"></svg>
<dl id="hover-values"></dl>
</div>
<div id="player" hidden>
<p><strong id="player-title"></strong></p>
<svg id="player-stick" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 240 240" role="img" aria-label="Movement animation"></svg>
<svg id="player-curves" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 320 262" role="img" aria-label="Force curves"></svg>
<p><button id="player-replay" type="button">Replay</button> <span id="player-time"></span></p>
<p id="player-legend"></p>
</div>
</aside>
"#;

/// The document without its leading `# Title` line (the section has its own heading).
fn without_title(md: &str) -> &str {
    let t = md.trim_start();
    if t.starts_with("# ") {
        t.split_once('\n').map_or("", |(_, rest)| rest)
    } else {
        md
    }
}

/// The whole page.
pub fn report(inputs: &StudyInputs, figs: &[Figure]) -> String {
    let view = StudyView::of(inputs.results);
    let objectives: Vec<(String, String)> = view
        .objectives
        .iter()
        .map(|o| (o.key().to_string(), crate::style::objective_label(*o)))
        .collect();
    let mut h = String::with_capacity(1 << 21);
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>sitstand — reproduction of Inai et al. 2018</title>\n<style>\n");
    h.push_str(CSS);
    h.push_str("</style>\n</head>\n<body>\n<header>\n<h1>sitstand — sit-to-stand simulation, reproduced</h1>\n");
    let _ = writeln!(
        h,
        "<p class=\"lead\">Inai, Takabayashi, Edama &amp; Kubo (2018), <em>Effect of hip joint angle at seat-off on hip joint contact force during sit-to-stand movement</em>, BioMedical Engineering OnLine 17:177 — recomputed by {} {}.</p>",
        inputs.results.summary.provenance.program, inputs.results.summary.provenance.version
    );
    let scenario = &inputs.results.scenario;
    if scenario.preset_label().is_some() {
        let _ = writeln!(
            h,
            "<p class=\"model-label calibrated\" id=\"model-label\"><strong>{}</strong></p>",
            crate::svg::escape(&scenario.model_line())
        );
    } else {
        let _ = writeln!(
            h,
            "<p class=\"model-label\" id=\"model-label\">{}</p>",
            crate::svg::escape(&scenario.model_line())
        );
    }
    h.push_str("<nav><a href=\"#comparison\">Paper vs sitstand</a><a href=\"#findings-section\">Findings</a><a href=\"#figures\">Figures</a><a href=\"#deviations\">Deviations</a><a href=\"#provenance\">Provenance</a></nav>\n</header>\n<main>\n");

    h.push_str("<section id=\"comparison\">\n<h2>Paper vs sitstand</h2>\n<h3>Counts</h3>\n");
    h.push_str(&tables::counts(inputs, &view));
    h.push_str("<h3>Table 2 and the Methods' numbers</h3>\n<p>Per leg, divided by body mass; statistics over the movements solved at every frame. \"Previous studies\" are the values the paper compares with, including the in-vivo measurements. The grey number is sitstand − paper.</p>\n");
    h.push_str(&tables::comparison(&inputs.results.comparison, &objectives));
    h.push_str("</section>\n<section id=\"findings-section\">\n<h2>Findings</h2>\n");
    h.push_str(&tables::findings(inputs, &view));
    h.push_str("</section>\n");

    h.push_str("<section id=\"figures\">\n<h2>Figures</h2>\n");
    let (fig5, rest): (Vec<&Figure>, Vec<&Figure>) =
        figs.iter().partition(|f| f.name.starts_with("fig5"));
    for f in rest.iter().filter(|f| f.name.as_str() < "fig5") {
        h.push_str(&figure_html(f, ""));
    }
    if !fig5.is_empty() {
        h.push_str("<h3>Fig. 5 — relations among seat-off hip angle, contact force, extensor force and extension moment</h3>\n<div class=\"fig5\">\n<div class=\"fig5-grid\">\n");
        for f in &fig5 {
            h.push_str(&figure_html(f, "scatter-figure"));
        }
        h.push_str("</div>\n");
        h.push_str(INSPECTOR);
        h.push_str("</div>\n");
    }
    for f in rest.iter().filter(|f| f.name.as_str() > "fig5") {
        h.push_str(&figure_html(f, ""));
    }
    h.push_str("</section>\n");

    h.push_str(
        "<section id=\"deviations\" class=\"deviations\">\n<h2>Deviations from the paper</h2>\n",
    );
    h.push_str(&markdown::to_html(without_title(DEVIATIONS_MD), 3));
    h.push_str("</section>\n<section id=\"provenance\">\n<h2>Provenance</h2>\n");
    h.push_str(&tables::provenance(inputs));
    h.push_str("</section>\n</main>\n");

    h.push_str("<script type=\"application/json\" id=\"sitstand-data\">");
    h.push_str(&data::script_json(&data::report_data(inputs, &view)));
    h.push_str("</script>\n<script>\n");
    h.push_str(JS);
    h.push_str("</script>\n</body>\n</html>\n");
    h
}
