//! The scalar formulas of the general engine: fuzzylite 8's membership functions, hedges,
//! T-norms and S-norms, written exactly as pyfuzzylite 8 computes them (same operations in
//! the same order, numpy's NaN rules: `np.minimum`/`np.maximum` propagate NaN, a NaN
//! comparison is false, a NaN input gives a NaN membership).
//!
//! The engine calls these functions, and code export (`crate::codegen`) copies this file
//! verbatim next to [`super::math`] into every exported module, which is what makes the
//! exported f64 code bit-identical to the engine. For an `f32` export the line
//! `pub type F = f64;` is rewritten to `f32` (the transcendental functions then still
//! run in f64 and round once).
//!
//! This file must stay self-contained: only `core` and `super::math`.
#![allow(clippy::unnecessary_cast, clippy::too_many_arguments, missing_docs)]

use super::math;

/// The float type of the formulas.
pub type F = f64;

const INF: F = F::INFINITY;
const NAN: F = F::NAN;

#[inline(always)]
fn exp(x: F) -> F {
    math::exp(x as f64) as F
}
#[inline(always)]
fn cos(x: F) -> F {
    math::cos(x as f64) as F
}
#[inline(always)]
fn powf(x: F, y: F) -> F {
    math::pow(x as f64, y as f64) as F
}
#[inline(always)]
fn sqrt(x: F) -> F {
    math::sqrt(x as f64) as F
}
#[inline(always)]
pub fn abs(x: F) -> F {
    if x.is_sign_negative() {
        -x
    } else {
        x
    }
}
/// `np.minimum`: NaN if either is NaN.
#[inline(always)]
pub fn nmin(a: F, b: F) -> F {
    if a.is_nan() || b.is_nan() {
        NAN
    } else if a < b {
        a
    } else {
        b
    }
}
/// `np.maximum`: NaN if either is NaN.
#[inline(always)]
pub fn nmax(a: F, b: F) -> F {
    if a.is_nan() || b.is_nan() {
        NAN
    } else if a > b {
        a
    } else {
        b
    }
}
/// `np.clip(x, lo, hi)` = `min(max(x, lo), hi)` for non-NaN bounds: NaN stays NaN (it
/// fails both comparisons), and `lo > hi` gives `hi` as numpy does.
#[inline(always)]
pub fn clip(x: F, lo: F, hi: F) -> F {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}
/// `h * where(isnan(x), nan, 1) * y` for the common case.
#[inline(always)]
fn scaled(x: F, h: F, y: F) -> F {
    if x.is_nan() {
        NAN
    } else {
        h * y
    }
}

// ---- membership functions (fuzzylite 8 parameter order, height last) ----

pub fn triangle(x: F, a: F, b: F, c: F, h: F) -> F {
    // fuzzylite's nested `where`, with both slopes computed first so that the choice
    // compiles to selects: below `b` the rising slope, above it the falling one, 1 at
    // `b` (and on the flat side of an infinite vertex), 0 outside `[a, c]`. A NaN `x`
    // fails every comparison and lands on `(c - x) / (c - b)`, which is NaN, as in
    // fuzzylite; so does `h * y`.
    let rise = (x - a) / (b - a);
    let fall = (c - x) / (c - b);
    let slope = if x < b { rise } else { fall };
    let one = x == b || (a == -INF && x < b) || (c == INF && x > b);
    let y = if one { 1.0 } else { slope };
    let y = if x < a || x > c { 0.0 } else { y };
    h * y
}

pub fn trapezoid(x: F, a: F, b: F, c: F, d: F, h: F) -> F {
    // As `triangle`: a NaN `x` lands on the falling slope (NaN); between `b` and `c` the
    // top (1), where the slope chosen would be the falling one and is overridden.
    let rise = (x - a) / (b - a);
    let fall = (d - x) / (d - c);
    let slope = if x < b { rise } else { fall };
    let one = (b <= x && x <= c) || (a == -INF && x < b) || (d == INF && x > c);
    let y = if one { 1.0 } else { slope };
    let y = if x < a || x > d { 0.0 } else { y };
    h * y
}

pub fn rectangle(x: F, start: F, end: F, h: F) -> F {
    let s = if start < end { start } else { end };
    let e = if start > end { start } else { end };
    scaled(x, h, if s <= x && x <= e { 1.0 } else { 0.0 })
}

pub fn ramp(x: F, s: F, e: F, h: F) -> F {
    let increasing = s < e;
    let decreasing = s > e;
    if x.is_nan() || increasing == decreasing {
        return NAN;
    }
    let y = if increasing && e > x && x > s {
        (x - s) / (e - s)
    } else if decreasing && e < x && x < s {
        (s - x) / (s - e)
    } else if (increasing && x >= e) || (decreasing && x <= e) {
        1.0
    } else {
        0.0
    };
    h * y
}

pub fn gaussian(x: F, mean: F, sd: F, h: F) -> F {
    let d = x - mean;
    scaled(x, h, exp(-(d * d) / (2.0 * (sd * sd))))
}

pub fn gaussian_product(x: F, ma: F, sa: F, mb: F, sb: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    let a = if x < ma {
        gaussian(x, ma, sa, 1.0)
    } else {
        1.0
    };
    let b = if x > mb {
        gaussian(x, mb, sb, 1.0)
    } else {
        1.0
    };
    h * a * b
}

pub fn bell(x: F, center: F, width: F, slope: F, h: F) -> F {
    scaled(
        x,
        h,
        1.0 / (1.0 + powf(abs((x - center) / width), 2.0 * slope)),
    )
}

pub fn sigmoid(x: F, inflection: F, slope: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    h / (1.0 + exp(-slope * (x - inflection)))
}

pub fn sigmoid_difference(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = sigmoid(x, left, rising, 1.0);
    let b = sigmoid(x, right, falling, 1.0);
    scaled(x, h, abs(a - b))
}

pub fn sigmoid_product(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = sigmoid(x, left, rising, 1.0);
    let b = sigmoid(x, right, falling, 1.0);
    scaled(x, h, a * b)
}

fn s_curve(x: F, s: F, e: F) -> F {
    if x <= s {
        0.0
    } else if x <= 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        1.0 - 2.0 * (t * t)
    } else {
        1.0
    }
}

fn z_curve(x: F, s: F, e: F) -> F {
    if x <= s {
        1.0
    } else if x < 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        1.0 - 2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        2.0 * (t * t)
    } else {
        0.0
    }
}

pub fn s_shape(x: F, start: F, end: F, h: F) -> F {
    scaled(x, h, s_curve(x, start, end))
}

pub fn z_shape(x: F, start: F, end: F, h: F) -> F {
    scaled(x, h, z_curve(x, start, end))
}

pub fn pi_shape(x: F, bl: F, tl: F, tr: F, br: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    h * s_curve(x, bl, tl) * z_curve(x, tr, br)
}

pub fn cosine(x: F, center: F, width: F, h: F) -> F {
    let within = x >= center - 0.5 * width && x <= center + 0.5 * width;
    let y = if x.is_finite() && within {
        0.5 * (1.0 + cos(2.0 / width * core::f64::consts::PI as F * (x - center)))
    } else {
        0.0
    };
    scaled(x, h, y)
}

pub fn spike(x: F, center: F, width: F, h: F) -> F {
    scaled(x, h, exp(-abs(10.0 / width * (x - center))))
}

pub fn concave(x: F, i: F, e: F, h: F) -> F {
    let y = if i <= e && x < e {
        (e - i) / (2.0 * e - i - x)
    } else if i >= e && x > e {
        (i - e) / (i - 2.0 * e + x)
    } else {
        1.0
    };
    scaled(x, h, y)
}

pub fn binary(x: F, start: F, direction: F, h: F) -> F {
    let right = direction > start && x >= start;
    let left = direction < start && x <= start;
    scaled(x, h, if right || left { 1.0 } else { 0.0 })
}

// ---- hedges ----

pub fn very(x: F) -> F {
    x * x
}
pub fn somewhat(x: F) -> F {
    sqrt(x)
}
pub fn extremely(x: F) -> F {
    if x <= 0.5 {
        2.0 * (x * x)
    } else {
        let t = 1.0 - x;
        1.0 - 2.0 * (t * t)
    }
}
pub fn seldom(x: F) -> F {
    if x <= 0.5 {
        sqrt(0.5 * x)
    } else {
        1.0 - sqrt(0.5 * (1.0 - x))
    }
}
pub fn not(x: F) -> F {
    1.0 - x
}

// ---- T-norms ----

pub fn minimum(a: F, b: F) -> F {
    nmin(a, b)
}
pub fn algebraic_product(a: F, b: F) -> F {
    a * b
}
pub fn bounded_difference(a: F, b: F) -> F {
    nmax(0.0, a + b - 1.0)
}
pub fn drastic_product(a: F, b: F) -> F {
    if nmax(a, b) == 1.0 {
        nmin(a, b)
    } else {
        0.0
    }
}
pub fn einstein_product(a: F, b: F) -> F {
    (a * b) / (2.0 - (a + b - a * b))
}
pub fn hamacher_product(a: F, b: F) -> F {
    if a + b != 0.0 {
        (a * b) / (a + b - a * b)
    } else {
        0.0
    }
}
pub fn nilpotent_minimum(a: F, b: F) -> F {
    if a + b > 1.0 {
        nmin(a, b)
    } else {
        0.0
    }
}

// ---- S-norms ----

pub fn maximum(a: F, b: F) -> F {
    nmax(a, b)
}
pub fn algebraic_sum(a: F, b: F) -> F {
    a + b - (a * b)
}
pub fn bounded_sum(a: F, b: F) -> F {
    nmin(1.0, a + b)
}
pub fn drastic_sum(a: F, b: F) -> F {
    if nmin(a, b) == 0.0 {
        nmax(a, b)
    } else {
        1.0
    }
}
pub fn einstein_sum(a: F, b: F) -> F {
    (a + b) / (1.0 + a * b)
}
pub fn hamacher_sum(a: F, b: F) -> F {
    if a * b != 1.0 {
        (a + b - 2.0 * a * b) / (1.0 - a * b)
    } else {
        1.0
    }
}
pub fn nilpotent_maximum(a: F, b: F) -> F {
    if a + b < 1.0 {
        nmax(a, b)
    } else {
        1.0
    }
}
pub fn normalized_sum(a: F, b: F) -> F {
    (a + b) / nmax(1.0, a + b)
}
pub fn unbounded_sum(a: F, b: F) -> F {
    a + b
}

// ---- activations and defuzzification (fuzzylite's WeightedAverage / WeightedSum) ----

/// fuzzylite's `Activated.degree` setter, `np.nan_to_num(w, nan=0, neginf=0, posinf=1)`:
/// applied to every activation and to every aggregated degree, so that a NaN (a NaN input,
/// a degenerate term) activates nothing instead of poisoning the output.
#[inline(always)]
pub fn activation(w: F) -> F {
    if w.is_nan() || w == -INF {
        0.0
    } else if w == INF {
        1.0
    } else {
        w
    }
}

/// `weighted_sum / weights`: NaN when nothing was activated or all weights are zero.
pub fn weighted_average(weighted_sum: F, weights: F) -> F {
    weighted_sum / weights
}
/// fuzzylite's `(weighted_sum / weights) * weights`: NaN (not 0) when all weights are zero.
pub fn weighted_sum(weighted_sum: F, weights: F) -> F {
    (weighted_sum / weights) * weights
}
