//! Keypoint files recognised by their content (`docs/video.md`, "Keypoint files"):
//!
//! - sitstand's CSV (a header with `time_s` and `NAME_x_px` columns) and JSON
//!   (`"format": "sitstand-keypoints"`) forms of [`KeypointSeries`];
//! - OpenPose BODY_25 frames, one frame's `*_keypoints.json` object per line (a shell turns a
//!   folder of them into these lines, in file-name order: [`openpose_lines`]); the frames carry
//!   no time, so a frame rate is needed;
//! - `.trc` marker files of Sports2D and Pose2Sim (`RShoulder`, `RHip`, …; X horizontal, Y
//!   vertical, Z ignored; any unit; the vertical axis's sign found from the data).

use super::landmarks::{index_of, BLAZEPOSE};
use super::series::{KeypointError, KeypointFrame, KeypointSeries, MAX_KEYPOINT_FRAMES};

impl KeypointSeries {
    /// Reads any keypoint file recognised by its content ([`read`]; OpenPose
    /// frames, which carry no time, need [`read`] with a frame rate).
    pub fn parse(text: &str) -> Result<KeypointSeries, KeypointError> {
        read(text, None)
    }

    /// Whether `text` is a keypoint file ([`recognise`]).
    pub fn looks_like(text: &str) -> bool {
        recognise(text).is_some()
    }
}

/// The kinds of keypoint file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    Csv,
    Json,
    OpenposeLines,
    Trc,
}

/// The first line that is not blank and not a `#` comment.
fn first_line(text: &str) -> Option<&str> {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
}

/// The kind of keypoint file `text` is, or `None` (then it is not one).
pub fn recognise(text: &str) -> Option<Form> {
    let text = text.trim_start_matches('\u{feff}');
    if text.trim_start().starts_with("PathFileType") {
        return Some(Form::Trc);
    }
    let line = first_line(text)?;
    if line.starts_with('{') {
        if line.contains("\"sitstand-keypoints\"") || text.contains("\"sitstand-keypoints\"") {
            return Some(Form::Json);
        }
        if line.contains("\"people\"") {
            return Some(Form::OpenposeLines);
        }
        return None;
    }
    let mut cells = line.split(',').map(str::trim);
    (cells.next() == Some("time_s") && line.contains("_x_px")).then_some(Form::Csv)
}

/// Reads a keypoint file of any recognised kind. `frame_rate_hz` gives the times of frames
/// that carry none (OpenPose); the other kinds ignore it.
pub fn read(text: &str, frame_rate_hz: Option<f64>) -> Result<KeypointSeries, KeypointError> {
    let text = text.trim_start_matches('\u{feff}');
    let series = match recognise(text) {
        Some(Form::Csv) => read_csv(text)?,
        Some(Form::Json) => return KeypointSeries::from_json(text),
        Some(Form::OpenposeLines) => read_openpose_lines(text, frame_rate_hz)?,
        Some(Form::Trc) => read_trc(text)?,
        None => return Err(KeypointError::Format(
            "not a keypoint file: neither sitstand's CSV (header 'time_s,NAME_x_px,…') or JSON \
                 ('\"format\": \"sitstand-keypoints\"'), nor OpenPose frames, nor a .trc file"
                .into(),
        )),
    };
    series.check()?;
    Ok(series)
}

/// The image size in a comment line `# … image 1080x1920 px`.
fn image_size(text: &str) -> Option<(f64, f64)> {
    for l in text.lines().take_while(|l| l.trim_start().starts_with('#')) {
        if let Some(rest) = l.split("image ").nth(1) {
            let dims = rest.split_whitespace().next()?;
            let (w, h) = dims.split_once('x')?;
            return Some((w.parse().ok()?, h.parse().ok()?));
        }
    }
    None
}

/// What a CSV column holds.
#[derive(Clone, Copy)]
enum Cell {
    Time,
    X(usize),
    Y(usize),
    Visibility(usize),
}

fn column_kind(name: &str) -> Option<Cell> {
    if name == "time_s" {
        return Some(Cell::Time);
    }
    for (suffix, make) in [
        ("_x_px", Cell::X as fn(usize) -> Cell),
        ("_y_px", Cell::Y),
        ("_visibility", Cell::Visibility),
    ] {
        if let Some(stem) = name.strip_suffix(suffix) {
            return index_of(stem).map(make);
        }
    }
    None
}

/// A cell's number: empty or `nan` is missing, anything else must be a finite number.
fn number(cell: &str, line: usize, column: &str) -> Result<Option<f64>, KeypointError> {
    let c = cell.trim();
    if c.is_empty() || c.eq_ignore_ascii_case("nan") {
        return Ok(None);
    }
    match c.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        _ => Err(KeypointError::Line {
            line,
            message: format!("{column}: '{c}' is not a number"),
        }),
    }
}

/// sitstand's CSV form.
fn read_csv(text: &str) -> Result<KeypointSeries, KeypointError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(false)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| KeypointError::Format(format!("the header: {e}")))?
        .clone();
    let mut kinds = Vec::with_capacity(header.len());
    let mut unknown = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for name in header.iter() {
        match column_kind(name) {
            Some(k) => kinds.push(k),
            None => unknown.push(name.to_string()),
        }
        if !seen.insert(name) {
            return Err(KeypointError::Format(format!(
                "column '{name}' appears twice"
            )));
        }
    }
    if !unknown.is_empty() {
        return Err(KeypointError::Format(format!(
            "unknown column(s) {}; allowed: time_s and NAME_x_px, NAME_y_px, NAME_visibility for \
             BlazePose's 33 landmark names (docs/video.md)",
            unknown.join(", ")
        )));
    }
    let has_visibility: Vec<bool> = (0..BLAZEPOSE.len())
        .map(|k| {
            kinds
                .iter()
                .any(|c| matches!(c, Cell::Visibility(j) if *j == k))
        })
        .collect();
    let mut frames = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line() as usize);
            KeypointError::Line {
                line,
                message: format!("{e}"),
            }
        })?;
        if frames.len() == MAX_KEYPOINT_FRAMES {
            return Err(KeypointError::TooManyFrames {
                frames: MAX_KEYPOINT_FRAMES + 1,
            });
        }
        let line = record.position().map_or(0, |p| p.line() as usize);
        let mut time = None;
        let mut xyv = vec![[None, None, None]; BLAZEPOSE.len()];
        for ((cell, kind), name) in record.iter().zip(&kinds).zip(header.iter()) {
            let v = number(cell, line, name)?;
            match *kind {
                Cell::Time => time = v,
                Cell::X(k) => xyv[k][0] = v,
                Cell::Y(k) => xyv[k][1] = v,
                Cell::Visibility(k) => xyv[k][2] = v,
            }
        }
        let time_s = time.ok_or_else(|| KeypointError::Line {
            line,
            message: "time_s is missing".into(),
        })?;
        let points = xyv
            .iter()
            .enumerate()
            .map(|(k, [x, y, v])| {
                let v = if has_visibility[k] { *v } else { Some(1.0) };
                match (x, y, v) {
                    (Some(x), Some(y), Some(v)) if v > 0.0 => Some([*x, *y, v]),
                    _ => None,
                }
            })
            .collect();
        frames.push(KeypointFrame { time_s, points });
    }
    if !kinds.iter().any(|k| matches!(k, Cell::Time)) {
        return Err(KeypointError::Format("no time_s column".into()));
    }
    let size = image_size(text);
    Ok(KeypointSeries {
        model: "blazepose".into(),
        image_width_px: size.map(|s| s.0),
        image_height_px: size.map(|s| s.1),
        frames,
    })
}

/// OpenPose BODY_25's points in BlazePose's slots: (BODY_25 index, BlazePose name).
const BODY_25: [(usize, &str); 15] = [
    (0, "nose"),
    (2, "right_shoulder"),
    (5, "left_shoulder"),
    (9, "right_hip"),
    (12, "left_hip"),
    (10, "right_knee"),
    (13, "left_knee"),
    (11, "right_ankle"),
    (14, "left_ankle"),
    (24, "right_heel"),
    (21, "left_heel"),
    (22, "right_foot_index"),
    (19, "left_foot_index"),
    (17, "right_ear"),
    (18, "left_ear"),
];

/// One person's BODY_25 points in BlazePose's slots (confidence as visibility; 0 = missing).
fn body25_points(flat: &[f64]) -> Vec<Option<[f64; 3]>> {
    let mut points = vec![None; BLAZEPOSE.len()];
    for (i, name) in BODY_25 {
        if let (Some(k), Some(p)) = (index_of(name), flat.get(3 * i..3 * i + 3)) {
            if p[2] > 0.0 && p.iter().all(|v| v.is_finite()) {
                points[k] = Some([p[0], p[1], p[2].min(1.0)]);
            }
        }
    }
    points
}

/// The mean of a person's seen points, and their vertical extent (px).
fn centre_and_height(points: &[Option<[f64; 3]>]) -> Option<([f64; 2], f64)> {
    let seen: Vec<&[f64; 3]> = points.iter().flatten().collect();
    if seen.is_empty() {
        return None;
    }
    let n = seen.len() as f64;
    let c = [
        seen.iter().map(|p| p[0]).sum::<f64>() / n,
        seen.iter().map(|p| p[1]).sum::<f64>() / n,
    ];
    let (lo, hi) = seen
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
    Some((c, hi - lo))
}

/// Joins a folder's OpenPose files (their texts, in file-name order) into the lines
/// [`read`] takes.
pub fn openpose_lines(frames: &[String]) -> String {
    let mut out = String::new();
    for f in frames {
        let value: Result<serde_json::Value, _> = serde_json::from_str(f);
        match value {
            Ok(v) => out.push_str(&v.to_string()),
            // kept as it is: the reader names the frame that is not JSON
            Err(_) => out.push_str(&f.replace('\n', " ")),
        }
        out.push('\n');
    }
    out
}

/// OpenPose frames as JSON lines. With several people in a frame, the one nearest the
/// previous frame's person is taken (in the first frame, the tallest); each such frame is
/// counted in the model name's note.
fn read_openpose_lines(
    text: &str,
    frame_rate_hz: Option<f64>,
) -> Result<KeypointSeries, KeypointError> {
    let rate = match frame_rate_hz {
        Some(r) if r.is_finite() && r > 0.0 && r <= 10_000.0 => r,
        Some(r) => {
            return Err(KeypointError::Format(format!(
                "frame_rate_hz {r} is out of range; allowed (0, 10000]"
            )))
        }
        None => {
            return Err(KeypointError::Format(
                "OpenPose frames carry no time: give their frame rate (frame_rate_hz)".into(),
            ))
        }
    };
    let mut frames = Vec::new();
    let mut previous: Option<[f64; 2]> = None;
    for (i, line) in text.lines().filter(|l| !l.trim().is_empty()).enumerate() {
        if frames.len() == MAX_KEYPOINT_FRAMES {
            return Err(KeypointError::TooManyFrames {
                frames: MAX_KEYPOINT_FRAMES + 1,
            });
        }
        let bad = |message: String| KeypointError::Frame {
            frame: i,
            time_s: i as f64 / rate,
            message,
        };
        let v: serde_json::Value =
            serde_json::from_str(line).map_err(|e| bad(format!("not JSON: {e}")))?;
        let people = v
            .get("people")
            .and_then(|p| p.as_array())
            .ok_or_else(|| bad("no 'people' list".into()))?;
        let mut candidates = Vec::new();
        for p in people {
            let flat = p
                .get("pose_keypoints_2d")
                .and_then(|k| k.as_array())
                .ok_or_else(|| bad("a person without 'pose_keypoints_2d'".into()))?;
            let flat: Option<Vec<f64>> = flat.iter().map(|x| x.as_f64()).collect();
            let flat = flat.ok_or_else(|| bad("pose_keypoints_2d holds a non-number".into()))?;
            if flat.len() != 75 {
                return Err(bad(format!(
                    "pose_keypoints_2d has {} numbers; BODY_25 has 75 (25 points × x, y, confidence)",
                    flat.len()
                )));
            }
            let points = body25_points(&flat);
            if let Some(ch) = centre_and_height(&points) {
                candidates.push((points, ch));
            }
        }
        let chosen = match previous {
            Some(c) => candidates.into_iter().min_by(|a, b| {
                let d = |p: &[f64; 2]| (p[0] - c[0]).hypot(p[1] - c[1]);
                d(&a.1 .0).total_cmp(&d(&b.1 .0))
            }),
            None => candidates
                .into_iter()
                .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1)),
        };
        let points = match chosen {
            Some((points, (c, _))) => {
                previous = Some(c);
                points
            }
            None => vec![None; BLAZEPOSE.len()],
        };
        frames.push(KeypointFrame {
            time_s: i as f64 / rate,
            points,
        });
    }
    Ok(KeypointSeries {
        model: "openpose-body25".into(),
        image_width_px: None,
        image_height_px: None,
        frames,
    })
}

/// `.trc` marker names (Sports2D, Pose2Sim) and their BlazePose slots.
const TRC_MARKERS: [(&str, &str); 15] = [
    ("Nose", "nose"),
    ("RShoulder", "right_shoulder"),
    ("LShoulder", "left_shoulder"),
    ("RHip", "right_hip"),
    ("LHip", "left_hip"),
    ("RKnee", "right_knee"),
    ("LKnee", "left_knee"),
    ("RAnkle", "right_ankle"),
    ("LAnkle", "left_ankle"),
    ("RHeel", "right_heel"),
    ("LHeel", "left_heel"),
    ("RBigToe", "right_foot_index"),
    ("LBigToe", "left_foot_index"),
    ("REar", "right_ear"),
    ("LEar", "left_ear"),
];

/// A `.trc` file: its marker row names the columns (three per marker after `Frame#` and
/// `Time`); markers sitstand does not read are skipped. Its vertical axis points up when the
/// shoulders are above the hips in its Y, and is then turned to the image's y-down.
fn read_trc(text: &str) -> Result<KeypointSeries, KeypointError> {
    let lines: Vec<&str> = text.lines().collect();
    let names_at = lines
        .iter()
        .position(|l| l.trim_start().starts_with("Frame#"))
        .ok_or_else(|| KeypointError::Format("a .trc file without its 'Frame#' line".into()))?;
    let names: Vec<&str> = lines[names_at].split('\t').map(str::trim).collect();
    // Marker k's X is column 2 + 3k; its name is on that column of the names line.
    let mut slots = Vec::new();
    for (col, name) in names.iter().enumerate().skip(2) {
        if name.is_empty() {
            continue;
        }
        if let Some((_, bp)) = TRC_MARKERS.iter().find(|(m, _)| m == name) {
            slots.push((col, index_of(bp).expect("a BlazePose name")));
        }
    }
    if slots.is_empty() {
        return Err(KeypointError::Format(format!(
            "line {}: none of the markers {} is in this .trc file",
            names_at + 1,
            TRC_MARKERS.map(|m| m.0).join(", ")
        )));
    }
    let mut frames = Vec::new();
    for (i, l) in lines.iter().enumerate().skip(names_at + 2) {
        if l.trim().is_empty() {
            continue;
        }
        if frames.len() == MAX_KEYPOINT_FRAMES {
            return Err(KeypointError::TooManyFrames {
                frames: MAX_KEYPOINT_FRAMES + 1,
            });
        }
        let line = i + 1;
        let cells: Vec<&str> = l.split('\t').collect();
        let time_s = cells
            .get(1)
            .and_then(|c| number(c, line, "Time").transpose())
            .transpose()?
            .ok_or_else(|| KeypointError::Line {
                line,
                message: "Time is missing".into(),
            })?;
        let mut points = vec![None; BLAZEPOSE.len()];
        for &(col, k) in &slots {
            let x = cells
                .get(col)
                .map_or(Ok(None), |c| number(c, line, names[col]))?;
            let y = cells
                .get(col + 1)
                .map_or(Ok(None), |c| number(c, line, names[col]))?;
            if let (Some(x), Some(y)) = (x, y) {
                points[k] = Some([x, y, 1.0]);
            }
        }
        frames.push(KeypointFrame { time_s, points });
    }
    flip_if_y_up(&mut frames);
    Ok(KeypointSeries {
        model: "trc".into(),
        image_width_px: None,
        image_height_px: None,
        frames,
    })
}

/// Turns Y around when the shoulders lie above the hips in it (Y up: Sports2D's and Pose2Sim's
/// convention) so that the series is y-down as an image's.
fn flip_if_y_up(frames: &mut [KeypointFrame]) {
    let pairs = [
        ("right_shoulder", "right_hip"),
        ("left_shoulder", "left_hip"),
    ]
    .map(|(s, h)| (index_of(s).expect("name"), index_of(h).expect("name")));
    let mut up = 0i64;
    for f in frames.iter() {
        for (s, h) in pairs {
            if let (Some(s), Some(h)) = (f.points[s], f.points[h]) {
                up += if s[1] > h[1] { 1 } else { -1 };
            }
        }
    }
    if up > 0 {
        for f in frames.iter_mut() {
            for p in f.points.iter_mut().flatten() {
                p[1] = -p[1];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_unknown_column_is_named() {
        let e = read(
            "time_s,left_hip_x_px,left_hip_y_px,elbow_x_px\n0,1,2,3\n",
            None,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("unknown column(s) elbow_x_px"), "{e}");
    }

    #[test]
    fn csv_missing_cells_and_zero_visibility_are_missing_points() {
        let s = read(
            "# sitstand keypoints v1; model blazepose; image 640x480 px\n\
             time_s,left_hip_x_px,left_hip_y_px,left_hip_visibility,left_knee_x_px,left_knee_y_px\n\
             0.0,1,2,0.9,3,4\n0.1,nan,2,0.9,,4\n0.2,1,2,0,3,4\n",
            None,
        )
        .unwrap();
        let hip = index_of("left_hip").unwrap();
        let knee = index_of("left_knee").unwrap();
        assert_eq!(s.image_width_px, Some(640.0));
        assert_eq!(s.frames[0].points[hip], Some([1.0, 2.0, 0.9]));
        assert_eq!(s.frames[0].points[knee], Some([3.0, 4.0, 1.0]));
        assert_eq!(s.frames[1].points[hip], None);
        assert_eq!(s.frames[1].points[knee], None);
        assert_eq!(s.frames[2].points[hip], None);
    }

    #[test]
    fn csv_bad_number_names_line_and_column() {
        let e = read("time_s,left_hip_x_px,left_hip_y_px\n0,1,2\n0.1,x,2\n", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("left_hip_x_px"), "{e}");
    }

    fn body25(x0: f64) -> String {
        let mut flat = vec![0.0; 75];
        for i in 0..25 {
            flat[3 * i] = x0 + i as f64;
            flat[3 * i + 1] = 100.0 + 10.0 * i as f64;
            flat[3 * i + 2] = 0.9;
        }
        format!("{{\"pose_keypoints_2d\":{flat:?}}}")
    }

    #[test]
    fn openpose_picks_the_person_nearest_the_previous_frame() {
        let frames = vec![
            format!("{{\"version\":1.3,\"people\":[{}]}}", body25(100.0)),
            format!("{{\"people\":[{},{}]}}", body25(900.0), body25(104.0)),
            "{\"people\":[]}".to_string(),
        ];
        let s = read(&openpose_lines(&frames), Some(25.0)).unwrap();
        let hip = index_of("right_hip").unwrap();
        assert_eq!(s.frames[1].points[hip].unwrap()[0], 113.0);
        assert_eq!(s.frames[1].time_s, 0.04);
        assert!(s.frames[2].points.iter().all(Option::is_none));
        let e = read(&openpose_lines(&frames), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("frame_rate_hz"), "{e}");
    }

    #[test]
    fn trc_y_up_is_turned_to_y_down() {
        let text = "PathFileType\t4\t(X/Y/Z)\tx.trc\n\
            DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n30\t30\t2\t2\tm\n\
            Frame#\tTime\tRShoulder\t\t\tRHip\t\t\n\
            \t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\
            1\t0.0\t0.1\t1.4\t0\t0.0\t0.9\t0\n\
            2\t0.0333\t0.1\t1.4\t0\t0.0\t0.9\t0\n";
        let s = read(text, None).unwrap();
        let sh = index_of("right_shoulder").unwrap();
        assert_eq!(s.model, "trc");
        assert_eq!(s.frames[0].points[sh], Some([0.1, -1.4, 1.0]));
    }

    #[test]
    fn other_files_are_not_keypoints() {
        assert_eq!(recognise("time\thip_flexion_r\n0\t1\n"), None);
        assert_eq!(recognise("endheader\ntime,knee\n"), None);
        assert_eq!(recognise("{\"a\":1}"), None);
    }
}
