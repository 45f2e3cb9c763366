//! Code export of the general [`Engine`](crate::engine::Engine) (feature `alloc`):
//! straight-line code with the engine's constants folded in.
//!
//! * [`to_rust`]: a self-contained `no_std`, no-heap Rust module with
//!   `pub fn evaluate(x: [F; N]) -> [F; M]`; it carries copies of
//!   [`engine::kernels`](crate::engine::kernels) and [`engine::math`](crate::engine::math),
//!   so for `f64` it is bit-identical to [`Engine::evaluate`](crate::engine::Engine::evaluate)
//!   (same operations in the same order, Rust never fuses them). With `f32` the
//!   arithmetic is `f32` and `exp`/`cos`/`pow`/`sqrt` run in `f64`, rounded once.
//! * [`to_c`]: C99 header and source with `void <name>_evaluate(const double x[N],
//!   double y[M])`; the same formulas over `<math.h>`'s `exp`, `cos`, `pow`, `sqrt`, so
//!   the results differ from the engine only by those functions' last-bit differences
//!   (the tests bound the difference by 1e-12).
//!
//! `plan` writes the body shared by both languages.

mod c;
mod plan;
mod rust;

pub use c::to_c;
pub use rust::{to_rust, FloatType};
