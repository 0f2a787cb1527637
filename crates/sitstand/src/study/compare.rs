//! The paper-vs-sitstand table: each number the paper reports beside sitstand's, per objective
//! where it depends on the objective.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::summary::Summary;
use crate::paper::{Reported, MOVEMENT_ROWS, OBJECTIVE_ROWS};

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ComparisonRow {
    pub key: String,
    pub label: String,
    pub unit: String,
    pub paper: f64,
    pub paper_sd: Option<f64>,
    pub paper_source: String,
    /// Previous studies' values, as the paper cites them.
    pub previous: Vec<(f64, String)>,
    /// sitstand's value per column (objective key, or "all" for objective-independent rows).
    pub sitstand: Vec<SitstandValue>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SitstandValue {
    pub column: String,
    pub value: Option<f64>,
    pub sd: Option<f64>,
    /// sitstand − paper.
    pub difference: Option<f64>,
}

fn lookup(root: &Value, path: &str) -> (Option<f64>, Option<f64>) {
    let mut v = root;
    for part in path.split('.') {
        match v.get(part) {
            Some(next) => v = next,
            None => return (None, None),
        }
    }
    match v {
        Value::Number(n) => (n.as_f64(), None),
        Value::Object(o) => (
            o.get("mean").and_then(Value::as_f64),
            o.get("sd").and_then(Value::as_f64),
        ),
        _ => (None, None),
    }
}

fn row(r: &Reported, values: Vec<SitstandValue>) -> ComparisonRow {
    ComparisonRow {
        key: r.key.to_string(),
        label: r.label.to_string(),
        unit: r.unit.to_string(),
        paper: r.value,
        paper_sd: r.sd,
        paper_source: r.source.to_string(),
        previous: r
            .previous
            .iter()
            .map(|&(v, s)| (v, s.to_string()))
            .collect(),
        sitstand: values,
    }
}

fn value(column: &str, (value, sd): (Option<f64>, Option<f64>), paper: f64) -> SitstandValue {
    SitstandValue {
        column: column.to_string(),
        value,
        sd,
        difference: value.map(|v| v - paper),
    }
}

/// Builds every row the paper allows from a summary.
pub fn compare(summary: &Summary) -> Vec<ComparisonRow> {
    let root = serde_json::to_value(summary).expect("a summary serialises");
    let mut rows: Vec<ComparisonRow> = MOVEMENT_ROWS
        .iter()
        .map(|r| row(r, vec![value("all", lookup(&root, r.key), r.value)]))
        .collect();
    for r in OBJECTIVE_ROWS.iter() {
        let values = summary
            .objectives
            .keys()
            .map(|obj| value(obj, lookup(&root["objectives"][obj], r.key), r.value))
            .collect();
        rows.push(row(r, values));
    }
    rows
}

fn fmt(v: Option<f64>, sd: Option<f64>) -> String {
    match (v, sd) {
        (Some(v), Some(sd)) => format!("{v:.2} ({sd:.2})"),
        (Some(v), None) if v.fract() == 0.0 && v.abs() >= 10.0 => format!("{v:.0}"),
        (Some(v), None) => format!("{v:.2}"),
        (None, _) => "–".into(),
    }
}

/// Plain-text rendering: one line per row and sitstand column.
pub fn format_table(rows: &[ComparisonRow]) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "{:<58} {:>8} {:>14} {:>14} {:>9}  {}\n",
        "quantity", "unit", "paper", "sitstand", "diff", "column / previous studies"
    ));
    for r in rows {
        for (i, v) in r.sitstand.iter().enumerate() {
            let label = if i == 0 { r.label.as_str() } else { "" };
            let previous = if i == 0 {
                r.previous
                    .iter()
                    .map(|(x, s)| format!("{x} {s}"))
                    .collect::<Vec<_>>()
                    .join("; ")
            } else {
                String::new()
            };
            let column = match v.column.as_str() {
                "all" => String::new(),
                "activation_squared" => "[J1] ".into(),
                "stress_squared" => "[J2] ".into(),
                c => format!("[{c}] "),
            };
            out.push_str(&format!(
                "{:<58} {:>8} {:>14} {:>14} {:>9}  {}{}\n",
                label,
                r.unit,
                if i == 0 {
                    fmt(Some(r.paper), r.paper_sd)
                } else {
                    String::new()
                },
                fmt(v.value, v.sd),
                v.difference.map_or("–".into(), |d| format!("{d:+.2}")),
                column,
                previous
            ));
        }
    }
    out
}
