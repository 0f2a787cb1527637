//! `--preset paper-calibrated` (issue 13, point 10): the force–length width the paper's numbers
//! call for, labelled as calibrated wherever its results appear — printed tables, summary.json's
//! provenance, report.html, every figure — beside the literature default, which carries no label.

mod common;
use common::*;

use std::path::Path;

/// Every SVG under `dir/figures`, with its name.
fn figures(dir: &Path) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(dir.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "svg"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn the_calibrated_preset_is_labelled_in_every_output_of_reproduce() {
    let dir = tempfile::tempdir().unwrap();
    let cal = dir.path().join("cal");
    let o = sitstand(&[
        "--preset",
        "paper-calibrated",
        "reproduce",
        "--out",
        cal.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("Model: PAPER-CALIBRATED preset"), "{s}");
    let summary = json(&cal.join("summary.json"));
    assert_eq!(summary["provenance"]["preset"], "paper-calibrated");
    assert!(summary["provenance"]["model"]
        .as_str()
        .unwrap()
        .contains("not a published value"));
    // The calibration's purpose: the paper's normal-movement peak contact force under J1.
    let j1 = summary["objectives"]["activation_squared"]["normal_peak_hjcf_n_per_kg"]["mean"]
        .as_f64()
        .unwrap();
    assert!((j1 - 26.3).abs() < 0.5, "J1 normal peak HJCF {j1}");
    let toml = std::fs::read_to_string(cal.join("scenario.toml")).unwrap();
    assert!(toml.starts_with("preset = \"paper-calibrated\"") && toml.contains("width = 0.8"));
    let html = std::fs::read_to_string(cal.join("report.html")).unwrap();
    assert!(html.contains("model-label calibrated") && html.contains("PAPER-CALIBRATED"));
    let figs = figures(&cal);
    assert!(figs.len() >= 10);
    for (name, svg) in &figs {
        assert!(
            svg.contains("class=\"model-label\""),
            "{name} is not labelled"
        );
        assert!(svg.contains("PAPER-CALIBRATED"), "{name}");
    }

    // The literature default beside it: no calibrated label anywhere, its preset named.
    let lit = dir.path().join("lit");
    let o = sitstand(&["reproduce", "--out", lit.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("Model: literature parameters"));
    assert!(!text(&o.stdout).contains("PAPER-CALIBRATED"));
    assert_eq!(
        json(&lit.join("summary.json"))["provenance"]["preset"],
        "literature"
    );
    for (name, svg) in figures(&lit) {
        assert!(!svg.contains("model-label"), "{name}");
    }
    // (The report's deviations section, docs/deviations.md, names the preset; its label is
    // the model-label paragraph.)
    let lit_html = std::fs::read_to_string(lit.join("report.html")).unwrap();
    assert!(lit_html
        .contains("<p class=\"model-label\" id=\"model-label\">Model: literature parameters"));
    assert!(!lit_html.contains("model-label calibrated"));
}

#[test]
fn the_calibrated_preset_is_labelled_in_sweeps_advice_and_movements() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = dir.path().join("sweep");
    let o = sitstand(&[
        "sweep",
        "--preset",
        "paper-calibrated",
        "--param",
        "body.mass_kg=70:80:10",
        "--quiet",
        "--out",
        sweep.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("PAPER-CALIBRATED"));
    assert_eq!(
        json(&sweep.join("sweep.json"))["preset"],
        "paper-calibrated"
    );
    for (name, svg) in figures(&sweep) {
        assert!(svg.contains("model-label"), "{name}");
    }

    let advice = dir.path().join("advice");
    let o = sitstand(&[
        "advise",
        "--preset",
        "paper-calibrated",
        "--trials",
        "0",
        "--out",
        advice.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("Model: PAPER-CALIBRATED preset"));
    let a = json(&advice.join("advice.json"));
    assert_eq!(a["preset"], "paper-calibrated");
    for (name, svg) in figures(&advice) {
        assert!(svg.contains("model-label"), "{name}");
    }

    let movement = dir.path().join("movement");
    let o = sitstand(&[
        "movement",
        "--preset",
        "paper-calibrated",
        "--hip-x-cm",
        "14",
        "--trunk-deg",
        "11",
        "--out",
        movement.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("PAPER-CALIBRATED"));
    assert_eq!(
        json(&movement.join("movement.json"))["preset"],
        "paper-calibrated"
    );
    for (name, svg) in figures(&movement) {
        assert!(svg.contains("model-label"), "{name}");
    }
}

#[test]
fn a_preset_in_the_configuration_file_and_a_conflicting_flag() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("cal.toml");
    std::fs::write(
        &cfg,
        "preset = \"paper-calibrated\"\n[body]\nmass_kg = 80.0\n",
    )
    .unwrap();
    let o = sitstand(&["config", "--config", cfg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("preset = \"paper-calibrated\"") && s.contains("width = 0.8"));
    assert!(s.contains("mass_kg = 80.0"));
    let o = sitstand(&[
        "config",
        "--preset",
        "literature",
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("preset"), "{}", text(&o.stderr));
    std::fs::write(&cfg, "preset = \"tuned\"\n").unwrap();
    let o = sitstand(&["config", "--config", cfg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("unknown preset 'tuned'") && e.contains("paper-calibrated"),
        "{e}"
    );
    // The file's own width wins over the preset's.
    std::fs::write(
        &cfg,
        "preset = \"paper-calibrated\"\n[muscles.force_length]\nwidth = 0.6\n",
    )
    .unwrap();
    let o = sitstand(&["config", "--config", cfg.to_str().unwrap()]);
    assert!(text(&o.stdout).contains("width = 0.6"));
}
