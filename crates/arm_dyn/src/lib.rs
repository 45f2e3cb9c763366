//! # arm_dyn
//!
//! The plant, the geometry, the reactive controllers and the simulator of pyfuzzy.
//!
//! Frames and signs (SPEC.md section 1): the arm moves in a vertical plane, base at the
//! origin, x right, y up, gravity along -y. Joint angles are measured from the downward
//! vertical, positive counter-clockwise. Units are SI (m, rad, s, kg, N m).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;
pub mod state;

pub mod arm;
pub mod dynamics;
pub mod integrator;
pub mod kinematics;
pub mod rk4;
pub mod semi_implicit_euler;
pub mod trig;

pub mod link_capsules;
pub mod motion;
pub mod obstacle;
pub mod proximity;

pub mod controller;
pub mod cspace;
pub mod harmonic;
pub mod panels;

pub mod fuzzy_reactive;
pub mod khatib;
pub mod pd_gravity;

pub mod joint_limit;
pub mod metrics;
pub mod outcome;
pub mod self_collision;
pub mod simulator;
pub mod torque_shaping;
pub mod trajectory;
pub mod value_de;

pub mod any_controller;
pub mod scenario;
pub mod scene_gen;

pub use error::ArmError;
pub use state::{ArmState, Mat2, Point, Vec2};
pub use trig::Trig;

/// The README's Rust examples, compiled and run as doctests so they stay true.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;
