//! fuzzy_core in Python: membership functions, the two-input grid engine, the general
//! rule list and the paper's rule base. One file per class family:
//!
//! * `membership`: `Membership` and its six subclasses;
//! * `evaluation`: `Evaluation`, the record of an introspected evaluation;
//! * `grid`: `SugenoGrid` over fuzzy_core's `DynSugenoGrid<f64>`;
//! * `rules`: `RuleList` over fuzzy_core's `DynRuleList<f64>`;
//! * `paper`: `PaperFis` and `paper_fis`.
//!
//! Sizes: the runtime-sized engines of fuzzy_core (feature `alloc`) pick their
//! const-generic engine once at construction, then cost one virtual call per
//! evaluation. Their limits are exported as `GRID_MAX_SETS` (sets per grid input) and
//! `RULES_MAX_INPUTS`, `RULES_MAX_SETS`, `RULES_MAX_RULES`; larger systems are rejected
//! with a `FuzzyError` (kind `Capacity`).

mod evaluation;
mod grid;
mod membership;
pub mod paper;
mod rules;

use pyo3::prelude::*;

use evaluation::PyEvaluation;
use grid::PySugenoGrid;
use membership::{
    PyGaussian, PyLeftShoulder, PyMembership, PyRightShoulder, PySingleton, PyTrapezoid, PyTriangle,
};
use paper::paper_fis;
pub use paper::PyPaperFis;
use rules::PyRuleList;

/// Adds the classes, `paper_fis` and the size limits to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMembership>()?;
    m.add_class::<PyTriangle>()?;
    m.add_class::<PyTrapezoid>()?;
    m.add_class::<PyLeftShoulder>()?;
    m.add_class::<PyRightShoulder>()?;
    m.add_class::<PySingleton>()?;
    m.add_class::<PyGaussian>()?;
    m.add_class::<PyEvaluation>()?;
    m.add_class::<PySugenoGrid>()?;
    m.add_class::<PyRuleList>()?;
    m.add_class::<PyPaperFis>()?;
    m.add_function(wrap_pyfunction!(paper_fis, m)?)?;
    m.add("GRID_MAX_SETS", fuzzy_core::GRID_MAX_SETS)?;
    m.add("RULES_MAX_INPUTS", fuzzy_core::RULES_MAX_INPUTS)?;
    m.add("RULES_MAX_SETS", fuzzy_core::RULES_MAX_SETS)?;
    m.add("RULES_MAX_RULES", fuzzy_core::RULES_MAX_RULES)?;
    Ok(())
}
