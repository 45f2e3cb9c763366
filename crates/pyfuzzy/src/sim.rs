//! The simulator in Python: `simulate`, `simulate_batch` (arm_dyn's batch runner) and the
//! `SimResult` they return (the trajectory as numpy columns, the metrics through serde).

use core::ops::ControlFlow;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex, PoisonError};

use arm_dyn::scenario::{Scenario, ScenarioError};
use arm_dyn::sim::batch::{default_threads, progress_bar, run_batch_polling, POLL};
use arm_dyn::sim::simulator::SimResult;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyType};

use crate::convert::{array_out, count_arg, type_name};
use crate::errors::{input_err, type_err};
use crate::scenario::{scenario_arg, scenario_err, PyScenario};
use crate::travel::{item, reduce, Reduced};
use crate::value::to_py;

/// Declares `PySimResult` with one numpy column per name, listed once: the getters,
/// the pickled state and `==` all follow this list.
macro_rules! sim_result {
    ($($col:ident),* $(,)?) => {
        /// The outcome of `simulate`: the recorded trajectory as numpy arrays (one row per
        /// control tick plus the final instant), the metrics dict and the final state.
        ///
        /// Arrays: t (n,) s; q, qdot (n, 2) rad, rad/s; tau (n, 2) applied torque, tau_command
        /// (n, 2) commanded torque (N m); e (n, 2) = q_d - q (rad, eq. 12); observed_e (n, 2)
        /// the error the controller acted on, also q_d - q (the fuzzy law's own input e_f =
        /// q - q_d is -observed_e); d (n, 2) the distance
        /// input per joint (m, signed clipped for the fuzzy law; inf = nothing sensed); tip
        /// (n, 2) m; tip_speed (n,) m/s; tip_clearance (n,) m (end effector to the nearest
        /// obstacle, figures 11-14); clearances (n, 2) each link's clearance (m); potential
        /// (n,) j_art (J, NaN without a potential); V (n,) the Lyapunov function (J, NaN without).
        ///
        /// Pickles, deep-copies and compares (`==`) by value; unhashable.
        #[pyclass(frozen, module = "pyfuzzy", name = "SimResult")]
        #[allow(non_snake_case)]
        pub struct PySimResult {
            $(
                #[pyo3(get)]
                $col: Py<PyAny>,
            )*
            /// The metrics (see `simulate`).
            #[pyo3(get)]
            metrics: Py<PyDict>,
            /// The controller's name.
            #[pyo3(get)]
            controller: String,
            /// The scenario that was run (None when unknown).
            #[pyo3(get)]
            scenario: Option<Py<PyScenario>>,
        }

        impl PySimResult {
            /// The columns by name, in declaration order.
            fn columns(&self) -> Vec<(&'static str, &Py<PyAny>)> {
                vec![$((stringify!($col), &self.$col)),*]
            }

            /// A result from its columns (a dict by name) and the rest.
            fn from_columns(
                cols: &Bound<'_, PyDict>,
                metrics: Py<PyDict>,
                controller: String,
                scenario: Option<Py<PyScenario>>,
            ) -> PyResult<Self> {
                Ok(Self {
                    $($col: column(cols, stringify!($col))?,)*
                    metrics,
                    controller,
                    scenario,
                })
            }
        }
    };
}

sim_result!(
    t,
    q,
    qdot,
    tau,
    tau_command,
    e,
    observed_e,
    d,
    tip,
    tip_speed,
    tip_clearance,
    clearances,
    potential,
    V,
    final_q,
    final_qdot,
);

/// Column `name` of a pickled state: a float64 numpy array (copied only when it is not
/// one already).
fn column(cols: &Bound<'_, PyDict>, name: &str) -> PyResult<Py<PyAny>> {
    let py = cols.py();
    let c = cols
        .get_item(name)?
        .ok_or_else(|| type_err(format!("SimResult: the state has no column `{name}`")))?;
    let np = py.import("numpy")?;
    let kw = PyDict::new(py);
    kw.set_item("dtype", np.getattr("float64")?)?;
    Ok(np
        .call_method("ascontiguousarray", (c,), Some(&kw))?
        .unbind())
}

#[pymethods]
impl PySimResult {
    /// Number of recorded rows.
    fn __len__(&self, py: Python<'_>) -> PyResult<usize> {
        self.t.bind(py).len()
    }

    /// Equal columns (bit for bit, NaN equal to NaN), metrics, controller and scenario.
    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        let Ok(o) = other.cast::<PySimResult>() else {
            return Ok(false);
        };
        let o = o.get();
        if self.controller != o.controller || !self.metrics.bind(py).eq(o.metrics.bind(py))? {
            return Ok(false);
        }
        let same_scenario = match (&self.scenario, &o.scenario) {
            (None, None) => true,
            (Some(a), Some(b)) => a.get().inner == b.get().inner,
            _ => false,
        };
        if !same_scenario {
            return Ok(false);
        }
        let np = py.import("numpy")?;
        let kw = PyDict::new(py);
        kw.set_item("equal_nan", true)?;
        for ((_, a), (_, b)) in self.columns().into_iter().zip(o.columns()) {
            let eq = np.call_method("array_equal", (a, b), Some(&kw))?;
            if !eq.is_truthy()? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// to_dict(trajectory=True) -> dict: `{"controller", "scenario" (its file layout, or
    /// None), "metrics", "columns": {name: nested lists}}`, JSON-safe:
    /// `json.dumps(r.to_dict(), allow_nan=False)` works, NaN given as None and +-inf as the
    /// strings "inf" / "-inf" (pyfuzzy.results). `trajectory=False` leaves the recorded
    /// columns out (only final_q and final_qdot).
    #[pyo3(signature = (trajectory = true))]
    fn to_dict<'py>(slf: &Bound<'py, Self>, trajectory: bool) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import("pyfuzzy.results")?
            .call_method1("result_to_dict", (slf, trajectory))
    }

    /// save(path) -> pathlib.Path: the result as a compressed .npz (every column exact,
    /// the metrics, the scenario as TOML); `pyfuzzy.load_result(path)` reads it back equal
    /// (`==`), bit for bit (pyfuzzy.results).
    fn save<'py>(slf: &Bound<'py, Self>, path: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import("pyfuzzy.results")?
            .call_method1("save_result", (slf, path))
    }

    /// Pickling: `{"columns": {name: array}, "metrics", "controller", "scenario"}`; the
    /// arrays travel as numpy arrays (bit for bit, NaN and inf kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let py = slf.py();
        let r = slf.get();
        let cols = PyDict::new(py);
        for (k, v) in r.columns() {
            cols.set_item(k, v)?;
        }
        let d = PyDict::new(py);
        d.set_item("columns", cols)?;
        d.set_item("metrics", &r.metrics)?;
        d.set_item("controller", &r.controller)?;
        d.set_item("scenario", &r.scenario)?;
        reduce(slf.as_any(), d.into_any())
    }

    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let cols = item(state, "columns", "SimResult")?;
        let cols = cols
            .cast::<PyDict>()
            .map_err(|_| type_err("SimResult: `columns` must be a dict"))?;
        let metrics = item(state, "metrics", "SimResult")?
            .cast_into::<PyDict>()
            .map_err(|_| type_err("SimResult: `metrics` must be a dict"))?;
        let controller: String = item(state, "controller", "SimResult")?.extract()?;
        let scenario = item(state, "scenario", "SimResult")?;
        let scenario = if scenario.is_none() {
            None
        } else {
            Some(
                scenario
                    .cast_into::<PyScenario>()
                    .map_err(|_| type_err("SimResult: `scenario` must be a Scenario or None"))?
                    .unbind(),
            )
        };
        let _ = cls;
        Self::from_columns(cols, metrics.unbind(), controller, scenario)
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

fn result_object(
    py: Python<'_>,
    r: SimResult,
    scenario: Option<Py<PyScenario>>,
) -> PyResult<PySimResult> {
    let metrics = to_py(py, &r.metrics)?.cast_into::<PyDict>()?.unbind();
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
        V: col1(py, tr.lyapunov),
        metrics,
        controller: r.controller.to_owned(),
        final_q: col1(py, vec![fs.q.x, fs.q.y]),
        final_qdot: col1(py, vec![fs.qdot.x, fs.qdot.y]),
        scenario,
    })
}

/// simulate(scenario) -> SimResult: runs the scenario in Rust with the GIL released.
/// `scenario`: a Scenario, or a dict of what `Scenario(...)` takes (objects allowed).
///
/// `result.metrics` keys: success, collided, self_collided (bool); stop_reason (str:
/// goal_reached, collision, self_collision, diverged, too_fast, stalled, time_limit) and stop (a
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
    let s = scenario_arg(scenario, "scenario")?;
    let sc = s.get();
    let r = run_interruptible(py, &sc.inner)?;
    let r = r.map_err(|e| scenario_err(py, &e, sc.source.as_deref()))?;
    result_object(py, r, Some(s.clone().unbind()))
}

/// Runs `scenario` on a worker thread while this one, the GIL released, waits in slices
/// of [`POLL`] and checks for signals between them: Ctrl-C sets the run's cancel flag
/// (read every few thousand plant steps by arm_dyn), the worker ends within
/// milliseconds, and the signal's exception (`KeyboardInterrupt`) is raised.
fn run_interruptible(
    py: Python<'_>,
    scenario: &Scenario,
) -> PyResult<Result<SimResult, ScenarioError>> {
    type Outcome = Result<Option<SimResult>, ScenarioError>;
    let cancel = AtomicBool::new(false);
    let slot: Mutex<Option<Outcome>> = Mutex::new(None);
    let ready = Condvar::new();
    std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("pyfuzzy-simulate".to_owned())
            .spawn_scoped(scope, || {
                let r = scenario.run_cancellable(&cancel);
                *slot.lock().unwrap_or_else(PoisonError::into_inner) = Some(r);
                ready.notify_all();
            })
            .map_err(|e| input_err(format!("cannot start the simulation thread: {e}")))?;
        loop {
            let mut got = py.detach(|| {
                let guard = slot.lock().unwrap_or_else(PoisonError::into_inner);
                let (mut guard, _) = ready
                    .wait_timeout_while(guard, POLL, |r| r.is_none())
                    .unwrap_or_else(PoisonError::into_inner);
                guard.take()
            });
            if got.is_none() && worker.is_finished() {
                // The worker may have stored its outcome after the wait timed out and then
                // ended: its store happened before it finished, so look once more.
                got = slot.lock().unwrap_or_else(PoisonError::into_inner).take();
            }
            match got {
                Some(Ok(Some(r))) => {
                    let _ = worker.join();
                    py.check_signals()?;
                    return Ok(Ok(r));
                }
                Some(Err(e)) => {
                    let _ = worker.join();
                    return Ok(Err(e));
                }
                // Cancelled runs end only after a signal, which returned below.
                Some(Ok(None)) => {
                    let _ = worker.join();
                    return Err(input_err("internal: the simulation stopped early"));
                }
                None if worker.is_finished() => {
                    let _ = worker.join();
                    return Err(input_err("internal: the simulation thread failed"));
                }
                None => {
                    if let Err(e) = py.check_signals() {
                        cancel.store(true, Ordering::Relaxed);
                        let _ = worker.join();
                        return Err(e);
                    }
                }
            }
        }
    })
}

/// simulate_batch(scenarios, threads=None, progress=None) -> list of SimResult, in input
/// order. The runs execute on `threads` worker threads (arm_dyn's batch runner; default:
/// the number of CPUs) with the GIL released. `progress`: a callable is called as
/// progress(done, total) from the calling thread; True draws a bar on stderr; None (the
/// default) draws it only when stderr is a terminal and there is more than one scenario;
/// False draws nothing. Ctrl-C (checked every 50 ms) or an exception from the callable
/// stops the runs in progress within milliseconds and is raised. The first failing scenario raises its ScenarioError.
#[pyfunction]
#[pyo3(signature = (scenarios, threads = None, progress = None))]
pub fn simulate_batch(
    py: Python<'_>,
    scenarios: &Bound<'_, PyAny>,
    threads: Option<&Bound<'_, PyAny>>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<PySimResult>> {
    let mut objs: Vec<Py<PyScenario>> = Vec::new();
    for (i, item) in scenarios
        .try_iter()
        .map_err(|_| crate::errors::type_err("`scenarios` must be an iterable of Scenario"))?
        .enumerate()
    {
        let item = item?;
        let s = scenario_arg(&item, &format!("scenarios[{i}]"))?;
        objs.push(s.unbind());
    }
    let inners: Vec<Scenario> = objs.iter().map(|s| s.get().inner.clone()).collect();
    let n = inners.len();
    let threads = match threads.filter(|t| !t.is_none()) {
        None => default_threads(),
        Some(t) => match count_arg("threads", t)? {
            0 => return Err(crate::errors::input_err("`threads` must be >= 1, got 0")),
            t => t,
        },
    };
    let stderr = py.import("sys")?.getattr("stderr")?;
    let (bar, callback): (bool, Option<Py<PyAny>>) = match progress {
        None => {
            let tty = stderr
                .call_method0("isatty")
                .and_then(|b| b.is_truthy())
                .unwrap_or(false);
            (tty && n > 1, None)
        }
        Some(p) if p.cast::<PyBool>().is_ok() => (p.is_truthy()?, None),
        Some(p) if p.is_callable() => (false, Some(p.clone().unbind())),
        Some(p) => {
            return Err(crate::errors::type_err(format!(
                "`progress` must be None, a bool or a callable, got {}",
                type_name(p)
            )))
        }
    };
    let stderr = stderr.unbind();
    let mut interrupted: Option<PyErr> = None;
    let mut last = usize::MAX;
    // Called every POLL: signals are checked each time, the progress only when it moved.
    let mut report = |d: usize, n: usize| -> PyResult<()> {
        Python::attach(|py| {
            py.check_signals()?;
            if d == last {
                return Ok(());
            }
            last = d;
            if let Some(cb) = &callback {
                cb.bind(py).call1((d, n))?;
            } else if bar {
                let e = stderr.bind(py);
                e.call_method1("write", (format!("\r{}", progress_bar(d, n, 30)),))?;
                if d == n {
                    e.call_method1("write", ("\n",))?;
                }
                e.call_method0("flush")?;
            }
            Ok(())
        })
    };
    let results = py
        .detach(|| {
            let run = |s: &Scenario, cancel: &AtomicBool| s.run_cancellable(cancel);
            run_batch_polling(&inners, threads, run, |d, n| match report(d, n) {
                Ok(()) => ControlFlow::Continue(()),
                Err(e) => {
                    interrupted.get_or_insert(e);
                    ControlFlow::Break(())
                }
            })
        })
        .map_err(|e| crate::errors::input_err(e.to_string()))?;
    if let Some(e) = interrupted {
        return Err(e);
    }
    let mut out = Vec::with_capacity(n);
    for (i, (r, obj)) in results.into_iter().zip(objs).enumerate() {
        match r {
            Some(Ok(Some(r))) => out.push(result_object(py, r, Some(obj))?),
            Some(Err(e)) => {
                let src = obj
                    .get()
                    .source
                    .clone()
                    .unwrap_or_else(|| format!("scenarios[{i}]"));
                return Err(scenario_err(py, &e, Some(&src)));
            }
            Some(Ok(None)) | None => {
                return Err(crate::errors::input_err(format!(
                    "scenarios[{i}] did not run"
                )))
            }
        }
    }
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySimResult>()?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_batch, m)?)?;
    Ok(())
}
