//! Conversions between Python objects / numpy arrays and the Rust types, with the input
//! checks every boundary needs (finite values, shapes, dtypes). No domain logic.
//!
//! Rules, the same for every function of the module:
//! * a scalar argument accepts a Python `float` or `int` (and numpy float64 scalars);
//! * an array argument accepts a numpy `float64` array of any layout (non-contiguous and
//!   broadcast views included), or anything `numpy.asarray(x, dtype=float64)` accepts
//!   that is not an ndarray (lists, tuples); an ndarray of another dtype is a
//!   `InputTypeError` (no silent casts of ints or float32);
//! * NaN or infinite values are an `InputError` naming the argument and the index.

use arm_dyn::{Point, Vec2};
use numpy::ndarray::{ArrayD, ArrayViewD, IxDyn};
use numpy::prelude::*;
use numpy::{PyArray1, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArray};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyTuple};

use crate::errors::{input_err, input_value_err, type_err};

/// Arrays at least this long are evaluated on several threads with the GIL released.
pub const PARALLEL_MIN: usize = 1 << 16;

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
        input_err(format!(
            "`{name}` must be an integer in [0, {max}], got {shown}"
        ))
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

/// A numpy float64 array view of `obj` (see the module docs for what is accepted).
pub fn array<'py>(name: &str, obj: &Bound<'py, PyAny>) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let py = obj.py();
    let arr: Bound<'py, PyArrayDyn<f64>> = if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        a.clone()
    } else if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Err(type_err(format!(
            "`{name}` must have dtype float64, got {} (convert with .astype(numpy.float64))",
            a.dtype()
        )));
    } else if obj.is_none()
        || obj.is_instance_of::<pyo3::types::PyString>()
        || obj.is_instance_of::<pyo3::types::PyBytes>()
        || obj.is_instance_of::<pyo3::types::PyDict>()
    {
        return Err(type_err(format!(
            "`{name}` must be a float or a float64 array, got {}",
            type_name(obj)
        )));
    } else {
        let np = py.import("numpy")?;
        let converted = np
            .getattr("asarray")?
            .call1((obj, np.getattr("float64")?))
            .map_err(|e| {
                let msg = format!(
                    "`{name}` must be a float or a float64 array, got {} ({})",
                    type_name(obj),
                    e.value(py)
                );
                if e.is_instance_of::<PyValueError>(py) && !msg.contains("could not convert") {
                    input_err(msg)
                } else {
                    type_err(msg)
                }
            })?;
        converted
            .cast_into::<PyArrayDyn<f64>>()
            .map_err(|_| type_err(format!("`{name}`: numpy did not return a float64 array")))?
    };
    arr.try_readonly()
        .map_err(|e| input_err(format!("`{name}`: cannot borrow the array ({e})")))
}

/// The numpy-style index of flat (C order) position `k` in `shape`, e.g. `[2, 0]`.
pub fn index_string(shape: &[usize], mut k: usize) -> String {
    if shape.is_empty() {
        return String::new();
    }
    let mut idx = vec![0usize; shape.len()];
    for (i, &n) in shape.iter().enumerate().rev() {
        if n > 0 {
            idx[i] = k % n;
            k /= n;
        }
    }
    let inner: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!("[{}]", inner.join(", "))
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

/// numpy's broadcasting of `shapes` (right-aligned; 1 stretches), or an `InputError`.
pub fn broadcast_shape(names: &[&str], shapes: &[&[usize]]) -> PyResult<Vec<usize>> {
    let nd = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; nd];
    for (i, o) in out.iter_mut().enumerate() {
        for (name, s) in names.iter().zip(shapes) {
            let off = nd - s.len();
            if i < off {
                continue;
            }
            let n = s[i - off];
            if n == *o || n == 1 {
                continue;
            }
            if *o == 1 {
                *o = n;
            } else {
                let all: Vec<String> = names
                    .iter()
                    .zip(shapes)
                    .map(|(n, s)| format!("{n}: {s:?}"))
                    .collect();
                return Err(input_err(format!(
                    "shapes cannot be broadcast together ({}); `{name}` is the first mismatch",
                    all.join(", ")
                )));
            }
        }
    }
    Ok(out)
}

/// An argument of an element-wise function: a scalar or an array.
pub enum Arg<'py> {
    /// A Python float or int.
    Scalar(f64),
    /// A float64 array.
    Array(PyReadonlyArrayDyn<'py, f64>),
}

impl Arg<'_> {
    pub fn shape(&self) -> &[usize] {
        match self {
            Arg::Scalar(_) => &[],
            Arg::Array(a) => a.shape(),
        }
    }
}

/// A scalar or an array argument (not yet checked for finiteness).
pub fn arg<'py>(name: &str, obj: &Bound<'py, PyAny>) -> PyResult<Arg<'py>> {
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(Arg::Scalar(f.value()));
    }
    if obj.is_instance_of::<PyInt>() {
        return Ok(Arg::Scalar(obj.extract::<f64>()?));
    }
    Ok(Arg::Array(array(name, obj)?))
}

/// Element-wise `f` over `N` broadcast arguments, checking every input element is finite.
///
/// Returns a Python float when every argument is a scalar or 0-d, else a float64 array
/// of the broadcast shape. Large inputs are split across threads with the GIL released.
pub fn map_elementwise<'py, const N: usize, F>(
    py: Python<'py>,
    names: [&str; N],
    objs: [&Bound<'py, PyAny>; N],
    f: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn([f64; N]) -> f64 + Sync,
{
    map_elementwise_kernel(py, names, objs, &f, |x: [&[f64]; N], out: &mut [f64]| {
        apply(&x, out, &f)
    })
}

/// `out[j] = f(x[.][j])` over equal-length chunks, returning whether every input was
/// finite (one fused pass; zipped iterators for 1 and 2 inputs, so no bounds checks).
#[inline]
pub fn apply<const N: usize, F>(x: &[&[f64]; N], out: &mut [f64], f: &F) -> bool
where
    F: Fn([f64; N]) -> f64,
{
    let mut ok = true;
    match N {
        1 => {
            for (y, &a) in out.iter_mut().zip(x[0]) {
                ok &= a.is_finite();
                *y = f(std::array::from_fn(|_| a));
            }
        }
        2 => {
            for ((y, &a), &b) in out.iter_mut().zip(x[0]).zip(x[1]) {
                ok &= a.is_finite() & b.is_finite();
                *y = f(std::array::from_fn(|i| if i == 0 { a } else { b }));
            }
        }
        _ => {
            for (j, y) in out.iter_mut().enumerate() {
                let v: [f64; N] = std::array::from_fn(|i| x[i][j]);
                ok &= v.iter().fold(true, |acc, t| acc & t.is_finite());
                *y = f(v);
            }
        }
    }
    ok
}

/// Like [`map_elementwise`], with a batch `kernel(inputs, out) -> all finite` over
/// contiguous chunks (all of `out`'s length) for the array case and `f` for the
/// all-scalar case. The kernel must report whether every input element was finite.
pub fn map_elementwise_kernel<'py, const N: usize, F, K>(
    py: Python<'py>,
    names: [&str; N],
    objs: [&Bound<'py, PyAny>; N],
    f: &F,
    kernel: K,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn([f64; N]) -> f64 + Sync,
    K: Fn([&[f64]; N], &mut [f64]) -> bool + Sync,
{
    let mut args = Vec::with_capacity(N);
    for (name, obj) in names.iter().zip(objs) {
        args.push(arg(name, obj)?);
    }
    if args.iter().all(|a| matches!(a, Arg::Scalar(_))) {
        let mut x = [0.0; N];
        for (i, a) in args.iter().enumerate() {
            if let Arg::Scalar(v) = a {
                x[i] = finite(names[i], *v)?;
            }
        }
        return Ok(PyFloat::new(py, f(x)).into_any());
    }
    let shapes: Vec<&[usize]> = args.iter().map(|a| a.shape()).collect();
    let shape = broadcast_shape(&names, &shapes)?;
    let n: usize = shape.iter().product();
    // C-contiguous float64 arrays of the broadcast shape: the inputs themselves when they
    // already are, else numpy's broadcast copies (C loops, fast for strided views too).
    let mut copies: Vec<Option<PyReadonlyArrayDyn<'py, f64>>> = Vec::with_capacity(N);
    let needs_copy = |a: &Arg<'py>| match a {
        Arg::Scalar(_) => true,
        Arg::Array(arr) => arr.shape() != shape.as_slice() || !arr.as_array().is_standard_layout(),
    };
    if args.iter().any(needs_copy) {
        let np = py.import("numpy")?;
        let shape_t = pyo3::types::PyTuple::new(py, &shape)?;
        for a in &args {
            if !needs_copy(a) {
                copies.push(None);
                continue;
            }
            let c = match a {
                Arg::Scalar(v) => np.call_method1("full", (&shape_t, *v))?,
                Arg::Array(arr) => {
                    let b = np.call_method1("broadcast_to", (arr.as_any(), &shape_t))?;
                    np.call_method1("ascontiguousarray", (b,))?
                }
            };
            let c = c
                .cast_into::<PyArrayDyn<f64>>()
                .map_err(|_| input_err("internal: numpy did not return a float64 array"))?;
            copies.push(Some(
                c.try_readonly().map_err(|e| input_err(format!("{e}")))?,
            ));
        }
    } else {
        copies.resize_with(N, || None);
    }
    let mut slices: [&[f64]; N] = [&[]; N];
    for (i, (a, c)) in args.iter().zip(&copies).enumerate() {
        let arr = match (c, a) {
            (Some(c), _) => c,
            (None, Arg::Array(arr)) => arr,
            (None, Arg::Scalar(_)) => return Err(input_err("internal: scalar not broadcast")),
        };
        slices[i] = arr
            .as_slice()
            .map_err(|e| input_err(format!("`{}`: {e}", names[i])))?;
    }
    let mut out = vec![0.0f64; n];
    let bad = if n >= PARALLEL_MIN {
        py.detach(|| run_chunks(slices, &mut out, &kernel))
    } else {
        run_chunks(slices, &mut out, &kernel)
    };
    if let Some((i, k)) = bad {
        return Err(non_finite_at(names[i], &shape, k, slices[i][k]));
    }
    if shape.is_empty() {
        return Ok(PyFloat::new(py, out[0]).into_any());
    }
    let out = ArrayD::from_shape_vec(IxDyn(&shape), out).expect("shape matches");
    Ok(numpy::PyArray::from_owned_array(py, out).into_any())
}

/// Applies `kernel` to contiguous chunks (one per thread for large inputs); when a chunk
/// had a non-finite input, returns `(input, flat index)` of the first one.
fn run_chunks<const N: usize, K>(
    inputs: [&[f64]; N],
    out: &mut [f64],
    kernel: &K,
) -> Option<(usize, usize)>
where
    K: Fn([&[f64]; N], &mut [f64]) -> bool + Sync,
{
    let n = out.len();
    let run = |start: usize, out: &mut [f64]| -> Option<(usize, usize)> {
        let end = start + out.len();
        let chunk: [&[f64]; N] = std::array::from_fn(|i| &inputs[i][start..end]);
        if kernel(chunk, out) {
            return None;
        }
        let mut bad: Option<(usize, usize)> = None;
        for (i, c) in chunk.iter().enumerate() {
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                if bad.is_none_or(|(_, b)| start + k < b) {
                    bad = Some((i, start + k));
                }
            }
        }
        bad
    };
    let threads = if n >= PARALLEL_MIN {
        std::thread::available_parallelism()
            .map(|p| p.get())
            .unwrap_or(1)
            .clamp(1, 8)
    } else {
        1
    };
    if threads <= 1 {
        return run(0, out);
    }
    let chunk = n.div_ceil(threads);
    std::thread::scope(|s| {
        let handles: Vec<_> = out
            .chunks_mut(chunk)
            .enumerate()
            .map(|(i, c)| {
                let run = &run;
                s.spawn(move || run(i * chunk, c))
            })
            .collect();
        handles
            .into_iter()
            .filter_map(|h| h.join().ok().flatten())
            .min_by_key(|&(_, k)| k)
    })
}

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

/// A single 2-vector if `obj` is a length-2 tuple/list of numbers or a (2,) float64 array.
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
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            let a = t.get_item(0).ok()?.extract::<f64>().ok()?;
            let b = t.get_item(1).ok()?.extract::<f64>().ok()?;
            return Some([a, b]);
        }
        return None;
    }
    if let Ok(l) = obj.cast::<PyList>() {
        if l.len() == 2 {
            let a = l.get_item(0).ok()?.extract::<f64>().ok()?;
            let b = l.get_item(1).ok()?.extract::<f64>().ok()?;
            return Some([a, b]);
        }
    }
    None
}
