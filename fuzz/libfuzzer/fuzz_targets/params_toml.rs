//! libFuzzer entry of bug-fuzz's `params_toml` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::params_toml(data));
