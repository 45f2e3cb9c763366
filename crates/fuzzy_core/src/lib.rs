//! # fuzzy_core
//!
//! Takagi-Sugeno fuzzy inference in fixed-size arrays: `no_std`, no heap, no
//! `unsafe`, generic over `f32` and `f64` (any [`num_traits::Float`]).
//!
//! * [`Membership`]: triangle, trapezoid, shoulders, singleton, Gaussian, with
//!   validated constructors and the signed zero rule for vertical edges at 0.
//! * [`SugenoGrid`]: complete two-input zero-order rule base (`A x B` table),
//!   product AND, weighted average (eq. 20 of the paper), with an automatic
//!   bilinear fast path for triangular partitions of unity ([`Partition`]).
//! * [`RuleList`]: `N` inputs, arbitrary rules with don't-care antecedents,
//!   zero- or first-order consequents, product or min AND ([`TNorm`]).
//! * [`paper`]: the paper's 5 x 6 controller preset ([`paper_rule_base`]).
//! * [`dynamic`] (feature `alloc`): `DynSugenoGrid` and `DynRuleList`, the same
//!   engines with their sizes chosen at run time (for bindings, configuration files).
//! * [`engine`] (feature `alloc`): a general Takagi-Sugeno engine with fuzzylite 8's
//!   semantics (17 input terms, Constant/Linear outputs, and/or, hedges, weights, every
//!   T-norm and S-norm); [`format`] reads and writes it as fuzzylite FLL and MATLAB FIS;
//!   [`codegen`] exports it as a self-contained `no_std` Rust module or C99 code.
//!
//! Every engine returns a configurable fallback when no rule fires (a NaN input
//! included) and never NaN; `eval_checked` / [`Evaluation::fired`] tell when that
//! happened. Constructors return [`FuzzyError`], a `Copy` enum naming the
//! offending parameter.
//!
//! ```
//! use fuzzy_core::paper_rule_base;
//! let fis = paper_rule_base(1.5_f64, 0.05, 0.15)?;
//! // Big positive error, obstacle far on the right: Table 2 (BP, FR) = -0.1.
//! assert_eq!(fis.eval(2.0, 1.0), -0.1);
//! // Zero error at zero clearance: the sign of d picks CL or CR.
//! assert_eq!(fis.eval(0.0, -0.0), -0.1);
//! assert_eq!(fis.eval(0.0, 0.0), 0.1);
//! assert_eq!(fis.eval(f64::NAN, 0.0), 0.0); // fallback
//! # Ok::<(), fuzzy_core::FuzzyError>(())
//! ```
//!
//! ## Features
//!
//! * `std` (default): links `std` and enables `alloc`. Nothing in the API needs
//!   `std` itself ([`FuzzyError`] implements `core::error::Error`, which `std`
//!   re-exports).
//! * `alloc` (implied by `std`): links `alloc` for the runtime-sized engines of
//!   `dynamic` (`DynSugenoGrid`, `DynRuleList`), which box a const-generic engine.
//!
//! Build with `--no-default-features` for `no_std` targets without a heap: the
//! fixed-size engines need neither `std` nor `alloc`.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "alloc")]
pub mod codegen;
#[cfg(feature = "alloc")]
pub mod dynamic;
pub mod engine;
pub mod error;
pub mod evaluation;
mod float;
#[cfg(feature = "alloc")]
pub mod format;
pub mod grid;
mod kernel;
pub mod membership;
pub mod paper;
pub mod partition;
pub mod rule;
pub mod rule_list;
pub mod tnorm;

#[cfg(feature = "alloc")]
pub use dynamic::{
    DynConsequent, DynEvaluation, DynRule, DynRuleList, DynSugenoGrid, GRID_MAX_SETS,
    RULES_MAX_INPUTS, RULES_MAX_RULES, RULES_MAX_SETS,
};
pub use error::FuzzyError;
pub use evaluation::{Evaluation, GridEvaluation, RuleEvaluation};
pub use grid::SugenoGrid;
pub use membership::Membership;
pub use paper::{paper_rule_base, paper_rule_base_with_table, PaperFis, D_LABELS, E_LABELS};
pub use partition::{Location, Partition};
pub use rule::{Consequent, Rule};
pub use rule_list::RuleList;
pub use tnorm::{ParseTNormError, TNorm};
