//! Obstacles, their motions and the link distances (arm_dyn's obstacle, motion,
//! capsule, separation, distance and proximity modules) in Python.

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::{capsule_obstacle, point_obstacle};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::geometry::proximity::{self, JointDistance, LinkProximity};
use arm_dyn::geometry::separation::Separation;
use arm_dyn::{Point, Vec2};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{
    array_out, finite, float, floats, map_elementwise, pair, point, point_out, points, type_name,
    vec2, vec2_out,
};
use crate::errors::{arm_err, input_err, type_err};
use arm_dyn::model::arm::TwoLinkArm;

// ---------------------------------------------------------------------------------------
// Motion
// ---------------------------------------------------------------------------------------

/// How an obstacle's reference point moves (translation only; base frame, m, s).
///
/// `Motion.static()`, `Motion.constant_velocity(velocity)` (m/s, from the obstacle's
/// initial centre), `Motion.waypoints(times, points)` (piecewise linear through absolute
/// points, s and m; holds the first point before and the last after),
/// `Motion.circular(center, radius, angular_velocity, phase=0.0)` (absolute centre, m;
/// rad/s counter-clockwise; phase rad from +x).
#[pyclass(frozen, skip_from_py_object, module = "pyfuzzy", name = "Motion")]
#[derive(Clone)]
pub struct PyMotion {
    pub inner: Motion,
}

#[pymethods]
impl PyMotion {
    /// No motion.
    #[staticmethod]
    #[pyo3(name = "static")]
    fn static_() -> Self {
        Self {
            inner: Motion::Static,
        }
    }

    /// Uniform straight-line motion at `velocity` (m/s) from the obstacle's centre.
    #[staticmethod]
    fn constant_velocity(velocity: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: Motion::constant_velocity(vec2("velocity", velocity)?).map_err(arm_err)?,
        })
    }

    /// Piecewise-linear path through `points` (n, 2) (m) reached at `times` (n,) (s,
    /// strictly increasing).
    #[staticmethod]
    fn waypoints(times: &Bound<'_, PyAny>, points: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: Motion::waypoints(
                floats("times", times)?,
                crate::convert::points("points", points)?,
            )
            .map_err(arm_err)?,
        })
    }

    /// Uniform circular motion about `center` (m) with `radius` (m), angular velocity
    /// (rad/s, CCW positive) and phase (rad from +x at t = 0).
    #[staticmethod]
    #[pyo3(signature = (center, radius, angular_velocity, phase = 0.0))]
    fn circular(
        center: &Bound<'_, PyAny>,
        radius: f64,
        angular_velocity: f64,
        phase: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: Motion::circular(point("center", center)?, radius, angular_velocity, phase)
                .map_err(arm_err)?,
        })
    }

    /// 'static', 'constant_velocity', 'waypoints' or 'circular'.
    #[getter]
    fn kind(&self) -> &'static str {
        motion_kind(&self.inner)
    }

    /// The parameters as a dict (numpy arrays for vectors).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        match &self.inner {
            Motion::Static => {}
            Motion::ConstantVelocity { velocity } => {
                d.set_item("velocity", vec2_out(py, *velocity))?
            }
            Motion::Waypoints { times, points } => {
                d.set_item("times", PyArray1::from_slice(py, times))?;
                let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y]).collect();
                d.set_item("points", array_out(py, &[points.len(), 2], flat)?)?;
            }
            Motion::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => {
                d.set_item("center", point_out(py, *center))?;
                d.set_item("radius", *radius)?;
                d.set_item("angular_velocity", *angular_velocity)?;
                d.set_item("phase", *phase)?;
            }
        }
        Ok(d)
    }

    /// Position (m) at time t (s) of a reference point that starts at `start`.
    fn position_at<'py>(
        &self,
        py: Python<'py>,
        start: &Bound<'py, PyAny>,
        t: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = finite("t", t)?;
        Ok(point_out(
            py,
            self.inner.position_at(point("start", start)?, t),
        ))
    }

    /// Velocity (m/s) at time t (s).
    fn velocity_at<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = finite("t", t)?;
        Ok(vec2_out(py, self.inner.velocity_at(t)))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyMotion>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    fn __repr__(&self) -> String {
        match &self.inner {
            Motion::Static => "Motion.static()".to_owned(),
            Motion::ConstantVelocity { velocity } => {
                format!(
                    "Motion.constant_velocity(({:?}, {:?}))",
                    velocity.x, velocity.y
                )
            }
            Motion::Waypoints { times, .. } => format!("Motion.waypoints({} points)", times.len()),
            Motion::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => format!(
                "Motion.circular(({:?}, {:?}), {radius:?}, {angular_velocity:?}, {phase:?})",
                center.x, center.y
            ),
        }
    }
}

fn motion_kind(m: &Motion) -> &'static str {
    match m {
        Motion::Static => "static",
        Motion::ConstantVelocity { .. } => "constant_velocity",
        Motion::Waypoints { .. } => "waypoints",
        Motion::Circular { .. } => "circular",
    }
}

fn motion_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Motion> {
    match obj {
        None => Ok(Motion::Static),
        Some(o) if o.is_none() => Ok(Motion::Static),
        Some(o) => Ok(o
            .cast::<PyMotion>()
            .map_err(|_| type_err(format!("`motion` must be a Motion, got {}", type_name(o))))?
            .get()
            .inner
            .clone()),
    }
}

// ---------------------------------------------------------------------------------------
// Obstacles
// ---------------------------------------------------------------------------------------

/// A rigid convex obstacle (`Disk`, `Box` or `Polygon`) whose reference point moves by a
/// `Motion` (translation only). Base frame, m; angles rad, CCW from +x.
#[pyclass(subclass, frozen, module = "pyfuzzy", name = "Obstacle")]
pub struct PyObstacle {
    pub inner: Obstacle,
}

/// A disk: `Disk(center, radius, motion=None)` (m).
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Disk")]
pub struct PyDisk;

/// An oriented box: `Box(center, half_extents, angle=0.0, motion=None)`: half side
/// lengths along its own axes (m), rotated by `angle` (rad, CCW; 0 = axis aligned).
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Box")]
pub struct PyBox;

/// A convex polygon: `Polygon(vertices, center=(0, 0), motion=None)`: vertices (n, 2)
/// (m) relative to the reference point `center`, counter-clockwise, strictly convex.
#[pyclass(extends = PyObstacle, frozen, module = "pyfuzzy", name = "Polygon")]
pub struct PyPolygon;

fn obstacle_init(
    o: Result<Obstacle, arm_dyn::ArmError>,
    motion: Motion,
) -> PyResult<PyClassInitializer<PyObstacle>> {
    let o = o.map_err(arm_err)?.with_motion(motion).map_err(arm_err)?;
    Ok(PyClassInitializer::from(PyObstacle { inner: o }))
}

/// A Python object of the right subclass for `o`.
pub fn obstacle_object(py: Python<'_>, o: Obstacle) -> PyResult<Py<PyAny>> {
    let kind = o.shape().clone();
    let base = PyClassInitializer::from(PyObstacle { inner: o });
    Ok(match kind {
        Shape::Disk { .. } => Py::new(py, base.add_subclass(PyDisk))?.into_any(),
        Shape::Box { .. } => Py::new(py, base.add_subclass(PyBox))?.into_any(),
        Shape::Polygon { .. } => Py::new(py, base.add_subclass(PyPolygon))?.into_any(),
    })
}

#[pymethods]
impl PyDisk {
    #[new]
    #[pyo3(signature = (center, radius, motion = None))]
    fn new(
        center: &Bound<'_, PyAny>,
        radius: f64,
        motion: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = point("center", center)?;
        Ok(obstacle_init(Obstacle::disk(c, radius), motion_arg(motion)?)?.add_subclass(PyDisk))
    }
}

#[pymethods]
impl PyBox {
    #[new]
    #[pyo3(signature = (center, half_extents, angle = 0.0, motion = None))]
    fn new(
        center: &Bound<'_, PyAny>,
        half_extents: &Bound<'_, PyAny>,
        angle: f64,
        motion: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = point("center", center)?;
        let h = vec2("half_extents", half_extents)?;
        Ok(obstacle_init(Obstacle::boxed(c, h, angle), motion_arg(motion)?)?.add_subclass(PyBox))
    }
}

#[pymethods]
impl PyPolygon {
    #[new]
    #[pyo3(signature = (vertices, center = None, motion = None))]
    fn new(
        vertices: &Bound<'_, PyAny>,
        center: Option<&Bound<'_, PyAny>>,
        motion: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let c = match center {
            None => Point::origin(),
            Some(o) if o.is_none() => Point::origin(),
            Some(o) => point("center", o)?,
        };
        let v = points("vertices", vertices)?;
        Ok(obstacle_init(Obstacle::polygon(c, v), motion_arg(motion)?)?.add_subclass(PyPolygon))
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
            _ => None,
        }
    }

    /// Box half side lengths (m), or None.
    #[getter]
    fn half_extents<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        match self.inner.shape() {
            Shape::Box { half_extents, .. } => Some(vec2_out(py, *half_extents)),
            _ => None,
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
            _ => Ok(None),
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
        obstacle_object(py, self.inner.clone().with_motion(m).map_err(arm_err)?)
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
        radius: f64,
        t: f64,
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
    fn point_separation(&self, p: &Bound<'_, PyAny>, t: f64) -> PyResult<PySeparation> {
        Ok(separation(point_obstacle(
            point("p", p)?,
            &self.inner,
            finite("t", t)?,
        )))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyObstacle>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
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

// ---------------------------------------------------------------------------------------
// Separations and proximity
// ---------------------------------------------------------------------------------------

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

fn link_proximity(py: Python<'_>, lp: &LinkProximity) -> PyResult<PyLinkProximity> {
    Ok(PyLinkProximity {
        obstacle: lp.obstacle,
        separation: Py::new(py, separation(lp.separation))?,
    })
}

/// What one joint controller sees (SPEC.md section 3): the clearance d_o (m) to the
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
    fn signed_clipped(&self, approach: f64) -> PyResult<f64> {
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

fn approach_pair(obj: Option<&Bound<'_, PyAny>>) -> PyResult<[f64; 2]> {
    let v = match obj {
        None => [0.15, 0.15],
        Some(o) if o.is_none() => [0.15, 0.15],
        Some(o) => {
            if let Ok(x) = float("approach", o) {
                [x, x]
            } else {
                pair("approach", o)?
            }
        }
    };
    for (i, &a) in v.iter().enumerate() {
        if a < 0.0 {
            return Err(input_err(format!("`approach[{i}]` must be >= 0, got {a}")));
        }
    }
    Ok(v)
}

fn range_arg(sensing_range: f64) -> PyResult<f64> {
    if sensing_range.is_nan() || sensing_range < 0.0 {
        return Err(input_err(format!(
            "`sensing_range` must be >= 0 (inf = unlimited), got {sensing_range}"
        )));
    }
    Ok(sensing_range)
}

// Free functions behind the TwoLinkArm methods of the same names (arm.rs).

/// The nearest obstacle to each link at configuration q (rad) and time t (s):
/// [LinkProximity or None, LinkProximity or None] (None: nothing within
/// `sensing_range`, m).
pub fn sense<'py>(
    arm: &TwoLinkArm,
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    obstacles: &Bound<'py, PyAny>,
    t: f64,
    sensing_range: f64,
) -> PyResult<Bound<'py, PyList>> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let p = proximity::sense(
        &seg,
        arm.radius(),
        &obs,
        finite("t", t)?,
        range_arg(sensing_range)?,
    );
    let items: PyResult<Vec<Option<PyLinkProximity>>> = p
        .links
        .iter()
        .map(|l| l.as_ref().map(|l| link_proximity(py, l)).transpose())
        .collect();
    let objs: PyResult<Vec<Py<PyAny>>> = items?
        .into_iter()
        .map(|o| match o {
            None => Ok(py.None()),
            Some(v) => Ok(Py::new(py, v)?.into_any()),
        })
        .collect();
    PyList::new(py, objs?)
}

/// The per-joint distances (SPEC.md section 3) at q (rad), time t (s): joint 1 sees
/// the nearer of both links' nearest obstacles, joint 2 link 2's; the side is judged
/// from the joint's axis; `d = side * max(clearance - approach, 0)` (eq. 11 clipped;
/// `approach` d_a in m, a float or one per joint, default 0.15).
pub fn link_distances(
    arm: &TwoLinkArm,
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    obstacles: &Bound<'_, PyAny>,
    t: f64,
    approach: Option<&Bound<'_, PyAny>>,
    sensing_range: f64,
) -> PyResult<PyLinkDistances> {
    let q: Vec2 = vec2("q", q)?;
    let da = approach_pair(approach)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let p = proximity::sense(
        &seg,
        arm.radius(),
        &obs,
        finite("t", t)?,
        range_arg(sensing_range)?,
    );
    let jd = proximity::joint_distances(&seg, &p);
    let mut d = [f64::INFINITY; 2];
    let mut clearance = [f64::INFINITY; 2];
    let mut side = [0.0; 2];
    let mut joints: Vec<Py<PyAny>> = Vec::new();
    for i in 0..2 {
        match &jd[i] {
            None => joints.push(py.None()),
            Some(j) => {
                d[i] = proximity::signed_clipped_distance(j, da[i]);
                clearance[i] = j.clearance;
                side[i] = j.side;
                joints.push(
                    Py::new(
                        py,
                        PyJointDistance {
                            clearance: j.clearance,
                            side: j.side,
                            link: j.link,
                            obstacle: j.obstacle,
                            jd: *j,
                        },
                    )?
                    .into_any(),
                );
            }
        }
    }
    let mut links: Vec<Py<PyAny>> = Vec::new();
    for l in &p.links {
        match l {
            None => links.push(py.None()),
            Some(l) => links.push(Py::new(py, link_proximity(py, l)?)?.into_any()),
        }
    }
    Ok(PyLinkDistances {
        joints: PyList::new(py, joints)?.unbind(),
        links: PyList::new(py, links)?.unbind(),
        d: PyArray1::from_slice(py, &d).into_any().unbind(),
        clearance: PyArray1::from_slice(py, &clearance).into_any().unbind(),
        side: PyArray1::from_slice(py, &side).into_any().unbind(),
    })
}

/// Each link's clearance (m) to the nearest obstacle at q, t: (2,), 0 when touching
/// or overlapping, inf without obstacles.
pub fn link_clearances<'py>(
    arm: &TwoLinkArm,
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    obstacles: &Bound<'py, PyAny>,
    t: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let c = proximity::link_clearances(&seg, arm.radius(), &obs, finite("t", t)?);
    Ok(PyArray1::from_slice(py, &c))
}

/// The end effector's distance (m) to the nearest obstacle at q, t (0 inside, inf
/// without obstacles): the quantity of the paper's figures 11-14.
pub fn tip_clearance(
    arm: &TwoLinkArm,
    q: &Bound<'_, PyAny>,
    obstacles: &Bound<'_, PyAny>,
    t: f64,
) -> PyResult<f64> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    Ok(
        proximity::nearest_to_point(arm.tip(q), &obs, finite("t", t)?)
            .map_or(f64::INFINITY, |l| l.separation.distance),
    )
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMotion>()?;
    m.add_class::<PyObstacle>()?;
    m.add_class::<PyDisk>()?;
    m.add_class::<PyBox>()?;
    m.add_class::<PyPolygon>()?;
    m.add_class::<PySeparation>()?;
    m.add_class::<PyLinkProximity>()?;
    m.add_class::<PyJointDistance>()?;
    m.add_class::<PyLinkDistances>()?;
    Ok(())
}
