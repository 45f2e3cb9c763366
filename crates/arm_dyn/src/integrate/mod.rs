//! Fixed-step integration of the arm's second-order system `qddot = f(q, qdot)`.
//!
//! The acceleration comes from a closure, typically
//! `|s| arm.forward_dynamics(s.q, s.qdot, tau)` with the torque `tau` held constant over
//! the step (zero-order hold, as a digital controller at 1 kHz applies it): the closure is
//! called at the intermediate stages of a multi-stage scheme with the same `tau`.
//! [`TwoLinkArm::step`](crate::model::arm::TwoLinkArm::step) is that convenience.
//!
//! Bottom-up, each file depending only on those before it:
//!
//! * [`integrator`]: the [`Integrator`] trait.
//! * [`rk4`]: [`rk4::Rk4`] (classic fourth order, 4 evaluations per step, the reference).
//! * [`semi_implicit_euler`]: [`semi_implicit_euler::SemiImplicitEuler`] (first order,
//!   1 evaluation, symplectic for separable Hamiltonians).
//! * [`scheme`]: [`Scheme`], the run-time choice of one of them (scenario files).
//! * `arm_step`: `TwoLinkArm::step`, any integrator applied to the arm's forward dynamics.
//!
//! This file only declares the modules and re-exports [`Integrator`] and [`Scheme`].

mod arm_step;
pub mod integrator;
pub mod rk4;
pub mod scheme;
pub mod semi_implicit_euler;

pub use integrator::Integrator;
pub use scheme::Scheme;
