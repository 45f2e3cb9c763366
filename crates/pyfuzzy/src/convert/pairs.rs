//! One 2-vector: in from a length-2 tuple, list or float64 array, out as a numpy (2,)
//! array.

use arm_dyn::{Point, Vec2};
use numpy::prelude::*;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

use super::arrays::array;
use super::scalars::float_any;
use crate::errors::{input_err, input_value_err};

/// A finite 2-vector from a tuple/list of two numbers or a float64 array of shape (2,).
pub fn vec2(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec2> {
    let [a, b] = pair(name, obj)?;
    Ok(Vec2::new(a, b))
}

/// A finite point from a tuple/list of two numbers or a float64 array of shape (2,).
pub fn point(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Point> {
    let [a, b] = pair(name, obj)?;
    Ok(Point::new(a, b))
}

/// Two finite floats from a length-2 sequence or array.
pub fn pair(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<[f64; 2]> {
    let v = pair_any(name, obj)?;
    finite_pair(name, v)
}

/// `[a, b]` checked finite, the error naming `name[i]`.
pub fn finite_pair(name: &str, v: [f64; 2]) -> PyResult<[f64; 2]> {
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(input_value_err(
                name,
                x,
                format!("`{name}[{i}]` must be finite, got {x}"),
            ));
        }
    }
    Ok(v)
}

/// Two floats (unchecked) from a length-2 sequence or array.
pub fn pair_any(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<[f64; 2]> {
    if let Ok(a) = obj.cast::<PyArray1<f64>>() {
        if let Ok(r) = a.try_readonly() {
            if let Ok(s) = r.as_slice() {
                if s.len() == 2 {
                    return Ok([s[0], s[1]]);
                }
            }
            let v = r.as_array();
            if v.len() == 2 {
                return Ok([v[0], v[1]]);
            }
            return Err(input_err(format!(
                "`{name}` must have shape (2,), got ({},)",
                v.len()
            )));
        }
    }
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            return Ok([
                float_any(&format!("{name}[0]"), &t.get_item(0)?)?,
                float_any(&format!("{name}[1]"), &t.get_item(1)?)?,
            ]);
        }
        return Err(input_err(format!(
            "`{name}` must have 2 entries, got {}",
            t.len()
        )));
    }
    if let Ok(l) = obj.cast::<PyList>() {
        if l.len() == 2 {
            return Ok([
                float_any(&format!("{name}[0]"), &l.get_item(0)?)?,
                float_any(&format!("{name}[1]"), &l.get_item(1)?)?,
            ]);
        }
        return Err(input_err(format!(
            "`{name}` must have 2 entries, got {}",
            l.len()
        )));
    }
    let a = array(name, obj)?;
    let v = a.as_array();
    if v.shape() != [2] {
        return Err(input_err(format!(
            "`{name}` must have shape (2,), got {:?}",
            v.shape()
        )));
    }
    Ok([v[0], v[1]])
}

/// Numpy (2,) array.
#[inline]
pub fn vec2_out<'py>(py: Python<'py>, v: Vec2) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[v.x, v.y])
}

/// Numpy (2,) array from a point.
#[inline]
pub fn point_out<'py>(py: Python<'py>, p: Point) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[p.x, p.y])
}
