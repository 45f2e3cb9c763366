//! [`RuleList`]: a general Takagi-Sugeno rule base over `N` inputs.
//!
//! Input `n` has up to `S` sets; up to `R` rules each pick one set per input (or
//! none: don't care) and a zero- or first-order [`Consequent`]. The firing
//! strength of rule `r` is the t-norm ([`TNorm::Product`] or [`TNorm::Min`]) of its
//! antecedent memberships, and the output the weighted average (eq. 20):
//!
//! ```text
//! w_r = AND_{n : antecedent[n] = Some(k)} mu_{n,k}(x_n),   y = sum_r w_r y_r(x) / sum_r w_r
//! ```
//!
//! Memberships are evaluated as in [`crate::SugenoGrid`] (branch-free, equal to
//! [`Membership::eval`] to a few ulp). Cost: `N*S` membership evaluations, `R*N` t-norm operations, `R` consequent
//! evaluations (`N` multiply-adds each for first order), one division.
//!
//! The sums run over the consequents divided by a power of two (exact) that brings
//! their coefficients into `(-2, 2)`; zero-order outputs are clamped into the
//! constants' range. Constants up to `MAX` therefore neither overflow nor leave it.
//!
//! # No rule fired, NaN
//!
//! A NaN in any input, or a weight sum that is not a positive normal number, gives
//! the fallback (default 0; `eval_checked` returns `None`, `fired` is `false`). With
//! first-order consequents an infinite input can make the weighted average
//! undefined (`inf - inf`): that also gives the fallback, never NaN; a single
//! infinite affine consequent gives an infinite output.

use crate::error::FuzzyError;
use crate::evaluation::RuleEvaluation;
use crate::float::{check_finite, clamp, fired, pow2_scale};
use crate::kernel::{prepare, Kernel};
use crate::membership::Membership;
use crate::rule::{Consequent, Rule};
use crate::tnorm::TNorm;
use num_traits::Float;

/// General rule base: `N` inputs, at most `S` sets per input, at most `R` rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RuleList<T, const N: usize, const S: usize, const R: usize> {
    sets: [[Membership<T>; S]; N],
    kernels: [[Kernel<T>; S]; N],
    set_counts: [usize; N],
    rules: [Rule<T, N>; R],
    /// The consequents divided by `scale` (a power of two), what `run` sums.
    scaled: [Consequent<T, N>; R],
    scale: T,
    /// Range of the consequents if all are constant: the output is clamped into it.
    bounds: Option<(T, T)>,
    rule_count: usize,
    tnorm: TNorm,
    fallback: T,
}

impl<T: Float, const N: usize, const S: usize, const R: usize> RuleList<T, N, S, R> {
    /// Builds the rule base. `sets[n]` are the sets of input `n` (at most `S`),
    /// `rules` at most `R` rules; the fallback is 0.
    ///
    /// # Errors
    /// `Capacity { param: "sets" }` / `Capacity { param: "rules" }` when over
    /// capacity, `Empty { param: "rules" }` for no rules, the error of
    /// [`Membership::validate`] for an invalid set, `SetIndex` for an antecedent
    /// naming a missing set, `NonFinite { param: "consequent" }`.
    pub fn new(
        sets: [&[Membership<T>]; N],
        rules: &[Rule<T, N>],
        tnorm: TNorm,
    ) -> Result<Self, FuzzyError> {
        let filler = Membership::Singleton { x: T::zero() };
        let mut stored = [[filler; S]; N];
        let mut set_counts = [0; N];
        for (n, given) in sets.iter().enumerate() {
            if given.len() > S {
                return Err(FuzzyError::Capacity {
                    param: "sets",
                    len: given.len(),
                    capacity: S,
                });
            }
            for (slot, m) in stored[n].iter_mut().zip(given.iter()) {
                m.validate()?;
                *slot = *m;
            }
            set_counts[n] = given.len();
        }
        if rules.is_empty() {
            return Err(FuzzyError::Empty { param: "rules" });
        }
        if rules.len() > R {
            return Err(FuzzyError::Capacity {
                param: "rules",
                len: rules.len(),
                capacity: R,
            });
        }
        let mut stored_rules = [Rule::constant([None; N], T::zero()); R];
        for (r, (slot, rule)) in stored_rules.iter_mut().zip(rules).enumerate() {
            for (input, (&k, &count)) in rule.antecedent.iter().zip(&set_counts).enumerate() {
                if let Some(index) = k {
                    if index >= count {
                        return Err(FuzzyError::SetIndex {
                            rule: r,
                            input,
                            index,
                            sets: count,
                        });
                    }
                }
            }
            rule.consequent.validate()?;
            *slot = *rule;
        }
        let mut kernels = [[Kernel::new(&filler); S]; N];
        for (ks, ms) in kernels.iter_mut().zip(&stored) {
            for (k, m) in ks.iter_mut().zip(ms) {
                *k = Kernel::new(m);
            }
        }
        let active = &stored_rules[..rules.len()];
        let max_abs = active
            .iter()
            .fold(T::zero(), |m, r| m.max(r.consequent.max_abs()));
        let scale = pow2_scale(max_abs);
        let mut scaled = [Consequent::Constant(T::zero()); R];
        for (s, r) in scaled.iter_mut().zip(active) {
            *s = r.consequent.scaled(scale);
        }
        let bounds = active
            .iter()
            .try_fold((T::infinity(), T::neg_infinity()), |(lo, hi), r| {
                match r.consequent {
                    Consequent::Constant(c) => Some((lo.min(c), hi.max(c))),
                    Consequent::Affine { .. } => None,
                }
            });
        Ok(RuleList {
            scaled,
            scale,
            bounds,
            kernels,
            sets: stored,
            set_counts,
            rules: stored_rules,
            rule_count: rules.len(),
            tnorm,
            fallback: T::zero(),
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

    /// The t-norm used for AND.
    pub fn tnorm(&self) -> TNorm {
        self.tnorm
    }

    /// The rules, in order.
    pub fn rules(&self) -> &[Rule<T, N>] {
        &self.rules[..self.rule_count]
    }

    /// The sets of input `n`, or `None` if `n >= N`.
    pub fn sets(&self, n: usize) -> Option<&[Membership<T>]> {
        Some(&self.sets.get(n)?[..self.set_counts[n]])
    }

    /// Output at inputs `x`; the fallback if no rule fires. Never NaN.
    #[inline]
    pub fn eval(&self, x: [T; N]) -> T {
        self.eval_checked(x).unwrap_or(self.fallback)
    }

    /// Like [`eval`](Self::eval), but `None` when no rule fires (or the weighted
    /// average is undefined).
    #[inline]
    pub fn eval_checked(&self, x: [T; N]) -> Option<T> {
        self.run(&x, |_, _| {}).ok().map(|(y, _)| y)
    }

    /// Output, every rule's firing strength (`weights[r]`, 0 for unused slots) and
    /// the weight sum.
    pub fn eval_with_weights(&self, x: [T; N]) -> RuleEvaluation<T, R> {
        let mut weights = [T::zero(); R];
        let result = self.run(&x, |r, w| weights[r] = w);
        let (output, weight_sum, fired) = match result {
            Ok((y, s)) => (y, s, true),
            Err(s) => (self.fallback, s, false),
        };
        RuleEvaluation {
            output,
            weights,
            weight_sum,
            fired,
        }
    }

    /// Eq. 20: `Ok((output, weight_sum))` or `Err(weight_sum)` if nothing fired.
    #[inline]
    fn run(&self, x: &[T; N], mut on_weight: impl FnMut(usize, T)) -> Result<(T, T), T> {
        let zero = T::zero();
        // NaN anywhere: nothing fires. The kernels see inputs clamped to finite;
        // the consequents see the inputs as given.
        let mut xp = [zero; N];
        for (p, &v) in xp.iter_mut().zip(x) {
            *p = prepare(v).ok_or(zero)?;
        }
        let mut mu = [[zero; S]; N];
        for (((m, sets), &count), &xn) in mu
            .iter_mut()
            .zip(&self.kernels)
            .zip(&self.set_counts)
            .zip(&xp)
        {
            for (slot, set) in m[..count].iter_mut().zip(&sets[..count]) {
                *slot = set.eval(xn);
            }
        }
        let mut num = zero;
        let mut den = zero;
        let active = self.rules[..self.rule_count].iter().zip(&self.scaled);
        for (r, (rule, consequent)) in active.enumerate() {
            let w = rule
                .antecedent
                .iter()
                .zip(&mu)
                .fold(T::one(), |w, (k, m)| match *k {
                    Some(k) => self.tnorm.and(w, m[k]),
                    None => w,
                });
            on_weight(r, w);
            if w > zero {
                let y = match *consequent {
                    Consequent::Constant(c) => c,
                    ref affine => affine.eval(x),
                };
                num = num + w * y;
                den = den + w;
            }
        }
        if fired(den) {
            let y = num / den * self.scale;
            match self.bounds {
                _ if y.is_nan() => Err(den),
                Some((lo, hi)) => Ok((clamp(y, lo, hi), den)),
                None => Ok((y, den)),
            }
        } else {
            Err(den)
        }
    }
}
