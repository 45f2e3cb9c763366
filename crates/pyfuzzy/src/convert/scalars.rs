//! Scalar arguments: floats (`float`, `float_any`, `finite`) and non-negative integers
//! (`index_arg`, `count_arg`), and the Python type name used in every message.

use numpy::prelude::*;
use numpy::PyUntypedArray;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyComplex, PyFloat, PyInt};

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

/// Whether `obj` is a Python or numpy boolean (`True` is an `int` to Python and has
/// `__float__` in numpy; to pyfuzzy it is not a number).
pub fn is_bool(obj: &Bound<'_, PyAny>) -> bool {
    obj.is_instance_of::<PyBool>()
        || obj
            .get_type()
            .name()
            .is_ok_and(|n| n == "bool" || n == "bool_")
}

/// A float (possibly non-finite) from a Python number: a `float`, an `int` (one too large
/// for a float is an `InputError` naming `name` with value +-inf, not Python's
/// `OverflowError`), a numpy real scalar or 0-d array; `bool`, `str` and the rest are an
/// `InputTypeError` naming `name`.
pub fn float_any(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    if is_bool(obj) {
        return Err(type_err(format!("`{name}` must be a number, got bool")));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(f.value());
    }
    if obj.is_instance_of::<PyInt>() {
        return obj.extract::<f64>().map_err(|_| {
            let v = if obj.lt(0).unwrap_or(false) {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            };
            input_value_err(
                name,
                v,
                format!("`{name}` must be finite, got an integer beyond the float range"),
            )
        });
    }
    if obj.hasattr("__float__").unwrap_or(false) && !obj.is_instance_of::<PyComplex>() {
        if let Ok(v) = obj.extract::<f64>() {
            return Ok(v);
        }
    }
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        if a.ndim() == 0 && matches!(a.dtype().kind(), b'i' | b'u' | b'f') {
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

/// Extractors for `#[pyo3(from_py_with = ...)]` float arguments, one per argument name, so
/// that a `str`, a `bool` or a huge `int` passed as a float argument is an `InputTypeError`
/// / `InputError` naming it (PyO3's own `f64` extraction raises a plain `TypeError` or
/// `OverflowError`). Range and finiteness checks stay with the function.
pub mod real {
    use super::float_any;
    use pyo3::prelude::*;

    macro_rules! real_args {
        ($($arg:ident),* $(,)?) => {$(
            #[allow(non_snake_case, dead_code)]
            pub fn $arg(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
                float_any(stringify!($arg), obj)
            }
        )*};
    }
    /// The `link` argument (0 or 1): an `InputError` beyond it, not an `OverflowError`.
    pub fn link(obj: &Bound<'_, PyAny>) -> PyResult<i64> {
        super::index_arg("link", obj, 1).map(|v| v as i64)
    }

    real_args!(
        t,
        last,
        sensing_range,
        radius,
        angular_velocity,
        phase,
        angle,
        gravity,
        g,
        a1,
        a2,
        a3,
        a4,
        b1,
        b2,
        s,
        fallback,
        a,
        b,
        c,
        d,
        x,
        mean,
        sigma,
        E,
        Dm,
        Df,
        rho,
        approach,
        e
    );
}
