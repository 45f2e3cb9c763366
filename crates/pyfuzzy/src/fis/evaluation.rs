//! `Evaluation`: the record of one introspected evaluation of any engine.

use fuzzy_core::DynEvaluation;
use pyo3::prelude::*;

use crate::convert::array_out;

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
}

/// The Python record of `e`, its row-major weights reshaped to `shape`.
pub fn evaluation(
    py: Python<'_>,
    e: DynEvaluation<f64>,
    shape: &[usize],
) -> PyResult<PyEvaluation> {
    Ok(PyEvaluation {
        output: e.output,
        weights: array_out(py, shape, e.weights)?.unbind(),
        weight_sum: e.weight_sum,
        fired: e.fired,
    })
}
