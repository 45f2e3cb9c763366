//! [`TwoLinkArm::step`]: the arm's plant advanced by one integrator step, the torque held
//! constant over the step. It joins the model (below) and any [`Integrator`] (here);
//! it lives in `integrate/` so that `model/` never depends on the integrators.

use crate::integrate::integrator::Integrator;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};

impl TwoLinkArm {
    /// One step of `h` seconds of the arm under the torque `tau` (N m) held constant over
    /// the step (zero-order hold): `integrator` applied to
    /// `qddot = forward_dynamics(q, qdot, tau)`. `tau` is used as given; saturate it first
    /// ([`TwoLinkArm::saturate`]) to honour torque limits.
    #[inline]
    pub fn step<I: Integrator>(
        &self,
        integrator: &I,
        state: &ArmState,
        tau: Vec2,
        h: f64,
    ) -> ArmState {
        integrator.step(state, h, |s| self.forward_dynamics(s.q, s.qdot, tau))
    }
}
