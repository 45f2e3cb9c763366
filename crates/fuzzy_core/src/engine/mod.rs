//! A general Takagi-Sugeno engine with fuzzylite 8's semantics (feature `alloc`, except
//! [`kernels`] and [`math`], which are plain `core` and are also what exported code is
//! made of).
//!
//! * [`term`]: the 17 input terms of fuzzylite ([`TermKind`], [`InputTerm`]) with their
//!   parameter orders and optional height; the output terms Constant and Linear
//!   ([`OutputTerm`]);
//! * [`norm`]: every T-norm ([`TNormKind`]) and S-norm ([`SNormKind`]) of fuzzylite 8;
//! * [`hedge`]: `any`, `not`, `very`, `somewhat`, `extremely`, `seldom` ([`Hedge`]);
//! * [`rule`]: rules with `and`/`or`, hedges and weights, in rule blocks;
//! * [`variable`]: input and output variables (range locking, default, aggregation,
//!   WeightedAverage / WeightedSum);
//! * [`engine`](Engine): validation and the evaluation; [`paper_engine`]: the paper's
//!   rule base as such an engine;
//! * [`kernels`], [`math`]: the scalar formulas and the `exp`/`ln`/`pow`/`cos`/`sqrt` they
//!   use, self-contained so that code export can copy them.
//!
//! The engine is read from and written to fuzzylite's FLL and MATLAB's FIS text by
//! [`crate::format`], and turned into `no_std` Rust or C99 by [`crate::codegen`].
//!
//! ```
//! use fuzzy_core::engine::*;
//! let x = InputVariable::new("x", 0.0, 1.0)
//!     .with_term("low", InputTerm::new(TermKind::Ramp, &[1.0, 0.0], 1.0)?)
//!     .with_term("high", InputTerm::new(TermKind::Ramp, &[0.0, 1.0], 1.0)?);
//! let y = OutputVariable::new("y", 0.0, 10.0)
//!     .with_term("small", OutputTerm::Constant(2.0))
//!     .with_term("big", OutputTerm::Constant(8.0));
//! let rule = |t, o| Rule {
//!     antecedent: Antecedent::Is(Proposition { input: 0, hedges: vec![], term: Some(t) }),
//!     conclusions: vec![Conclusion { output: 0, hedges: vec![], term: o }],
//!     weight: 1.0,
//! };
//! let mut block = RuleBlock::new(None, None);
//! block.rules = vec![rule(0, 0), rule(1, 1)];
//! let engine = Engine::new("demo", vec![x], vec![y], vec![block])?;
//! assert_eq!(engine.evaluate(&[0.25])?, vec![0.75 * 2.0 + 0.25 * 8.0]);
//! # Ok::<(), EngineError>(())
//! ```

#[cfg(feature = "alloc")]
#[allow(clippy::module_inception)]
mod engine;
#[cfg(feature = "alloc")]
mod error;
#[cfg(feature = "alloc")]
pub mod hedge;
pub mod kernels;
pub mod math;
#[cfg(feature = "alloc")]
pub mod norm;
#[cfg(feature = "alloc")]
mod paper;
#[cfg(feature = "alloc")]
mod program;
#[cfg(feature = "alloc")]
pub mod rule;
#[cfg(feature = "alloc")]
pub mod term;
#[cfg(feature = "alloc")]
pub mod variable;

#[cfg(feature = "alloc")]
pub use engine::{as_identifier, is_identifier, Engine, Scratch, MAX_INPUTS};
#[cfg(feature = "alloc")]
pub use error::EngineError;
#[cfg(feature = "alloc")]
pub use hedge::Hedge;
#[cfg(feature = "alloc")]
pub use norm::{SNormKind, TNormKind};
#[cfg(feature = "alloc")]
pub use paper::{paper_engine, paper_engine_with_table};
#[cfg(feature = "alloc")]
pub use rule::{Antecedent, Conclusion, Proposition, Rule, RuleBlock};
#[cfg(feature = "alloc")]
pub use term::{InputTerm, OutputTerm, TermKind};
#[cfg(feature = "alloc")]
pub use variable::{Defuzzifier, InputVariable, OutputVariable};
