//! Fuzzing the keypoint readers with proptest: sitstand's CSV form with landmarks left out, NaN,
//! empty cells, visibility 0 or out of range, one frame, times out of order; OpenPose frames
//! with no, one or several people and short keypoint lists; `.trc` files; and arbitrary text.
//! Each case must satisfy `fuzz_properties::keypoints` within a time limit. The same property
//! runs under libFuzzer (`fuzz/fuzz_targets/keypoints_file.rs`).

mod fuzz_properties;

use proptest::prelude::*;
use sitstand::recording::keypoints::landmarks::BLAZEPOSE;

fn cell() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (0.0f64..2000.0).prop_map(|v| format!("{v:.1}")),
        1 => Just(String::new()),
        1 => Just("nan".to_string()),
        1 => Just("-1e308".to_string()),
        1 => Just("x".to_string()),
    ]
}

fn visibility() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => (0.0f64..1.0).prop_map(|v| format!("{v:.2}")),
        1 => Just("0".to_string()),
        1 => Just("1.5".to_string()),
        1 => Just(String::new()),
    ]
}

/// A CSV of 1–80 frames over a subset of the landmarks.
fn csv_file() -> impl Strategy<Value = String> {
    (
        proptest::sample::subsequence((0..33usize).collect::<Vec<_>>(), 0..33),
        1usize..80,
        any::<bool>(),
        any::<u64>(),
    )
        .prop_flat_map(|(marks, frames, shuffled_time, _)| {
            let per_row = marks.len() * 3;
            (
                Just(marks),
                proptest::collection::vec(
                    (
                        proptest::collection::vec(cell(), per_row),
                        proptest::collection::vec(visibility(), per_row),
                    ),
                    frames,
                ),
                Just(shuffled_time),
            )
        })
        .prop_map(|(marks, rows, shuffled_time)| {
            let mut out = String::from(
                "# sitstand keypoints v1; model blazepose; image 1080x1920 px\ntime_s",
            );
            for &m in &marks {
                let n = BLAZEPOSE[m];
                out.push_str(&format!(",{n}_x_px,{n}_y_px,{n}_visibility"));
            }
            out.push('\n');
            for (i, (cells, vis)) in rows.iter().enumerate() {
                let t = if shuffled_time && i % 7 == 3 {
                    0.0
                } else {
                    i as f64 / 30.0
                };
                out.push_str(&format!("{t}"));
                for k in 0..marks.len() {
                    out.push_str(&format!(
                        ",{},{},{}",
                        cells[3 * k],
                        cells[3 * k + 1],
                        vis[3 * k]
                    ));
                }
                out.push('\n');
            }
            out
        })
}

/// OpenPose frames: 0–3 people each, sometimes a short keypoint list.
fn openpose_lines() -> impl Strategy<Value = String> {
    proptest::collection::vec(
        proptest::collection::vec(
            (proptest::collection::vec(0.0f64..1000.0, 75), any::<bool>()),
            0..4,
        ),
        1..40,
    )
    .prop_map(|frames| {
        frames
            .iter()
            .map(|people| {
                let ps: Vec<String> = people
                    .iter()
                    .map(|(k, short)| {
                        let k = if *short { &k[..74] } else { &k[..] };
                        format!("{{\"pose_keypoints_2d\":{k:?}}}")
                    })
                    .collect();
                format!("{{\"people\":[{}]}}\n", ps.join(","))
            })
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn keypoint_csv_files(text in csv_file()) {
        fuzz_properties::keypoints(&text);
    }

    #[test]
    fn openpose_frames(text in openpose_lines()) {
        fuzz_properties::keypoints(&text);
    }

    #[test]
    fn any_text(text in "\\PC{0,300}") {
        fuzz_properties::keypoints(&text);
    }

    #[test]
    fn text_starting_like_keypoints(rest in "\\PC{0,300}") {
        fuzz_properties::keypoints(&format!("time_s,left_hip_x_px\n{rest}"));
        fuzz_properties::keypoints(&format!("{{\"format\":\"sitstand-keypoints\",{rest}"));
        fuzz_properties::keypoints(&format!("PathFileType\t4\n{rest}"));
    }
}

/// A million frames are refused at the limit, without reading them all into frames.
#[test]
fn a_million_frames_are_refused() {
    let mut text = String::from("time_s,left_hip_x_px,left_hip_y_px\n");
    for i in 0..1_000_000 {
        text.push_str(&format!("{i},1,2\n"));
    }
    let e = sitstand::recording::keypoints::readers::read(&text, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most 200000"), "{e}");
}

/// One frame: read, then refused by the mapping for having too few frames.
#[test]
fn one_frame_is_refused_with_a_reason() {
    let mut text = String::from("time_s");
    for n in BLAZEPOSE {
        text.push_str(&format!(",{n}_x_px,{n}_y_px,{n}_visibility"));
    }
    text.push_str("\n0");
    for _ in 0..33 {
        text.push_str(",100,200,0.9");
    }
    text.push('\n');
    let series = sitstand::recording::keypoints::readers::read(&text, None).unwrap();
    assert_eq!(series.frames.len(), 1);
    let body =
        sitstand::body::BodyModel::from_scenario(&sitstand::config::Scenario::paper_default());
    let e = sitstand::recording::keypoints::planar_motion(
        &series,
        &body,
        &Default::default(),
        6.0,
        4,
        (None, None),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("no person") || e.contains("at least"), "{e}");
}
