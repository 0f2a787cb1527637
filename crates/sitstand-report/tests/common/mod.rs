//! The paper's nominal study, run once per test binary, and helpers to read figures.

#![allow(dead_code)]

use std::sync::OnceLock;

use resvg::usvg::roxmltree::{Document, Node};
use sitstand::config::Scenario;
use sitstand::control::Control;
use sitstand::muscle::table::MuscleTable;
use sitstand::sensitivity::results::SavedSensitivity;
use sitstand::study::StudyResults;

pub fn study() -> &'static StudyResults {
    static S: OnceLock<StudyResults> = OnceLock::new();
    S.get_or_init(|| {
        let scenario = Scenario::paper_default();
        let table = MuscleTable::embedded_default();
        StudyResults::run(&scenario, &table, &Control::default()).expect("not cancelled")
    })
}

/// The sensitivity fixture of tests/fixtures.
pub fn sensitivity_fixture() -> SavedSensitivity {
    SavedSensitivity::read(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures"))
        .expect("fixture parses")
}

pub fn attr(n: &Node, name: &str) -> f64 {
    n.attribute(name)
        .unwrap_or_else(|| panic!("<{}> has no {name}", n.tag_name().name()))
        .parse()
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

pub fn has_class(n: &Node, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split_whitespace().any(|x| x == class))
}

/// Elements of `doc` with class `class`.
pub fn with_class<'a, 'i>(doc: &'a Document<'i>, class: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.is_element() && has_class(n, class))
        .collect()
}

/// A plot area as its data attributes describe it.
#[derive(Debug, Clone, Copy)]
pub struct PanelInfo {
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl PanelInfo {
    pub fn of(n: &Node) -> PanelInfo {
        PanelInfo {
            x_min: attr(n, "data-x-min"),
            x_max: attr(n, "data-x-max"),
            y_min: attr(n, "data-y-min"),
            y_max: attr(n, "data-y-max"),
            left: attr(n, "data-left"),
            top: attr(n, "data-top"),
            right: attr(n, "data-right"),
            bottom: attr(n, "data-bottom"),
        }
    }

    /// Data coordinates of a pixel position.
    pub fn data_at(&self, px: f64, py: f64) -> (f64, f64) {
        (
            self.x_min + (px - self.left) / (self.right - self.left) * (self.x_max - self.x_min),
            self.y_min + (self.bottom - py) / (self.bottom - self.top) * (self.y_max - self.y_min),
        )
    }

    pub fn encloses(&self, x: f64, y: f64) -> bool {
        x >= self.x_min && x <= self.x_max && y >= self.y_min && y <= self.y_max
    }
}

/// The first element with class "panel".
pub fn panels<'a, 'i>(doc: &'a Document<'i>) -> Vec<(Node<'a, 'i>, PanelInfo)> {
    with_class(doc, "panel")
        .into_iter()
        .map(|n| {
            let p = PanelInfo::of(&n);
            (n, p)
        })
        .collect()
}

/// Centre of a marker: a circle's (cx, cy) or a triangle path's centroid.
pub fn marker_centre(n: &Node) -> (f64, f64) {
    match n.tag_name().name() {
        "circle" => (attr(n, "cx"), attr(n, "cy")),
        "path" => {
            // "M x y l dx dy h w z": apex, then the base; centroid at 2/3 of the height.
            let d = n.attribute("d").unwrap();
            let nums: Vec<f64> = d
                .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
                .filter(|s| !s.is_empty())
                .map(|s| s.parse().unwrap())
                .collect();
            (nums[0], nums[1] + 2.0 / 3.0 * nums[3])
        }
        other => panic!("unexpected marker <{other}>"),
    }
}
