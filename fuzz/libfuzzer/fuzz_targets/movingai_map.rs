//! libFuzzer entry of bug-fuzz's `movingai_map` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::movingai_map(data));
