//! numpy's shape rules: broadcasting and the index of an element (for messages).

use pyo3::prelude::*;

use crate::errors::input_value_err;

/// Most elements a broadcast call takes (2^26, about 6.7e7: a 2 x 2 matrix per element
/// is then 2 GiB of output). Larger broadcasts are refused before anything is allocated.
pub const MAX_BROADCAST_ELEMENTS: usize = 1 << 26;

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
                return Err(input_value_err(
                    name,
                    n as f64,
                    format!(
                        "shapes cannot be broadcast together ({}); `{name}` is the first mismatch",
                        all.join(", ")
                    ),
                ));
            }
        }
    }
    let elements = out
        .iter()
        .try_fold(1usize, |acc, &n| acc.checked_mul(n))
        .filter(|&n| n <= MAX_BROADCAST_ELEMENTS);
    if elements.is_none() {
        let total: f64 = out.iter().map(|&n| n as f64).product();
        return Err(input_value_err(
            names.first().copied().unwrap_or("shape"),
            total,
            format!(
                "the broadcast shape {out:?} has {total:e} elements, more than the {MAX_BROADCAST_ELEMENTS} (2^26) one call takes; split the batch"
            ),
        ));
    }
    Ok(out)
}
