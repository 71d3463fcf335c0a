//! Instruction counting with SysTick, for the footprint report.
//!
//! SysTick is a 24-bit down-counter clocked by the core clock ([`crate::board::SYSCLK_HZ`]).
//! Under QEMU's `-icount shift=0` every guest instruction advances virtual time by exactly 1 ns,
//! so one SysTick tick at 25 MHz is 40 instructions: counts are exact multiples of 40 and
//! repeatable run to run. Without `-icount` the same numbers are emulated wall time and not
//! meaningful. On real silicon they are core cycles.

use cortex_m::peripheral::{SYST, syst::SystClkSource};

use crate::board::SYSCLK_HZ;

const RELOAD: u32 = 0x00FF_FFFF;

/// Instructions per SysTick tick under `-icount shift=0` (1 ns per instruction).
pub const INSTRUCTIONS_PER_TICK: u32 = 1_000_000_000 / SYSCLK_HZ;

/// A free-running SysTick.
pub struct TickCounter {
    _syst: SYST,
}

impl TickCounter {
    /// Starts SysTick on the core clock, full 24-bit range, no interrupt.
    pub fn start(mut syst: SYST) -> Self {
        syst.disable_interrupt();
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(RELOAD);
        syst.clear_current();
        syst.enable_counter();
        Self { _syst: syst }
    }

    /// The counter now (counts down).
    #[inline(always)]
    pub fn now(&self) -> u32 {
        SYST::get_current()
    }

    /// Ticks from `start` (an earlier [`TickCounter::now`]) to now; right for spans shorter than
    /// one wrap (2^24 ticks, 0.67 s at 25 MHz).
    #[inline(always)]
    pub fn ticks_since(&self, start: u32) -> u32 {
        Self::ticks_between(start, self.now())
    }

    /// Ticks from the reading `start` to the later reading `end` (the counter counts down);
    /// right for spans shorter than one wrap.
    #[inline(always)]
    pub fn ticks_between(start: u32, end: u32) -> u32 {
        start.wrapping_sub(end) & RELOAD
    }
}

/// Running statistics of per-step instruction counts.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStats {
    /// Steps counted.
    pub steps: u32,
    /// Sum of instructions over all steps.
    pub total_instructions: u64,
    /// Most instructions in one step.
    pub max_instructions: u32,
}

impl StepStats {
    /// Adds one step that took `ticks` SysTick ticks.
    pub fn record_ticks(&mut self, ticks: u32) {
        let instructions = ticks.saturating_mul(INSTRUCTIONS_PER_TICK);
        self.steps = self.steps.saturating_add(1);
        self.total_instructions = self
            .total_instructions
            .saturating_add(u64::from(instructions));
        self.max_instructions = self.max_instructions.max(instructions);
    }

    /// Mean instructions per step (0 before the first step).
    pub fn mean_instructions(&self) -> u64 {
        self.total_instructions
            .checked_div(u64::from(self.steps))
            .unwrap_or(0)
    }
}

/// Instructions executed by [`calibrate`]'s delay loop.
pub const CALIBRATION_INSTRUCTIONS: u32 = 2 * (CALIBRATION_LOOPS + 1);
const CALIBRATION_LOOPS: u32 = 99_999;

/// Runs `cortex_m::asm::delay`, a `subs`/`bne` loop of exactly [`CALIBRATION_INSTRUCTIONS`]
/// instructions, and returns the ticks it took. Under `-icount shift=0` that is
/// `CALIBRATION_INSTRUCTIONS / INSTRUCTIONS_PER_TICK` (± 1 for the phase of the counter); any
/// other value means the counts are not instruction counts.
pub fn calibrate(ticks: &TickCounter) -> u32 {
    let start = ticks.now();
    cortex_m::asm::delay(CALIBRATION_LOOPS);
    ticks.ticks_since(start)
}

/// True when `measured` ticks for the calibration loop match instruction counting.
pub fn calibration_ok(measured: u32) -> bool {
    let expected = CALIBRATION_INSTRUCTIONS / INSTRUCTIONS_PER_TICK;
    measured.abs_diff(expected) <= 1
}
