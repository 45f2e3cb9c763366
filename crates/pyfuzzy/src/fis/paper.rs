//! `PaperFis` and `paper_fis`: the paper's rule base (fuzzy_core `PaperFis<f64>`).

use fuzzy_core::{
    paper_rule_base_with_table, DynEvaluation, DynSugenoGrid, PaperFis, D_LABELS, E_LABELS,
};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyList};

use super::evaluation::{evaluation, PyEvaluation};
use super::grid::PySugenoGrid;
use super::membership::membership_pylist;
use crate::convert::{apply, array_out, float, map_elementwise, map_elementwise_kernel};
use crate::errors::fuzzy_err;

/// The paper's rule base for one joint (Table 2 exactly as printed; docs/design.md section 3).
///
/// Inputs: `e` (rad), the fuzzy error input e_f = q - q_d (erratum, docs/design.md section 1: the paper's
/// e = q_d - q with Table 2 as printed drives the joint away from its goal), and `d` (m),
/// the signed clipped distance: d < 0 when the nearest obstacle is on the left (the
/// counter-clockwise side), d > 0 on the right; -0.0 counts as left (fires CL), +0.0 as
/// right (CR). Output: the dimensionless consequent in [-0.5, 0.5] (positive moves the
/// link counter-clockwise / left); a controller scales it by its torque gain K (N m).
///
/// Sets: e: BN SN Z SP BP peaking at -E, -E/2, 0, E/2, E (BN, BP shoulders); d: FL L CL
/// CR R FR with FL/FR shoulders from -/+Df, L/R peaking at -/+Dm, CL/CR at zero.
#[pyclass(frozen, module = "pyfuzzy", name = "PaperFis")]
pub struct PyPaperFis {
    pub inner: PaperFis<f64>,
}

#[allow(non_snake_case)]
#[pymethods]
impl PyPaperFis {
    /// PaperFis(E, Dm, Df, fallback=0.0, table=None): E (rad) > 0, Dm (m) > 0, Df (m) > Dm;
    /// `table` (shape (5, 6), dimensionless, finite) replaces Table 2 (None).
    #[new]
    #[pyo3(signature = (E, Dm, Df, fallback = 0.0, table = None))]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::E)] E: f64,
        #[pyo3(from_py_with = crate::convert::real::Dm)] Dm: f64,
        #[pyo3(from_py_with = crate::convert::real::Df)] Df: f64,
        #[pyo3(from_py_with = crate::convert::real::fallback)] fallback: f64,
        table: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let t = match table.filter(|t| !t.is_none()) {
            None => fuzzy_core::paper::TABLE_2,
            Some(t) => table_5x6(t)?,
        };
        let mut f = paper_rule_base_with_table(E, Dm, Df, t).map_err(fuzzy_err)?;
        if fallback != 0.0 {
            f = f.with_fallback(fallback).map_err(fuzzy_err)?;
        }
        Ok(Self { inner: f })
    }

    /// The output t(e, d): floats or float64 arrays of any shape and layout, broadcast
    /// against each other; float in, float out. Uses the exact bilinear fast path.
    /// NaN or inf inputs raise InputError.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        e: &Bound<'py, PyAny>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if let (Ok(ef), Ok(df)) = (e.cast::<PyFloat>(), d.cast::<PyFloat>()) {
            let (ev, dv) = (ef.value(), df.value());
            if ev.is_finite() && dv.is_finite() {
                return Ok(PyFloat::new(py, self.inner.eval(ev, dv)).into_any());
            }
        }
        let f = &self.inner;
        map_elementwise_kernel(
            py,
            ["e", "d"],
            [e, d],
            &|[e, d]: [f64; 2]| f.eval(e, d),
            |x: [&[f64]; 2], out: &mut [f64]| apply(&x, out, &|[e, d]: [f64; 2]| f.eval(e, d)),
        )
    }

    /// The output from all 30 rules (eq. 20 in full); equals `evaluate` to rounding.
    fn evaluate_full<'py>(
        &self,
        py: Python<'py>,
        e: &Bound<'py, PyAny>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let f = &self.inner;
        map_elementwise(py, ["e", "d"], [e, d], |[e, d]| f.eval_full(e, d))
    }

    /// The output when no obstacle is sensed: the mean of the FL and FR columns,
    /// interpolated over e (float or array).
    fn evaluate_unsensed<'py>(
        &self,
        py: Python<'py>,
        e: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let f = &self.inner;
        map_elementwise(py, ["e"], [e], |[e]| f.eval_unsensed(e))
    }

    /// The 30 rules' firing strengths for scalar e, d: shape (5, 6), rows BN..BP of e,
    /// columns FL..FR of d. With these partitions at most 4 are non-zero, summing to 1.
    fn firing_strengths<'py>(
        &self,
        py: Python<'py>,
        e: &Bound<'py, PyAny>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let ev = self.inner.eval_with_weights(float("e", e)?, float("d", d)?);
        array_out(py, &[5, 6], ev.weights.iter().flatten().copied().collect())
    }

    /// Full evaluation with the (5, 6) firing strengths: an `Evaluation`.
    fn evaluate_with_weights(
        &self,
        py: Python<'_>,
        e: &Bound<'_, PyAny>,
        d: &Bound<'_, PyAny>,
    ) -> PyResult<PyEvaluation> {
        let ev = self.inner.eval_with_weights(float("e", e)?, float("d", d)?);
        let flat = DynEvaluation {
            output: ev.output,
            weights: ev.weights.as_flattened().to_vec(),
            weight_sum: ev.weight_sum,
            fired: ev.fired,
        };
        evaluation(py, flat, &[5, 6])
    }

    /// E (rad): the peak of BP.
    #[getter]
    fn E(&self) -> f64 {
        self.inner.e_max()
    }

    /// Dm (m): the peak of R (and of L at -Dm).
    #[getter]
    fn Dm(&self) -> f64 {
        self.inner.d_m()
    }

    /// Df (m): where FR (FL) reaches 1.
    #[getter]
    fn Df(&self) -> f64 {
        self.inner.d_f()
    }

    /// The output for a NaN input inside fuzzy_core (the binding rejects NaN inputs).
    #[getter]
    fn fallback(&self) -> f64 {
        self.inner.fallback()
    }

    /// Labels of the e sets (table rows): ['BN', 'SN', 'Z', 'SP', 'BP'].
    #[getter]
    fn e_labels(&self) -> Vec<&'static str> {
        E_LABELS.to_vec()
    }

    /// Labels of the d sets (table columns): ['FL', 'L', 'CL', 'CR', 'R', 'FR'].
    #[getter]
    fn d_labels(&self) -> Vec<&'static str> {
        D_LABELS.to_vec()
    }

    /// The consequent table, shape (5, 6): rows BN..BP, columns FL..FR (Table 2 unless
    /// built with `table=`).
    #[getter]
    fn table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner.grid().table();
        array_out(py, &[5, 6], t.iter().flatten().copied().collect())
    }

    /// The five e sets (Membership objects).
    #[getter]
    fn e_sets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, self.inner.grid().sets_a())
    }

    /// The six d sets (Membership objects).
    #[getter]
    fn d_sets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, self.inner.grid().sets_b())
    }

    /// The same rule base as a general `SugenoGrid` (5 x 6).
    fn to_grid(&self) -> PySugenoGrid {
        PySugenoGrid {
            inner: DynSugenoGrid::from(*self.inner.grid()),
        }
    }

    /// The peaks of the e sets (rad) and of the d sets (m): the grid the output
    /// interpolates bilinearly.
    #[getter]
    fn peaks<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let (e, m, f) = (self.inner.e_max(), self.inner.d_m(), self.inner.d_f());
        (
            PyArray1::from_slice(py, &[-e, -e / 2.0, 0.0, e / 2.0, e]),
            PyArray1::from_slice(py, &[-f, -m, -0.0, 0.0, m, f]),
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "PaperFis(E={:?}, Dm={:?}, Df={:?})",
            self.inner.e_max(),
            self.inner.d_m(),
            self.inner.d_f()
        )
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyPaperFis>()
            .map(|o| {
                let (a, b) = (&o.get().inner, &self.inner);
                (a.e_max(), a.d_m(), a.d_f(), a.fallback(), a.table())
                    == (b.e_max(), b.d_m(), b.d_f(), b.fallback(), b.table())
            })
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        Ok((
            py.get_type::<PyPaperFis>().into_any(),
            (
                self.inner.e_max(),
                self.inner.d_m(),
                self.inner.d_f(),
                self.inner.fallback(),
                self.inner.table().map(|r| r.to_vec()).to_vec(),
            ),
        ))
    }
}

/// What `PaperFis.__reduce__` returns: the class and its constructor arguments.
type Reduced<'py> = (Bound<'py, PyAny>, (f64, f64, f64, f64, Vec<Vec<f64>>));

/// A (5, 6) consequent table from an array-like (`table` in errors).
pub fn table_5x6(obj: &Bound<'_, PyAny>) -> PyResult<[[f64; 6]; 5]> {
    let (t, rows, cols) = crate::convert::table("table", obj)?;
    if (rows, cols) != (5, 6) {
        return Err(crate::errors::input_err(format!(
            "`table` must have shape (5, 6) (rows BN..BP of e, columns FL..FR of d), got ({rows}, {cols})"
        )));
    }
    let mut out = [[0.0; 6]; 5];
    for (k, v) in t.into_iter().enumerate() {
        out[k / 6][k % 6] = v;
    }
    Ok(out)
}

/// paper_fis(E, Dm, Df): the paper's rule base (Table 2) with error range E (rad),
/// near distance Dm (m) and far distance Df (m). See `PaperFis`.
#[pyfunction]
#[allow(non_snake_case)]
pub fn paper_fis(
    #[pyo3(from_py_with = crate::convert::real::E)] E: f64,
    #[pyo3(from_py_with = crate::convert::real::Dm)] Dm: f64,
    #[pyo3(from_py_with = crate::convert::real::Df)] Df: f64,
) -> PyResult<PyPaperFis> {
    PyPaperFis::new(E, Dm, Df, 0.0, None)
}
