//! # arm_dyn
//!
//! The plant, the geometry, the reactive controllers and the simulator of pyfuzzy.
//!
//! Frames and signs (docs/design.md section 1): the arm moves in a vertical plane, base at the
//! origin, x right, y up, gravity along -y. Joint angles are measured from the downward
//! vertical, positive counter-clockwise. Units are SI (m, rad, s, kg, N m).
//!
//! Without the default `std` feature the crate is `no_std` with no allocator: the control
//! tick (model/, integrate/, geometry/ with closed-form distances for every shape,
//! control/ except the harmonic field and the configuration enum, sim/torque_shaping)
//! stays; the simulator, scenarios, TOML, parry and rayon go (Cargo.toml `[features]`).
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;

pub mod elementary;

pub mod model;

pub mod integrate;

pub mod geometry;

pub mod control;

pub mod sim;

#[cfg(feature = "std")]
pub mod scenario;

#[cfg(test)]
mod test_rng;

pub use error::ArmError;
pub use model::state::{ArmState, Mat2, Point, Vec2};
pub use model::trig::Trig;

/// The README's Rust examples, compiled and run as doctests so they stay true.
#[cfg(all(doctest, feature = "std"))]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;
