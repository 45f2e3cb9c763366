//! What the firmware binaries share on the target: SysTick as an instruction counter under
//! QEMU's `-icount`, its calibration, semihosting output and exit status, the panic handler.
//!
//! Under `qemu-system-arm -icount shift=0` each guest instruction advances the virtual clock
//! by 1 ns and SysTick runs from the 25 MHz CPU clock, so one count is 40 instructions
//! ([`calibrate`] measures the ratio instead of assuming it). Instructions are a proxy for
//! cycles: QEMU models no pipeline, no wait states, no FPU or soft-float latencies.
#![allow(unsafe_code)]

use core::fmt::Write;

use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Vec2};
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_semihosting::{debug, hio};

use crate::case2;
use crate::closed_loop::{run, Tick};

/// SysTick's counter is 24 bits, counting down from the reload value.
const RELOAD: u32 = 0x00FF_FFFF;

/// A tick timed with SysTick: counts summed over every call.
pub struct Timed<T> {
    inner: T,
    counts: u64,
    calls: u64,
}

impl<T: Tick> Tick for Timed<T> {
    fn tick(&mut self, t: f64, state: &ArmState) -> Vec2 {
        let before = SYST::get_current();
        let tau = self.inner.tick(t, state);
        let after = SYST::get_current();
        self.counts += u64::from(before.wrapping_sub(after) & RELOAD);
        self.calls += 1;
        tau
    }
}

/// SysTick counts over a loop of exactly `iterations * 102` instructions (100 `nop`s, a
/// subtract and a branch): `(instructions, counts)`.
pub fn calibrate(iterations: u32) -> (u64, u64) {
    let before = SYST::get_current();
    let mut n = iterations;
    // SAFETY: only `nop`s and a register countdown; no memory, no stack.
    unsafe {
        core::arch::asm!(
            "2:",
            ".rept 100",
            "nop",
            ".endr",
            "subs {n}, #1",
            "bne 2b",
            n = inout(reg) n,
            options(nomem, nostack),
        );
    }
    let _ = n;
    let after = SYST::get_current();
    (
        u64::from(iterations) * 102,
        u64::from(before.wrapping_sub(after) & RELOAD),
    )
}

/// Runs Case 2's loop with `tick` among `obstacles`, printing its `result` and `cost`
/// lines tagged `name`.
pub fn case<W: Write, T: Tick>(out: &mut W, name: &str, obstacles: &[Obstacle], tick: T) {
    let arm: TwoLinkArm = case2::arm();
    let mut timed = Timed {
        inner: tick,
        counts: 0,
        calls: 0,
    };
    let report = run(&arm, obstacles, case2::start(), case2::goal(), &mut timed);
    let n = obstacles.len();
    let _ = writeln!(out, "result {name} obstacles={n} {report}");
    let _ = writeln!(
        out,
        "cost {name} obstacles={n} ticks={} counts={}",
        timed.calls, timed.counts
    );
}

/// Starts SysTick (free running from the core clock), opens semihosting stdout, prints the
/// header and the calibration line, runs `body` and exits QEMU with 0, or 1 when `body`
/// returned an error (printed).
pub fn main(
    name: &str,
    body: impl FnOnce(&mut hio::HostStream) -> Result<(), arm_dyn::ArmError>,
) -> ! {
    let mut cp = cortex_m::Peripherals::take().expect("peripherals");
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();
    let mut out = hio::hstdout().expect("semihosting stdout");
    let _ = writeln!(out, "{name} case2 maths={}", arm_dyn::elementary::MATHS);
    let (insns, counts) = calibrate(10_000);
    let _ = writeln!(out, "calibration insns={insns} counts={counts}");
    let status = match body(&mut out) {
        Ok(()) => debug::EXIT_SUCCESS,
        Err(e) => {
            // The variant only: formatting its value would link float printing (25 KiB).
            let _ = writeln!(out, "error {}", error_name(&e));
            debug::EXIT_FAILURE
        }
    };
    debug::exit(status);
    loop {
        cortex_m::asm::wfi();
    }
}

/// The parameter an [`arm_dyn::ArmError`] names, without its value.
fn error_name(e: &arm_dyn::ArmError) -> &'static str {
    use arm_dyn::ArmError::*;
    match *e {
        NonFinite { name, .. }
        | NotPositive { name, .. }
        | Negative { name, .. }
        | OutOfRange { name, .. }
        | TooFew { name, .. }
        | NotConvex { name, .. }
        | NotIncreasing { name, .. } => name,
        Singular { .. } => "singular matrix",
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    // Where, not the message: formatting it could link float printing.
    if let Ok(mut out) = hio::hstdout() {
        match info.location() {
            Some(l) => {
                let _ = writeln!(out, "panic at {}:{}", l.file(), l.line());
            }
            None => {
                let _ = writeln!(out, "panic");
            }
        }
    }
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
