//! fuzzylite's rule syntax: `if <antecedent> then <conclusions> [with <weight>]`.
//!
//! Antecedent: propositions `input is [hedges] term` or `input is [hedges] any`, joined by
//! `and` (binds tighter) and `or`, left-associative, with parentheses. Conclusions:
//! `output is [hedges] term`, joined by `and`. Comments start at `#`.

use crate::engine::{
    Antecedent, Conclusion, EngineError, Hedge, InputVariable, OutputVariable, Proposition, Rule,
};
use alloc::boxed::Box;
use alloc::string::String;
use alloc::vec::Vec;

fn syntax(expected: &str, found: Option<&str>) -> EngineError {
    EngineError::syntax(
        expected,
        found.map_or_else(
            || String::from("the end of the rule"),
            |t| alloc::format!("'{t}'"),
        ),
    )
}

struct Parser<'a> {
    toks: Vec<&'a str>,
    pos: usize,
    inputs: &'a [InputVariable],
    outputs: &'a [OutputVariable],
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&'a str> {
        self.toks.get(self.pos).copied()
    }
    fn next(&mut self) -> Option<&'a str> {
        let t = self.peek();
        self.pos += 1;
        t
    }
    fn expect(&mut self, kw: &str) -> Result<(), EngineError> {
        match self.next() {
            Some(t) if t == kw => Ok(()),
            t => Err(syntax(&alloc::format!("keyword '{kw}'"), t)),
        }
    }

    fn or_expr(&mut self) -> Result<Antecedent, EngineError> {
        let mut left = self.and_expr()?;
        while self.peek() == Some("or") {
            self.pos += 1;
            let right = self.and_expr()?;
            left = Antecedent::Or(Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn and_expr(&mut self) -> Result<Antecedent, EngineError> {
        let mut left = self.primary()?;
        while self.peek() == Some("and") {
            self.pos += 1;
            let right = self.primary()?;
            left = Antecedent::And(Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn primary(&mut self) -> Result<Antecedent, EngineError> {
        if self.peek() == Some("(") {
            self.pos += 1;
            let inner = self.or_expr()?;
            self.expect(")")?;
            return Ok(inner);
        }
        let name = self.next();
        let Some(name) = name else {
            return Err(syntax("an input variable or '('", None));
        };
        let Some(input) = self.inputs.iter().position(|v| v.name == name) else {
            if self.outputs.iter().any(|v| v.name == name) {
                return Err(EngineError::unsupported(alloc::format!(
                    "output variable '{name}' in an antecedent (chained engines)"
                )));
            }
            return Err(EngineError::Unknown {
                line: None,
                what: "input variable",
                name: name.into(),
            });
        };
        self.expect("is")?;
        let mut hedges = Vec::new();
        loop {
            let t = self.next();
            let Some(t) = t else {
                return Err(syntax("a hedge or a term", None));
            };
            if let Ok(h) = t.parse::<Hedge>() {
                hedges.push(h);
                if h == Hedge::Any {
                    return Ok(Antecedent::Is(Proposition {
                        input,
                        hedges,
                        term: None,
                    }));
                }
                continue;
            }
            let var = &self.inputs[input];
            let Some(term) = var.terms.iter().position(|(n, _)| n == t) else {
                return Err(EngineError::Unknown {
                    line: None,
                    what: "term",
                    name: alloc::format!("{t}' of input '{}", var.name),
                });
            };
            return Ok(Antecedent::Is(Proposition {
                input,
                hedges,
                term: Some(term),
            }));
        }
    }

    fn conclusion(&mut self) -> Result<Conclusion, EngineError> {
        let name = self.next();
        let Some(name) = name else {
            return Err(syntax("an output variable", None));
        };
        let Some(output) = self.outputs.iter().position(|v| v.name == name) else {
            return Err(EngineError::Unknown {
                line: None,
                what: "output variable",
                name: name.into(),
            });
        };
        self.expect("is")?;
        let mut hedges = Vec::new();
        loop {
            let Some(t) = self.next() else {
                return Err(syntax("a hedge or a term", None));
            };
            if let Ok(h) = t.parse::<Hedge>() {
                hedges.push(h);
                continue;
            }
            let var = &self.outputs[output];
            let Some(term) = var.terms.iter().position(|(n, _)| n == t) else {
                return Err(EngineError::Unknown {
                    line: None,
                    what: "term",
                    name: alloc::format!("{t}' of output '{}", var.name),
                });
            };
            return Ok(Conclusion {
                output,
                hedges,
                term,
            });
        }
    }
}

/// Parses one rule (without the `rule:` key) against the engine's variables.
pub fn parse_rule(
    text: &str,
    inputs: &[InputVariable],
    outputs: &[OutputVariable],
) -> Result<Rule, EngineError> {
    let text = text.split('#').next().unwrap_or("");
    let spaced = text.replace('(', " ( ").replace(')', " ) ");
    let toks: Vec<&str> = spaced.split_whitespace().collect();
    let then = toks.iter().position(|t| *t == "then");
    if toks.first() != Some(&"if") {
        return Err(syntax("keyword 'if'", toks.first().copied()));
    }
    let Some(then) = then else {
        return Err(syntax("keyword 'then'", None));
    };
    let with = toks[then..]
        .iter()
        .position(|t| *t == "with")
        .map(|i| i + then);
    let ante_toks = toks[1..then].to_vec();
    let cons_end = with.unwrap_or(toks.len());
    let cons_toks = toks[then + 1..cons_end].to_vec();
    let weight = match with {
        None => 1.0,
        Some(w) => {
            if toks.len() != w + 2 {
                return Err(syntax("one number after 'with'", toks.get(w + 2).copied()));
            }
            super::number::parse(toks[w + 1], "rule weight")?
        }
    };
    if ante_toks.is_empty() {
        return Err(syntax("an antecedent after 'if'", Some("then")));
    }
    let mut p = Parser {
        toks: ante_toks,
        pos: 0,
        inputs,
        outputs,
    };
    let antecedent = p.or_expr()?;
    if let Some(t) = p.peek() {
        return Err(syntax("'and', 'or' or 'then'", Some(t)));
    }
    let mut p = Parser {
        toks: cons_toks,
        pos: 0,
        inputs,
        outputs,
    };
    let mut conclusions = alloc::vec![p.conclusion()?];
    while let Some(t) = p.next() {
        if t != "and" {
            return Err(syntax("'and' or 'with'", Some(t)));
        }
        conclusions.push(p.conclusion()?);
    }
    Ok(Rule {
        antecedent,
        conclusions,
        weight,
    })
}

fn write_antecedent(a: &Antecedent, inputs: &[InputVariable], out: &mut String) {
    match a {
        Antecedent::Is(p) => {
            out.push_str(&inputs[p.input].name);
            out.push_str(" is");
            for h in &p.hedges {
                out.push(' ');
                out.push_str(h.name());
            }
            if let Some(t) = p.term {
                out.push(' ');
                out.push_str(&inputs[p.input].terms[t].0);
            }
        }
        Antecedent::And(l, r) | Antecedent::Or(l, r) => {
            let is_and = matches!(a, Antecedent::And(..));
            // Left operand: parenthesise an `or` under an `and`. Right operand: also any
            // operator of the same kind (left associativity would regroup it).
            let paren_l = is_and && matches!(**l, Antecedent::Or(..));
            let paren_r = match **r {
                Antecedent::Is(_) => false,
                Antecedent::And(..) => true,
                Antecedent::Or(..) => true,
            };
            let side = |x: &Antecedent, paren: bool, out: &mut String| {
                if paren {
                    out.push('(');
                }
                write_antecedent(x, inputs, out);
                if paren {
                    out.push(')');
                }
            };
            side(l, paren_l, out);
            out.push_str(if is_and { " and " } else { " or " });
            side(r, paren_r, out);
        }
    }
}

/// Writes a rule in fuzzylite's syntax (parentheses where the tree needs them; ` with w`
/// only when `w != 1`).
pub fn write_rule(rule: &Rule, inputs: &[InputVariable], outputs: &[OutputVariable]) -> String {
    let mut s = String::from("if ");
    write_antecedent(&rule.antecedent, inputs, &mut s);
    s.push_str(" then ");
    for (i, c) in rule.conclusions.iter().enumerate() {
        if i > 0 {
            s.push_str(" and ");
        }
        s.push_str(&outputs[c.output].name);
        s.push_str(" is");
        for h in &c.hedges {
            s.push(' ');
            s.push_str(h.name());
        }
        s.push(' ');
        s.push_str(&outputs[c.output].terms[c.term].0);
    }
    if rule.weight != 1.0 {
        s.push_str(" with ");
        s.push_str(&super::number::write(rule.weight));
    }
    s
}
