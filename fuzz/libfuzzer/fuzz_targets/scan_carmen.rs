//! libFuzzer entry of bug-fuzz's `scan_carmen` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::scan_carmen(data));
