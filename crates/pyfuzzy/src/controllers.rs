//! arm_dyn's controllers in Python, usable in the user's own simulation loop.
//!
//! Every controller is a subclass of `Controller` and has
//! `torque(q, qdot, q_goal, t=0.0, obstacles=(), sensing_range=inf)` -> numpy (2,) (N m),
//! or (..., 2) for batched states (each element an independent tick), and
//! `control(...)` -> `ControlOutput` (one tick: torque plus what the controller observed).
//! Each tick the obstacles are posed at `t`, each link's nearest obstacle is sensed with
//! the controller's arm model, and arm_dyn's `Controller::torque` is called, exactly as
//! the simulator does. Each object keeps one run's memory (arm_dyn's `Controller::State`,
//! e.g. the sensed history the robust fuzzy preset differentiates): every `torque` /
//! `control` call is the next tick of that run, and `reset()` starts a new run.
//! Length: the four controller classes share the base class's tick, state and pickling;
//! splitting the harmonic class out first needs the base in a file of its own (no cycle).

use std::sync::Mutex;

use arm_dyn::control::any_controller::{AnyController, AnyState};
use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::khatib::{Khatib, KhatibGains};
use arm_dyn::control::pd_gravity::{PdGains, PdGravity};
use arm_dyn::control::{control_tick, ControlOutput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Vec2};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};

use crate::arm::PyArm;
use crate::control_output::{OutputRecord, PyControlOutput};
use crate::controller_state::{ControllerState, FieldScene};
use crate::convert::{count_arg, finite, map_vec2, vec2, vec2_out};
use crate::errors::{arm_err, input_err, type_err};
use crate::fis::PyPaperFis;
use crate::geometry::{obstacle_list, sensing_range_arg};
use crate::travel::{from_state, reduce, state, Reduced};
use crate::value::{from_kwargs, to_py};

/// The arm of a controller constructor (`None` = the paper's arm).
pub(crate) fn arm_arg(arm: Option<&Bound<'_, PyAny>>) -> PyResult<TwoLinkArm> {
    match arm {
        None => Ok(TwoLinkArm::paper()),
        Some(a) if a.is_none() => Ok(TwoLinkArm::paper()),
        Some(a) => Ok(a
            .cast::<PyArm>()
            .map_err(|_| type_err("`arm` must be a TwoLinkArm"))?
            .get()
            .inner),
    }
}

/// Base class of the controllers. Not constructible itself.
#[pyclass(subclass, frozen, module = "pyfuzzy", name = "Controller")]
pub struct PyController {
    pub inner: AnyController,
    /// The memory of the run that `torque` / `control` calls advance (module docs).
    memory: Mutex<AnyState>,
}

/// The scene arguments of a tick: `t` (s, finite), `sensing_range` (m, >= 0, inf =
/// unlimited) and the obstacles.
pub(crate) fn scene_args(
    t: f64,
    obstacles: Option<&Bound<'_, PyAny>>,
    sensing_range: f64,
) -> PyResult<(f64, f64, Vec<Obstacle>)> {
    let obs = match obstacles {
        None => Vec::new(),
        Some(o) => obstacle_list(o)?,
    };
    Ok((finite("t", t)?, sensing_range_arg(sensing_range)?, obs))
}

impl PyController {
    /// `inner` with a fresh memory.
    pub fn new(inner: AnyController) -> Self {
        Self {
            inner,
            memory: Mutex::new(AnyState::default()),
        }
    }

    /// The run's memory (a poisoned lock still holds a valid `Copy` state).
    fn memory(&self) -> std::sync::MutexGuard<'_, AnyState> {
        self.memory.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn tick(
        &self,
        q: &Bound<'_, PyAny>,
        qdot: &Bound<'_, PyAny>,
        q_goal: &Bound<'_, PyAny>,
        t: f64,
        obstacles: Option<&Bound<'_, PyAny>>,
        sensing_range: f64,
    ) -> PyResult<ControlOutput> {
        let state = ArmState::new(vec2("q", q)?, vec2("qdot", qdot)?);
        let goal: Vec2 = vec2("q_goal", q_goal)?;
        let (t, sensing_range, obs) = scene_args(t, obstacles, sensing_range)?;
        let out = control_tick(
            &self.inner,
            &mut self.memory(),
            self.inner.arm(),
            state,
            goal,
            &obs,
            t,
            sensing_range,
        );
        if !out.tau.iter().all(|v| v.is_finite()) {
            return Err(input_err(format!(
                "the controller returned a non-finite torque ({}, {})",
                out.tau.x, out.tau.y
            )));
        }
        Ok(out)
    }
}

#[allow(clippy::too_many_arguments)]
#[pymethods]
impl PyController {
    /// The joint torques (N m) for state q (rad), qdot (rad/s), goal q_goal (rad) at time
    /// t (s) among `obstacles` (posed at t; only those within `sensing_range` m of a link
    /// are sensed): numpy (2,) for one state, or (..., 2) for batches of shape (..., 2)
    /// whose leading dimensions broadcast as in the `TwoLinkArm` methods. Each element is
    /// an independent tick of the controller (the same obstacles and t for all) from this
    /// object's memory. Drives an external plant: apply it with a zero-order hold over
    /// your control period. A single state is the next tick of this object's run and
    /// advances its memory (`reset()` starts a new run); a batch of several leaves it as is.
    #[pyo3(signature = (q, qdot, q_goal, t = 0.0, obstacles = None, sensing_range = f64::INFINITY))]
    fn torque<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        q_goal: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        obstacles: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (t, sensing_range, obs) = scene_args(t, obstacles, sensing_range)?;
        let c = &self.inner;
        let memory = *self.memory();
        // `map_vec2` takes an `Fn`: the count and the last memory live in cells.
        let (calls, last) = (std::cell::Cell::new(0usize), std::cell::Cell::new(memory));
        let out = map_vec2(
            py,
            ["q", "qdot", "q_goal"],
            [q, qdot, q_goal],
            &[2],
            |[q, qdot, goal]| {
                let s = ArmState::new(q, qdot);
                let mut m = memory;
                let out = control_tick(c, &mut m, c.arm(), s, goal, &obs, t, sensing_range);
                calls.set(calls.get() + 1);
                last.set(m);
                [out.tau.x, out.tau.y]
            },
        );
        if calls.get() == 1 {
            *self.memory() = last.get();
        }
        out
    }

    /// Like `torque`, returning a `ControlOutput` with what the controller observed.
    #[pyo3(signature = (q, qdot, q_goal, t = 0.0, obstacles = None, sensing_range = f64::INFINITY))]
    fn control(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        qdot: &Bound<'_, PyAny>,
        q_goal: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        obstacles: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
    ) -> PyResult<PyControlOutput> {
        let _ = py;
        let out = self.tick(q, qdot, q_goal, t, obstacles, sensing_range)?;
        Ok(PyControlOutput {
            rec: OutputRecord::from(&out),
        })
    }

    /// Forgets what the controller remembers of earlier `torque` / `control` calls (its
    /// sensed history), so the next call is the first tick of a new run. Call it before
    /// each run of your own loop; a new controller starts fresh.
    fn reset(&self) {
        *self.memory() = AnyState::default();
    }

    /// 'fuzzy', 'pd_gravity', 'khatib' or 'harmonic'.
    #[getter]
    fn name(&self) -> &'static str {
        self.inner.name()
    }

    /// The controller's model of the arm (also used for sensing in `torque`).
    #[getter]
    fn arm(&self) -> PyArm {
        PyArm {
            inner: *self.inner.arm(),
        }
    }

    /// The gains as a dict (keys and layout as in the scenario files' `[controller]`
    /// table, without `kind`).
    #[getter]
    fn gains<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match &self.inner {
            AnyController::Fuzzy(c) => to_py(py, c.gains()),
            AnyController::PdGravity(c) => to_py(py, c.gains()),
            AnyController::Khatib(c) => to_py(py, c.gains()),
            AnyController::Harmonic(c) => to_py(py, c.params()),
        }
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let cls = match &self.inner {
            AnyController::Fuzzy(_) => "FuzzyController",
            AnyController::PdGravity(_) => "PdGravity",
            AnyController::Khatib(_) => "Khatib",
            AnyController::Harmonic(_) => "Harmonic",
        };
        Ok(format!("{cls}({})", self.gains(py)?.str()?))
    }

    /// Equal law, gains, arm model (and, for the harmonic field, scene).
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyController>()
            .map(|o| description(slf) == description(o))
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: `{arm, controller[, field]}` (controller_state.rs), built back exactly.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce(slf.as_any(), state(slf.py(), &description(slf))?)
    }

    /// A controller (of the right subclass) from its description.
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let py = cls.py();
        let s: ControllerState = from_state(py, state, "Controller")?;
        let c = py.detach(|| s.build())?;
        controller_object(py, c, s.field)
    }
}

/// The description of a controller object (its harmonic scene from the subclass).
pub fn description(c: &Bound<'_, PyController>) -> ControllerState {
    let field = c.cast::<PyHarmonic>().ok().map(|h| h.get().field.clone());
    ControllerState::of(&c.get().inner, field.as_ref())
}

/// The paper's fuzzy reactive controller, eq. (17) with Table 2 (docs/design.md sections 1, 3):
/// T = G(q) + K .* t(e_f, d) - K_D qdot + kp (q_d - q), with e_f = q - q_d (erratum) and
/// d the signed clipped distance per joint (d < 0: obstacle on the left).
///
/// Keyword gains, per joint (a pair, or one number for both): E (rad, error range),
/// K (N m per unit of consequent), Dm, Df (m, near and far distances, Df > Dm),
/// d_a (m, minimum approach distance), kd (N m s, damping), kp (N m/rad, optional
/// attractive P term, default 0). Defaults (the paper preset's): E = (1.5, 3.0), K = (15, 70),
/// Dm = (0.05, 0.20), Df = (0.15, 0.35), d_a = 0.15, kd = (8, 15), kp = 0; the robust
/// preset's (tuned, FuzzyController.robust): K = (29.73, 81.34), Df = (0.5025, 0.4583),
/// d_a = 0.1062, kd = (12.23, 12.38), lookahead = 0.471, the rest the paper's.
/// table: consequent tables replacing Table 2 (dimensionless; shape (5, 6) for both
/// joints or (2, 5, 6) per joint; rows BN..BP of e_f, columns FL..FR of d); None = Table 2.
/// preset: "paper" (default, eq. 17 exactly) or "robust" (FuzzyController.robust);
/// self_avoidance, anticipation (bool, None = the preset's): the robust mechanisms;
/// fold_angle (rad, 2.5), lookahead (s, 0.25; robust 0.471), rate_smoothing (s, 0.02): their settings;
/// goal_fade (rad, None = the preset's: 0.3 robust, 0 paper): within this joint error of
/// the goal the distance inputs fade toward far, trusting a safety filter to keep the
/// clearance there: without one, among moving obstacles, pass 0 (docs/design.md section 8). The safety filter is the scenario's [safety] table.
#[pyclass(extends = PyController, frozen, module = "pyfuzzy", name = "FuzzyController")]
pub struct PyFuzzyController;

#[allow(non_snake_case, clippy::too_many_arguments)]
#[pymethods]
impl PyFuzzyController {
    #[new]
    #[pyo3(signature = (arm = None, *, E = None, K = None, Dm = None, Df = None, d_a = None, kd = None, kp = None, table = None, preset = None, self_avoidance = None, anticipation = None, fold_angle = None, lookahead = None, rate_smoothing = None, goal_fade = None))]
    fn new(
        py: Python<'_>,
        arm: Option<&Bound<'_, PyAny>>,
        E: Option<&Bound<'_, PyAny>>,
        K: Option<&Bound<'_, PyAny>>,
        Dm: Option<&Bound<'_, PyAny>>,
        Df: Option<&Bound<'_, PyAny>>,
        d_a: Option<&Bound<'_, PyAny>>,
        kd: Option<&Bound<'_, PyAny>>,
        kp: Option<&Bound<'_, PyAny>>,
        table: Option<&Bound<'_, PyAny>>,
        preset: Option<&Bound<'_, PyAny>>,
        self_avoidance: Option<&Bound<'_, PyAny>>,
        anticipation: Option<&Bound<'_, PyAny>>,
        fold_angle: Option<&Bound<'_, PyAny>>,
        lookahead: Option<&Bound<'_, PyAny>>,
        rate_smoothing: Option<&Bound<'_, PyAny>>,
        goal_fade: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let g: FuzzyGains = from_kwargs(
            py,
            &[
                ("E", E),
                ("K", K),
                ("Dm", Dm),
                ("Df", Df),
                ("d_a", d_a),
                ("kd", kd),
                ("kp", kp),
                ("table", table),
                ("preset", preset),
                ("self_avoidance", self_avoidance),
                ("anticipation", anticipation),
                ("fold_angle", fold_angle),
                ("lookahead", lookahead),
                ("rate_smoothing", rate_smoothing),
                ("goal_fade", goal_fade),
            ],
            true,
        )?;
        let c = FuzzyReactive::new(arm_arg(arm)?, g).map_err(arm_err)?;
        Ok(PyClassInitializer::from(PyController::new(c.into())).add_subclass(Self))
    }

    /// The robust preset for `arm` (FuzzyController(arm, preset="robust", **kwargs)):
    /// self-avoidance, anticipation and the goal fade on, with tuned gains (the class
    /// docs); the other keywords as the constructor's, overriding them. In a scenario
    /// (`preset = "robust"`) the safety filter runs too, with its own tuned settings
    /// (`Scenario.safety`).
    #[classmethod]
    #[pyo3(signature = (arm = None, **kwargs))]
    fn robust<'py>(
        cls: &Bound<'py, pyo3::types::PyType>,
        arm: Option<&Bound<'py, PyAny>>,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = cls.py();
        let kw = PyDict::new(py);
        if let Some(k) = kwargs {
            if k.contains("preset")? {
                return Err(type_err(
                    "FuzzyController.robust() sets preset=\"robust\" itself; pass no preset",
                ));
            }
            kw.update(k.as_mapping())?;
        }
        kw.set_item("preset", "robust")?;
        cls.call((arm,), Some(&kw))
    }

    /// The two joints' rule bases [PaperFis, PaperFis].
    #[getter]
    fn rule_bases(self_: PyRef<'_, Self>) -> PyResult<Vec<PyPaperFis>> {
        let c = fuzzy(&self_.as_super().inner)?;
        Ok(c.rule_bases()
            .iter()
            .map(|f| PyPaperFis { inner: *f })
            .collect())
    }

    /// The fuzzy part K .* t(e_f, d) (N m) for e_f = q - q_d (rad, pair) and d (m,
    /// pair; None or inf for a joint that senses nothing).
    fn fuzzy_torque<'py>(
        self_: PyRef<'py, Self>,
        e_f: &Bound<'py, PyAny>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = self_.py();
        let c = fuzzy(&self_.as_super().inner)?;
        let e: Vec2 = vec2("e_f", e_f)?;
        let dv: Vec<Option<f64>> = d
            .extract::<Vec<Option<f64>>>()
            .map_err(|_| type_err("`d` must be a pair of floats or None"))?;
        if dv.len() != 2 {
            return Err(input_err(format!(
                "`d` must have 2 entries, got {}",
                dv.len()
            )));
        }
        let mut dd = [None; 2];
        for i in 0..2 {
            dd[i] = match dv[i] {
                None => None,
                Some(x) if x.is_infinite() => None,
                Some(x) if x.is_nan() => {
                    return Err(input_err(format!("`d[{i}]` must not be NaN")));
                }
                Some(x) => Some(x),
            };
        }
        Ok(vec2_out(py, c.fuzzy_torque(e, dd)))
    }
}

fn fuzzy(c: &AnyController) -> PyResult<&FuzzyReactive> {
    match c {
        AnyController::Fuzzy(f) => Ok(f),
        AnyController::PdGravity(_) | AnyController::Khatib(_) | AnyController::Harmonic(_) => {
            Err(type_err("not a fuzzy controller"))
        }
    }
}

/// PD plus gravity, eq. (14): T = G(q) + kp (q_d - q) - kd qdot. Ignores obstacles.
/// Keyword gains per joint: kp (N m/rad, default (2, 5)), kd (N m s, default (8, 15)).
#[pyclass(extends = PyController, frozen, module = "pyfuzzy", name = "PdGravity")]
pub struct PyPdGravity;

#[pymethods]
impl PyPdGravity {
    #[new]
    #[pyo3(signature = (arm = None, *, kp = None, kd = None))]
    fn new(
        py: Python<'_>,
        arm: Option<&Bound<'_, PyAny>>,
        kp: Option<&Bound<'_, PyAny>>,
        kd: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let g: PdGains = from_kwargs(py, &[("kp", kp), ("kd", kd)], true)?;
        let c = PdGravity::new(arm_arg(arm)?, g).map_err(arm_err)?;
        Ok(PyClassInitializer::from(PyController::new(c.into())).add_subclass(Self))
    }

    /// The goal well 1/2 e^T Kp e (J) at q for goal q_goal.
    fn goal_potential(
        self_: PyRef<'_, Self>,
        q: &Bound<'_, PyAny>,
        q_goal: &Bound<'_, PyAny>,
    ) -> PyResult<f64> {
        match &self_.as_super().inner {
            AnyController::PdGravity(c) => {
                Ok(c.goal_potential(vec2("q", q)?, vec2("q_goal", q_goal)?))
            }
            AnyController::Fuzzy(_) | AnyController::Khatib(_) | AnyController::Harmonic(_) => {
                Err(type_err("not a PdGravity controller"))
            }
        }
    }
}

/// Khatib's FIRAS repulsion plus a quadratic goal well:
/// T = G(q) - kp (q - q_d) + sum_k J_pk^T F_k - kd qdot, F(rho) = eta (1/rho - 1/rho0)/rho^2.
/// Keyword gains: kp (N m/rad, (2, 5)), kd (N m s, (8, 15)), eta (N m^3, 0.002),
/// rho0 (m, influence distance, 0.25), rho_min (m, saturation distance, 0.02).
#[pyclass(extends = PyController, frozen, module = "pyfuzzy", name = "Khatib")]
pub struct PyKhatib;

#[pymethods]
impl PyKhatib {
    #[new]
    #[pyo3(signature = (arm = None, *, kp = None, kd = None, eta = None, rho0 = None, rho_min = None))]
    fn new(
        py: Python<'_>,
        arm: Option<&Bound<'_, PyAny>>,
        kp: Option<&Bound<'_, PyAny>>,
        kd: Option<&Bound<'_, PyAny>>,
        eta: Option<&Bound<'_, PyAny>>,
        rho0: Option<&Bound<'_, PyAny>>,
        rho_min: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let g: KhatibGains = from_kwargs(
            py,
            &[
                ("kp", kp),
                ("kd", kd),
                ("eta", eta),
                ("rho0", rho0),
                ("rho_min", rho_min),
            ],
            true,
        )?;
        let c = Khatib::new(arm_arg(arm)?, g).map_err(arm_err)?;
        Ok(PyClassInitializer::from(PyController::new(c.into())).add_subclass(Self))
    }

    /// |F| (N) at signed clearance rho (m).
    fn force_magnitude(
        self_: PyRef<'_, Self>,
        #[pyo3(from_py_with = crate::convert::real::rho)] rho: f64,
    ) -> PyResult<f64> {
        Ok(khatib(&self_.as_super().inner)?.force_magnitude(finite("rho", rho)?))
    }

    /// U_rep (J) at signed clearance rho (m).
    fn repulsive_potential(
        self_: PyRef<'_, Self>,
        #[pyo3(from_py_with = crate::convert::real::rho)] rho: f64,
    ) -> PyResult<f64> {
        Ok(khatib(&self_.as_super().inner)?.repulsive_potential(finite("rho", rho)?))
    }

    /// The goal well j_goal (J) at q for goal q_goal.
    fn goal_potential(
        self_: PyRef<'_, Self>,
        q: &Bound<'_, PyAny>,
        q_goal: &Bound<'_, PyAny>,
    ) -> PyResult<f64> {
        Ok(khatib(&self_.as_super().inner)?.goal_potential(vec2("q", q)?, vec2("q_goal", q_goal)?))
    }
}

fn khatib(c: &AnyController) -> PyResult<&Khatib> {
    match c {
        AnyController::Khatib(k) => Ok(k),
        AnyController::Fuzzy(_) | AnyController::PdGravity(_) | AnyController::Harmonic(_) => {
            Err(type_err("not a Khatib controller"))
        }
    }
}

/// The harmonic-potential controller, eq. (16): T = G(q) - grad j_art(q) - kd qdot, with
/// j_art a regularised sink at the goal plus Kim-Khosla source panels on the C-obstacle
/// boundaries (docs/design.md section 4). The field is built at construction for `goal` and the
/// obstacles posed at time `t` (frozen there: static obstacles only); the controller
/// steers to that goal whatever `q_goal` `torque` is given.
///
/// Keyword parameters: kd (N m s, (8, 15)), sink_strength (J, 4.0), eps (rad, goal-ball
/// radius, 0.4), grid (samples per axis, 96), contour_level (m, 0.06), simplify_tol (rad,
/// 0.01), max_panel_len (rad, 0.1), domain ((lo, hi) joint box, rad, [-pi, pi]^2).
/// Construction costs a clearance grid and a dense solve (tens of ms).
#[pyclass(extends = PyController, frozen, module = "pyfuzzy", name = "Harmonic")]
pub struct PyHarmonic {
    field: FieldScene,
}

#[allow(clippy::too_many_arguments)]
#[pymethods]
impl PyHarmonic {
    #[new]
    #[pyo3(signature = (obstacles, goal, arm = None, *, t = 0.0, kd = None, sink_strength = None, eps = None, grid = None, contour_level = None, simplify_tol = None, max_panel_len = None, domain = None))]
    fn new(
        py: Python<'_>,
        obstacles: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        arm: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        kd: Option<&Bound<'_, PyAny>>,
        sink_strength: Option<&Bound<'_, PyAny>>,
        eps: Option<&Bound<'_, PyAny>>,
        grid: Option<&Bound<'_, PyAny>>,
        contour_level: Option<&Bound<'_, PyAny>>,
        simplify_tol: Option<&Bound<'_, PyAny>>,
        max_panel_len: Option<&Bound<'_, PyAny>>,
        domain: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        if let Some(g) = grid.filter(|g| !g.is_none()) {
            count_arg("grid", g)?;
        }
        // `domain` is (lo, hi) here, `{ lo, hi }` in a file.
        let domain = match domain.filter(|d| !d.is_none()) {
            None => None,
            Some(o) => {
                let (lo, hi): (Bound<'_, PyAny>, Bound<'_, PyAny>) = o
                    .extract()
                    .map_err(|_| type_err("`domain` must be (lo, hi) with lo, hi pairs (rad)"))?;
                let d = PyDict::new(py);
                d.set_item("lo", lo)?;
                d.set_item("hi", hi)?;
                Some(d.into_any())
            }
        };
        let p: HarmonicParams = from_kwargs(
            py,
            &[
                ("kd", kd),
                ("sink_strength", sink_strength),
                ("eps", eps),
                ("grid", grid),
                ("contour_level", contour_level),
                ("simplify_tol", simplify_tol),
                ("max_panel_len", max_panel_len),
                ("domain", domain.as_ref()),
            ],
            true,
        )?;
        let arm = arm_arg(arm)?;
        let obs = obstacle_list(obstacles)?;
        let goal: Vec2 = vec2("goal", goal)?;
        let t = finite("t", t)?;
        let c = py
            .detach(|| HarmonicController::with_obstacles_at(arm, &obs, t, goal, p))
            .map_err(arm_err)?;
        let field = FieldScene::new(goal, t, &obs);
        Ok(PyClassInitializer::from(PyController::new(c.into())).add_subclass(Self { field }))
    }

    /// The goal q_d (rad) the field was built for.
    #[getter]
    fn goal<'py>(self_: PyRef<'py, Self>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = self_.py();
        Ok(vec2_out(py, harmonic(&self_.as_super().inner)?.goal()))
    }

    /// j_art(q) (J).
    fn potential(self_: PyRef<'_, Self>, q: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(harmonic(&self_.as_super().inner)?.potential(vec2("q", q)?))
    }

    /// grad_q j_art(q) (N m).
    fn gradient<'py>(
        self_: PyRef<'py, Self>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = self_.py();
        Ok(vec2_out(
            py,
            harmonic(&self_.as_super().inner)?.gradient(vec2("q", q)?),
        ))
    }

    /// Appendix B's Lyapunov function V = j_art(q) + qdot^T M qdot / 2 (J).
    fn lyapunov(
        self_: PyRef<'_, Self>,
        q: &Bound<'_, PyAny>,
        qdot: &Bound<'_, PyAny>,
    ) -> PyResult<f64> {
        let s = ArmState::new(vec2("q", q)?, vec2("qdot", qdot)?);
        Ok(harmonic(&self_.as_super().inner)?.lyapunov(&s))
    }

    /// Number of source panels of the field.
    #[getter]
    fn panel_count(self_: PyRef<'_, Self>) -> PyResult<usize> {
        Ok(harmonic(&self_.as_super().inner)?.source_panels().len())
    }
}

fn harmonic(c: &AnyController) -> PyResult<&HarmonicController> {
    match c {
        AnyController::Harmonic(h) => Ok(h),
        AnyController::Fuzzy(_) | AnyController::PdGravity(_) | AnyController::Khatib(_) => {
            Err(type_err("not a Harmonic controller"))
        }
    }
}

/// A Python object of the right subclass for `c` (`field`: the scene a harmonic field was
/// built for).
pub fn controller_object(
    py: Python<'_>,
    c: AnyController,
    field: Option<FieldScene>,
) -> PyResult<Py<PyAny>> {
    let base = |c| PyClassInitializer::from(PyController::new(c));
    Ok(match c {
        c @ AnyController::Fuzzy(_) => {
            Py::new(py, base(c).add_subclass(PyFuzzyController))?.into_any()
        }
        c @ AnyController::PdGravity(_) => {
            Py::new(py, base(c).add_subclass(PyPdGravity))?.into_any()
        }
        c @ AnyController::Khatib(_) => Py::new(py, base(c).add_subclass(PyKhatib))?.into_any(),
        c @ AnyController::Harmonic(_) => {
            let field =
                field.ok_or_else(|| input_err("internal: a harmonic field without scene"))?;
            Py::new(py, base(c).add_subclass(PyHarmonic { field }))?.into_any()
        }
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyControlOutput>()?;
    m.add_class::<PyController>()?;
    m.add_class::<PyFuzzyController>()?;
    m.add_class::<PyPdGravity>()?;
    m.add_class::<PyKhatib>()?;
    m.add_class::<PyHarmonic>()?;
    m.add("FuzzyReactive", m.getattr("FuzzyController")?)?;
    Ok(())
}
