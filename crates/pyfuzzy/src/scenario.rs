//! arm_dyn's `Scenario` in Python: the binding keeps the Rust value and derives everything
//! it shows from it (`to_dict`, `sim`, `arm`, `obstacles`, ...), so nothing can drift.

use arm_dyn::scenario::{Scenario, ScenarioError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};

use crate::arm::PyArm;
use crate::controller_state::FieldScene;
use crate::controllers::controller_object;
use crate::convert::type_name;
use crate::errors::{raise, Class};
use crate::geometry::obstacle_object;
use crate::scene_objects::{scenario_tables, to_toml_objects};
use crate::travel::{item, reduce, state, Reduced};
use crate::value::{to_py, toml_to_py};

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
        // The number refused, or for TOML syntax the 1-based line (as for engine files).
        match e {
            ScenarioError::Syntax { line, .. } if *line > 0 => Some(*line as f64),
            _ => e.value(),
        },
    )
}

/// A validated scenario: the arm, the controller and its gains, start, goal, obstacles,
/// simulation settings and limits (see scenarios/*.toml for the schema; SI units).
///
/// Build it from objects, `Scenario(arm=pf.TwoLinkArm.paper(), controller=pf.FuzzyController(),
/// obstacles=[pf.Disk(...), ...], start=(1.0, 0.3), goal=(-1.0, 0.3), sim={...},
/// limits={...}, name=..., description=...)`, or with `pyfuzzy.load_scenario(path)`,
/// `Scenario.from_file(path)`, `Scenario.from_dict(d)` or `Scenario.from_toml(text)`:
/// objects and TOML are two spellings of the same scenario (an object stands for its table;
/// `to_dict`, `to_toml` and the constructor agree). Errors are `ScenarioError`s naming the
/// file, the key and what was expected. `to_dict()` (and `data`) give it back in the layout
/// of a scenario file; `replace({"obstacles[2].motion.velocity": (0, 0.5)})` makes a
/// changed copy. Pickles and compares (`==`) by value (the source is not compared);
/// unhashable.
#[pyclass(frozen, module = "pyfuzzy", name = "Scenario")]
pub struct PyScenario {
    pub inner: Scenario,
    pub source: Option<String>,
}

impl PyScenario {
    /// A scenario built in Rust (the scene generator), validated.
    pub fn checked(py: Python<'_>, inner: Scenario, source: String) -> PyResult<Self> {
        inner
            .validate()
            .map_err(|e| scenario_err(py, &e, Some(&source)))?;
        Ok(Self {
            inner,
            source: Some(source),
        })
    }

    fn err(&self, py: Python<'_>, e: &ScenarioError) -> PyErr {
        scenario_err(py, e, self.source.as_deref())
    }
}

/// The scenario an argument stands for: a `Scenario` as it is, a dict as
/// `Scenario(**d)` (file layout, objects allowed); `what` names the argument in errors.
pub fn scenario_arg<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyScenario>> {
    if let Ok(s) = obj.cast::<PyScenario>() {
        return Ok(s.clone());
    }
    if obj.cast::<PyDict>().is_ok() {
        let s = PyScenario::from_dict(obj.py(), obj, Some(what.to_owned()))?;
        return Bound::new(obj.py(), s);
    }
    Err(crate::errors::type_err(format!(
        "`{what}` must be a Scenario or a dict of its keys (arm, controller, obstacles, ...), got {}",
        type_name(obj)
    )))
}

#[pymethods]
impl PyScenario {
    /// Scenario(*, arm=None, controller, start, goal, obstacles=(), sim=None, limits=None,
    /// safety=None, name="", description=""): a scenario from objects or tables. `arm`: a TwoLinkArm or
    /// an `[arm]` dict (default: the controller object's arm, else the paper's);
    /// `controller`: a Controller object (its gains; a Harmonic field is rebuilt for this
    /// scene), a `[controller]` dict or a kind name; `start`, `goal`: q pairs (rad) or
    /// `{q, qdot}` dicts; `obstacles`: Disk/Box/Polygon objects or `[[obstacles]]` dicts;
    /// `sim`, `limits`, `safety` (the safety filter's `[safety]` table): dicts of settings.
    /// Validated as a file is.
    #[new]
    #[pyo3(signature = (*, arm = None, controller = None, start = None, goal = None, obstacles = None, sim = None, limits = None, safety = None, name = None, description = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        arm: Option<&Bound<'_, PyAny>>,
        controller: Option<&Bound<'_, PyAny>>,
        start: Option<&Bound<'_, PyAny>>,
        goal: Option<&Bound<'_, PyAny>>,
        obstacles: Option<&Bound<'_, PyAny>>,
        sim: Option<&Bound<'_, PyAny>>,
        limits: Option<&Bound<'_, PyAny>>,
        safety: Option<&Bound<'_, PyAny>>,
        name: Option<&Bound<'_, PyAny>>,
        description: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let d = PyDict::new(py);
        let given = [
            ("name", name),
            ("description", description),
            ("arm", arm),
            ("controller", controller),
            ("start", start),
            ("goal", goal),
            ("obstacles", obstacles),
            ("sim", sim),
            ("limits", limits),
            ("safety", safety),
        ];
        for (k, v) in given {
            if let Some(v) = v.filter(|v| !v.is_none()) {
                d.set_item(k, v)?;
            }
        }
        let mut s = Self::from_dict(py, d.as_any(), Some("Scenario()".to_owned()))?;
        s.source = None;
        Ok(s)
    }

    /// A scenario from a dict in the layout of a scenario file (as `tomllib` returns it;
    /// objects and the constructor's shorthands allowed); `source` (a file name) prefixes
    /// error messages.
    #[staticmethod]
    #[pyo3(signature = (data, source = None))]
    pub fn from_dict(
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        source: Option<String>,
    ) -> PyResult<Self> {
        let src = source.clone().unwrap_or_else(|| "<dict>".to_owned());
        let Ok(d) = data.cast::<PyDict>() else {
            return Err(raise(
                py,
                Class::Scenario,
                format!("{src}: expected a table (dict), got {}", type_name(data)),
                "Parse",
                None,
                None,
            ));
        };
        let plain = scenario_tables(py, d, &src)?;
        let value = to_toml_objects(py, plain.as_any(), "", &src)?;
        let inner = Scenario::from_value(&value).map_err(|e| scenario_err(py, &e, Some(&src)))?;
        Ok(Self { inner, source })
    }

    /// A scenario from TOML text (parsed by arm_dyn, errors with line and column).
    #[staticmethod]
    #[pyo3(signature = (text, source = None))]
    fn from_toml(py: Python<'_>, text: &str, source: Option<String>) -> PyResult<Self> {
        let src = source.clone().unwrap_or_else(|| "<toml>".to_owned());
        let inner = Scenario::from_toml_str(text).map_err(|e| scenario_err(py, &e, Some(&src)))?;
        Ok(Self { inner, source })
    }

    /// A scenario file read, parsed and validated once by arm_dyn; errors start with the
    /// file name and name the key (and, for invalid TOML, the line and column).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let src = path.display().to_string();
        let inner = py
            .detach(|| Scenario::from_file(&path))
            .map_err(|e| scenario_err(py, &e, Some(&src)))?;
        Ok(Self {
            inner,
            source: Some(src),
        })
    }

    /// The scenario as TOML text (arm_dyn's writer: keys at their defaults left out,
    /// comments not kept); `Scenario.from_toml(s.to_toml())` gives the same scenario back.
    fn to_toml(&self, py: Python<'_>) -> PyResult<String> {
        self.inner.to_toml_string().map_err(|e| self.err(py, &e))
    }

    /// The scenario as a dict with the layout of a scenario file (keys at their defaults
    /// left out); `Scenario.from_dict(s.to_dict())` gives the same scenario back.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = self.inner.to_value().map_err(|e| self.err(py, &e))?;
        toml_to_py(py, &v)
    }

    /// The same as `to_dict()` (a new dict each time: editing it changes nothing).
    #[getter]
    fn data<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)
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

    /// The controller kind: 'fuzzy', 'pd_gravity', 'khatib' or 'harmonic'.
    #[getter]
    fn controller_kind(&self) -> &'static str {
        self.inner.controller.kind().name()
    }

    /// The start configuration q (rad).
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let s = self.inner.start;
        PyArray1::from_slice(py, &[s.q.x, s.q.y])
    }

    /// The start velocities qdot (rad/s).
    #[getter]
    fn start_qdot<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let s = self.inner.start;
        PyArray1::from_slice(py, &[s.qdot.x, s.qdot.y])
    }

    /// The goal q_d (rad).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let g = self.inner.goal.q;
        PyArray1::from_slice(py, &[g.x, g.y])
    }

    /// The plant.
    #[getter]
    fn arm(&self, py: Python<'_>) -> PyResult<PyArm> {
        Ok(PyArm {
            inner: self.inner.build_arm().map_err(|e| self.err(py, &e))?,
        })
    }

    /// The obstacles, in index order (Disk, Box, Polygon objects with their motions).
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let obs = self.inner.build_obstacles().map_err(|e| self.err(py, &e))?;
        let names = self.inner.obstacles.iter().map(|o| o.name.clone());
        let objs: PyResult<Vec<Py<PyAny>>> = obs
            .into_iter()
            .zip(names)
            .map(|(o, n)| obstacle_object(py, o, n))
            .collect();
        PyList::new(py, objs?)
    }

    /// The obstacles' names (None where unnamed).
    #[getter]
    fn obstacle_names(&self) -> Vec<Option<String>> {
        self.inner
            .obstacles
            .iter()
            .map(|o| o.name.clone())
            .collect()
    }

    /// The controller the scenario describes (a Controller subclass). For the harmonic
    /// controller this builds the field (tens of ms).
    fn controller(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let arm = self.inner.build_arm().map_err(|e| self.err(py, &e))?;
        let obs = self.inner.build_obstacles().map_err(|e| self.err(py, &e))?;
        let c = self
            .inner
            .build_controller(&arm, &obs)
            .map_err(|e| self.err(py, &e))?;
        let field = FieldScene::new(self.inner.goal.q, 0.0, &obs);
        controller_object(py, c, Some(field))
    }

    /// Every simulation setting as a dict, defaults included (arm_dyn's `SimConfig`: s, Hz,
    /// rad, rad/s, m; None where an optional setting is off).
    #[getter]
    fn sim<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.sim)
    }

    /// The safety filter's settings a run of this scenario uses, defaults included
    /// (arm_dyn's `Scenario::safety_config`: the `[safety]` table, or the robust preset's
    /// defaults with its evasion, search and return; k0 1/s^2, k1 1/s, margins m and rad, s,
    /// N m), or None
    /// when no filter runs.
    #[getter]
    fn safety<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        self.inner
            .safety_config()
            .map(|c| to_py(py, &c))
            .transpose()
    }

    /// A new scenario with dotted overrides applied (arm_dyn's `Scenario::replace`), e.g.
    /// `{"obstacles[2].motion.velocity": (0, 0.5), "controller.K": (20, 70),
    /// "sim.duration": 5}`: keys are paths in the file layout (`[i]` for an array entry,
    /// 0-based; the length appends), values anything a scenario dict holds (objects
    /// included); `None` removes the key (its default) or the entry. Validated again;
    /// errors name the override and its value (never the file this scenario came from).
    fn replace(&self, py: Python<'_>, overrides: &Bound<'_, PyAny>) -> PyResult<Self> {
        let items = overrides.call_method0("items").map_err(|_| {
            crate::errors::type_err(format!(
                "`overrides` must be a mapping of key paths to values, got {}",
                type_name(overrides)
            ))
        })?;
        let mut list = Vec::new();
        for kv in items.try_iter()? {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = kv?.extract()?;
            let key: String = k.extract().map_err(|_| {
                crate::errors::type_err(format!(
                    "override keys must be strings, got {}",
                    type_name(&k)
                ))
            })?;
            let value = if v.is_none() {
                None
            } else {
                Some(to_toml_objects(py, &v, &key, "override")?)
            };
            list.push((key, value));
        }
        let inner = py
            .detach(|| self.inner.replace(&list))
            .map_err(|e| scenario_err(py, &e, None))?;
        Ok(Self {
            inner,
            source: None,
        })
    }

    /// Equal when every field is (arm_dyn's `PartialEq` on the plain data); the source
    /// file is not part of the scenario.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyScenario>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: `{"scenario": <the scenario in the file layout>, "source": ...}`; floats
    /// exact, so the copy is equal bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let py = slf.py();
        let d = PyDict::new(py);
        d.set_item("scenario", state(py, &slf.get().inner)?)?;
        d.set_item("source", slf.get().source.as_deref())?;
        reduce(slf.as_any(), d.into_any())
    }

    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let py = cls.py();
        let source: Option<String> = item(state, "source", "Scenario")?.extract()?;
        let data = item(state, "scenario", "Scenario")?;
        Self::from_dict(py, &data, source)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(name={:?}, controller={:?}, obstacles={})",
            self.inner.name,
            self.inner.controller.kind().name(),
            self.inner.obstacles.len()
        )
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScenario>()
}
