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
//!
//! One file per kind of value:
//!
//! * `scalars`: floats and integers (`float`, `finite`, `index_arg`, `count_arg`) and
//!   `type_name` for messages;
//! * `arrays`: float64 arrays in (`array`, `floats`, `points`, `table`, the finiteness
//!   checks) and out (`array_out`);
//! * `pairs`: one 2-vector in (`vec2`, `point`, `pair`, `pair_any`) and out (`vec2_out`,
//!   `point_out`);
//! * `shape`: numpy's broadcasting of shapes and the numpy-style index of an element;
//! * `elementwise`: a scalar function over broadcast float arguments (`map_elementwise`,
//!   `map_elementwise_kernel`, `apply`), large inputs on several threads;
//! * `vec2_batch`: a function of 2-vectors over batches of shape (..., 2) (`map_vec2`).

mod arrays;
mod elementwise;
mod pairs;
mod scalars;
mod shape;
mod vec2_batch;

pub use arrays::{array_out, floats, points, table};
pub use elementwise::{apply, map_elementwise, map_elementwise_kernel};
pub use pairs::{pair, pair_any, point, point_out, vec2, vec2_out};
pub use scalars::{count_arg, finite, float, float_any, index_arg, type_name};
pub use vec2_batch::map_vec2;
