//! The crate's error type: a small `Copy` enum, no heap.
//!
//! Every constructor in this crate validates its parameters and reports the first
//! offending one by name (`param`), with its value converted to `f64` (exact for
//! `f32` and `f64`). Evaluation itself never fails: a NaN input or a point where no
//! rule fires yields the engine's fallback value (see [`crate::Evaluation`]).

use core::fmt;

/// Why a membership function, rule base or preset was rejected.
///
/// `param` names the offending parameter exactly as the constructor's documentation
/// spells it (`"a"`, `"b"`, `"sigma"`, `"E"`, `"Dm"`, `"table"`, ...).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FuzzyError {
    /// A parameter is NaN or infinite (or a width computed from two parameters
    /// overflows, then `param` names the width, e.g. `"c - a"`).
    NonFinite {
        /// The offending parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// `param` lies on the wrong side of `bound_param`, e.g. a triangle with `b < a`,
    /// or the paper preset with `Df <= Dm`. Which comparison is required (`>=` or
    /// `>`) is stated by the constructor that returns it.
    Unordered {
        /// The offending parameter.
        param: &'static str,
        /// Its value.
        value: f64,
        /// The parameter it must not precede.
        bound_param: &'static str,
        /// That parameter's value.
        bound: f64,
    },
    /// A parameter that must be strictly positive is zero or negative
    /// (Gaussian `sigma`, the preset's `E` and `Dm`).
    NotPositive {
        /// The offending parameter.
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// A set whose support has zero width: all its defining points coincide
    /// (e.g. `triangle(a, a, a)`). Use [`crate::Membership::singleton`] instead.
    ZeroWidth {
        /// The parameter that closes the empty support (the last one).
        param: &'static str,
        /// Its value.
        value: f64,
    },
    /// A collection that must not be empty is (no rules, no sets).
    Empty {
        /// The empty collection.
        param: &'static str,
    },
    /// More items than the const-generic capacity allows.
    Capacity {
        /// The collection (`"rules"`, `"sets"`).
        param: &'static str,
        /// Items given.
        len: usize,
        /// Capacity of the type.
        capacity: usize,
    },
    /// A rule's antecedent refers to a set that the input does not have.
    SetIndex {
        /// Index of the rule.
        rule: usize,
        /// Index of the input.
        input: usize,
        /// The set index given.
        index: usize,
        /// How many sets that input has.
        sets: usize,
    },
    /// A slice has the wrong length: the inputs and output of a batch evaluation
    /// differ (`"b"`, `"out"`), or the row-major table of a runtime-sized grid does
    /// not have one entry per rule (`"table"`).
    LengthMismatch {
        /// The slice whose length is wrong.
        param: &'static str,
        /// Its length.
        len: usize,
        /// The length expected (that of the first input, or rows x columns).
        expected: usize,
    },
    /// A rule of a runtime-sized rule list does not have one entry per input in its
    /// antecedent (`part: "antecedent"`) or its first-order coefficients
    /// (`part: "coeffs"`).
    RuleArity {
        /// Index of the rule.
        rule: usize,
        /// `"antecedent"` or `"coeffs"`.
        part: &'static str,
        /// Entries given.
        len: usize,
        /// Entries expected: the number of inputs.
        expected: usize,
    },
}

impl fmt::Display for FuzzyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            FuzzyError::NonFinite { param, value } => {
                write!(f, "parameter `{param}` must be finite, got {value}")
            }
            FuzzyError::Unordered {
                param,
                value,
                bound_param,
                bound,
            } => write!(
                f,
                "parameter `{param}` = {value} is out of order with `{bound_param}` = {bound}"
            ),
            FuzzyError::NotPositive { param, value } => {
                write!(f, "parameter `{param}` must be positive, got {value}")
            }
            FuzzyError::ZeroWidth { param, value } => write!(
                f,
                "parameter `{param}` = {value} leaves the set a zero-width support (use a singleton)"
            ),
            FuzzyError::Empty { param } => write!(f, "`{param}` must not be empty"),
            FuzzyError::Capacity {
                param,
                len,
                capacity,
            } => write!(f, "{len} {param} given, capacity is {capacity}"),
            FuzzyError::SetIndex {
                rule,
                input,
                index,
                sets,
            } => write!(
                f,
                "rule {rule} refers to set {index} of input {input}, which has {sets} sets"
            ),
            FuzzyError::LengthMismatch {
                param,
                len,
                expected,
            } => write!(f, "slice `{param}` has length {len}, expected {expected}"),
            FuzzyError::RuleArity {
                rule,
                part,
                len,
                expected,
            } => write!(
                f,
                "rule {rule}: `{part}` has {len} entries, expected one per input ({expected})"
            ),
        }
    }
}

/// `core::error::Error` is stable since Rust 1.81, so the impl needs no `std`;
/// with the `std` feature this is the same trait as `std::error::Error`.
impl core::error::Error for FuzzyError {}
