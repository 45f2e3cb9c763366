//! `RuleList`: fuzzy_core's runtime-sized `DynRuleList<f64>` (1 to `RULES_MAX_INPUTS`
//! inputs) for Python, and the parsing of its rules and t-norm.

use fuzzy_core::dynamic::check_input_count;
use fuzzy_core::{DynConsequent, DynRule, DynRuleList, TNorm};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyList, PyTuple};

use super::evaluation::{evaluation, PyEvaluation};
use super::membership::{membership_list, membership_pylist};
use crate::convert::{array_out, float, map_elementwise, type_name};
use crate::errors::{fuzzy_err, input_err, type_err};
use crate::travel::{eq_by_reduce, reduce_to_constructor, Reduced};

/// `rules[i]`, `(antecedent, consequent)`, as a `DynRule` with one antecedent entry (and
/// coefficient) per input: the arity is checked here so that the error can say which
/// Python item is wrong.
fn parse_rule(i: usize, n_inputs: usize, obj: &Bound<'_, PyAny>) -> PyResult<DynRule<f64>> {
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
        let c = crate::convert::finite(&format!("rules[{i}].consequent"), c)?;
        return Ok(DynRule::constant(antecedent, c));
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
    Ok(DynRule::affine(antecedent, bias, coeffs))
}

/// `tnorm` by its fuzzy_core name (`TNorm::from_str`); the message lists
/// `TNorm::ALL`.
fn parse_tnorm(s: &str) -> PyResult<TNorm> {
    s.parse().map_err(|_| {
        let names: Vec<String> = TNorm::ALL.iter().map(|t| format!("'{t}'")).collect();
        input_err(format!("`tnorm` must be {}, got {s:?}", names.join(" or ")))
    })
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
    inner: DynRuleList<f64>,
}

#[pymethods]
impl PyRuleList {
    fn __eq__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        eq_by_reduce(slf.as_any(), other)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: the class and its constructor arguments (fuzzy_core has no serde).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        reduce_to_constructor(slf.as_any(), &["sets", "rules", "tnorm", "fallback"])
    }
    #[new]
    #[pyo3(signature = (sets, rules, tnorm = "product", fallback = 0.0))]
    fn new(
        sets: &Bound<'_, PyAny>,
        rules: &Bound<'_, PyAny>,
        tnorm: &str,
        #[pyo3(from_py_with = crate::convert::real::fallback)] fallback: f64,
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
        check_input_count(n_inputs).map_err(fuzzy_err)?;
        let mut specs = Vec::new();
        for (i, r) in rules
            .try_iter()
            .map_err(|_| type_err("`rules` must be a list of (antecedent, consequent)"))?
            .enumerate()
        {
            specs.push(parse_rule(i, n_inputs, &r?)?);
        }
        let inner = DynRuleList::new(&set_lists, &specs, tnorm)
            .and_then(|r| r.with_fallback(fallback))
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
        let r = &self.inner;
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
        let w = self.inner.eval_with_weights(&v).weights;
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
        let e = self.inner.eval_with_weights(&v);
        let n = e.weights.len();
        evaluation(py, e, &[n])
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
            .map(|n| membership_pylist(py, self.inner.sets(n).unwrap_or_default()))
            .collect();
        PyList::new(py, lists?)
    }

    /// The rules as (antecedent, consequent) tuples, as given to the constructor.
    #[getter]
    fn rules<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let mut out = Vec::new();
        for r in self.inner.rules() {
            let ante = PyTuple::new(py, r.antecedent.iter().copied())?;
            let cons: Bound<'py, PyAny> = match r.consequent {
                DynConsequent::Constant(c) => PyFloat::new(py, c).into_any(),
                DynConsequent::Affine { bias, coeffs } => {
                    (bias, coeffs).into_pyobject(py)?.into_any()
                }
            };
            out.push(PyTuple::new(py, [ante.into_any(), cons])?);
        }
        PyList::new(py, out)
    }

    /// 'product' or 'min'.
    #[getter]
    fn tnorm(&self) -> &'static str {
        self.inner.tnorm().name()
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
            self.inner.rule_count(),
            self.inner.tnorm(),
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
