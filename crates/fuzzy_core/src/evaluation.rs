//! The result of an introspected evaluation: output, firing strengths, and whether
//! any rule fired.

/// Result of `eval_with_weights` on any engine.
///
/// `W` holds the raw (unnormalised) firing strength of every rule: `[[T; B]; A]`
/// for a [`crate::SugenoGrid`] (row = set of the first input, column = set of the
/// second), `[T; R]` for a [`crate::RuleList`] (unused rule slots are 0). The
/// normalised weight of rule `i` is `weights[i] / weight_sum`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation<T, W> {
    /// The weighted average (eq. 20) if [`fired`](Self::fired), else the fallback.
    pub output: T,
    /// Firing strength of every rule.
    pub weights: W,
    /// Sum of the firing strengths (the denominator of eq. 20).
    pub weight_sum: T,
    /// `true` if some rule fired: `weight_sum` is a positive normal number (and,
    /// for first-order rules, the weighted average is a number). `false` means
    /// `output` is the fallback value.
    pub fired: bool,
}

/// Evaluation of a two-input grid: weights indexed `[set of input a][set of input b]`.
pub type GridEvaluation<T, const A: usize, const B: usize> = Evaluation<T, [[T; B]; A]>;

/// Evaluation of a rule list: one weight per rule slot.
pub type RuleEvaluation<T, const R: usize> = Evaluation<T, [T; R]>;
