//! The figures show what the study computed: counts, positions, axis ranges, fits, bands.

mod common;

use common::{attr, has_class, marker_centre, panels, study, with_class};
use resvg::usvg::roxmltree::Document;
use sitstand::config::Objective;
use sitstand::sensitivity::results::SavedSensitivity as Sensitivity;
use sitstand_report::{study_figures, Figure, StudyView};

fn figures(sensitivity: &Sensitivity) -> Vec<Figure> {
    study_figures(study(), Some(sensitivity))
}

fn find<'a>(figs: &'a [Figure], prefix: &str) -> &'a Figure {
    figs.iter()
        .find(|f| f.name.starts_with(prefix))
        .unwrap_or_else(|| panic!("no figure {prefix}"))
}

#[test]
fn every_figure_of_the_issue_is_drawn() {
    let figs = figures(&Sensitivity::default());
    let names: Vec<&str> = figs.iter().map(|f| f.name.as_str()).collect();
    for prefix in [
        "fig3a", "fig3b", "fig4", "fig5a", "fig5b", "fig5c", "fig5d", "fig6a", "fig6b", "fig6c",
    ] {
        assert!(
            names.iter().any(|n| n.starts_with(prefix)),
            "{prefix} missing from {names:?}"
        );
    }
    for f in &figs {
        let doc = Document::parse(&f.svg).unwrap_or_else(|e| panic!("{}: {e}", f.name));
        assert_eq!(
            doc.root_element().attribute("data-figure"),
            Some(f.name.as_str())
        );
        // Every axis carries its unit.
        let labels: Vec<_> = with_class(&doc, "x-label")
            .into_iter()
            .chain(with_class(&doc, "y-label"))
            .collect();
        assert!(labels.len() >= 2, "{}: axis titles", f.name);
        for label in labels {
            let t = label.text().unwrap_or("");
            assert!(
                t.contains('(') && t.ends_with(')'),
                "{}: axis '{t}' has no unit",
                f.name
            );
        }
    }
}

#[test]
fn fig5_has_one_point_per_feasible_movement_where_the_data_put_it() {
    let s = study();
    let figs = figures(&Sensitivity::default());
    let view = StudyView::of(s);
    for (panel_no, prefix) in ["fig5a", "fig5b", "fig5c", "fig5d"].iter().enumerate() {
        let f = find(&figs, prefix);
        let doc = Document::parse(&f.svg).unwrap();
        let (_, panel) = panels(&doc)[0];
        for (i, o) in view.objectives.iter().enumerate() {
            let expected = s.summary.objectives[o.key()].movements_feasible;
            let points: Vec<_> = with_class(&doc, "pt")
                .into_iter()
                .filter(|n| n.attribute("data-objective") == Some(o.key()))
                .collect();
            assert_eq!(points.len(), expected, "{prefix} {}", o.key());
            assert!(expected > 0, "both objectives have points");
            for p in &points {
                let k: usize = p.attribute("data-k").unwrap().parse().unwrap();
                let m = &view.movements[k];
                let pk = m.peaks[i].expect("only feasible movements are drawn");
                let want = match panel_no {
                    0 => (m.seat_off_deg[0], pk.hjcf_n_per_kg),
                    1 => (m.peak_hip_moment_nm_per_kg, pk.hjcf_n_per_kg),
                    2 => (m.seat_off_deg[0], pk.hip_extensor_n_per_kg),
                    _ => (m.seat_off_deg[0], m.peak_hip_moment_nm_per_kg),
                };
                assert!(
                    panel.encloses(want.0, want.1),
                    "{prefix}: axes enclose {want:?}"
                );
                let (cx, cy) = marker_centre(p);
                assert!(
                    cx >= panel.left && cx <= panel.right && cy >= panel.top && cy <= panel.bottom
                );
                let (x, y) = panel.data_at(cx, cy);
                // Pixels are written to 0.1 px.
                let tol_x = 0.1 * (panel.x_max - panel.x_min) / (panel.right - panel.left);
                let tol_y = 0.1 * (panel.y_max - panel.y_min) / (panel.bottom - panel.top);
                assert!(
                    (x - want.0).abs() <= tol_x && (y - want.1).abs() <= tol_y,
                    "{prefix} k={k}: drawn at ({x}, {y}), data {want:?}"
                );
            }
        }
    }
}

#[test]
fn fig5_fit_lines_are_the_summarys() {
    let s = study();
    let figs = figures(&Sensitivity::default());
    let doc = Document::parse(&find(&figs, "fig5a").svg).unwrap();
    let fits = with_class(&doc, "fit");
    assert_eq!(fits.len(), 2);
    for f in fits {
        let key = f.attribute("data-objective").unwrap();
        let want = s.summary.objectives[key]
            .fit_peak_hjcf_vs_seat_off_hip
            .unwrap();
        assert!((attr(&f, "data-slope") - want.slope_n_per_kg_per_deg).abs() < 1e-6);
        assert!((attr(&f, "data-r2") - want.r_squared).abs() < 1e-6);
        assert_eq!(attr(&f, "data-n") as usize, want.n);
    }
    let text: String = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(text.contains("R² = "), "the legend gives R²");
}

#[test]
fn fig5a_draws_the_sensitivity_band_when_present() {
    let sens = common::sensitivity_fixture();
    let figs = figures(&sens);
    let doc = Document::parse(&find(&figs, "fig5a").svg).unwrap();
    let (_, panel) = panels(&doc)[0];
    for o in Objective::ALL {
        let rows = sens.band(o);
        let band = with_class(&doc, "band")
            .into_iter()
            .find(|n| n.attribute("data-objective") == Some(o.key()))
            .expect("a band per objective");
        assert_eq!(attr(&band, "data-count") as usize, rows.len());
        assert_eq!(
            band.children().filter(|n| n.has_tag_name("line")).count(),
            rows.len()
        );
        for (x, lo, hi, _) in rows {
            assert!(
                panel.encloses(x, lo) && panel.encloses(x, hi),
                "axes enclose the band"
            );
        }
    }
    // The fixture's 95 N/kg whisker lies above every point: the axis grew for it.
    assert!(panel.y_max >= 95.0);
    let text: String = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(text.contains("sensitivity"));
    // Fig. 5b draws the same whiskers at each movement's peak hip extension moment (the fixture's
    // movements are all adopted); 5c and 5d have no contact force on their axes.
    let b = Document::parse(&find(&figs, "fig5b").svg).unwrap();
    let lines: usize = with_class(&b, "band")
        .iter()
        .map(|g| g.children().filter(|n| n.has_tag_name("line")).count())
        .sum();
    assert_eq!(
        lines,
        Objective::ALL
            .iter()
            .map(|&o| sens.band(o).len())
            .sum::<usize>()
    );
    assert!(with_class(&Document::parse(&find(&figs, "fig5c").svg).unwrap(), "band").is_empty());
    // Without a sensitivity run there is none.
    let plain = figures(&Sensitivity::default());
    assert!(with_class(
        &Document::parse(&find(&plain, "fig5a").svg).unwrap(),
        "band"
    )
    .is_empty());
}

#[test]
fn fig3_counts_every_generated_adopted_and_normal_posture() {
    let s = study();
    let figs = figures(&Sensitivity::default());
    let want = [
        ("generated", s.summary.postures_generated),
        ("adopted", s.summary.movements_adopted),
        ("normal", s.summary.movements_normal),
    ];
    let grid = Document::parse(&find(&figs, "fig3a").svg).unwrap();
    let (_, panel) = panels(&grid)[0];
    for (set, n) in want {
        let g = with_class(&grid, "cells")
            .into_iter()
            .find(|c| c.attribute("data-set") == Some(set))
            .unwrap();
        assert_eq!(
            g.children().filter(|c| c.has_tag_name("rect")).count(),
            n,
            "{set}"
        );
        for r in g.children().filter(|c| c.has_tag_name("rect")) {
            assert!(
                attr(&r, "x") >= panel.left - 0.05
                    && attr(&r, "x") + attr(&r, "width") <= panel.right + 0.05
            );
        }
    }
    let g = &s.scenario.postures;
    assert!(panel.x_min <= g.hip_x_min_cm && panel.x_max >= g.hip_x_max_cm);
    assert!(panel.y_min <= g.trunk_min_deg && panel.y_max >= g.trunk_max_deg);
    let sticks = Document::parse(&find(&figs, "fig3b").svg).unwrap();
    for (set, n) in want {
        let g = with_class(&sticks, "sticks")
            .into_iter()
            .find(|c| c.attribute("data-set") == Some(set))
            .unwrap();
        let trunks = g.descendants().filter(|c| c.has_tag_name("line")).count();
        assert_eq!(trunks, n, "one trunk per {set} posture");
    }
}

#[test]
fn fig4_shows_three_joints_over_the_whole_movement() {
    let s = study();
    let figs = figures(&Sensitivity::default());
    let doc = Document::parse(&find(&figs, "fig4").svg).unwrap();
    let curves = with_class(&doc, "curve");
    assert_eq!(curves.len(), 9, "3 joints × angle, velocity, acceleration");
    for c in &curves {
        assert_eq!(attr(c, "data-count") as usize, s.frames_per_movement);
    }
    let ps = panels(&doc);
    assert_eq!(ps.len(), 3);
    for (_, p) in &ps {
        assert_eq!(p.x_min, 0.0);
        assert!((p.x_max - s.scenario.movement.duration_s).abs() < 1e-9);
    }
    // The angle panel encloses the seat-off angles of the featured normal movement.
    let view = StudyView::of(s);
    let k = s.featured.normal.as_ref().unwrap().movement;
    for a in view.movements[k].seat_off_deg {
        assert!(ps[0].1.encloses(0.0, a));
    }
}

#[test]
fn fig6_features_the_normal_minimum_and_maximum_movements() {
    let s = study();
    let figs = figures(&Sensitivity::default());
    let first = s.objectives[0];
    let text_of = |f: &Figure| -> String {
        let doc = Document::parse(&f.svg).unwrap();
        doc.descendants().filter_map(|n| n.text()).collect()
    };
    let min = s.summary.objectives[first.key()].min_peak_hjcf.unwrap();
    let max = s.summary.objectives[first.key()].max_peak_hjcf.unwrap();
    for (prefix, m) in [("fig6b", min), ("fig6c", max)] {
        let f = find(&figs, prefix);
        let t = text_of(f);
        assert!(
            t.contains(&format!(
                "hip {} cm behind the ankle, trunk {}°",
                m.hip_x_cm, m.trunk_deg
            )),
            "{prefix}: {t}"
        );
        assert!(
            t.contains(&format!("peak {:.1} N/kg", m.peak_hjcf_n_per_kg)),
            "{prefix}: {t}"
        );
    }
    let fig6a = find(&figs, "fig6a");
    let t = text_of(fig6a);
    assert!(t.contains("seat-off hip"), "{t}");
    for f in ["fig6a", "fig6b", "fig6c"].map(|p| find(&figs, p)) {
        let doc = Document::parse(&f.svg).unwrap();
        let seq = with_class(&doc, "stick-sequence");
        assert_eq!(
            attr(&seq[0], "data-count") as usize,
            sitstand_report::figures::fig6::STICKS
        );
        assert_eq!(
            with_class(&doc, "stick").len(),
            sitstand_report::figures::fig6::STICKS
        );
        let hjcf = with_class(&doc, "hjcf");
        assert_eq!(
            hjcf.len(),
            s.objectives.len(),
            "one contact-force curve per objective"
        );
        let muscles = with_class(&doc, "muscle");
        assert_eq!(muscles.len(), 4 * s.objectives.len());
        for c in hjcf.iter().chain(&muscles) {
            assert_eq!(attr(c, "data-count") as usize, s.frames_per_movement);
        }
        // Every curve point lies inside its panel.
        for (node, p) in panels(&doc) {
            for c in node.descendants().filter(|n| has_class(n, "curve")) {
                let d = c.attribute("d").unwrap();
                let nums: Vec<f64> = d
                    .split(|ch: char| !(ch.is_ascii_digit() || ch == '.' || ch == '-'))
                    .filter(|s| !s.is_empty())
                    .map(|s| s.parse().unwrap())
                    .collect();
                for xy in nums.chunks(2) {
                    assert!(
                        xy[0] >= p.left - 0.05 && xy[0] <= p.right + 0.05,
                        "{}",
                        f.name
                    );
                    assert!(
                        xy[1] >= p.top - 0.05 && xy[1] <= p.bottom + 0.05,
                        "{}",
                        f.name
                    );
                }
            }
        }
    }
}
