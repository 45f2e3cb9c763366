//! # arm_firmware
//!
//! The paper's Case 2 closed loop (docs/design.md section 5) as a microcontroller runs it:
//! every 1 ms the firmware reads the joint state and the obstacle distances, computes the
//! fuzzy reactive torques (eq. 17) and writes them; between ticks the plant (the paper's
//! arm, RK4) moves under the held torque. Built for `thumbv7em-none-eabihf` (Cortex-M4F)
//! and run in QEMU (`mps2-an386`) by `make firmware-test`; `no_std`, no allocator.
//!
//! * [`case2`]: the scene, the gains, start, goal and the stop rules of the simulator's
//!   defaults (`SimConfig::default()`).
//! * [`closed_loop`]: the loop, generic over the control tick ([`closed_loop::Tick`]): the
//!   plant, contacts and self-collision at every step, the simulator's stop rules.
//! * [`tick64`]: the f64 tick, arm_dyn's own ([`arm_dyn::control::control_tick`] plus torque
//!   shaping): what the host simulator computes, bit for bit with the same maths.
//! * [`tick32`]: the single-precision tick (the M4F's FPU is single precision), with
//!   [`fmath`]'s `sin_cos` and `sqrt` that stay in the FPU.
//! * [`report`]: the result as one line of text, every float as its IEEE bits in hex.
//! * [`text`]: that line's writer, without `core::fmt` (flash).
//! * `runtime` (target only): SysTick as an instruction counter, semihosting, panics.
//!
//! Binaries: `case2_f64` and `case2_f32` (`src/bin/`), one per tick, so that each one's
//! size is what a firmware with that tick needs.
#![no_std]
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod case2;
pub mod closed_loop;
pub mod fmath;
pub mod report;
#[cfg(target_os = "none")]
pub mod runtime;
pub mod text;
pub mod tick32;
pub mod tick64;
