//! The report's tables: paper vs sitstand (Table 2 rows and counts), the findings, the in-vivo
//! values, and provenance.

use std::fmt::Write;

use sitstand::api::{ComparisonRow, SitstandValue};
use sitstand::paper;
use sitstand::sensitivity::results::{SENSITIVITY_JSON, UNCERTAINTY_CSV};

use crate::svg::escape;
use crate::view::StudyView;
use crate::StudyInputs;

fn fmt_value(v: Option<f64>, sd: Option<f64>) -> String {
    match (v, sd) {
        (Some(v), Some(sd)) => format!("{} ({sd:.2})", num(v)),
        (Some(v), None) => num(v),
        (None, _) => "–".into(),
    }
}

fn num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() >= 10.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.2}").replace('-', "−")
    }
}

fn signed(v: f64) -> String {
    let s = format!("{v:+.2}");
    s.replace('-', "−")
}

/// Table 2 and the counts: one row per paper value, one sitstand column per objective.
pub fn comparison(rows: &[ComparisonRow], objectives: &[(String, String)]) -> String {
    let mut h = String::new();
    h.push_str("<table id=\"comparison-table\" class=\"data\">\n<thead><tr><th>Quantity</th><th>Unit</th><th>Paper</th>");
    for (_, label) in objectives {
        let _ = write!(h, "<th>sitstand {}</th>", escape(label));
    }
    h.push_str("<th>Previous studies (as the paper cites them)</th><th>Source</th></tr></thead>\n<tbody>\n");
    for r in rows {
        let _ = write!(
            h,
            "<tr data-key=\"{}\"><td>{}</td><td>{}</td><td class=\"num\">{}</td>",
            escape(&r.key),
            escape(&r.label),
            escape(&r.unit),
            fmt_value(Some(r.paper), r.paper_sd)
        );
        let cell = |v: &SitstandValue| {
            format!(
                "{}{}",
                fmt_value(v.value, v.sd),
                v.difference
                    .map(|d| format!(" <span class=\"diff\">{}</span>", signed(d)))
                    .unwrap_or_default()
            )
        };
        if r.sitstand.len() == 1 && r.sitstand[0].column == "all" {
            let _ = write!(
                h,
                "<td class=\"num\" colspan=\"{}\">{}</td>",
                objectives.len().max(1),
                cell(&r.sitstand[0])
            );
        } else {
            for (key, _) in objectives {
                let v = r.sitstand.iter().find(|v| &v.column == key);
                let _ = write!(
                    h,
                    "<td class=\"num\">{}</td>",
                    v.map(cell).unwrap_or_else(|| "–".into())
                );
            }
        }
        let previous = r
            .previous
            .iter()
            .map(|(v, s)| format!("{} — {}", num(*v), escape(s)))
            .collect::<Vec<_>>()
            .join("<br>");
        let _ = writeln!(
            h,
            "<td>{previous}</td><td>{}</td></tr>",
            escape(&r.paper_source)
        );
    }
    h.push_str("</tbody></table>\n");
    h
}

/// Counts of movements solvable per objective, beside the paper's sensitivity-run fractions.
pub fn counts(inputs: &StudyInputs, view: &StudyView) -> String {
    let s = &inputs.results.summary;
    let mut h = String::from(
        "<table id=\"counts-table\" class=\"data\">\n<thead><tr><th>Count</th><th>Paper</th><th>sitstand</th><th>Note</th></tr></thead>\n<tbody>\n",
    );
    let _ = writeln!(
        h,
        "<tr><td>Seat-off postures generated</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>41 hip positions × 71 trunk leans</td></tr>",
        num(paper::POSTURES_GENERATED.value),
        s.postures_generated
    );
    let _ = writeln!(
        h,
        "<tr><td>Movements adopted</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>joint-angle windows, hip-flexion limit, balance</td></tr>",
        num(paper::MOVEMENTS_ADOPTED.value),
        s.movements_adopted
    );
    let _ = writeln!(
        h,
        "<tr><td>Normal movements</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>seat-off hip flexion 93 ± 8°</td></tr>",
        num(paper::MOVEMENTS_NORMAL.value),
        s.movements_normal
    );
    let paper_fraction = [
        paper::SENSITIVITY_OPTIMAL_J1 / paper::SENSITIVITY_SOLUTIONS,
        paper::SENSITIVITY_OPTIMAL_J2 / paper::SENSITIVITY_SOLUTIONS,
    ];
    for (i, o) in view.objectives.iter().enumerate() {
        let n = view.feasible_count(i);
        let paper_cell = match o {
            sitstand::config::Objective::ActivationSquared => paper_fraction[0],
            sitstand::config::Objective::StressSquared => paper_fraction[1],
        };
        let _ = writeln!(
            h,
            "<tr data-objective=\"{}\"><td>Movements solved at every frame, {}</td><td class=\"num\">{:.0} %</td><td class=\"num\">{n} ({:.0} %)</td><td>the paper's fraction is of its sensitivity run ({} of {} solutions optimal)</td></tr>",
            o.key(),
            escape(&crate::style::objective_label(*o)),
            100.0 * paper_cell,
            100.0 * n as f64 / s.movements_adopted.max(1) as f64,
            match o {
                sitstand::config::Objective::ActivationSquared => paper::SENSITIVITY_OPTIMAL_J1,
                sitstand::config::Objective::StressSquared => paper::SENSITIVITY_OPTIMAL_J2,
            },
            paper::SENSITIVITY_SOLUTIONS
        );
    }
    h.push_str("</tbody></table>\n");
    h
}

/// The paper's two findings and the in-vivo comparison, checked against this run.
pub fn findings(inputs: &StudyInputs, view: &StudyView) -> String {
    let s = &inputs.results.summary;
    let sc = &inputs.results.scenario.postures;
    let (lo, hi) = (
        sc.normal_hip_flexion_centre_deg - sc.normal_hip_flexion_half_width_deg,
        sc.normal_hip_flexion_centre_deg + sc.normal_hip_flexion_half_width_deg,
    );
    let mut h = String::from("<ol id=\"findings\">\n");
    // Finding 1.
    let mut f1 = Vec::new();
    let mut f1_ok = true;
    for o in &view.objectives {
        if let Some(f) = s
            .objectives
            .get(o.key())
            .and_then(|x| x.fit_peak_hjcf_vs_seat_off_hip)
        {
            f1_ok &= f.slope_n_per_kg_per_deg > 0.0;
            let spread = inputs
                .sensitivity
                .slope_spread(*o)
                .map_or(String::new(), |s| {
                    format!(
                        "; sensitivity run: {}",
                        [
                            ("min", s.min),
                            ("p05", s.p05),
                            ("median", s.median),
                            ("p95", s.p95),
                            ("max", s.max)
                        ]
                        .iter()
                        .map(|(k, v)| format!("{k} {v:.3}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                    )
                });
            f1.push(format!(
                "{}: slope {:.3} N/kg per deg, R² = {:.3}, n = {}{spread}",
                escape(&crate::style::objective_label(*o)),
                f.slope_n_per_kg_per_deg,
                f.r_squared,
                f.n
            ));
        } else {
            f1_ok = false;
        }
    }
    let _ = writeln!(
        h,
        "<li class=\"finding\" data-holds=\"{f1_ok}\"><strong>The peak hip contact force increases with the hip flexion angle at seat-off</strong> (Fig. 5a). Paper: approximately linear. sitstand: {} — <em>{}</em>.</li>",
        f1.join("; "),
        if f1_ok { "holds" } else { "does not hold" }
    );
    // Finding 2.
    let mut f2 = Vec::new();
    let mut f2_ok = true;
    for o in &view.objectives {
        if let Some(m) = s.objectives.get(o.key()).and_then(|x| x.min_peak_hjcf) {
            let inside = m.seat_off_hip_deg >= lo - 1e-9 && m.seat_off_hip_deg <= hi + 1e-9;
            f2_ok &= inside;
            f2.push(format!(
                "{}: minimum {:.1} N/kg at seat-off hip {:.1}° (hip {} cm behind the ankle, trunk {}°), {} the normal window {lo:.0}–{hi:.0}°",
                escape(&crate::style::objective_label(*o)),
                m.peak_hjcf_n_per_kg,
                m.seat_off_hip_deg,
                m.hip_x_cm,
                m.trunk_deg,
                if inside { "inside" } else { "outside" }
            ));
        } else {
            f2_ok = false;
        }
    }
    let _ = writeln!(
        h,
        "<li class=\"finding\" data-holds=\"{f2_ok}\"><strong>The normal movement and the movement of minimum peak contact force are approximately equivalent</strong> (Fig. 6a, b). sitstand: {} — <em>{}</em>.</li>",
        f2.join("; "),
        if f2_ok { "holds" } else { "does not hold" }
    );
    // In vivo.
    let invivo = paper::NORMAL_PEAK_HJCF
        .previous
        .iter()
        .map(|(v, src)| format!("{v} N/kg ({})", escape(src)))
        .collect::<Vec<_>>()
        .join(", ");
    let ours = view
        .objectives
        .iter()
        .filter_map(|o| {
            s.objectives
                .get(o.key())
                .and_then(|x| x.normal_peak_hjcf_n_per_kg)
                .map(|m| {
                    format!(
                        "{} {:.1} N/kg (÷ 1.3 = {:.1})",
                        o.symbol(),
                        m.mean,
                        m.mean / 1.3
                    )
                })
        })
        .collect::<Vec<_>>()
        .join(", ");
    let _ = writeln!(
        h,
        "<li class=\"finding\" id=\"in-vivo\"><strong>In-vivo comparison.</strong> Mean peak contact force of the normal movements: paper {:.1} N/kg, which it divides by 1.3 for its lower seat (0.4 m) to get {:.1} N/kg, close to the in-vivo {invivo}. sitstand: {ours}.</li>",
        paper::NORMAL_PEAK_HJCF.value,
        paper::NORMAL_PEAK_HJCF.value / 1.3
    );
    h.push_str("</ol>\n");
    h
}

/// Provenance of the run.
pub fn provenance(inputs: &StudyInputs) -> String {
    let p = &inputs.results.summary.provenance;
    let sens = if inputs.sensitivity.is_empty() {
        "none in the output directory".to_string()
    } else {
        format!(
            "{} rows of {}{}",
            inputs.sensitivity.movements.len(),
            UNCERTAINTY_CSV,
            if inputs.sensitivity.summary.is_some() {
                format!(", {}", SENSITIVITY_JSON)
            } else {
                String::new()
            }
        )
    };
    let rows: [(&str, String); 9] = [
        ("Program", format!("{} {}", p.program, p.version)),
        ("Model (preset)", format!("{} — {}", p.preset.key(), p.model)),
        ("Configuration digest (SHA-256 of scenario.toml)", p.configuration_digest.clone()),
        ("Muscle table", p.muscle_table.clone()),
        ("Muscle table digest (SHA-256)", p.muscle_table_digest.clone()),
        ("Frames per movement", p.frames_per_movement.to_string()),
        ("Frame problems solved", p.frame_problems_solved.to_string()),
        ("Sensitivity results", sens),
        (
            "Figures",
            format!(
                "SVG drawn by sitstand-report; PNG rendered by resvg at {}× with the embedded DejaVu Sans",
                crate::png::SCALE
            ),
        ),
    ];
    let mut h = String::from("<table id=\"provenance-table\" class=\"data\"><tbody>\n");
    for (k, v) in rows {
        let _ = writeln!(
            h,
            "<tr><th>{}</th><td><code>{}</code></td></tr>",
            escape(k),
            escape(&v)
        );
    }
    h.push_str("</tbody></table>\n");
    let _ = writeln!(
        h,
        "<details><summary>scenario.toml (every parameter of this run)</summary><pre>{}</pre></details>",
        escape(&inputs.results.scenario.to_toml_string())
    );
    h
}
