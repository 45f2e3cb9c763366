//! # arm_dyn
//!
//! The plant, the geometry, the reactive controllers and the simulator of pyfuzzy.
//!
//! Frames and signs (docs/design.md section 1): the arm moves in a vertical plane, base at the
//! origin, x right, y up, gravity along -y. Joint angles are measured from the downward
//! vertical, positive counter-clockwise. Units are SI (m, rad, s, kg, N m).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;

pub mod model;

pub mod integrate;

pub mod geometry;

pub mod control;

pub mod sim;

pub mod scenario;

pub use error::ArmError;
pub use model::state::{ArmState, Mat2, Point, Vec2};
pub use model::trig::Trig;

/// The README's Rust examples, compiled and run as doctests so they stay true.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;
