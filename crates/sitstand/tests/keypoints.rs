//! A video's keypoints with known truth: sitstand's own movement (seat-off 16 cm, trunk 17°),
//! held seated before and standing after, its body's points (both sides, shoulders and hips
//! apart as a person's) filmed by a pinhole camera 4 m away at 0°, 20° and 40° from side-on,
//! rolled, with pixel noise, as BlazePose would report them; then analysed through the front
//! door. At 0° the joint angles at seat-off come back within 2°; at the other angles within
//! the error bound the analysis states for the obliquity it estimates.

use sitstand::api::{
    self, KeypointSeries, MovementRequest, PersonRequest, RecordingOptions, Scenario,
};
use sitstand::body::BodyModel;
use sitstand::recording::keypoints::landmarks::index_of;
use sitstand::recording::keypoints::KeypointFrame;

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

const FPS: f64 = 30.0;
const SEATED_S: f64 = 1.0;
const STANDING_S: f64 = 1.5;

/// The movement's joint angles (rad) at time t of the padded recording.
struct Truth {
    times: Vec<f64>,
    angles: Vec<[f64; 3]>,
    body: BodyModel,
}

impl Truth {
    fn new() -> Truth {
        let m = api::run_movement(
            &Scenario::paper_default(),
            &MovementRequest::new(16.0, 17.0),
        )
        .unwrap();
        let d = m.first();
        Truth {
            times: d.frames.iter().map(|f| f.time_s).collect(),
            angles: d.frames.iter().map(|f| f.angles_rad.0).collect(),
            body: m.body.clone(),
        }
    }
    fn duration(&self) -> f64 {
        SEATED_S + (self.times[self.times.len() - 1] - self.times[0]) + STANDING_S
    }
    fn at(&self, t: f64) -> [f64; 3] {
        let tm =
            (t - SEATED_S + self.times[0]).clamp(self.times[0], self.times[self.times.len() - 1]);
        let k = self
            .times
            .partition_point(|x| *x <= tm)
            .clamp(1, self.times.len() - 1);
        let w = (tm - self.times[k - 1]) / (self.times[k] - self.times[k - 1]);
        std::array::from_fn(|j| {
            self.angles[k - 1][j] + w * (self.angles[k][j] - self.angles[k - 1][j])
        })
    }
}

/// The body's sagittal points (x forward, y up; m): shoulder, hip, knee, ankle, heel, toe.
fn points(body: &BodyModel, q: [f64; 3]) -> [[f64; 2]; 6] {
    let (th, tk, ta) = (q[0], q[1], q[2]);
    let (phi, alpha, beta) = (th - tk + ta, tk - ta, ta);
    let ankle = [0.0, body.foot.ankle_height_m];
    let knee = [
        ankle[0] + body.shank.length_m * beta.sin(),
        ankle[1] + body.shank.length_m * beta.cos(),
    ];
    let hip = [
        knee[0] - body.thigh.length_m * alpha.sin(),
        knee[1] + body.thigh.length_m * alpha.cos(),
    ];
    let trunk = 0.30 * body.height_m;
    let shoulder = [hip[0] + trunk * phi.sin(), hip[1] + trunk * phi.cos()];
    [
        shoulder,
        hip,
        knee,
        ankle,
        [body.foot.heel_x_m, 0.0],
        [body.foot.toe_x_m, 0.0],
    ]
}

struct Camera {
    obliquity_deg: f64,
    roll_deg: f64,
    noise_px: f64,
}

/// Pinhole projection (focal 1500 px, 1080 × 1920 image) of a point (x forward, y up, z toward
/// the side-on camera), then roll about the image centre.
fn project(c: &Camera, p: [f64; 3]) -> [f64; 2] {
    let psi = c.obliquity_deg.to_radians();
    let target = [0.25, 0.8, 0.0];
    let d = 4.0;
    let eye = [
        target[0] + d * psi.sin(),
        target[1],
        target[2] + d * psi.cos(),
    ];
    let v = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
    let fwd = [-psi.sin(), 0.0, -psi.cos()];
    let right = [psi.cos(), 0.0, -psi.sin()];
    let depth = v[0] * fwd[0] + v[2] * fwd[2];
    let x = 1500.0 * (v[0] * right[0] + v[2] * right[2]) / depth;
    let y = -1500.0 * v[1] / depth;
    let (s, co) = c.roll_deg.to_radians().sin_cos();
    [540.0 + co * x - s * y, 960.0 + s * x + co * y]
}

fn keypoints(truth: &Truth, c: &Camera, seed: u64) -> KeypointSeries {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = (truth.duration() * FPS).floor() as usize;
    let h = truth.body.height_m;
    let half_width = [0.105 * h, 0.07 * h, 0.07 * h, 0.07 * h, 0.07 * h, 0.07 * h];
    let names = ["shoulder", "hip", "knee", "ankle", "heel", "foot_index"];
    let frames = (0..n)
        .map(|i| {
            let t = i as f64 / FPS;
            let p = points(&truth.body, truth.at(t));
            let mut out = vec![None; 33];
            // the left side faces the camera (z > 0); the right is behind it
            for (side, z_sign, visibility) in [("left", 1.0, 0.95), ("right", -1.0, 0.8)] {
                for k in 0..6 {
                    let mut q = project(c, [p[k][0], p[k][1], z_sign * half_width[k]]);
                    q[0] += c.noise_px * rng.sample::<f64, _>(StandardNormal);
                    q[1] += c.noise_px * rng.sample::<f64, _>(StandardNormal);
                    out[index_of(&format!("{side}_{}", names[k])).unwrap()] =
                        Some([q[0], q[1], visibility]);
                }
            }
            KeypointFrame {
                time_s: t,
                points: out,
            }
        })
        .collect();
    KeypointSeries {
        model: "blazepose".into(),
        image_width_px: Some(1080.0),
        image_height_px: Some(1920.0),
        frames,
    }
}

/// Largest joint-angle error (deg) at seat-off, and what the analysis said.
fn recovered(c: &Camera) -> (f64, api::RecordingResults, Truth) {
    let truth = Truth::new();
    let series = keypoints(&truth, c, 7);
    let subject = api::subject(&Scenario::paper_default(), &PersonRequest::default()).unwrap();
    let r = api::analyze_keypoints(
        &subject,
        "synthetic",
        &series,
        &RecordingOptions {
            trials: Some(0),
            paper_map: false,
            ..RecordingOptions::default()
        },
    )
    .unwrap();
    let k = &r.analysis.kinematics;
    let leg = &k.legs[0];
    // the truth's seat-off is the movement's start
    let i = k.time_s.partition_point(|t| *t < SEATED_S);
    let q = truth.at(k.time_s[i]);
    let errs: Vec<f64> = (0..3)
        .map(|j| (leg.states[i].angles.0[j] - q[j]).to_degrees())
        .collect();
    let (phi, alpha, beta) = (q[0] - q[1] + q[2], q[1] - q[2], q[2]);
    println!(
        "  truth leans phi {:.1} alpha {:.1} beta {:.1}; angles {:.1?}",
        phi.to_degrees(),
        alpha.to_degrees(),
        beta.to_degrees(),
        q.map(f64::to_degrees)
    );
    println!(
        "  joint errors at seat-off (hip, knee, ankle) {errs:.2?} deg; roll {:.2}°",
        r.video.as_ref().unwrap().roll_deg
    );
    let err = errs.iter().map(|e| e.abs()).fold(0.0, f64::max);
    (err, r, truth)
}

#[test]
fn side_on_camera_recovers_seat_off_angles_within_two_degrees() {
    let (err, r, _) = recovered(&Camera {
        obliquity_deg: 0.0,
        roll_deg: 4.0,
        noise_px: 1.0,
    });
    let v = r.video.as_ref().unwrap();
    println!("0°: seat-off joint angle error {err:.2}°; {v:?}");
    assert!(err < 2.0, "{err}");
    assert_eq!(v.side, api::Side::Left);
    assert_eq!(v.facing, "right");
    // rotated by +4° in the y-down image: clockwise on the screen, −4° anticlockwise
    assert!((v.roll_deg + 4.0).abs() < 0.5, "roll {}", v.roll_deg);
    assert_eq!(r.analysis.rises.len(), 1);
    // the scale: 1.74 m person's thigh + shank over their length in pixels at 4 m, 1500 px
    assert!(
        (v.scale_m_per_px - 4.0 / 1500.0).abs() < 0.15 * 4.0 / 1500.0,
        "{}",
        v.scale_m_per_px
    );
    // the noise measured on the still frames: 1 px on ≈ 170 px segments ≈ 0.5° (order of)
    assert!(
        v.noise.still && v.noise.thigh_deg > 0.1 && v.noise.thigh_deg < 2.0,
        "{:?}",
        v.noise
    );
}

#[test]
fn oblique_cameras_stay_within_the_stated_bound() {
    for psi in [20.0, 40.0] {
        let (err, r, _) = recovered(&Camera {
            obliquity_deg: psi,
            roll_deg: -3.0,
            noise_px: 1.0,
        });
        let v = r.video.as_ref().unwrap();
        let est = v.obliquity_deg.unwrap();
        println!(
            "{psi}°: estimated {est:.1}°, seat-off joint angle error {err:.2}°, stated bound {:.2}°",
            v.expected_joint_error_deg
        );
        assert!(
            (est - psi).abs() < 0.3 * psi + 3.0,
            "obliquity {est} for {psi}"
        );
        // the bound is for the geometry; 1 px of noise adds ≈ 0.5° after the filter
        assert!(
            err <= v.expected_joint_error_deg + 0.5,
            "{err} > {}",
            v.expected_joint_error_deg
        );
        if psi > 20.0 {
            assert!(r.warnings().iter().any(|w| w.contains("from side-on")));
        }
    }
}

#[test]
fn a_long_gap_is_refused_naming_its_span() {
    let truth = Truth::new();
    let mut series = keypoints(
        &truth,
        &Camera {
            obliquity_deg: 0.0,
            roll_deg: 0.0,
            noise_px: 0.0,
        },
        1,
    );
    let knee = index_of("left_knee").unwrap();
    for f in series
        .frames
        .iter_mut()
        .filter(|f| f.time_s > 1.2 && f.time_s < 1.8)
    {
        f.points[knee] = None;
    }
    let subject = api::subject(&Scenario::paper_default(), &PersonRequest::default()).unwrap();
    let e = api::analyze_keypoints(
        &subject,
        "gap",
        &series,
        &RecordingOptions {
            trials: Some(0),
            ..RecordingOptions::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("keypoints file 'gap'") && e.contains("from 1.23 s to 1.77 s"),
        "{e}"
    );
    // a short one is interpolated, and said so
    for f in series.frames.iter_mut() {
        if f.points[knee].is_none() && f.time_s > 1.35 {
            f.points[knee] = series_point(&truth, f.time_s, knee);
        }
    }
    let r = api::analyze_keypoints(
        &subject,
        "gap",
        &series,
        &RecordingOptions {
            trials: Some(0),
            paper_map: false,
            ..RecordingOptions::default()
        },
    )
    .unwrap();
    let v = r.video.unwrap();
    assert_eq!(v.interpolated_s.len(), 1, "{:?}", v.interpolated_s);
    assert!(r
        .analysis
        .warnings
        .iter()
        .any(|w| w.contains("interpolated")));
}

/// The side-on, noiseless keypoint `k` at time t.
fn series_point(truth: &Truth, t: f64, k: usize) -> Option<[f64; 3]> {
    let s = keypoints(
        truth,
        &Camera {
            obliquity_deg: 0.0,
            roll_deg: 0.0,
            noise_px: 0.0,
        },
        1,
    );
    s.frames
        .iter()
        .find(|f| (f.time_s - t).abs() < 1e-9)
        .and_then(|f| f.points[k])
}

#[test]
fn the_csv_form_gives_the_same_analysis() {
    let truth = Truth::new();
    let series = keypoints(
        &truth,
        &Camera {
            obliquity_deg: 0.0,
            roll_deg: 2.0,
            noise_px: 0.5,
        },
        3,
    );
    let subject = api::subject(&Scenario::paper_default(), &PersonRequest::default()).unwrap();
    let options = RecordingOptions {
        trials: Some(0),
        paper_map: false,
        ..RecordingOptions::default()
    };
    let direct = api::analyze_keypoints(&subject, "k", &series, &options).unwrap();
    let through_file = api::analyze_motion(
        &subject,
        &api::RecordingRequest::of(api::MotionInput {
            name: "k.csv".into(),
            text: series.to_csv(),
        }),
        &options,
    )
    .unwrap();
    assert_eq!(direct.analysis, through_file.analysis);
    assert_eq!(through_file.source.name, "k");
}
