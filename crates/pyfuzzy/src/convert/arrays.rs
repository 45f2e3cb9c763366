//! float64 arrays: the array argument itself (`array`, see the module rules), its
//! finiteness checks, the shaped lists built from it (`floats`, `points`, `table`) and
//! arrays handed back (`array_out`).

use arm_dyn::Point;
use numpy::ndarray::{ArrayD, ArrayViewD, IxDyn};
use numpy::prelude::*;
use numpy::{PyArray1, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArray};
use pyo3::exceptions::{PyOverflowError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

use super::scalars::{is_bool, type_name};
use super::shape::index_string;
use crate::errors::{input_err, input_value_err, type_err};

/// A numpy float64 array view of `obj` (see the module docs for what is accepted): a
/// float64 array as it is, an array of another real dtype converted with `astype`, a list
/// or tuple through `numpy.asarray` and the same dtype rule.
pub fn array<'py>(name: &str, obj: &Bound<'py, PyAny>) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let py = obj.py();
    let arr: Bound<'py, PyArrayDyn<f64>> = if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        a.clone()
    } else if let Ok(a) = obj.cast::<PyUntypedArray>() {
        real_as_f64(name, a)?
    } else if obj.is_none()
        || obj.is_instance_of::<pyo3::types::PyString>()
        || obj.is_instance_of::<pyo3::types::PyBytes>()
        || obj.is_instance_of::<pyo3::types::PyDict>()
    {
        return Err(type_err(format!(
            "`{name}` must be a float or a real array, got {}",
            type_name(obj)
        )));
    } else {
        if let Some(at) = bool_inside(obj, 0) {
            return Err(type_err(format!(
                "`{name}{at}` must be a number, got bool (a bool is not a number to pyfuzzy)"
            )));
        }
        let np = py.import("numpy")?;
        let fail = |e: PyErr| {
            let msg = format!(
                "`{name}` must be a float or a real array, got {} ({})",
                type_name(obj),
                e.value(py)
            );
            let value = e.is_instance_of::<PyValueError>(py) && !msg.contains("could not convert");
            if value || e.is_instance_of::<PyOverflowError>(py) {
                input_err(msg)
            } else {
                type_err(msg)
            }
        };
        let inferred = np.getattr("asarray")?.call1((obj,)).map_err(fail)?;
        let inferred = inferred
            .cast_into::<PyUntypedArray>()
            .map_err(|_| type_err(format!("`{name}`: numpy did not return an array")))?;
        if inferred.dtype().kind() == b'O' {
            // Mixed Python numbers numpy could not type (e.g. an int beyond int64): its
            // float64 conversion decides, as before.
            np.getattr("asarray")?
                .call1((obj, np.getattr("float64")?))
                .map_err(fail)?
                .cast_into::<PyArrayDyn<f64>>()
                .map_err(|_| type_err(format!("`{name}`: numpy did not return a float64 array")))?
        } else {
            real_as_f64(name, &inferred)?
        }
    };
    arr.try_readonly()
        .map_err(|e| input_err(format!("`{name}`: cannot borrow the array ({e})")))
}

/// The numpy-style index (`[1, 0]`) of the first `bool` (Python's or numpy's) in nested
/// lists/tuples, which numpy's promotion would silently read as 0.0 or 1.0 beside numbers
/// (`[0.5, True]` is a float64 array). One pass over the elements, as numpy's own
/// conversion makes; nesting beyond numpy's 64 dimensions is left to numpy to refuse.
fn bool_inside(obj: &Bound<'_, PyAny>, depth: usize) -> Option<String> {
    let items: Vec<Bound<'_, PyAny>> = if let Ok(l) = obj.cast::<PyList>() {
        l.iter().collect()
    } else if let Ok(t) = obj.cast::<PyTuple>() {
        t.iter().collect()
    } else {
        return is_bool(obj).then(String::new);
    };
    if depth >= 64 {
        return None;
    }
    items.iter().enumerate().find_map(|(i, x)| {
        bool_inside(x, depth + 1).map(|rest| match rest.strip_prefix('[') {
            Some(inner) => format!("[{i}, {inner}"),
            None => format!("[{i}]"),
        })
    })
}

/// `a` as float64 if its dtype is a real one that numpy casts to float64 safely (ints,
/// uints, float16/32/64), else an `InputTypeError` naming `name` and the dtype.
fn real_as_f64<'py>(
    name: &str,
    a: &Bound<'py, PyUntypedArray>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let py = a.py();
    if let Ok(f) = a.cast::<PyArrayDyn<f64>>() {
        return Ok(f.clone());
    }
    let dtype = a.dtype();
    let np = py.import("numpy")?;
    let f64_dtype = np.getattr("float64")?;
    let safe = matches!(dtype.kind(), b'i' | b'u' | b'f')
        && np
            .getattr("can_cast")?
            .call1((&dtype, &f64_dtype, "safe"))?
            .is_truthy()?;
    if !safe {
        return Err(type_err(format!(
            "`{name}`: bool, complex, object, string, datetime and float128 arrays are \
             refused; it must have a real dtype (int, uint, float16/32/64), got {dtype}"
        )));
    }
    a.call_method1("astype", (f64_dtype,))?
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| type_err(format!("`{name}`: numpy did not return a float64 array")))
}

/// Error for a non-finite element `v` at flat position `k` of an array of `shape`.
pub fn non_finite_at(name: &str, shape: &[usize], k: usize, v: f64) -> PyErr {
    let at = index_string(shape, k);
    input_value_err(name, v, format!("`{name}{at}` must be finite, got {v}"))
}

/// Checks that every element of `view` is finite.
pub fn check_finite_view(name: &str, view: &ArrayViewD<'_, f64>) -> PyResult<()> {
    if let Some(s) = view.as_slice() {
        if let Some(k) = s.iter().position(|v| !v.is_finite()) {
            return Err(non_finite_at(name, view.shape(), k, s[k]));
        }
        return Ok(());
    }
    for (k, &v) in view.iter().enumerate() {
        if !v.is_finite() {
            return Err(non_finite_at(name, view.shape(), k, v));
        }
    }
    Ok(())
}

/// An (n, 2) list of finite points from a nested sequence or array.
pub fn points(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<Point>> {
    let a = array(name, obj)?;
    let v = a.as_array();
    if v.ndim() != 2 || v.shape()[1] != 2 {
        return Err(input_err(format!(
            "`{name}` must have shape (n, 2), got {:?}",
            v.shape()
        )));
    }
    check_finite_view(name, &v)?;
    Ok(v.outer_iter().map(|r| Point::new(r[0], r[1])).collect())
}

/// A 1-D list of finite floats.
pub fn floats(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let a = array(name, obj)?;
    let v = a.as_array();
    if v.ndim() != 1 {
        return Err(input_err(format!(
            "`{name}` must be 1-D, got shape {:?}",
            v.shape()
        )));
    }
    check_finite_view(name, &v)?;
    Ok(v.iter().copied().collect())
}

/// A 2-D table of finite floats, rectangular and non-empty (ragged lists are rejected
/// by numpy's conversion with an `InputError`).
pub fn table(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<(Vec<f64>, usize, usize)> {
    let a = array(name, obj)?;
    let v = a.as_array();
    if v.ndim() != 2 {
        return Err(input_err(format!(
            "`{name}` must be a 2-D table, got shape {:?}",
            v.shape()
        )));
    }
    let (r, c) = (v.shape()[0], v.shape()[1]);
    if r == 0 || c == 0 {
        return Err(input_err(format!(
            "`{name}` must not be empty, got shape ({r}, {c})"
        )));
    }
    check_finite_view(name, &v)?;
    Ok((v.iter().copied().collect(), r, c))
}

/// A float64 array of `shape` from row-major `data`.
pub fn array_out<'py>(
    py: Python<'py>,
    shape: &[usize],
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    if shape.len() == 1 && shape[0] == data.len() {
        return Ok(PyArray1::from_vec(py, data).into_any());
    }
    let a = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| input_err(format!("internal shape error: {e}")))?;
    Ok(numpy::PyArray::from_owned_array(py, a).into_any())
}
