//! libFuzzer target: the properties of `fuzz_properties::muscle_table` (shared with the proptest targets of
//! the test suite) on any UTF-8 text; bytes that are not UTF-8 are what `sitstand::input` refuses
//! before any loader sees them. A hang is libFuzzer's `-timeout` (docs/reliability.md).
#![no_main]

#[path = "../../crates/sitstand/tests/fuzz_properties/mod.rs"]
mod fuzz_properties;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        fuzz_properties::muscle_table(text);
    }
});
