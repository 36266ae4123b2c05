//! libFuzzer entry of bug-fuzz's `ros_map` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::ros_map(data));
