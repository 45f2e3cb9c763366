//! fuzzylite 8's T-norms (conjunction) and S-norms (disjunction, aggregation), named by
//! their fuzzylite class names.

use super::kernels as k;
use core::fmt;
use core::str::FromStr;

macro_rules! norm_enum {
    ($(#[$doc:meta])* $ty:ident { $($(#[$vdoc:meta])* $v:ident => $name:literal, $kernel:ident;)* }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $ty {
            $($(#[$vdoc])* $v,)*
        }

        impl $ty {
            /// Every operator, in declaration order.
            pub const ALL: &'static [$ty] = &[$($ty::$v),*];

            /// fuzzylite's class name (the FLL keyword).
            pub const fn name(self) -> &'static str {
                match self { $($ty::$v => $name,)* }
            }

            /// The name of its function in `kernels.rs` (used by code export).
            pub const fn kernel(self) -> &'static str {
                match self { $($ty::$v => stringify!($kernel),)* }
            }

            /// Combines two degrees (numpy's NaN rules).
            #[inline]
            pub fn compute(self, a: f64, b: f64) -> f64 {
                match self { $($ty::$v => k::$kernel(a, b),)* }
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $ty {
            type Err = ();
            /// The operator whose class name is exactly `s`.
            fn from_str(s: &str) -> Result<Self, ()> {
                $ty::ALL.iter().copied().find(|t| t.name() == s).ok_or(())
            }
        }
    };
}

norm_enum! {
    /// A T-norm: the `and` of a rule block (`conjunction`).
    TNormKind {
        /// `min(a, b)`
        Minimum => "Minimum", minimum;
        /// `a b`
        AlgebraicProduct => "AlgebraicProduct", algebraic_product;
        /// `max(0, a + b - 1)`
        BoundedDifference => "BoundedDifference", bounded_difference;
        /// `min(a, b)` if `max(a, b) = 1`, else 0
        DrasticProduct => "DrasticProduct", drastic_product;
        /// `ab / (2 - (a + b - ab))`
        EinsteinProduct => "EinsteinProduct", einstein_product;
        /// `ab / (a + b - ab)` (0 when `a + b = 0`)
        HamacherProduct => "HamacherProduct", hamacher_product;
        /// `min(a, b)` if `a + b > 1`, else 0
        NilpotentMinimum => "NilpotentMinimum", nilpotent_minimum;
    }
}

norm_enum! {
    /// An S-norm: the `or` of a rule block (`disjunction`) or an output's `aggregation`.
    SNormKind {
        /// `max(a, b)`
        Maximum => "Maximum", maximum;
        /// `a + b - ab`
        AlgebraicSum => "AlgebraicSum", algebraic_sum;
        /// `min(1, a + b)`
        BoundedSum => "BoundedSum", bounded_sum;
        /// `max(a, b)` if `min(a, b) = 0`, else 1
        DrasticSum => "DrasticSum", drastic_sum;
        /// `(a + b) / (1 + ab)`
        EinsteinSum => "EinsteinSum", einstein_sum;
        /// `(a + b - 2ab) / (1 - ab)` (1 when `ab = 1`)
        HamacherSum => "HamacherSum", hamacher_sum;
        /// `max(a, b)` if `a + b < 1`, else 1
        NilpotentMaximum => "NilpotentMaximum", nilpotent_maximum;
        /// `(a + b) / max(1, a + b)`
        NormalizedSum => "NormalizedSum", normalized_sum;
        /// `a + b`
        UnboundedSum => "UnboundedSum", unbounded_sum;
    }
}
