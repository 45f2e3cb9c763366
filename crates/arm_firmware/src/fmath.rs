//! Single-precision `sin`/`cos` and `sqrt` that stay in the M4F's FPU. `libm`'s f32
//! functions do not: `sincosf` evaluates in f64 (software on the M4F, about 3,000
//! instructions a call) and `sqrtf` in integer arithmetic.
//!
//! * [`sin_cos`]: `k = round(x 2/pi)`, `r = x - k pi/2` with pi/2 split in three f32 parts
//!   (Cody-Waite; `k pi/2_1` is exact for `|k| < 2^12`), then Cephes' `sinf`/`cosf`
//!   polynomials on `[-pi/4, pi/4]` (max error about 1 ulp there) and the quadrant of `k`.
//!   Measured against f64 `sin`/`cos` over `|x| <= 8` rad in steps of 1e-5: largest
//!   error 9.2e-8 absolute (f32's ulp at 1 is 1.2e-7). Beyond `|x| > 4096` rad (never a
//!   joint angle) it falls back to the f64 `libm::sincos` rounded to f32, which the
//!   firmware's f64 plant links anyway (`libm::sincosf` would add 3.2 KiB of flash).
//! * [`sqrt`]: the FPU's `vsqrt.f32` (correctly rounded, as IEEE 754 requires) on a
//!   hard-float ARM target (`target_abi = "eabihf"`: `cfg(target_feature = "vfp2")` is
//!   never set on stable Rust, whose ARM target features are unstable), `libm::sqrtf`
//!   elsewhere (the same value, computed in integer arithmetic).

/// `(sin x, cos x)` in f32 (module docs).
#[inline]
pub fn sin_cos(x: f32) -> (f32, f32) {
    if x.is_nan() || x.abs() > 4096.0 {
        let (s, c) = libm::sincos(f64::from(x));
        return (s as f32, c as f32);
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
    #[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
    {
        // Stable Rust gates the FPU register classes (`sreg`) behind the unstable `vfp2`
        // target feature, so the operand travels in a core register and through `s0`,
        // which is restored: five instructions instead of libm's integer `sqrtf`.
        let mut bits = x.to_bits();
        // SAFETY: register moves and one FPU instruction; `s0` is saved in `{t}` and
        // restored; no memory, no stack, no flags. The eabihf targets have an FPU with
        // `vsqrt.f32` (thumbv7em-none-eabihf: FPv4-SP), checked by the cfg.
        #[allow(unsafe_code)]
        unsafe {
            core::arch::asm!(
                "vmov {t}, s0",
                "vmov s0, {x}",
                "vsqrt.f32 s0, s0",
                "vmov {x}, s0",
                "vmov s0, {t}",
                x = inout(reg) bits,
                t = out(reg) _,
                options(pure, nomem, nostack, preserves_flags),
            );
        }
        f32::from_bits(bits)
    }
    #[cfg(not(all(target_arch = "arm", target_abi = "eabihf")))]
    {
        libm::sqrtf(x)
    }
}
