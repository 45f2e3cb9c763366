//! The harmonic-potential controller (`arm_dyn::control::harmonic`).

mod alloc;
mod bounds;
mod closed_loop;
mod field;
mod rebuild;
