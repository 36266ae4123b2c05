//! bug-cli's library face: the pieces of `bugsim` that other crates of the
//! workspace drive without a process in between. Today that is the HIL line
//! protocol, which the fuzz targets (`fuzz/`) feed byte strings. The `bugsim`
//! binary (`main.rs`) compiles the same files as its own modules.

extern crate alloc;

/// Hardware in the loop; only the line protocol, which needs no socket.
pub mod hil {
    pub mod protocol;
}
