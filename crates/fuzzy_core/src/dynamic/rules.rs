//! [`DynRuleList`]: a [`RuleList`] whose number of inputs is chosen at run time, and
//! its runtime-sized rules ([`DynRule`], [`DynConsequent`]).

use super::evaluation::DynEvaluation;
use crate::error::FuzzyError;
use crate::membership::Membership;
use crate::rule::{Consequent, Rule};
use crate::rule_list::RuleList;
use crate::tnorm::TNorm;
use alloc::boxed::Box;
use alloc::vec::Vec;
use core::fmt;
use num_traits::Float;

/// Largest number of inputs that [`DynRuleList::new`] accepts (every count `1..=4`
/// is compiled in).
pub const RULES_MAX_INPUTS: usize = 4;
/// Largest number of sets per input that [`DynRuleList::new`] accepts.
pub const RULES_MAX_SETS: usize = 16;
/// Largest number of rules that [`DynRuleList::new`] accepts.
pub const RULES_MAX_RULES: usize = 256;

/// The first check of [`DynRuleList::new`]: `inputs` (the number of set lists) is in
/// `1..=RULES_MAX_INPUTS`. For a caller that needs the count before it can build the
/// rules (a parser checking each rule's arity) and wants this error first.
///
/// # Errors
/// `Empty { param: "sets" }` for 0, `Capacity { param: "inputs", capacity:
/// RULES_MAX_INPUTS }` above the limit.
pub fn check_input_count(inputs: usize) -> Result<(), FuzzyError> {
    if inputs == 0 {
        return Err(FuzzyError::Empty { param: "sets" });
    }
    if inputs > RULES_MAX_INPUTS {
        return Err(FuzzyError::Capacity {
            param: "inputs",
            len: inputs,
            capacity: RULES_MAX_INPUTS,
        });
    }
    Ok(())
}

/// The engine [`DynRuleList::new`] builds for `N` inputs.
type Engine<T, const N: usize> = RuleList<T, N, RULES_MAX_SETS, RULES_MAX_RULES>;

/// The "then" part of a [`DynRule`]: [`Consequent`] with one coefficient per input
/// in a `Vec`.
#[derive(Clone, Debug, PartialEq)]
pub enum DynConsequent<T> {
    /// Zero order: `y = c`.
    Constant(T),
    /// First order: `y = bias + sum_n coeffs[n] x_n` (terms with a zero coefficient
    /// skipped, as in [`Consequent::Affine`]).
    Affine {
        /// `c_0`.
        bias: T,
        /// `c_1 ..= c_N`, one per input.
        coeffs: Vec<T>,
    },
}

/// A rule whose antecedent has one entry per input of a [`DynRuleList`]:
/// "if `x_0` is `S_0[antecedent[0]]` and ... then `consequent`"; `None` means the
/// rule does not care about that input. The runtime-sized form of [`Rule`].
#[derive(Clone, Debug, PartialEq)]
pub struct DynRule<T> {
    /// One optional set index per input.
    pub antecedent: Vec<Option<usize>>,
    /// The rule's output.
    pub consequent: DynConsequent<T>,
}

impl<T> DynRule<T> {
    /// Zero-order rule `... then y = c`.
    pub fn constant(antecedent: Vec<Option<usize>>, c: T) -> Self {
        DynRule {
            antecedent,
            consequent: DynConsequent::Constant(c),
        }
    }

    /// First-order rule `... then y = bias + sum coeffs[n] x_n`.
    pub fn affine(antecedent: Vec<Option<usize>>, bias: T, coeffs: Vec<T>) -> Self {
        DynRule {
            antecedent,
            consequent: DynConsequent::Affine { bias, coeffs },
        }
    }

    /// `RuleArity` unless the antecedent (and the coefficients, if first order) have
    /// `inputs` entries; `rule` is this rule's index, for the error.
    fn check_arity(&self, rule: usize, inputs: usize) -> Result<(), FuzzyError> {
        let coeffs = match &self.consequent {
            DynConsequent::Constant(_) => None,
            DynConsequent::Affine { coeffs, .. } => Some(coeffs.len()),
        };
        for (part, len) in [
            ("antecedent", Some(self.antecedent.len())),
            ("coeffs", coeffs),
        ] {
            match len {
                Some(len) if len != inputs => {
                    return Err(FuzzyError::RuleArity {
                        rule,
                        part,
                        len,
                        expected: inputs,
                    })
                }
                _ => {}
            }
        }
        Ok(())
    }
}

impl<T: Copy, const N: usize> From<Rule<T, N>> for DynRule<T> {
    fn from(rule: Rule<T, N>) -> Self {
        DynRule {
            antecedent: rule.antecedent.to_vec(),
            consequent: match rule.consequent {
                Consequent::Constant(c) => DynConsequent::Constant(c),
                Consequent::Affine { bias, coeffs } => DynConsequent::Affine {
                    bias,
                    coeffs: coeffs.to_vec(),
                },
            },
        }
    }
}

/// `x` as an array of the engine's input count.
///
/// # Panics
/// If `x.len() != N`.
#[inline(always)]
fn inputs<T: Copy, const N: usize>(x: &[T]) -> [T; N] {
    match x.try_into() {
        Ok(a) => a,
        Err(_) => panic!("{} inputs given to a rule list of {N} inputs", x.len()),
    }
}

/// The size-erased interface of `RuleList<T, N, S, R>`: one method per operation,
/// each a direct call of the engine's own.
trait RuleEngine<T>: fmt::Debug + Send + Sync {
    fn n_inputs(&self) -> usize;
    fn sets(&self, n: usize) -> Option<&[Membership<T>]>;
    fn rule_count(&self) -> usize;
    fn rules(&self) -> Vec<DynRule<T>>;
    fn tnorm(&self) -> TNorm;
    fn fallback(&self) -> T;
    fn set_fallback(&mut self, fallback: T) -> Result<(), FuzzyError>;
    fn eval(&self, x: &[T]) -> T;
    fn eval_checked(&self, x: &[T]) -> Option<T>;
    fn eval_with_weights(&self, x: &[T]) -> DynEvaluation<T>;
    fn boxed_clone(&self) -> Box<dyn RuleEngine<T>>;
}

impl<T, const N: usize, const S: usize, const R: usize> RuleEngine<T> for RuleList<T, N, S, R>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    fn n_inputs(&self) -> usize {
        N
    }
    fn sets(&self, n: usize) -> Option<&[Membership<T>]> {
        RuleList::sets(self, n)
    }
    fn rule_count(&self) -> usize {
        RuleList::rules(self).len()
    }
    fn rules(&self) -> Vec<DynRule<T>> {
        RuleList::rules(self)
            .iter()
            .map(|&r| DynRule::from(r))
            .collect()
    }
    fn tnorm(&self) -> TNorm {
        RuleList::tnorm(self)
    }
    fn fallback(&self) -> T {
        RuleList::fallback(self)
    }
    fn set_fallback(&mut self, fallback: T) -> Result<(), FuzzyError> {
        *self = RuleList::with_fallback(*self, fallback)?;
        Ok(())
    }
    fn eval(&self, x: &[T]) -> T {
        RuleList::eval(self, inputs(x))
    }
    fn eval_checked(&self, x: &[T]) -> Option<T> {
        RuleList::eval_checked(self, inputs(x))
    }
    fn eval_with_weights(&self, x: &[T]) -> DynEvaluation<T> {
        let e = RuleList::eval_with_weights(self, inputs(x));
        DynEvaluation {
            output: e.output,
            weights: e.weights[..RuleList::rules(self).len()].to_vec(),
            weight_sum: e.weight_sum,
            fired: e.fired,
        }
    }
    fn boxed_clone(&self) -> Box<dyn RuleEngine<T>> {
        Box::new(*self)
    }
}

/// A general Takagi-Sugeno rule base, [`RuleList`], with `1..=RULES_MAX_INPUTS`
/// inputs chosen at run time, up to [`RULES_MAX_SETS`] sets per input and
/// [`RULES_MAX_RULES`] rules.
///
/// Rule `r` fires with strength `w_r = AND_n mu_{n, antecedent[n]}(x_n)` (the
/// [`TNorm`], don't-care inputs skipped) and the output is the weighted average of
/// the consequents (eq. 20). Every evaluation is one virtual call into the
/// `RuleList<T, N, RULES_MAX_SETS, RULES_MAX_RULES>` of the matching `N`, so results
/// are bit for bit those of that engine (same fallback when no rule fires, never
/// NaN). Cost per evaluation: the engine's (one membership per set, `rules * N`
/// t-norm operations, one consequent per firing rule, one division).
///
/// ```
/// use fuzzy_core::{DynRule, DynRuleList, Membership, TNorm};
/// let sets = vec![
///     Membership::left_shoulder(-1.0, 1.0)?,
///     Membership::right_shoulder(-1.0, 1.0)?,
/// ];
/// let rules = [
///     DynRule::constant(vec![Some(0), None], -1.0),
///     DynRule::affine(vec![Some(1), None], 0.0, vec![0.0, 2.0]),
/// ];
/// let list = DynRuleList::new(&[sets.clone(), sets], &rules, TNorm::Product)?;
/// assert_eq!(list.n_inputs(), 2);
/// assert_eq!(list.eval(&[0.0, 1.5]), 0.5 * -1.0 + 0.5 * 3.0);
/// # Ok::<(), fuzzy_core::FuzzyError>(())
/// ```
pub struct DynRuleList<T> {
    engine: Box<dyn RuleEngine<T>>,
}

/// The engine for `N = sets.len()` inputs (checked by the caller), every rule's
/// arity checked too.
fn build<T, S, const N: usize>(
    sets: &[S],
    rules: &[DynRule<T>],
    tnorm: TNorm,
) -> Result<Box<dyn RuleEngine<T>>, FuzzyError>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
    S: AsRef<[Membership<T>]>,
{
    let set_refs: [&[Membership<T>]; N] = core::array::from_fn(|n| sets[n].as_ref());
    let sized: Vec<Rule<T, N>> = rules
        .iter()
        .map(|r| {
            let antecedent: [Option<usize>; N] = inputs(&r.antecedent);
            match &r.consequent {
                DynConsequent::Constant(c) => Rule::constant(antecedent, *c),
                DynConsequent::Affine { bias, coeffs } => {
                    Rule::affine(antecedent, *bias, inputs(coeffs))
                }
            }
        })
        .collect();
    Ok(Box::new(Engine::<T, N>::new(set_refs, &sized, tnorm)?))
}

impl<T> DynRuleList<T>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    /// Builds the rule base: `sets[n]` are the sets of input `n` (anything that is a
    /// slice of [`Membership`]: `Vec`, array, `&[..]`), `rules` refer to them by
    /// index. The fallback is 0. Cost: one heap allocation of the sized engine (a few
    /// tens of kB for `f64`: the engine reserves all [`RULES_MAX_RULES`] slots) plus
    /// one temporary `Vec` of the rules in sized form.
    ///
    /// # Errors
    /// Checked in this order: [`check_input_count`] (`Empty { param: "sets" }` for no
    /// inputs, `Capacity { param: "inputs" }`), `RuleArity` for
    /// the first rule whose antecedent or coefficients do not have one entry per
    /// input, then the errors of [`RuleList::new`]: `Capacity { param: "sets" }`
    /// (over [`RULES_MAX_SETS`]), an invalid set, `Empty { param: "rules" }`,
    /// `Capacity { param: "rules" }` (over [`RULES_MAX_RULES`]), `SetIndex`,
    /// `NonFinite { param: "consequent" }`.
    pub fn new<S: AsRef<[Membership<T>]>>(
        sets: &[S],
        rules: &[DynRule<T>],
        tnorm: TNorm,
    ) -> Result<Self, FuzzyError> {
        let n = sets.len();
        check_input_count(n)?;
        for (r, rule) in rules.iter().enumerate() {
            rule.check_arity(r, n)?;
        }
        let engine = match n {
            1 => build::<T, S, 1>(sets, rules, tnorm),
            2 => build::<T, S, 2>(sets, rules, tnorm),
            3 => build::<T, S, 3>(sets, rules, tnorm),
            _ => build::<T, S, 4>(sets, rules, tnorm),
        }?;
        Ok(DynRuleList { engine })
    }

    /// Sets the value returned when no rule fires.
    ///
    /// # Errors
    /// `NonFinite { param: "fallback" }`.
    pub fn with_fallback(mut self, fallback: T) -> Result<Self, FuzzyError> {
        self.engine.set_fallback(fallback)?;
        Ok(self)
    }

    /// The value returned when no rule fires.
    pub fn fallback(&self) -> T {
        self.engine.fallback()
    }

    /// The t-norm used for AND.
    pub fn tnorm(&self) -> TNorm {
        self.engine.tnorm()
    }

    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.engine.n_inputs()
    }

    /// The sets of input `n`, or `None` if `n >= n_inputs()`.
    pub fn sets(&self, n: usize) -> Option<&[Membership<T>]> {
        self.engine.sets(n)
    }

    /// Number of rules.
    pub fn rule_count(&self) -> usize {
        self.engine.rule_count()
    }

    /// The rules, in order, as given to the constructor. Allocates them.
    pub fn rules(&self) -> Vec<DynRule<T>> {
        self.engine.rules()
    }

    /// Output at inputs `x`, as [`RuleList::eval`]; the fallback if no rule fires.
    /// Never NaN. Cost: one virtual call on top of the engine's.
    ///
    /// # Panics
    /// If `x.len() != n_inputs()`.
    #[inline]
    pub fn eval(&self, x: &[T]) -> T {
        self.engine.eval(x)
    }

    /// Like [`eval`](Self::eval), but `None` when no rule fires (or the weighted
    /// average is undefined).
    ///
    /// # Panics
    /// If `x.len() != n_inputs()`.
    #[inline]
    pub fn eval_checked(&self, x: &[T]) -> Option<T> {
        self.engine.eval_checked(x)
    }

    /// Output, every rule's firing strength (`weights[r]`, one per rule) and their
    /// sum. Allocates the weights.
    ///
    /// # Panics
    /// If `x.len() != n_inputs()`.
    pub fn eval_with_weights(&self, x: &[T]) -> DynEvaluation<T> {
        self.engine.eval_with_weights(x)
    }
}

impl<T, const N: usize, const S: usize, const R: usize> From<RuleList<T, N, S, R>>
    for DynRuleList<T>
where
    T: Float + fmt::Debug + Send + Sync + 'static,
{
    /// Boxes a rule list of any size (also above the `RULES_MAX_*` limits, which only
    /// bound [`DynRuleList::new`]).
    fn from(list: RuleList<T, N, S, R>) -> Self {
        DynRuleList {
            engine: Box::new(list),
        }
    }
}

impl<T> Clone for DynRuleList<T> {
    fn clone(&self) -> Self {
        DynRuleList {
            engine: self.engine.boxed_clone(),
        }
    }
}

impl<T> fmt::Debug for DynRuleList<T> {
    /// The boxed engine's `Debug`: `RuleList { sets: .., rules: .., .. }`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&*self.engine, f)
    }
}
