//! The files: PNGs that show the SVGs, a self-contained report, the same bytes every time, and
//! the per-movement figures of `sitstand movement`.

mod common;

use common::study;
use resvg::tiny_skia::Pixmap;
use resvg::usvg::roxmltree::Document;
use sitstand::body::BodyModel;
use sitstand::config::Objective;
use sitstand::muscle::table::MuscleTable;
use sitstand::sensitivity::results::SavedSensitivity as Sensitivity;
use sitstand::study::detail::movement_detail;
use sitstand_report::{movement_files, study_files, OutputFile};

fn files(sensitivity: &Sensitivity) -> Vec<OutputFile> {
    study_files(study(), Some(sensitivity)).expect("report renders")
}

fn get<'a>(files: &'a [OutputFile], path: &str) -> &'a [u8] {
    &files
        .iter()
        .find(|f| f.path == path)
        .unwrap_or_else(|| panic!("no {path}"))
        .bytes
}

#[test]
fn every_svg_has_a_png_of_its_size_with_content() {
    let out = files(&Sensitivity::default());
    let svgs: Vec<&OutputFile> = out.iter().filter(|f| f.path.ends_with(".svg")).collect();
    assert!(svgs.len() >= 10);
    for svg in svgs {
        let doc_text = std::str::from_utf8(&svg.bytes).unwrap();
        let doc = Document::parse(doc_text).unwrap();
        let w: f64 = doc
            .root_element()
            .attribute("width")
            .unwrap()
            .parse()
            .unwrap();
        let h: f64 = doc
            .root_element()
            .attribute("height")
            .unwrap()
            .parse()
            .unwrap();
        let png = get(&out, &svg.path.replace(".svg", ".png"));
        let img = Pixmap::decode_png(png).unwrap();
        let scale = sitstand_report::png::SCALE as f64;
        assert_eq!(
            (img.width(), img.height()),
            ((w * scale).ceil() as u32, (h * scale).ceil() as u32),
            "{}",
            svg.path
        );
        let inked = img
            .pixels()
            .iter()
            .filter(|p| p.red() < 200 || p.blue() < 200)
            .count();
        let share = inked as f64 / img.pixels().len() as f64;
        assert!(
            share > 0.01 && share < 0.6,
            "{}: {share:.3} of the pixels inked",
            svg.path
        );
    }
}

#[test]
fn both_objectives_are_visible_in_the_fig5_png() {
    let out = files(&Sensitivity::default());
    let img = Pixmap::decode_png(get(&out, "figures/fig5a_hjcf_vs_seat_off_hip.png")).unwrap();
    let near = |p: &resvg::tiny_skia::PremultipliedColorU8, c: [u8; 3]| {
        (p.red() as i32 - c[0] as i32).abs() < 40
            && (p.green() as i32 - c[1] as i32).abs() < 40
            && (p.blue() as i32 - c[2] as i32).abs() < 40
    };
    let navy = img
        .pixels()
        .iter()
        .filter(|p| near(p, [0x1b, 0x3a, 0x6b]))
        .count();
    let vermillion = img
        .pixels()
        .iter()
        .filter(|p| near(p, [0xd5, 0x5e, 0x00]))
        .count();
    assert!(
        navy > 2000 && vermillion > 2000,
        "J1 {navy} px, J2 {vermillion} px"
    );
}

#[test]
fn the_report_is_self_contained_and_complete() {
    let s = study();
    let sens = common::sensitivity_fixture();
    let out = files(&sens);
    let html = std::str::from_utf8(get(&out, "report.html")).unwrap();
    // Nothing from the network: the only URLs are SVG namespace names.
    let stripped = html.replace("http://www.w3.org/2000/svg", "");
    assert!(!stripped.contains("http://") && !stripped.contains("https://"));
    assert!(
        !html.contains("<link") && !html.contains(" src="),
        "no external resources"
    );
    // Opens with the comparison, then figures, deviations, provenance.
    let order = [
        "id=\"comparison\"",
        "id=\"findings-section\"",
        "id=\"figures\"",
        "id=\"deviations\"",
        "id=\"provenance\"",
    ];
    let pos: Vec<usize> = order
        .iter()
        .map(|m| html.find(m).unwrap_or_else(|| panic!("{m}")))
        .collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "sections in order");
    for r in &s.comparison {
        assert!(
            html.contains(&format!("data-key=\"{}\"", r.key)),
            "row {}",
            r.key
        );
    }
    for invivo in [
        "Bergmann et al. 2001",
        "Bergmann et al. 2016",
        "Stansfield et al. 2003",
    ] {
        assert!(html.contains(invivo));
    }
    for f in out.iter().filter(|f| f.path.ends_with(".svg")) {
        let name = f
            .path
            .trim_start_matches("figures/")
            .trim_end_matches(".svg");
        assert!(
            html.contains(&format!("id=\"{name}\" data-figure=\"{name}\">\n<svg ")),
            "{name} inline"
        );
    }
    // The deviations document is embedded; the sensitivity slope spread is reported.
    assert!(html.contains("Deviations from the paper"));
    assert!(
        html.contains("median 1.100"),
        "slope spread from sensitivity.json"
    );
    assert!(html.contains("id=\"sitstand-data\""));
}

#[test]
fn the_same_inputs_give_the_same_bytes() {
    let a = files(&Sensitivity::default());
    let b = files(&Sensitivity::default());
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.path, y.path);
        assert!(x.bytes == y.bytes, "{} differs between runs", x.path);
    }
}

#[test]
fn a_movement_gets_its_own_figures() {
    let s = study();
    let body = BodyModel::from_scenario(&s.scenario);
    let d = movement_detail(
        &s.scenario,
        &MuscleTable::embedded_default(),
        14.0,
        11.0,
        Objective::StressSquared,
    )
    .unwrap();
    let out = movement_files(&body, std::slice::from_ref(&d)).unwrap();
    let paths: Vec<&str> = out.iter().map(|f| f.path.as_str()).collect();
    assert_eq!(
        paths,
        [
            "figures/fig4_kinematics.svg",
            "figures/fig4_kinematics.png",
            "figures/fig6_movement.svg",
            "figures/fig6_movement.png"
        ]
    );
    let svg = std::str::from_utf8(&out[2].bytes).unwrap();
    let doc = Document::parse(svg).unwrap();
    let hjcf: Vec<_> = common::with_class(&doc, "hjcf");
    assert_eq!(hjcf.len(), 1);
    assert_eq!(hjcf[0].attribute("data-objective"), Some("stress_squared"));
    assert!(svg.contains("hip 14 cm behind the ankle, trunk 11°"));
}
