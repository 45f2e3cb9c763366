//! Small private numeric helpers shared by the engines.

use num_traits::Float;

/// `f64` -> `T`. Exact or correctly rounded for `f32`/`f64`; a `T` that cannot
/// represent the value gets NaN, which every constructor then rejects as non-finite.
#[inline]
pub(crate) fn cast<T: Float>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

/// `T` -> `f64` for error reports (exact for `f32`/`f64`).
#[inline]
pub(crate) fn to_f64<T: Float>(x: T) -> f64 {
    x.to_f64().unwrap_or(f64::NAN)
}

/// `|x|` without going through `libm` (num-traits' no-std `abs` is an out-of-line call).
#[inline(always)]
pub(crate) fn abs<T: Float>(x: T) -> T {
    if x.is_sign_negative() {
        -x
    } else {
        x
    }
}

/// `(1 - t) a + t b`: exactly `a` at `t = 0` and exactly `b` at `t = 1`, which keeps
/// interpolated outputs exact at the grid's peaks.
#[inline(always)]
pub(crate) fn lerp<T: Float>(a: T, b: T, t: T) -> T {
    (T::one() - t) * a + t * b
}

/// A weight sum counts as "something fired" only if it is a positive *normal*
/// number: below that, numerator and denominator of the weighted average have lost
/// their relative precision and the quotient could leave the consequents' range.
#[inline(always)]
pub(crate) fn fired<T: Float>(weight_sum: T) -> bool {
    weight_sum >= T::min_positive_value()
}

/// `Ok` if `value` is finite, else `NonFinite { param }`.
#[inline]
pub(crate) fn check_finite<T: Float>(
    param: &'static str,
    value: T,
) -> Result<(), crate::FuzzyError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(crate::FuzzyError::NonFinite {
            param,
            value: to_f64(value),
        })
    }
}
