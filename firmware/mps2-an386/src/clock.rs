//! The node's clock (D-CORE-11): microseconds since boot, extended from the free-running 24-bit
//! SysTick ([`crate::cycles::TickCounter`]) by polling. The main loop polls it far more often
//! than once per wrap (2^24 ticks = 0.67 s at 25 MHz), so no wrap is missed; under QEMU without
//! `-icount` SysTick follows the host's wall clock, on a board the core clock.

use crate::board::SYSCLK_HZ;
use crate::cycles::TickCounter;

/// SysTick ticks per microsecond.
const TICKS_PER_US: u64 = SYSCLK_HZ as u64 / 1_000_000;

/// A monotonic µs clock on SysTick.
pub struct Clock {
    last: u32,
    ticks: u64,
}

impl Clock {
    /// Starts counting now.
    pub fn start(counter: &TickCounter) -> Self {
        Self {
            last: counter.now(),
            ticks: 0,
        }
    }

    /// Microseconds since [`Clock::start`]; call at least once per SysTick wrap.
    pub fn now_us(&mut self, counter: &TickCounter) -> u64 {
        // One reading for both the span and the next start: a second reading would count the
        // time between the two twice.
        let now = counter.now();
        self.ticks = self
            .ticks
            .saturating_add(u64::from(TickCounter::ticks_between(self.last, now)));
        self.last = now;
        self.ticks / TICKS_PER_US
    }
}
