//! Unit tests' random numbers: a reproducible uniform sample (xorshift64*), so that tests
//! in different modules draw their random scenes the same way.

/// A reproducible uniform sample in `[lo, hi)` (xorshift64*), advancing `seed`.
pub(crate) fn uniform(seed: &mut u64, lo: f64, hi: f64) -> f64 {
    *seed ^= *seed >> 12;
    *seed ^= *seed << 25;
    *seed ^= *seed >> 27;
    let u = (seed.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
    lo + (hi - lo) * u
}
