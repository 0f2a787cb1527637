//! `analyze_motion`: measured joint angles (an OpenSim motion or storage file) through inverse
//! dynamics, static optimisation and contact force.

use serde::Serialize;

use super::movement::MovementResults;
use super::{inputs, Error};
use crate::body::BodyModel;
use crate::config::{Objective, Scenario};
use crate::interop::filter::Padding;
use crate::interop::measured::{measured_motion, AnalyzeSettings};
use crate::interop::sto::StoTable;
use crate::joint::Joint;
use crate::study::detail::detail_from_states;

/// A motion file's text and the name it is shown by in messages and in `movement.json` (a path
/// as the user gave it, an upload's name). No file is read: a shell reads it (or receives it).
///
/// ```
/// use sitstand::api::{ErrorKind, MotionInput};
///
/// let e = MotionInput::read(std::path::Path::new("/no/such.mot")).unwrap_err();
/// assert_eq!((e.kind(), e.argument()), (ErrorKind::Input, Some("motion")));
/// assert!(e.to_string().contains("/no/such.mot"));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionInput {
    pub name: String,
    pub text: String,
}

impl MotionInput {
    /// Reads `path` (shown as given); an unreadable file is an input error naming it.
    pub fn read(path: &std::path::Path) -> Result<MotionInput, Error> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Argument {
            argument: "motion",
            message: format!("cannot read motion file '{name}': {e}"),
        })?;
        Ok(MotionInput { name, text })
    }
}

/// Which column of the file gave a joint angle, and its sign.
///
/// ```
/// # fn bend() -> sitstand::api::MotionInput {
/// #     let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// #     text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// #     for i in 0..=200 {
/// #         let t = i as f64 * 0.01;
/// #         let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
/// #         text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// #     }
/// #     sitstand::api::MotionInput { name: "bend.mot".into(), text }
/// # }
/// use sitstand::api::{self, Objective, Scenario};
///
/// let r = api::analyze_motion(&Scenario::paper_default(), &bend(), Objective::ActivationSquared)?;
/// let knee = &r.source.columns["knee_flexion"];
/// assert_eq!((knee.column.as_str(), knee.sign), ("knee_angle_r", -1.0));
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionColumn {
    pub column: String,
    pub sign: f64,
}

/// The low-pass filter applied before differentiation.
///
/// ```
/// # fn bend() -> sitstand::api::MotionInput {
/// #     let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// #     text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// #     for i in 0..=200 {
/// #         let t = i as f64 * 0.01;
/// #         let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
/// #         text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// #     }
/// #     sitstand::api::MotionInput { name: "bend.mot".into(), text }
/// # }
/// use sitstand::api::{self, Objective, Scenario};
///
/// let r = api::analyze_motion(&Scenario::paper_default(), &bend(), Objective::ActivationSquared)?;
/// let f = r.source.lowpass.as_ref().unwrap();
/// assert_eq!((f.cutoff_hz, f.order, f.padding), (6.0, 4, "even"));
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lowpass {
    pub kind: &'static str,
    pub cutoff_hz: f64,
    pub order: u32,
    pub padding: &'static str,
    pub padding_samples: usize,
}

/// Where an analysed movement came from and how it was made (`movement.json`'s `source`).
///
/// ```
/// # fn bend() -> sitstand::api::MotionInput {
/// #     let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// #     text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// #     for i in 0..=200 {
/// #         let t = i as f64 * 0.01;
/// #         let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
/// #         text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// #     }
/// #     sitstand::api::MotionInput { name: "bend.mot".into(), text }
/// # }
/// use sitstand::api::{self, Objective, Scenario};
///
/// let r = api::analyze_motion(&Scenario::paper_default(), &bend(), Objective::ActivationSquared)?;
/// let s = &r.source;
/// assert_eq!((s.motion_file.as_str(), s.table_name.as_str(), s.in_degrees), ("bend.mot", "bend", Some(true)));
/// assert_eq!((s.first_time_s, s.last_time_s), (0.0, 2.0));
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionSource {
    pub motion_file: String,
    pub table_name: String,
    pub in_degrees: Option<bool>,
    /// Keyed by the joint angle's name (`hip_flexion`, …).
    pub columns: std::collections::BTreeMap<String, MotionColumn>,
    pub frames: usize,
    pub first_time_s: f64,
    pub last_time_s: f64,
    pub sample_rate_hz: f64,
    pub lowpass: Option<Lowpass>,
    pub derivatives: &'static str,
    pub first_frame_angles_deg: FirstFrameAngles,
    /// Things worth telling the user (e.g. a knee sign that looks wrong).
    pub warnings: Vec<String>,
}

/// Joint angles of the first frame, degrees.
///
/// ```
/// # fn bend() -> sitstand::api::MotionInput {
/// #     let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// #     text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// #     for i in 0..=200 {
/// #         let t = i as f64 * 0.01;
/// #         let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
/// #         text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// #     }
/// #     sitstand::api::MotionInput { name: "bend.mot".into(), text }
/// # }
/// use sitstand::api::{self, Objective, Scenario};
///
/// let r = api::analyze_motion(&Scenario::paper_default(), &bend(), Objective::ActivationSquared)?;
/// let a = r.source.first_frame_angles_deg;
/// assert!(a.hip.abs() < 1.0 && a.knee.abs() < 1.0);
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FirstFrameAngles {
    pub hip: f64,
    pub knee: f64,
    pub ankle: f64,
}

/// A measured movement analysed.
///
/// ```
/// # fn bend() -> sitstand::api::MotionInput {
/// #     let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// #     text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// #     for i in 0..=200 {
/// #         let t = i as f64 * 0.01;
/// #         let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
/// #         text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// #     }
/// #     sitstand::api::MotionInput { name: "bend.mot".into(), text }
/// # }
/// use sitstand::api::{self, Objective, Scenario};
///
/// let r = api::analyze_motion(&Scenario::paper_default(), &bend(), Objective::ActivationSquared)?;
/// assert_eq!(r.movement.first().frames.len(), r.source.frames);
/// assert!(r.movement.first().posture.is_none()); // a measured movement has no grid posture
/// # Ok::<(), api::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionAnalysis {
    pub movement: MovementResults,
    pub source: MotionSource,
}

fn padding_name(p: Padding) -> &'static str {
    match p {
        Padding::Even => "even",
        Padding::Odd => "odd",
    }
}

/// Analyses a measured motion: columns and filter from the scenario's `[analyze]` table, angles
/// filtered (zero-lag Butterworth) and differentiated, then inverse dynamics, static optimisation
/// under `objective` and hip contact force at every sample. Errors name the file's line and
/// column.
///
/// ```
/// use sitstand::api::{self, MotionInput, Objective, Scenario};
///
/// // Two seconds of a slow knee bend, 100 Hz, in degrees.
/// let mut text = String::from("bend\nversion=1\nnRows=201\nnColumns=4\ninDegrees=yes\nendheader\n");
/// text.push_str("time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n");
/// for i in 0..=200 {
///     let t = i as f64 * 0.01;
///     let a = 30.0 * (1.0 - (std::f64::consts::PI * t / 2.0).cos());
///     text.push_str(&format!("{t}\t{}\t{}\t{}\n", a, -a, 0.4 * a));
/// }
/// let input = MotionInput { name: "bend.mot".into(), text };
/// let r = api::analyze_motion(&Scenario::paper_default(), &input, Objective::ActivationSquared)?;
/// assert_eq!(r.source.frames, 201);
/// assert!((r.source.sample_rate_hz - 100.0).abs() < 1e-9);
/// assert_eq!(r.movement.first().frames.len(), 201);
/// # Ok::<(), api::Error>(())
/// ```
pub fn analyze_motion(
    scenario: &Scenario,
    motion: &MotionInput,
    objective: Objective,
) -> Result<MotionAnalysis, Error> {
    let table = inputs(scenario)?;
    let shown = &motion.name;
    let motion_error = |e: &dyn std::fmt::Display| Error::Motion {
        file: shown.clone(),
        message: e.to_string(),
    };
    let (sto, layout) = StoTable::parse_with_layout(&motion.text).map_err(|e| motion_error(&e))?;
    let settings = AnalyzeSettings::from_config(&scenario.analyze);
    let measured = measured_motion(&sto, &layout, &settings).map_err(|e| motion_error(&e))?;
    let body = BodyModel::from_scenario(scenario);
    let detail = detail_from_states(scenario, &body, &table, &measured.states, objective);
    let first = measured.states[0].angles;
    let columns = Joint::ALL
        .iter()
        .map(|&j| {
            let s = settings.mapping.get(j);
            (
                j.angle_name().to_string(),
                MotionColumn {
                    column: s.column.clone(),
                    sign: s.sign,
                },
            )
        })
        .collect();
    let source = MotionSource {
        motion_file: shown.clone(),
        table_name: sto.name.clone(),
        in_degrees: sto.in_degrees,
        columns,
        frames: measured.states.len(),
        first_time_s: measured.states[0].time_s,
        last_time_s: measured.states[measured.states.len() - 1].time_s,
        sample_rate_hz: measured.sample_rate_hz,
        lowpass: settings.filter.map(|f| Lowpass {
            kind: "zero-lag Butterworth (forward + backward), gain 1/(1 + (f/cutoff)^order)",
            cutoff_hz: f.cutoff_hz,
            order: f.order,
            padding: padding_name(f.padding),
            padding_samples: measured.padding_samples,
        }),
        derivatives: "fourth-order finite differences (docs/opensim.md)",
        first_frame_angles_deg: FirstFrameAngles {
            hip: first.hip().to_degrees(),
            knee: first.knee().to_degrees(),
            ankle: first.ankle().to_degrees(),
        },
        warnings: measured.warnings,
    };
    Ok(MotionAnalysis {
        movement: MovementResults::new(scenario, &table, vec![detail]),
        source,
    })
}
