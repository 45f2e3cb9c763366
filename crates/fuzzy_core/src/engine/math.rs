//! `exp`, `ln`, `pow`, `cos` and `sqrt` on `f64` in plain `core` arithmetic (no `libm`, no `std`).
//!
//! The general engine uses these, and code export (`crate::codegen`) copies this file verbatim
//! into every exported module, so the exported code computes the very same bits as the engine
//! on any target without a math library. Rust never contracts `a * b + c` into an FMA, so the
//! results do not depend on the target either.
//!
//! Accuracy (checked against the platform's `libm` in the tests): `exp`, `ln` and `cos` are
//! the classic fdlibm/musl algorithms (within 1 ulp); `pow(x, y)` for `x >= 0` is
//! `exp(y ln x)` (relative error about `|y ln x|` ulp, well below 1e-12 for membership
//! degrees); `sqrt` is Newton's iteration (within 1 ulp). `cos` reduces by multiples of
//! pi/2 with a two-part constant: accurate for `|x| < 1e5` (fuzzylite's Cosine only calls it
//! in `[-pi, pi]`).
//!
//! This file must stay self-contained: nothing from the crate, only `core`.
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant
)]

/// `2^k` for `k` in `-1022..=1023` (normal powers of two).
#[inline(always)]
fn pow2(k: i32) -> f64 {
    f64::from_bits(((0x3ff + k) as u64) << 52)
}

/// `y * 2^k` (musl's scalbn).
fn scalbn(mut y: f64, mut k: i32) -> f64 {
    if k > 1023 {
        y *= pow2(1023);
        k -= 1023;
        if k > 1023 {
            y *= pow2(1023);
            k -= 1023;
            if k > 1023 {
                k = 1023;
            }
        }
    } else if k < -1022 {
        // 2^-1022 * 2^53: keeps the scaling exact until the last step.
        y *= pow2(-1022) * pow2(53);
        k += 1022 - 53;
        if k < -1022 {
            y *= pow2(-1022) * pow2(53);
            k += 1022 - 53;
            if k < -1022 {
                k = -1022;
            }
        }
    }
    y * pow2(k)
}

/// `e^x` (fdlibm/musl `exp`).
pub fn exp(x: f64) -> f64 {
    const LN2HI: f64 = 6.93147180369123816490e-01;
    const LN2LO: f64 = 1.90821492927058770002e-10;
    const INVLN2: f64 = 1.44269504088896338700e+00;
    const P1: f64 = 1.66666666666666019037e-01;
    const P2: f64 = -2.77777777770155933842e-03;
    const P3: f64 = 6.61375632143793436117e-05;
    const P4: f64 = -1.65339022054652515390e-06;
    const P5: f64 = 4.13813679705723846039e-08;
    let bits = x.to_bits();
    let sign = (bits >> 63) as i32;
    let hx = ((bits >> 32) as u32) & 0x7fff_ffff;
    if hx >= 0x4086_232b {
        if x.is_nan() {
            return x;
        }
        if x > 709.782712893383973096 {
            return x * pow2(1023);
        }
        if x < -745.13321910194110842 {
            return 0.0;
        }
    }
    let (hi, lo, k);
    let mut r = x;
    if hx > 0x3fd6_2e42 {
        if hx >= 0x3ff0_a2b2 {
            let half = if sign == 0 { 0.5 } else { -0.5 };
            k = (INVLN2 * x + half) as i32;
        } else {
            k = 1 - sign - sign;
        }
        hi = x - k as f64 * LN2HI;
        lo = k as f64 * LN2LO;
        r = hi - lo;
    } else if hx > 0x3e30_0000 {
        k = 0;
        hi = x;
        lo = 0.0;
    } else {
        return 1.0 + x;
    }
    let xx = r * r;
    let c = r - xx * (P1 + xx * (P2 + xx * (P3 + xx * (P4 + xx * P5))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    if k == 0 {
        y
    } else {
        scalbn(y, k)
    }
}

/// Natural logarithm (fdlibm/musl `log`): NaN for `x < 0`, `-inf` at zero.
pub fn ln(x: f64) -> f64 {
    const LN2_HI: f64 = 6.93147180369123816490e-01;
    const LN2_LO: f64 = 1.90821492927058770002e-10;
    const LG1: f64 = 6.666666666666735130e-01;
    const LG2: f64 = 3.999999999940941908e-01;
    const LG3: f64 = 2.857142874366239149e-01;
    const LG4: f64 = 2.222219843214978396e-01;
    const LG5: f64 = 1.818357216161805012e-01;
    const LG6: f64 = 1.531383769920937332e-01;
    const LG7: f64 = 1.479819860511658591e-01;
    let mut x = x;
    let mut ui = x.to_bits();
    let mut hx = (ui >> 32) as u32;
    let mut k: i32 = 0;
    if hx < 0x0010_0000 || (hx >> 31) != 0 {
        if ui << 1 == 0 {
            return f64::NEG_INFINITY;
        }
        if (hx >> 31) != 0 {
            return f64::NAN;
        }
        k -= 54;
        x *= pow2(54);
        ui = x.to_bits();
        hx = (ui >> 32) as u32;
    } else if hx >= 0x7ff0_0000 {
        return x;
    } else if hx == 0x3ff0_0000 && ui << 32 == 0 {
        return 0.0;
    }
    hx = hx.wrapping_add(0x3ff0_0000 - 0x3fe6_a09e);
    k += (hx >> 20) as i32 - 0x3ff;
    hx = (hx & 0x000f_ffff) + 0x3fe6_a09e;
    ui = ((hx as u64) << 32) | (ui & 0xffff_ffff);
    x = f64::from_bits(ui);
    let f = x - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    let dk = k as f64;
    s * (hfsq + r) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

/// `x^y` for `x >= 0` (NaN for `x < 0` unless `y == 0`; `0^0 = 1` as in C).
pub fn pow(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        return 1.0;
    }
    if x.is_nan() || y.is_nan() {
        return f64::NAN;
    }
    if x == 0.0 {
        return if y > 0.0 { 0.0 } else { f64::INFINITY };
    }
    if x == 1.0 {
        return 1.0;
    }
    if y == 1.0 {
        return x;
    }
    if y == 2.0 {
        return x * x;
    }
    exp(y * ln(x))
}

/// `cos(x)` (musl's kernels after a reduction by multiples of pi/2).
pub fn cos(x: f64) -> f64 {
    const PIO2_1: f64 = 1.57079632673412561417e+00;
    const PIO2_1T: f64 = 6.07710050650619224932e-11;
    const INVPIO2: f64 = 6.36619772367581382433e-01;
    if !x.is_finite() {
        return f64::NAN;
    }
    let fnum = {
        let t = x * INVPIO2;
        // round half away from zero without libm
        let r = (if t < 0.0 { t - 0.5 } else { t + 0.5 }) as i64;
        r as f64
    };
    let n = fnum as i64;
    let r = (x - fnum * PIO2_1) - fnum * PIO2_1T;
    match n.rem_euclid(4) {
        0 => kcos(r),
        1 => -ksin(r),
        2 => -kcos(r),
        _ => ksin(r),
    }
}

fn kcos(x: f64) -> f64 {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

fn ksin(x: f64) -> f64 {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x + v * (S1 + z * r)
}

/// Square root: NaN for `x < 0`, exact at 0 and `+inf`.
pub fn sqrt(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 || x == f64::INFINITY {
        return x;
    }
    // Scale subnormals and tiny numbers into the normal range (by an even power of two).
    let (m, scale) = if x < pow2(-1000) {
        (x * pow2(200), pow2(-100))
    } else if x > pow2(1000) {
        (x * pow2(-200), pow2(100))
    } else {
        (x, 1.0)
    };
    let mut y = f64::from_bits((m.to_bits() >> 1) + 0x1ff8_0000_0000_0000);
    for _ in 0..6 {
        y = 0.5 * (y + m / y);
    }
    // Newton's iterate is within an ulp or so: keep the neighbour whose square is closest.
    let err = |v: f64| {
        let d = v * v - m;
        if d < 0.0 {
            -d
        } else {
            d
        }
    };
    let below = f64::from_bits(y.to_bits() - 1);
    let above = f64::from_bits(y.to_bits() + 1);
    if err(below) < err(y) {
        y = below;
    } else if err(above) < err(y) {
        y = above;
    }
    y * scale
}
