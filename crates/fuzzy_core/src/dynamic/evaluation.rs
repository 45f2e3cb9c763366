//! [`DynEvaluation`]: what the runtime-sized engines' `eval_with_weights` returns.

use crate::evaluation::Evaluation;
use alloc::vec::Vec;

/// Result of `eval_with_weights` on a runtime-sized engine: the firing strengths in a
/// `Vec`, row-major `[i * cols + j]` for a [`DynSugenoGrid`](super::DynSugenoGrid), `[r]`
/// per rule for a [`DynRuleList`](super::DynRuleList) (exactly one entry per rule, no
/// unused slots).
pub type DynEvaluation<T> = Evaluation<T, Vec<T>>;
