//! [`Scheme`]: the run-time choice between the integrators (scenario files), dispatching
//! to [`Rk4`] or [`SemiImplicitEuler`].

use crate::error::ArmError;
use crate::integrate::integrator::Integrator;
use crate::integrate::rk4::Rk4;
use crate::integrate::semi_implicit_euler::SemiImplicitEuler;
use crate::model::state::{ArmState, Vec2};
use core::str::FromStr;
use serde::{Deserialize, Serialize};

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
