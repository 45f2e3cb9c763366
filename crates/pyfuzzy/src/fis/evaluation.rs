//! `Evaluation`: the record of one introspected evaluation of any engine.

use fuzzy_core::DynEvaluation;
use pyo3::prelude::*;
use pyo3::types::PyType;
use serde::{Deserialize, Serialize};

use crate::convert::array_out;
use crate::errors::type_err;
use crate::travel::{from_state, reduce, state, Reduced};

/// What an `Evaluation` holds, as a serde record (its pickled state and its `==`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluationRecord {
    /// The output.
    pub output: f64,
    /// The firing strengths, row-major.
    pub weights: Vec<f64>,
    /// Their shape.
    pub shape: Vec<usize>,
    /// Their sum.
    pub weight_sum: f64,
    /// Whether any rule fired.
    pub fired: bool,
}

/// One introspected evaluation: the output, every rule's firing strength, their sum
/// (the denominator of eq. 20) and whether any rule fired. When `fired` is False the
/// output is the engine's fallback.
#[pyclass(frozen, module = "pyfuzzy", name = "Evaluation")]
pub struct PyEvaluation {
    /// The weighted average (eq. 20), or the fallback when nothing fired.
    #[pyo3(get)]
    output: f64,
    /// Raw firing strengths: (rows, cols) for a grid, (rules,) for a rule list.
    #[pyo3(get)]
    weights: Py<PyAny>,
    /// Sum of the firing strengths.
    #[pyo3(get)]
    weight_sum: f64,
    /// True when some rule fired.
    #[pyo3(get)]
    fired: bool,
    rec: EvaluationRecord,
}

#[pymethods]
impl PyEvaluation {
    fn __repr__(&self) -> String {
        format!(
            "Evaluation(output={}, weight_sum={}, fired={})",
            self.output,
            self.weight_sum,
            if self.fired { "True" } else { "False" }
        )
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyEvaluation>()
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
        let rec: EvaluationRecord = from_state(cls.py(), state, "Evaluation")?;
        if rec.shape.iter().product::<usize>() != rec.weights.len() {
            return Err(type_err("Evaluation: `weights` do not fill `shape`"));
        }
        record(cls.py(), rec)
    }
}

fn record(py: Python<'_>, rec: EvaluationRecord) -> PyResult<PyEvaluation> {
    Ok(PyEvaluation {
        output: rec.output,
        weights: array_out(py, &rec.shape, rec.weights.clone())?.unbind(),
        weight_sum: rec.weight_sum,
        fired: rec.fired,
        rec,
    })
}

/// The Python record of `e`, its row-major weights reshaped to `shape`.
pub fn evaluation(
    py: Python<'_>,
    e: DynEvaluation<f64>,
    shape: &[usize],
) -> PyResult<PyEvaluation> {
    record(
        py,
        EvaluationRecord {
            output: e.output,
            weights: e.weights.to_vec(),
            shape: shape.to_vec(),
            weight_sum: e.weight_sum,
            fired: e.fired,
        },
    )
}
