//! Integration tests of `arm_dyn::model` (and `arm_dyn::integrate`): the arm's parameters,
//! kinematics, dynamics and the fixed-step integrators.

mod dynamics_laws;
mod dynamics_parameters;
mod kinematics_laws;

use arm_dyn::{Mat2, Vec2};
use proptest::prelude::*;

/// Joint angles over more than a turn each (rad).
fn angles() -> impl Strategy<Value = Vec2> {
    (-7.0..7.0f64, -7.0..7.0f64).prop_map(|(a, b)| Vec2::new(a, b))
}

fn max_abs(m: &Mat2) -> f64 {
    m.iter().fold(0.0f64, |acc, v| acc.max(v.abs()))
}
