//! Semi-implicit (symplectic) Euler for `qddot = f(q, qdot)`.

use crate::integrate::integrator::Integrator;
use crate::model::state::{ArmState, Vec2};

/// Semi-implicit Euler: velocity first, then position with the new velocity,
///
/// ```text
/// qdot' = qdot + h f(q, qdot)
/// q'    = q + h qdot'
/// ```
///
/// First order, one evaluation of `f` per step. Symplectic for separable Hamiltonians
/// (constant `M`); the arm's `M(q2)` makes this form only nearly so, but without torque
/// and friction its energy error stays bounded and oscillating instead of drifting
/// (weaker than [`crate::integrate::rk4::Rk4`]; see `tests/dynamics_laws.rs`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SemiImplicitEuler;

impl Integrator for SemiImplicitEuler {
    #[inline]
    fn step<F: FnMut(&ArmState) -> Vec2>(
        &self,
        state: &ArmState,
        h: f64,
        mut accel: F,
    ) -> ArmState {
        let qdot = state.qdot + accel(state) * h;
        ArmState::new(state.q + qdot * h, qdot)
    }

    fn name(&self) -> &'static str {
        "semi_implicit_euler"
    }

    fn order(&self) -> u32 {
        1
    }

    fn stages(&self) -> u32 {
        1
    }
}
