//! Reading fuzzylite's FuzzyLite Language (FLL), as fuzzylite 8's `FllImporter` does.
//!
//! Sections start with `Engine:`, `InputVariable:`, `OutputVariable:` and `RuleBlock:`;
//! inside them one `key: value` per line, `#` starts a comment. Every key fuzzylite
//! knows is read; the ones this engine cannot honour are refused by name (an
//! integral/Tsukamoto defuzzifier, `lock-previous: true`, an activation other than
//! General, output terms other than Constant/Linear, Discrete/Function/Arc/SemiEllipse
//! terms, output variables in antecedents). An `activation: none` (or none given) is
//! taken as General, which is what fuzzylite's Takagi-Sugeno examples use.

use super::number;
use super::rule_text::parse_rule;
use crate::engine::{
    Defuzzifier, Engine, EngineError, InputTerm, InputVariable, OutputTerm, OutputVariable,
    RuleBlock, SNormKind, TNormKind, TermKind,
};
use alloc::string::String;
use alloc::vec::Vec;

fn syn(
    line: usize,
    expected: impl core::fmt::Display,
    found: impl core::fmt::Display,
) -> EngineError {
    EngineError::syntax(expected, alloc::format!("'{found}'")).at(line)
}

fn boolean(line: usize, v: &str) -> Result<bool, EngineError> {
    match v {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(syn(line, "'true' or 'false'", v)),
    }
}

fn range(line: usize, v: &str) -> Result<(f64, f64), EngineError> {
    let parts: Vec<&str> = v.split_whitespace().collect();
    if parts.len() != 2 {
        return Err(syn(line, "a range of two numbers 'minimum maximum'", v));
    }
    Ok((
        number::parse(parts[0], "range minimum").map_err(|e| e.at(line))?,
        number::parse(parts[1], "range maximum").map_err(|e| e.at(line))?,
    ))
}

fn tnorm(line: usize, v: &str) -> Result<Option<TNormKind>, EngineError> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    v.parse().map(Some).map_err(|_| {
        syn(
            line,
            format_args!(
                "a T-norm ({} or none)",
                names(TNormKind::ALL.iter().map(|t| t.name()))
            ),
            v,
        )
    })
}

fn snorm(line: usize, v: &str) -> Result<Option<SNormKind>, EngineError> {
    if v.is_empty() || v == "none" {
        return Ok(None);
    }
    v.parse().map(Some).map_err(|_| {
        syn(
            line,
            format_args!(
                "an S-norm ({} or none)",
                names(SNormKind::ALL.iter().map(|t| t.name()))
            ),
            v,
        )
    })
}

fn names<'a>(it: impl Iterator<Item = &'a str>) -> String {
    let v: Vec<&str> = it.collect();
    v.join(", ")
}

const UNSUPPORTED_TERMS: [&str; 5] = ["Discrete", "Function", "Arc", "SemiEllipse", "Aggregated"];

/// The name as fuzzylite's importers make it (see [`crate::engine::as_identifier`]).
fn identifier(_line: usize, s: &str, _what: &str) -> Result<String, EngineError> {
    Ok(crate::engine::as_identifier(s))
}

fn floats(line: usize, s: &str, what: &str) -> Result<Vec<f64>, EngineError> {
    s.split_whitespace()
        .map(|t| number::parse(t, what).map_err(|e| e.at(line)))
        .collect()
}

fn input_term(line: usize, v: &str) -> Result<(String, InputTerm), EngineError> {
    let mut it = v.splitn(3, char::is_whitespace);
    let (Some(name), Some(kind)) = (it.next(), it.next()) else {
        return Err(syn(line, "'term: name Kind parameters'", v));
    };
    let name = identifier(line, name, "a term")?;
    let params = floats(line, it.next().unwrap_or(""), "term parameter")?;
    let Ok(kind) = kind.parse::<TermKind>() else {
        if UNSUPPORTED_TERMS.contains(&kind) {
            return Err(EngineError::unsupported(format_args!("term '{kind}'")).at(line));
        }
        if kind == "Constant" || kind == "Linear" {
            return Err(EngineError::unsupported(format_args!(
                "'{kind}' term on an input variable"
            ))
            .at(line));
        }
        return Err(syn(
            line,
            format_args!(
                "a term kind ({})",
                names(TermKind::ALL.iter().map(|t| t.name()))
            ),
            kind,
        ));
    };
    let a = kind.arity();
    let (p, h) = match params.len() {
        n if n == a => (&params[..], 1.0),
        n if n == a + 1 => (&params[..a], params[a]),
        n => {
            return Err(syn(
                line,
                format_args!(
                    "{a} parameters for {kind} (or {} including the height)",
                    a + 1
                ),
                format_args!("{n}"),
            ))
        }
    };
    Ok((name, InputTerm::new(kind, p, h).map_err(|e| e.at(line))?))
}

fn output_term(line: usize, v: &str) -> Result<(String, String, Vec<f64>), EngineError> {
    let mut it = v.splitn(3, char::is_whitespace);
    let (Some(name), Some(kind)) = (it.next(), it.next()) else {
        return Err(syn(line, "'term: name Kind parameters'", v));
    };
    let name = identifier(line, name, "a term")?;
    if kind != "Constant" && kind != "Linear" {
        if kind.parse::<TermKind>().is_ok() || UNSUPPORTED_TERMS.contains(&kind) {
            return Err(EngineError::unsupported(format_args!(
                "output term '{kind}' (Mamdani/Tsukamoto outputs; only Constant and Linear)"
            ))
            .at(line));
        }
        return Err(syn(line, "an output term kind (Constant or Linear)", kind));
    }
    let params = floats(line, it.next().unwrap_or(""), "term parameter")?;
    if kind == "Constant" && params.len() != 1 {
        return Err(syn(line, "one parameter for Constant", params.len()));
    }
    Ok((name, kind.into(), params))
}

fn dup(line: usize, what: &'static str, name: &str) -> EngineError {
    EngineError::Duplicate {
        line: Some(line),
        what,
        name: name.into(),
    }
}

fn taken(inputs: &[InputVariable], outputs: &[PendingOutput], name: &str) -> bool {
    inputs.iter().any(|v| v.name == name)
        || outputs
            .iter()
            .any(|p| p.var.as_ref().is_some_and(|v| v.name == name))
}

#[derive(Default)]
struct PendingOutput {
    var: Option<OutputVariable>,
    terms: Vec<(usize, String, String, Vec<f64>)>,
    defuzzifier_seen: bool,
    line: usize,
}

/// Parses FLL text into an engine.
pub fn from_fll(text: &str) -> Result<Engine, EngineError> {
    let mut name = String::new();
    let mut inputs: Vec<InputVariable> = Vec::new();
    let mut outputs: Vec<PendingOutput> = Vec::new();
    let mut blocks: Vec<(RuleBlock, Vec<(usize, String)>)> = Vec::new();
    #[derive(PartialEq, Clone, Copy)]
    enum Sec {
        None,
        Engine,
        Input,
        Output,
        Block,
    }
    let mut sec = Sec::None;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let stripped = raw.split('#').next().unwrap_or("").trim();
        if stripped.is_empty() {
            continue;
        }
        let Some((key, value)) = stripped.split_once(':') else {
            return Err(syn(line, "'key: value'", stripped));
        };
        let (key, value) = (key.trim(), value.trim());
        match key {
            "Engine" => {
                sec = Sec::Engine;
                name = value.into();
                continue;
            }
            "InputVariable" => {
                sec = Sec::Input;
                let n = identifier(line, value, "an input variable")?;
                if taken(&inputs, &outputs, &n) {
                    return Err(dup(line, "variable", &n));
                }
                inputs.push(InputVariable::new(n, f64::NEG_INFINITY, f64::INFINITY));
                continue;
            }
            "OutputVariable" => {
                sec = Sec::Output;
                let n = identifier(line, value, "an output variable")?;
                if taken(&inputs, &outputs, &n) {
                    return Err(dup(line, "variable", &n));
                }
                outputs.push(PendingOutput {
                    var: Some(OutputVariable::new(n, f64::NEG_INFINITY, f64::INFINITY)),
                    line,
                    ..Default::default()
                });
                continue;
            }
            "RuleBlock" => {
                sec = Sec::Block;
                let mut b = RuleBlock::new(None, None);
                b.name = value.into();
                blocks.push((b, Vec::new()));
                continue;
            }
            _ => {}
        }
        let bad_key = |what: &str| syn(line, format_args!("a key of {what}"), key);
        match sec {
            Sec::None => {
                return Err(syn(
                    line,
                    "a section (Engine:, InputVariable:, OutputVariable: or RuleBlock:)",
                    stripped,
                ))
            }
            Sec::Engine => match key {
                "description" => {}
                _ => return Err(bad_key("Engine (description)")),
            },
            Sec::Input => {
                let v = inputs.last_mut().expect("section opened");
                match key {
                    "description" => {}
                    "enabled" => v.enabled = boolean(line, value)?,
                    "range" => (v.minimum, v.maximum) = range(line, value)?,
                    "lock-range" => v.lock_range = boolean(line, value)?,
                    "term" => {
                        let t = input_term(line, value)?;
                        if v.terms.iter().any(|(n, _)| *n == t.0) {
                            return Err(dup(line, "term", &t.0));
                        }
                        v.terms.push(t);
                    }
                    _ => {
                        return Err(bad_key(
                            "InputVariable (description, enabled, range, lock-range, term)",
                        ))
                    }
                }
            }
            Sec::Output => {
                let p = outputs.last_mut().expect("section opened");
                let v = p.var.as_mut().expect("open");
                match key {
                    "description" => {}
                    "enabled" => v.enabled = boolean(line, value)?,
                    "range" => (v.minimum, v.maximum) = range(line, value)?,
                    "lock-range" => v.lock_range = boolean(line, value)?,
                    "default" => {
                        v.default = number::parse(value, "default").map_err(|e| e.at(line))?
                    }
                    "lock-previous" => {
                        if boolean(line, value)? {
                            return Err(EngineError::unsupported(
                                "lock-previous: true (the output would depend on the previous evaluation)",
                            )
                            .at(line));
                        }
                    }
                    "aggregation" => v.aggregation = snorm(line, value)?,
                    "defuzzifier" => {
                        p.defuzzifier_seen = true;
                        let mut it = value.split_whitespace();
                        let d = it.next().unwrap_or("none");
                        let ty = it.next();
                        v.defuzzifier = match d {
                            "WeightedAverage" => Defuzzifier::WeightedAverage,
                            "WeightedSum" => Defuzzifier::WeightedSum,
                            "none" => {
                                return Err(EngineError::invalid(format_args!(
                                    "output '{}' needs a defuzzifier (WeightedAverage or WeightedSum)",
                                    v.name
                                ))
                                .at(line))
                            }
                            "Centroid" | "Bisector" | "LargestOfMaximum" | "MeanOfMaximum"
                            | "SmallestOfMaximum" => {
                                return Err(EngineError::unsupported(format_args!(
                                    "defuzzifier '{d}' (Mamdani engines)"
                                ))
                                .at(line))
                            }
                            _ => {
                                return Err(syn(
                                    line,
                                    "a defuzzifier (WeightedAverage or WeightedSum)",
                                    d,
                                ))
                            }
                        };
                        match ty {
                            None | Some("TakagiSugeno") | Some("Automatic") => {}
                            Some("Tsukamoto") => {
                                return Err(EngineError::unsupported(
                                    "weighted defuzzifier of type 'Tsukamoto'",
                                )
                                .at(line))
                            }
                            Some(t) => {
                                return Err(syn(
                                    line,
                                    "a weighted defuzzifier type (TakagiSugeno or Automatic)",
                                    t,
                                ))
                            }
                        }
                        if let Some(extra) = it.next() {
                            return Err(syn(line, "the end of the line", extra));
                        }
                    }
                    "term" => {
                        let (n, k, params) = output_term(line, value)?;
                        if p.terms.iter().any(|t| t.1 == n) {
                            return Err(dup(line, "term", &n));
                        }
                        p.terms.push((line, n, k, params));
                    }
                    _ => return Err(bad_key(
                        "OutputVariable (description, enabled, range, lock-range, default, lock-previous, aggregation, defuzzifier, term)",
                    )),
                }
            }
            Sec::Block => {
                let (b, rules) = blocks.last_mut().expect("section opened");
                match key {
                    "description" => {}
                    "enabled" => b.enabled = boolean(line, value)?,
                    "conjunction" => b.conjunction = tnorm(line, value)?,
                    "disjunction" => b.disjunction = snorm(line, value)?,
                    "implication" => b.implication = tnorm(line, value)?,
                    "activation" => {
                        let a = value.split_whitespace().next().unwrap_or("none");
                        if a != "General" && a != "none" {
                            return Err(EngineError::unsupported(format_args!(
                                "activation '{a}' (only General)"
                            ))
                            .at(line));
                        }
                    }
                    "rule" => rules.push((line, value.into())),
                    _ => return Err(bad_key(
                        "RuleBlock (description, enabled, conjunction, disjunction, implication, activation, rule)",
                    )),
                }
            }
        }
    }
    // Linear terms need the number of inputs, rules need every variable: resolve now.
    let n = inputs.len();
    let mut outs = Vec::with_capacity(outputs.len());
    for p in outputs {
        let mut v = p.var.expect("open");
        if !p.defuzzifier_seen {
            return Err(EngineError::invalid(format_args!(
                "output '{}' needs a defuzzifier (WeightedAverage or WeightedSum)",
                v.name
            ))
            .at(p.line));
        }
        for (line, name, kind, params) in p.terms {
            let term = if kind == "Constant" {
                OutputTerm::Constant(params[0])
            } else if params.len() == n || params.len() == n + 1 {
                OutputTerm::Linear {
                    coefficients: params[..n].to_vec(),
                    constant: params.get(n).copied().unwrap_or(0.0),
                }
            } else {
                return Err(syn(
                    line,
                    format_args!(
                        "{n} Linear coefficients (one per input) and an optional constant"
                    ),
                    format_args!("{} numbers", params.len()),
                ));
            };
            v.terms.push((name, term));
        }
        outs.push(v);
    }
    let mut rbs = Vec::with_capacity(blocks.len());
    for (mut b, rules) in blocks {
        for (line, text) in rules {
            let r = parse_rule(&text, &inputs, &outs).map_err(|e| e.at(line))?;
            if r.antecedent.uses(true) && b.conjunction.is_none() {
                return Err(EngineError::invalid(
                    "the rule uses 'and' but its rule block has no conjunction",
                )
                .at(line));
            }
            if r.antecedent.uses(false) && b.disjunction.is_none() {
                return Err(EngineError::invalid(
                    "the rule uses 'or' but its rule block has no disjunction",
                )
                .at(line));
            }
            b.rules.push(r);
        }
        rbs.push(b);
    }
    Engine::new(name, inputs, outs, rbs)
}
