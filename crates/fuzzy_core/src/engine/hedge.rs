//! fuzzylite 8's hedges. In a proposition `x is h1 h2 term` they apply right to left:
//! `h1(h2(mu_term(x)))`; `any` (always last) makes the proposition 1 whatever `x` is.

use super::kernels as k;
use core::fmt;
use core::str::FromStr;

/// A hedge (FLL keyword: its lower-case name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Hedge {
    /// `1` whatever the degree (`x is any`).
    Any,
    /// `1 - x`
    Not,
    /// `x^2`
    Very,
    /// `sqrt(x)`
    Somewhat,
    /// `2x^2` up to 0.5, then `1 - 2(1 - x)^2`
    Extremely,
    /// `sqrt(x / 2)` up to 0.5, then `1 - sqrt((1 - x) / 2)`
    Seldom,
}

impl Hedge {
    /// Every hedge.
    pub const ALL: [Hedge; 6] = [
        Hedge::Any,
        Hedge::Not,
        Hedge::Very,
        Hedge::Somewhat,
        Hedge::Extremely,
        Hedge::Seldom,
    ];

    /// The FLL keyword.
    pub const fn name(self) -> &'static str {
        match self {
            Hedge::Any => "any",
            Hedge::Not => "not",
            Hedge::Very => "very",
            Hedge::Somewhat => "somewhat",
            Hedge::Extremely => "extremely",
            Hedge::Seldom => "seldom",
        }
    }

    /// The name of its function in `kernels.rs` (`None` for `any`, which is the constant 1).
    pub const fn kernel(self) -> Option<&'static str> {
        match self {
            Hedge::Any => None,
            Hedge::Not => Some("not"),
            Hedge::Very => Some("very"),
            Hedge::Somewhat => Some("somewhat"),
            Hedge::Extremely => Some("extremely"),
            Hedge::Seldom => Some("seldom"),
        }
    }

    /// Applies the hedge to a degree.
    #[inline]
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Hedge::Any => 1.0,
            Hedge::Not => k::not(x),
            Hedge::Very => k::very(x),
            Hedge::Somewhat => k::somewhat(x),
            Hedge::Extremely => k::extremely(x),
            Hedge::Seldom => k::seldom(x),
        }
    }
}

impl fmt::Display for Hedge {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Hedge {
    type Err = ();
    fn from_str(s: &str) -> Result<Self, ()> {
        Hedge::ALL.into_iter().find(|h| h.name() == s).ok_or(())
    }
}
