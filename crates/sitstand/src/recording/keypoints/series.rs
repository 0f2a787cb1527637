//! A keypoint time series: per frame, BlazePose's 33 landmarks in image pixels (x to the right,
//! y down, origin at the top-left corner) with their visibility, and its two written forms
//! (`docs/video.md`, "Keypoint files"): JSON (what the browser sends) and CSV (what the
//! browser's download button and Python write, and the CLI reads).

use serde::{Deserialize, Serialize};

use super::landmarks::BLAZEPOSE;

/// Most frames of one keypoint series (as for motions: [`crate::interop::sto::MAX_MOTION_ROWS`],
/// 1.85 h at 30 frames/s).
pub const MAX_KEYPOINT_FRAMES: usize = crate::interop::sto::MAX_MOTION_ROWS;

/// The value of the JSON form's `format` field.
pub const JSON_FORMAT: &str = "sitstand-keypoints";

/// One frame: its time and the 33 points `[x_px, y_px, visibility]`, `None` when missing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeypointFrame {
    pub time_s: f64,
    pub points: Vec<Option<[f64; 3]>>,
}

/// A keypoint series in BlazePose's 33 landmarks (other models' points are put in the same
/// slots when read; the rest stay missing).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeypointSeries {
    /// The pose model that produced the points (`blazepose`, `openpose-body25`, `trc`).
    pub model: String,
    #[serde(default)]
    pub image_width_px: Option<f64>,
    #[serde(default)]
    pub image_height_px: Option<f64>,
    pub frames: Vec<KeypointFrame>,
}

/// Why a keypoint file or series cannot be used. Messages name the line, the column, the frame
/// or the time span.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KeypointError {
    #[error("{0}")]
    Format(String),
    #[error("line {line}: {message}")]
    Line { line: usize, message: String },
    #[error("frame {frame} (t = {time_s} s): {message}")]
    Frame {
        frame: usize,
        time_s: f64,
        message: String,
    },
    #[error("{frames} frames; at most {MAX_KEYPOINT_FRAMES} are read")]
    TooManyFrames { frames: usize },
    #[error("{0}")]
    Unusable(String),
}

/// The JSON form, with its format tag and version.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct JsonForm {
    format: String,
    version: u32,
    #[serde(default = "blazepose")]
    model: String,
    #[serde(default)]
    image_width_px: Option<f64>,
    #[serde(default)]
    image_height_px: Option<f64>,
    frames: Vec<KeypointFrame>,
}

fn blazepose() -> String {
    "blazepose".to_string()
}

impl KeypointSeries {
    /// Reads the JSON form (`{"format": "sitstand-keypoints", "version": 1, …}`). Unknown
    /// fields, a point that is not `[x, y, visibility]` or `null`, a frame without 33 points
    /// are errors naming where.
    pub fn from_json(text: &str) -> Result<KeypointSeries, KeypointError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let form: JsonForm = serde_path_to_error::deserialize(&mut de)
            .map_err(|e| KeypointError::Format(format!("JSON at {}: {}", e.path(), e.inner())))?;
        if form.format != JSON_FORMAT || form.version != 1 {
            return Err(KeypointError::Format(format!(
                "format '{}' version {}; this reads format '{JSON_FORMAT}' version 1",
                form.format, form.version
            )));
        }
        let series = KeypointSeries {
            model: form.model,
            image_width_px: form.image_width_px,
            image_height_px: form.image_height_px,
            frames: form.frames,
        };
        series.check()?;
        Ok(series)
    }

    /// The JSON form.
    pub fn to_json(&self) -> String {
        serde_json::to_string(&JsonForm {
            format: JSON_FORMAT.to_string(),
            version: 1,
            model: self.model.clone(),
            image_width_px: self.image_width_px,
            image_height_px: self.image_height_px,
            frames: self.frames.clone(),
        })
        .expect("numbers and strings serialise")
    }

    /// Checks what every reader guarantees: at least one and at most [`MAX_KEYPOINT_FRAMES`]
    /// frames, 33 points each, finite increasing times, finite coordinates, visibility in
    /// [0, 1], finite positive image size.
    pub fn check(&self) -> Result<(), KeypointError> {
        if self.frames.is_empty() {
            return Err(KeypointError::Unusable("no frames".into()));
        }
        if self.frames.len() > MAX_KEYPOINT_FRAMES {
            return Err(KeypointError::TooManyFrames {
                frames: self.frames.len(),
            });
        }
        for (name, v) in [
            ("image_width_px", self.image_width_px),
            ("image_height_px", self.image_height_px),
        ] {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(KeypointError::Format(format!(
                    "{name} {v} must be a positive number of pixels"
                )));
            }
        }
        let mut previous = f64::NEG_INFINITY;
        for (i, f) in self.frames.iter().enumerate() {
            let bad = |message: String| KeypointError::Frame {
                frame: i,
                time_s: f.time_s,
                message,
            };
            if !f.time_s.is_finite() || f.time_s <= previous {
                return Err(bad(format!(
                    "time_s must be finite and increasing (previous frame {previous} s)"
                )));
            }
            previous = f.time_s;
            if f.points.len() != BLAZEPOSE.len() {
                return Err(bad(format!(
                    "{} points; BlazePose has {}",
                    f.points.len(),
                    BLAZEPOSE.len()
                )));
            }
            for (k, p) in f.points.iter().enumerate() {
                if let Some([x, y, v]) = p {
                    if !(x.is_finite() && y.is_finite()) {
                        return Err(bad(format!("{}: x, y must be finite", BLAZEPOSE[k])));
                    }
                    if !(0.0..=1.0).contains(v) {
                        return Err(bad(format!(
                            "{} visibility {v}; allowed [0, 1]",
                            BLAZEPOSE[k]
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// The CSV form (`docs/video.md`): a comment line, `time_s`, then `NAME_x_px`, `NAME_y_px`,
    /// `NAME_visibility` for the 33 landmarks; a missing point is three empty cells.
    pub fn to_csv(&self) -> String {
        let mut out = format!("# sitstand keypoints v1; model {}", self.model);
        if let (Some(w), Some(h)) = (self.image_width_px, self.image_height_px) {
            out.push_str(&format!("; image {w}x{h} px"));
        }
        out.push_str("\ntime_s");
        for n in BLAZEPOSE {
            out.push_str(&format!(",{n}_x_px,{n}_y_px,{n}_visibility"));
        }
        out.push('\n');
        for f in &self.frames {
            out.push_str(&format!("{}", f.time_s));
            for p in &f.points {
                match p {
                    Some([x, y, v]) => out.push_str(&format!(",{x},{y},{v}")),
                    None => out.push_str(",,,"),
                }
            }
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(frames: usize) -> KeypointSeries {
        KeypointSeries {
            model: "blazepose".into(),
            image_width_px: Some(1080.0),
            image_height_px: Some(1920.0),
            frames: (0..frames)
                .map(|i| KeypointFrame {
                    time_s: i as f64 / 30.0,
                    points: (0..33)
                        .map(|k| (k % 5 != 0).then_some([k as f64 + 0.5, i as f64 * 1.25, 0.75]))
                        .collect(),
                })
                .collect(),
        }
    }

    #[test]
    fn json_and_csv_forms_round_trip() {
        let s = series(4);
        assert_eq!(KeypointSeries::from_json(&s.to_json()).unwrap(), s);
        assert_eq!(KeypointSeries::parse(&s.to_csv()).unwrap(), s);
        assert_eq!(KeypointSeries::parse(&s.to_json()).unwrap(), s);
    }

    #[test]
    fn json_errors_name_the_place() {
        let mut s = series(2);
        s.frames[1].points[3] = Some([1.0, 2.0, 1.5]);
        let e = KeypointSeries::from_json(&s.to_json())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("frame 1") && e.contains("left_eye_outer visibility 1.5"),
            "{e}"
        );
        let e = KeypointSeries::from_json(
            r#"{"format":"sitstand-keypoints","version":1,"frames":[],"fps":3}"#,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("fps"), "{e}");
        let e = KeypointSeries::from_json(r#"{"format":"other","version":1,"frames":[]}"#)
            .unwrap_err()
            .to_string();
        assert!(e.contains("format 'other'"), "{e}");
        s.frames[1].time_s = 0.0;
        let e = KeypointSeries::from_json(&s.to_json())
            .unwrap_err()
            .to_string();
        assert!(e.contains("increasing"), "{e}");
    }
}
