//! The result classes of the distance queries: `Separation` (arm_dyn's
//! `geometry::separation`), `LinkProximity`, `JointDistance` (`geometry::proximity`) and
//! `LinkDistances`.

use arm_dyn::geometry::proximity::{self, JointDistance, LinkProximity};
use arm_dyn::geometry::separation::Separation;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyType};

use crate::convert::{finite, point_out, vec2_out};
use crate::errors::input_err;
use crate::travel::{from_state, reduce, state, Reduced};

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

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PySeparation>()
            .map(|o| o.get().sep == self.sep)
            .unwrap_or(false)
    }
    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().sep)?)
    }
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let v: Separation = from_state(cls.py(), state, "Separation")?;
        Ok(separation(v))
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
    lp: LinkProximity,
}

#[pymethods]
impl PyLinkProximity {
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyLinkProximity>()
            .map(|o| o.get().lp == self.lp)
            .unwrap_or(false)
    }
    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().lp)?)
    }
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let v: LinkProximity = from_state(cls.py(), state, "LinkProximity")?;
        Python::attach(|py| link_proximity(py, &v))
    }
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
        lp: *lp,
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

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyJointDistance>()
            .map(|o| o.get().jd == self.jd)
            .unwrap_or(false)
    }
    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().jd)?)
    }
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let v: JointDistance = from_state(cls.py(), state, "JointDistance")?;
        Ok(joint_distance(&v))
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

/// What `LinkDistances` holds, as a serde record (its pickled state and its `==`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistancesRecord {
    /// Joint 1's distance (None: nothing sensed).
    #[serde(default)]
    pub joint1: Option<JointDistance>,
    /// Joint 2's distance.
    #[serde(default)]
    pub joint2: Option<JointDistance>,
    /// Link 1's nearest obstacle.
    #[serde(default)]
    pub link1: Option<LinkProximity>,
    /// Link 2's nearest obstacle.
    #[serde(default)]
    pub link2: Option<LinkProximity>,
    /// Signed clipped distances (m; inf where nothing is sensed).
    pub d: [f64; 2],
    /// Clearances (m; inf where nothing is sensed).
    pub clearance: [f64; 2],
    /// Sides (-1 left, +1 right, 0 where nothing is sensed).
    pub side: [f64; 2],
}

/// Per-joint distances of one configuration: `joints` ([JointDistance or None] x 2),
/// `links` ([LinkProximity or None] x 2, the nearest obstacle per link), and the arrays
/// `d` (signed clipped distances, m; inf where nothing is sensed), `clearance` (m, inf
/// where nothing is sensed), `side` (-1 left, +1 right, 0 where nothing is sensed).
#[pyclass(frozen, module = "pyfuzzy", name = "LinkDistances")]
pub struct PyLinkDistances {
    #[pyo3(get)]
    joints: Py<PyList>,
    #[pyo3(get)]
    links: Py<PyList>,
    #[pyo3(get)]
    d: Py<PyAny>,
    #[pyo3(get)]
    clearance: Py<PyAny>,
    #[pyo3(get)]
    side: Py<PyAny>,
    rec: DistancesRecord,
}

/// The Python record of `rec`.
pub fn link_distances_object(py: Python<'_>, rec: DistancesRecord) -> PyResult<PyLinkDistances> {
    let mut joints: Vec<Py<PyAny>> = Vec::new();
    for j in [rec.joint1, rec.joint2] {
        match j {
            None => joints.push(py.None()),
            Some(j) => joints.push(Py::new(py, joint_distance(&j))?.into_any()),
        }
    }
    let mut links: Vec<Py<PyAny>> = Vec::new();
    for l in [rec.link1, rec.link2] {
        match l {
            None => links.push(py.None()),
            Some(l) => links.push(Py::new(py, link_proximity(py, &l)?)?.into_any()),
        }
    }
    Ok(PyLinkDistances {
        joints: PyList::new(py, joints)?.unbind(),
        links: PyList::new(py, links)?.unbind(),
        d: PyArray1::from_slice(py, &rec.d).into_any().unbind(),
        clearance: PyArray1::from_slice(py, &rec.clearance).into_any().unbind(),
        side: PyArray1::from_slice(py, &rec.side).into_any().unbind(),
        rec,
    })
}

#[pymethods]
impl PyLinkDistances {
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyLinkDistances>()
            .map(|o| o.get().rec == self.rec)
            .unwrap_or(false)
    }
    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().rec)?)
    }
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let rec: DistancesRecord = from_state(cls.py(), state, "LinkDistances")?;
        link_distances_object(cls.py(), rec)
    }
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "LinkDistances(d={}, clearance={}, side={})",
            self.d.bind(py),
            self.clearance.bind(py),
            self.side.bind(py)
        )
    }
}
