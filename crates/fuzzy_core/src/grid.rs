//! [`SugenoGrid`]: a complete two-input zero-order Takagi-Sugeno rule base.
//!
//! Rule `(i, j)` reads "if `a` is `A_i` and `b` is `B_j` then `y = c_ij`", for every
//! pair of sets, so the consequents form a table `[[T; B]; A]` (rows: sets of the
//! first input, columns: sets of the second). AND is the product t-norm, the
//! output the weighted average of eq. 20 of the paper:
//!
//! ```text
//! w_ij = mu_Ai(a) * mu_Bj(b),      y = sum_ij w_ij c_ij / sum_ij w_ij
//! ```
//!
//! computed in the factorised form `y = sum_i mu_Ai (sum_j mu_Bj c_ij) / (S_A S_B)`
//! with `S_A = sum_i mu_Ai`, `S_B = sum_j mu_Bj` (`A*B + A` multiplications, one
//! division). The output has the unit of the consequents. The memberships are
//! evaluated branch-free with precomputed reciprocal widths; they equal
//! [`Membership::eval`] exactly at peaks, plateaus, feet, vertical edges and outside
//! the support, and to a few ulp on the edges (an edge narrower than `1 / MAX`,
//! about `5.6e-309` in `f64`, is evaluated as vertical).
//!
//! The sums run over the table divided by a power of two (exact) that brings the
//! consequents into `(-2, 2)`, and the result is clamped into the consequents'
//! range, so consequents up to `MAX` neither overflow nor leave the range.
//!
//! # No rule fired, NaN, saturation
//!
//! If the weight sum `S_A S_B` is not a positive normal number (no rule fires: a
//! NaN input, or an input outside every set's support) the output is the
//! configurable *fallback* (default 0) and never NaN; [`SugenoGrid::eval_checked`]
//! returns `None` and [`Evaluation::fired`] is `false` then. Inputs beyond the
//! universe saturate when the outermost sets are shoulders; for other shapes their
//! membership just falls to 0 and the fallback may apply.
//!
//! # Fast path
//!
//! When both inputs' sets form triangular partitions of unity ([`Partition`]),
//! detected once at construction, [`SugenoGrid::eval`] locates each input
//! (a few comparisons, one multiplication) and interpolates the table bilinearly:
//! exactly eq. 20 for those sets, equal to [`SugenoGrid::eval_full`] to rounding.

use crate::error::FuzzyError;
use crate::evaluation::GridEvaluation;
use crate::float::{check_finite, clamp, fired, lerp, pow2_scale};
use crate::kernel::{compile, prepare, Kernel};
use crate::membership::Membership;
use crate::partition::Partition;
use num_traits::Float;

#[cfg(doc)]
use crate::evaluation::Evaluation;

/// Two-input zero-order Sugeno rule base over the full `A x B` grid of rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SugenoGrid<T, const A: usize, const B: usize> {
    sets_a: [Membership<T>; A],
    sets_b: [Membership<T>; B],
    kernels_a: [Kernel<T>; A],
    kernels_b: [Kernel<T>; B],
    /// No Gaussian among the sets: the membership loops take the linear kernel.
    linear: bool,
    table: [[T; B]; A],
    /// `table / scale`, what the evaluation sums (see [`pow2_scale`]).
    scaled: [[T; B]; A],
    scale: T,
    /// Smallest and largest consequent: the output is clamped into them.
    lo: T,
    hi: T,
    fallback: T,
    fast: Option<(Partition<T, A>, Partition<T, B>)>,
}

impl<T: Float, const A: usize, const B: usize> SugenoGrid<T, A, B> {
    /// Builds the grid; `table[i][j]` is the consequent of rule (set `i` of `a`,
    /// set `j` of `b`). The fallback is 0.
    ///
    /// # Errors
    /// `Empty { param: "sets_a" | "sets_b" }` if `A` or `B` is 0; the error of
    /// [`Membership::validate`] for an invalid set; `NonFinite { param: "table" }`
    /// for a NaN or infinite consequent.
    pub fn new(
        sets_a: [Membership<T>; A],
        sets_b: [Membership<T>; B],
        table: [[T; B]; A],
    ) -> Result<Self, FuzzyError> {
        if A == 0 {
            return Err(FuzzyError::Empty { param: "sets_a" });
        }
        if B == 0 {
            return Err(FuzzyError::Empty { param: "sets_b" });
        }
        for m in sets_a.iter().chain(sets_b.iter()) {
            m.validate()?;
        }
        for &c in table.iter().flatten() {
            check_finite("table", c)?;
        }
        let (lo, hi) = table
            .iter()
            .flatten()
            .fold((T::infinity(), T::neg_infinity()), |(l, h), &c| {
                (l.min(c), h.max(c))
            });
        let scale = pow2_scale(hi.max(-lo));
        let scaled = table.map(|r| r.map(|c| c / scale));
        let fast = match (Partition::detect(&sets_a), Partition::detect(&sets_b)) {
            (Some(pa), Some(pb)) => Some((pa, pb)),
            _ => None,
        };
        let kernels_a = compile(&sets_a);
        let kernels_b = compile(&sets_b);
        let linear = kernels_a.iter().chain(&kernels_b).all(Kernel::is_linear);
        Ok(SugenoGrid {
            kernels_a,
            kernels_b,
            linear,
            sets_a,
            sets_b,
            table,
            scaled,
            scale,
            lo,
            hi,
            fallback: T::zero(),
            fast,
        })
    }

    /// Sets the value returned when no rule fires.
    ///
    /// # Errors
    /// `NonFinite { param: "fallback" }`.
    pub fn with_fallback(mut self, fallback: T) -> Result<Self, FuzzyError> {
        check_finite("fallback", fallback)?;
        self.fallback = fallback;
        Ok(self)
    }

    /// The value returned when no rule fires.
    pub fn fallback(&self) -> T {
        self.fallback
    }

    /// Sets of the first input.
    pub fn sets_a(&self) -> &[Membership<T>; A] {
        &self.sets_a
    }

    /// Sets of the second input.
    pub fn sets_b(&self) -> &[Membership<T>; B] {
        &self.sets_b
    }

    /// Consequent table, `[set of a][set of b]`.
    pub fn table(&self) -> &[[T; B]; A] {
        &self.table
    }

    /// The detected partitions if [`eval`](Self::eval) uses the fast path.
    pub fn partitions(&self) -> Option<(&Partition<T, A>, &Partition<T, B>)> {
        self.fast.as_ref().map(|(pa, pb)| (pa, pb))
    }

    /// `true` if [`eval`](Self::eval) uses the bilinear fast path.
    pub fn has_fast_path(&self) -> bool {
        self.fast.is_some()
    }

    /// Output for inputs `(a, b)`: the fast path if available, else
    /// [`eval_full`](Self::eval_full). The fallback if no rule fires; never NaN.
    #[inline]
    pub fn eval(&self, a: T, b: T) -> T {
        self.eval_checked(a, b).unwrap_or(self.fallback)
    }

    /// Like [`eval`](Self::eval), but `None` when no rule fires.
    #[inline]
    pub fn eval_checked(&self, a: T, b: T) -> Option<T> {
        match &self.fast {
            Some((pa, pb)) => {
                let la = pa.locate(a)?;
                let lb = pb.locate(b)?;
                let (i0, j0) = (la.index, lb.index);
                let i1 = if i0 + 1 < A { i0 + 1 } else { i0 };
                let j1 = if j0 + 1 < B { j0 + 1 } else { j0 };
                let t = &self.scaled;
                let r0 = lerp(t[i0][j0], t[i0][j1], lb.frac);
                let r1 = lerp(t[i1][j0], t[i1][j1], lb.frac);
                Some(self.unscale(lerp(r0, r1, la.frac)))
            }
            None => self.full_checked(a, b),
        }
    }

    /// Output from all `A*B` rules (eq. 20 evaluated in full), ignoring the fast
    /// path. The fallback if no rule fires.
    #[inline]
    pub fn eval_full(&self, a: T, b: T) -> T {
        self.full_checked(a, b).unwrap_or(self.fallback)
    }

    /// All memberships, every rule's firing strength and the output (full
    /// evaluation). `weights[i][j] = mu_Ai(a) mu_Bj(b)`.
    pub fn eval_with_weights(&self, a: T, b: T) -> GridEvaluation<T, A, B> {
        let (ma, mb) = self
            .memberships(a, b)
            .unwrap_or(([T::zero(); A], [T::zero(); B]));
        let (output, weight_sum, fired) = match self.combine(&ma, &mb) {
            Ok((y, s)) => (y, s, true),
            Err(s) => (self.fallback, s, false),
        };
        let weights = ma.map(|x| mb.map(|y| x * y));
        GridEvaluation {
            output,
            weights,
            weight_sum,
            fired,
        }
    }

    /// Evaluates element-wise: `out[k] = eval(a[k], b[k])`.
    ///
    /// # Errors
    /// `LengthMismatch` (param `"b"` or `"out"`) unless all three slices have the
    /// length of `a`.
    pub fn eval_slice(&self, a: &[T], b: &[T], out: &mut [T]) -> Result<(), FuzzyError> {
        check_lengths(a.len(), b.len(), out.len())?;
        for ((y, &x1), &x2) in out.iter_mut().zip(a).zip(b) {
            *y = self.eval(x1, x2);
        }
        Ok(())
    }

    #[inline]
    fn full_checked(&self, a: T, b: T) -> Option<T> {
        let (ma, mb) = self.memberships(a, b)?;
        self.combine(&ma, &mb).ok().map(|(y, _)| y)
    }

    /// Memberships of `a` in every set of the first input, of `b` in the second;
    /// `None` if an input is NaN (then no set, and no rule, fires).
    #[inline(always)]
    fn memberships(&self, a: T, b: T) -> Option<([T; A], [T; B])> {
        let (a, b) = (prepare(a)?, prepare(b)?);
        Some(if self.linear {
            (
                memberships(&self.kernels_a, a, Kernel::eval_linear),
                memberships(&self.kernels_b, b, Kernel::eval_linear),
            )
        } else {
            (
                memberships(&self.kernels_a, a, Kernel::eval),
                memberships(&self.kernels_b, b, Kernel::eval),
            )
        })
    }

    /// Eq. 20 in factorised form: `Ok((output, weight_sum))` or `Err(weight_sum)`.
    #[inline(always)]
    fn combine(&self, ma: &[T; A], mb: &[T; B]) -> Result<(T, T), T> {
        let zero = T::zero();
        let sb = mb.iter().fold(zero, |s, &m| s + m);
        let mut sa = zero;
        let mut num = zero;
        for (&m, row) in ma.iter().zip(&self.scaled) {
            let r = mb.iter().zip(row).fold(zero, |s, (&w, &c)| s + w * c);
            num = num + m * r;
            sa = sa + m;
        }
        let den = sa * sb;
        if fired(den) {
            Ok((self.unscale(num / den), den))
        } else {
            Err(den)
        }
    }

    /// Back from the scaled table; clamped into the consequents' range, which a
    /// weighted average cannot leave but rounding near `MAX` could.
    #[inline(always)]
    fn unscale(&self, y: T) -> T {
        clamp(y * self.scale, self.lo, self.hi)
    }
}

/// `[mu_0(x), ..., mu_{N-1}(x)]` from the compiled sets (a loop into a local
/// array: `<[_; N]>::map` would copy the sets first).
#[inline(always)]
fn memberships<T: Float, const N: usize>(
    sets: &[Kernel<T>; N],
    x: T,
    eval: impl Fn(&Kernel<T>, T) -> T,
) -> [T; N] {
    let mut mu = [T::zero(); N];
    for (m, set) in mu.iter_mut().zip(sets) {
        *m = eval(set, x);
    }
    mu
}

/// Shared slice-length check of the batch evaluators.
pub(crate) fn check_lengths(a: usize, b: usize, out: usize) -> Result<(), FuzzyError> {
    if b != a {
        return Err(FuzzyError::LengthMismatch {
            param: "b",
            len: b,
            expected: a,
        });
    }
    if out != a {
        return Err(FuzzyError::LengthMismatch {
            param: "out",
            len: out,
            expected: a,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn three() -> [Membership<f64>; 3] {
        [
            Membership::left_shoulder(-1.0, 0.0).unwrap(),
            Membership::triangle(-1.0, 0.0, 1.0).unwrap(),
            Membership::right_shoulder(0.0, 1.0).unwrap(),
        ]
    }

    #[test]
    fn detects_fast_path_and_interpolates() {
        let g = SugenoGrid::new(
            three(),
            three(),
            [[0.0, 1.0, 2.0], [3.0, 4.0, 5.0], [6.0, 7.0, 8.0]],
        )
        .unwrap();
        assert!(g.has_fast_path());
        // Bilinear: value = 3 * row + col in peak coordinates.
        assert_eq!(g.eval(0.5, -0.5), 3.0 * 1.5 + 0.5);
        assert!((g.eval_full(0.5, -0.5) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn length_mismatch_names_the_slice() {
        assert_eq!(
            check_lengths(3, 2, 3),
            Err(FuzzyError::LengthMismatch {
                param: "b",
                len: 2,
                expected: 3
            })
        );
        assert_eq!(
            check_lengths(3, 3, 4),
            Err(FuzzyError::LengthMismatch {
                param: "out",
                len: 4,
                expected: 3
            })
        );
    }
}
