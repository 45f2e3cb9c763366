//! The layouts of `TwoLinkArm` results: 2x2 matrices row-major, the coefficients
//! dict, the (q, qdot) pair of `step`.

use arm_dyn::model::arm::{Coefficients, TwoLinkArm};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Two numpy (2,) arrays.
pub type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// A 2x2 matrix row-major.
pub fn mat(m: arm_dyn::Mat2) -> [f64; 4] {
    [m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)]]
}

/// The dynamic coefficients {'a1', 'a2', 'a3', 'a4' (kg m^2), 'b1', 'b2' (kg m)}.
pub fn coefficients_dict<'py>(py: Python<'py>, c: &Coefficients) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in [
        ("a1", c.a1),
        ("a2", c.a2),
        ("a3", c.a3),
        ("a4", c.a4),
        ("b1", c.b1),
        ("b2", c.b2),
    ] {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// `repr(TwoLinkArm)`.
pub fn repr(arm: &TwoLinkArm) -> String {
    let c = arm.coefficients();
    let [l1, l2] = arm.lengths();
    format!(
        "TwoLinkArm(a1={:?}, a2={:?}, a3={:?}, a4={:?}, b1={:?}, b2={:?}, g={:?}, lengths=({l1:?}, {l2:?}), radius={:?})",
        c.a1,
        c.a2,
        c.a3,
        c.a4,
        c.b1,
        c.b2,
        arm.gravity_acceleration(),
        arm.radius()
    )
}
