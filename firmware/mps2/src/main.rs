//! bug-core on a Cortex-M4F: QEMU's `mps2-an386` replays a recorded scan
//! log (`BUGSIM_SCAN_LOG`, written by `cargo xtask mcu`) through the polyline
//! Bug [`Pilot`](bug_core::sim::Pilot) and prints each decision over
//! semihosting, one line each in `bug_replay::write_decision`'s format,
//! then a `#` line with what the run used: decisions, instructions per
//! decision (SysTick under `-icount shift=0`), peak heap and peak stack.
//!
//! Run it with `cargo xtask mcu`, which builds it and compares its lines
//! with the host's.

#![no_std]
#![no_main]

extern crate alloc;

mod heap;
mod usage;

use alloc::string::String;
use core::fmt::Write;

use bug_replay::{LogError, ScanLog, write_decision};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use panic_semihosting as _;

/// The scan log's bytes, from the path `cargo xtask mcu` sets.
macro_rules! scan_log_bytes {
    () => {
        include_bytes!(env!(
            "BUGSIM_SCAN_LOG",
            "set BUGSIM_SCAN_LOG to a scan log (cargo xtask mcu records one)"
        ))
    };
}

/// The recorded scan log, in its own section (memory.x puts it outside the
/// 256 KiB the firmware itself may take).
// SAFETY: `.scan_log` is a section of its own, read-only, that nothing else
// names; placing plain bytes there cannot clash with another symbol.
#[unsafe(link_section = ".scan_log")]
static SCAN_LOG: [u8; scan_log_bytes!().len()] = *scan_log_bytes!();

#[entry]
fn main() -> ! {
    heap::init();
    let code = match replay() {
        Ok(()) => debug::EXIT_SUCCESS,
        Err(problem) => {
            if let Ok(mut err) = hio::hstderr() {
                let _ = writeln!(err, "error: {problem}");
            }
            debug::EXIT_FAILURE
        }
    };
    debug::exit(code);
    // Without a semihosting host the exit returns: wait here.
    loop {
        cortex_m::asm::wfi();
    }
}

/// Why the replay stopped early.
#[derive(Debug)]
enum Problem {
    /// No semihosting host to print to.
    Host,
    /// The log could not be read.
    Log(LogError),
}

impl core::fmt::Display for Problem {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Problem::Host => f.write_str("semihosting output failed"),
            Problem::Log(e) => write!(f, "{e}"),
        }
    }
}

/// Decides on every cycle of the log, printing each decision.
fn replay() -> Result<(), Problem> {
    let mut out = hio::hstdout().map_err(|()| Problem::Host)?;
    let mut scans = ScanLog::parse(&SCAN_LOG).map_err(Problem::Log)?;
    let mut pilot = scans.header().pilot().map_err(Problem::Log)?;
    let mut clock = usage::InstructionClock::start();
    let (expected, counted) = clock.calibrate();
    writeln!(out, "# calibration loop_instructions {expected} counted {counted}").map_err(|_| Problem::Host)?;
    let mut line = String::new();
    while let Some(cycle) = scans.next_cycle() {
        let cycle = cycle.map_err(Problem::Log)?;
        let started = clock.now();
        let decision = pilot.decide(cycle.seq, cycle.pose, Some(&cycle.scan));
        clock.count_since(started);
        line.clear();
        write_decision(&mut line, cycle.seq, &decision).map_err(|_| Problem::Host)?;
        line.push('\n');
        out.write_str(&line).map_err(|_| Problem::Host)?;
    }
    writeln!(
        out,
        "# usage decisions {} instructions_total {} instructions_max {} heap_peak {} heap_size {} stack_peak {} stack_size {}",
        clock.decisions,
        clock.total,
        clock.max,
        heap::peak(),
        heap::SIZE,
        usage::stack_peak(),
        usage::stack_size(),
    )
    .map_err(|_| Problem::Host)
}
