//! How objects travel (pickle, `copy.deepcopy`, other processes) and compare, in one place.
//!
//! Every public class reduces to `(cls._from_state, (state,))`: `state` is the object's
//! description in arm_dyn's one schema (the serde types a scenario file is made of:
//! `ArmConfig`, `ObstacleConfig`, `Motion`, `ControllerConfig`, the scenario itself, the
//! distance records), written by the generic [`state`] (floats exact: NaN and inf kept as
//! floats, unlike the `None` of the display converter) and read back by [`from_state`]
//! through arm_dyn's own deserializer, then validated and built as a file would be. No
//! field is listed here. `fuzzy_core` has no serde (it is `no_std` without dependencies):
//! its classes reduce to their constructor arguments, which are the same description.
//!
//! `==` compares by value (the Rust values, or their schema trees); every class that
//! defines it is unhashable (`__hash__ = None`) except the memberships, whose hash
//! follows their parameters.

use arm_dyn::scenario::part_to_node;
use arm_dyn::scenario::value_ser::Node;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString, PyTuple};
use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::errors::{input_err, type_err};
use crate::value::to_toml;

/// What `__reduce__` returns: the class's `_from_state` (a classmethod, so pickle stores
/// it as `getattr(cls, "_from_state")`) and the one state argument.
pub type Reduced<'py> = (Bound<'py, PyAny>, Bound<'py, PyTuple>);

/// `(type(obj)._from_state, (state,))`.
pub fn reduce<'py>(obj: &Bound<'py, PyAny>, state: Bound<'py, PyAny>) -> PyResult<Reduced<'py>> {
    let f = obj.get_type().getattr("_from_state")?;
    Ok((f, PyTuple::new(obj.py(), [state])?))
}

/// Any serializable value as its exact state (dicts, lists, floats with NaN and inf
/// kept, `None` for absent options).
pub fn state<'py, T: Serialize + ?Sized>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let node = part_to_node(value).map_err(|e| input_err(e.to_string()))?;
    exact(py, &node)
}

fn exact<'py>(py: Python<'py>, n: &Node) -> PyResult<Bound<'py, PyAny>> {
    Ok(match n {
        Node::None => py.None().into_bound(py),
        Node::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Node::Int(i) => i.into_pyobject(py)?.into_any(),
        Node::UInt(u) => u.into_pyobject(py)?.into_any(),
        Node::Float(f) => PyFloat::new(py, *f).into_any(),
        Node::Str(s) => PyString::new(py, s).into_any(),
        Node::Seq(items) => {
            let items: PyResult<Vec<Bound<'py, PyAny>>> =
                items.iter().map(|x| exact(py, x)).collect();
            PyList::new(py, items?)?.into_any()
        }
        Node::Map(entries) => {
            let d = PyDict::new(py);
            for (k, x) in entries {
                // Absent options are left out, as in a file.
                if !matches!(x, Node::None) {
                    d.set_item(k, exact(py, x)?)?;
                }
            }
            d.into_any()
        }
    })
}

/// A state written by [`state`] read back as `T` (arm_dyn's deserializer, the defaults
/// and key checks of a file); `what` names the class in errors (a `TypeError` for a
/// state of the wrong shape).
pub fn from_state<T: DeserializeOwned>(
    py: Python<'_>,
    state: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<T> {
    let v = to_toml(py, state, "", what)?;
    arm_dyn::scenario::part_from_value(&v, "")
        .map_err(|e| type_err(format!("{what}: not a state of this class: {e}")))
}

/// A key of a state dict.
pub fn item<'py>(state: &Bound<'py, PyAny>, key: &str, what: &str) -> PyResult<Bound<'py, PyAny>> {
    let d = state
        .cast::<PyDict>()
        .map_err(|_| type_err(format!("{what}: the state must be a dict")))?;
    d.get_item(key)?
        .ok_or_else(|| type_err(format!("{what}: the state has no `{key}`")))
}

/// `(type(obj), (obj.<name>, ...))`: the reduction of a class whose constructor takes
/// back what its getters give (the `fuzzy_core` classes, which have no serde).
pub fn reduce_to_constructor<'py>(
    obj: &Bound<'py, PyAny>,
    names: &[&str],
) -> PyResult<Reduced<'py>> {
    let args: PyResult<Vec<Bound<'py, PyAny>>> = names.iter().map(|n| obj.getattr(*n)).collect();
    Ok((obj.get_type().into_any(), PyTuple::new(obj.py(), args?)?))
}

/// `a == b` by value through their reductions: the same class and equal arguments
/// ([`same_value`]).
pub fn eq_by_reduce(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<bool> {
    if !a.get_type().is(b.get_type()) {
        return Ok(false);
    }
    let ra = a.call_method0("__reduce__")?;
    let rb = b.call_method0("__reduce__")?;
    same_value(&ra.get_item(1)?, &rb.get_item(1)?)
}

/// Equality of nested Python values where numpy arrays compare whole (same shape, equal
/// elements, NaN equal to NaN) instead of elementwise.
pub fn same_value(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<bool> {
    let py = a.py();
    let np = py.import("numpy")?;
    let ndarray = np.getattr("ndarray")?;
    if a.is_instance(&ndarray)? || b.is_instance(&ndarray)? {
        let kw = PyDict::new(py);
        kw.set_item("equal_nan", true)?;
        return np
            .call_method("array_equal", (a, b), Some(&kw))?
            .is_truthy();
    }
    let seq = |x: &Bound<'_, PyAny>| x.cast::<PyList>().is_ok() || x.cast::<PyTuple>().is_ok();
    if seq(a) && seq(b) {
        if a.len()? != b.len()? {
            return Ok(false);
        }
        for (x, y) in a.try_iter()?.zip(b.try_iter()?) {
            if !same_value(&x?, &y?)? {
                return Ok(false);
            }
        }
        return Ok(true);
    }
    a.eq(b)
}
