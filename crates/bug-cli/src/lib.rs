//! bug-cli's library face: the pieces of `bugsim` that other crates of the
//! workspace drive without a process in between — the HIL line protocol,
//! which the fuzz targets (`fuzz/`) feed byte strings, and the bounded
//! server loop around it. The `bugsim` binary (`main.rs`) uses these
//! modules from here rather than compiling them again, so their unit tests
//! run once.

extern crate alloc;

/// Hardware in the loop: the line protocol and the server loop, which need
/// no command line.
pub mod hil {
    pub mod protocol;
    pub mod server;
}
