//! Writing an engine as MATLAB `.fis` text. Refused by name ([`EngineError::Unsupported`])
//! when the FIS format cannot carry a feature: more than one (or a disabled) rule block,
//! a rule mixing `and` and `or` or not a left-to-right chain, an input used twice in a
//! rule, hedges other than fuzzylite's FIS codes, terms with a
//! height, range locking, disabled variables, an aggregation other than none, a default
//! other than NaN or the middle of the range (MATLAB's no-rule-fired value, which the
//! import sets), a rule without conclusion on some output is fine (code 0).

use super::fis::{HEDGE_CODES, MF_NAMES, SNORM_NAMES, TNORM_NAMES};
use super::number::write as num;
use crate::engine::{Antecedent, Defuzzifier, Engine, EngineError, Hedge, OutputTerm, Rule};
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt::Write;

fn unsupported(what: impl core::fmt::Display) -> EngineError {
    EngineError::unsupported(alloc::format!("{what} (no FIS equivalent)"))
}

fn hedge_code(hedges: &[Hedge]) -> Result<(bool, f64), EngineError> {
    let (neg, rest) = match hedges.first() {
        Some(Hedge::Not) => (true, &hedges[1..]),
        _ => (false, hedges),
    };
    if rest.is_empty() {
        return Ok((neg, 0.0));
    }
    HEDGE_CODES
        .iter()
        .find(|(_, hs)| *hs == rest)
        .map(|(c, _)| (neg, *c))
        .ok_or_else(|| unsupported("this combination of hedges"))
}

fn chain<'a>(
    a: &'a Antecedent,
    props: &mut Vec<&'a crate::engine::Proposition>,
    and: &mut Option<bool>,
) -> Result<(), EngineError> {
    match a {
        Antecedent::Is(p) => {
            props.push(p);
            Ok(())
        }
        Antecedent::And(l, r) | Antecedent::Or(l, r) => {
            let is_and = matches!(a, Antecedent::And(..));
            if and.is_some_and(|x| x != is_and) {
                return Err(unsupported("a rule mixing 'and' and 'or'"));
            }
            *and = Some(is_and);
            if !matches!(**r, Antecedent::Is(_)) {
                return Err(unsupported("a parenthesised group in a rule"));
            }
            chain(l, props, and)?;
            chain(r, props, and)
        }
    }
}

fn rule_line(e: &Engine, r: &Rule) -> Result<String, EngineError> {
    let mut props = Vec::new();
    let mut and = None;
    chain(&r.antecedent, &mut props, &mut and)?;
    let mut codes = vec![String::from("0"); e.inputs().len()];
    let mut used = vec![false; e.inputs().len()];
    for p in props {
        if used[p.input] {
            return Err(unsupported("an input used twice in one rule"));
        }
        used[p.input] = true;
        let (neg, frac) = hedge_code(&p.hedges)?;
        let idx = p.term.map_or(0.0, |t| (t + 1) as f64);
        let c = idx + frac;
        codes[p.input] = num(if neg { -c } else { c });
    }
    let mut outs = vec![String::from("0"); e.outputs().len()];
    for c in &r.conclusions {
        if outs[c.output] != "0" {
            return Err(unsupported("an output set twice in one rule"));
        }
        let (neg, frac) = hedge_code(&c.hedges)?;
        let code = (c.term + 1) as f64 + frac;
        outs[c.output] = num(if neg { -code } else { code });
    }
    Ok(alloc::format!(
        "{}, {} ({}) : {}",
        codes.join(" "),
        outs.join(" "),
        num(r.weight),
        if and == Some(false) { 2 } else { 1 }
    ))
}

/// The engine as FIS text, or the first feature FIS cannot express.
pub fn to_fis(e: &Engine) -> Result<String, EngineError> {
    let [b] = e.blocks() else {
        return Err(unsupported(alloc::format!(
            "{} rule blocks (FIS has one)",
            e.blocks().len()
        )));
    };
    if !b.enabled {
        return Err(unsupported("a disabled rule block"));
    }
    let and = b.conjunction.unwrap_or(crate::engine::TNormKind::Minimum);
    let or = b.disjunction.unwrap_or(crate::engine::SNormKind::Maximum);
    let tname = |t| {
        TNORM_NAMES
            .iter()
            .find(|x| x.1 == t)
            .map(|x| x.0)
            .unwrap_or("min")
    };
    let sname = SNORM_NAMES
        .iter()
        .find(|x| x.1 == or)
        .map(|x| x.0)
        .unwrap_or("max");
    let defuzz = match e
        .outputs()
        .iter()
        .map(|o| o.defuzzifier)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [first, rest @ ..] if rest.iter().all(|d| d == first) => *first,
        _ => return Err(unsupported("outputs with different defuzzifiers")),
    };
    let mut s = String::new();
    let _ = writeln!(s, "[System]");
    let _ = writeln!(s, "Name='{}'", e.name());
    let _ = writeln!(s, "Type='sugeno'");
    let _ = writeln!(s, "Version=2.0");
    let _ = writeln!(s, "NumInputs={}", e.inputs().len());
    let _ = writeln!(s, "NumOutputs={}", e.outputs().len());
    let _ = writeln!(s, "NumRules={}", b.rules.len());
    let _ = writeln!(s, "AndMethod='{}'", tname(and));
    let _ = writeln!(s, "OrMethod='{sname}'");
    let _ = writeln!(
        s,
        "ImpMethod='{}'",
        tname(
            b.implication
                .unwrap_or(crate::engine::TNormKind::AlgebraicProduct)
        )
    );
    let _ = writeln!(s, "AggMethod='sum'");
    let _ = writeln!(
        s,
        "DefuzzMethod='{}'",
        if defuzz == Defuzzifier::WeightedSum {
            "wtsum"
        } else {
            "wtaver"
        }
    );
    for (i, v) in e.inputs().iter().enumerate() {
        if v.lock_range {
            return Err(unsupported(alloc::format!(
                "lock-range on input '{}'",
                v.name
            )));
        }
        if !v.enabled {
            return Err(unsupported(alloc::format!("disabled input '{}'", v.name)));
        }
        let _ = writeln!(s, "\n[Input{}]", i + 1);
        let _ = writeln!(s, "Name='{}'", v.name);
        let _ = writeln!(s, "Range=[{} {}]", num(v.minimum), num(v.maximum));
        let _ = writeln!(s, "NumMFs={}", v.terms.len());
        for (k, (n, t)) in v.terms.iter().enumerate() {
            if t.height() != 1.0 {
                return Err(unsupported(alloc::format!("the height of term '{n}'")));
            }
            let (mf, _, perm) = MF_NAMES
                .iter()
                .find(|m| m.1 == t.kind())
                .expect("every kind has a FIS name");
            let mut m = vec![0.0; perm.len()];
            for (fl_i, &mat_i) in perm.iter().enumerate() {
                m[mat_i] = t.params()[fl_i];
            }
            let ps: Vec<String> = m.into_iter().map(num).collect();
            let _ = writeln!(s, "MF{}='{n}':'{mf}',[{}]", k + 1, ps.join(" "));
        }
    }
    for (j, v) in e.outputs().iter().enumerate() {
        if v.lock_range {
            return Err(unsupported(alloc::format!(
                "lock-range on output '{}'",
                v.name
            )));
        }
        if !v.enabled {
            return Err(unsupported(alloc::format!("disabled output '{}'", v.name)));
        }
        if v.aggregation
            .is_some_and(|a| a != crate::engine::SNormKind::UnboundedSum)
        {
            return Err(unsupported(alloc::format!(
                "aggregation on output '{}'",
                v.name
            )));
        }
        let mid = 0.5 * (v.minimum + v.maximum);
        if !v.default.is_nan() && v.default != mid {
            return Err(unsupported(alloc::format!(
                "default {} on output '{}' (MATLAB uses the middle of the range, {})",
                num(v.default),
                v.name,
                num(mid)
            )));
        }
        let _ = writeln!(s, "\n[Output{}]", j + 1);
        let _ = writeln!(s, "Name='{}'", v.name);
        let _ = writeln!(s, "Range=[{} {}]", num(v.minimum), num(v.maximum));
        let _ = writeln!(s, "NumMFs={}", v.terms.len());
        for (k, (n, t)) in v.terms.iter().enumerate() {
            match t {
                OutputTerm::Constant(c) => {
                    let _ = writeln!(s, "MF{}='{n}':'constant',[{}]", k + 1, num(*c));
                }
                OutputTerm::Linear {
                    coefficients,
                    constant,
                } => {
                    let ps: Vec<String> = coefficients
                        .iter()
                        .chain([constant])
                        .map(|c| num(*c))
                        .collect();
                    let _ = writeln!(s, "MF{}='{n}':'linear',[{}]", k + 1, ps.join(" "));
                }
            }
        }
    }
    let _ = writeln!(s, "\n[Rules]");
    for r in &b.rules {
        let _ = writeln!(s, "{}", rule_line(e, r)?);
    }
    Ok(s)
}
