//! The result classes of the distance queries: `Separation` (arm_dyn's
//! `geometry::separation`), `LinkProximity`, `JointDistance` (`geometry::proximity`) and
//! `LinkDistances`.

use arm_dyn::geometry::proximity::{self, JointDistance, LinkProximity};
use arm_dyn::geometry::separation::Separation;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::convert::{finite, point_out, vec2_out};
use crate::errors::input_err;

/// How far a link capsule (or a point) is from an obstacle, and where (m, base frame).
#[pyclass(frozen, module = "pyfuzzy", name = "Separation")]
pub struct PySeparation {
    /// Gap (m) between the capsule's surface and the obstacle, >= 0 (0 when touching
    /// or overlapping).
    #[pyo3(get)]
    distance: f64,
    /// Penetration depth (m) when overlapping, else 0.
    #[pyo3(get)]
    penetration: f64,
    /// Signed distance distance - penetration (m).
    #[pyo3(get)]
    signed_distance: f64,
    sep: Separation,
}

#[pymethods]
impl PySeparation {
    /// Closest point on the link's axis (m).
    #[getter]
    fn point_on_link<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_out(py, self.sep.point_on_link)
    }
    /// Closest point on the obstacle's boundary (m).
    #[getter]
    fn point_on_obstacle<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_out(py, self.sep.point_on_obstacle)
    }
    /// Unit vector from the link toward the obstacle.
    #[getter]
    fn normal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec2_out(py, self.sep.normal)
    }
    /// True when overlapping (penetration > 0).
    #[getter]
    fn overlapping(&self) -> bool {
        self.sep.is_overlapping()
    }
    fn __repr__(&self) -> String {
        format!(
            "Separation(distance={:?}, penetration={:?})",
            self.distance, self.penetration
        )
    }
}

/// The Python record of `s`.
pub fn separation(s: Separation) -> PySeparation {
    PySeparation {
        distance: s.distance,
        penetration: s.penetration,
        signed_distance: s.signed_distance(),
        sep: s,
    }
}

/// The nearest obstacle to one link: `obstacle` (index in the list given) and its
/// `separation`.
#[pyclass(frozen, module = "pyfuzzy", name = "LinkProximity")]
pub struct PyLinkProximity {
    #[pyo3(get)]
    obstacle: usize,
    #[pyo3(get)]
    separation: Py<PySeparation>,
}

#[pymethods]
impl PyLinkProximity {
    fn __repr__(&self, py: Python<'_>) -> String {
        let s = self.separation.get();
        let _ = py;
        format!(
            "LinkProximity(obstacle={}, distance={:?}, penetration={:?})",
            self.obstacle, s.distance, s.penetration
        )
    }
}

/// The Python record of `lp`.
pub fn link_proximity(py: Python<'_>, lp: &LinkProximity) -> PyResult<PyLinkProximity> {
    Ok(PyLinkProximity {
        obstacle: lp.obstacle,
        separation: Py::new(py, separation(lp.separation))?,
    })
}

/// What one joint controller sees (docs/design.md section 3): the clearance d_o (m) to the
/// nearest obstacle of the links it drives, the side (-1.0 left: a positive torque
/// moves the link toward it; +1.0 right), which link (0 or 1) and obstacle, and the
/// closest points (m).
#[pyclass(frozen, module = "pyfuzzy", name = "JointDistance")]
pub struct PyJointDistance {
    #[pyo3(get)]
    clearance: f64,
    #[pyo3(get)]
    side: f64,
    #[pyo3(get)]
    link: usize,
    #[pyo3(get)]
    obstacle: usize,
    jd: JointDistance,
}

#[pymethods]
impl PyJointDistance {
    /// Closest point on the link's axis (m).
    #[getter]
    fn point_on_link<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_out(py, self.jd.point_on_link)
    }
    /// Closest point on the obstacle (m).
    #[getter]
    fn point_on_obstacle<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_out(py, self.jd.point_on_obstacle)
    }
    /// eq. (11) clipped: side * max(clearance - approach, 0) (m); -0.0 on the left
    /// within the approach distance.
    fn signed_clipped(
        &self,
        #[pyo3(from_py_with = crate::convert::real::approach)] approach: f64,
    ) -> PyResult<f64> {
        let a = finite("approach", approach)?;
        if a < 0.0 {
            return Err(input_err(format!("`approach` must be >= 0, got {a}")));
        }
        Ok(proximity::signed_clipped_distance(&self.jd, a))
    }
    fn __repr__(&self) -> String {
        format!(
            "JointDistance(clearance={:?}, side={:?}, link={}, obstacle={})",
            self.clearance, self.side, self.link, self.obstacle
        )
    }
}

/// The Python record of `j`.
pub fn joint_distance(j: &JointDistance) -> PyJointDistance {
    PyJointDistance {
        clearance: j.clearance,
        side: j.side,
        link: j.link,
        obstacle: j.obstacle,
        jd: *j,
    }
}

/// Per-joint distances of one configuration: `joints` ([JointDistance or None] x 2),
/// `links` ([LinkProximity or None] x 2, the nearest obstacle per link), and the arrays
/// `d` (signed clipped distances, m; inf where nothing is sensed), `clearance` (m, inf
/// where nothing is sensed), `side` (-1 left, +1 right, 0 where nothing is sensed).
#[pyclass(frozen, module = "pyfuzzy", name = "LinkDistances")]
pub struct PyLinkDistances {
    #[pyo3(get)]
    pub(super) joints: Py<PyList>,
    #[pyo3(get)]
    pub(super) links: Py<PyList>,
    #[pyo3(get)]
    pub(super) d: Py<PyAny>,
    #[pyo3(get)]
    pub(super) clearance: Py<PyAny>,
    #[pyo3(get)]
    pub(super) side: Py<PyAny>,
}

#[pymethods]
impl PyLinkDistances {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "LinkDistances(d={}, clearance={}, side={})",
            self.d.bind(py),
            self.clearance.bind(py),
            self.side.bind(py)
        )
    }
}
