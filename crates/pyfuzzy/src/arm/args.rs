//! The arguments of `TwoLinkArm`'s constructors and methods that are more than a
//! 2-vector: the physical parameters with their defaults (arm_dyn's), the link index.

use arm_dyn::integrate::Scheme;
use arm_dyn::model::arm::PhysicalParams;
use arm_dyn::model::kinematics::Link;
use arm_dyn::ArmState;
use pyo3::prelude::*;

use crate::convert::pair;
use crate::errors::{input_err, input_value_err, raise, Class};

/// `step`'s `integrator`: an `ArmError` naming the argument and its text (not "got NaN").
pub fn integrator_arg(py: Python<'_>, integrator: &str) -> PyResult<Scheme> {
    integrator.parse().map_err(|_| {
        raise(
            py,
            Class::Arm,
            format!("integrator must be 'rk4' or 'semi_implicit_euler', got {integrator:?}"),
            "OutOfRange",
            Some("integrator"),
            None,
        )
    })
}

/// A step from finite inputs whose state is not finite (h = 1e200) is refused naming
/// `h`: never NaN out.
pub fn check_step(next: &ArmState, h: f64) -> PyResult<()> {
    if next.is_finite() {
        return Ok(());
    }
    Err(input_value_err(
        "h",
        h,
        format!("`h` = {h:e} makes the step diverge (non-finite state): take smaller steps"),
    ))
}

/// A pair argument that may be left out (None): `default` then.
fn pair_or(name: &str, obj: Option<&Bound<'_, PyAny>>, default: [f64; 2]) -> PyResult<[f64; 2]> {
    match obj {
        None => Ok(default),
        Some(o) if o.is_none() => Ok(default),
        Some(o) => pair(name, o),
    }
}

/// The arguments of `TwoLinkArm.from_physical` as arm_dyn's `PhysicalParams`; a pair
/// left out (None) takes its value from `PhysicalParams::uniform_rods` (COM mid-link,
/// uniform-rod inertias, no rotor inertia, no friction).
pub fn physical_params(
    masses: &Bound<'_, PyAny>,
    lengths: &Bound<'_, PyAny>,
    com: Option<&Bound<'_, PyAny>>,
    inertias: Option<&Bound<'_, PyAny>>,
    rotor_inertias: Option<&Bound<'_, PyAny>>,
    friction: Option<&Bound<'_, PyAny>>,
    gravity: f64,
) -> PyResult<PhysicalParams> {
    let masses = pair("masses", masses)?;
    let lengths = pair("lengths", lengths)?;
    let rods = PhysicalParams::uniform_rods(masses, lengths);
    Ok(PhysicalParams {
        com: pair_or("com", com, rods.com)?,
        inertias: pair_or("inertias", inertias, rods.inertias)?,
        rotor_inertias: pair_or("rotor_inertias", rotor_inertias, rods.rotor_inertias)?,
        friction: pair_or("friction", friction, rods.friction)?,
        gravity,
        ..rods
    })
}

/// The `link` argument: 0 (the first link) or 1 (the second).
pub fn link_arg(link: i64) -> PyResult<Link> {
    match link {
        0 => Ok(Link::First),
        1 => Ok(Link::Second),
        other => Err(input_err(format!("`link` must be 0 or 1, got {other}"))),
    }
}
