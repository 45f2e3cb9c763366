//! What the firmware binaries share on the target: SysTick as an instruction counter under
//! QEMU's `-icount`, its calibration, semihosting output and exit status, the panic handler.
//!
//! Under `qemu-system-arm -icount shift=0` each guest instruction advances the virtual clock
//! by 1 ns and SysTick runs from the 25 MHz CPU clock, so one count is 40 instructions
//! ([`calibrate`] measures the ratio instead of assuming it). Instructions are a proxy for
//! cycles: QEMU models no pipeline, no wait states, no FPU or soft-float latencies.
#![allow(unsafe_code)]

use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Vec2};
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_semihosting::{debug, hio};

use crate::case2;
use crate::closed_loop::{run, Tick};
use crate::text::Line;

/// Writes `line` and a newline to `out` (semihosting errors ignored: nowhere to report).
#[inline(never)]
fn emit(out: &mut hio::HostStream, line: &mut Line) {
    line.str("\n");
    let _ = out.write_all(line.as_bytes());
}

/// Bytes of stack below `main`'s frame painted with [`MARK`] at start, to find the stack's
/// high-water mark at the end ([`stack_peak`]); far more than the firmware uses.
const PAINT: usize = 64 * 1024;
/// Bytes painted below the caller of each tick, to find the tick's own stack use.
const TICK_PAINT: usize = 4 * 1024;
/// The paint.
const MARK: u32 = 0x5AA5_C33C;

extern "C" {
    /// The initial stack pointer (top of RAM), from cortex-m-rt's link.x.
    static _stack_start: u32;
}

/// Paints `bytes` below the current stack pointer (less a margin for this function's own
/// frame) with [`MARK`]; returns the lowest painted address.
#[inline(never)]
fn paint_stack(bytes: usize) -> usize {
    let sp = cortex_m::register::msp::read() as usize;
    let lo = sp - bytes;
    let mut a = lo;
    while a < sp - 64 {
        // SAFETY: unused stack below the stack pointer (no interrupt handler is enabled,
        // so nothing else runs there), word aligned, inside the board's RAM.
        unsafe { core::ptr::write_volatile(a as *mut u32, MARK) };
        a += 4;
    }
    lo
}

/// The lowest address from `lo` (painted by [`paint_stack`]) up to `top` that no longer
/// holds [`MARK`]: how deep the stack went since.
fn lowest_touched(lo: usize, top: usize) -> usize {
    let mut a = lo;
    // SAFETY: reads of the painted region, word aligned, inside the board's RAM.
    while a < top && unsafe { core::ptr::read_volatile(a as *const u32) } == MARK {
        a += 4;
    }
    a
}

/// Bytes of stack used so far at most, from the top of RAM (`lo` from [`paint_stack`]).
fn stack_peak(lo: usize) -> usize {
    // Only the address of the linker symbol is taken (no read).
    let top = core::ptr::addr_of!(_stack_start) as usize;
    top - lowest_touched(lo, top)
}

/// SysTick's counter is 24 bits, counting down from the reload value.
const RELOAD: u32 = 0x00FF_FFFF;

/// A tick timed with SysTick: counts summed over every call; and the most stack any call
/// took below its caller (painted before each call, outside the timed span).
pub struct Timed<T> {
    inner: T,
    counts: u64,
    calls: u64,
    stack: usize,
}

impl<T: Tick> Tick for Timed<T> {
    fn tick(&mut self, t: f64, state: &ArmState) -> Vec2 {
        let sp = cortex_m::register::msp::read() as usize;
        let lo = paint_stack(TICK_PAINT);
        let before = SYST::get_current();
        let tau = self.inner.tick(t, state);
        let after = SYST::get_current();
        self.stack = self.stack.max(sp - lowest_touched(lo, sp));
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

/// Runs Case 2's loop with `tick` among `obstacles`, printing its `result`, `cost` and
/// `tick_stack` (the most stack one tick used, and the tick's own size: its configuration
/// and memory) lines tagged `name`. Not inlined: one copy of the loop for both scenes.
#[inline(never)]
pub fn case<T: Tick>(out: &mut hio::HostStream, name: &str, obstacles: &[Obstacle], tick: T) {
    let arm: TwoLinkArm = case2::arm();
    let mut timed = Timed {
        inner: tick,
        counts: 0,
        calls: 0,
        stack: 0,
    };
    let report = run(&arm, obstacles, case2::start(), case2::goal(), &mut timed);
    let n = obstacles.len() as u64;
    let mut line = Line::new();
    line.str("result ")
        .str(name)
        .str(" obstacles=")
        .dec(n)
        .str(" ");
    report.write(&mut line);
    emit(out, &mut line);
    let mut line = Line::new();
    line.str("cost ").str(name).str(" obstacles=").dec(n);
    line.str(" ticks=")
        .dec(timed.calls)
        .str(" counts=")
        .dec(timed.counts);
    emit(out, &mut line);
    let mut line = Line::new();
    line.str("tick_stack ").str(name).str(" obstacles=").dec(n);
    line.str(" bytes=").dec(timed.stack as u64);
    line.str(" state=").dec(core::mem::size_of::<T>() as u64);
    emit(out, &mut line);
}

/// Paints the stack, starts SysTick (free running from the core clock), opens semihosting
/// stdout, prints the header and the calibration line, runs `body`, prints the stack's
/// high-water mark (`stack bytes=<n>`, from the top of RAM) and exits QEMU with 0, or 1
/// when `body` returned an error (printed).
pub fn main(
    name: &str,
    body: impl FnOnce(&mut hio::HostStream) -> Result<(), arm_dyn::ArmError>,
) -> ! {
    let painted = paint_stack(PAINT);
    // No `expect`: its message would link core::fmt; without these there is no output.
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        halt(debug::EXIT_FAILURE)
    };
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();
    let Ok(mut out) = hio::hstdout() else {
        halt(debug::EXIT_FAILURE)
    };
    let mut line = Line::new();
    line.str(name)
        .str(" case2 maths=")
        .str(arm_dyn::elementary::MATHS);
    emit(&mut out, &mut line);
    let (insns, counts) = calibrate(10_000);
    let mut line = Line::new();
    line.str("calibration insns=")
        .dec(insns)
        .str(" counts=")
        .dec(counts);
    emit(&mut out, &mut line);
    let status = match body(&mut out) {
        Ok(()) => debug::EXIT_SUCCESS,
        Err(e) => {
            // The variant only: formatting its value would link float printing (25 KiB).
            let mut line = Line::new();
            line.str("error ").str(error_name(&e));
            emit(&mut out, &mut line);
            debug::EXIT_FAILURE
        }
    };
    let mut line = Line::new();
    line.str("stack bytes=").dec(stack_peak(painted) as u64);
    emit(&mut out, &mut line);
    halt(status)
}

/// Exits QEMU with `status` (semihosting), or waits forever on a target without a host.
fn halt(status: debug::ExitStatus) -> ! {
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
    // Where, not the message: formatting it would link core::fmt and could link float
    // printing.
    if let Ok(mut out) = hio::hstdout() {
        let mut line = Line::new();
        line.str("panic");
        if let Some(l) = info.location() {
            line.str(" at ")
                .str(l.file())
                .str(":")
                .dec(u64::from(l.line()));
        }
        emit(&mut out, &mut line);
    }
    halt(debug::EXIT_FAILURE)
}
