//! `Obstacle` and its subclasses `Disk`, `Box` and `Polygon` (arm_dyn's
//! `geometry::obstacle`), and the conversions of obstacles between Rust and Python.

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::{capsule_obstacle, point_obstacle};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, ObstacleConfig, ObstacleConfigError, Shape};
use arm_dyn::Point;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyType;

use super::motion::{motion_arg, motion_kind, PyMotion};
use super::results::{separation, PySeparation};
use crate::convert::{
    array_out, finite, map_elementwise, point, point_out, points, type_name, vec2, vec2_out,
};
use crate::errors::{arm_err, type_err};
use crate::travel::{from_state, reduce, state, Reduced};

/// A rigid convex obstacle (`Disk`, `Box` or `Polygon`) whose reference point moves by a
/// `Motion` (translation only). Base frame, m; angles rad, CCW from +x.
///
/// `name` is an optional label (a scenario's `obstacles[i].name`); it takes part in `==`
/// and in pickling, not in the geometry.
#[pyclass(subclass, frozen, module = "pyfuzzy", name = "Obstacle")]
pub struct PyObstacle {
    pub inner: Obstacle,
    pub name: Option<String>,
}

impl PyObstacle {
    /// The obstacle's `[[obstacles]]` table (`ObstacleConfig`).
    pub fn config(&self) -> ObstacleConfig {
        ObstacleConfig::of(&self.inner, self.name.clone())
    }
}

/// A disk: `Disk(center, radius, motion=None, name=None)` (m).
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Disk")]
pub struct PyDisk;

/// An oriented box: `Box(center, half_extents, angle=0.0, motion=None, name=None)`: half side
/// lengths along its own axes (m), rotated by `angle` (rad, CCW; 0 = axis aligned).
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Box")]
pub struct PyBox;

/// A convex polygon: `Polygon(vertices, center=(0, 0), motion=None, name=None)`: vertices (n, 2)
/// (m) relative to the reference point `center`, counter-clockwise, strictly convex.
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Polygon")]
pub struct PyPolygon;

fn obstacle_init(
    o: Result<Obstacle, arm_dyn::ArmError>,
    motion: Motion,
    name: Option<String>,
) -> PyResult<PyClassInitializer<PyObstacle>> {
    let o = o.map_err(arm_err)?.with_motion(motion).map_err(arm_err)?;
    Ok(PyClassInitializer::from(PyObstacle { inner: o, name }))
}

/// A Python object of the right subclass for `o` (labelled `name`).
pub fn obstacle_object(py: Python<'_>, o: Obstacle, name: Option<String>) -> PyResult<Py<PyAny>> {
    let kind = o.shape().clone();
    let base = PyClassInitializer::from(PyObstacle { inner: o, name });
    Ok(match kind {
        Shape::Disk { .. } => Py::new(py, base.add_subclass(PyDisk))?.into_any(),
        Shape::Box { .. } => Py::new(py, base.add_subclass(PyBox))?.into_any(),
        Shape::Polygon { .. } => Py::new(py, base.add_subclass(PyPolygon))?.into_any(),
    })
}

#[pymethods]
impl PyDisk {
    #[new]
    #[pyo3(signature = (center, radius, motion = None, name = None))]
    fn new(
        center: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::radius)] radius: f64,
        motion: Option<&Bound<'_, PyAny>>,
        name: Option<String>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = point("center", center)?;
        let o = obstacle_init(Obstacle::disk(c, radius), motion_arg(motion)?, name)?;
        Ok(o.add_subclass(PyDisk))
    }
}

#[pymethods]
impl PyBox {
    #[new]
    #[pyo3(signature = (center, half_extents, angle = 0.0, motion = None, name = None))]
    fn new(
        center: &Bound<'_, PyAny>,
        half_extents: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::angle)] angle: f64,
        motion: Option<&Bound<'_, PyAny>>,
        name: Option<String>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = point("center", center)?;
        let h = vec2("half_extents", half_extents)?;
        let o = obstacle_init(Obstacle::boxed(c, h, angle), motion_arg(motion)?, name)?;
        Ok(o.add_subclass(PyBox))
    }
}

#[pymethods]
impl PyPolygon {
    #[new]
    #[pyo3(signature = (vertices, center = None, motion = None, name = None))]
    fn new(
        vertices: &Bound<'_, PyAny>,
        center: Option<&Bound<'_, PyAny>>,
        motion: Option<&Bound<'_, PyAny>>,
        name: Option<String>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = match center {
            None => Point::origin(),
            Some(o) if o.is_none() => Point::origin(),
            Some(o) => point("center", o)?,
        };
        let v = points("vertices", vertices)?;
        let o = obstacle_init(Obstacle::polygon(c, v), motion_arg(motion)?, name)?;
        Ok(o.add_subclass(PyPolygon))
    }
}

#[pymethods]
impl PyObstacle {
    /// 'disk', 'box' or 'polygon'.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner.shape() {
            Shape::Disk { .. } => "disk",
            Shape::Box { .. } => "box",
            Shape::Polygon { .. } => "polygon",
        }
    }

    /// The reference point's initial position (m).
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_out(py, self.inner.center())
    }

    /// Disk radius (m), or None.
    #[getter]
    fn radius(&self) -> Option<f64> {
        match self.inner.shape() {
            Shape::Disk { radius } => Some(*radius),
            Shape::Box { .. } | Shape::Polygon { .. } => None,
        }
    }

    /// Box half side lengths (m), or None.
    #[getter]
    fn half_extents<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        match self.inner.shape() {
            Shape::Box { half_extents, .. } => Some(vec2_out(py, *half_extents)),
            Shape::Disk { .. } | Shape::Polygon { .. } => None,
        }
    }

    /// Orientation of the local frame (rad): the box's angle, 0 otherwise.
    #[getter]
    fn angle(&self) -> f64 {
        self.inner.shape().angle()
    }

    /// Polygon vertices relative to the reference point (n, 2) (m), or None.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        match self.inner.shape() {
            Shape::Polygon { vertices } => {
                let flat: Vec<f64> = vertices.iter().flat_map(|p| [p.x, p.y]).collect();
                Ok(Some(array_out(py, &[vertices.len(), 2], flat)?))
            }
            Shape::Disk { .. } | Shape::Box { .. } => Ok(None),
        }
    }

    /// Radius (m) of the smallest disk about the reference point containing the shape.
    #[getter]
    fn bounding_radius(&self) -> f64 {
        self.inner.bounding_radius()
    }

    /// The motion.
    #[getter]
    fn motion(&self) -> PyMotion {
        PyMotion {
            inner: self.inner.motion().clone(),
        }
    }

    /// The same obstacle with another motion.
    fn with_motion(&self, py: Python<'_>, motion: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let m = motion_arg(Some(motion))?;
        let o = self.inner.clone().with_motion(m).map_err(arm_err)?;
        obstacle_object(py, o, self.name.clone())
    }

    /// Position (m) of the reference point at time t (s; float or array -> (..., 2)).
    fn position_at<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = &self.inner;
        let x = map_elementwise(py, ["t"], [t], |[t]| o.position_at(t).x)?;
        let y = map_elementwise(py, ["t"], [t], |[t]| o.position_at(t).y)?;
        stack2(py, &x, &y)
    }

    /// Velocity (m/s) at time t (s; float or array -> (..., 2)).
    fn velocity_at<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = &self.inner;
        let x = map_elementwise(py, ["t"], [t], |[t]| o.velocity_at(t).x)?;
        let y = map_elementwise(py, ["t"], [t], |[t]| o.velocity_at(t).y)?;
        stack2(py, &x, &y)
    }

    /// Separation of the capsule of axis a-b and radius (m) from the obstacle at t (s).
    #[pyo3(signature = (a, b, radius, t = 0.0))]
    fn capsule_separation(
        &self,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::radius)] radius: f64,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<PySeparation> {
        let cap = LinkCapsule::try_new(point("a", a)?, point("b", b)?, radius).map_err(arm_err)?;
        Ok(separation(capsule_obstacle(
            &cap,
            &self.inner,
            finite("t", t)?,
        )))
    }

    /// Separation of the point p (m) from the obstacle at t (s): `distance` is its
    /// clearance (0 inside), `penetration` its depth inside.
    #[pyo3(signature = (p, t = 0.0))]
    fn point_separation(
        &self,
        p: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<PySeparation> {
        Ok(separation(point_obstacle(
            point("p", p)?,
            &self.inner,
            finite("t", t)?,
        )))
    }

    /// The label (None when unnamed).
    #[getter]
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyObstacle>()
            .map(|o| o.get().inner == self.inner && o.get().name == self.name)
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: the obstacle's `[[obstacles]]` table, built back exactly.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().config())?)
    }

    /// An obstacle (of the right subclass) from its `[[obstacles]]` table.
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let c: ObstacleConfig = from_state(cls.py(), state, "Obstacle")?;
        let o = c.build().map_err(|e| match e {
            ObstacleConfigError::MissingCenter => type_err("Obstacle: the state has no center"),
            ObstacleConfigError::Shape(e) | ObstacleConfigError::Motion(e) => arm_err(e),
        })?;
        obstacle_object(cls.py(), o, c.name)
    }

    fn __repr__(&self) -> String {
        let c = self.inner.center();
        let m = motion_kind(self.inner.motion());
        match self.inner.shape() {
            Shape::Disk { radius } => format!(
                "Disk(center=({:?}, {:?}), radius={radius:?}, motion={m})",
                c.x, c.y
            ),
            Shape::Box {
                half_extents,
                angle,
            } => format!(
                "Box(center=({:?}, {:?}), half_extents=({:?}, {:?}), angle={angle:?}, motion={m})",
                c.x, c.y, half_extents.x, half_extents.y
            ),
            Shape::Polygon { vertices } => format!(
                "Polygon({} vertices, center=({:?}, {:?}), motion={m})",
                vertices.len(),
                c.x,
                c.y
            ),
        }
    }
}

/// numpy.stack((x, y), -1).
fn stack2<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    np.getattr("stack")?.call1(((x, y), -1))
}

/// A list of obstacles (any iterable of `Obstacle`), cloned for the Rust side.
pub fn obstacle_list(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Obstacle>> {
    if obj.is_none() {
        return Ok(Vec::new());
    }
    if let Ok(o) = obj.cast::<PyObstacle>() {
        return Ok(vec![o.get().inner.clone()]);
    }
    let iter = obj.try_iter().map_err(|_| {
        type_err(format!(
            "`obstacles` must be a list of Obstacle, got {}",
            type_name(obj)
        ))
    })?;
    let mut out = Vec::new();
    for (i, item) in iter.enumerate() {
        let item = item?;
        let o = item.cast::<PyObstacle>().map_err(|_| {
            type_err(format!(
                "`obstacles[{i}]` must be an Obstacle (Disk, Box, Polygon), got {}",
                type_name(&item)
            ))
        })?;
        out.push(o.get().inner.clone());
    }
    Ok(out)
}
