//! The AND operator (t-norm) combining a rule's antecedent memberships.

use core::fmt;
use core::str::FromStr;
use num_traits::Float;

/// How a rule's antecedent memberships are combined into its firing strength.
/// Both are t-norms: `and(1, x) = x`, `and(0, x) = 0`, so an antecedent with only
/// don't-care inputs fires with strength 1.
///
/// Each has a lower-case name ([`TNorm::name`], also its `Display`), which
/// [`FromStr`] parses back: `"product"`, `"min"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TNorm {
    /// `w = prod_n mu_n` (the paper's choice, eq. 20's weight).
    #[default]
    Product,
    /// `w = min_n mu_n` (Zadeh / Mamdani AND).
    Min,
}

impl TNorm {
    /// Every t-norm, in declaration order (what [`FromStr`] accepts, by name).
    pub const ALL: [TNorm; 2] = [TNorm::Product, TNorm::Min];

    /// Combines two memberships.
    #[inline(always)]
    pub fn and<T: Float>(self, x: T, y: T) -> T {
        match self {
            TNorm::Product => x * y,
            TNorm::Min => x.min(y),
        }
    }

    /// The lower-case name: `"product"` or `"min"`.
    pub const fn name(self) -> &'static str {
        match self {
            TNorm::Product => "product",
            TNorm::Min => "min",
        }
    }
}

impl fmt::Display for TNorm {
    /// Writes [`TNorm::name`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A string that is not the name of a [`TNorm`] (names are case-sensitive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParseTNormError;

impl fmt::Display for ParseTNormError {
    /// `unknown t-norm, expected 'product' or 'min'` (the names of [`TNorm::ALL`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown t-norm, expected ")?;
        for (i, t) in TNorm::ALL.iter().enumerate() {
            if i > 0 {
                f.write_str(if i + 1 == TNorm::ALL.len() {
                    " or "
                } else {
                    ", "
                })?;
            }
            write!(f, "'{t}'")?;
        }
        Ok(())
    }
}

impl core::error::Error for ParseTNormError {}

impl FromStr for TNorm {
    type Err = ParseTNormError;

    /// The t-norm whose [`name`](TNorm::name) is exactly `s`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TNorm::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or(ParseTNormError)
    }
}
