//! One recording analysed: coordinates mapped, segments oriented, rises found, each rise solved
//! per leg (inverse dynamics, static optimisation, contact force, its interval), checked (foot
//! flat, out-of-plane angles), compared with the measured ground reaction when there is one,
//! and put back on the paper's map.

use serde::Serialize;

use super::bottom_up::{bottom_up, Residual, ResidualSummary};
use super::coordinates::{mapping, HatFamily, Mapping, MappingError, Side};
use super::paper_map::{synthetic_twin, SyntheticTwin};
use super::person::Person;
use super::phases::{given_rise, kinematic_rises, seat_off_from_share, NoRise, Rise};
use super::segments::{kinematics, Kinematics, LegKinematics, ReadSettings};
use crate::body::kinematics::pose;
use crate::body::BodyModel;
use crate::config::{FilterPadding, Objective};
use crate::contact::HipContactModel;
use crate::interop::filter::{LowPass, Padding};
use crate::interop::grf::{ground_reactions, GrfError, GroundReactions, PlateSide};
use crate::interop::measured::MotionError;
use crate::interop::sto::{Layout, StoTable};
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;
use crate::optim::StaticOptimiser;
use crate::sensitivity::sampling::trial;
use crate::study::detail::{detail_from_states, MovementDetail};
use crate::study::prepare::{prepare_frame, PreparedFrame};
use crate::study::solve::{solve_frame, OutcomeAccumulator};
use crate::study::stats::Spread;

/// Foot pitch beyond which a warning is given (deg): its median over a rise, or its range.
pub const FOOT_WARN_DEG: f64 = 5.0;
/// … and beyond which the rise is refused: the planar model's flat foot does not hold (deg).
pub const FOOT_REFUSE_DEG: f64 = 20.0;
/// Out-of-plane angle beyond which a warning is given (deg).
pub const OUT_OF_PLANE_WARN_DEG: f64 = 15.0;

/// A motion (and optionally its ground reaction) to analyse.
#[derive(Debug, Clone, Copy)]
pub struct RecordingInput<'a> {
    pub motion: &'a StoTable,
    pub motion_layout: &'a Layout,
    pub grf: Option<(&'a StoTable, &'a Layout)>,
}

/// How to analyse.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisOptions {
    pub objective: Objective,
    /// Random parameter sets for the interval of each rise's peak contact force (0 = none).
    pub trials: u32,
    /// `--from-s`/`--to-s`: one rise between these times instead of detection.
    pub from_s: Option<f64>,
    pub to_s: Option<f64>,
    /// Put each rise on the paper's map (synthetic movements of the same body and seat).
    pub paper_map: bool,
}

/// Why a recording cannot be analysed. [`RecordingError::in_force_file`] tells which file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordingError {
    #[error("line {line}: {source}")]
    Columns { line: usize, source: MappingError },
    #[error("{0}")]
    Motion(MotionError),
    #[error("{0}")]
    Grf(GrfError),
    #[error("line {line}: {source}")]
    GrfSignal { line: usize, source: MotionError },
    #[error(
        "the force file covers {first_s} to {last_s} s; rise {rise} needs {from_s} to {to_s} s"
    )]
    GrfRange {
        rise: usize,
        first_s: f64,
        last_s: f64,
        from_s: f64,
        to_s: f64,
    },
    #[error("a force file needs the feet's place on the plates: this {set} recording has no pelvis_tx/pelvis_ty")]
    GrfUnplaced { set: &'static str },
    #[error("no rise found: the hip of the planar model rises by at most {:.3} m (a rise needs {} m with the hip moving up faster than {} m/s; peak upward speed {:.3} m/s). Give the rise with --from-s/--to-s, or check the knee sign (analyze.knee_flexion_sign)", .0.largest_hip_rise_m, super::phases::MIN_RISE_M, super::phases::RISE_SPEED_M_PER_S, .0.peak_hip_speed_m_per_s)]
    NoRise(NoRise),
    #[error("--from-s {from_s} / --to-s {to_s}: the window must lie within the recording ({first_s} to {last_s} s) and hold at least 6 frames")]
    Window {
        from_s: f64,
        to_s: f64,
        first_s: f64,
        last_s: f64,
    },
    #[error("rise {rise} ({seat_off_s:.2}–{end_s:.2} s), {side} foot far from flat: its pitch has median {median_deg:.1}° and range {range_deg:.1}° over the rise (refused beyond {FOOT_REFUSE_DEG}°: the planar model keeps the foot flat on the floor). Is the foot lifting, or the pelvis tilt or ankle angle offset?")]
    FootNotFlat {
        rise: usize,
        seat_off_s: f64,
        end_s: f64,
        side: &'static str,
        median_deg: f64,
        range_deg: f64,
    },
}

impl RecordingError {
    /// Whether the error is about the force file rather than the motion file.
    pub fn in_force_file(&self) -> bool {
        matches!(
            self,
            RecordingError::Grf(_)
                | RecordingError::GrfSignal { .. }
                | RecordingError::GrfRange { .. }
        )
    }
}

/// The foot's pitch over a rise (deg, toes up positive).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FootPitch {
    pub median_deg: f64,
    pub min_deg: f64,
    pub max_deg: f64,
}

/// The largest out-of-plane angle of a coordinate over a rise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutOfPlane {
    pub column: String,
    pub max_abs_deg: f64,
}

/// The measured seat-off posture of one leg, in the paper's terms.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasuredPosture {
    /// Hip joint centre behind the ankle (cm) and the HAT's lean (deg).
    pub hip_x_cm: f64,
    pub trunk_deg: f64,
    pub hip_height_m: f64,
    pub hip_flexion_deg: f64,
    pub knee_flexion_deg: f64,
    pub ankle_dorsiflexion_deg: f64,
}

/// Peak contact force over random parameter sets.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakInterval {
    pub trials: u32,
    pub solved_trials: u32,
    pub peak_hjcf_n: Option<Spread>,
}

/// Bottom-up inverse dynamics of one leg over a rise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegResidual {
    pub plate: String,
    /// The plate carried both feet: this leg took half its load.
    pub shared_plate: bool,
    /// The ankle's place in the lab (m), as used, and its spread over the rise (SD, m).
    pub ankle_in_lab_m: [f64; 2],
    pub ankle_in_lab_sd_m: [f64; 2],
    pub frames: Vec<Residual>,
    pub summary: ResidualSummary,
}

/// One leg over one rise.
#[derive(Debug, Clone, PartialEq)]
pub struct LegRise {
    pub side: Side,
    pub detail: MovementDetail,
    pub seat_off: MeasuredPosture,
    pub foot_pitch: Option<FootPitch>,
    pub interval: Option<PeakInterval>,
    pub residual: Option<LegResidual>,
    pub twin: Option<Result<SyntheticTwin, String>>,
}

/// Right minus left over their mean magnitude (%).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Asymmetry {
    pub peak_moments_percent: [Option<f64>; 3],
    pub peak_hjcf_percent: Option<f64>,
}

/// One rise.
#[derive(Debug, Clone, PartialEq)]
pub struct RiseAnalysis {
    /// 1-based.
    pub index: usize,
    pub phase: Rise,
    /// Frames from the previous rise's end (or the recording's start) up to seat-off, left out:
    /// the seat's reaction, which the model does not have, carries part of the body there.
    pub frames_before_seat_off: usize,
    pub legs: Vec<LegRise>,
    pub asymmetry: Option<Asymmetry>,
    pub out_of_plane: Vec<OutOfPlane>,
    pub warnings: Vec<String>,
}

/// A recording analysed.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingAnalysis {
    pub mapping: Mapping,
    pub settings: ReadSettings,
    pub kinematics: Kinematics,
    pub body: BodyModel,
    pub rises: Vec<RiseAnalysis>,
    /// The force file's plates (prefix, side, how the side was decided).
    pub plates: Vec<(String, PlateSide, &'static str)>,
    pub warnings: Vec<String>,
}

/// The low-pass filter of the scenario (`None` when off).
pub fn low_pass(person: &Person) -> Option<LowPass> {
    let c = &person.scenario.analyze;
    (c.lowpass_cutoff_hz > 0.0).then_some(LowPass {
        cutoff_hz: c.lowpass_cutoff_hz,
        order: c.filter_order,
        padding: match c.filter_padding {
            FilterPadding::Even => Padding::Even,
            FilterPadding::Odd => Padding::Odd,
        },
    })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The ground reaction resampled at the motion's times (NaN outside the force file).
struct Plates {
    /// Per plate: side, Fx, Fy, M about the lab origin, at every motion frame.
    loads: Vec<(PlateSide, String, Vec<[f64; 3]>)>,
    first_s: f64,
    last_s: f64,
}

fn resample(
    grf: &GroundReactions,
    layout: &Layout,
    filter: Option<&LowPass>,
    times: &[f64],
) -> Result<Plates, RecordingError> {
    let gt = &grf.time_s;
    let n = gt.len();
    let dt = if n > 1 {
        (gt[n - 1] - gt[0]) / (n - 1) as f64
    } else {
        0.0
    };
    let smooth = |x: &[f64]| -> Result<Vec<f64>, RecordingError> {
        match filter {
            Some(f) => crate::interop::filter::smooth_and_differentiate(x, dt, Some(f))
                .map(|d| d.value)
                .map_err(|e| RecordingError::GrfSignal {
                    line: layout.first_row_line,
                    source: MotionError::Filter {
                        line: layout.first_row_line,
                        source: e,
                    },
                }),
            None => Ok(x.to_vec()),
        }
    };
    let mut loads = Vec::new();
    for p in &grf.plates {
        let fx = smooth(&p.force_x_n)?;
        let fy = smooth(&p.force_y_n)?;
        let mz = smooth(&p.moment_z_nm)?;
        let at: Vec<[f64; 3]> = times
            .iter()
            .map(|&t| {
                if n == 0 || t < gt[0] - 1e-9 || t > gt[n - 1] + 1e-9 {
                    return [f64::NAN; 3];
                }
                let k = gt.partition_point(|&x| x <= t).clamp(1, n.max(2) - 1);
                let (t0, t1) = (gt[k - 1], gt[k.min(n - 1)]);
                let s = if t1 > t0 {
                    ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let l = |v: &[f64]| v[k - 1] + (v[k.min(n - 1)] - v[k - 1]) * s;
                [l(&fx), l(&fy), l(&mz)]
            })
            .collect();
        loads.push((p.side, p.prefix.clone(), at));
    }
    Ok(Plates {
        loads,
        first_s: gt.first().copied().unwrap_or(0.0),
        last_s: gt.last().copied().unwrap_or(0.0),
    })
}

/// The ankle's place in the lab at each frame of a leg: the legs set puts it at sitstand's own
/// (x = 0, ankle height), as its exported model does; a full-body set walks the model family's
/// (or `--model`'s) sagittal geometry down from `pelvis_tx/ty`.
fn ankle_in_lab(
    kin: &Kinematics,
    leg: &LegKinematics,
    person: &Person,
    family: Option<&HatFamily>,
    body: &BodyModel,
) -> Option<Vec<[f64; 2]>> {
    let Some(fam) = family else {
        return Some(vec![[0.0, body.foot.ankle_height_m]; leg.states.len()]);
    };
    let [px, py] = kin.pelvis_position_m.as_ref()?;
    let pelvis = kin.pelvis_lean_rad.as_ref()?;
    let (hip, knee, ankle) = match person.model() {
        Some(m) => (
            m.hip_in_pelvis_m.unwrap_or(fam.hip_in_pelvis_m),
            m.knee_from_hip_m,
            m.ankle_from_knee_m,
        ),
        None => {
            let len = |v: [f64; 2]| v[0].hypot(v[1]);
            let s = (body.thigh.length_m + body.shank.length_m)
                / (len(fam.knee_from_hip_m) + len(fam.ankle_from_knee_m));
            let sc = |v: [f64; 2]| [v[0] * s, v[1] * s];
            (
                sc(fam.hip_in_pelvis_m),
                sc(fam.knee_from_hip_m),
                sc(fam.ankle_from_knee_m),
            )
        }
    };
    // A body vector v turned by the body's counter-clockwise pitch ψ.
    let rot = |v: [f64; 2], psi: f64| {
        let (s, c) = psi.sin_cos();
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    };
    Some(
        leg.states
            .iter()
            .enumerate()
            .map(|(i, st)| {
                let q = st.angles;
                let (alpha, beta) = (q.knee() - q.ankle(), q.ankle());
                let h = rot(hip, -pelvis[i]);
                let k = rot(knee, alpha);
                let a = rot(ankle, -beta);
                [px[i] + h[0] + k[0] + a[0], py[i] + h[1] + k[1] + a[1]]
            })
            .collect(),
    )
}

/// Peak HJCF of the rise's frames under each random parameter set.
fn peak_interval(
    person: &Person,
    frames: &[PreparedFrame],
    objective: Objective,
    trials: u32,
) -> PeakInterval {
    let nominal = MuscleParameters::from_scenario(&person.scenario);
    let mut peaks = Vec::new();
    for t in 0..trials {
        let params = trial(&person.scenario, &nominal, t).1;
        let mut optimiser = StaticOptimiser::new(&person.scenario.optimisation, objective);
        let mut acc = OutcomeAccumulator::default();
        for (i, f) in frames.iter().enumerate() {
            let (sol, _, hjcf) = solve_frame(&params, &mut optimiser, f);
            if !acc.push(i, f.time_s, &sol, hjcf) {
                break;
            }
        }
        let o = acc.finish();
        if o.feasible {
            peaks.push(o.peak_hjcf_n);
        }
    }
    PeakInterval {
        trials,
        solved_trials: peaks.len() as u32,
        peak_hjcf_n: Spread::of(peaks),
    }
}

fn asymmetry(legs: &[LegRise]) -> Option<Asymmetry> {
    let (r, l) = match legs {
        [a, b] if a.side == Side::Right && b.side == Side::Left => (a, b),
        _ => return None,
    };
    let pct = |a: f64, b: f64| {
        let m = 0.5 * (a.abs() + b.abs());
        (m > 0.0).then(|| 100.0 * (a.abs() - b.abs()) / m)
    };
    let hj = |d: &MovementDetail| d.outcome.feasible.then_some(d.outcome.peak_hjcf_n);
    Some(Asymmetry {
        peak_moments_percent: [0, 1, 2]
            .map(|j| pct(r.detail.peak_moments_nm[j], l.detail.peak_moments_nm[j])),
        peak_hjcf_percent: match (hj(&r.detail), hj(&l.detail)) {
            (Some(a), Some(b)) => pct(a, b),
            _ => None,
        },
    })
}

/// Analyses one recording for `person`.
pub fn analyze_recording(
    person: &Person,
    table: &MuscleTable,
    input: &RecordingInput,
    options: &AnalysisOptions,
) -> Result<RecordingAnalysis, RecordingError> {
    let scenario = &person.scenario;
    let body = BodyModel::from_scenario(scenario);
    let contact = HipContactModel::from_scenario(scenario);
    let map = mapping(&input.motion.labels, &scenario.analyze).map_err(|source| {
        RecordingError::Columns {
            line: input.motion_layout.labels_line,
            source,
        }
    })?;
    let settings = ReadSettings {
        hat_reference: scenario.analyze.hat_reference,
        filter: low_pass(person),
    };
    let kin = kinematics(input.motion, input.motion_layout, &map, &settings, &body)
        .map_err(RecordingError::Motion)?;
    let n = kin.time_s.len();
    let time = &kin.time_s;
    let mut warnings = kin.warnings.clone();
    if person.source == super::person::BodySource::Scenario {
        warnings.push(format!(
            "no --height-m/--mass-kg or --model: the scenario's body ({} m, {} kg) is used",
            scenario.body.height_m, scenario.body.mass_kg
        ));
    }
    // Hip height, its rate and acceleration: the mean of the legs.
    let mean = |f: &dyn Fn(&LegKinematics) -> &Vec<f64>| -> Vec<f64> {
        (0..n)
            .map(|i| kin.legs.iter().map(|l| f(l)[i]).sum::<f64>() / kin.legs.len() as f64)
            .collect()
    };
    let y = mean(&|l| &l.hip_height_m);
    let v = mean(&|l| &l.hip_vertical_velocity_m_per_s);
    let a = mean(&|l| &l.hip_vertical_acceleration_m_per_s2);
    let mut rises = if options.from_s.is_some() || options.to_s.is_some() {
        let (from, to) = (
            options.from_s.unwrap_or(time[0]),
            options.to_s.unwrap_or(time[n - 1]),
        );
        let ok = from >= time[0] - 1e-9 && to <= time[n - 1] + 1e-9 && to > from;
        let r = ok.then(|| given_rise(time, &y, &v, from, to));
        let Some(r) = r.filter(|r| r.end_frame >= r.seat_off_frame + 5) else {
            return Err(RecordingError::Window {
                from_s: from,
                to_s: to,
                first_s: time[0],
                last_s: time[n - 1],
            });
        };
        vec![r]
    } else {
        // The joints' angular speed and its rate: the largest over the legs.
        let (mut w, mut wd) = (vec![0.0; n], vec![0.0; n]);
        for l in &kin.legs {
            for (i, s) in l.states.iter().enumerate() {
                let sp = s.velocities.0.iter().map(|x| x * x).sum::<f64>().sqrt();
                if sp >= w[i] {
                    w[i] = sp;
                    let dot: f64 = (0..3)
                        .map(|j| s.velocities.0[j] * s.accelerations.0[j])
                        .sum();
                    wd[i] = if sp > 0.0 { dot / sp } else { 0.0 };
                }
            }
        }
        kinematic_rises(time, &y, &v, &a, &w, &wd).map_err(RecordingError::NoRise)?
    };
    // Ground reaction.
    let mut plates_info = Vec::new();
    let plates = match input.grf {
        Some((t, l)) => {
            let g = ground_reactions(t, l).map_err(RecordingError::Grf)?;
            plates_info = g
                .plates
                .iter()
                .map(|p| (p.prefix.clone(), p.side, p.side_rule))
                .collect();
            Some(resample(&g, l, settings.filter.as_ref(), time)?)
        }
        None => None,
    };
    let family = map.set.family();
    if let Some(p) = &plates {
        if family.is_some() && kin.pelvis_position_m.is_none() {
            return Err(RecordingError::GrfUnplaced { set: map.set.key() });
        }
        // The force rule for seat-off: the seat's share of the body weight.
        if options.from_s.is_none() && options.to_s.is_none() {
            let weight = body.mass_kg * body.gravity_m_per_s2;
            let share: Vec<f64> = (0..n)
                .map(|i| {
                    let acc = kin
                        .legs
                        .iter()
                        .map(|l| l.com_vertical_acceleration_m_per_s2[i])
                        .sum::<f64>()
                        / kin.legs.len() as f64;
                    let feet: f64 = p.loads.iter().map(|(_, _, l)| l[i][1]).sum();
                    (body.mass_kg * (body.gravity_m_per_s2 + acc) - feet) / weight
                })
                .collect();
            for r in &mut rises {
                if !seat_off_from_share(r, time, &share) {
                    warnings.push(format!(
                        "rise at {:.2} s: the force file shows no seat unloading (the feet carry all but {:.0} % of the body weight in the second before); seat-off from the hip's speed",
                        r.seat_off_s,
                        100.0 * super::phases::SEAT_SHARE_THRESHOLD
                    ));
                }
            }
        }
    }
    if let Some(p) = &plates {
        if p.loads.iter().any(|(s, _, _)| *s == PlateSide::Both) {
            warnings.push(
                "one force plate under both feet: each leg's bottom-up inverse dynamics takes half its load".into(),
            );
        }
    }
    let mut out = Vec::new();
    let mut previous_end = 0usize;
    for (k, r) in rises.iter().enumerate() {
        let index = k + 1;
        let (f0, f1) = (r.seat_off_frame, r.end_frame);
        let mut rise_warnings = Vec::new();
        if r.starts_at_recording_start && r.rule != super::phases::SeatOffRule::Given {
            rise_warnings.push(format!(
                "rise {index}: the recording starts during the rise (the hip already moves up at {:.2} s); seat-off is taken as the first frame",
                time[0]
            ));
        }
        if r.ends_at_recording_end && r.rule != super::phases::SeatOffRule::Given {
            rise_warnings.push(format!(
                "rise {index}: the recording ends during the rise; its end is the last frame"
            ));
        }
        if let Some(p) = &plates {
            if time[f0] < p.first_s - 1e-9 || time[f1] > p.last_s + 1e-9 {
                return Err(RecordingError::GrfRange {
                    rise: index,
                    first_s: p.first_s,
                    last_s: p.last_s,
                    from_s: time[f0],
                    to_s: time[f1],
                });
            }
        }
        let mut legs = Vec::new();
        for leg in &kin.legs {
            let states = &leg.states[f0..=f1];
            let detail = detail_from_states(scenario, &body, table, states, options.objective);
            let q = states[0].angles;
            let seat_off = MeasuredPosture {
                hip_x_cm: 100.0 * leg.hip_behind_ankle_m[f0],
                trunk_deg: (q.hip() - q.knee() + q.ankle()).to_degrees(),
                hip_height_m: leg.hip_height_m[f0],
                hip_flexion_deg: q.hip().to_degrees(),
                knee_flexion_deg: q.knee().to_degrees(),
                ankle_dorsiflexion_deg: q.ankle().to_degrees(),
            };
            let foot_pitch = leg.foot_pitch_rad.as_ref().map(|f| {
                let mut v: Vec<f64> = f[f0..=f1].iter().map(|x| x.to_degrees()).collect();
                let (lo, hi) = v
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                        (a.min(x), b.max(x))
                    });
                FootPitch {
                    median_deg: median(&mut v),
                    min_deg: lo,
                    max_deg: hi,
                }
            });
            if let Some(fp) = foot_pitch {
                let range = fp.max_deg - fp.min_deg;
                if fp.median_deg.abs() > FOOT_REFUSE_DEG || range > FOOT_REFUSE_DEG {
                    return Err(RecordingError::FootNotFlat {
                        rise: index,
                        seat_off_s: time[f0],
                        end_s: time[f1],
                        side: leg.side.key(),
                        median_deg: fp.median_deg,
                        range_deg: range,
                    });
                }
                if fp.median_deg.abs() > FOOT_WARN_DEG || range > FOOT_WARN_DEG {
                    rise_warnings.push(format!(
                        "rise {index}, {} foot not flat: pitch median {:+.1}°, range {:.1}° ({:+.1}° to {:+.1}°) beyond {FOOT_WARN_DEG}°; the planar model keeps the foot flat and orients the shank from the pelvis, hip and knee",
                        leg.side.key(), fp.median_deg, range, fp.min_deg, fp.max_deg
                    ));
                }
            }
            let prepared: Vec<PreparedFrame> = states
                .iter()
                .map(|s| prepare_frame(&body, &contact, table, s))
                .collect();
            let interval = (options.trials > 0)
                .then(|| peak_interval(person, &prepared, options.objective, options.trials));
            let residual = match &plates {
                Some(p) => {
                    let plate = p.loads.iter().find(|(s, _, _)| {
                        *s == PlateSide::Both
                            || (*s == PlateSide::Right) == (leg.side == Side::Right)
                    });
                    match (plate, ankle_in_lab(&kin, leg, person, family, &body)) {
                        (Some((side, prefix, load)), Some(ankles)) => {
                            let share = if *side == PlateSide::Both { 0.5 } else { 1.0 };
                            let m = (f1 - f0 + 1) as f64;
                            let mean =
                                |c: usize| ankles[f0..=f1].iter().map(|a| a[c]).sum::<f64>() / m;
                            let am = [mean(0), mean(1)];
                            let sd = |c: usize| {
                                (ankles[f0..=f1]
                                    .iter()
                                    .map(|a| (a[c] - am[c]).powi(2))
                                    .sum::<f64>()
                                    / m)
                                    .sqrt()
                            };
                            let frames: Vec<Residual> = (f0..=f1)
                                .zip(&detail.frames)
                                .map(|(i, fd)| {
                                    let s = &leg.states[i];
                                    let ps =
                                        pose(&body, &s.angles, &s.velocities, &s.accelerations);
                                    let [fx, fy, mo] = load[i].map(|v| v * share);
                                    let m_ankle = mo - (am[0] * fy - am[1] * fx);
                                    let bu = bottom_up(&body, &ps, [fx, fy], m_ankle);
                                    Residual {
                                        time_s: time[i],
                                        bottom_up_moments_nm: bu.moments_nm,
                                        top_down_moments_nm: fd.moments_nm,
                                        force_n: [
                                            bu.hip_force_n[0] - fd.hip_force_n[0],
                                            bu.hip_force_n[1] - fd.hip_force_n[1],
                                        ],
                                        moments_nm: [0, 1, 2]
                                            .map(|j| bu.moments_nm[j] - fd.moments_nm[j]),
                                    }
                                })
                                .collect();
                            let summary = ResidualSummary::of(&frames, &body);
                            Some(LegResidual {
                                plate: prefix.clone(),
                                shared_plate: *side == PlateSide::Both,
                                ankle_in_lab_m: am,
                                ankle_in_lab_sd_m: [sd(0), sd(1)],
                                frames,
                                summary,
                            })
                        }
                        _ => None,
                    }
                }
                None => None,
            };
            let twin = options.paper_map.then(|| {
                synthetic_twin(
                    scenario,
                    table,
                    options.objective,
                    seat_off.hip_x_cm,
                    seat_off.trunk_deg,
                    seat_off.hip_height_m,
                )
            });
            legs.push(LegRise {
                side: leg.side,
                detail,
                seat_off,
                foot_pitch,
                interval,
                residual,
                twin,
            });
        }
        let out_of_plane: Vec<OutOfPlane> = kin
            .out_of_plane
            .iter()
            .map(|(c, v)| OutOfPlane {
                column: c.clone(),
                max_abs_deg: v[f0..=f1]
                    .iter()
                    .fold(0.0f64, |m, x| m.max(x.abs()))
                    .to_degrees(),
            })
            .collect();
        for o in &out_of_plane {
            if o.max_abs_deg > OUT_OF_PLANE_WARN_DEG {
                rise_warnings.push(format!(
                    "rise {index}: {} reaches {:.1}° (beyond {OUT_OF_PLANE_WARN_DEG}°): the planar model ignores out-of-plane rotations",
                    o.column, o.max_abs_deg
                ));
            }
        }
        let asym = asymmetry(&legs);
        out.push(RiseAnalysis {
            index,
            phase: *r,
            frames_before_seat_off: f0.saturating_sub(previous_end),
            legs,
            asymmetry: asym,
            out_of_plane,
            warnings: rise_warnings,
        });
        previous_end = f1 + 1;
    }
    Ok(RecordingAnalysis {
        mapping: map,
        settings,
        kinematics: kin,
        body,
        rises: out,
        plates: plates_info,
        warnings,
    })
}
