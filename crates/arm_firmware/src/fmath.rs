//! Single-precision `sin`/`cos` and `sqrt` that stay in the M4F's FPU. `libm`'s f32
//! functions do not: `sincosf` evaluates in f64 (software on the M4F, about 3,000
//! instructions a call) and `sqrtf` in integer arithmetic.
//!
//! * [`sin_cos`]: `k = round(x 2/pi)`, `r = x - k pi/2` with pi/2 split in three f32 parts
//!   (Cody-Waite; `k pi/2_1` is exact for `|k| < 2^12`), then Cephes' `sinf`/`cosf`
//!   polynomials on `[-pi/4, pi/4]` (max error about 1 ulp there) and the quadrant of `k`.
//!   Measured against f64 `sin`/`cos` over `|x| <= 8` rad in steps of 1e-5: largest
//!   error 9.2e-8 absolute (f32's ulp at 1 is 1.2e-7). Beyond `|x| > 4096` rad (never a joint angle) it falls back to
//!   `libm::sincosf`.
//! * [`sqrt`]: the FPU's `vsqrt.f32` (correctly rounded, as IEEE 754 requires) on ARM,
//!   `libm::sqrtf` elsewhere (the same value).

/// `(sin x, cos x)` in f32 (module docs).
#[inline]
pub fn sin_cos(x: f32) -> (f32, f32) {
    if x.is_nan() || x.abs() > 4096.0 {
        return libm::sincosf(x);
    }
    const TWO_OVER_PI: f32 = core::f32::consts::FRAC_2_PI;
    const PIO2_1: f32 = 1.570_312_5;
    const PIO2_2: f32 = 4.837_513e-4;
    const PIO2_3: f32 = 7.549_79e-8;
    let k = round(x * TWO_OVER_PI);
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    let s = r + r * z * (-1.666_665_5e-1 + z * (8.332_161e-3 + z * -1.951_529_6e-4));
    let c = 1.0 - 0.5 * z + z * z * (4.166_664_6e-2 + z * (-1.388_731_6e-3 + z * 2.443_315_7e-5));
    match (k as i32) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// Nearest integer, halves away from zero, for `|x| < 2^31`.
#[inline(always)]
fn round(x: f32) -> f32 {
    let t = (x.abs() + 0.5) as i32 as f32;
    if x < 0.0 {
        -t
    } else {
        t
    }
}

/// Square root (module docs).
#[inline(always)]
pub fn sqrt(x: f32) -> f32 {
    #[cfg(all(target_arch = "arm", target_feature = "vfp2"))]
    {
        let r: f32;
        // SAFETY: one FPU instruction on registers; the target has a single-precision FPU
        // (thumbv7em-none-eabihf, checked by the cfg).
        #[allow(unsafe_code)]
        unsafe {
            core::arch::asm!("vsqrt.f32 {r}, {x}", r = lateout(sreg) r, x = in(sreg) x, options(pure, nomem, nostack));
        }
        r
    }
    #[cfg(not(all(target_arch = "arm", target_feature = "vfp2")))]
    {
        libm::sqrtf(x)
    }
}
