//! The classic fourth-order Runge-Kutta scheme for `qddot = f(q, qdot)`.

use crate::integrate::integrator::Integrator;
use crate::model::state::{ArmState, Vec2};

/// Classic RK4 on the first-order form `x = (q, qdot)`, `xdot = (qdot, f(x))`:
///
/// ```text
/// k1 = f(q,                  v)
/// k2 = f(q + h/2 v,          v + h/2 k1)
/// k3 = f(q + h/2 (v + h/2 k1), v + h/2 k2)
/// k4 = f(q + h (v + h/2 k2), v + h k3)
/// q' = q + h v + h^2/6 (k1 + k2 + k3)
/// v' = v + h/6 (k1 + 2 k2 + 2 k3 + k4)
/// ```
///
/// (the position stages `v + h/2 k_i` are the velocity stages, substituted). Global error
/// `O(h^4)`; not symplectic, so energy drifts slowly (measured on the paper's arm: see
/// `tests/dynamics_laws.rs`). 4 evaluations of `f` per step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rk4;

impl Integrator for Rk4 {
    #[inline]
    fn step<F: FnMut(&ArmState) -> Vec2>(
        &self,
        state: &ArmState,
        h: f64,
        mut accel: F,
    ) -> ArmState {
        let (q, v) = (state.q, state.qdot);
        let hh = 0.5 * h;
        let k1 = accel(state);
        let v2 = v + k1 * hh;
        let k2 = accel(&ArmState::new(q + v * hh, v2));
        let v3 = v + k2 * hh;
        let k3 = accel(&ArmState::new(q + v2 * hh, v3));
        let v4 = v + k3 * h;
        let k4 = accel(&ArmState::new(q + v3 * h, v4));
        ArmState::new(
            q + (v + v2 * 2.0 + v3 * 2.0 + v4) * (h / 6.0),
            v + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0),
        )
    }

    fn name(&self) -> &'static str {
        "rk4"
    }

    fn order(&self) -> u32 {
        4
    }

    fn stages(&self) -> u32 {
        4
    }
}
