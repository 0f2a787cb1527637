//! `analyze_keypoints`: a video's 2-D keypoints through the recording analysis — the side nearer
//! the camera as the legs set's joint angles ([`crate::recording::keypoints`]), then rises,
//! seat-off, moments, muscles, hip contact force and the paper's map as for a motion file, with
//! the interval of each peak widened by the keypoints' measured noise (`docs/video.md`).

use rayon::prelude::*;

use super::motion::{recording_trials, results, RecordingRequest, RiseWindow};
use super::{Error, RecordingOptions, RecordingResults, RecordingSource, Subject};
use crate::body::BodyModel;
use crate::interop::sto::{Layout, StoTable};
use crate::recording::analysis::{analyze_recording, AnalysisOptions, RecordingInput};
use crate::recording::keypoints::planar::RiseNoise;
use crate::recording::keypoints::{
    planar_motion, KeypointSeries, PlanarMotion, VideoOptions, VideoSummary,
};
use crate::recording::Person;
use crate::recording::RecordingAnalysis;
use crate::study::stats::MeanSd;

/// Re-analyses with the measured keypoint noise added, for each peak's noise spread.
pub const NOISE_TRIALS: u32 = 8;

/// z of the 5th and 95th percentiles of a normal distribution.
const Z95: f64 = 1.6449;

/// The motion table's rows have no lines of a file: row i is "line" i + 1 in messages.
const LAYOUT: Layout = Layout {
    endheader_line: 0,
    labels_line: 0,
    first_row_line: 1,
};

/// The person analysed for a video: the subject's, with the keypoints' low-pass filter and the
/// legs set's default columns (a scenario's column overrides are for motion files).
fn video_person(person: &Person, cutoff_hz: f64) -> Person {
    let mut p = person.clone();
    let defaults = crate::config::Scenario::paper_default().analyze;
    let a = &mut p.scenario.analyze;
    a.lowpass_cutoff_hz = cutoff_hz;
    a.hip_flexion_column = defaults.hip_flexion_column;
    a.knee_flexion_column = defaults.knee_flexion_column;
    a.ankle_dorsiflexion_column = defaults.ankle_dorsiflexion_column;
    a.hip_flexion_sign = defaults.hip_flexion_sign;
    a.knee_flexion_sign = defaults.knee_flexion_sign;
    a.ankle_dorsiflexion_sign = defaults.ankle_dorsiflexion_sign;
    a.coordinate_set = defaults.coordinate_set;
    p
}

fn file_error(name: &str, message: String) -> Error {
    Error::File {
        what: "keypoints",
        file: name.to_string(),
        message,
    }
}

/// Analyses a keypoint series for `subject` (`name`: how the recording is shown). Only the side
/// nearer the camera is analysed (or `options.video.side`); the results' `video` says what was
/// read and how well. Errors name the keypoints (`name`) and the frame or time span.
///
/// ```
/// use sitstand::api::{self, PersonRequest, RecordingOptions, Scenario};
/// use sitstand::recording::keypoints::KeypointSeries;
///
/// let subject = api::subject(&Scenario::paper_default(), &PersonRequest::default())?;
/// // No person in view: a clear error, not a panic.
/// let empty = KeypointSeries::from_json(
///     r#"{"format":"sitstand-keypoints","version":1,"frames":[{"time_s":0,"points":[null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null,null]}]}"#,
/// ).unwrap();
/// let e = api::analyze_keypoints(&subject, "phone", &empty, &RecordingOptions::default()).unwrap_err();
/// assert!(e.to_string().contains("no person"), "{e}");
/// # Ok::<(), api::Error>(())
/// ```
pub fn analyze_keypoints(
    subject: &Subject,
    name: &str,
    series: &KeypointSeries,
    options: &RecordingOptions,
) -> Result<RecordingResults, Error> {
    let source = RecordingSource {
        name: name.to_string(),
        motion_file: name.to_string(),
        grf_file: None,
        table_name: format!("keypoints ({})", series.model),
        in_degrees: Some(true),
    };
    analyze_series(subject, series, options, source)
}

/// [`super::analyze_motion`] of a keypoint file.
pub(super) fn analyze_keypoint_file(
    subject: &Subject,
    recording: &RecordingRequest,
    options: &RecordingOptions,
) -> Result<RecordingResults, Error> {
    let series = read_series(recording, &options.video)?;
    let source = RecordingSource {
        name: recording.name.clone(),
        motion_file: recording.motion.name.clone(),
        grf_file: None,
        table_name: format!("keypoints ({})", series.model),
        in_degrees: Some(true),
    };
    analyze_series(subject, &series, options, source)
}

fn analyze_series(
    subject: &Subject,
    series: &KeypointSeries,
    options: &RecordingOptions,
    source: RecordingSource,
) -> Result<RecordingResults, Error> {
    let scenario = &subject.person.scenario;
    let trials = recording_trials(scenario, options)?;
    RiseWindow {
        from_s: options.from_s,
        to_s: options.to_s,
    }
    .check()?;
    let analysis_options = AnalysisOptions {
        objective: options.objective,
        trials,
        from_s: options.from_s,
        to_s: options.to_s,
        paper_map: options.paper_map,
        plates: Vec::new(),
    };
    let (analysis, summary, person) = keypoint_analysis(
        subject,
        series,
        &source.motion_file,
        &analysis_options,
        &options.video,
        true,
    )?;
    Ok(results(subject, &person, source, analysis, Some(summary)))
}

/// The recording analysis of a keypoint series: the planar motion, the analysis under the
/// video's filter and, with `noise`, each peak's spread under the measured keypoint noise
/// (the intervals widened by it). Returns the person as analysed.
pub(super) fn keypoint_analysis(
    subject: &Subject,
    series: &KeypointSeries,
    file: &str,
    analysis_options: &AnalysisOptions,
    video: &VideoOptions,
    noise: bool,
) -> Result<(RecordingAnalysis, VideoSummary, Person), Error> {
    let scenario = &subject.person.scenario;
    if let Some(c) = video
        .lowpass_cutoff_hz
        .filter(|c| !(c.is_finite() && *c > 0.0))
    {
        return Err(Error::OutOfRange {
            argument: "lowpass_cutoff_hz",
            value: c.to_string(),
            allowed: "(0, half the frame rate)".into(),
        });
    }
    let body = BodyModel::from_scenario(scenario);
    let planar = planar_motion(
        series,
        &body,
        video,
        scenario.analyze.lowpass_cutoff_hz,
        scenario.analyze.filter_order,
        (analysis_options.from_s, analysis_options.to_s),
    )
    .map_err(|e| file_error(file, e.to_string()))?;
    let person = video_person(&subject.person, planar.summary.lowpass_cutoff_hz);
    let run = |table: &StoTable, o: &AnalysisOptions| {
        analyze_recording(
            &person,
            &subject.table,
            &RecordingInput {
                motion: table,
                motion_layout: &LAYOUT,
                grf: None,
            },
            o,
        )
    };
    let mut analysis =
        run(&planar.table, analysis_options).map_err(|e| file_error(file, e.to_string()))?;
    let mut summary = planar.summary.clone();
    if noise {
        summary.rise_noise = rise_noise(&planar, &analysis, |t| {
            run(
                t,
                &AnalysisOptions {
                    trials: 0,
                    paper_map: false,
                    ..analysis_options.clone()
                },
            )
            .ok()
        });
        widen_intervals(&mut analysis, &mut summary.rise_noise);
    }
    for w in &summary.warnings {
        analysis.warnings.push(format!("video: {w}"));
    }
    Ok((analysis, summary, person))
}

/// A keypoint recording's text read as a series (OpenPose frames at `video.frame_rate_hz`).
pub(super) fn read_series(
    recording: &RecordingRequest,
    video: &VideoOptions,
) -> Result<KeypointSeries, Error> {
    if let Some(g) = &recording.grf {
        return Err(Error::Argument {
            argument: "grf",
            message: format!(
                "'{}' is a video's keypoints; force plates are not combined with keypoints (the feet's place on them is not known)",
                g.name
            ),
        });
    }
    crate::recording::keypoints::readers::read(&recording.motion.text, video.frame_rate_hz)
        .map_err(|e| file_error(&recording.motion.name, e.to_string()))
}

/// Each rise's peak contact force and seat-off over [`NOISE_TRIALS`] re-analyses with the
/// measured noise added (rises matched by the nearest seat-off within 0.5 s).
fn rise_noise(
    planar: &PlanarMotion,
    analysis: &RecordingAnalysis,
    run: impl Fn(&StoTable) -> Option<RecordingAnalysis> + Sync,
) -> Vec<RiseNoise> {
    let reruns: Vec<Option<RecordingAnalysis>> = (0..NOISE_TRIALS)
        .into_par_iter()
        .map(|k| run(&planar.with_noise(u64::from(k))))
        .collect();
    let mut out = Vec::new();
    for rise in &analysis.rises {
        for leg in &rise.legs {
            let mut peaks = Vec::new();
            let mut seat_offs = Vec::new();
            for r in reruns.iter().flatten() {
                let Some(other) = r
                    .rises
                    .iter()
                    .filter(|o| (o.phase.seat_off_s - rise.phase.seat_off_s).abs() < 0.5)
                    .min_by(|a, b| {
                        (a.phase.seat_off_s - rise.phase.seat_off_s)
                            .abs()
                            .total_cmp(&(b.phase.seat_off_s - rise.phase.seat_off_s).abs())
                    })
                else {
                    continue;
                };
                seat_offs.push(other.phase.seat_off_s);
                if let Some(p) = other
                    .legs
                    .iter()
                    .find(|l| l.side == leg.side)
                    .and_then(|l| l.after_seat_off.peak_hjcf_n)
                {
                    peaks.push(p);
                }
            }
            out.push(RiseNoise {
                rise: rise.index,
                side: leg.side,
                trials: NOISE_TRIALS,
                solved: peaks.len() as u32,
                peak_hjcf_sd_n: MeanSd::of(peaks.iter().copied())
                    .filter(|m| m.n >= 2)
                    .map(|m| m.sd),
                seat_off_sd_s: MeanSd::of(seat_offs.iter().copied())
                    .filter(|m| m.n >= 2)
                    .map(|m| m.sd),
                parameter_p05_p95_n: None,
            });
        }
    }
    out
}

/// The parameter interval of each peak widened by the noise in quadrature: p05 and p95 move
/// away from the median to √(d² + (1.645 σ)²), the extremes at least as far.
fn widen_intervals(analysis: &mut RecordingAnalysis, noise: &mut [RiseNoise]) {
    for n in noise.iter_mut() {
        let Some(leg) = analysis
            .rises
            .iter_mut()
            .find(|r| r.index == n.rise)
            .and_then(|r| r.legs.iter_mut().find(|l| l.side == n.side))
        else {
            continue;
        };
        let (Some(sd), Some(interval)) = (n.peak_hjcf_sd_n, leg.interval.as_mut()) else {
            continue;
        };
        if let Some(s) = interval.peak_hjcf_n.as_mut() {
            n.parameter_p05_p95_n = Some([s.p05, s.p95]);
            let spread = Z95 * sd;
            s.p05 = s.median - (s.median - s.p05).hypot(spread);
            s.p95 = s.median + (s.p95 - s.median).hypot(spread);
            s.min = s.min.min(s.p05);
            s.max = s.max.max(s.p95);
        }
    }
}
