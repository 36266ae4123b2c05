//! The integration tests of `bugsim`, one test binary for the whole CLI so
//! it links once: one module per command family, sharing the harness in
//! [`common`] (the built binary, the repository's maps, ../shared/data).

extern crate alloc;

mod common;

mod bad_inputs;
mod batch;
mod batch_interrupt;
mod batch_movingai;
mod batch_reach;
mod demo_bench;
mod grid_bug2;
mod hil;
mod hil_soak;
mod map_cmd;
mod online;
mod preset;
mod run_render;
mod scans;
mod study;
