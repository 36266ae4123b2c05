//! libFuzzer entry of bug-fuzz's `image_map` target.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| bug_fuzz::targets::image_map(data));
