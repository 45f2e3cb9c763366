//! fuzzy_core in Python: membership functions, the two-input grid engine, the general
//! rule list and the paper's rule base.
//!
//! Sizes: fuzzy_core fixes sizes with const generics. The binding instantiates
//! * `SugenoGrid<f64, A, B>` for every `A, B` in `1..=9` (dispatched once at
//!   construction, then one virtual call per evaluation or batch);
//! * `RuleList<f64, N, 16, 256>` for `N` in `1..=4`: up to 4 inputs, 16 sets per input
//!   and 256 rules.
//!
//! Larger systems are rejected with a `FuzzyError` (kind `Capacity`).

use fuzzy_core::{
    paper_rule_base, Consequent, Evaluation, Membership, PaperFis, Rule, RuleList, SugenoGrid,
    TNorm, D_LABELS, E_LABELS,
};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyTuple};

use crate::convert::{
    apply, array_out, float, map_elementwise, map_elementwise_kernel, table, type_name,
};
use crate::errors::{fuzzy_err, input_err, type_err};

// ---------------------------------------------------------------------------------------
// Membership functions
// ---------------------------------------------------------------------------------------

/// A membership function (fuzzy set) over one input, in the input's unit.
///
/// Build one with a subclass (`Triangle(a, b, c)`, `Trapezoid(a, b, c, d)`,
/// `LeftShoulder(a, b)`, `RightShoulder(a, b)`, `Singleton(x)`, `Gaussian(mean, sigma)`)
/// or the static factories of this class (`Membership.triangle(a, b, c)`, ...).
/// Calling it, `mf(x)`, gives the degree of membership in [0, 1] (float or array).
/// A vertical edge at 0 reads the sign of zero: `-0.0` is the left limit, `+0.0` the
/// right one (how the paper's CL/CR sets keep the obstacle's side at zero clearance).
#[pyclass(subclass, frozen, module = "pyfuzzy", name = "Membership")]
pub struct PyMembership {
    pub inner: Membership<f64>,
}

macro_rules! membership_subclass {
    ($rust:ident, $py:literal, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(extends = PyMembership, frozen, module = "pyfuzzy", name = $py)]
        pub struct $rust;
    };
}

membership_subclass!(
    PyTriangle,
    "Triangle",
    "Triangle with feet a, c and peak b (a <= b <= c, a < c)."
);
membership_subclass!(
    PyTrapezoid,
    "Trapezoid",
    "Trapezoid rising on (a, b), 1 on [b, c], falling on (c, d)."
);
membership_subclass!(
    PyLeftShoulder,
    "LeftShoulder",
    "Left shoulder: 1 for x <= a, falling to 0 at b."
);
membership_subclass!(
    PyRightShoulder,
    "RightShoulder",
    "Right shoulder: 0 for x <= a, rising to 1 at b."
);
membership_subclass!(
    PySingleton,
    "Singleton",
    "Crisp singleton: 1 iff input == x."
);
membership_subclass!(
    PyGaussian,
    "Gaussian",
    "Gaussian exp(-((x - mean)/sigma)^2 / 2), sigma > 0."
);

/// A Python object of the right subclass for `m`.
pub fn membership_object(py: Python<'_>, m: Membership<f64>) -> PyResult<Py<PyAny>> {
    let base = PyClassInitializer::from(PyMembership { inner: m });
    Ok(match m {
        Membership::Triangle { .. } => Py::new(py, base.add_subclass(PyTriangle))?.into_any(),
        Membership::Trapezoid { .. } => Py::new(py, base.add_subclass(PyTrapezoid))?.into_any(),
        Membership::LeftShoulder { .. } => {
            Py::new(py, base.add_subclass(PyLeftShoulder))?.into_any()
        }
        Membership::RightShoulder { .. } => {
            Py::new(py, base.add_subclass(PyRightShoulder))?.into_any()
        }
        Membership::Singleton { .. } => Py::new(py, base.add_subclass(PySingleton))?.into_any(),
        Membership::Gaussian { .. } => Py::new(py, base.add_subclass(PyGaussian))?.into_any(),
    })
}

fn mf(
    r: Result<Membership<f64>, fuzzy_core::FuzzyError>,
) -> PyResult<PyClassInitializer<PyMembership>> {
    Ok(PyClassInitializer::from(PyMembership {
        inner: r.map_err(fuzzy_err)?,
    }))
}

fn kind_and_params(m: &Membership<f64>) -> (&'static str, Vec<(&'static str, f64)>) {
    match *m {
        Membership::Triangle { a, b, c } => ("triangle", vec![("a", a), ("b", b), ("c", c)]),
        Membership::Trapezoid { a, b, c, d } => {
            ("trapezoid", vec![("a", a), ("b", b), ("c", c), ("d", d)])
        }
        Membership::LeftShoulder { a, b } => ("left_shoulder", vec![("a", a), ("b", b)]),
        Membership::RightShoulder { a, b } => ("right_shoulder", vec![("a", a), ("b", b)]),
        Membership::Singleton { x } => ("singleton", vec![("x", x)]),
        Membership::Gaussian { mean, sigma } => {
            ("gaussian", vec![("mean", mean), ("sigma", sigma)])
        }
    }
}

#[pymethods]
impl PyMembership {
    /// Triangle (a, b, c): feet a, c, peak b.
    #[staticmethod]
    fn triangle(py: Python<'_>, a: f64, b: f64, c: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::triangle(a, b, c).map_err(fuzzy_err)?)
    }

    /// Trapezoid (a, b, c, d).
    #[staticmethod]
    fn trapezoid(py: Python<'_>, a: f64, b: f64, c: f64, d: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::trapezoid(a, b, c, d).map_err(fuzzy_err)?)
    }

    /// Left shoulder: 1 up to a, 0 from b on.
    #[staticmethod]
    fn left_shoulder(py: Python<'_>, a: f64, b: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::left_shoulder(a, b).map_err(fuzzy_err)?)
    }

    /// Right shoulder: 0 up to a, 1 from b on.
    #[staticmethod]
    fn right_shoulder(py: Python<'_>, a: f64, b: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::right_shoulder(a, b).map_err(fuzzy_err)?)
    }

    /// Singleton at x.
    #[staticmethod]
    fn singleton(py: Python<'_>, x: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::singleton(x).map_err(fuzzy_err)?)
    }

    /// Gaussian with mean and standard deviation sigma > 0.
    #[staticmethod]
    fn gaussian(py: Python<'_>, mean: f64, sigma: f64) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::gaussian(mean, sigma).map_err(fuzzy_err)?)
    }

    /// Degree of membership of x (float or float64 array, any shape), in [0, 1].
    fn __call__<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.inner;
        if let Ok(f) = x.cast::<PyFloat>() {
            let v = f.value();
            if v.is_finite() {
                return Ok(PyFloat::new(py, m.eval(v)).into_any());
            }
        }
        map_elementwise(py, ["x"], [x], |[v]| m.eval(v))
    }

    /// Same as calling the set: the degree of membership of x.
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.__call__(py, x)
    }

    /// The shape's name: 'triangle', 'trapezoid', 'left_shoulder', 'right_shoulder',
    /// 'singleton' or 'gaussian'.
    #[getter]
    fn kind(&self) -> &'static str {
        kind_and_params(&self.inner).0
    }

    /// The parameters as a dict, e.g. {'a': -1.0, 'b': 0.0, 'c': 1.0}.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in kind_and_params(&self.inner).1 {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// (lo, hi): the closed interval outside which the membership is 0 (+-inf for
    /// unbounded sides).
    #[getter]
    fn support(&self) -> (f64, f64) {
        self.inner.support()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyMembership>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    fn __hash__(&self) -> u64 {
        let (k, p) = kind_and_params(&self.inner);
        let mut h: u64 = k.len() as u64;
        for (_, v) in p {
            h = h.wrapping_mul(1_000_003) ^ v.to_bits();
        }
        h
    }

    fn __repr__(&self) -> String {
        let (k, p) = kind_and_params(&self.inner);
        let name = match k {
            "triangle" => "Triangle",
            "trapezoid" => "Trapezoid",
            "left_shoulder" => "LeftShoulder",
            "right_shoulder" => "RightShoulder",
            "singleton" => "Singleton",
            _ => "Gaussian",
        };
        let args: Vec<String> = p.iter().map(|(k, v)| format!("{k}={v:?}")).collect();
        format!("{name}({})", args.join(", "))
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let (k, p) = kind_and_params(&self.inner);
        let f = py.get_type::<PyMembership>().getattr(k)?;
        let args: Vec<f64> = p.into_iter().map(|(_, v)| v).collect();
        Ok((f, PyTuple::new(py, args)?))
    }
}

#[pymethods]
impl PyTriangle {
    #[new]
    fn new(a: f64, b: f64, c: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::triangle(a, b, c))?.add_subclass(PyTriangle))
    }
}

#[pymethods]
impl PyTrapezoid {
    #[new]
    fn new(a: f64, b: f64, c: f64, d: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::trapezoid(a, b, c, d))?.add_subclass(PyTrapezoid))
    }
}

#[pymethods]
impl PyLeftShoulder {
    #[new]
    fn new(a: f64, b: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::left_shoulder(a, b))?.add_subclass(PyLeftShoulder))
    }
}

#[pymethods]
impl PyRightShoulder {
    #[new]
    fn new(a: f64, b: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::right_shoulder(a, b))?.add_subclass(PyRightShoulder))
    }
}

#[pymethods]
impl PySingleton {
    #[new]
    fn new(x: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::singleton(x))?.add_subclass(PySingleton))
    }
}

#[pymethods]
impl PyGaussian {
    #[new]
    fn new(mean: f64, sigma: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::gaussian(mean, sigma))?.add_subclass(PyGaussian))
    }
}

/// A list of `Membership` objects.
fn membership_list(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<Membership<f64>>> {
    let mut out = Vec::new();
    let iter = obj.try_iter().map_err(|_| {
        type_err(format!(
            "`{name}` must be a list of Membership, got {}",
            type_name(obj)
        ))
    })?;
    for (i, item) in iter.enumerate() {
        let item = item?;
        let m = item.cast::<PyMembership>().map_err(|_| {
            type_err(format!(
                "`{name}[{i}]` must be a Membership (Triangle, Trapezoid, ...), got {}",
                type_name(&item)
            ))
        })?;
        out.push(m.get().inner);
    }
    Ok(out)
}

fn membership_pylist<'py>(
    py: Python<'py>,
    sets: &[Membership<f64>],
) -> PyResult<Bound<'py, PyList>> {
    let objs: PyResult<Vec<Py<PyAny>>> = sets.iter().map(|m| membership_object(py, *m)).collect();
    PyList::new(py, objs?)
}

// ---------------------------------------------------------------------------------------
// Evaluation record
// ---------------------------------------------------------------------------------------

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

fn evaluation<W>(
    py: Python<'_>,
    e: Evaluation<f64, W>,
    weights: Vec<f64>,
    shape: &[usize],
) -> PyResult<PyEvaluation> {
    Ok(PyEvaluation {
        output: e.output,
        weights: array_out(py, shape, weights)?.unbind(),
        weight_sum: e.weight_sum,
        fired: e.fired,
    })
}

// ---------------------------------------------------------------------------------------
// SugenoGrid
// ---------------------------------------------------------------------------------------

/// The size-erased interface of `SugenoGrid<f64, A, B>`.
trait DynGrid: Send + Sync {
    fn eval(&self, a: f64, b: f64) -> f64;
    fn eval_checked(&self, a: f64, b: f64) -> Option<f64>;
    fn eval_full(&self, a: f64, b: f64) -> f64;
    fn eval_with_weights(&self, a: f64, b: f64) -> (Evaluation<f64, ()>, Vec<f64>);
    fn sets_a(&self) -> Vec<Membership<f64>>;
    fn sets_b(&self) -> Vec<Membership<f64>>;
    fn table(&self) -> Vec<f64>;
    fn dims(&self) -> (usize, usize);
    fn fallback(&self) -> f64;
    fn has_fast_path(&self) -> bool;
    fn with_fallback(&self, fallback: f64) -> Result<Box<dyn DynGrid>, fuzzy_core::FuzzyError>;
}

impl<const A: usize, const B: usize> DynGrid for SugenoGrid<f64, A, B> {
    fn eval(&self, a: f64, b: f64) -> f64 {
        SugenoGrid::eval(self, a, b)
    }
    fn eval_checked(&self, a: f64, b: f64) -> Option<f64> {
        SugenoGrid::eval_checked(self, a, b)
    }
    fn eval_full(&self, a: f64, b: f64) -> f64 {
        SugenoGrid::eval_full(self, a, b)
    }
    fn eval_with_weights(&self, a: f64, b: f64) -> (Evaluation<f64, ()>, Vec<f64>) {
        let e = SugenoGrid::eval_with_weights(self, a, b);
        let w = e.weights.iter().flatten().copied().collect();
        (
            Evaluation {
                output: e.output,
                weights: (),
                weight_sum: e.weight_sum,
                fired: e.fired,
            },
            w,
        )
    }
    fn sets_a(&self) -> Vec<Membership<f64>> {
        SugenoGrid::sets_a(self).to_vec()
    }
    fn sets_b(&self) -> Vec<Membership<f64>> {
        SugenoGrid::sets_b(self).to_vec()
    }
    fn table(&self) -> Vec<f64> {
        SugenoGrid::table(self).iter().flatten().copied().collect()
    }
    fn dims(&self) -> (usize, usize) {
        (A, B)
    }
    fn fallback(&self) -> f64 {
        SugenoGrid::fallback(self)
    }
    fn has_fast_path(&self) -> bool {
        SugenoGrid::has_fast_path(self)
    }
    fn with_fallback(&self, fallback: f64) -> Result<Box<dyn DynGrid>, fuzzy_core::FuzzyError> {
        Ok(Box::new(SugenoGrid::with_fallback(*self, fallback)?))
    }
}

fn build_grid<const A: usize, const B: usize>(
    sets_a: &[Membership<f64>],
    sets_b: &[Membership<f64>],
    tab: &[f64],
) -> Result<Box<dyn DynGrid>, fuzzy_core::FuzzyError> {
    let sa: [Membership<f64>; A] = std::array::from_fn(|i| sets_a[i]);
    let sb: [Membership<f64>; B] = std::array::from_fn(|j| sets_b[j]);
    let t: [[f64; B]; A] = std::array::from_fn(|i| std::array::from_fn(|j| tab[i * B + j]));
    Ok(Box::new(SugenoGrid::new(sa, sb, t)?))
}

/// Largest number of sets per input of a `SugenoGrid`.
pub const GRID_MAX_SETS: usize = 9;

macro_rules! grid_cols {
    ($a:literal, $nb:expr, $sa:expr, $sb:expr, $t:expr; $($b:literal)*) => {
        match $nb {
            $($b => Some(build_grid::<$a, $b>($sa, $sb, $t)),)*
            _ => None,
        }
    };
}

macro_rules! grid_dispatch {
    ($na:expr, $nb:expr, $sa:expr, $sb:expr, $t:expr; $($a:literal)*) => {
        match $na {
            $($a => grid_cols!($a, $nb, $sa, $sb, $t; 1 2 3 4 5 6 7 8 9),)*
            _ => None,
        }
    };
}

fn make_grid(
    sets_a: &[Membership<f64>],
    sets_b: &[Membership<f64>],
    tab: &[f64],
) -> PyResult<Box<dyn DynGrid>> {
    let (na, nb) = (sets_a.len(), sets_b.len());
    if na == 0 {
        return Err(fuzzy_err(fuzzy_core::FuzzyError::Empty { param: "sets_a" }));
    }
    if nb == 0 {
        return Err(fuzzy_err(fuzzy_core::FuzzyError::Empty { param: "sets_b" }));
    }
    for (param, n) in [("sets_a", na), ("sets_b", nb)] {
        if n > GRID_MAX_SETS {
            return Err(fuzzy_err(fuzzy_core::FuzzyError::Capacity {
                param,
                len: n,
                capacity: GRID_MAX_SETS,
            }));
        }
    }
    grid_dispatch!(na, nb, sets_a, sets_b, tab; 1 2 3 4 5 6 7 8 9)
        .expect("sizes checked above")
        .map_err(fuzzy_err)
}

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
    inner: Box<dyn DynGrid>,
}

fn grid_from(
    sets_a: &Bound<'_, PyAny>,
    sets_b: &Bound<'_, PyAny>,
    tab: &Bound<'_, PyAny>,
    fallback: f64,
) -> PyResult<Box<dyn DynGrid>> {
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
    let g = make_grid(&sa, &sb, &t)?;
    if fallback != 0.0 {
        return g.with_fallback(fallback).map_err(fuzzy_err);
    }
    Ok(g)
}

#[pymethods]
impl PySugenoGrid {
    /// SugenoGrid(sets_a, sets_b, table, fallback=0.0): `table` has shape
    /// (len(sets_a), len(sets_b)), finite values in the output's unit.
    #[new]
    #[pyo3(signature = (sets_a, sets_b, table, fallback = 0.0))]
    fn new(
        sets_a: &Bound<'_, PyAny>,
        sets_b: &Bound<'_, PyAny>,
        table: &Bound<'_, PyAny>,
        fallback: f64,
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
        let g = &*self.inner;
        map_elementwise(py, ["a", "b"], [a, b], |[a, b]| g.eval(a, b))
    }

    /// Output from all rules (eq. 20 in full, no fast path).
    fn evaluate_full<'py>(
        &self,
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let g = &*self.inner;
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
        let (_, w) = self.inner.eval_with_weights(float("a", a)?, float("b", b)?);
        let (ra, cb) = self.inner.dims();
        array_out(py, &[ra, cb], w)
    }

    /// Full evaluation with every rule's firing strength: an `Evaluation`.
    fn evaluate_with_weights(
        &self,
        py: Python<'_>,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
    ) -> PyResult<PyEvaluation> {
        let (e, w) = self.inner.eval_with_weights(float("a", a)?, float("b", b)?);
        let (ra, cb) = self.inner.dims();
        evaluation(py, e, w, &[ra, cb])
    }

    /// The sets of the first input.
    #[getter]
    fn sets_a<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, &self.inner.sets_a())
    }

    /// The sets of the second input.
    #[getter]
    fn sets_b<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        membership_pylist(py, &self.inner.sets_b())
    }

    /// The consequent table, shape (len(sets_a), len(sets_b)).
    #[getter]
    fn table<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let (a, b) = self.inner.dims();
        array_out(py, &[a, b], self.inner.table())
    }

    /// (len(sets_a), len(sets_b)).
    #[getter]
    fn shape(&self) -> (usize, usize) {
        self.inner.dims()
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
    fn with_fallback(&self, fallback: f64) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.with_fallback(fallback).map_err(fuzzy_err)?,
        })
    }

    fn __repr__(&self) -> String {
        let (a, b) = self.inner.dims();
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

// ---------------------------------------------------------------------------------------
// RuleList
// ---------------------------------------------------------------------------------------

/// Largest number of inputs of a `RuleList`.
pub const RULES_MAX_INPUTS: usize = 4;
/// Largest number of sets per input of a `RuleList`.
pub const RULES_MAX_SETS: usize = 16;
/// Largest number of rules of a `RuleList`.
pub const RULES_MAX_RULES: usize = 256;

/// A rule in size-erased form.
#[derive(Clone, Debug)]
struct RuleSpec {
    antecedent: Vec<Option<usize>>,
    bias: f64,
    coeffs: Option<Vec<f64>>,
}

trait DynRules: Send + Sync {
    fn n_inputs(&self) -> usize;
    fn eval(&self, x: &[f64]) -> f64;
    fn eval_checked(&self, x: &[f64]) -> Option<f64>;
    fn eval_with_weights(&self, x: &[f64]) -> (Evaluation<f64, ()>, Vec<f64>);
    fn sets(&self, n: usize) -> Vec<Membership<f64>>;
    fn rules(&self) -> Vec<RuleSpec>;
    fn fallback(&self) -> f64;
    fn tnorm(&self) -> TNorm;
}

impl<const N: usize> DynRules for RuleList<f64, N, RULES_MAX_SETS, RULES_MAX_RULES> {
    fn n_inputs(&self) -> usize {
        N
    }
    fn eval(&self, x: &[f64]) -> f64 {
        RuleList::eval(self, std::array::from_fn(|i| x[i]))
    }
    fn eval_checked(&self, x: &[f64]) -> Option<f64> {
        RuleList::eval_checked(self, std::array::from_fn(|i| x[i]))
    }
    fn eval_with_weights(&self, x: &[f64]) -> (Evaluation<f64, ()>, Vec<f64>) {
        let e = RuleList::eval_with_weights(self, std::array::from_fn(|i| x[i]));
        let n = RuleList::rules(self).len();
        (
            Evaluation {
                output: e.output,
                weights: (),
                weight_sum: e.weight_sum,
                fired: e.fired,
            },
            e.weights[..n].to_vec(),
        )
    }
    fn sets(&self, n: usize) -> Vec<Membership<f64>> {
        RuleList::sets(self, n)
            .map(|s| s.to_vec())
            .unwrap_or_default()
    }
    fn rules(&self) -> Vec<RuleSpec> {
        RuleList::rules(self)
            .iter()
            .map(|r| match r.consequent {
                Consequent::Constant(c) => RuleSpec {
                    antecedent: r.antecedent.to_vec(),
                    bias: c,
                    coeffs: None,
                },
                Consequent::Affine { bias, coeffs } => RuleSpec {
                    antecedent: r.antecedent.to_vec(),
                    bias,
                    coeffs: Some(coeffs.to_vec()),
                },
            })
            .collect()
    }
    fn fallback(&self) -> f64 {
        RuleList::fallback(self)
    }
    fn tnorm(&self) -> TNorm {
        RuleList::tnorm(self)
    }
}

fn build_rules<const N: usize>(
    sets: &[Vec<Membership<f64>>],
    rules: &[RuleSpec],
    tnorm: TNorm,
    fallback: f64,
) -> Result<Box<dyn DynRules>, fuzzy_core::FuzzyError> {
    let set_refs: [&[Membership<f64>]; N] = std::array::from_fn(|n| sets[n].as_slice());
    let rs: Vec<Rule<f64, N>> = rules
        .iter()
        .map(|r| {
            let ante: [Option<usize>; N] = std::array::from_fn(|n| r.antecedent[n]);
            match &r.coeffs {
                None => Rule::constant(ante, r.bias),
                Some(c) => Rule::affine(ante, r.bias, std::array::from_fn(|n| c[n])),
            }
        })
        .collect();
    let list = RuleList::<f64, N, RULES_MAX_SETS, RULES_MAX_RULES>::new(set_refs, &rs, tnorm)?
        .with_fallback(fallback)?;
    Ok(Box::new(list))
}

fn parse_rule(i: usize, n_inputs: usize, obj: &Bound<'_, PyAny>) -> PyResult<RuleSpec> {
    let bad = |what: &str| {
        type_err(format!(
            "`rules[{i}]` must be (antecedent, consequent) with antecedent a sequence of \
             {n_inputs} set indices or None and consequent a float or (bias, coeffs): {what}"
        ))
    };
    let t = obj
        .cast::<PyTuple>()
        .map(|t| t.as_any().clone())
        .or_else(|_| obj.cast::<PyList>().map(|l| l.as_any().clone()))
        .map_err(|_| bad(&format!("got {}", type_name(obj))))?;
    if t.len()? != 2 {
        return Err(bad(&format!("got {} items", t.len()?)));
    }
    let ante_obj = t.get_item(0)?;
    let cons_obj = t.get_item(1)?;
    let mut antecedent = Vec::new();
    for item in ante_obj
        .try_iter()
        .map_err(|_| bad("antecedent is not a sequence"))?
    {
        let item = item?;
        if item.is_none() {
            antecedent.push(None);
        } else {
            let k: i64 = item
                .extract()
                .map_err(|_| bad(&format!("antecedent entry {}", type_name(&item))))?;
            if k < 0 {
                return Err(input_err(format!(
                    "`rules[{i}]`: set index {k} must be >= 0"
                )));
            }
            antecedent.push(Some(k as usize));
        }
    }
    if antecedent.len() != n_inputs {
        return Err(input_err(format!(
            "`rules[{i}]`: antecedent has {} entries, expected one per input ({n_inputs})",
            antecedent.len()
        )));
    }
    if let Ok(c) = cons_obj.extract::<f64>() {
        return Ok(RuleSpec {
            antecedent,
            bias: crate::convert::finite(&format!("rules[{i}].consequent"), c)?,
            coeffs: None,
        });
    }
    let (bias, coeffs): (f64, Vec<f64>) = cons_obj
        .extract()
        .map_err(|_| bad("consequent is neither a float nor (bias, coeffs)"))?;
    if coeffs.len() != n_inputs {
        return Err(input_err(format!(
            "`rules[{i}]`: {} coefficients, expected one per input ({n_inputs})",
            coeffs.len()
        )));
    }
    Ok(RuleSpec {
        antecedent,
        bias,
        coeffs: Some(coeffs),
    })
}

fn parse_tnorm(s: &str) -> PyResult<TNorm> {
    match s {
        "product" => Ok(TNorm::Product),
        "min" => Ok(TNorm::Min),
        other => Err(input_err(format!(
            "`tnorm` must be 'product' or 'min', got {other:?}"
        ))),
    }
}

fn tnorm_name(t: TNorm) -> &'static str {
    match t {
        TNorm::Product => "product",
        TNorm::Min => "min",
    }
}

/// A general Takagi-Sugeno rule base over 1 to 4 inputs (up to 16 sets per input and
/// 256 rules).
///
/// `RuleList(sets, rules, tnorm='product', fallback=0.0)`: `sets[n]` is the list of
/// `Membership` of input n; each rule is `(antecedent, consequent)` where `antecedent`
/// has one entry per input, a set index or None (don't care), and `consequent` is a
/// float (zero order) or `(bias, coeffs)` (first order: y = bias + sum coeffs[n] x[n]).
/// `tnorm` is 'product' (the paper's) or 'min'. Where no rule fires the output is the
/// fallback: see `evaluate_checked` and `evaluate_with_weights(...).fired`.
#[pyclass(frozen, module = "pyfuzzy", name = "RuleList")]
pub struct PyRuleList {
    inner: Box<dyn DynRules>,
}

#[pymethods]
impl PyRuleList {
    #[new]
    #[pyo3(signature = (sets, rules, tnorm = "product", fallback = 0.0))]
    fn new(
        sets: &Bound<'_, PyAny>,
        rules: &Bound<'_, PyAny>,
        tnorm: &str,
        fallback: f64,
    ) -> PyResult<Self> {
        let tnorm = parse_tnorm(tnorm)?;
        let mut set_lists = Vec::new();
        for (n, s) in sets
            .try_iter()
            .map_err(|_| type_err("`sets` must be a list of lists of Membership"))?
            .enumerate()
        {
            set_lists.push(membership_list(&format!("sets[{n}]"), &s?)?);
        }
        let n_inputs = set_lists.len();
        if n_inputs == 0 {
            return Err(fuzzy_err(fuzzy_core::FuzzyError::Empty { param: "sets" }));
        }
        if n_inputs > RULES_MAX_INPUTS {
            return Err(fuzzy_err(fuzzy_core::FuzzyError::Capacity {
                param: "inputs",
                len: n_inputs,
                capacity: RULES_MAX_INPUTS,
            }));
        }
        let mut specs = Vec::new();
        for (i, r) in rules
            .try_iter()
            .map_err(|_| type_err("`rules` must be a list of (antecedent, consequent)"))?
            .enumerate()
        {
            specs.push(parse_rule(i, n_inputs, &r?)?);
        }
        let inner = match n_inputs {
            1 => build_rules::<1>(&set_lists, &specs, tnorm, fallback),
            2 => build_rules::<2>(&set_lists, &specs, tnorm, fallback),
            3 => build_rules::<3>(&set_lists, &specs, tnorm, fallback),
            _ => build_rules::<4>(&set_lists, &specs, tnorm, fallback),
        }
        .map_err(fuzzy_err)?;
        Ok(Self { inner })
    }

    /// Output at the inputs (one float or float64 array per input, broadcast).
    #[pyo3(signature = (*x))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyTuple>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.inner.n_inputs();
        if x.len() != n {
            return Err(type_err(format!(
                "evaluate() takes {n} inputs, got {}",
                x.len()
            )));
        }
        let items: Vec<Bound<'py, PyAny>> = x.iter().collect();
        let r = &*self.inner;
        match n {
            1 => map_elementwise(py, ["x[0]"], [&items[0]], |v| r.eval(&v)),
            2 => map_elementwise(py, ["x[0]", "x[1]"], [&items[0], &items[1]], |v| r.eval(&v)),
            3 => map_elementwise(
                py,
                ["x[0]", "x[1]", "x[2]"],
                [&items[0], &items[1], &items[2]],
                |v| r.eval(&v),
            ),
            _ => map_elementwise(
                py,
                ["x[0]", "x[1]", "x[2]", "x[3]"],
                [&items[0], &items[1], &items[2], &items[3]],
                |v| r.eval(&v),
            ),
        }
    }

    /// Output for scalar inputs, or None when no rule fires.
    #[pyo3(signature = (*x))]
    fn evaluate_checked(&self, x: &Bound<'_, PyTuple>) -> PyResult<Option<f64>> {
        let v = self.scalars(x)?;
        Ok(self.inner.eval_checked(&v))
    }

    /// Every rule's firing strength (shape (rules,)) for scalar inputs.
    #[pyo3(signature = (*x))]
    fn firing_strengths<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyTuple>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = self.scalars(x)?;
        let (_, w) = self.inner.eval_with_weights(&v);
        let n = w.len();
        array_out(py, &[n], w)
    }

    /// Full evaluation with every rule's firing strength: an `Evaluation`.
    #[pyo3(signature = (*x))]
    fn evaluate_with_weights(
        &self,
        py: Python<'_>,
        x: &Bound<'_, PyTuple>,
    ) -> PyResult<PyEvaluation> {
        let v = self.scalars(x)?;
        let (e, w) = self.inner.eval_with_weights(&v);
        let n = w.len();
        evaluation(py, e, w, &[n])
    }

    /// Number of inputs.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.inner.n_inputs()
    }

    /// The sets of each input, a list of lists of Membership.
    #[getter]
    fn sets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let lists: PyResult<Vec<Bound<'py, PyList>>> = (0..self.inner.n_inputs())
            .map(|n| membership_pylist(py, &self.inner.sets(n)))
            .collect();
        PyList::new(py, lists?)
    }

    /// The rules as (antecedent, consequent) tuples, as given to the constructor.
    #[getter]
    fn rules<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let mut out = Vec::new();
        for r in self.inner.rules() {
            let ante = PyTuple::new(py, r.antecedent.iter().copied())?;
            let cons: Bound<'py, PyAny> = match r.coeffs {
                None => PyFloat::new(py, r.bias).into_any(),
                Some(c) => (r.bias, c).into_pyobject(py)?.into_any(),
            };
            out.push(PyTuple::new(py, [ante.into_any(), cons])?);
        }
        PyList::new(py, out)
    }

    /// 'product' or 'min'.
    #[getter]
    fn tnorm(&self) -> &'static str {
        tnorm_name(self.inner.tnorm())
    }

    /// The value returned where no rule fires.
    #[getter]
    fn fallback(&self) -> f64 {
        self.inner.fallback()
    }

    fn __repr__(&self) -> String {
        format!(
            "RuleList({} inputs, {} rules, tnorm='{}', fallback={})",
            self.inner.n_inputs(),
            self.inner.rules().len(),
            tnorm_name(self.inner.tnorm()),
            self.inner.fallback()
        )
    }
}

impl PyRuleList {
    fn scalars(&self, x: &Bound<'_, PyTuple>) -> PyResult<Vec<f64>> {
        let n = self.inner.n_inputs();
        if x.len() != n {
            return Err(type_err(format!("{n} inputs expected, got {}", x.len())));
        }
        x.iter()
            .enumerate()
            .map(|(i, o)| float(&format!("x[{i}]"), &o))
            .collect()
    }
}

// ---------------------------------------------------------------------------------------
// The paper's rule base
// ---------------------------------------------------------------------------------------

/// The paper's rule base for one joint (Table 2 exactly as printed; SPEC.md section 3).
///
/// Inputs: `e` (rad), the fuzzy error input e_f = q - q_d (SPEC erratum: the paper's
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
    /// PaperFis(E, Dm, Df, fallback=0.0): E (rad) > 0, Dm (m) > 0, Df (m) > Dm.
    #[new]
    #[pyo3(signature = (E, Dm, Df, fallback = 0.0))]
    fn new(E: f64, Dm: f64, Df: f64, fallback: f64) -> PyResult<Self> {
        let mut f = paper_rule_base(E, Dm, Df).map_err(fuzzy_err)?;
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
        let w = ev.weights.iter().flatten().copied().collect();
        evaluation(py, ev, w, &[5, 6])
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

    /// Table 2, shape (5, 6): rows BN..BP, columns FL..FR.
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
            inner: Box::new(*self.inner.grid()),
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

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        Ok((
            py.get_type::<PyPaperFis>().into_any(),
            (
                self.inner.e_max(),
                self.inner.d_m(),
                self.inner.d_f(),
                self.inner.fallback(),
            ),
        ))
    }
}

/// What `PaperFis.__reduce__` returns: the class and its constructor arguments.
type Reduced<'py> = (Bound<'py, PyAny>, (f64, f64, f64, f64));

/// paper_fis(E, Dm, Df): the paper's rule base (Table 2) with error range E (rad),
/// near distance Dm (m) and far distance Df (m). See `PaperFis`.
#[pyfunction]
#[allow(non_snake_case)]
pub fn paper_fis(E: f64, Dm: f64, Df: f64) -> PyResult<PyPaperFis> {
    PyPaperFis::new(E, Dm, Df, 0.0)
}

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
    m.add("GRID_MAX_SETS", GRID_MAX_SETS)?;
    m.add("RULES_MAX_INPUTS", RULES_MAX_INPUTS)?;
    m.add("RULES_MAX_SETS", RULES_MAX_SETS)?;
    m.add("RULES_MAX_RULES", RULES_MAX_RULES)?;
    Ok(())
}
