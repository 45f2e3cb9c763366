//! [`Kernel`]: a membership function compiled for the engines' inner loops.
//!
//! [`Membership::eval`] divides, `(x - a) / (b - a)`, and its shape `match` and
//! edge tests branch on the input. The engines evaluate every set of an input on
//! every call, with inputs that are data, so they use this branch-free, division-free
//! form instead:
//!
//! ```text
//! rise = (x - lo) * s_lo,  fall = (hi - x) * s_hi,  mu = clamp01(min(rise, fall))
//! mu = 1 on the plateau [top_lo, top_hi] (0 where the signed zero rule excludes x)
//! ```
//!
//! with `s = 1 / width` rounded up where needed so that `width * s >= 1`: then a
//! peak or plateau gives `min(rise, fall) >= 1`, exactly 1 after clamping, and a
//! foot exactly 0. A missing side (shoulders) is `lo = -inf, s_lo = 1` (rise =
//! +inf). Only *special* kernels, with a vertical side (`s = +inf`, so `0 * inf` at
//! the edge point) or a singleton, test the plateau explicitly and apply the signed
//! zero rule; the engines branch on that per-set constant, which predicts perfectly.
//!
//! The engines hand kernels [`prepared`](prepare) inputs: NaN is caught once per
//! evaluation (no rule fires) and `+-inf` is clamped to `+-MAX`, so `rise`/`fall`
//! never see `inf - inf`.
//!
//! Agreement with [`Membership::eval`]: identical at plateaus, feet, vertical edges
//! (signed zero included), outside the support and for NaN/inf; on the edges within
//! a few ulp (multiplication by a rounded reciprocal instead of a division). An
//! edge narrower than `1 / MAX` (about `5.6e-309` in `f64`) has an infinite
//! reciprocal and is treated as vertical at the plateau (its ramp, one subnormal
//! step wide, is dropped). Gaussians divide by `sigma` (any positive `sigma`).

use crate::float::reaching_inverse;
use crate::membership::Membership;
use num_traits::Float;

/// A compiled [`Membership`] (private to the engines).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Kernel<T> {
    lo: T,
    s_lo: T,
    hi: T,
    s_hi: T,
    top_lo: T,
    top_hi: T,
    /// Membership at `[+0.0, -0.0]` when 0 lies on the plateau: 0 where the
    /// signed zero rule excludes that zero (a vertical edge at 0), else 1.
    at_zero: [T; 2],
    /// A vertical side or a singleton: test the plateau explicitly.
    special: bool,
    /// Gaussian: `lo` = mean, `s_lo` = sigma.
    gaussian: bool,
}

/// An input as the kernels expect it: `None` for NaN, else clamped to
/// `[-MAX, MAX]` (every set's parameters are finite, so no membership changes).
#[inline(always)]
pub(crate) fn prepare<T: Float>(x: T) -> Option<T> {
    if x.is_nan() {
        None
    } else {
        let max = T::max_value();
        let x = if x > max { max } else { x };
        Some(if x < -max { -max } else { x })
    }
}

/// Reciprocal of an edge's width; `+inf` for a vertical edge.
fn slope<T: Float>(width: T) -> T {
    if width > T::zero() {
        reaching_inverse(width)
    } else {
        T::infinity()
    }
}

impl<T: Float> Kernel<T> {
    /// Compiles a (valid) membership function.
    pub(crate) fn new(m: &Membership<T>) -> Self {
        let zero = T::zero();
        let inf = T::infinity();
        let one = T::one();
        // (lo, top_lo, top_hi, hi); shoulders have an infinite foot.
        let (lo, top_lo, top_hi, hi) = match *m {
            Membership::Triangle { a, b, c } => (a, b, b, c),
            Membership::Trapezoid { a, b, c, d } => (a, b, c, d),
            Membership::LeftShoulder { a, b } => (-inf, -inf, a, b),
            Membership::RightShoulder { a, b } => (a, b, inf, inf),
            Membership::Singleton { x } => (x, x, x, x),
            Membership::Gaussian { mean, sigma } => {
                // sigma itself, not 1 / sigma: that is inf for a subnormal sigma.
                return Kernel {
                    lo: mean,
                    s_lo: sigma,
                    hi: zero,
                    s_hi: zero,
                    top_lo: zero,
                    top_hi: zero,
                    at_zero: [one, one],
                    special: false,
                    gaussian: true,
                };
            }
        };
        let singleton = matches!(m, Membership::Singleton { .. });
        // A vertical rising edge at 0 excludes -0.0, a vertical falling one +0.0
        // (decided on the parameters as given).
        let excl_neg = !singleton && lo == top_lo && top_lo == zero;
        let excl_pos = !singleton && hi == top_hi && top_hi == zero;
        // An edge too narrow for a finite reciprocal (< 1 / MAX) becomes vertical at
        // the plateau: with its foot kept, `(foot - foot) * inf` would be NaN there.
        let (lo, s_lo) = if lo == -inf {
            (-inf, one)
        } else {
            let s = slope(top_lo - lo);
            (if s == inf { top_lo } else { lo }, s)
        };
        let (hi, s_hi) = if hi == inf {
            (inf, one)
        } else {
            let s = slope(hi - top_hi);
            (if s == inf { top_hi } else { hi }, s)
        };
        let keep = |excluded: bool| if excluded { zero } else { one };
        Kernel {
            lo,
            s_lo,
            hi,
            s_hi,
            top_lo,
            top_hi,
            at_zero: [keep(excl_pos), keep(excl_neg)],
            special: singleton || s_lo == inf || s_hi == inf,
            gaussian: false,
        }
    }

    /// Degree of membership of a [`prepare`]d input; see the module docs.
    #[inline(always)]
    pub(crate) fn eval(&self, x: T) -> T {
        if self.gaussian {
            gaussian(x, self.lo, self.s_lo)
        } else {
            self.eval_linear(x)
        }
    }

    /// `true` for the piecewise-linear shapes (everything but the Gaussian).
    pub(crate) fn is_linear(&self) -> bool {
        !self.gaussian
    }

    /// [`eval`](Self::eval) for a piecewise-linear kernel and a [`prepare`]d
    /// input. The `if`s on values are selects (`min`, `max`, blends), not jumps;
    /// the one on `special` is constant per set.
    #[inline(always)]
    pub(crate) fn eval_linear(&self, x: T) -> T {
        let zero = T::zero();
        let one = T::one();
        let rise = (x - self.lo) * self.s_lo;
        let fall = (self.hi - x) * self.s_hi;
        let m = if rise < fall { rise } else { fall };
        let m = if m > zero { m } else { zero };
        let edge = if m < one { m } else { one };
        if !self.special {
            return edge;
        }
        // Vertical edges: `rise`/`fall` are `0 * inf = NaN` at the edge point,
        // which lies on the plateau; the signed zero rule decides at 0.
        let peak = if x == zero {
            self.at_zero[usize::from(x.is_sign_negative())]
        } else {
            one
        };
        let top = (x >= self.top_lo) & (x <= self.top_hi);
        if top {
            peak
        } else {
            edge
        }
    }
}

/// `exp(-((x - mean) / sigma)^2 / 2)`, 0 for NaN.
#[inline]
fn gaussian<T: Float>(x: T, mean: T, sigma: T) -> T {
    if x.is_nan() {
        return T::zero();
    }
    let z = (x - mean) / sigma;
    let half = T::one() / (T::one() + T::one());
    (-(z * z) * half).exp()
}

/// Compiles an array of sets.
pub(crate) fn compile<T: Float, const N: usize>(sets: &[Membership<T>; N]) -> [Kernel<T>; N] {
    let mut out = [Kernel::new(&Membership::Singleton { x: T::zero() }); N];
    for (k, m) in out.iter_mut().zip(sets) {
        *k = Kernel::new(m);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sets() -> [Membership<f64>; 15] {
        [
            Membership::triangle(-1.0, 0.5, 2.0).unwrap(),
            Membership::triangle(-0.05, 0.0, 0.0).unwrap(),
            Membership::triangle(0.0, 0.0, 0.05).unwrap(),
            Membership::triangle(1.0, 1.0, 3.0).unwrap(),
            Membership::trapezoid(-2.0, -1.0, 1.0, 3.0).unwrap(),
            Membership::trapezoid(0.0, 0.0, 1.0, 1.0).unwrap(),
            Membership::trapezoid(-1.0, -1.0, 0.0, 0.0).unwrap(),
            Membership::left_shoulder(-0.15, -0.05).unwrap(),
            Membership::left_shoulder(0.0, 0.0).unwrap(),
            Membership::right_shoulder(0.05, 0.15).unwrap(),
            Membership::right_shoulder(0.0, 0.0).unwrap(),
            Membership::singleton(0.0).unwrap(),
            Membership::triangle(-1.0, 2.0, f64::MAX).unwrap(),
            Membership::right_shoulder(1.0, f64::MAX).unwrap(),
            Membership::left_shoulder(-f64::MAX, -1.0).unwrap(),
        ]
    }

    /// What the engines do: NaN gives 0, other inputs are prepared.
    fn eval(k: &Kernel<f64>, x: f64) -> f64 {
        prepare(x).map_or(0.0, |x| k.eval(x))
    }

    #[test]
    fn kernel_matches_membership_eval() {
        let special = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -0.15,
            -0.05,
            0.05,
            0.15,
            -2.0,
            -1.0,
            0.5,
            1.0,
            2.0,
            3.0,
            1e-300,
            -1e-300,
        ];
        for m in sets() {
            let k = Kernel::new(&m);
            for &x in &special {
                let (want, got) = (m.eval(x), eval(&k, x));
                // Exact wherever the membership is 0 or 1 (plateau, feet, vertical
                // edges with the signed zero rule, outside, NaN, inf).
                if want == 0.0 || want == 1.0 {
                    assert_eq!(want, got, "{m:?} at {x}");
                } else {
                    assert!((want - got).abs() <= 4.0 * f64::EPSILON, "{m:?} at {x}");
                }
            }
            for i in -4000..=4000 {
                let x = i as f64 / 1000.0;
                let (want, got) = (m.eval(x), eval(&k, x));
                assert!(
                    (want - got).abs() <= 4.0 * f64::EPSILON,
                    "{m:?} at {x}: {want} vs {got}"
                );
                assert!((0.0..=1.0).contains(&got));
            }
        }
    }

    #[test]
    fn subnormal_widths_and_sigmas_never_give_nan() {
        let tiny = 5e-324;
        for m in [
            Membership::triangle(-tiny, 0.0, 1.0).unwrap(),
            Membership::triangle(-1.0, 0.0, tiny).unwrap(),
            Membership::triangle(1.0, 1.0 + 2.3e-16, 2.0).unwrap(),
            Membership::trapezoid(-1e-310, 0.0, 1.0, 1.0 + 1e-300).unwrap(),
            Membership::gaussian(0.0, tiny).unwrap(),
            Membership::gaussian(1.0, 1e-310).unwrap(),
        ] {
            let k = Kernel::new(&m);
            for x in [
                -1.0,
                -tiny,
                -0.0,
                0.0,
                tiny,
                1e-310,
                1.0,
                1.0 + 2.3e-16,
                2.0,
                f64::MAX,
            ] {
                let (want, got) = (m.eval(x), eval(&k, x));
                assert!((0.0..=1.0).contains(&got), "{m:?} at {x}: {got}");
                // Equal except inside a ramp narrower than 1 / MAX.
                let narrow = want > 0.0 && want < 1.0 && x.abs() < 1e-300;
                if !narrow {
                    assert!(
                        (want - got).abs() <= 4.0 * f64::EPSILON,
                        "{m:?} at {x}: {want} vs {got}"
                    );
                }
            }
        }
        let g = Kernel::new(&Membership::gaussian(0.0, tiny).unwrap());
        assert_eq!(eval(&g, 0.0), 1.0);
        assert_eq!(eval(&g, 1e-300), 0.0);
    }

    #[test]
    fn gaussian_kernel_matches() {
        let m = Membership::gaussian(0.3, 0.7).unwrap();
        let k = Kernel::new(&m);
        assert_eq!(eval(&k, f64::NAN), 0.0);
        assert_eq!(eval(&k, f64::INFINITY), 0.0);
        for i in -100..=100 {
            let x = i as f64 / 20.0;
            assert!((m.eval(x) - eval(&k, x)).abs() <= 1e-14);
        }
    }
}
