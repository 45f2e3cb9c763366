//! One rule of a [`crate::RuleList`]: antecedent set indices and a zero- or
//! first-order Takagi-Sugeno consequent.

use crate::error::FuzzyError;
use crate::float::check_finite;
use num_traits::Float;

/// The "then" part of a Takagi-Sugeno rule, in the unit of the output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Consequent<T, const N: usize> {
    /// Zero order: `y = c`.
    Constant(T),
    /// First order, affine in the inputs: `y = bias + sum_n coeffs[n] x_n`.
    /// Terms with a zero coefficient are skipped, so an infinite input that a rule
    /// does not use cannot make `0 * inf = NaN`.
    Affine {
        /// `c_0`.
        bias: T,
        /// `c_1 ..= c_N`, one per input (unit: output per input unit).
        coeffs: [T; N],
    },
}

impl<T: Float, const N: usize> Consequent<T, N> {
    /// The consequent's value at inputs `x`.
    #[inline]
    pub fn eval(&self, x: &[T; N]) -> T {
        match *self {
            Consequent::Constant(c) => c,
            Consequent::Affine { bias, ref coeffs } => coeffs.iter().zip(x).fold(
                bias,
                |y, (&c, &xn)| {
                    if c == T::zero() {
                        y
                    } else {
                        y + c * xn
                    }
                },
            ),
        }
    }

    /// Largest magnitude among the coefficients.
    pub(crate) fn max_abs(&self) -> T {
        match *self {
            Consequent::Constant(c) => c.abs(),
            Consequent::Affine { bias, ref coeffs } => {
                coeffs.iter().fold(bias.abs(), |m, c| m.max(c.abs()))
            }
        }
    }

    /// Every coefficient divided by `s`.
    pub(crate) fn scaled(&self, s: T) -> Self {
        match *self {
            Consequent::Constant(c) => Consequent::Constant(c / s),
            Consequent::Affine { bias, coeffs } => Consequent::Affine {
                bias: bias / s,
                coeffs: coeffs.map(|c| c / s),
            },
        }
    }

    /// # Errors
    /// `NonFinite { param: "consequent" }` for a NaN or infinite coefficient.
    pub fn validate(&self) -> Result<(), FuzzyError> {
        match *self {
            Consequent::Constant(c) => check_finite("consequent", c),
            Consequent::Affine { bias, ref coeffs } => {
                check_finite("consequent", bias)?;
                coeffs
                    .iter()
                    .try_for_each(|&c| check_finite("consequent", c))
            }
        }
    }
}

/// "If `x_0` is `S_0[antecedent[0]]` and ... then `consequent`."
///
/// `antecedent[n] = Some(k)` refers to set `k` of input `n`; `None` means the rule
/// does not care about input `n` (that input contributes membership 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rule<T, const N: usize> {
    /// One optional set index per input.
    pub antecedent: [Option<usize>; N],
    /// The rule's output.
    pub consequent: Consequent<T, N>,
}

impl<T: Float, const N: usize> Rule<T, N> {
    /// Zero-order rule `... then y = c`.
    pub fn constant(antecedent: [Option<usize>; N], c: T) -> Self {
        Rule {
            antecedent,
            consequent: Consequent::Constant(c),
        }
    }

    /// First-order rule `... then y = bias + sum coeffs[n] x_n`.
    pub fn affine(antecedent: [Option<usize>; N], bias: T, coeffs: [T; N]) -> Self {
        Rule {
            antecedent,
            consequent: Consequent::Affine { bias, coeffs },
        }
    }
}
