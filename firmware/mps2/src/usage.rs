//! What a run used: instructions per decision and the stack's high-water
//! mark.
//!
//! Instructions: QEMU has no cycle counter (the DWT's CYCCNT reads 0), but
//! under `-icount shift=0` each instruction advances its virtual clock by
//! one nanosecond, and SysTick on the processor clock (25 MHz on the MPS2)
//! ticks every 40 ns, so a tick is 40 instructions.
//!
//! Stack: cortex-m-rt's `paint-stack` fills the stack with 0xCCCCCCCC at
//! reset; the lowest word no longer holding it is the deepest the stack got.

use cortex_m::peripheral::SYST;
use cortex_m::peripheral::syst::SystClkSource;

/// Instructions per SysTick tick under `-icount shift=0` at 25 MHz.
const INSTRUCTIONS_PER_TICK: u64 = 40;
/// SysTick's counter is 24 bits wide.
const TICK_MASK: u32 = 0x00FF_FFFF;

/// SysTick counting instructions, with totals over the decisions timed.
#[derive(Debug)]
pub struct InstructionClock {
    /// Whether SysTick could be taken (it can, once, at start-up).
    running: bool,
    /// Decisions timed.
    pub decisions: u64,
    /// Instructions over all of them.
    pub total: u64,
    /// Instructions of the longest.
    pub max: u64,
}

impl InstructionClock {
    /// Starts SysTick free-running over its full 24-bit range (it wraps in
    /// 0.67 s of virtual time, longer than any one decision).
    pub fn start() -> Self {
        let running = cortex_m::Peripherals::take().map(|p| {
            let mut syst = p.SYST;
            syst.set_clock_source(SystClkSource::Core);
            syst.set_reload(TICK_MASK);
            syst.clear_current();
            syst.enable_counter();
        });
        Self {
            running: running.is_some(),
            decisions: 0,
            total: 0,
            max: 0,
        }
    }

    /// The counter now (it counts down).
    pub fn now(&self) -> u32 {
        if self.running { SYST::get_current() } else { 0 }
    }

    /// Instructions since `started`, to within a tick.
    pub fn since(&self, started: u32) -> u64 {
        u64::from(started.wrapping_sub(self.now()) & TICK_MASK) * INSTRUCTIONS_PER_TICK
    }

    /// Checks the clock on a loop of known length: returns the
    /// instructions it takes by construction and as counted.
    pub fn calibrate(&self) -> (u64, u64) {
        // cortex-m's delay(n) is n + 1 turns of `subs; bne`.
        const TURNS: u32 = 1_000_000;
        let started = self.now();
        cortex_m::asm::delay(TURNS - 1);
        (2 * u64::from(TURNS), self.since(started))
    }

    /// Adds the decision that began at `started`.
    pub fn count_since(&mut self, started: u32) {
        let instructions = self.since(started);
        self.decisions += 1;
        self.total += instructions;
        self.max = self.max.max(instructions);
    }
}

/// cortex-m-rt's stack paint.
const PAINT: u32 = 0xCCCC_CCCC;

unsafe extern "C" {
    /// Lowest address of the stack (the end of the statics), from link.x.
    static _stack_end: u32;
    /// Highest address of the stack (the end of RAM), from link.x.
    static _stack_start: u32;
}

/// Bytes of RAM the stack may grow into.
pub fn stack_size() -> usize {
    (&raw const _stack_start) as usize - (&raw const _stack_end) as usize
}

/// Bytes of stack used so far at most.
pub fn stack_peak() -> usize {
    let bottom = &raw const _stack_end;
    let words = stack_size() / 4;
    let untouched = (0..words)
        // SAFETY: every word from `_stack_end` up to `_stack_start` is RAM
        // the stack owns; reading it (volatile, it changes under us) is sound.
        .take_while(|&i| unsafe { bottom.add(i).read_volatile() } == PAINT)
        .count();
    (words - untouched) * 4
}
