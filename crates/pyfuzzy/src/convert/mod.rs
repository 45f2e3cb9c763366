//! Conversions between Python objects / numpy arrays and the Rust types, with the input
//! checks every boundary needs (finite values, shapes, dtypes). No domain logic.
//!
//! Rules, the same for every function of the module:
//! * a scalar argument accepts a Python `float` or `int` and numpy real scalars; `bool`
//!   (Python's or numpy's) is not a number (`InputTypeError`), an `int` beyond the float
//!   range is an `InputError` (value +-inf);
//! * an array argument accepts a numpy array of any layout (non-contiguous and broadcast
//!   views included) whose dtype converts to float64 safely in numpy's sense
//!   (`numpy.can_cast(dtype, float64, "safe")`: int8..int64, uint8..uint64, float16,
//!   float32, float64), and lists/tuples whose numpy dtype is one of those. Refused with
//!   an `InputTypeError` naming the argument and the dtype: bool, complex, object (after
//!   numpy's float64 conversion fails), strings, bytes, datetimes, timedeltas, structured
//!   dtypes and float128/longdouble (not safe to float64). int64 values beyond 2^53 round
//!   to the nearest float64, as numpy's own cast does;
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
pub use scalars::{count_arg, finite, float, float_any, index_arg, real, type_name};
pub use vec2_batch::map_vec2;
