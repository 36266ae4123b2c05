//! libFuzzer entry of bug-fuzz's `movingai_scen` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::movingai_scen(data));
