//! Scenarios, the simulator and batches of runs (arm_dyn's scenario, simulator,
//! trajectory and metrics modules) in Python.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Duration;

use arm_dyn::scenario::{Scenario, ScenarioError};
use arm_dyn::sim::metrics::Metrics;
use arm_dyn::sim::outcome::{CollisionEvent, Contact, StopReason};
use arm_dyn::sim::simulator::SimResult;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};

use crate::controllers::controller_object;
use crate::convert::{array_out, type_name};
use crate::errors::{raise, Class};
use crate::geometry::obstacle_object;
use crate::arm::PyArm;

/// `arm_dyn::scenario::ScenarioError` -> `pyfuzzy.ScenarioError`, the message prefixed
/// with the file (or other source) when known. The single mapping of that enum.
pub fn scenario_err(py: Python<'_>, e: &ScenarioError, source: Option<&str>) -> PyErr {
    let (kind, key): (&str, Option<&str>) = match e {
        ScenarioError::Syntax { .. } => ("Syntax", None),
        ScenarioError::Parse { key, .. } => ("Parse", Some(key.as_str())),
        ScenarioError::Invalid { key, .. } => ("Invalid", Some(key.as_str())),
        ScenarioError::Io { path, .. } => ("Io", Some(path.as_str())),
    };
    let msg = match source {
        Some(s) if !matches!(e, ScenarioError::Io { .. }) => format!("{s}: {e}"),
        _ => e.to_string(),
    };
    raise(
        py,
        Class::Scenario,
        msg,
        kind,
        key.filter(|k| !k.is_empty()),
        None,
    )
}

fn scenario_msg(py: Python<'_>, msg: String, key: &str) -> PyErr {
    raise(py, Class::Scenario, msg, "Parse", Some(key), None)
}

/// A Python value (as `tomllib` returns it) -> `toml::Value`; `path` is the key path for
/// errors.
fn to_toml(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    path: &str,
    source: &str,
) -> PyResult<toml::Value> {
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        return match obj.extract::<i64>() {
            Ok(i) => Ok(toml::Value::Integer(i)),
            Err(_) => Err(scenario_msg(
                py,
                format!("{source}: {path}: integer out of the 64-bit range"),
                path,
            )),
        };
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(toml::Value::Float(f.value()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_str()?.to_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, v) in d.iter() {
            let k: String = k.extract().map_err(|_| {
                scenario_msg(
                    py,
                    format!("{source}: {path}: table keys must be strings"),
                    path,
                )
            })?;
            let sub = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            t.insert(k, to_toml(py, &v, &sub, source)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if obj.cast::<PyList>().is_ok() || obj.cast::<pyo3::types::PyTuple>().is_ok() {
        let mut a = toml::value::Array::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            a.push(to_toml(py, &v?, &format!("{path}[{i}]"), source)?);
        }
        return Ok(toml::Value::Array(a));
    }
    // numpy arrays and scalars: via tolist()/float().
    if obj.hasattr("tolist")? {
        let l = obj.call_method0("tolist")?;
        if !l.is(obj) {
            return to_toml(py, &l, path, source);
        }
    }
    Err(scenario_msg(
        py,
        format!(
            "{source}: {path}: unsupported value of type {} (expected a table, array, string, number or boolean)",
            type_name(obj)
        ),
        path,
    ))
}

/// A validated scenario: the arm, the controller and its gains, start, goal, obstacles,
/// simulation settings and limits (see scenarios/*.toml for the schema; SI units).
///
/// Build it with `pyfuzzy.load_scenario(path)`, `Scenario.from_dict(d)` or
/// `Scenario.from_toml(text)`; errors are `ScenarioError`s naming the file, the key and
/// what was expected. `data` is the dict it was built from (a copy).
#[pyclass(frozen, module = "pyfuzzy", name = "Scenario")]
pub struct PyScenario {
    pub inner: Scenario,
    data: Option<Py<PyAny>>,
    source: Option<String>,
}

impl PyScenario {
    /// A scenario built in Rust (e.g. by the scene generator); its dict comes from
    /// arm_dyn's `Scenario::to_value`.
    pub fn generated(py: Python<'_>, inner: Scenario, source: String) -> PyResult<Self> {
        let data = from_toml(py, &inner.to_value())?.unbind();
        Ok(Self {
            inner,
            data: Some(data),
            source: Some(source),
        })
    }
}

/// `toml::Value` -> the Python value `tomllib` would give (datetimes as strings).
fn from_toml<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => PyString::new(py, s).into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => PyFloat::new(py, *f).into_any(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        toml::Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any(),
        toml::Value::Array(a) => {
            let items: PyResult<Vec<Bound<'py, PyAny>>> =
                a.iter().map(|x| from_toml(py, x)).collect();
            PyList::new(py, items?)?.into_any()
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, from_toml(py, x)?)?;
            }
            d.into_any()
        }
    })
}

#[pymethods]
impl PyScenario {
    /// A scenario from a dict as `tomllib` returns it; `source` (a file name) prefixes
    /// error messages.
    #[staticmethod]
    #[pyo3(signature = (data, source = None))]
    pub fn from_dict(
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        source: Option<String>,
    ) -> PyResult<Self> {
        let src = source.clone().unwrap_or_else(|| "<dict>".to_owned());
        if data.cast::<PyDict>().is_err() {
            return Err(scenario_msg(
                py,
                format!("{src}: expected a table (dict), got {}", type_name(data)),
                "",
            ));
        }
        let value = to_toml(py, data, "", &src)?;
        let inner = Scenario::from_value(&value).map_err(|e| scenario_err(py, &e, Some(&src)))?;
        let copy = py.import("copy")?.getattr("deepcopy")?.call1((data,))?;
        Ok(Self {
            inner,
            data: Some(copy.unbind()),
            source,
        })
    }

    /// A scenario from TOML text (parsed by arm_dyn, errors with line and column).
    #[staticmethod]
    #[pyo3(signature = (text, source = None))]
    fn from_toml(py: Python<'_>, text: &str, source: Option<String>) -> PyResult<Self> {
        let src = source.clone().unwrap_or_else(|| "<toml>".to_owned());
        let inner = Scenario::from_toml_str(text).map_err(|e| scenario_err(py, &e, Some(&src)))?;
        let data = py.import("tomllib")?.getattr("loads")?.call1((text,))?;
        Ok(Self {
            inner,
            data: Some(data.unbind()),
            source,
        })
    }

    /// The scenario as TOML text (arm_dyn's writer: unset keys left out, comments not
    /// kept); `Scenario.from_toml(s.to_toml())` gives the same scenario back.
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// The scenario as a dict with the layout of a scenario file (from arm_dyn's writer).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_toml(py, &self.inner.to_value())
    }

    /// The scenario's name ("" when unset).
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// What the scenario shows.
    #[getter]
    fn description(&self) -> &str {
        &self.inner.description
    }

    /// The file (or source) it was read from, or None.
    #[getter]
    fn source(&self) -> Option<&str> {
        self.source.as_deref()
    }

    /// A deep copy of the dict the scenario was built from (for generated scenes, the
    /// dict of `to_dict()`).
    #[getter]
    fn data<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        match &self.data {
            None => Ok(None),
            Some(d) => Ok(Some(
                py.import("copy")?
                    .getattr("deepcopy")?
                    .call1((d.bind(py),))?,
            )),
        }
    }

    /// The controller kind: 'fuzzy', 'pd_gravity', 'khatib' or 'harmonic'.
    #[getter]
    fn controller_kind(&self) -> &'static str {
        self.inner.controller.kind()
    }

    /// The start configuration q (rad).
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let s = self.inner.start_state();
        PyArray1::from_slice(py, &[s.q.x, s.q.y])
    }

    /// The start velocities qdot (rad/s).
    #[getter]
    fn start_qdot<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let s = self.inner.start_state();
        PyArray1::from_slice(py, &[s.qdot.x, s.qdot.y])
    }

    /// The goal q_d (rad).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let g = self.inner.goal_q();
        PyArray1::from_slice(py, &[g.x, g.y])
    }

    /// The plant.
    #[getter]
    fn arm(&self, py: Python<'_>) -> PyResult<PyArm> {
        Ok(PyArm {
            inner: self
                .inner
                .build_arm()
                .map_err(|e| scenario_err(py, &e, self.source.as_deref()))?,
        })
    }

    /// The obstacles, in index order (Disk, Box, Polygon objects with their motions).
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let obs = self
            .inner
            .build_obstacles()
            .map_err(|e| scenario_err(py, &e, self.source.as_deref()))?;
        let objs: PyResult<Vec<Py<PyAny>>> =
            obs.into_iter().map(|o| obstacle_object(py, o)).collect();
        PyList::new(py, objs?)
    }

    /// The obstacles' names (None where unnamed).
    #[getter]
    fn obstacle_names(&self) -> Vec<Option<String>> {
        self.inner
            .obstacles
            .iter()
            .map(|o| o.name().map(str::to_owned))
            .collect()
    }

    /// The controller the scenario describes (a Controller subclass). For the harmonic
    /// controller this builds the field (tens of ms).
    fn controller(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let src = self.source.as_deref();
        let arm = self
            .inner
            .build_arm()
            .map_err(|e| scenario_err(py, &e, src))?;
        let obs = self
            .inner
            .build_obstacles()
            .map_err(|e| scenario_err(py, &e, src))?;
        let c = self
            .inner
            .build_controller(&arm, &obs)
            .map_err(|e| scenario_err(py, &e, src))?;
        controller_object(py, c)
    }

    /// The simulation settings as a dict (SimConfig; s, Hz, rad, rad/s, m).
    #[getter]
    fn sim<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = self
            .inner
            .sim_config()
            .map_err(|e| scenario_err(py, &e, self.source.as_deref()))?;
        let d = PyDict::new(py);
        d.set_item("duration", c.duration)?;
        d.set_item("control_rate", c.control_rate)?;
        d.set_item("substeps", c.substeps)?;
        d.set_item(
            "integrator",
            arm_dyn::integrate::Integrator::name(&c.integrator),
        )?;
        d.set_item("goal_tolerance", c.goal_tolerance)?;
        d.set_item("settle_speed", c.settle_speed)?;
        d.set_item("settle_time", c.settle_time)?;
        d.set_item("stall_speed", c.stall_speed)?;
        d.set_item("stall_time", c.stall_time)?;
        d.set_item("sensing_range", c.sensing_range)?;
        d.set_item("near_distance", c.near_distance)?;
        d.set_item("stop_on_settle", c.stop_on_settle)?;
        d.set_item("stop_on_stall", c.stop_on_stall)?;
        d.set_item("stop_on_collision", c.stop_on_collision)?;
        d.set_item("detect_self_collision", c.detect_self_collision)?;
        d.set_item("self_collision_exclusion", c.self_collision_exclusion)?;
        d.set_item("record", c.record)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, controller={:?}, obstacles={})",
            self.inner.name,
            self.inner.controller.kind(),
            self.inner.obstacles.len()
        )
    }
}

// ---------------------------------------------------------------------------------------
// Results
// ---------------------------------------------------------------------------------------

/// The outcome of `simulate`: the recorded trajectory as numpy arrays (one row per
/// control tick plus the final instant), the metrics dict and the final state.
///
/// Arrays: t (n,) s; q, qdot (n, 2) rad, rad/s; tau (n, 2) applied torque, tau_command
/// (n, 2) commanded torque (N m); e (n, 2) = q_d - q (rad, eq. 12); observed_e (n, 2)
/// the controller's error input (the fuzzy law's e_f = q - q_d); d (n, 2) the distance
/// input per joint (m, signed clipped for the fuzzy law; inf = nothing sensed); tip
/// (n, 2) m; tip_speed (n,) m/s; tip_clearance (n,) m (end effector to the nearest
/// obstacle, figures 11-14); clearances (n, 2) each link's clearance (m); potential
/// (n,) j_art (J, NaN without a potential); V (n,) the Lyapunov function (J, NaN without).
#[pyclass(frozen, module = "pyfuzzy", name = "SimResult")]
pub struct PySimResult {
    #[pyo3(get)]
    t: Py<PyAny>,
    #[pyo3(get)]
    q: Py<PyAny>,
    #[pyo3(get)]
    qdot: Py<PyAny>,
    #[pyo3(get)]
    tau: Py<PyAny>,
    #[pyo3(get)]
    tau_command: Py<PyAny>,
    #[pyo3(get)]
    e: Py<PyAny>,
    #[pyo3(get)]
    observed_e: Py<PyAny>,
    #[pyo3(get)]
    d: Py<PyAny>,
    #[pyo3(get)]
    tip: Py<PyAny>,
    #[pyo3(get)]
    tip_speed: Py<PyAny>,
    #[pyo3(get)]
    tip_clearance: Py<PyAny>,
    #[pyo3(get)]
    clearances: Py<PyAny>,
    #[pyo3(get)]
    potential: Py<PyAny>,
    #[pyo3(get, name = "V")]
    lyapunov: Py<PyAny>,
    /// The metrics (see `simulate`).
    #[pyo3(get)]
    metrics: Py<PyDict>,
    /// The controller's name.
    #[pyo3(get)]
    controller: &'static str,
    /// Final joint angles (rad).
    #[pyo3(get)]
    final_q: Py<PyAny>,
    /// Final joint velocities (rad/s).
    #[pyo3(get)]
    final_qdot: Py<PyAny>,
    /// The scenario that was run (None when unknown).
    #[pyo3(get)]
    scenario: Option<Py<PyScenario>>,
}

#[pymethods]
impl PySimResult {
    /// Number of recorded rows.
    fn __len__(&self, py: Python<'_>) -> PyResult<usize> {
        self.t.bind(py).len()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let m = self.metrics.bind(py);
        Ok(format!(
            "SimResult(controller={:?}, stop_reason={}, success={}, rows={})",
            self.controller,
            m.get_item("stop_reason")?
                .map(|v| v.to_string())
                .unwrap_or_default(),
            m.get_item("success")?
                .map(|v| v.to_string())
                .unwrap_or_default(),
            self.t.bind(py).len()?
        ))
    }
}

fn col1(py: Python<'_>, v: Vec<f64>) -> Py<PyAny> {
    PyArray1::from_vec(py, v).into_any().unbind()
}

fn col2(py: Python<'_>, v: Vec<[f64; 2]>) -> PyResult<Py<PyAny>> {
    let n = v.len();
    Ok(array_out(py, &[n, 2], v.into_flattened())?.unbind())
}

fn stop_reason_dict<'py>(py: Python<'py>, r: &StopReason) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", r.name())?;
    d.set_item("time", r.time())?;
    match *r {
        StopReason::GoalReached { time_to_goal, .. } => d.set_item("time_to_goal", time_to_goal)?,
        StopReason::Collision {
            link,
            obstacle,
            depth,
            ..
        } => {
            d.set_item("link", link.index())?;
            d.set_item("obstacle", obstacle)?;
            d.set_item("depth", depth)?;
        }
        StopReason::SelfCollision { depth, .. } => d.set_item("depth", depth)?,
        StopReason::Diverged { .. } => {}
        StopReason::Stalled { error, .. } => d.set_item("error", error)?,
        StopReason::TimeLimit { .. } => {}
    }
    Ok(d)
}

fn collision_dict<'py>(py: Python<'py>, c: &CollisionEvent) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", c.time)?;
    match c.contact {
        Contact::Obstacle { link, obstacle } => {
            d.set_item("kind", "obstacle")?;
            d.set_item("link", link.index())?;
            d.set_item("obstacle", obstacle)?;
        }
        Contact::SelfCollision => d.set_item("kind", "self_collision")?,
    }
    d.set_item("depth", c.depth)?;
    d.set_item("max_depth", c.max_depth)?;
    d.set_item("end_time", c.end_time)?;
    Ok(d)
}

/// The metrics as a dict (units: s, rad, m, N m, rad/s, m/s, J).
pub fn metrics_dict<'py>(py: Python<'py>, m: &Metrics) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("success", m.success)?;
    d.set_item("collided", m.collided)?;
    d.set_item("self_collided", m.self_collided)?;
    d.set_item("stop_reason", m.stop_reason.name())?;
    d.set_item("stop", stop_reason_dict(py, &m.stop_reason)?)?;
    d.set_item("time_to_goal", m.time_to_goal)?;
    d.set_item("stalled_at", m.stalled_at)?;
    d.set_item("final_time", m.final_time)?;
    d.set_item("final_error", m.final_error)?;
    d.set_item("min_clearance", m.min_clearance)?;
    d.set_item("min_tip_clearance", m.min_tip_clearance)?;
    d.set_item("max_penetration", m.max_penetration)?;
    let cols: PyResult<Vec<Bound<'py, PyDict>>> =
        m.collisions.iter().map(|c| collision_dict(py, c)).collect();
    d.set_item("collisions", cols?)?;
    d.set_item("collision_count", m.collision_count)?;
    d.set_item("self_collision_count", m.self_collision_count)?;
    d.set_item("joint_path_length", m.joint_path_length)?;
    d.set_item("tip_path_length", m.tip_path_length)?;
    d.set_item("peak_torque", m.peak_torque.to_vec())?;
    d.set_item("rms_torque", m.rms_torque.to_vec())?;
    d.set_item("max_torque_step", m.max_torque_step)?;
    d.set_item("time_near", m.time_near)?;
    d.set_item("time_far", m.time_far)?;
    d.set_item("peak_speed_near", m.peak_speed_near)?;
    d.set_item("peak_speed_far", m.peak_speed_far)?;
    d.set_item("peak_tip_speed_near", m.peak_tip_speed_near)?;
    d.set_item("peak_tip_speed_far", m.peak_tip_speed_far)?;
    d.set_item("tip_speed_near", m.tip_speed_near)?;
    d.set_item("tip_speed_far", m.tip_speed_far)?;
    d.set_item("approach_rate_near", m.approach_rate_near)?;
    d.set_item("approach_rate_far", m.approach_rate_far)?;
    d.set_item("max_lyapunov_rise", m.max_lyapunov_rise)?;
    d.set_item("ticks", m.ticks)?;
    Ok(d)
}

fn result_object(
    py: Python<'_>,
    r: SimResult,
    scenario: Option<Py<PyScenario>>,
) -> PyResult<PySimResult> {
    let metrics = metrics_dict(py, &r.metrics)?.unbind();
    let fs = r.final_state;
    let tr = r.trajectory;
    Ok(PySimResult {
        t: col1(py, tr.t),
        q: col2(py, tr.q)?,
        qdot: col2(py, tr.qdot)?,
        tau: col2(py, tr.tau)?,
        tau_command: col2(py, tr.tau_command)?,
        e: col2(py, tr.e)?,
        observed_e: col2(py, tr.observed_e)?,
        d: col2(py, tr.observed_d)?,
        tip: col2(py, tr.tip)?,
        tip_speed: col1(py, tr.tip_speed),
        tip_clearance: col1(py, tr.tip_clearance),
        clearances: col2(py, tr.link_clearance)?,
        potential: col1(py, tr.potential),
        lyapunov: col1(py, tr.lyapunov),
        metrics,
        controller: r.controller,
        final_q: col1(py, vec![fs.q.x, fs.q.y]),
        final_qdot: col1(py, vec![fs.qdot.x, fs.qdot.y]),
        scenario,
    })
}

/// simulate(scenario) -> SimResult: runs the scenario in Rust with the GIL released.
///
/// `result.metrics` keys: success, collided, self_collided (bool); stop_reason (str:
/// goal_reached, collision, self_collision, diverged, stalled, time_limit) and stop (a
/// dict with its details); time_to_goal (s or None); stalled_at (s or None); final_time
/// (s); final_error (rad, |q_d - q|_inf at the end); min_clearance (m, links, every
/// substep); min_tip_clearance (m); max_penetration (m); collisions (list of dicts);
/// collision_count, self_collision_count; joint_path_length (rad); tip_path_length (m);
/// peak_torque, rms_torque ([joint 1, joint 2], N m); max_torque_step (N m per tick);
/// time_near, time_far (s); peak_speed_near, peak_speed_far (rad/s);
/// peak_tip_speed_near, peak_tip_speed_far, tip_speed_near, tip_speed_far (m/s, the
/// latter two means); approach_rate_near, approach_rate_far (rad/s, mean rate of
/// decrease of |q_d - q|); max_lyapunov_rise (J or None); ticks. The near/far values
/// are None where the run never was near (far).
#[pyfunction]
pub fn simulate(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<PySimResult> {
    let s = scenario.cast::<PyScenario>().map_err(|_| {
        crate::errors::type_err(format!(
            "`scenario` must be a Scenario, got {}",
            type_name(scenario)
        ))
    })?;
    let sc = s.get();
    let inner = sc.inner.clone();
    let r = py.detach(move || inner.run());
    let r = r.map_err(|e| scenario_err(py, &e, sc.source.as_deref()))?;
    result_object(py, r, Some(s.clone().unbind()))
}

/// simulate_batch(scenarios, threads=None, progress=True) -> list of SimResult, in input
/// order. The runs execute on `threads` Rust threads (default: the number of CPUs) with
/// the GIL released. `progress`: True (the default; None means the same) draws a
/// progress bar on stderr, False nothing, a
/// callable is called as progress(done, total) from the calling thread. Ctrl-C stops
/// after the runs in progress. The first failing scenario raises its ScenarioError.
#[pyfunction]
#[pyo3(signature = (scenarios, threads = None, progress = None), text_signature = "(scenarios, threads=None, progress=True)")]
pub fn simulate_batch(
    py: Python<'_>,
    scenarios: &Bound<'_, PyAny>,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<PySimResult>> {
    let mut objs: Vec<Py<PyScenario>> = Vec::new();
    for (i, item) in scenarios
        .try_iter()
        .map_err(|_| crate::errors::type_err("`scenarios` must be an iterable of Scenario"))?
        .enumerate()
    {
        let item = item?;
        let s = item.cast::<PyScenario>().map_err(|_| {
            crate::errors::type_err(format!(
                "`scenarios[{i}]` must be a Scenario, got {}",
                type_name(&item)
            ))
        })?;
        objs.push(s.clone().unbind());
    }
    let inners: Vec<Scenario> = objs.iter().map(|s| s.get().inner.clone()).collect();
    let n = inners.len();
    let threads = match threads {
        Some(0) => {
            return Err(crate::errors::input_err("`threads` must be >= 1"));
        }
        Some(t) => t,
        None => std::thread::available_parallelism()
            .map(|p| p.get())
            .unwrap_or(1),
    }
    .min(n.max(1));
    // progress: None/True -> bar, False -> none, callable -> callback.
    let (bar, callback): (bool, Option<Py<PyAny>>) = match progress {
        None => (true, None),
        Some(p) if p.is_none() => (true, None),
        Some(p) if p.cast::<PyBool>().is_ok() => (p.is_truthy()?, None),
        Some(p) if p.is_callable() => (false, Some(p.clone().unbind())),
        Some(p) => {
            return Err(crate::errors::type_err(format!(
                "`progress` must be a bool or a callable, got {}",
                type_name(p)
            )))
        }
    };
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let cancel = AtomicBool::new(false);
    let results: Mutex<Vec<Option<Result<SimResult, ScenarioError>>>> =
        Mutex::new((0..n).map(|_| None).collect());
    let interrupted: Mutex<Option<PyErr>> = Mutex::new(None);
    let report = |d: usize| {
        Python::attach(|py| -> PyResult<()> {
            py.check_signals()?;
            if let Some(cb) = &callback {
                cb.bind(py).call1((d, n))?;
            } else if bar {
                let width = 30usize;
                let filled = (d * width).checked_div(n).unwrap_or(width);
                let line = format!(
                    "\r[{}{}] {d}/{n}",
                    "#".repeat(filled),
                    "-".repeat(width - filled)
                );
                let stderr = py.import("sys")?.getattr("stderr")?;
                stderr.call_method1("write", (line,))?;
                if d == n {
                    stderr.call_method1("write", ("\n",))?;
                }
                stderr.call_method0("flush")?;
            }
            Ok(())
        })
    };
    py.detach(|| {
        std::thread::scope(|s| {
            for _ in 0..threads {
                s.spawn(|| loop {
                    if cancel.load(Ordering::Relaxed) {
                        break;
                    }
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n {
                        break;
                    }
                    let r = inners[i].run();
                    results.lock().expect("no poisoning")[i] = Some(r);
                    done.fetch_add(1, Ordering::Release);
                });
            }
            let mut last = usize::MAX;
            loop {
                let d = done.load(Ordering::Acquire);
                if d != last {
                    last = d;
                    if let Err(e) = report(d) {
                        cancel.store(true, Ordering::Relaxed);
                        *interrupted.lock().expect("no poisoning") = Some(e);
                        break;
                    }
                }
                if d >= n {
                    break;
                }
                std::thread::sleep(Duration::from_millis(50));
                if Python::attach(|py| py.check_signals()).is_err() {
                    cancel.store(true, Ordering::Relaxed);
                    *interrupted.lock().expect("no poisoning") =
                        Some(pyo3::exceptions::PyKeyboardInterrupt::new_err(
                            "simulate_batch interrupted",
                        ));
                    break;
                }
            }
        })
    });
    if let Some(e) = interrupted.into_inner().expect("no poisoning") {
        return Err(e);
    }
    let results = results.into_inner().expect("no poisoning");
    let mut out = Vec::with_capacity(n);
    for (i, (r, obj)) in results.into_iter().zip(objs).enumerate() {
        match r {
            Some(Ok(r)) => out.push(result_object(py, r, Some(obj))?),
            Some(Err(e)) => {
                let src = obj
                    .get()
                    .source
                    .clone()
                    .unwrap_or_else(|| format!("scenarios[{i}]"));
                return Err(scenario_err(py, &e, Some(&src)));
            }
            None => {
                return Err(crate::errors::input_err(format!(
                    "scenarios[{i}] did not run"
                )))
            }
        }
    }
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScenario>()?;
    m.add_class::<PySimResult>()?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_batch, m)?)?;
    Ok(())
}
