//! Reading MATLAB's `.fis` text (Fuzzy Logic Toolbox, `Type='sugeno'`) with MATLAB's
//! semantics where they differ from fuzzylite (docs/fuzzy_engines.md):
//!
//! * membership functions in MATLAB's parameter orders: `trimf [a b c]`, `trapmf [a b c d]`,
//!   `gaussmf [sigma c]`, `gauss2mf [sig1 c1 sig2 c2]`, `gbellmf [a b c]` (width, slope,
//!   center), `sigmf [a c]`, `dsigmf`/`psigmf [a1 c1 a2 c2]`, `smf`/`zmf [a b]`,
//!   `pimf [a b c d]`; fuzzylite's extensions `rampmf`, `rectmf`, `cosinemf`, `spikemf`,
//!   `concavemf`, `binarymf` in fuzzylite's order. Outputs: `constant [c]`,
//!   `linear [c1 .. cn c0]` (the constant last);
//! * rules `i1 i2 .. , o1 .. (weight) : connector`: 0 = input not used, a negative index
//!   = NOT, fuzzylite's fractional hedge codes (.01 seldom, .05 somewhat, .2 very,
//!   .3 extremely, .4 very very, .99 any); connector 1 = AND (AndMethod), 2 = OR (OrMethod);
//! * `AndMethod` `prod`/`min`, `OrMethod` `max`/`probor` (and fuzzylite's extension names);
//!   `DefuzzMethod` `wtaver` / `wtsum`; `ImpMethod` and `AggMethod` are read and, as in
//!   MATLAB for Sugeno systems, do not change the result: activations of one output term
//!   are summed (aggregation none);
//! * when no rule fires, MATLAB outputs the middle of the output's range: that is the
//!   imported output's `default`.

use super::number;
use crate::engine::{
    Antecedent, Conclusion, Defuzzifier, Engine, EngineError, Hedge, InputTerm, InputVariable,
    OutputTerm, OutputVariable, Proposition, Rule, RuleBlock, SNormKind, TNormKind, TermKind,
};
use alloc::boxed::Box;
use alloc::string::String;
use alloc::vec::Vec;

fn syn(
    line: usize,
    expected: impl core::fmt::Display,
    found: impl core::fmt::Display,
) -> EngineError {
    EngineError::syntax(expected, alloc::format!("'{found}'")).at(line)
}

/// MATLAB's name <-> fuzzylite's term, and the permutation from MATLAB's parameter order:
/// `fl[i] = matlab[perm[i]]`.
pub const MF_NAMES: [(&str, TermKind, &[usize]); 17] = [
    ("trimf", TermKind::Triangle, &[0, 1, 2]),
    ("trapmf", TermKind::Trapezoid, &[0, 1, 2, 3]),
    ("gaussmf", TermKind::Gaussian, &[1, 0]),
    ("gauss2mf", TermKind::GaussianProduct, &[1, 0, 3, 2]),
    ("gbellmf", TermKind::Bell, &[2, 0, 1]),
    ("sigmf", TermKind::Sigmoid, &[1, 0]),
    ("dsigmf", TermKind::SigmoidDifference, &[1, 0, 2, 3]),
    ("psigmf", TermKind::SigmoidProduct, &[1, 0, 2, 3]),
    ("smf", TermKind::SShape, &[0, 1]),
    ("zmf", TermKind::ZShape, &[0, 1]),
    ("pimf", TermKind::PiShape, &[0, 1, 2, 3]),
    ("rampmf", TermKind::Ramp, &[0, 1]),
    ("rectmf", TermKind::Rectangle, &[0, 1]),
    ("cosinemf", TermKind::Cosine, &[0, 1]),
    ("spikemf", TermKind::Spike, &[0, 1]),
    ("concavemf", TermKind::Concave, &[0, 1]),
    ("binarymf", TermKind::Binary, &[0, 1]),
];

/// MATLAB's (and fuzzylite's FIS) names of the T-norms.
pub const TNORM_NAMES: [(&str, TNormKind); 7] = [
    ("min", TNormKind::Minimum),
    ("prod", TNormKind::AlgebraicProduct),
    ("bounded_difference", TNormKind::BoundedDifference),
    ("drastic_product", TNormKind::DrasticProduct),
    ("einstein_product", TNormKind::EinsteinProduct),
    ("hamacher_product", TNormKind::HamacherProduct),
    ("nilpotent_minimum", TNormKind::NilpotentMinimum),
];

/// MATLAB's (and fuzzylite's FIS) names of the S-norms.
pub const SNORM_NAMES: [(&str, SNormKind); 9] = [
    ("max", SNormKind::Maximum),
    ("probor", SNormKind::AlgebraicSum),
    ("bounded_sum", SNormKind::BoundedSum),
    ("drastic_sum", SNormKind::DrasticSum),
    ("einstein_sum", SNormKind::EinsteinSum),
    ("hamacher_sum", SNormKind::HamacherSum),
    ("nilpotent_maximum", SNormKind::NilpotentMaximum),
    ("normalized_sum", SNormKind::NormalizedSum),
    ("sum", SNormKind::UnboundedSum),
];

/// fuzzylite's fractional hedge codes.
pub const HEDGE_CODES: [(f64, &[Hedge]); 6] = [
    (0.01, &[Hedge::Seldom]),
    (0.05, &[Hedge::Somewhat]),
    (0.2, &[Hedge::Very]),
    (0.3, &[Hedge::Extremely]),
    (0.4, &[Hedge::Very, Hedge::Very]),
    (0.99, &[Hedge::Any]),
];

fn unquote(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('\'')
        .and_then(|t| t.strip_suffix('\''))
        .unwrap_or(s)
}

fn bracketed(line: usize, s: &str, what: &str) -> Result<Vec<f64>, EngineError> {
    let s = s.trim();
    let Some(inner) = s.strip_prefix('[').and_then(|t| t.strip_suffix(']')) else {
        return Err(syn(line, format_args!("{what} in brackets '[...]'"), s));
    };
    inner
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| number::parse(t, what).map_err(|e| e.at(line)))
        .collect()
}

/// The name as fuzzylite's importers make it (see [`crate::engine::as_identifier`]).
fn identifier(_line: usize, s: &str, _what: &str) -> Result<String, EngineError> {
    Ok(crate::engine::as_identifier(s))
}

struct Var {
    line: usize,
    name: Option<String>,
    range: Option<(f64, f64)>,
    num_mfs: Option<usize>,
    mfs: Vec<(usize, String, String, Vec<f64>)>,
    /// fuzzylite's FIS extensions: `Enabled=0|1`, and on outputs `Default=`, `LockRange=`.
    enabled: bool,
    default: Option<f64>,
    lock_range: bool,
}

fn flag(line: usize, v: &str) -> Result<bool, EngineError> {
    match v.trim() {
        "1" => Ok(true),
        "0" => Ok(false),
        _ => Err(syn(line, "0 or 1", v)),
    }
}

/// MATLAB pads the parameter vectors of a file to one length with zeros: drop the padding
/// beyond the `n` parameters a function takes (anything else there is an error).
fn unpadded(line: usize, ty: &str, p: &[f64], n: usize) -> Result<Vec<f64>, EngineError> {
    if p.len() < n || p[n..].iter().any(|v| *v != 0.0) {
        return Err(syn(line, format_args!("{n} parameters for {ty}"), p.len()));
    }
    Ok(p[..n].to_vec())
}

/// Parses FIS text into an engine.
pub fn from_fis(text: &str) -> Result<Engine, EngineError> {
    let mut system: Vec<(usize, String, String)> = Vec::new();
    let mut ins: Vec<Var> = Vec::new();
    let mut outs: Vec<Var> = Vec::new();
    let mut rules: Vec<(usize, String)> = Vec::new();
    #[derive(PartialEq)]
    enum Sec {
        None,
        System,
        Input,
        Output,
        Rules,
    }
    let mut sec = Sec::None;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let l = raw.trim();
        if l.is_empty() || l.starts_with('%') || l.starts_with('#') {
            continue;
        }
        if l.starts_with('[') && l.ends_with(']') && !l.contains('=') {
            let head = &l[1..l.len() - 1];
            let numbered = |prefix: &str, list: &Vec<Var>| -> Option<Result<(), EngineError>> {
                let n = head.strip_prefix(prefix)?;
                Some(if n.parse::<usize>().ok() == Some(list.len() + 1) {
                    Ok(())
                } else {
                    Err(syn(line, format_args!("[{prefix}{}]", list.len() + 1), l))
                })
            };
            sec = if head == "System" {
                Sec::System
            } else if head == "Rules" {
                Sec::Rules
            } else if let Some(r) = numbered("Input", &ins) {
                r?;
                ins.push(Var {
                    line,
                    name: None,
                    range: None,
                    num_mfs: None,
                    mfs: Vec::new(),
                    enabled: true,
                    default: None,
                    lock_range: false,
                });
                Sec::Input
            } else if let Some(r) = numbered("Output", &outs) {
                r?;
                outs.push(Var {
                    line,
                    name: None,
                    range: None,
                    num_mfs: None,
                    mfs: Vec::new(),
                    enabled: true,
                    default: None,
                    lock_range: false,
                });
                Sec::Output
            } else {
                return Err(syn(
                    line,
                    "a section [System], [InputN], [OutputN] or [Rules]",
                    l,
                ));
            };
            continue;
        }
        if sec == Sec::Rules {
            rules.push((line, l.into()));
            continue;
        }
        let Some((key, value)) = l.split_once('=') else {
            return Err(syn(line, "'Key=Value'", l));
        };
        let (key, value) = (key.trim(), value.trim());
        match sec {
            Sec::None => return Err(syn(line, "a section such as [System]", l)),
            Sec::System => system.push((line, key.into(), unquote(value).into())),
            Sec::Input | Sec::Output => {
                let v = if sec == Sec::Input {
                    ins.last_mut()
                } else {
                    outs.last_mut()
                }
                .expect("section opened");
                match key {
                    "Name" => v.name = Some(identifier(line, unquote(value), "a variable")?),
                    "Range" => {
                        let r = bracketed(line, value, "the range")?;
                        if r.len() != 2 {
                            return Err(syn(line, "Range=[min max]", value));
                        }
                        v.range = Some((r[0], r[1]));
                    }
                    "NumMFs" => {
                        v.num_mfs = Some(value.parse().map_err(|_| syn(line, "a count", value))?)
                    }
                    k if k.starts_with("MF") => {
                        // MFi='name':'type',[params]
                        let parts: Vec<&str> = value.splitn(2, ':').collect();
                        if parts.len() != 2 {
                            return Err(syn(line, "MFi='name':'type',[parameters]", value));
                        }
                        let name = identifier(line, unquote(parts[0]), "a term")?;
                        let Some((ty, params)) = parts[1].split_once(',') else {
                            return Err(syn(line, "MFi='name':'type',[parameters]", value));
                        };
                        let params = bracketed(line, params, "the parameters")?;
                        if v.mfs.iter().any(|m| m.1 == name) {
                            return Err(EngineError::Duplicate {
                                line: Some(line),
                                what: "term",
                                name,
                            });
                        }
                        v.mfs.push((line, name, unquote(ty).into(), params));
                    }
                    "Enabled" => v.enabled = flag(line, value)?,
                    "Default" if sec == Sec::Output => {
                        v.default = Some(number::parse(value, "default").map_err(|e| e.at(line))?)
                    }
                    "LockRange" if sec == Sec::Output => v.lock_range = flag(line, value)?,
                    "LockPrevious" if sec == Sec::Output => {
                        if flag(line, value)? {
                            return Err(EngineError::unsupported(
                                "LockPrevious=1 (the output would depend on the previous evaluation)",
                            )
                            .at(line));
                        }
                    }
                    _ => return Err(syn(line, "Name, Range, NumMFs or MFi (or fuzzylite's Enabled; Default, LockRange, LockPrevious on outputs)", key)),
                }
            }
            Sec::Rules => unreachable!(),
        }
    }
    // [System]
    let mut name = String::new();
    let mut and = TNormKind::Minimum;
    let mut or = SNormKind::Maximum;
    let mut imp = None;
    let mut defuzz = Defuzzifier::WeightedAverage;
    let mut counts: [Option<(usize, usize)>; 3] = [None; 3];
    for (line, key, value) in &system {
        let line = *line;
        let v = value.as_str();
        match key.as_str() {
            "Name" => name = value.clone(),
            "Type" => {
                if v != "sugeno" {
                    return Err(EngineError::unsupported(format_args!(
                        "Type='{v}' (only sugeno systems)"
                    ))
                    .at(line));
                }
            }
            "Version" => {}
            "NumInputs" | "NumOutputs" | "NumRules" => {
                let n: usize = v.parse().map_err(|_| syn(line, "a count", v))?;
                let k = match key.as_str() { "NumInputs" => 0, "NumOutputs" => 1, _ => 2 };
                counts[k] = Some((line, n));
            }
            "AndMethod" => {
                and = TNORM_NAMES.iter().find(|t| t.0 == v).map(|t| t.1).ok_or_else(|| {
                    syn(line, "AndMethod 'prod' or 'min' (or fuzzylite's T-norm names)", v)
                })?
            }
            "OrMethod" => {
                or = SNORM_NAMES.iter().find(|t| t.0 == v).map(|t| t.1).ok_or_else(|| {
                    syn(line, "OrMethod 'max' or 'probor' (or fuzzylite's S-norm names)", v)
                })?
            }
            "ImpMethod" => imp = TNORM_NAMES.iter().find(|t| t.0 == v).map(|t| t.1),
            "AggMethod" => {}
            "DefuzzMethod" => {
                defuzz = match v {
                    "wtaver" => Defuzzifier::WeightedAverage,
                    "wtsum" => Defuzzifier::WeightedSum,
                    "centroid" | "bisector" | "mom" | "lom" | "som" => {
                        return Err(EngineError::unsupported(format_args!(
                            "DefuzzMethod='{v}' (Mamdani)"
                        ))
                        .at(line))
                    }
                    _ => return Err(syn(line, "DefuzzMethod 'wtaver' or 'wtsum'", v)),
                }
            }
            _ => return Err(syn(line, "a [System] key (Name, Type, Version, NumInputs, NumOutputs, NumRules, AndMethod, OrMethod, ImpMethod, AggMethod, DefuzzMethod)", key)),
        }
    }
    let check = |v: &Var, what: &str| -> Result<(String, (f64, f64)), EngineError> {
        let n = v
            .name
            .clone()
            .ok_or_else(|| syn(v.line, format_args!("Name= in this {what}"), "none"))?;
        let r = v
            .range
            .ok_or_else(|| syn(v.line, format_args!("Range= in this {what}"), "none"))?;
        if let Some(k) = v.num_mfs {
            if k != v.mfs.len() {
                return Err(syn(
                    v.line,
                    format_args!("NumMFs={k} membership functions"),
                    v.mfs.len(),
                ));
            }
        }
        Ok((n, r))
    };
    let mut inputs = Vec::new();
    for v in &ins {
        let (n, (lo, hi)) = check(v, "input")?;
        let mut var = InputVariable::new(n, lo, hi);
        var.enabled = v.enabled;
        for (line, tn, ty, p) in &v.mfs {
            let Some((_, kind, perm)) = MF_NAMES.iter().find(|m| m.0 == ty) else {
                return Err(if ty == "constant" || ty == "linear" {
                    EngineError::unsupported(format_args!("'{ty}' on an input")).at(*line)
                } else {
                    syn(*line, "a membership function (trimf, trapmf, gaussmf, gauss2mf, gbellmf, sigmf, dsigmf, psigmf, smf, zmf, pimf, rampmf, rectmf, cosinemf, spikemf, concavemf, binarymf)", ty)
                });
            };
            let p = unpadded(*line, ty, p, perm.len())?;
            let fl: Vec<f64> = perm.iter().map(|&i| p[i]).collect();
            var.terms.push((
                tn.clone(),
                InputTerm::new(*kind, &fl, 1.0).map_err(|e| e.at(*line))?,
            ));
        }
        inputs.push(var);
    }
    let n = inputs.len();
    let mut outputs = Vec::new();
    for v in &outs {
        let (name, (lo, hi)) = check(v, "output")?;
        let mut var = OutputVariable::new(name, lo, hi);
        var.defuzzifier = defuzz;
        var.default = v.default.unwrap_or(0.5 * (lo + hi));
        var.enabled = v.enabled;
        var.lock_range = v.lock_range;
        for (line, tn, ty, p) in &v.mfs {
            let want = match ty.as_str() {
                "constant" => 1,
                "linear" => n + 1,
                _ => p.len(),
            };
            let p = &unpadded(*line, ty, p, want)?;
            let term = match ty.as_str() {
                "constant" if p.len() == 1 => OutputTerm::Constant(p[0]),
                "linear" if p.len() == n + 1 => OutputTerm::Linear {
                    coefficients: p[..n].to_vec(),
                    constant: p[n],
                },
                "constant" => return Err(syn(*line, "one parameter for constant", p.len())),
                "linear" => return Err(syn(*line, format_args!("{} parameters for linear (one per input, then the constant)", n + 1), p.len())),
                _ => return Err(EngineError::unsupported(format_args!("output membership function '{ty}' (only constant and linear in Sugeno systems)")).at(*line)),
            };
            var.terms.push((tn.clone(), term));
        }
        outputs.push(var);
    }
    let mut block = RuleBlock::new(Some(and), Some(or));
    block.implication = imp;
    for (line, text) in &rules {
        block
            .rules
            .push(parse_rule(*line, text, &inputs, &outputs)?);
    }
    // Declared counts last, so that a bad membership function is reported first.
    for (k, have, what) in [
        (0, inputs.len(), "inputs"),
        (1, outputs.len(), "outputs"),
        (2, block.rules.len(), "rules"),
    ] {
        if let Some((line, n)) = counts[k] {
            if n != have {
                return Err(syn(
                    line,
                    format_args!("as many {what} as declared ({n})"),
                    format_args!("{have}"),
                ));
            }
        }
    }
    Engine::new(name, inputs, outputs, alloc::vec![block])
}

fn hedges_of(line: usize, code: f64) -> Result<Vec<Hedge>, EngineError> {
    let frac = libm_free_fract(code.abs());
    let mut h = Vec::new();
    if code < 0.0 {
        h.push(Hedge::Not);
    }
    if frac.abs() > 1e-6 {
        let Some((_, hs)) = HEDGE_CODES.iter().find(|(c, _)| (c - frac).abs() < 1e-6) else {
            return Err(syn(
                line,
                "a rule code: an integer, or with a hedge fraction .01 .05 .2 .3 .4 .99",
                code,
            ));
        };
        h.extend_from_slice(hs);
    }
    Ok(h)
}

fn libm_free_fract(x: f64) -> f64 {
    x - (x as u64) as f64
}

fn parse_rule(
    line: usize,
    text: &str,
    inputs: &[InputVariable],
    outputs: &[OutputVariable],
) -> Result<Rule, EngineError> {
    let form = "a rule 'i1 .. in, o1 .. om (weight) : 1|2'";
    let Some((left, conn)) = text.split_once(':') else {
        return Err(syn(line, form, text));
    };
    let and = match conn.trim() {
        "1" => true,
        "2" => false,
        c => return Err(syn(line, "connector 1 (AND) or 2 (OR) after ':'", c)),
    };
    let Some((codes, w)) = left.split_once('(') else {
        return Err(syn(line, form, text));
    };
    let w = w
        .trim()
        .strip_suffix(')')
        .ok_or_else(|| syn(line, "'(weight)'", w))?;
    let weight = number::parse(w, "rule weight").map_err(|e| e.at(line))?;
    let codes: Vec<f64> = codes
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| number::parse(t, "rule code").map_err(|e| e.at(line)))
        .collect::<Result<_, _>>()?;
    let (ni, no) = (inputs.len(), outputs.len());
    if codes.len() != ni + no {
        return Err(syn(
            line,
            format_args!("{ni} input and {no} output codes"),
            format_args!("{} codes", codes.len()),
        ));
    }
    let mut ante: Option<Antecedent> = None;
    for (i, &c) in codes[..ni].iter().enumerate() {
        let idx = c.abs() as usize;
        let hedges = hedges_of(line, c)?;
        let any = hedges.last() == Some(&Hedge::Any);
        if idx == 0 && !any {
            continue;
        }
        if idx > inputs[i].terms.len() {
            return Err(syn(
                line,
                format_args!(
                    "a term index of input '{}' (1 to {})",
                    inputs[i].name,
                    inputs[i].terms.len()
                ),
                c,
            ));
        }
        let p = Antecedent::Is(Proposition {
            input: i,
            hedges,
            term: if any { None } else { Some(idx - 1) },
        });
        ante = Some(match ante {
            None => p,
            Some(a) if and => Antecedent::And(Box::new(a), Box::new(p)),
            Some(a) => Antecedent::Or(Box::new(a), Box::new(p)),
        });
    }
    let Some(antecedent) = ante else {
        return Err(EngineError::invalid("the rule uses no input (all codes 0)").at(line));
    };
    let mut conclusions = Vec::new();
    for (j, &c) in codes[ni..].iter().enumerate() {
        // As fuzzylite (and Octave's toolkit): NOT and the hedge codes on an output
        // modify the rule's activation degree for that conclusion.
        let hedges = hedges_of(line, c)?;
        if hedges.contains(&Hedge::Any) {
            return Err(EngineError::unsupported("'any' (code .99) on an output").at(line));
        }
        let idx = c.abs() as usize;
        if idx == 0 {
            continue;
        }
        if idx > outputs[j].terms.len() {
            return Err(syn(
                line,
                format_args!(
                    "a term index of output '{}' (1 to {})",
                    outputs[j].name,
                    outputs[j].terms.len()
                ),
                c,
            ));
        }
        conclusions.push(Conclusion {
            output: j,
            hedges,
            term: idx - 1,
        });
    }
    if conclusions.is_empty() {
        return Err(EngineError::invalid("the rule sets no output (all output codes 0)").at(line));
    }
    Ok(Rule {
        antecedent,
        conclusions,
        weight,
    })
}
