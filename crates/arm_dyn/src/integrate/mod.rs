//! Fixed-step integration of the arm's second-order system `qddot = f(q, qdot)`.
//!
//! The acceleration comes from a closure, typically
//! `|s| arm.forward_dynamics(s.q, s.qdot, tau)` with the torque `tau` held constant over
//! the step (zero-order hold, as a digital controller at 1 kHz applies it): the closure is
//! called at the intermediate stages of a multi-stage scheme with the same `tau`.
//! [`TwoLinkArm::step`] is that convenience.
//!
//! Schemes: [`Rk4`] (classic fourth order, 4 evaluations per step, the reference) and
//! [`SemiImplicitEuler`] (first order, 1 evaluation, symplectic for separable
//! Hamiltonians). [`Scheme`] selects one at run time (scenario files).

pub mod rk4;
pub mod semi_implicit_euler;

use crate::error::ArmError;
use crate::integrate::rk4::Rk4;
use crate::integrate::semi_implicit_euler::SemiImplicitEuler;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};
use serde::{Deserialize, Serialize};
use std::str::FromStr;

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

/// Run-time choice of an integrator (`"rk4"`, `"semi_implicit_euler"` in scenario files).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// [`Rk4`], the default.
    #[default]
    Rk4,
    /// [`SemiImplicitEuler`].
    SemiImplicitEuler,
}

impl Scheme {
    /// Both schemes.
    pub const ALL: [Scheme; 2] = [Scheme::Rk4, Scheme::SemiImplicitEuler];
}

impl Integrator for Scheme {
    #[inline]
    fn step<F: FnMut(&ArmState) -> Vec2>(&self, state: &ArmState, h: f64, accel: F) -> ArmState {
        match self {
            Scheme::Rk4 => Rk4.step(state, h, accel),
            Scheme::SemiImplicitEuler => SemiImplicitEuler.step(state, h, accel),
        }
    }

    fn name(&self) -> &'static str {
        match self {
            Scheme::Rk4 => Rk4.name(),
            Scheme::SemiImplicitEuler => SemiImplicitEuler.name(),
        }
    }

    fn order(&self) -> u32 {
        match self {
            Scheme::Rk4 => Rk4.order(),
            Scheme::SemiImplicitEuler => SemiImplicitEuler.order(),
        }
    }

    fn stages(&self) -> u32 {
        match self {
            Scheme::Rk4 => Rk4.stages(),
            Scheme::SemiImplicitEuler => SemiImplicitEuler.stages(),
        }
    }
}

impl FromStr for Scheme {
    type Err = ArmError;

    /// `"rk4"` or `"semi_implicit_euler"`; anything else is
    /// [`ArmError::OutOfRange`] named `"integrator"` (value NaN).
    fn from_str(s: &str) -> Result<Self, ArmError> {
        match s {
            "rk4" => Ok(Scheme::Rk4),
            "semi_implicit_euler" => Ok(Scheme::SemiImplicitEuler),
            _ => Err(ArmError::OutOfRange {
                name: "integrator",
                value: f64::NAN,
                expected: "\"rk4\" or \"semi_implicit_euler\"",
            }),
        }
    }
}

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
