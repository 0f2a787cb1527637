//! libFuzzer target: the properties of `fuzz_properties::grf` (shared with the proptest targets of
//! the test suite) on any UTF-8 text: the force-file reader and the plates' assignment never
//! panic; they read the plates or refuse with an error naming the line or the plate. A hang is
//! libFuzzer's `-timeout` (docs/reliability.md).
#![no_main]

#[path = "../../crates/sitstand/tests/fuzz_properties/mod.rs"]
mod fuzz_properties;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        fuzz_properties::grf(text);
    }
});
