//! Small planar helpers shared by the distance queries, the sensing and the controllers:
//! the 2-D cross product and NaN-unaware `min`, `max`, `clamp` of finite numbers (one
//! instruction each, on the hot paths).

use crate::model::state::Vec2;

/// The 2-D cross product `u.x v.y - u.y v.x` (the z of the 3-D cross product): > 0 when
/// `v` points to the left of `u` (counter-clockwise from it).
#[inline(always)]
pub(crate) fn cross(u: Vec2, v: Vec2) -> f64 {
    u.x * v.y - u.y * v.x
}

/// `min` of two finite numbers, without `f64::min`'s NaN handling (one `minsd`).
#[inline(always)]
pub(crate) fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `max` of two finite numbers, without `f64::max`'s NaN handling (one `maxsd`).
#[inline(always)]
pub(crate) fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// `x` clamped to `[lo, hi]` (`lo <= hi`), without `f64::clamp`'s range assertion; a NaN
/// `x` gives `lo`.
#[inline(always)]
pub(crate) fn fclamp(x: f64, lo: f64, hi: f64) -> f64 {
    fmin(fmax(x, lo), hi)
}

/// `f64::clamp(x, lo, hi)` for `lo <= hi`, the same value for every `x` (NaN stays NaN),
/// without its `lo <= hi` assertion: that assertion's panic message formats floats, and in
/// a firmware (crates/arm_firmware) it links `core`'s float printing, 25 KiB of flash.
/// Callers pass validated bounds (torque limits, rate limits > 0).
#[inline(always)]
pub(crate) fn clamp_checked_bounds(x: f64, lo: f64, hi: f64) -> f64 {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}
