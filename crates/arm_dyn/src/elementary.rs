//! The elementary functions of the crate: `sqrt`, `sin`, `cos`, `sin_cos`, `atan2`, `asin`,
//! `exp`, `exp_m1`, `round`, `ceil` (f64), one place that decides whose maths a run uses.
//!
//! * With `std` (the default) and without the `libm` feature: the standard library's, i.e.
//!   the platform's C maths library (glibc on Linux). Runs are bit-identical to before this
//!   module existed.
//! * Without `std` (the firmware), or with the `libm` feature: the `libm` crate, a Rust port
//!   of musl's (FreeBSD msun) maths, the same code on every target. A host built with
//!   `--features libm` therefore computes exactly what the Cortex-M4F firmware computes
//!   (`make firmware-test` checks it bit for bit).
//!
//! `sqrt` is correctly rounded in both (IEEE 754), and so are `+ - * /` on every target
//! (the M4F's f64 arithmetic is software, also correctly rounded; Rust never contracts
//! `a * b + c` into a fused multiply-add), so the two choices can only differ through
//! `sin`, `cos`, `atan2`, `asin`, `exp`, `exp_m1` (each within 1 ulp of the exact value in
//! both libraries). `round` and `ceil` are exact in both.
//!
//! `sin_cos` is one argument reduction for both values with `libm` (`libm::sincos`, the same
//! kernels as `libm::sin` and `libm::cos`, so equal to calling them one by one), and
//! `(sin, cos)` with std (which is what std's `f64::sin_cos` does on Linux).

#[cfg(all(feature = "std", not(feature = "libm")))]
mod imp {
    /// Square root (correctly rounded).
    #[inline(always)]
    pub fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    /// Sine of `x` (rad).
    #[inline(always)]
    pub fn sin(x: f64) -> f64 {
        x.sin()
    }
    /// Cosine of `x` (rad).
    #[inline(always)]
    pub fn cos(x: f64) -> f64 {
        x.cos()
    }
    /// `(sin x, cos x)`.
    #[inline(always)]
    pub fn sin_cos(x: f64) -> (f64, f64) {
        x.sin_cos()
    }
    /// The angle (rad, in [-pi, pi]) of the point `(x, y)`.
    #[inline(always)]
    pub fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
    /// Arcsine (rad).
    #[inline(always)]
    pub fn asin(x: f64) -> f64 {
        x.asin()
    }
    /// `e^x`.
    #[inline(always)]
    pub fn exp(x: f64) -> f64 {
        x.exp()
    }
    /// `e^x - 1`, accurate near 0.
    #[inline(always)]
    pub fn exp_m1(x: f64) -> f64 {
        x.exp_m1()
    }
    /// Nearest integer, halves away from zero.
    #[inline(always)]
    pub fn round(x: f64) -> f64 {
        x.round()
    }
    /// Smallest integer `>= x`.
    #[inline(always)]
    pub fn ceil(x: f64) -> f64 {
        x.ceil()
    }
}

#[cfg(any(not(feature = "std"), feature = "libm"))]
mod imp {
    /// Square root (correctly rounded).
    #[inline(always)]
    pub fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    /// Sine of `x` (rad).
    #[inline(always)]
    pub fn sin(x: f64) -> f64 {
        libm::sin(x)
    }
    /// Cosine of `x` (rad).
    #[inline(always)]
    pub fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
    /// `(sin x, cos x)`, one argument reduction.
    #[inline(always)]
    pub fn sin_cos(x: f64) -> (f64, f64) {
        libm::sincos(x)
    }
    /// The angle (rad, in [-pi, pi]) of the point `(x, y)`.
    #[inline(always)]
    pub fn atan2(y: f64, x: f64) -> f64 {
        libm::atan2(y, x)
    }
    /// Arcsine (rad).
    #[inline(always)]
    pub fn asin(x: f64) -> f64 {
        libm::asin(x)
    }
    /// `e^x`.
    #[inline(always)]
    pub fn exp(x: f64) -> f64 {
        libm::exp(x)
    }
    /// `e^x - 1`, accurate near 0.
    #[inline(always)]
    pub fn exp_m1(x: f64) -> f64 {
        libm::expm1(x)
    }
    /// Nearest integer, halves away from zero.
    #[inline(always)]
    pub fn round(x: f64) -> f64 {
        libm::round(x)
    }
    /// Smallest integer `>= x`.
    #[inline(always)]
    pub fn ceil(x: f64) -> f64 {
        libm::ceil(x)
    }
}

pub use imp::{asin, atan2, ceil, cos, exp, exp_m1, round, sin, sin_cos, sqrt};

/// Which maths this build uses: `"std"` or `"libm"` (for reports that compare runs).
pub const MATHS: &str = if cfg!(all(feature = "std", not(feature = "libm"))) {
    "std"
} else {
    "libm"
};
