//! `Motion`: how an obstacle's reference point moves (arm_dyn's `geometry::motion`).

use arm_dyn::geometry::motion::Motion;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};

use crate::convert::{array_out, finite, floats, point, point_out, type_name, vec2, vec2_out};
use crate::errors::{arm_err, type_err};
use crate::travel::{from_state, reduce, state, Reduced};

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
        #[pyo3(from_py_with = crate::convert::real::radius)] radius: f64,
        #[pyo3(from_py_with = crate::convert::real::angular_velocity)] angular_velocity: f64,
        #[pyo3(from_py_with = crate::convert::real::phase)] phase: f64,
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
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = finite("t", t)?;
        Ok(point_out(
            py,
            self.inner.position_at(point("start", start)?, t),
        ))
    }

    /// Velocity (m/s) at time t (s).
    fn velocity_at<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = finite("t", t)?;
        Ok(vec2_out(py, self.inner.velocity_at(t)))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyMotion>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: the motion table of a scenario file (`{kind = ..., ...}`).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &slf.get().inner)?)
    }

    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m: Motion = from_state(cls.py(), state, "Motion")?;
        m.validate().map_err(arm_err)?;
        Ok(Self { inner: m })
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

/// The motion's kind, as `Motion.kind` gives it.
pub fn motion_kind(m: &Motion) -> &'static str {
    match m {
        Motion::Static => "static",
        Motion::ConstantVelocity { .. } => "constant_velocity",
        Motion::Waypoints { .. } => "waypoints",
        Motion::Circular { .. } => "circular",
    }
}

/// The `motion` argument: a `Motion`, or None (static).
pub fn motion_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Motion> {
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
