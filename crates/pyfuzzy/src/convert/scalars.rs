//! Scalar arguments: floats (`float`, `float_any`, `finite`) and non-negative integers
//! (`index_arg`, `count_arg`), and the Python type name used in every message.

use numpy::prelude::*;
use numpy::PyUntypedArray;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt};

use crate::errors::{input_value_err, type_err};

/// The Python type name of `obj` (for messages).
pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

/// `Ok(v)` if finite, else an `InputError` naming `name`.
#[inline]
pub fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(input_value_err(
            name,
            v,
            format!("`{name}` must be finite, got {v}"),
        ))
    }
}

/// A non-negative integer argument of at most `max` (a seed, a count, a grid size):
/// a Python `int` or anything with `__index__` (numpy integers), not `bool` or `float`.
/// A negative or too-large value is an `InputError` naming the argument and the value
/// (rather than Python's bare `OverflowError`); a non-integer an `InputTypeError`.
pub fn index_arg(name: &str, obj: &Bound<'_, PyAny>, max: u64) -> PyResult<u64> {
    let integer = !obj.is_instance_of::<PyBool>()
        && !obj.is_instance_of::<PyFloat>()
        && (obj.is_instance_of::<PyInt>() || obj.hasattr("__index__").unwrap_or(false));
    if !integer {
        return Err(type_err(format!(
            "`{name}` must be an integer, got {}",
            type_name(obj)
        )));
    }
    let out_of_range = |shown: String| {
        input_value_err(
            name,
            obj.extract::<f64>().unwrap_or(f64::INFINITY),
            format!("`{name}` must be an integer in [0, {max}], got {shown}"),
        )
    };
    match obj.extract::<u64>() {
        Ok(v) if v <= max => Ok(v),
        Ok(v) => Err(out_of_range(v.to_string())),
        Err(_) => Err(out_of_range(
            obj.str()
                .map(|s| s.to_string())
                .unwrap_or_else(|_| "?".to_owned()),
        )),
    }
}

/// `index_arg` for a `usize` count.
pub fn count_arg(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    // usize is 64-bit on every supported target; the bound keeps the cast lossless.
    index_arg(name, obj, usize::MAX as u64).map(|v| v as usize)
}

/// A finite float from a Python number.
#[inline]
pub fn float(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    finite(name, float_any(name, obj)?)
}

/// A float (possibly non-finite) from a Python number.
pub fn float_any(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    // True is an int to Python, not a number to pyfuzzy (it was read as 1.0).
    if obj.is_instance_of::<PyBool>() {
        return Err(type_err(format!("`{name}` must be a number, got bool")));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(f.value());
    }
    if obj.is_instance_of::<PyInt>() || obj.hasattr("__float__").unwrap_or(false) {
        if let Ok(v) = obj.extract::<f64>() {
            return Ok(v);
        }
    }
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        if a.ndim() == 0 {
            if let Ok(v) = obj.extract::<f64>() {
                return Ok(v);
            }
        }
    }
    Err(type_err(format!(
        "`{name}` must be a float, got {}",
        type_name(obj)
    )))
}
