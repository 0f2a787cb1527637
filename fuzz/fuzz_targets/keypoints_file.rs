//! libFuzzer target: the properties of `fuzz_properties::keypoints` (shared with the proptest
//! targets of the test suite) on any UTF-8 text: the keypoint readers and the planar mapping
//! never panic; they read the series or refuse it with a reason (docs/reliability.md).
#![no_main]

#[path = "../../crates/sitstand/tests/fuzz_properties/mod.rs"]
mod fuzz_properties;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        fuzz_properties::keypoints(text);
    }
});
