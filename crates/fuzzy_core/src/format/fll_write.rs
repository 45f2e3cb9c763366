//! Writing an engine as FLL, in the layout of fuzzylite 8's `FllExporter` (numbers in
//! their shortest round-trip form instead of fuzzylite's 3 decimals, so reading the text
//! back gives the same engine bit for bit).

use super::number::write as num;
use super::rule_text::write_rule;
use crate::engine::{Engine, OutputTerm};
use alloc::string::String;
use core::fmt::Write;

fn onoff(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// The engine as FLL text.
pub fn to_fll(e: &Engine) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "Engine: {}", e.name());
    for v in e.inputs() {
        let _ = writeln!(s, "InputVariable: {}", v.name);
        let _ = writeln!(s, "  enabled: {}", onoff(v.enabled));
        let _ = writeln!(s, "  range: {} {}", num(v.minimum), num(v.maximum));
        let _ = writeln!(s, "  lock-range: {}", onoff(v.lock_range));
        for (n, t) in &v.terms {
            let _ = write!(s, "  term: {n} {}", t.kind().name());
            for p in t.params() {
                let _ = write!(s, " {}", num(*p));
            }
            if t.height() != 1.0 {
                let _ = write!(s, " {}", num(t.height()));
            }
            s.push('\n');
        }
    }
    for v in e.outputs() {
        let _ = writeln!(s, "OutputVariable: {}", v.name);
        let _ = writeln!(s, "  enabled: {}", onoff(v.enabled));
        let _ = writeln!(s, "  range: {} {}", num(v.minimum), num(v.maximum));
        let _ = writeln!(s, "  lock-range: {}", onoff(v.lock_range));
        let _ = writeln!(
            s,
            "  aggregation: {}",
            v.aggregation.map_or("none", |a| a.name())
        );
        let _ = writeln!(s, "  defuzzifier: {} TakagiSugeno", v.defuzzifier.name());
        let _ = writeln!(s, "  default: {}", num(v.default));
        let _ = writeln!(s, "  lock-previous: false");
        for (n, t) in &v.terms {
            match t {
                OutputTerm::Constant(c) => {
                    let _ = writeln!(s, "  term: {n} Constant {}", num(*c));
                }
                OutputTerm::Linear {
                    coefficients,
                    constant,
                } => {
                    let _ = write!(s, "  term: {n} Linear");
                    for c in coefficients {
                        let _ = write!(s, " {}", num(*c));
                    }
                    let _ = writeln!(s, " {}", num(*constant));
                }
            }
        }
    }
    for b in e.blocks() {
        let _ = writeln!(s, "RuleBlock: {}", b.name);
        let _ = writeln!(s, "  enabled: {}", onoff(b.enabled));
        let _ = writeln!(
            s,
            "  conjunction: {}",
            b.conjunction.map_or("none", |t| t.name())
        );
        let _ = writeln!(
            s,
            "  disjunction: {}",
            b.disjunction.map_or("none", |t| t.name())
        );
        let _ = writeln!(
            s,
            "  implication: {}",
            b.implication.map_or("none", |t| t.name())
        );
        let _ = writeln!(s, "  activation: General");
        for r in &b.rules {
            let _ = writeln!(s, "  rule: {}", write_rule(r, e.inputs(), e.outputs()));
        }
    }
    s
}
