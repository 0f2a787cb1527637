//! What the API answers: the front door's typed results as the CLI writes them (`advice.json`,
//! `summary.json`, `comparison.json`, `recording.json`, `rise_K/movement.json`,
//! `from_motion.json`: the same values, key for key), the report crate's figures as SVG text,
//! and, for the pages' movement players, each frame's stick figure (the report crate's
//! [`Stick`]) with its contact force. Nothing here computes a result.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Serialize;
use serde_json::Value;
use sitstand::api::{
    self, Advice, AdviceResults, ComparisonRow, MotionAdviceResults, MovementDetail,
    RecordingResults, StudyResults, Summary,
};
use sitstand::body::BodyModel;
use sitstand_report::files::RiseRow;
use sitstand_report::stick::Stick;
use sitstand_report::Figure;

/// A movement to play: per frame its time, stick figure (heel, toe, ankle, knee, hip, head; m,
/// x forward from the ankle, y up) and hip contact force (N, per hip).
#[derive(Debug, Clone, Serialize)]
pub struct Player {
    pub hip_x_cm: Option<f64>,
    pub trunk_deg: Option<f64>,
    pub feasible: bool,
    pub peak_hjcf_n: f64,
    pub times_s: Vec<f64>,
    pub hjcf_n: Vec<f64>,
    pub sticks: Vec<[[f64; 2]; 6]>,
}

fn round4(v: f64) -> f64 {
    (v * 1e4).round() / 1e4
}

impl Player {
    pub fn of(body: &BodyModel, d: &MovementDetail) -> Player {
        Player {
            hip_x_cm: d.posture.map(|p| p.hip_x_cm),
            trunk_deg: d.posture.map(|p| p.trunk_deg),
            feasible: d.outcome.feasible,
            peak_hjcf_n: d.outcome.peak_hjcf_n,
            times_s: d.frames.iter().map(|f| f.time_s).collect(),
            hjcf_n: d.frames.iter().map(|f| f.hjcf_magnitude_n).collect(),
            sticks: d
                .frames
                .iter()
                .map(|f| {
                    Stick::of(body, &f.angles_rad)
                        .points()
                        .map(|(x, y)| [round4(x), round4(y)])
                })
                .collect(),
        }
    }
}

fn svgs(figs: Vec<Figure>) -> BTreeMap<String, String> {
    figs.into_iter().map(|f| (f.name, f.svg)).collect()
}

/// `POST /api/advice`.
#[derive(Debug, Clone, Serialize)]
pub struct AdviceAnswer<'a> {
    /// `advice.json`.
    pub advice: &'a Advice,
    /// The same advice on the command line.
    pub command: String,
    pub advised: Option<Player>,
    pub typical: Option<Player>,
    /// `advice_movement`, `advice_posture` (the CLI's `figures/*.svg`).
    pub figures: BTreeMap<String, String>,
}

impl<'a> AdviceAnswer<'a> {
    pub fn of(r: &'a AdviceResults, command: String) -> AdviceAnswer<'a> {
        AdviceAnswer {
            advice: &r.advice,
            command,
            advised: r.advised.as_ref().map(|d| Player::of(&r.body, d)),
            typical: r.typical.as_ref().map(|d| Player::of(&r.body, d)),
            figures: svgs(sitstand_report::advice_figures(r)),
        }
    }
}

/// `POST /api/study`.
#[derive(Debug, Clone, Serialize)]
pub struct StudyAnswer<'a> {
    /// `summary.json`.
    pub summary: &'a Summary,
    /// `comparison.json`: every number of the paper beside sitstand's.
    pub comparison: &'a [ComparisonRow],
    /// The effective conditions.
    pub conditions: Conditions,
    /// Figs 5a–d (the CLI's `figures/fig5*.svg`).
    pub figures: BTreeMap<String, String>,
}

/// What a study ran with.
#[derive(Debug, Clone, Serialize)]
pub struct Conditions {
    pub height_m: f64,
    pub mass_kg: f64,
    pub seat_height_m: f64,
    pub hip_above_seat_m: f64,
    pub movement_duration_s: f64,
    pub force_length_width: f64,
    pub hip_x_step_cm: f64,
    pub trunk_step_deg: f64,
    pub objectives: Vec<&'static str>,
    pub strength_scale: BTreeMap<&'static str, f64>,
    /// The digest `summary.json` names (`scenario.toml` of the same run has it).
    pub study_digest: String,
}

impl<'a> StudyAnswer<'a> {
    pub fn of(r: &'a StudyResults) -> StudyAnswer<'a> {
        let s = &r.scenario;
        StudyAnswer {
            summary: &r.summary,
            comparison: &r.comparison,
            conditions: Conditions {
                height_m: s.body.height_m,
                mass_kg: s.body.mass_kg,
                seat_height_m: s.chair.seat_height_m,
                hip_above_seat_m: s.chair.hip_above_seat_m,
                movement_duration_s: s.movement.duration_s,
                force_length_width: s.muscles.force_length.width,
                hip_x_step_cm: s.postures.hip_x_step_cm,
                trunk_step_deg: s.postures.trunk_step_deg,
                objectives: r.objectives.iter().map(|o| o.key()).collect(),
                strength_scale: sitstand::muscle::Muscle::ALL
                    .iter()
                    .map(|&m| (m.key(), s.muscles.muscle(m).strength_scale))
                    .collect(),
                study_digest: s.study_digest(),
            },
            figures: svgs(sitstand_report::fig5_figures(r, None)),
        }
    }
}

/// `POST /api/recording`.
#[derive(Debug, Clone, Serialize)]
pub struct RecordingAnswer {
    /// `recording.json`.
    pub recording: Value,
    /// `rise_K/movement.json`, K = 1, 2, …
    pub rises: Vec<Value>,
    /// The rows of `recordings.csv`: each rise and leg.
    pub rows: Vec<RiseRow>,
    /// Every warning, as the CLI prints them.
    pub warnings: Vec<String>,
    /// The rises on the paper's map (the CLI's `recordings.html` figures).
    pub figures: BTreeMap<String, String>,
    /// `sitstand advise --from-motion`: `advice.json`, `from_motion.json`, the advised movement.
    pub advice: MotionAdviceAnswer,
    pub command: String,
    /// For a video's keypoints: what was read from them (the side, the camera's roll, scale and
    /// obliquity, the expected angle error, the noise; `api::VideoSummary`); `null` otherwise.
    pub video: Option<Value>,
}

#[derive(Debug, Clone, Serialize)]
pub struct MotionAdviceAnswer {
    pub advice: Value,
    pub from_motion: Value,
    pub advised: Option<Player>,
    pub figures: BTreeMap<String, String>,
}

fn json_file(files: &sitstand::api::OutputSet, path: &str) -> Result<Value, api::Error> {
    let bytes = files
        .get(Path::new(path))
        .ok_or_else(|| api::Error::Runtime(format!("no {path} in the recording's files")))?;
    serde_json::from_slice(bytes).map_err(|e| api::Error::Runtime(format!("{path}: {e}")))
}

impl RecordingAnswer {
    pub fn of(
        r: &RecordingResults,
        a: &MotionAdviceResults,
        command: String,
    ) -> Result<RecordingAnswer, api::Error> {
        let files = sitstand_report::files::analyze(r, false)
            .map_err(|e| api::Error::Runtime(e.to_string()))?;
        let rises = (1..=r.analysis.rises.len())
            .map(|k| json_file(&files, &format!("rise_{k}/movement.json")))
            .collect::<Result<Vec<_>, _>>()?;
        let rows = sitstand_report::files::recording_rows(r);
        let figures = svgs(sitstand_report::recordings_page::figures(&rows));
        let advice_figures = sitstand_report::advice_figures(&a.advice);
        Ok(RecordingAnswer {
            recording: json_file(&files, "recording.json")?,
            rises,
            rows,
            warnings: r.warnings(),
            figures,
            advice: MotionAdviceAnswer {
                advice: to_value(&a.advice.advice)?,
                from_motion: to_value(&a.from_motion)?,
                advised: a
                    .advice
                    .advised
                    .as_ref()
                    .map(|d| Player::of(&a.advice.body, d)),
                figures: svgs(advice_figures),
            },
            command,
            video: r.video.as_ref().map(to_value).transpose()?,
        })
    }
}

fn to_value<T: Serialize>(v: &T) -> Result<Value, api::Error> {
    serde_json::to_value(v).map_err(|e| api::Error::Runtime(e.to_string()))
}
