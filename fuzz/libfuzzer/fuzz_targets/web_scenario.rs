//! libFuzzer entry of bug-fuzz's `web_scenario` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::web_scenario(data));
