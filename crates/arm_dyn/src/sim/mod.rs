//! The fixed-rate closed loop: settings, the simulator, torque shaping, the recorded
//! trajectory, the streaming metrics and how a run ended.
//!
//! * [`simulator`]: [`simulator::Simulator`], [`simulator::SimConfig`], [`simulator::Limits`].
//! * [`torque_shaping`]: optional low-pass filter and rate limit of the commanded torque.
//! * [`trajectory`]: the columnar record of a run.
//! * [`metrics`], [`outcome`]: what a run measured, and why it stopped.

pub mod metrics;
pub mod outcome;
pub mod simulator;
pub mod torque_shaping;
pub mod trajectory;
