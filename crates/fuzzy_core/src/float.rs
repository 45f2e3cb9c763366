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
) -> Result<(), crate::error::FuzzyError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(crate::error::FuzzyError::NonFinite {
            param,
            value: to_f64(value),
        })
    }
}

/// `1 / width`, rounded up if needed so that `width * inv >= 1` in floating point.
/// Interpolating with `t = min((x - lo) * inv, 1)` then reaches exactly 1 at
/// `x = lo + width` (and beyond) without a separate saturation test. A width so
/// large that `1 / width` is subnormal is stepped up by the smallest subnormal; one
/// below `1 / MAX` gives `inf`.
pub(crate) fn reaching_inverse<T: Float>(width: T) -> T {
    let one = T::one();
    let bump = one + T::epsilon();
    let tiny = T::min_positive_value() * T::epsilon();
    let mut inv = one / width;
    for _ in 0..8 {
        if width * inv >= one {
            break;
        }
        inv = (inv * bump).max(inv + tiny);
    }
    inv
}

/// The largest power of two `s <= max_abs`, or 1 if `max_abs < 2`. Dividing the
/// consequents by it is exact (barring subnormal results) and brings them into
/// `(-2, 2)`, so weighted sums of up to millions of terms cannot overflow even
/// when the consequents are near `MAX`.
pub(crate) fn pow2_scale<T: Float>(max_abs: T) -> T {
    let mut s = T::one();
    while s + s <= max_abs {
        s = s + s;
    }
    s
}

/// `y` clamped to `[lo, hi]` (selects; `y` is never NaN here).
#[inline(always)]
pub(crate) fn clamp<T: Float>(y: T, lo: T, hi: T) -> T {
    let y = if y < lo { lo } else { y };
    if y > hi {
        hi
    } else {
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reaching_inverse_reaches_one() {
        for w in [3.0, 49.0, 0.05, 0.1, 1e-300, 1e300, f64::MAX, 0.15 - 0.05] {
            let inv = reaching_inverse(w);
            assert!(w * inv >= 1.0, "{w}");
            assert!((w * inv - 1.0) <= 4.0 * f64::EPSILON, "{w}");
        }
        for w in [3.0f32, 49.0, 0.05, f32::MAX, 1e-30] {
            assert!(w * reaching_inverse(w) >= 1.0, "{w}");
        }
        assert_eq!(reaching_inverse(1e-320), f64::INFINITY);
    }

    #[test]
    fn pow2_scale_brackets_the_magnitude() {
        assert_eq!(pow2_scale(0.5), 1.0);
        assert_eq!(pow2_scale(1.99), 1.0);
        assert_eq!(pow2_scale(2.0), 2.0);
        assert_eq!(pow2_scale(1000.0), 512.0);
        assert_eq!(pow2_scale(f64::MAX), 2f64.powi(1023));
        assert_eq!(pow2_scale(f32::MAX), 2f32.powi(127));
    }
}
