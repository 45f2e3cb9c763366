//! `SugenoGrid`: fuzzy_core's runtime-sized `DynSugenoGrid<f64>` (1 to
//! `GRID_MAX_SETS` sets per input) for Python.

use fuzzy_core::DynSugenoGrid;
use pyo3::prelude::*;
use pyo3::types::PyList;

use super::evaluation::{evaluation, PyEvaluation};
use super::membership::{membership_list, membership_pylist};
use crate::convert::{array_out, float, map_elementwise, table};
use crate::errors::{fuzzy_err, input_err};
use crate::travel::{eq_by_reduce, reduce_to_constructor, Reduced};

/// A complete two-input zero-order Takagi-Sugeno rule base: rule (i, j) is "if a is
/// sets_a[i] and b is sets_b[j] then y = table[i][j]"; product AND, weighted average
/// (eq. 20). Up to 9 sets per input.
///
/// When both inputs' sets are triangular partitions of unity the engine uses an exact
/// bilinear fast path (`has_fast_path`). When no rule fires (inputs outside every
/// set's support) the output is `fallback` (default 0): see `evaluate_checked` and
/// `evaluate_with_weights(...).fired`.
#[pyclass(frozen, module = "pyfuzzy", name = "SugenoGrid")]
pub struct PySugenoGrid {
    pub(super) inner: DynSugenoGrid<f64>,
}

/// The grid from Python lists of sets and a 2-D table (its shape checked against the
/// set counts here, so that the error names both).
fn grid_from(
    sets_a: &Bound<'_, PyAny>,
    sets_b: &Bound<'_, PyAny>,
    tab: &Bound<'_, PyAny>,
    fallback: f64,
) -> PyResult<DynSugenoGrid<f64>> {
    let sa = membership_list("sets_a", sets_a)?;
    let sb = membership_list("sets_b", sets_b)?;
    let (t, rows, cols) = table("table", tab)?;
    if rows != sa.len() || cols != sb.len() {
        return Err(input_err(format!(
            "`table` must have shape ({}, {}) = (len(sets_a), len(sets_b)), got ({rows}, {cols})",
            sa.len(),
            sb.len()
        )));
    }
    let g = DynSugenoGrid::new(&sa, &sb, &t).map_err(fuzzy_err)?;
    // A zero fallback (either sign) keeps the engine's default +0.0.
    if fallback != 0.0 {
        return g.with_fallback(fallback).map_err(fuzzy_err);
    }
    Ok(g)
}

#[pymethods]
impl PySugenoGrid {
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        eq_by_reduce(slf.as_any(), other)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: the class and its constructor arguments (fuzzy_core has no serde).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce_to_constructor(slf.as_any(), &["sets_a", "sets_b", "table", "fallback"])
    }
    /// SugenoGrid(sets_a, sets_b, table, fallback=0.0): `table` has shape
    /// (len(sets_a), len(sets_b)), finite values in the output's unit.
    #[new]
    #[pyo3(signature = (sets_a, sets_b, table, fallback = 0.0))]
    fn new(
        sets_a: &Bound<'_, PyAny>,
        sets_b: &Bound<'_, PyAny>,
        table: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::fallback)] fallback: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: grid_from(sets_a, sets_b, table, fallback)?,
        })
    }

    /// Output for inputs a, b (floats or float64 arrays, broadcast): the fast path when
    /// available. The fallback where no rule fires.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let g = &self.inner;
        map_elementwise(py, ["a", "b"], [a, b], |[a, b]| g.eval(a, b))
    }

    /// Output from all rules (eq. 20 in full, no fast path).
    fn evaluate_full<'py>(
        &self,
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let g = &self.inner;
        map_elementwise(py, ["a", "b"], [a, b], |[a, b]| g.eval_full(a, b))
    }

    /// Output for scalar inputs, or None when no rule fires.
    fn evaluate_checked(
        &self,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
    ) -> PyResult<Option<f64>> {
        Ok(self.inner.eval_checked(float("a", a)?, float("b", b)?))
    }

    /// Firing strengths, shape (len(sets_a), len(sets_b)), for scalar inputs.
    fn firing_strengths<'py>(
        &self,
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let e = self.inner.eval_with_weights(float("a", a)?, float("b", b)?);
        let (ra, cb) = self.inner.shape();
        array_out(py, &[ra, cb], e.weights)
    }

    /// Full evaluation with every rule's firing strength: an `Evaluation`.
    fn evaluate_with_weights(
        &self,
        py: Python<'_>,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
    ) -> PyResult<PyEvaluation> {
        let e = self.inner.eval_with_weights(float("a", a)?, float("b", b)?);
        let (ra, cb) = self.inner.shape();
        evaluation(py, e, &[ra, cb])
    }

    /// The sets of the first input.
    #[getter]
    fn sets_a<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, self.inner.sets_a())
    }

    /// The sets of the second input.
    #[getter]
    fn sets_b<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, self.inner.sets_b())
    }

    /// The consequent table, shape (len(sets_a), len(sets_b)).
    #[getter]
    fn table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let (a, b) = self.inner.shape();
        array_out(py, &[a, b], self.inner.table().to_vec())
    }

    /// (len(sets_a), len(sets_b)).
    #[getter]
    fn shape(&self) -> (usize, usize) {
        self.inner.shape()
    }

    /// The value returned where no rule fires.
    #[getter]
    fn fallback(&self) -> f64 {
        self.inner.fallback()
    }

    /// True when `evaluate` uses the bilinear fast path.
    #[getter]
    fn has_fast_path(&self) -> bool {
        self.inner.has_fast_path()
    }

    /// A copy with another fallback value.
    fn with_fallback(
        &self,
        #[pyo3(from_py_with = crate::convert::real::fallback)] fallback: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: self
                .inner
                .clone()
                .with_fallback(fallback)
                .map_err(fuzzy_err)?,
        })
    }

    fn __repr__(&self) -> String {
        let (a, b) = self.inner.shape();
        format!(
            "SugenoGrid({a} x {b} rules, fast_path={}, fallback={})",
            if self.inner.has_fast_path() {
                "True"
            } else {
                "False"
            },
            self.inner.fallback()
        )
    }
}
