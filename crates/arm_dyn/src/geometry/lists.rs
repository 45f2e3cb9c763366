//! How obstacle data of variable length is held: [`PointList`] (a polygon's vertices, a
//! path's waypoints) and [`TimeList`] (a path's times).
//!
//! With `std` they are vectors (built at run time, read from files). Without it (the
//! firmware: no allocator) they are `'static` slices, e.g. of a `static` array in flash;
//! every query reads them as slices, so the rest of the crate is the same code for both.

use crate::model::state::Point;

/// A list of points (m): `Vec<Point>` with `std`, `&'static [Point]` without.
#[cfg(feature = "std")]
pub type PointList = std::vec::Vec<Point>;
/// A list of points (m): `Vec<Point>` with `std`, `&'static [Point]` without.
#[cfg(not(feature = "std"))]
pub type PointList = &'static [Point];

/// A list of times (s): `Vec<f64>` with `std`, `&'static [f64]` without.
#[cfg(feature = "std")]
pub type TimeList = std::vec::Vec<f64>;
/// A list of times (s): `Vec<f64>` with `std`, `&'static [f64]` without.
#[cfg(not(feature = "std"))]
pub type TimeList = &'static [f64];
