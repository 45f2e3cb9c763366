//! A scalar function over `N` broadcast float arguments (floats or float64 arrays),
//! every input element checked finite; large inputs split across threads with the GIL
//! released.

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::prelude::*;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt};

use super::arrays::{array, non_finite_at};
use super::scalars::{finite, float_any, is_bool};
use super::shape::broadcast_shape;
use crate::errors::input_err;

/// Arrays at least this long are evaluated on several threads with the GIL released.
pub const PARALLEL_MIN: usize = 1 << 16;

/// An argument of an element-wise function: a scalar or an array.
pub enum Arg<'py> {
    /// A Python float or int.
    Scalar(f64),
    /// A real array, as float64.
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
    if obj.is_instance_of::<PyInt>() || is_bool(obj) {
        // bool refused, an int beyond the float range an InputError (float_any).
        return Ok(Arg::Scalar(float_any(name, obj)?));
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
