//! OpenSim motion (`.mot`) and storage (`.sto`) files: a writer of the legacy version-1 header
//! that OpenSim itself writes, and a reader of both that header and the newer one OpenSim 4's
//! `TimeSeriesTable` writes (`DataType=double`, `version=3`, no row or column counts).
//!
//! Written layout (engineering-notes §3; OpenSim's `Storage::print`):
//!
//! ```text
//! <name, no '='>
//! version=1
//! nRows=<data rows>
//! nColumns=<labels + 1 for time>
//! inDegrees=yes|no
//! <other key=value metadata>
//! <comment lines, no '='>
//! endheader
//! time<TAB>label1<TAB>label2 ...
//! <time><TAB><value> ...
//! ```
//!
//! Rules enforced when writing: tabs only, `\n` endings, labels without whitespace, finite values
//! only (NaN and infinities are refused), strictly increasing time, and every number in the
//! shortest form that reads back to the same `f64` (Rust's round-trip formatting: up to 17
//! significant digits, never fewer than needed), so that what is written reads back identically.
//!
//! Reading follows OpenSim's readers (`Storage` and `DelimFileAdapter`): header lines up to
//! `endheader`, `key=value` lines as metadata, other lines as free text; fields split on tabs or
//! spaces; the first label is `time`. Stricter than OpenSim: a version-1 (or version-less) header
//! must give `nRows` and `nColumns`, and they must match the data; every value must be a finite
//! number; time must increase strictly; labels must be unique. Every error names its line (1-based)
//! and, for data, its column (1-based, time = column 1) and label.

use thiserror::Error;

use crate::csv_format::readable;

/// Most data rows a motion or storage file may hold: 33 minutes at 100 Hz, 5.5 minutes at
/// 1 kHz (docs/reliability.md). A force file sampled faster may hold [`MAX_FORCE_ROWS`].
pub const MAX_MOTION_ROWS: usize = 200_000;
/// Most data rows a ground-reaction (force) file may hold: 8 minutes at 2 kHz.
pub const MAX_FORCE_ROWS: usize = 1_000_000;
/// Most columns (time included) a file may hold.
pub const MAX_COLUMNS: usize = 2_000;
/// Time steps a recording may have, s: sampled between 1 Hz and 1 MHz.
pub const TIME_STEP_RANGE_S: (f64, f64) = (1e-6, 1.0);

/// How much a file read may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StoLimits {
    pub max_rows: usize,
    pub max_columns: usize,
}

impl StoLimits {
    /// A motion (joint angles).
    pub const MOTION: StoLimits = StoLimits {
        max_rows: MAX_MOTION_ROWS,
        max_columns: MAX_COLUMNS,
    };
    /// A force file (ground reactions).
    pub const FORCE: StoLimits = StoLimits {
        max_rows: MAX_FORCE_ROWS,
        max_columns: MAX_COLUMNS,
    };
}

/// A table of an OpenSim motion or storage file: a time column and named data columns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StoTable {
    /// First header line (OpenSim's table name, e.g. `Coordinates`).
    pub name: String,
    /// `inDegrees=yes|no`: whether rotational columns are in degrees; `None` when not stated.
    pub in_degrees: Option<bool>,
    /// Other `key=value` header entries, in file order (e.g. `OpenSimVersion=4.6`).
    pub metadata: Vec<(String, String)>,
    /// Header lines that are not `key=value` (free text, e.g. sign conventions), in file order.
    pub comments: Vec<String>,
    /// Column labels, without `time`.
    pub labels: Vec<String>,
    /// Time of each row (s), strictly increasing.
    pub time: Vec<f64>,
    /// One vector per label, each as long as `time`.
    pub columns: Vec<Vec<f64>>,
}

/// Where the parts of a file that was read sit (1-based line numbers), for error messages about
/// its content that are found after parsing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub endheader_line: usize,
    pub labels_line: usize,
    /// Line of data row 0; row i is on line `first_row_line + i`.
    pub first_row_line: usize,
}

impl Layout {
    /// Line of data row `i`.
    pub fn row_line(&self, i: usize) -> usize {
        self.first_row_line + i
    }
}

/// What is wrong with a file being read.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StoErrorKind {
    #[error("the file is empty")]
    Empty,
    #[error("no 'endheader' line")]
    MissingEndheader,
    #[error("the {format} header gives no '{key}=' (OpenSim's legacy reader needs it)")]
    MissingCount {
        format: &'static str,
        key: &'static str,
    },
    #[error("'{key}={value}' is not a non-negative whole number")]
    BadCount { key: &'static str, value: String },
    #[error("'inDegrees={0}' must be 'yes' or 'no'")]
    BadInDegrees(String),
    #[error("'DataType={0}' is not supported; only scalar 'double' columns can be read")]
    UnsupportedDataType(String),
    #[error("no column labels after 'endheader'")]
    MissingLabels,
    #[error("the first column label must be 'time', found '{0}'")]
    BadTimeLabel(String),
    #[error("column label '{0}' appears twice")]
    DuplicateLabel(String),
    #[error("header says nColumns={header} but the label line has {found} columns")]
    ColumnCountMismatch { header: usize, found: usize },
    #[error("header says nRows={header} but the file has {found} data rows")]
    RowCountMismatch { header: usize, found: usize },
    #[error("the row has {found} fields; the label line has {expected}")]
    RowLength { expected: usize, found: usize },
    #[error("'{0}' is not a number")]
    NotANumber(String),
    #[error("value '{0}' is not finite (NaN or infinite values are not allowed)")]
    NotFinite(String),
    #[error("time {} does not increase (previous row: {})", readable(*value), readable(*previous))]
    TimeNotIncreasing { previous: f64, value: f64 },
    #[error("blank line inside the data (OpenSim's reader would stop here)")]
    BlankLineInData,
    #[error("more than {max} data rows; allowed: at most {max}")]
    TooManyRows { max: usize },
    #[error("{found} columns; allowed: at most {max}")]
    TooManyColumns { found: usize, max: usize },
    #[error("time step {} s (from time {}); allowed: [{}, {}] s (a recording sampled at 1 Hz to 1 MHz)", readable(*step), readable(*previous), readable(TIME_STEP_RANGE_S.0), TIME_STEP_RANGE_S.1)]
    TimeStep { previous: f64, step: f64 },
}

/// A reading error with its place in the file.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("line {line}{}: {kind}", column_text(column))]
pub struct StoError {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column number (time = 1) and label, for errors in a data field or label.
    pub column: Option<(usize, String)>,
    pub kind: StoErrorKind,
}

fn column_text(column: &Option<(usize, String)>) -> String {
    match column {
        Some((c, label)) => format!(", column {c} ({label})"),
        None => String::new(),
    }
}

/// Why a table cannot be written as an OpenSim file.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StoWriteError {
    #[error("table name '{0}' must be one line without '='")]
    BadName(String),
    #[error("column label '{0}' must be non-empty, without whitespace, and not 'time'")]
    BadLabel(String),
    #[error("column label '{0}' appears twice")]
    DuplicateLabel(String),
    #[error("header comment '{0}' must be one line without '=' or the words OpenSim's readers look for (nRows, nColumns, inDegrees, endheader, DataType, version)")]
    BadComment(String),
    #[error("metadata '{key}={value}' must be one line, the key non-empty, without '=' or whitespace, and not a reserved key")]
    BadMetadata { key: String, value: String },
    #[error("{labels} labels but {columns} columns")]
    LabelCount { labels: usize, columns: usize },
    #[error("column '{label}' has {found} values; time has {expected}")]
    ColumnLength {
        label: String,
        expected: usize,
        found: usize,
    },
    #[error("non-finite value {value} in column '{label}' at row {row} (time {time} s)")]
    NonFinite {
        label: String,
        row: usize,
        time: f64,
        value: f64,
    },
    #[error("time {value} at row {row} does not increase strictly")]
    TimeNotIncreasing { row: usize, value: f64 },
}

/// Header words OpenSim's legacy reader matches anywhere in a header line.
const RESERVED_WORDS: [&str; 6] = [
    "nRows",
    "nColumns",
    "inDegrees",
    "endheader",
    "DataType",
    "version",
];

impl StoTable {
    /// An empty table with these labels.
    pub fn new(name: impl Into<String>, in_degrees: Option<bool>, labels: Vec<String>) -> Self {
        let columns = vec![Vec::new(); labels.len()];
        StoTable {
            name: name.into(),
            in_degrees,
            metadata: Vec::new(),
            comments: Vec::new(),
            labels,
            time: Vec::new(),
            columns,
        }
    }

    /// Appends a row.
    ///
    /// # Panics
    /// If `values` does not have one value per label.
    pub fn push_row(&mut self, time: f64, values: &[f64]) {
        assert_eq!(values.len(), self.labels.len(), "one value per label");
        self.time.push(time);
        for (c, &v) in self.columns.iter_mut().zip(values) {
            c.push(v);
        }
    }

    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.time.len()
    }

    /// The column with this label.
    pub fn column(&self, label: &str) -> Option<&[f64]> {
        self.labels
            .iter()
            .position(|l| l == label)
            .map(|i| self.columns[i].as_slice())
    }

    /// The file text (legacy version-1 header; see the module documentation).
    pub fn to_sto_string(&self) -> Result<String, StoWriteError> {
        self.check_writable()?;
        let mut s = String::with_capacity(64 + self.rows() * (self.labels.len() + 1) * 20);
        s.push_str(&self.name);
        s.push('\n');
        s.push_str("version=1\n");
        s.push_str(&format!("nRows={}\n", self.rows()));
        s.push_str(&format!("nColumns={}\n", self.labels.len() + 1));
        if let Some(d) = self.in_degrees {
            s.push_str(if d {
                "inDegrees=yes\n"
            } else {
                "inDegrees=no\n"
            });
        }
        for (k, v) in &self.metadata {
            s.push_str(&format!("{k}={v}\n"));
        }
        for c in &self.comments {
            s.push_str(c);
            s.push('\n');
        }
        s.push_str("endheader\ntime");
        for l in &self.labels {
            s.push('\t');
            s.push_str(l);
        }
        s.push('\n');
        for (i, &t) in self.time.iter().enumerate() {
            s.push_str(&format_number(t));
            for c in &self.columns {
                s.push('\t');
                s.push_str(&format_number(c[i]));
            }
            s.push('\n');
        }
        Ok(s)
    }

    fn check_writable(&self) -> Result<(), StoWriteError> {
        if self.name.contains('=') || self.name.contains(['\n', '\r']) || self.name == "endheader" {
            return Err(StoWriteError::BadName(self.name.clone()));
        }
        for c in &self.comments {
            if c.contains(['=', '\n', '\r'])
                || RESERVED_WORDS.iter().any(|w| c.contains(w))
                || c.trim().is_empty()
            {
                return Err(StoWriteError::BadComment(c.clone()));
            }
        }
        for (k, v) in &self.metadata {
            let reserved = RESERVED_WORDS.iter().any(|w| k == w) || k == "header";
            if k.is_empty()
                || v.is_empty()
                || reserved
                || k.contains(['=', ' ', '\t', '\n', '\r'])
                || v.contains(['\n', '\r'])
            {
                return Err(StoWriteError::BadMetadata {
                    key: k.clone(),
                    value: v.clone(),
                });
            }
        }
        if self.labels.len() != self.columns.len() {
            return Err(StoWriteError::LabelCount {
                labels: self.labels.len(),
                columns: self.columns.len(),
            });
        }
        for (i, l) in self.labels.iter().enumerate() {
            if l.is_empty() || l.chars().any(char::is_whitespace) || l.eq_ignore_ascii_case("time")
            {
                return Err(StoWriteError::BadLabel(l.clone()));
            }
            if self.labels[..i].contains(l) {
                return Err(StoWriteError::DuplicateLabel(l.clone()));
            }
        }
        for (l, c) in self.labels.iter().zip(&self.columns) {
            if c.len() != self.time.len() {
                return Err(StoWriteError::ColumnLength {
                    label: l.clone(),
                    expected: self.time.len(),
                    found: c.len(),
                });
            }
        }
        for (row, &t) in self.time.iter().enumerate() {
            if !t.is_finite() {
                return Err(StoWriteError::NonFinite {
                    label: "time".into(),
                    row,
                    time: t,
                    value: t,
                });
            }
            if row > 0 && t <= self.time[row - 1] {
                return Err(StoWriteError::TimeNotIncreasing { row, value: t });
            }
            for (l, c) in self.labels.iter().zip(&self.columns) {
                if !c[row].is_finite() {
                    return Err(StoWriteError::NonFinite {
                        label: l.clone(),
                        row,
                        time: t,
                        value: c[row],
                    });
                }
            }
        }
        Ok(())
    }

    /// Parses a motion or storage file's text.
    pub fn parse(text: &str) -> Result<StoTable, StoError> {
        Self::parse_with_layout(text).map(|(t, _)| t)
    }

    /// Parses a motion or storage file's text, also returning where its parts are, within the
    /// limits of a motion ([`StoLimits::MOTION`]).
    pub fn parse_with_layout(text: &str) -> Result<(StoTable, Layout), StoError> {
        Self::parse_limited(text, &StoLimits::MOTION)
    }

    /// Parses a file's text within `limits` (rows, columns); the time steps must lie in
    /// [`TIME_STEP_RANGE_S`].
    pub fn parse_limited(text: &str, limits: &StoLimits) -> Result<(StoTable, Layout), StoError> {
        let lines: Vec<&str> = text
            .split('\n')
            .map(|l| l.strip_suffix('\r').unwrap_or(l))
            .collect();
        // `split` yields one empty piece after a final newline; it is not a line.
        let n_lines = if text.ends_with('\n') {
            lines.len() - 1
        } else {
            lines.len()
        };
        if text.trim().is_empty() {
            return Err(err(1, None, StoErrorKind::Empty));
        }
        let err_at = |line: usize, kind| err(line, None, kind);

        // Header.
        let mut table = StoTable::default();
        let mut version: Option<(usize, String)> = None;
        let mut n_rows: Option<(usize, usize)> = None;
        let mut n_columns: Option<(usize, usize)> = None;
        let mut data_type = false;
        let mut endheader = None;
        let mut first = true;
        for (i, &line) in lines[..n_lines].iter().enumerate() {
            let no = i + 1;
            if line.trim() == "endheader" {
                endheader = Some(no);
                break;
            }
            if first && !line.contains('=') {
                table.name = line.to_string();
                first = false;
                continue;
            }
            first = false;
            match line.split_once('=') {
                Some((k, v)) if !k.trim().is_empty() && !v.is_empty() => {
                    let (key, value) = (k.trim(), v.trim());
                    match key {
                        "version" => version = Some((no, value.to_string())),
                        "nRows" => n_rows = Some((no, count("nRows", value, no)?)),
                        "nColumns" => n_columns = Some((no, count("nColumns", value, no)?)),
                        "inDegrees" => {
                            table.in_degrees = Some(match value {
                                "yes" | "Yes" | "YES" => true,
                                "no" | "No" | "NO" => false,
                                _ => {
                                    return Err(err_at(
                                        no,
                                        StoErrorKind::BadInDegrees(value.to_string()),
                                    ))
                                }
                            })
                        }
                        "DataType" => {
                            if value != "double" {
                                return Err(err_at(
                                    no,
                                    StoErrorKind::UnsupportedDataType(value.to_string()),
                                ));
                            }
                            data_type = true;
                        }
                        _ => table.metadata.push((k.to_string(), v.to_string())),
                    }
                }
                _ => table.comments.push(line.to_string()),
            }
        }
        let endheader_line =
            endheader.ok_or_else(|| err_at(n_lines.max(1), StoErrorKind::MissingEndheader))?;
        // OpenSim 4's TimeSeriesTable writes version=2 or 3 with DataType and no counts; a header
        // with version 0/1 or none is the legacy Storage header, which must carry both counts.
        let legacy = match &version {
            Some((_, v)) => v.parse::<u32>().map_or(!data_type, |v| v <= 1),
            None => !data_type,
        };
        if legacy {
            let format = "version-1 (legacy)";
            if n_rows.is_none() {
                return Err(err_at(
                    endheader_line,
                    StoErrorKind::MissingCount {
                        format,
                        key: "nRows",
                    },
                ));
            }
            if n_columns.is_none() {
                return Err(err_at(
                    endheader_line,
                    StoErrorKind::MissingCount {
                        format,
                        key: "nColumns",
                    },
                ));
            }
        }

        // Labels.
        let labels_line = endheader_line + 1;
        let label_text = lines
            .get(labels_line - 1)
            .filter(|_| labels_line <= n_lines)
            .filter(|l| !l.trim().is_empty())
            .ok_or_else(|| err_at(labels_line, StoErrorKind::MissingLabels))?;
        let labels: Vec<&str> = label_text.split_whitespace().collect();
        if labels.len() > limits.max_columns {
            return Err(err_at(
                labels_line,
                StoErrorKind::TooManyColumns {
                    found: labels.len(),
                    max: limits.max_columns,
                },
            ));
        }
        if !labels[0].eq_ignore_ascii_case("time") {
            return Err(err(
                labels_line,
                Some((1, labels[0].to_string())),
                StoErrorKind::BadTimeLabel(labels[0].to_string()),
            ));
        }
        for (i, l) in labels.iter().enumerate() {
            if labels[..i].contains(l) {
                return Err(err(
                    labels_line,
                    Some((i + 1, l.to_string())),
                    StoErrorKind::DuplicateLabel(l.to_string()),
                ));
            }
        }
        if let Some((no, nc)) = n_columns {
            if nc != labels.len() {
                return Err(err_at(
                    no,
                    StoErrorKind::ColumnCountMismatch {
                        header: nc,
                        found: labels.len(),
                    },
                ));
            }
        }
        table.labels = labels[1..].iter().map(|s| s.to_string()).collect();
        table.columns = vec![Vec::new(); table.labels.len()];

        // Data rows, up to trailing blank lines.
        let first_row_line = labels_line + 1;
        let mut last = n_lines;
        while last >= first_row_line && lines[last - 1].trim().is_empty() {
            last -= 1;
        }
        let label_of = |c: usize| labels[c].to_string();
        if last + 1 > first_row_line && last + 1 - first_row_line > limits.max_rows {
            return Err(err_at(
                first_row_line + limits.max_rows,
                StoErrorKind::TooManyRows {
                    max: limits.max_rows,
                },
            ));
        }
        for no in first_row_line..=last {
            let line = lines[no - 1];
            if line.trim().is_empty() {
                return Err(err_at(no, StoErrorKind::BlankLineInData));
            }
            let fields: Vec<&str> = line.split_whitespace().collect();
            if fields.len() != labels.len() {
                return Err(err_at(
                    no,
                    StoErrorKind::RowLength {
                        expected: labels.len(),
                        found: fields.len(),
                    },
                ));
            }
            for (c, f) in fields.iter().enumerate() {
                let v: f64 = f.parse().map_err(|_| {
                    err(
                        no,
                        Some((c + 1, label_of(c))),
                        StoErrorKind::NotANumber(f.to_string()),
                    )
                })?;
                if !v.is_finite() {
                    return Err(err(
                        no,
                        Some((c + 1, label_of(c))),
                        StoErrorKind::NotFinite(f.to_string()),
                    ));
                }
                if c == 0 {
                    if let Some(&previous) = table.time.last() {
                        if v <= previous {
                            return Err(err(
                                no,
                                Some((1, label_of(0))),
                                StoErrorKind::TimeNotIncreasing { previous, value: v },
                            ));
                        }
                        let step = v - previous;
                        if !(TIME_STEP_RANGE_S.0..=TIME_STEP_RANGE_S.1).contains(&step) {
                            return Err(err(
                                no,
                                Some((1, label_of(0))),
                                StoErrorKind::TimeStep { previous, step },
                            ));
                        }
                    }
                    table.time.push(v);
                } else {
                    table.columns[c - 1].push(v);
                }
            }
        }
        if let Some((no, nr)) = n_rows {
            if nr != table.time.len() {
                return Err(err_at(
                    no,
                    StoErrorKind::RowCountMismatch {
                        header: nr,
                        found: table.time.len(),
                    },
                ));
            }
        }
        Ok((
            table,
            Layout {
                endheader_line,
                labels_line,
                first_row_line,
            },
        ))
    }
}

fn err(line: usize, column: Option<(usize, String)>, kind: StoErrorKind) -> StoError {
    StoError { line, column, kind }
}

fn count(key: &'static str, value: &str, line: usize) -> Result<usize, StoError> {
    value.parse::<usize>().map_err(|_| {
        err(
            line,
            None,
            StoErrorKind::BadCount {
                key,
                value: value.to_string(),
            },
        )
    })
}

/// A number as written: the shortest decimal that reads back to the same `f64`, in exponent form
/// outside 1e-5 ≤ |v| < 1e16 (so no value turns into a long run of zeros).
pub fn format_number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> StoTable {
        let mut t = StoTable::new(
            "Coordinates",
            Some(true),
            vec!["hip_flexion_r".into(), "knee_angle_r".into()],
        );
        t.comments.push("Angles in degrees, sitstand test".into());
        t.metadata.push(("source".into(), "sitstand".into()));
        t.push_row(0.0, &[120.123_456_789_012_35, -109.5]);
        t.push_row(0.01, &[1e-7, -0.0]);
        t.push_row(0.02, &[std::f64::consts::PI, 1.0 / 3.0]);
        t
    }

    #[test]
    fn writes_the_legacy_header_exactly() {
        let s = sample().to_sto_string().unwrap();
        let head: Vec<&str> = s.lines().take(9).collect();
        assert_eq!(
            head,
            [
                "Coordinates",
                "version=1",
                "nRows=3",
                "nColumns=3",
                "inDegrees=yes",
                "source=sitstand",
                "Angles in degrees, sitstand test",
                "endheader",
                "time\thip_flexion_r\tknee_angle_r",
            ]
        );
        assert!(s.lines().skip(8).all(|l| !l.contains(' ')), "tabs only");
        assert!(s.ends_with('\n') && !s.contains('\r'));
    }

    #[test]
    fn round_trip_is_identical_bit_for_bit() {
        let t = sample();
        let back = StoTable::parse(&t.to_sto_string().unwrap()).unwrap();
        assert_eq!(back, t);
        for (a, b) in back
            .columns
            .iter()
            .flatten()
            .zip(t.columns.iter().flatten())
        {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }

    proptest::proptest! {
        /// Any finite values, any magnitudes, read back bit for bit (at any time step the reader
        /// accepts: TIME_STEP_RANGE_S).
        #[test]
        fn any_finite_table_round_trips(
            rows in proptest::collection::vec(
                (2e-6f64..1.0, proptest::collection::vec(proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO, 3)),
                0..20,
            ),
            degrees in proptest::option::of(proptest::bool::ANY),
        ) {
            let mut t = StoTable::new("Round trip", degrees, vec!["a".into(), "b_moment".into(), "c".into()]);
            let mut time = -1.0;
            for (dt, values) in &rows {
                time += dt;
                t.push_row(time, values);
            }
            let text = t.to_sto_string().unwrap();
            let back = StoTable::parse(&text).unwrap();
            proptest::prop_assert_eq!(back.to_sto_string().unwrap(), text);
            for (a, b) in back.columns.iter().flatten().zip(t.columns.iter().flatten()) {
                proptest::prop_assert_eq!(a.to_bits(), b.to_bits());
            }
            proptest::prop_assert_eq!(back, t);
        }
    }

    #[test]
    fn at_least_ten_significant_digits_survive() {
        let v = 0.123_456_789_012_345_6_f64;
        let s = format_number(v);
        assert!(s.len() >= 12, "{s}");
        assert_eq!(s.parse::<f64>().unwrap(), v);
        assert_eq!(format_number(1.5e-9), "1.5e-9");
        assert_eq!(format_number(2.0), "2");
    }

    #[test]
    fn refuses_nan_and_bad_labels_at_write_time() {
        let mut t = sample();
        t.columns[1][2] = f64::NAN;
        assert!(matches!(
            t.to_sto_string(),
            Err(StoWriteError::NonFinite { row: 2, .. })
        ));
        let mut t = sample();
        t.labels[0] = "hip flexion".into();
        assert!(matches!(t.to_sto_string(), Err(StoWriteError::BadLabel(_))));
        let mut t = sample();
        t.comments.push("a=b".into());
        assert!(matches!(
            t.to_sto_string(),
            Err(StoWriteError::BadComment(_))
        ));
        let mut t = sample();
        t.time[2] = 0.01;
        assert!(matches!(
            t.to_sto_string(),
            Err(StoWriteError::TimeNotIncreasing { row: 2, .. })
        ));
    }

    #[test]
    fn reads_opensim4_headers_and_space_padded_storage_rows() {
        let new = "inDegrees=yes\nDataType=double\nversion=3\nOpenSimVersion=4.6-2026\nendheader\ntime\ta\tb\n0\t0\t0\n0.1\t1\t3.141592653589793\n";
        let t = StoTable::parse(new).unwrap();
        assert_eq!(t.in_degrees, Some(true));
        assert_eq!(t.labels, ["a", "b"]);
        assert_eq!(t.column("b").unwrap()[1], std::f64::consts::PI);
        assert_eq!(
            t.metadata,
            [("OpenSimVersion".to_string(), "4.6-2026".to_string())]
        );
        let old = "Coordinates\r\nversion=1\r\nnRows=2\r\nnColumns=2\r\ninDegrees=no\r\nendheader\r\ntime\tq\r\n      0.00000000\t      1.00000000\r\n      0.10000000\t      2.00000000\r\n\r\n";
        let t = StoTable::parse(old).unwrap();
        assert_eq!(t.name, "Coordinates");
        assert_eq!(t.time, [0.0, 0.1]);
        assert_eq!(t.column("q").unwrap(), [1.0, 2.0]);
    }

    fn fails(text: &str) -> StoError {
        StoTable::parse(text).unwrap_err()
    }

    const HEAD: &str = "m\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\ntime\ta\tb\n";

    #[test]
    fn every_malformation_names_its_line_and_column() {
        let e = fails("m\nversion=1\nnColumns=3\nendheader\ntime\ta\tb\n0\t1\t2\n");
        assert_eq!(
            (e.line, &e.kind),
            (
                4,
                &StoErrorKind::MissingCount {
                    format: "version-1 (legacy)",
                    key: "nRows"
                }
            )
        );
        let e = fails("m\nversion=1\nnRows=1\nendheader\ntime\ta\tb\n0\t1\t2\n");
        assert!(matches!(
            e.kind,
            StoErrorKind::MissingCount {
                key: "nColumns",
                ..
            }
        ));
        let e = fails(&format!("{HEAD}0\t1\t2\n0.1\t1\tnan\n"));
        assert_eq!(e.line, 9);
        assert_eq!(e.column, Some((3, "b".to_string())));
        assert!(matches!(e.kind, StoErrorKind::NotFinite(_)));
        assert!(e.to_string().starts_with("line 9, column 3 (b): "), "{e}");
        let e = fails(&format!("{HEAD}0\t1\t2\n0.1\tx1\t2\n"));
        assert_eq!((e.line, e.column.clone()), (9, Some((2, "a".to_string()))));
        let e = fails(&format!("{HEAD}0.1\t1\t2\n0.1\t1\t2\n"));
        assert_eq!(
            (e.line, e.column.clone()),
            (9, Some((1, "time".to_string())))
        );
        assert!(matches!(e.kind, StoErrorKind::TimeNotIncreasing { .. }));
        let e = fails(&format!("{HEAD}0\t1\t2\n0.1\t1\n"));
        assert_eq!(e.line, 9);
        assert!(matches!(
            e.kind,
            StoErrorKind::RowLength {
                expected: 3,
                found: 2
            }
        ));
        let e = fails(&format!("{HEAD}0\t1\t2\n"));
        assert_eq!(e.line, 3);
        assert!(matches!(
            e.kind,
            StoErrorKind::RowCountMismatch {
                header: 2,
                found: 1
            }
        ));
        let e = fails("m\nversion=1\nnRows=0\nnColumns=4\nendheader\ntime\ta\tb\n");
        assert_eq!(e.line, 4);
        let e = fails("m\nversion=1\nnRows=0\nnColumns=3\nendheader\nt\ta\tb\n");
        assert_eq!((e.line, e.column.clone()), (6, Some((1, "t".to_string()))));
        let e = fails("m\nversion=1\nnRows=0\nnColumns=3\nendheader\ntime\ta\ta\n");
        assert_eq!((e.line, e.column.clone()), (6, Some((3, "a".to_string()))));
        let e = fails("m\nversion=1\nnRows=0\nnColumns=3\n");
        assert_eq!(e.kind, StoErrorKind::MissingEndheader);
        let e = fails(&format!("{HEAD}0\t1\t2\n\n0.1\t1\t2\n"));
        assert_eq!((e.line, &e.kind), (9, &StoErrorKind::BlankLineInData));
        let e = fails("m\nnRows=x\nnColumns=3\nendheader\ntime\ta\tb\n");
        assert_eq!(e.line, 2);
        let e = fails("DataType=Vec3\nversion=3\nendheader\ntime\tm\n");
        assert!(matches!(e.kind, StoErrorKind::UnsupportedDataType(_)));
        let e = fails("m\nversion=1\nnRows=0\nnColumns=1\ninDegrees=maybe\nendheader\ntime\n");
        assert_eq!(e.line, 5);
        assert_eq!(fails("").kind, StoErrorKind::Empty);
    }

    #[test]
    fn layout_locates_rows() {
        let (_, layout) =
            StoTable::parse_with_layout(&format!("{HEAD}0\t1\t2\n0.1\t1\t2\n")).unwrap();
        assert_eq!(layout.endheader_line, 6);
        assert_eq!(layout.labels_line, 7);
        assert_eq!(layout.row_line(1), 9);
    }
}
