//! A function of `N` 2-vectors over batches of shape (..., 2) whose leading dimensions
//! broadcast (the `TwoLinkArm` methods), with a fast path for single 2-vectors.

use arm_dyn::Vec2;
use numpy::ndarray::{ArrayViewD, IxDyn};
use numpy::prelude::*;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyList, PyTuple};

use super::arrays::{array, array_out, check_finite_view};
use super::pairs::finite_pair;
use super::scalars::is_bool;
use super::shape::broadcast_shape;
use crate::errors::input_err;

/// Batch over leading dimensions: each of the `N` arguments is a 2-vector or an array of
/// shape `(..., 2)`; the leading dimensions broadcast. `f` maps one set of 2-vectors to
/// `K` numbers, returned with trailing shape `tail` (`product(tail) == K`; an empty
/// `tail` with `K == 1` gives a float per element, a Python float for unbatched input).
pub fn map_vec2<'py, const N: usize, const K: usize, F>(
    py: Python<'py>,
    names: [&str; N],
    objs: [&Bound<'py, PyAny>; N],
    tail: &[usize],
    f: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn([Vec2; N]) -> [f64; K],
{
    // Fast path: every argument is a single 2-vector.
    let mut single = [Vec2::zeros(); N];
    let mut all_single = true;
    for i in 0..N {
        match single_pair(objs[i]) {
            Some(v) => single[i] = Vec2::from(finite_pair(names[i], v)?),
            None => {
                all_single = false;
                break;
            }
        }
    }
    if all_single {
        let y = f(single);
        check_finite_result(&names, &y)?;
        if tail.is_empty() {
            return Ok(PyFloat::new(py, y[0]).into_any());
        }
        return array_out(py, tail, y.to_vec());
    }
    let mut arrays = Vec::with_capacity(N);
    for (name, obj) in names.iter().zip(objs) {
        let a = array(name, obj)?;
        let s = a.shape();
        if s.last() != Some(&2) {
            return Err(input_err(format!(
                "`{name}` must have shape (..., 2), got {s:?}"
            )));
        }
        check_finite_view(name, &a.as_array())?;
        arrays.push(a);
    }
    let lead_shapes: Vec<&[usize]> = arrays.iter().map(|a| &a.shape()[..a.ndim() - 1]).collect();
    let lead = broadcast_shape(&names, &lead_shapes)?;
    let mut full = lead.clone();
    full.push(2);
    let bases: Vec<ArrayViewD<'_, f64>> = arrays.iter().map(|a| a.as_array()).collect();
    let mut bcast = Vec::with_capacity(N);
    for (i, v) in bases.iter().enumerate() {
        bcast.push(
            v.broadcast(IxDyn(&full)).ok_or_else(|| {
                input_err(format!("`{}` cannot be broadcast to {full:?}", names[i]))
            })?,
        );
    }
    let views: Vec<_> = bcast.iter().map(|b| b.as_standard_layout()).collect();
    let slices: Vec<&[f64]> = views
        .iter()
        .map(|v| v.as_slice().expect("standard layout is contiguous"))
        .collect();
    let n: usize = lead.iter().product();
    let mut out = Vec::with_capacity(n * K);
    for k in 0..n {
        let mut x = [Vec2::zeros(); N];
        for (xi, s) in x.iter_mut().zip(&slices) {
            *xi = Vec2::new(s[2 * k], s[2 * k + 1]);
        }
        out.extend_from_slice(&f(x));
    }
    check_finite_result(&names, &out)?;
    let mut shape = lead;
    shape.extend_from_slice(tail);
    if shape.is_empty() {
        return Ok(PyFloat::new(py, out[0]).into_any());
    }
    array_out(py, &shape, out)
}

/// Finite inputs can still overflow (e.g. `qdot = 1e200` squares to inf): such a result is
/// an `InputError`, never an inf or NaN handed back silently.
fn check_finite_result(names: &[&str], out: &[f64]) -> PyResult<()> {
    if out.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    Err(input_err(format!(
        "the result is not finite for finite {}: the inputs are beyond the model's numeric range",
        names.join(", ")
    )))
}

/// A single 2-vector if `obj` is a length-2 tuple/list of numbers (not bools: those take
/// the general path, which refuses them) or a (2,) float64 array.
fn single_pair(obj: &Bound<'_, PyAny>) -> Option<[f64; 2]> {
    if let Ok(a) = obj.cast::<PyArray1<f64>>() {
        if a.len() != 2 {
            return None;
        }
        // SAFETY: the two elements are copied out at once while this thread holds the
        // GIL (the extension is built for the GIL-enabled abi3 interpreter), so no Python
        // code can write to the array meanwhile; `as_slice` checks contiguity and
        // alignment. This skips numpy's borrow tracking, which costs more than the
        // computation for a single 2-vector.
        let s = unsafe { a.as_slice() }.ok()?;
        return Some([s[0], s[1]]);
    }
    let number = |x: Bound<'_, PyAny>| (!is_bool(&x)).then(|| x.extract::<f64>().ok())?;
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            return Some([number(t.get_item(0).ok()?)?, number(t.get_item(1).ok()?)?]);
        }
        return None;
    }
    if let Ok(l) = obj.cast::<PyList>() {
        if l.len() == 2 {
            return Some([number(l.get_item(0).ok()?)?, number(l.get_item(1).ok()?)?]);
        }
    }
    None
}
