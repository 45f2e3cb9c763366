//! The fixed-rate closed loop: settings, the simulator, torque shaping, the recorded
//! trajectory, the streaming metrics and how a run ended.
//!
//! * [`config`]: [`config::SimConfig`] and [`config::Limits`], the `[sim]` and `[limits]` tables.
//! * [`simulator`]: [`simulator::Simulator`], the loop and its variants.
//! * [`result`]: [`result::SimResult`], what a run returns.
//! * `contacts` (private): the contact episodes, the stop at a contact, the sweep bound.
//! * [`torque_shaping`]: optional low-pass filter and rate limit of the commanded torque.
//! * [`trajectory`]: the columnar record of a run.
//! * [`batch`]: many runs on a thread pool, in input order, with progress and cancel.
//! * [`cancel`]: a run that a flag set from another thread (Ctrl-C) ends within ticks.
//! * [`metrics`], [`outcome`]: what a run measured, and why it stopped.
//!
//! Without the `std` feature only [`torque_shaping`] is built (it is part of a control
//! tick on a microcontroller); the rest records into vectors and runs on threads.

pub mod torque_shaping;

#[cfg(feature = "std")]
pub mod batch;
#[cfg(feature = "std")]
pub mod cancel;
#[cfg(feature = "std")]
pub mod config;
#[cfg(feature = "std")]
mod contacts;
#[cfg(feature = "std")]
pub mod metrics;
#[cfg(feature = "std")]
pub mod outcome;
#[cfg(feature = "std")]
pub mod result;
#[cfg(feature = "std")]
pub mod simulator;
#[cfg(feature = "std")]
pub mod trajectory;
