//! The paper's rule base ([`crate::paper_rule_base`]) as a general [`Engine`], so that it
//! can be written as FLL or FIS and exported as code.
//!
//! Inputs `e` (range `[-E, E]`) and `d` (range `[-Df, Df]`), not range-locked (the
//! shoulders saturate anyway); output `u` (range `[-0.5, 0.5]`, default 0, the paper
//! engine's fallback and the middle of the range, MATLAB's no-rule-fired value). Sets:
//! BN = `Trapezoid -inf -inf -E -E/2`, SN, Z, SP triangles, BP = `Trapezoid E/2 E inf inf`;
//! FL = `Trapezoid -inf -inf -Df -Dm`, L = `Triangle -Df -Dm 0`, CL = `Triangle -Dm 0 0`,
//! CR = `Triangle 0 0 Dm`, R = `Triangle 0 Dm Df`, FR = `Trapezoid Dm Df inf inf`; the nine
//! output singletons as Constants; 30 rules with AlgebraicProduct. The outputs equal
//! the paper engine's to rounding everywhere except at `d = +-0` exactly: FLL and FIS
//! have no signed zero rule, so there CL and CR both fire and the output is the average
//! of the two columns instead of the one the sign of `d` picks.

use super::engine::Engine;
use super::error::EngineError;
use super::norm::TNormKind;
use super::rule::{Antecedent, Conclusion, Proposition, Rule, RuleBlock};
use super::term::{InputTerm, OutputTerm, TermKind};
use super::variable::{InputVariable, OutputVariable};
use crate::paper::{D_LABELS, E_LABELS, LB, LS, LVB, LVS, RB, RS, RVB, RVS, TABLE_2, Z};
use alloc::boxed::Box;
use alloc::vec;
use alloc::vec::Vec;

/// Output singletons and their names, from left very big to right very big.
const OUT: [(&str, f64); 9] = [
    ("LVB", LVB),
    ("LB", LB),
    ("LS", LS),
    ("LVS", LVS),
    ("Z", Z),
    ("RVS", RVS),
    ("RS", RS),
    ("RB", RB),
    ("RVB", RVB),
];

fn term(kind: TermKind, p: &[f64]) -> Result<InputTerm, EngineError> {
    InputTerm::new(kind, p, 1.0)
}

/// The paper's rule base for `E`, `Dm`, `Df` as a general engine (see the module docs).
pub fn paper_engine(e_max: f64, d_m: f64, d_f: f64) -> Result<Engine, EngineError> {
    paper_engine_with_table(e_max, d_m, d_f, &TABLE_2)
}

/// [`crate::paper_rule_base_with_table`] as a general engine: the paper's inputs and sets,
/// rule `(i, j)` concluding `table[i][j]`. An entry equal to one of the paper's nine
/// singletons uses that term (so [`TABLE_2`] gives [`paper_engine`]'s engine); any other
/// value gets its own Constant term `c<row><col>`. The output range spans the entries and
/// 0 (`[-0.5, 0.5]` for Table 2; `[-1, 1]` if every entry is 0).
pub fn paper_engine_with_table(
    e_max: f64,
    d_m: f64,
    d_f: f64,
    table: &[[f64; 6]; 5],
) -> Result<Engine, EngineError> {
    // The checks of the paper preset, with its error messages.
    crate::paper_rule_base_with_table(e_max, d_m, d_f, *table).map_err(EngineError::invalid)?;
    let (inf, h) = (f64::INFINITY, 0.5 * e_max);
    use TermKind::{Trapezoid as Tp, Triangle as Tr};
    let e_sets = [
        term(Tp, &[-inf, -inf, -e_max, -h])?,
        term(Tr, &[-e_max, -h, 0.0])?,
        term(Tr, &[-h, 0.0, h])?,
        term(Tr, &[0.0, h, e_max])?,
        term(Tp, &[h, e_max, inf, inf])?,
    ];
    let d_sets = [
        term(Tp, &[-inf, -inf, -d_f, -d_m])?,
        term(Tr, &[-d_f, -d_m, 0.0])?,
        term(Tr, &[-d_m, 0.0, 0.0])?,
        term(Tr, &[0.0, 0.0, d_m])?,
        term(Tr, &[0.0, d_m, d_f])?,
        term(Tp, &[d_m, d_f, inf, inf])?,
    ];
    let mut e = InputVariable::new("e", -e_max, e_max);
    for (n, t) in E_LABELS.iter().zip(e_sets) {
        e = e.with_term(*n, t);
    }
    let mut d = InputVariable::new("d", -d_f, d_f);
    for (n, t) in D_LABELS.iter().zip(d_sets) {
        d = d.with_term(*n, t);
    }
    let (mut lo, mut hi) = table
        .iter()
        .flatten()
        .fold((0.0_f64, 0.0_f64), |(l, h), &v| (l.min(v), h.max(v)));
    if lo == hi {
        (lo, hi) = (-1.0, 1.0);
    }
    let mut u = OutputVariable::new("u", lo, hi);
    u.default = 0.0;
    let mut names: Vec<(alloc::string::String, f64)> = Vec::new();
    for (n, v) in OUT {
        names.push((n.into(), v));
    }
    for (i, row) in table.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            if !names.iter().any(|(_, c)| c.to_bits() == v.to_bits()) {
                names.push((alloc::format!("c{i}{j}"), v));
            }
        }
    }
    for (n, v) in &names {
        u = u.with_term(n, OutputTerm::Constant(*v));
    }
    let mut block = RuleBlock::new(Some(TNormKind::AlgebraicProduct), None);
    block.name = "table2".into();
    let is = |input, t| {
        Box::new(Antecedent::Is(Proposition {
            input,
            hedges: Vec::new(),
            term: Some(t),
        }))
    };
    for (i, row) in table.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            let o = names
                .iter()
                .position(|(_, c)| c.to_bits() == v.to_bits())
                .ok_or_else(|| EngineError::invalid("table entry without a term"))?;
            block.rules.push(Rule {
                antecedent: Antecedent::And(is(0, i), is(1, j)),
                conclusions: vec![Conclusion {
                    output: 0,
                    hedges: Vec::new(),
                    term: o,
                }],
                weight: 1.0,
            });
        }
    }
    Engine::new("paper", vec![e, d], vec![u], vec![block])
}
