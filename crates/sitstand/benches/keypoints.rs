//! Keypoints → analysis for a 10-s phone video: 300 frames at 30 frames/s of sitstand's own
//! movement (2 rises, 1.55 s up and 1.55 s down each) filmed side-on with 1.5 px of noise (`recording::keypoints::synthetic`),
//! read from its CSV form and analysed through the front door as `sitstand analyze` does —
//! the planar mapping, every rise, the scenario's interval of each peak (its
//! `sensitivity.trials`) and the 8 re-analyses under the measured keypoint noise, and the
//! paper's map (`cargo bench -p sitstand --bench keypoints`; BENCHMARKS.md).

use criterion::{criterion_group, criterion_main, Criterion};
use sitstand::api::{
    self, MotionInput, MovementRequest, PersonRequest, RecordingOptions, RecordingRequest, Scenario,
};
use sitstand::recording::keypoints::synthetic::{film, repeated_rises, Camera};

fn video_csv() -> String {
    let m = api::run_movement(
        &Scenario::paper_default(),
        &MovementRequest::new(16.0, 17.0),
    )
    .unwrap();
    let d = m.first();
    let t: Vec<f64> = d.frames.iter().map(|f| f.time_s).collect();
    let q: Vec<[f64; 3]> = d.frames.iter().map(|f| f.angles_rad.0).collect();
    let (times, angles) = repeated_rises(&t, &q, 3, 0.8, 0.6, 30.0);
    let times: Vec<f64> = times.into_iter().take(300).collect();
    let camera = Camera {
        noise_px: 1.5,
        roll_deg: 2.0,
        ..Camera::default()
    };
    film(&m.body, &times, &angles[..times.len()], &camera, 1).to_csv()
}

fn benches(c: &mut Criterion) {
    let text = video_csv();
    let subject = api::subject(&Scenario::paper_default(), &PersonRequest::default()).unwrap();
    let request = RecordingRequest::of(MotionInput {
        name: "video.csv".into(),
        text,
    });
    let mut g = c.benchmark_group("keypoints");
    g.sample_size(10);
    g.bench_function("10 s video: keypoints CSV to analysis", |b| {
        b.iter(|| {
            let r = api::analyze_motion(&subject, &request, &RecordingOptions::default()).unwrap();
            assert_eq!(r.analysis.rises.len(), 2);
            r
        })
    });
    g.finish();
}

criterion_group!(keypoints_bench, benches);
criterion_main!(keypoints_bench);
