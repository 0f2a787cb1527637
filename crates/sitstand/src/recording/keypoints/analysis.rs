//! A video's keypoints through the recording analysis: the planar motion of [`super::planar`]
//! analysed as a motion of the legs set ([`crate::recording::analysis`]), under the keypoints'
//! low-pass filter, with each peak's spread under the measured keypoint noise and the
//! parameter interval widened by it (`docs/video.md`, "Uncertainty").

use rayon::prelude::*;

use super::planar::RiseNoise;
use super::{
    planar_motion, KeypointError, KeypointSeries, PlanarMotion, VideoOptions, VideoSummary,
};
use crate::body::BodyModel;
use crate::interop::sto::{Layout, StoTable};
use crate::muscle::table::MuscleTable;
use crate::recording::analysis::{
    analyze_recording, AnalysisOptions, RecordingAnalysis, RecordingError, RecordingInput,
    RiseAnalysis,
};
use crate::recording::Person;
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
pub fn video_person(person: &Person, cutoff_hz: f64) -> Person {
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

/// Why a keypoint series cannot be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KeypointAnalysisError {
    #[error(transparent)]
    Keypoints(#[from] KeypointError),
    #[error(transparent)]
    Recording(#[from] RecordingError),
}

/// The recording analysis of a keypoint series for `person`: the planar motion
/// ([`planar_motion`]), the analysis of [`crate::recording::analysis`] under the video's filter
/// ([`video_person`]) and, with `noise`, each peak's spread under the measured keypoint noise
/// ([`NOISE_TRIALS`] re-analyses), the intervals widened by it. Returns the person as analysed.
pub fn keypoint_analysis(
    person: &Person,
    table: &MuscleTable,
    series: &KeypointSeries,
    options: &AnalysisOptions,
    video: &VideoOptions,
    noise: bool,
) -> Result<(RecordingAnalysis, VideoSummary, Person), KeypointAnalysisError> {
    let scenario = &person.scenario;
    let body = BodyModel::from_scenario(scenario);
    let planar = planar_motion(
        series,
        &body,
        video,
        scenario.analyze.lowpass_cutoff_hz,
        scenario.analyze.filter_order,
        (options.from_s, options.to_s),
    )?;
    let person = video_person(person, planar.summary.lowpass_cutoff_hz);
    let run = |motion: &StoTable, o: &AnalysisOptions| {
        analyze_recording(
            &person,
            table,
            &RecordingInput {
                motion,
                motion_layout: &LAYOUT,
                grf: None,
            },
            o,
        )
    };
    let mut analysis = run(&planar.table, options)?;
    let mut summary = planar.summary.clone();
    if noise {
        summary.rise_noise = rise_noise(&planar, &analysis, |t| {
            run(
                t,
                &AnalysisOptions {
                    trials: 0,
                    paper_map: false,
                    ..options.clone()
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
        // The same rise in each re-analysis: the nearest seat-off, within 0.5 s.
        let apart = |o: &&RiseAnalysis| (o.phase.seat_off_s - rise.phase.seat_off_s).abs();
        let matched: Vec<&RiseAnalysis> = reruns
            .iter()
            .flatten()
            .filter_map(|r| {
                r.rises
                    .iter()
                    .filter(|o| apart(o) < 0.5)
                    .min_by(|a, b| apart(a).total_cmp(&apart(b)))
            })
            .collect();
        let seat_offs: Vec<f64> = matched.iter().map(|o| o.phase.seat_off_s).collect();
        for leg in &rise.legs {
            let peaks: Vec<f64> = matched
                .iter()
                .filter_map(|o| {
                    o.legs
                        .iter()
                        .find(|l| l.side == leg.side)
                        .and_then(|l| l.after_seat_off.peak_hjcf_n)
                })
                .collect();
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
