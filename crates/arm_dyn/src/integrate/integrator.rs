//! The [`Integrator`] trait: one fixed step of `qddot = accel(state)`.

use crate::model::state::{ArmState, Vec2};

/// A fixed-step integrator of `qddot = accel(state)`.
pub trait Integrator {
    /// Advances `state` by one step of `h` seconds. `accel` returns the joint acceleration
    /// (rad/s^2) at a state; it may be called several times per step (stages).
    fn step<F: FnMut(&ArmState) -> Vec2>(&self, state: &ArmState, h: f64, accel: F) -> ArmState;

    /// A short lowercase name, e.g. `"rk4"`.
    fn name(&self) -> &'static str;

    /// The order of accuracy (global error `O(h^order)`).
    fn order(&self) -> u32;

    /// Evaluations of `accel` per step.
    fn stages(&self) -> u32;
}
