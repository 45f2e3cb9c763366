//! `ControlOutput`: what a controller computed in one tick, kept as a serde record (its
//! pickled state and its `==`).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyType;
use serde::{Deserialize, Serialize};

use crate::travel::{from_state, reduce, state, Reduced};

/// What a controller computed in one tick (`ControlOutput` in Python), as data: `tau`
/// (N m), `e` (rad), `d` (m, inf where nothing is sensed), `potential` (J or None).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputRecord {
    /// Torque (N m).
    pub tau: [f64; 2],
    /// The error input (rad).
    pub e: [f64; 2],
    /// The distance input per joint (m).
    pub d: [f64; 2],
    /// j_art(q) (J), when the law has a potential.
    #[serde(default)]
    pub potential: Option<f64>,
}

impl From<&arm_dyn::control::ControlOutput> for OutputRecord {
    fn from(out: &arm_dyn::control::ControlOutput) -> Self {
        let o = &out.observation;
        Self {
            tau: [out.tau.x, out.tau.y],
            e: [o.e.x, o.e.y],
            d: o.d,
            potential: o.potential,
        }
    }
}

/// What a controller computed in one tick: `tau` (N m, before any limit or filter),
/// `e` the joint error it acted on (rad, e = q_d - q for every controller: the fuzzy law's
/// own input e_f = q - q_d is -e), `d` its distance input per joint (m; signed clipped for the
/// fuzzy controller, inf where nothing is sensed), `potential` j_art(q) (J) or None.
/// Pickles and compares (`==`) by value; unhashable.
#[pyclass(frozen, module = "pyfuzzy", name = "ControlOutput")]
pub struct PyControlOutput {
    pub rec: OutputRecord,
}

#[pymethods]
impl PyControlOutput {
    #[getter]
    fn tau<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.rec.tau)
    }
    #[getter]
    fn e<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.rec.e)
    }
    #[getter]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.rec.d)
    }
    #[getter]
    fn potential(&self) -> Option<f64> {
        self.rec.potential
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyControlOutput>()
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
        Ok(Self {
            rec: from_state(cls.py(), state, "ControlOutput")?,
        })
    }
    fn __repr__(&self) -> String {
        let r = &self.rec;
        format!(
            "ControlOutput(tau={:?}, e={:?}, d={:?}, potential={:?})",
            r.tau, r.e, r.d, r.potential
        )
    }
}
