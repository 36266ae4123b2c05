//! libFuzzer entry of bug-fuzz's `hil_protocol` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::hil_protocol(data));
