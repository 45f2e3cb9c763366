//! arm_dyn's `Scenario` in Python: the binding keeps the Rust value and derives everything
//! it shows from it (`to_dict`, `sim`, `arm`, `obstacles`, ...), so nothing can drift.

use arm_dyn::scenario::{Scenario, ScenarioError};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arm::PyArm;
use crate::controllers::controller_object;
use crate::convert::type_name;
use crate::errors::{raise, Class};
use crate::geometry::obstacle_object;
use crate::value::{to_py, to_toml, toml_to_py};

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
/// Build it with `pyfuzzy.load_scenario(path)`, `Scenario.from_file(path)`,
/// `Scenario.from_dict(d)` or `Scenario.from_toml(text)`; errors are `ScenarioError`s
/// naming the file, the key and what was expected. `to_dict()` (and `data`) give it back
/// in the layout of a scenario file.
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
            return Err(raise(
                py,
                Class::Scenario,
                format!("{src}: expected a table (dict), got {}", type_name(data)),
                "Parse",
                None,
                None,
            ));
        }
        let value = to_toml(py, data, "", &src)?;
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
        controller_object(py, c)
    }

    /// Every simulation setting as a dict, defaults included (arm_dyn's `SimConfig`: s, Hz,
    /// rad, rad/s, m; None where an optional setting is off).
    #[getter]
    fn sim<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.sim)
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
