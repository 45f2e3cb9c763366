//! Runtime-sized engines (feature `alloc`): the number of inputs, sets and rules is
//! chosen when the rule base is built, not by const generics.
//!
//! * [`DynSugenoGrid`]: a [`SugenoGrid`](crate::SugenoGrid) with `1..=GRID_MAX_SETS`
//!   sets per input.
//! * [`DynRuleList`]: a [`RuleList`](crate::RuleList) with `1..=RULES_MAX_INPUTS`
//!   inputs, up to [`RULES_MAX_SETS`] sets per input and [`RULES_MAX_RULES`] rules,
//!   built from [`DynRule`]s.
//!
//! Both are a thin, size-erased shell: the constructor picks the const-generic engine
//! of the right size once (a `match` over the sizes), boxes it, and every later call
//! is one virtual call into that engine. The numbers are therefore bit for bit those
//! of the const-generic engine, fast paths included; only the heap allocation at
//! construction and the virtual call per evaluation are added. Any const-generic
//! engine, of any size, also converts into its runtime-sized form with `From`.
//!
//! Evaluations with firing strengths return a [`DynEvaluation`]: the weights in a
//! `Vec` (allocated per call), row-major for a grid, one per rule for a rule list.
//!
//! Errors are [`FuzzyError`](crate::FuzzyError)s naming the offending parameter:
//! `Empty` / `Capacity` for missing or too many sets, inputs and rules,
//! `LengthMismatch { param: "table" }` for a table without one entry per rule,
//! `RuleArity` for a rule without one antecedent entry (or coefficient) per input,
//! and whatever the const-generic engine reports for the sets and consequents.

mod evaluation;
mod grid;
mod rules;

pub use evaluation::DynEvaluation;
pub use grid::{DynSugenoGrid, GRID_MAX_SETS};
pub use rules::{
    check_input_count, DynConsequent, DynRule, DynRuleList, RULES_MAX_INPUTS, RULES_MAX_RULES,
    RULES_MAX_SETS,
};
