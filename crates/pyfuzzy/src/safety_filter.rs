//! arm_dyn's safety filter (`control::safety`) in Python, for a user's own loop: any
//! controller's torque in, the filtered torque and what the filter did out. The object keeps
//! one run's memory (the sensed clearance history the barriers differentiate); every
//! `filter` call is the next tick of that run, and `reset()` starts a new one.

use std::sync::Mutex;

use arm_dyn::control::safety::{
    evasion, SafetyConfig, SafetyFilter, SafetyState, DEFAULT_Q2_RANGE,
};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm_config::ArmConfig;
use arm_dyn::ArmState;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use serde::{Deserialize, Serialize};

use crate::arm::PyArm;
use crate::controllers::{arm_arg, scene_args};
use crate::convert::{pair, vec2, vec2_out};
use crate::errors::{arm_err, input_err};
use crate::travel::{from_state, reduce, state, Reduced};
use crate::value::{from_kwargs, to_py};

/// What a filter object is, as data (pickling and `==`): its arm, its `[safety]` table and
/// joint 2's range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FilterState {
    arm: ArmConfig,
    safety: SafetyConfig,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    q2_range: Option<[f64; 2]>,
}

impl FilterState {
    fn of(f: &SafetyFilter) -> Self {
        Self {
            arm: ArmConfig::of(f.arm()),
            safety: *f.config(),
            q2_range: f.q2_range(),
        }
    }

    fn build(&self) -> PyResult<SafetyFilter> {
        let arm = self.arm.build().map_err(arm_err)?;
        SafetyFilter::new(arm, self.safety, self.q2_range).map_err(arm_err)
    }
}

/// The safety filter around any controller (docs/design.md section 8): an exponential
/// control barrier function on every sensed link-obstacle clearance,
/// h'' + k1 h' + k0 h >= 0 with h = clearance - margin (m), and on joint 2's range, enforced
/// each tick as the smallest change of the nominal torque within the arm's torque limits.
///
/// Keyword settings (the scenario files' `[safety]` table; the defaults here are those
/// behind any controller but the robust preset, whose scenario fills in its own tuned ones:
/// `Scenario.safety` of a robust scenario lists them): k0 (1/s^2, 36), k1 (1/s, 12),
/// margin (m, 0.02), joint_range (bool, True), joint_margin (rad, 0.05), rate_smoothing
/// (s, 0), torque_bound ((N m, N m), (500, 200): the box for an arm without torque limits),
/// sweep_time (s, 0 here: a mover's barrier is the clearance to the region it sweeps in
/// that time), evasion_horizon (s, 0 here: the look ahead of evasion, which takes over the
/// torque when holding the course would meet a mover's predicted path; pass `q_goal` to
/// `filter` for its progress term), return_clearance (m, 0: with evasion on, the straight
/// joint-space course to `q_goal` is tracked while it keeps this clearance), evasion_search
/// ("velocities", the default, or "space_time": the search over joint-space cells and
/// time), return_search ("straight", the default, or "space_time": when return's straight
/// course is blocked, the first step of the search's shortest course to the reachable cell
/// nearest `q_goal`; nothing when the goal pose is within 0.12 m of a static obstacle; it
/// acts only with evasion and return on), evaluation_delay (s, default None: evasion
/// evaluates inside `filter`; set, 0 <= delay < 0.05, `filter` never evaluates and only
/// tracks what `deliver` hands it: call `evaluate` after the `filter` calls at which
/// `SafetyFilter.evaluation_due(last, t)` says so (every 0.05 s) and `deliver` its result;
/// the value itself matters to the simulator, which delivers that late). `q2_range` ((lo, hi) rad, default (-2.6, 2.6)) is
/// the joint barrier's range.
#[pyclass(frozen, module = "pyfuzzy", name = "SafetyFilter")]
pub struct PySafetyFilter {
    inner: SafetyFilter,
    memory: Mutex<SafetyState>,
}

impl PySafetyFilter {
    fn new_inner(inner: SafetyFilter) -> Self {
        Self {
            inner,
            memory: Mutex::new(SafetyState::default()),
        }
    }

    /// The run's memory (a poisoned lock still holds a valid `Copy` state).
    fn memory(&self) -> std::sync::MutexGuard<'_, SafetyState> {
        self.memory.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[allow(clippy::too_many_arguments)]
#[pymethods]
impl PySafetyFilter {
    #[new]
    #[pyo3(signature = (arm = None, *, q2_range = None, k0 = None, k1 = None, margin = None,
        joint_range = None, joint_margin = None, rate_smoothing = None, torque_bound = None,
        sweep_time = None, evasion_horizon = None, return_clearance = None, evasion_search = None,
        return_search = None, evaluation_delay = None))]
    fn new(
        py: Python<'_>,
        arm: Option<&Bound<'_, PyAny>>,
        q2_range: Option<&Bound<'_, PyAny>>,
        k0: Option<&Bound<'_, PyAny>>,
        k1: Option<&Bound<'_, PyAny>>,
        margin: Option<&Bound<'_, PyAny>>,
        joint_range: Option<&Bound<'_, PyAny>>,
        joint_margin: Option<&Bound<'_, PyAny>>,
        rate_smoothing: Option<&Bound<'_, PyAny>>,
        torque_bound: Option<&Bound<'_, PyAny>>,
        sweep_time: Option<&Bound<'_, PyAny>>,
        evasion_horizon: Option<&Bound<'_, PyAny>>,
        return_clearance: Option<&Bound<'_, PyAny>>,
        evasion_search: Option<&Bound<'_, PyAny>>,
        return_search: Option<&Bound<'_, PyAny>>,
        evaluation_delay: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let arm = arm_arg(arm)?;
        let config: SafetyConfig = from_kwargs(
            py,
            &[
                ("k0", k0),
                ("k1", k1),
                ("margin", margin),
                ("joint_range", joint_range),
                ("joint_margin", joint_margin),
                ("rate_smoothing", rate_smoothing),
                ("torque_bound", torque_bound),
                ("sweep_time", sweep_time),
                ("evasion_horizon", evasion_horizon),
                ("return_clearance", return_clearance),
                ("evasion_search", evasion_search),
                ("return_search", return_search),
                ("evaluation_delay", evaluation_delay),
            ],
            true,
        )?;
        let range = match q2_range {
            Some(r) if !r.is_none() => pair("q2_range", r)?,
            _ => DEFAULT_Q2_RANGE,
        };
        let inner = SafetyFilter::new(arm, config, Some(range)).map_err(arm_err)?;
        Ok(Self::new_inner(inner))
    }

    /// The filtered torque (numpy (2,), N m) for the nominal torque `tau` (N m) at state
    /// q (rad), qdot (rad/s), time t (s), among `obstacles` (posed at t; those within
    /// `sensing_range` m of a link make barriers), and what the filter did: a dict with
    /// `active` (the torque was changed), `infeasible` (the barriers could not all hold
    /// within the torque limits: the torque is then the best it could do) and
    /// `barrier_min` (the smallest link-obstacle barrier value, m; inf when nothing is
    /// sensed). The next tick of this object's run; call it every control period, after
    /// the controller, with the same t as the controller.
    #[pyo3(signature = (tau, q, qdot, t = 0.0, obstacles = None, sensing_range = f64::INFINITY, q_goal = None))]
    fn filter<'py>(
        &self,
        py: Python<'py>,
        tau: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        obstacles: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
        q_goal: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyDict>)> {
        let nominal = vec2("tau", tau)?;
        let (s, goal, t, sensing_range, obs) =
            tick_args(q, qdot, q_goal, t, obstacles, sensing_range)?;
        let (out, report) =
            self.inner
                .filter_state(&mut self.memory(), s, goal, t, &obs, sensing_range, nominal);
        if !out.iter().all(|v| v.is_finite()) {
            return Err(input_err(format!(
                "the filter returned a non-finite torque ({}, {})",
                out.x, out.y
            )));
        }
        let d = PyDict::new(py);
        d.set_item("active", report.active)?;
        d.set_item("infeasible", report.infeasible)?;
        d.set_item("barrier_min", report.barrier_min)?;
        d.set_item("evading", report.evading)?;
        Ok((vec2_out(py, out), d))
    }

    /// Evasion's evaluation at state q (rad), qdot (rad/s), time t (s) among `obstacles`
    /// within `sensing_range` (m), toward `q_goal` (rad; default q), from this object's
    /// memory as the last `filter` call left it: the joint velocity to track (numpy (2,),
    /// rad/s), or None for the controller's torque (also with evasion off). Bit for bit
    /// what a `filter` call at that tick evaluates itself when called with that tick's q,
    /// qdot and t before the next `filter` call (the memory is this object's, not a copy:
    /// a later call reads later velocities); for a filter with `evaluation_delay`, whose
    /// `filter` never evaluates, hand the result to `deliver`.
    #[pyo3(signature = (q, qdot, t = 0.0, obstacles = None, sensing_range = f64::INFINITY, q_goal = None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        obstacles: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
        q_goal: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Option<Bound<'py, PyArray1<f64>>>> {
        let (s, goal, t, sensing_range, obs) =
            tick_args(q, qdot, q_goal, t, obstacles, sensing_range)?;
        let memory = *self.memory();
        let v = py.detach(|| {
            self.inner
                .evaluate(&memory, s, goal, t, &obs, sensing_range)
        });
        Ok(v.map(|v| vec2_out(py, v)))
    }

    /// The robust preset's filter (its tuned settings, those a robust scenario's
    /// `Scenario.safety` lists) for `arm`; keywords as the constructor's, each overriding
    /// that one setting (None: the preset's): SafetyFilter(arm, **robust settings, **kwargs).
    #[classmethod]
    #[pyo3(signature = (arm = None, **kwargs))]
    fn robust<'py>(
        cls: &Bound<'py, PyType>,
        arm: Option<&Bound<'py, PyAny>>,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = cls.py();
        let kw = PyDict::new(py);
        let preset = to_py(py, &SafetyConfig::robust())?;
        for (k, v) in preset.cast::<PyDict>()?.iter() {
            if !v.is_none() && k.extract::<&str>()? != "enabled" {
                kw.set_item(k, v)?;
            }
        }
        // A setting passed as None keeps the preset's value, as the constructor's keep
        // theirs; any other keyword goes on to the constructor, which rejects an unknown one.
        for (k, v) in kwargs.into_iter().flat_map(|d| d.iter()) {
            if !(v.is_none() && kw.contains(&k)?) {
                kw.set_item(k, v)?;
            }
        }
        cls.call((arm,), Some(&kw))
    }

    /// Whether evasion's evaluation is due at time t (s) when the last one was at `last`
    /// (s; NaN before the first): the first time, then once 0.05 s have passed since the
    /// last one (or time went back). The schedule `filter` keeps for its own evaluations,
    /// and the one the simulator keeps for a filter with `evaluation_delay`.
    #[staticmethod]
    fn evaluation_due(
        #[pyo3(from_py_with = crate::convert::real::last)] last: f64,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> bool {
        evasion::evaluation_due(last, t)
    }

    /// Hands the next `filter` calls an evaluation's result (`evaluate`): the joint
    /// velocity (rad/s) to track, or None for the controller's torque.
    #[pyo3(signature = (velocity))]
    fn deliver(&self, velocity: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let v = match velocity {
            Some(v) if !v.is_none() => Some(vec2("velocity", v)?),
            _ => None,
        };
        self.memory().deliver(v);
        Ok(())
    }

    /// Forgets the sensed history, so the next `filter` call is the first tick of a new run.
    fn reset(&self) {
        *self.memory() = SafetyState::default();
    }

    /// The settings as a dict (the `[safety]` table's keys).
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.inner.config())
    }

    /// The filter's model of the arm.
    #[getter]
    fn arm(&self) -> PyArm {
        PyArm {
            inner: *self.inner.arm(),
        }
    }

    /// Joint 2's range (lo, hi) of the joint barrier (rad).
    #[getter]
    fn q2_range(&self) -> Option<(f64, f64)> {
        self.inner.q2_range().map(|[lo, hi]| (lo, hi))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("SafetyFilter({})", self.settings(py)?.str()?))
    }

    /// Equal arm model, settings and range.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PySafetyFilter>()
            .map(|o| FilterState::of(&self.inner) == FilterState::of(&o.get().inner))
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: `{arm, safety, q2_range}`, built back exactly (a fresh run's memory).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(
            slf.as_any(),
            state(slf.py(), &FilterState::of(&slf.get().inner))?,
        )
    }

    /// A filter from its description.
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let s: FilterState = from_state(cls.py(), state, "SafetyFilter")?;
        Ok(Self::new_inner(s.build()?))
    }
}

/// The arguments of a filter's tick (`filter`, `evaluate`), checked by name: the state
/// (q rad, qdot rad/s), evasion's progress term (`q_goal`, or without one the state's own
/// q: holding still is progress) and the scene ([`scene_args`]: t s, sensing range m, the
/// obstacles).
fn tick_args(
    q: &Bound<'_, PyAny>,
    qdot: &Bound<'_, PyAny>,
    q_goal: Option<&Bound<'_, PyAny>>,
    t: f64,
    obstacles: Option<&Bound<'_, PyAny>>,
    sensing_range: f64,
) -> PyResult<(ArmState, arm_dyn::Vec2, f64, f64, Vec<Obstacle>)> {
    let s = ArmState::new(vec2("q", q)?, vec2("qdot", qdot)?);
    let goal = match q_goal {
        Some(g) if !g.is_none() => vec2("q_goal", g)?,
        _ => s.q,
    };
    let (t, sensing_range, obs) = scene_args(t, obstacles, sensing_range)?;
    Ok((s, goal, t, sensing_range, obs))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySafetyFilter>()
}
