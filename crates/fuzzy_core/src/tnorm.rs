//! The AND operator (t-norm) combining a rule's antecedent memberships.

use num_traits::Float;

/// How a rule's antecedent memberships are combined into its firing strength.
/// Both are t-norms: `and(1, x) = x`, `and(0, x) = 0`, so an antecedent with only
/// don't-care inputs fires with strength 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TNorm {
    /// `w = prod_n mu_n` (the paper's choice, eq. 20's weight).
    #[default]
    Product,
    /// `w = min_n mu_n` (Zadeh / Mamdani AND).
    Min,
}

impl TNorm {
    /// Combines two memberships.
    #[inline(always)]
    pub fn and<T: Float>(self, x: T, y: T) -> T {
        match self {
            TNorm::Product => x * y,
            TNorm::Min => x.min(y),
        }
    }
}
