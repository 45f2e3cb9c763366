//! [`Engine`]: validation at construction and fuzzylite 8's Takagi-Sugeno evaluation.
//!
//! One evaluation, exactly as fuzzylite's `Engine.process` with the General activation:
//!
//! 1. each input is clamped into its range if it locks it (`np.clip`: NaN stays NaN);
//! 2. every rule of every enabled block, in order: degree = weight x antecedent (a
//!    proposition on a disabled input is 0; hedges apply right to left; `any` is 1);
//!    each conclusion on an enabled output applies its hedges to the degree (the
//!    modified degree carries over to later conclusions) and activates its term;
//! 3. each activation is stored as fuzzylite's `Activated` stores it (NaN and -inf
//!    become 0, +inf 1); per output, the activations of one term are aggregated in rule
//!    order (the first as is, each further one with the output's aggregation, or summed
//!    without one), the result stored the same way;
//! 4. the terms are visited in the order they were first activated: `z` = the term's
//!    value (Linear: at the clamped inputs), `sum(w z) / sum(w)` (WeightedAverage) or
//!    `(sum(w z) / sum(w)) sum(w)` (WeightedSum); NaN if no term was activated or all
//!    weights are 0;
//! 5. a NaN value becomes the output's default (if the default is not NaN), then the
//!    value is clamped into the range if the output locks it. A disabled output is NaN.

use super::error::EngineError;
use super::kernels;
use super::program::Programs;
use super::rule::RuleBlock;
use super::variable::{Defuzzifier, InputVariable, OutputVariable};
use alloc::format;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;

/// Most inputs an engine may have.
pub const MAX_INPUTS: usize = 8;

/// A validated Takagi-Sugeno engine (see the module documentation for its semantics).
#[derive(Clone, Debug, PartialEq)]
pub struct Engine {
    name: String,
    inputs: Vec<InputVariable>,
    outputs: Vec<OutputVariable>,
    blocks: Vec<RuleBlock>,
    /// Per output, its term indices in order of first activation.
    order: Vec<Vec<usize>>,
    /// Offset of each output's terms in the flat scratch arrays.
    offsets: Vec<usize>,
    /// Offset of each input's terms in `Scratch::mu`.
    input_offsets: Vec<usize>,
    /// The antecedents as postfix programs.
    programs: Programs,
}

/// Reusable buffers of [`Engine::evaluate_with`].
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    degree: Vec<f64>,
    seen: Vec<bool>,
    x: Vec<f64>,
    /// Every input term's membership at the clamped inputs, flat by input.
    mu: Vec<f64>,
    stack: Vec<f64>,
}

fn check_names<'a>(
    names: impl Iterator<Item = &'a str>,
    what: &'static str,
) -> Result<(), EngineError> {
    let mut seen: Vec<&str> = Vec::new();
    for n in names {
        if !is_identifier(n) {
            return Err(EngineError::invalid(format_args!(
                "{what} name '{n}' is not an identifier (letters, digits, '_', not starting with a digit)"
            )));
        }
        if seen.contains(&n) {
            return Err(EngineError::Duplicate {
                line: None,
                what,
                name: n.into(),
            });
        }
        seen.push(n);
    }
    Ok(())
}

/// A name as fuzzylite's importers make it (`Op.as_identifier`): characters other than
/// ASCII letters, digits and `_` dropped, `_` for an empty result, `_` prefixed to a
/// leading digit (`"Food-Quality"` -> `"FoodQuality"`, `"1st"` -> `"_1st"`).
pub fn as_identifier(s: &str) -> String {
    let mut out: String = s
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    if out.is_empty() {
        out.push('_');
    }
    if out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// fuzzylite's identifiers: ASCII letters, digits and `_`, not starting with a digit.
pub fn is_identifier(s: &str) -> bool {
    !s.is_empty()
        && !s.starts_with(|c: char| c.is_ascii_digit())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl Engine {
    /// Validates and builds an engine: 1 to [`MAX_INPUTS`] inputs, at least one output,
    /// identifiers as names, unique across all variables and within each variable's terms;
    /// Linear terms with one coefficient per input; rules referring to existing
    /// variables and terms, `any` only as the last hedge of a proposition without term,
    /// a conjunction (disjunction) in every block whose rules use `and` (`or`), finite
    /// weights, at least one conclusion per rule.
    pub fn new(
        name: impl Into<String>,
        inputs: Vec<InputVariable>,
        outputs: Vec<OutputVariable>,
        blocks: Vec<RuleBlock>,
    ) -> Result<Self, EngineError> {
        let n = inputs.len();
        if n == 0 || n > MAX_INPUTS {
            return Err(EngineError::Capacity {
                what: "inputs",
                len: n,
                min: 1,
                max: MAX_INPUTS,
            });
        }
        if outputs.is_empty() {
            return Err(EngineError::Capacity {
                what: "outputs",
                len: 0,
                min: 1,
                max: usize::MAX,
            });
        }
        check_names(
            inputs
                .iter()
                .map(|v| v.name.as_str())
                .chain(outputs.iter().map(|v| v.name.as_str())),
            "variable",
        )?;
        for v in &inputs {
            check_names(v.terms.iter().map(|t| t.0.as_str()), "term")?;
            if v.minimum.is_nan() || v.maximum.is_nan() {
                return Err(EngineError::invalid(format_args!(
                    "input '{}': range must not be NaN",
                    v.name
                )));
            }
        }
        for v in &outputs {
            check_names(v.terms.iter().map(|t| t.0.as_str()), "term")?;
            if v.minimum.is_nan() || v.maximum.is_nan() {
                return Err(EngineError::invalid(format_args!(
                    "output '{}': range must not be NaN",
                    v.name
                )));
            }
            for (tn, t) in &v.terms {
                match t {
                    super::term::OutputTerm::Constant(c) if c.is_nan() => {
                        return Err(EngineError::invalid(format_args!(
                            "output '{}', term '{tn}': Constant must not be NaN",
                            v.name
                        )))
                    }
                    super::term::OutputTerm::Linear { coefficients, .. }
                        if coefficients.len() != n =>
                    {
                        return Err(EngineError::invalid(format_args!(
                            "output '{}', term '{tn}': Linear needs {n} coefficients (one per input) and an optional constant, got {}",
                            v.name,
                            coefficients.len()
                        )))
                    }
                    _ => {}
                }
            }
        }
        let mut order: Vec<Vec<usize>> = vec![Vec::new(); outputs.len()];
        for b in &blocks {
            for (ri, r) in b.rules.iter().enumerate() {
                let bad =
                    |m: String| Err(EngineError::invalid(format_args!("rule {}: {m}", ri + 1)));
                if r.antecedent.uses(true) && b.conjunction.is_none() {
                    return bad("uses 'and' but its rule block has no conjunction".into());
                }
                if r.antecedent.uses(false) && b.disjunction.is_none() {
                    return bad("uses 'or' but its rule block has no disjunction".into());
                }
                if !r.weight.is_finite() {
                    return bad(format!("weight {} is not finite", r.weight));
                }
                if r.conclusions.is_empty() {
                    return bad("has no conclusion".into());
                }
                for p in r.antecedent.propositions() {
                    let Some(var) = inputs.get(p.input) else {
                        return bad(format!("input {} does not exist", p.input));
                    };
                    let any_last = p.hedges.last() == Some(&super::hedge::Hedge::Any);
                    let any_elsewhere = p
                        .hedges
                        .iter()
                        .rev()
                        .skip(1)
                        .any(|h| *h == super::hedge::Hedge::Any);
                    if any_elsewhere || any_last != p.term.is_none() {
                        return bad(
                            "'any' must be the last hedge, and only then the term is left out"
                                .into(),
                        );
                    }
                    if let Some(t) = p.term {
                        if t >= var.terms.len() {
                            return bad(format!("term {t} of input '{}' does not exist", var.name));
                        }
                    }
                }
                for c in &r.conclusions {
                    let Some(var) = outputs.get(c.output) else {
                        return bad(format!("output {} does not exist", c.output));
                    };
                    if c.term >= var.terms.len() {
                        return bad(format!(
                            "term {} of output '{}' does not exist",
                            c.term, var.name
                        ));
                    }
                    if b.enabled && var.enabled && !order[c.output].contains(&c.term) {
                        order[c.output].push(c.term);
                    }
                }
            }
        }
        let mut offsets = Vec::with_capacity(outputs.len());
        let mut total = 0;
        for o in &outputs {
            offsets.push(total);
            total += o.terms.len();
        }
        let mut input_offsets = Vec::with_capacity(inputs.len());
        let mut total = 0;
        for v in &inputs {
            input_offsets.push(total);
            total += v.terms.len();
        }
        let programs = Programs::new(&inputs, &input_offsets, &blocks);
        Ok(Engine {
            programs,
            input_offsets,
            name: name.into(),
            inputs,
            outputs,
            blocks,
            order,
            offsets,
        })
    }

    /// The engine's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The input variables.
    pub fn inputs(&self) -> &[InputVariable] {
        &self.inputs
    }
    /// The output variables.
    pub fn outputs(&self) -> &[OutputVariable] {
        &self.outputs
    }
    /// The rule blocks.
    pub fn blocks(&self) -> &[RuleBlock] {
        &self.blocks
    }
    /// Per output, its term indices in the order they are first activated (the order of
    /// the weighted sums).
    pub fn activation_order(&self) -> &[Vec<usize>] {
        &self.order
    }
    /// Index of the input named `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| v.name == name)
    }
    /// Index of the output named `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|v| v.name == name)
    }

    /// Evaluates one point: `x` has one value per input, `out` one per output. Returns,
    /// per output in a bit mask, whether something fired (bit `j` set: output `j`'s
    /// defuzzified value was not NaN before the default was applied).
    pub fn evaluate_into(&self, x: &[f64], out: &mut [f64]) -> Result<u64, EngineError> {
        let mut s = Scratch::default();
        self.evaluate_with(x, out, &mut s)
    }

    /// [`Engine::evaluate_into`] with caller-owned buffers (no allocation after the first
    /// call with a given `scratch`).
    pub fn evaluate_with(
        &self,
        x: &[f64],
        out: &mut [f64],
        s: &mut Scratch,
    ) -> Result<u64, EngineError> {
        if x.len() != self.inputs.len() || out.len() != self.outputs.len() {
            return Err(EngineError::invalid(format_args!(
                "expected {} inputs and {} outputs, got {} and {}",
                self.inputs.len(),
                self.outputs.len(),
                x.len(),
                out.len()
            )));
        }
        Ok(self.eval_unchecked(x, out, s))
    }

    /// Evaluates one point, returning one value per output: NaN where nothing fired and
    /// the output has no default (see [`Engine::evaluate_into`] for the fired mask).
    pub fn evaluate(&self, x: &[f64]) -> Result<Vec<f64>, EngineError> {
        let mut out = vec![0.0; self.outputs.len()];
        self.evaluate_into(x, &mut out)?;
        Ok(out)
    }

    fn eval_unchecked(&self, x: &[f64], out: &mut [f64], s: &mut Scratch) -> u64 {
        let total = self.offsets.last().copied().unwrap_or(0)
            + self.outputs.last().map_or(0, |o| o.terms.len());
        s.degree.clear();
        s.degree.resize(total, 0.0);
        s.seen.clear();
        s.seen.resize(total, false);
        s.x.clear();
        s.x.extend(self.inputs.iter().zip(x).map(|(v, &xi)| {
            if v.lock_range {
                kernels::clip(xi, v.minimum, v.maximum)
            } else {
                xi
            }
        }));
        // Each membership once (a proposition's value is the same function of the same x).
        s.mu.clear();
        for (v, &xi) in self.inputs.iter().zip(&s.x) {
            s.mu.extend(v.terms.iter().map(|(_, t)| t.membership(xi)));
        }
        let mut k = 0;
        for b in self.blocks.iter().filter(|b| b.enabled) {
            for r in &b.rules {
                let mut w = r.weight * self.programs.run(k, &s.mu, &mut s.stack);
                k += 1;
                for c in &r.conclusions {
                    let o = &self.outputs[c.output];
                    if !o.enabled {
                        continue;
                    }
                    for h in c.hedges.iter().rev() {
                        w = h.apply(w);
                    }
                    // fuzzylite stores activations through `Activated.degree`'s setter
                    // (NaN and -inf -> 0, +inf -> 1), aggregated degrees too.
                    let a = kernels::activation(w);
                    let k = self.offsets[c.output] + c.term;
                    if s.seen[k] {
                        s.degree[k] = kernels::activation(match o.aggregation {
                            Some(agg) => agg.compute(s.degree[k], a),
                            None => s.degree[k] + a,
                        });
                    } else {
                        s.seen[k] = true;
                        s.degree[k] = a;
                    }
                }
            }
        }
        let mut fired = 0u64;
        for (j, o) in self.outputs.iter().enumerate() {
            if !o.enabled {
                out[j] = f64::NAN;
                continue;
            }
            let order = &self.order[j];
            let mut ws = if order.is_empty() { f64::NAN } else { 0.0 };
            let mut sw = 0.0;
            for &t in order {
                let w = s.degree[self.offsets[j] + t];
                let z = o.terms[t].1.value(&s.x);
                ws += w * z;
                sw += w;
            }
            let mut y = match o.defuzzifier {
                Defuzzifier::WeightedAverage => kernels::weighted_average(ws, sw),
                Defuzzifier::WeightedSum => kernels::weighted_sum(ws, sw),
            };
            if y.is_nan() {
                if !o.default.is_nan() {
                    y = o.default;
                }
            } else if j < 64 {
                fired |= 1 << j;
            }
            if o.lock_range {
                y = kernels::clip(y, o.minimum, o.maximum);
            }
            out[j] = y;
        }
        fired
    }
}
