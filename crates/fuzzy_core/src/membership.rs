//! Membership functions: the fuzzy sets of one input.
//!
//! A [`Membership`] maps a crisp input `x` (in the input's own unit, e.g. rad for a
//! joint error or m for a distance) to a degree of membership in `[0, 1]`.
//!
//! # Conventions
//!
//! * Every shape is piecewise linear except [`Membership::Gaussian`]. Linear edges
//!   are evaluated with one division, `(x - a) / (b - a)`, so a set is *exactly* 1 at
//!   its peak and exactly 0 at the feet of its edges; neighbouring triangles that
//!   share feet and peaks sum to 1 up to rounding.
//! * **Vertical edges.** A triangle with `a == b` or `b == c`, a trapezoid with
//!   `a == b` or `c == d`, or a shoulder with `a == b` has a vertical edge. The edge
//!   point itself belongs to the set (membership 1 there) ...
//! * **... except at zero: the signed zero rule.** A vertical edge at `0` treats
//!   `-0.0` as the left limit `0-` and `+0.0` as the right limit `0+`. A set that
//!   lies *left* of a vertical edge at 0 (e.g. `triangle(-Dm, 0, 0)`, the paper's
//!   CL) has membership 1 at `-0.0` and 0 at `+0.0`; a set lying *right* of it
//!   (`triangle(0, 0, Dm)`, CR) has 1 at `+0.0` and 0 at `-0.0`. This is how a signed
//!   input like the paper's obstacle distance `d = side * clearance` keeps its side
//!   at zero clearance. The sign is read with `is_sign_negative()`; sets without a
//!   vertical edge at 0 (including a singleton at 0) ignore the sign of zero.
//! * **NaN input** gives membership 0 for every shape (so no rule fires and the
//!   engine's fallback applies). `+-inf` gives 1 for a shoulder on that side and 0
//!   for every bounded shape and the Gaussian.
//! * **Cost.** One `match`, at most three comparisons and one division (one `exp`
//!   for the Gaussian). No allocation.
//!
//! # Validity
//!
//! The constructors ([`Membership::triangle`], ...) validate their parameters. The
//! variants are public for matching and introspection; an engine built from
//! hand-written variants re-validates them with [`Membership::validate`].

use crate::error::FuzzyError;
use crate::float::{check_finite, to_f64};
use num_traits::Float;

/// A membership function (fuzzy set) over one real input.
///
/// All parameters are in the unit of the input. See the [module docs](self) for
/// the vertical-edge and signed-zero conventions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Membership<T> {
    /// Triangle with feet `a`, `c` and peak `b`, `a <= b <= c`, `a < c`:
    /// `mu = (x - a)/(b - a)` on `(a, b)`, `1` at `b`, `(c - x)/(c - b)` on `(b, c)`,
    /// `0` elsewhere. `a == b` or `b == c` gives a right-angled (one-sided) triangle.
    Triangle {
        /// Left foot.
        a: T,
        /// Peak.
        b: T,
        /// Right foot.
        c: T,
    },
    /// Trapezoid: rises on `(a, b)`, is 1 on `[b, c]`, falls on `(c, d)`;
    /// `a <= b <= c <= d`, `a < d`.
    Trapezoid {
        /// Left foot.
        a: T,
        /// Left end of the plateau.
        b: T,
        /// Right end of the plateau.
        c: T,
        /// Right foot.
        d: T,
    },
    /// Left shoulder: `1` for `x <= a`, `(b - x)/(b - a)` on `(a, b)`, `0` for
    /// `x >= b`; `a <= b` (`a == b`: a vertical edge, the set lies left of it).
    /// Saturates to 1 towards `-inf`.
    LeftShoulder {
        /// End of the plateau.
        a: T,
        /// Foot.
        b: T,
    },
    /// Right shoulder: `0` for `x <= a`, `(x - a)/(b - a)` on `(a, b)`, `1` for
    /// `x >= b`; `a <= b` (`a == b`: a vertical edge, the set lies right of it).
    /// Saturates to 1 towards `+inf`.
    RightShoulder {
        /// Foot.
        a: T,
        /// Start of the plateau.
        b: T,
    },
    /// Crisp singleton: `1` iff `input == x` (`-0.0 == 0.0`), else `0`.
    Singleton {
        /// The point.
        x: T,
    },
    /// Gaussian `exp(-((x - mean)/sigma)^2 / 2)`, `sigma > 0`. Never exactly 0 for
    /// finite inputs near the mean; underflows to 0 far out.
    Gaussian {
        /// Centre.
        mean: T,
        /// Standard deviation, `> 0`.
        sigma: T,
    },
}

impl<T: Float> Membership<T> {
    /// Triangle `(a, b, c)`; see [`Membership::Triangle`].
    ///
    /// # Errors
    /// `NonFinite` (param `"a"`, `"b"`, `"c"`, or `"c - a"` if the width overflows),
    /// `Unordered { param: "b", bound_param: "a" }` if `b < a`,
    /// `Unordered { param: "c", bound_param: "b" }` if `c < b`,
    /// `ZeroWidth { param: "c" }` if `a == c`.
    pub fn triangle(a: T, b: T, c: T) -> Result<Self, FuzzyError> {
        let m = Membership::Triangle { a, b, c };
        m.validate()?;
        Ok(m)
    }

    /// Trapezoid `(a, b, c, d)`; see [`Membership::Trapezoid`].
    ///
    /// # Errors
    /// `NonFinite` (`"a"` .. `"d"`, `"d - a"`), `Unordered` naming `"b"`, `"c"` or
    /// `"d"` when it is below its predecessor, `ZeroWidth { param: "d" }` if `a == d`.
    pub fn trapezoid(a: T, b: T, c: T, d: T) -> Result<Self, FuzzyError> {
        let m = Membership::Trapezoid { a, b, c, d };
        m.validate()?;
        Ok(m)
    }

    /// Left shoulder: 1 up to `a`, 0 from `b` on; see [`Membership::LeftShoulder`].
    ///
    /// # Errors
    /// `NonFinite` (`"a"`, `"b"`, `"b - a"`), `Unordered { param: "b", bound_param: "a" }`.
    pub fn left_shoulder(a: T, b: T) -> Result<Self, FuzzyError> {
        let m = Membership::LeftShoulder { a, b };
        m.validate()?;
        Ok(m)
    }

    /// Right shoulder: 0 up to `a`, 1 from `b` on; see [`Membership::RightShoulder`].
    ///
    /// # Errors
    /// `NonFinite` (`"a"`, `"b"`, `"b - a"`), `Unordered { param: "b", bound_param: "a" }`.
    pub fn right_shoulder(a: T, b: T) -> Result<Self, FuzzyError> {
        let m = Membership::RightShoulder { a, b };
        m.validate()?;
        Ok(m)
    }

    /// Singleton at `x`.
    ///
    /// # Errors
    /// `NonFinite { param: "x" }`.
    pub fn singleton(x: T) -> Result<Self, FuzzyError> {
        let m = Membership::Singleton { x };
        m.validate()?;
        Ok(m)
    }

    /// Gaussian with the given mean and standard deviation.
    ///
    /// # Errors
    /// `NonFinite` (`"mean"`, `"sigma"`), `NotPositive { param: "sigma" }`.
    pub fn gaussian(mean: T, sigma: T) -> Result<Self, FuzzyError> {
        let m = Membership::Gaussian { mean, sigma };
        m.validate()?;
        Ok(m)
    }

    /// Checks the invariants the constructors enforce (all engines call this on
    /// the sets they are given, so hand-built variants are checked too).
    ///
    /// # Errors
    /// As documented on the constructor of the same shape.
    pub fn validate(&self) -> Result<(), FuzzyError> {
        match *self {
            Membership::Triangle { a, b, c } => {
                check_finite("a", a)?;
                check_finite("b", b)?;
                check_finite("c", c)?;
                ordered("b", b, "a", a)?;
                ordered("c", c, "b", b)?;
                nonzero_width("c", c, a)?;
                check_finite("c - a", c - a)
            }
            Membership::Trapezoid { a, b, c, d } => {
                check_finite("a", a)?;
                check_finite("b", b)?;
                check_finite("c", c)?;
                check_finite("d", d)?;
                ordered("b", b, "a", a)?;
                ordered("c", c, "b", b)?;
                ordered("d", d, "c", c)?;
                nonzero_width("d", d, a)?;
                check_finite("d - a", d - a)
            }
            Membership::LeftShoulder { a, b } | Membership::RightShoulder { a, b } => {
                check_finite("a", a)?;
                check_finite("b", b)?;
                ordered("b", b, "a", a)?;
                check_finite("b - a", b - a)
            }
            Membership::Singleton { x } => check_finite("x", x),
            Membership::Gaussian { mean, sigma } => {
                check_finite("mean", mean)?;
                check_finite("sigma", sigma)?;
                if sigma > T::zero() {
                    Ok(())
                } else {
                    Err(FuzzyError::NotPositive {
                        param: "sigma",
                        value: to_f64(sigma),
                    })
                }
            }
        }
    }

    /// Degree of membership of `x`, in `[0, 1]`; 0 for NaN.
    ///
    /// See the [module docs](self) for vertical edges and the signed zero rule.
    ///
    /// Implementation: the piecewise-linear shapes pick the active edge with
    /// selects instead of branches (inputs are data, branches on them mispredict),
    /// divide once, `(x - foot) / (peak - foot)`, and clamp to `[0, 1]` (which maps
    /// NaN, the outside of the support and the `-inf` of a vertical edge to 0); the
    /// peak or plateau itself is selected as exactly 1, or 0 where the signed zero
    /// rule excludes it.
    #[inline(always)]
    pub fn eval(&self, x: T) -> T {
        let zero = T::zero();
        let one = T::one();
        match *self {
            Membership::Triangle { a, b, c } => {
                let left = x <= b;
                let num = if left { x - a } else { c - x };
                let den = if left { b - a } else { c - b };
                let ramp = clamp01(num / den);
                let at_zero_edge = b == zero
                    && ((a == b && x.is_sign_negative()) || (b == c && !x.is_sign_negative()));
                let peak = if at_zero_edge { zero } else { one };
                if x == b {
                    peak
                } else {
                    ramp
                }
            }
            Membership::Trapezoid { a, b, c, d } => {
                let left = x < b;
                let top = x <= c;
                let num = if left {
                    x - a
                } else if top {
                    one
                } else {
                    d - x
                };
                let den = if left {
                    b - a
                } else if top {
                    one
                } else {
                    d - c
                };
                let m = clamp01(num / den);
                // On the plateau (x in [b, c]) only a vertical edge at 0 can exclude x.
                let excluded = x == zero
                    && ((a == b && b == zero && x.is_sign_negative())
                        || (c == d && c == zero && !x.is_sign_negative()));
                if excluded {
                    zero
                } else {
                    m
                }
            }
            Membership::LeftShoulder { a, b } => {
                let plateau = x <= a;
                let num = if plateau { one } else { b - x };
                let den = if plateau { one } else { b - a };
                let m = clamp01(num / den);
                // A vertical edge at 0: +0.0 is right of it, outside.
                let excluded = a == b && a == zero && x == zero && !x.is_sign_negative();
                if excluded {
                    zero
                } else {
                    m
                }
            }
            Membership::RightShoulder { a, b } => {
                let plateau = x >= b;
                let num = if plateau { one } else { x - a };
                let den = if plateau { one } else { b - a };
                let m = clamp01(num / den);
                // A vertical edge at 0: -0.0 is left of it, outside.
                let excluded = a == b && b == zero && x == zero && x.is_sign_negative();
                if excluded {
                    zero
                } else {
                    m
                }
            }
            Membership::Singleton { x: p } => {
                if x == p {
                    one
                } else {
                    zero
                }
            }
            Membership::Gaussian { mean, sigma } => gaussian(x, mean, sigma),
        }
    }

    /// Closed interval outside of which the membership is 0 (`+-inf` for the
    /// unbounded sides of shoulders and the Gaussian).
    pub fn support(&self) -> (T, T) {
        match *self {
            Membership::Triangle { a, c, .. } => (a, c),
            Membership::Trapezoid { a, d, .. } => (a, d),
            Membership::LeftShoulder { b, .. } => (T::neg_infinity(), b),
            Membership::RightShoulder { a, .. } => (a, T::infinity()),
            Membership::Singleton { x } => (x, x),
            Membership::Gaussian { .. } => (T::neg_infinity(), T::infinity()),
        }
    }
}

/// `x` clamped to `[0, 1]`; NaN gives 0 (`max` returns its non-NaN operand).
#[inline(always)]
fn clamp01<T: Float>(x: T) -> T {
    x.max(T::zero()).min(T::one())
}

/// `exp(-((x - mean)/sigma)^2 / 2)`, 0 for NaN.
#[inline]
fn gaussian<T: Float>(x: T, mean: T, sigma: T) -> T {
    if x.is_nan() {
        return T::zero();
    }
    let z = (x - mean) / sigma;
    let half = T::one() / (T::one() + T::one());
    (-(z * z) * half).exp()
}

/// `value >= bound`, else `Unordered`.
fn ordered<T: Float>(
    param: &'static str,
    value: T,
    bound_param: &'static str,
    bound: T,
) -> Result<(), FuzzyError> {
    if value >= bound {
        Ok(())
    } else {
        Err(FuzzyError::Unordered {
            param,
            value: to_f64(value),
            bound_param,
            bound: to_f64(bound),
        })
    }
}

/// `last > first`, else `ZeroWidth { param }` (called after ordering succeeded).
fn nonzero_width<T: Float>(param: &'static str, last: T, first: T) -> Result<(), FuzzyError> {
    if last > first {
        Ok(())
    } else {
        Err(FuzzyError::ZeroWidth {
            param,
            value: to_f64(last),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_edges_are_exact() {
        let t = Membership::triangle(-1.0, 0.5, 2.0).unwrap();
        assert_eq!(t.eval(-1.0), 0.0);
        assert_eq!(t.eval(0.5), 1.0);
        assert_eq!(t.eval(2.0), 0.0);
        assert_eq!(t.eval(-0.25), 0.5);
        assert_eq!(t.eval(1.25), 0.5);
        assert_eq!(t.eval(f64::NAN), 0.0);
    }

    #[test]
    fn clamp01_maps_nan_and_infinities() {
        assert_eq!(clamp01(f64::NAN), 0.0);
        assert_eq!(clamp01(f64::NEG_INFINITY), 0.0);
        assert_eq!(clamp01(f64::INFINITY), 1.0);
        assert_eq!(clamp01(0.25), 0.25);
    }
}
