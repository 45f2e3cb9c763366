//! The body of an exported `evaluate`, written once for Rust and C: the kernels have the
//! same names and signatures in both, so only declarations, literals and the NaN test
//! differ ([`Lang`]). The statements follow `Engine::evaluate` operation for operation.

use crate::engine::{Antecedent, Defuzzifier, Engine, Hedge, OutputTerm, RuleBlock, SNormKind};
use alloc::collections::BTreeMap;
use alloc::format;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt::Write;

/// What differs between the target languages.
pub trait Lang {
    /// A float literal (`F::NAN`, `INFINITY`, `0.5`...).
    fn lit(&self, v: f64) -> String;
    /// Declares a mutable float variable.
    fn var(&self, name: &str, init: &str) -> String;
    /// Tests for NaN.
    fn is_nan(&self, e: &str) -> String;
    /// Writes output `j`.
    fn set_out(&self, j: usize, e: &str) -> String;
    /// Leaves the fast body: a value was not finite, the exact body must run.
    fn bail(&self) -> String;
}

fn membership_name(i: usize, t: usize) -> String {
    format!("m{i}_{t}")
}

/// Common subexpressions of the antecedents: an `and`/`or` node computed before (same
/// operator, same operands, so the same bits) is reused instead of recomputed, e.g. the
/// prefix `m0 * m1` shared by the rules of a complete grid.
struct Cse<'a> {
    seen: BTreeMap<String, String>,
    lines: &'a mut String,
    block: usize,
}

impl Cse<'_> {
    fn name(&mut self, expr: String, l: &dyn Lang) -> String {
        if let Some(v) = self.seen.get(&expr) {
            return v.clone();
        }
        let v = format!("c{}_{}", self.block, self.seen.len());
        let _ = writeln!(self.lines, "    {}", l.var(&v, &expr));
        self.seen.insert(expr, v.clone());
        v
    }
}

fn antecedent(
    a: &Antecedent,
    b: &RuleBlock,
    e: &Engine,
    l: &dyn Lang,
    cse: &mut Cse<'_>,
) -> String {
    match a {
        Antecedent::Is(p) => {
            if !e.inputs()[p.input].enabled {
                return l.lit(0.0);
            }
            let mut hedges: &[Hedge] = &p.hedges;
            let mut s = match p.term {
                Some(t) => membership_name(p.input, t),
                None => {
                    // `any` (the last hedge) gives 1 whatever it is applied to.
                    hedges = &hedges[..hedges.len() - 1];
                    l.lit(1.0)
                }
            };
            for h in hedges.iter().rev() {
                s = match h.kernel() {
                    Some(k) => format!("{k}({s})"),
                    None => l.lit(1.0),
                };
            }
            s
        }
        Antecedent::And(x, y) | Antecedent::Or(x, y) => {
            let op = match a {
                Antecedent::And(..) => b.conjunction.expect("validated").kernel(),
                _ => b.disjunction.expect("validated").kernel(),
            };
            let (x, y) = (antecedent(x, b, e, l, cse), antecedent(y, b, e, l, cse));
            cse.name(format!("{op}({x}, {y})"), l)
        }
    }
}

fn used_memberships(e: &Engine) -> Vec<(usize, usize)> {
    let mut used = Vec::new();
    for b in e.blocks().iter().filter(|b| b.enabled) {
        for r in &b.rules {
            for p in r.antecedent.propositions() {
                if let Some(t) = p.term {
                    if e.inputs()[p.input].enabled && !used.contains(&(p.input, t)) {
                        used.push((p.input, t));
                    }
                }
            }
        }
    }
    used.sort_unstable();
    used
}

fn linear(coefficients: &[f64], constant: f64, l: &dyn Lang) -> String {
    let mut s = String::new();
    for (i, c) in coefficients.iter().enumerate() {
        s = if i == 0 {
            format!("{} * x{i}", l.lit(*c))
        } else {
            format!("({s} + {} * x{i})", l.lit(*c))
        };
    }
    format!("{s} + {}", l.lit(constant))
}

/// Whether aggregating a NaN or infinite activation always leaves the aggregated degree
/// NaN or infinite for good (then checking the final degree is enough): the sum (no
/// aggregation), AlgebraicSum, EinsteinSum, HamacherSum, NormalizedSum, UnboundedSum. Not
/// Maximum (it drops a -inf), BoundedSum (+inf becomes 1), DrasticSum, NilpotentMaximum.
fn propagates(agg: Option<SNormKind>) -> bool {
    matches!(
        agg,
        None | Some(
            SNormKind::UnboundedSum
                | SNormKind::AlgebraicSum
                | SNormKind::EinsteinSum
                | SNormKind::HamacherSum
                | SNormKind::NormalizedSum
        )
    )
}

/// The statements of `evaluate`, given `x[i]` (inputs) and `set_out` (outputs), indented
/// by four spaces.
///
/// `fast`: without fuzzylite's `nan_to_num` of every activation and aggregated degree,
/// which is the identity on finite values; instead the body adds `g - g` (0 if finite,
/// NaN otherwise) of every final aggregated degree, and `w - w` of every activation of an
/// output whose aggregation can swallow a non-finite value (see [`propagates`]), into
/// eight checksums and bails out (to the exact body) unless they are all 0. Without a
/// non-finite activation the aggregated degrees only become non-finite by overflow, which
/// then lasts to the final value; so the fast body returns only results that the exact
/// body gives too, bit for bit.
pub fn body(e: &Engine, l: &dyn Lang, fast: bool) -> String {
    let act = |v: &str| -> String {
        if fast {
            String::from(v)
        } else {
            format!("activation({v})")
        }
    };
    let mut nchk = 0usize;
    let mut s = String::new();
    let ind = "    ";
    for (i, v) in e.inputs().iter().enumerate() {
        let x = if v.lock_range {
            format!("clip(x[{i}], {}, {})", l.lit(v.minimum), l.lit(v.maximum))
        } else {
            format!("x[{i}]")
        };
        let _ = writeln!(s, "{ind}{}", l.var(&format!("x{i}"), &x));
    }
    for (i, t) in used_memberships(e) {
        let term = &e.inputs()[i].terms[t].1;
        let mut args = format!("x{i}");
        for p in term.params().iter().chain([&term.height()]) {
            args.push_str(", ");
            args.push_str(&l.lit(*p));
        }
        let _ = writeln!(
            s,
            "{ind}{}",
            l.var(
                &membership_name(i, t),
                &format!("{}({args})", term.kind().kernel())
            )
        );
    }
    let mut declared: Vec<Vec<bool>> = e
        .outputs()
        .iter()
        .map(|o| vec![false; o.terms.len()])
        .collect();
    let _ = writeln!(s, "{ind}{}", l.var("w", &l.lit(0.0)));
    if fast {
        for k in 0..8 {
            let _ = writeln!(s, "{ind}{}", l.var(&format!("chk{k}"), &l.lit(0.0)));
        }
    }
    for (bi, b) in e.blocks().iter().enumerate().filter(|(_, b)| b.enabled) {
        // Subexpressions are shared within a block (its operators are fixed).
        let mut seen = BTreeMap::new();
        for (ri, r) in b.rules.iter().enumerate() {
            let _ = writeln!(s, "{ind}// block {bi}, rule {ri}");
            let degree = {
                let mut cse = Cse {
                    seen: core::mem::take(&mut seen),
                    lines: &mut s,
                    block: bi,
                };
                let d = antecedent(&r.antecedent, b, e, l, &mut cse);
                seen = cse.seen;
                d
            };
            let _ = writeln!(s, "{ind}w = {} * {degree};", l.lit(r.weight));
            for c in &r.conclusions {
                let o = &e.outputs()[c.output];
                if !o.enabled {
                    continue;
                }
                for h in c.hedges.iter().rev() {
                    match h.kernel() {
                        Some(k) => {
                            let _ = writeln!(s, "{ind}w = {k}(w);");
                        }
                        None => {
                            let _ = writeln!(s, "{ind}w = {};", l.lit(1.0));
                        }
                    }
                }
                if fast && !propagates(o.aggregation) {
                    let _ = writeln!(s, "{ind}chk{} += w - w;", nchk % 8);
                    nchk += 1;
                }
                let g = format!("g{}_{}", c.output, c.term);
                if declared[c.output][c.term] {
                    let agg = match o.aggregation {
                        Some(a) => format!("{}({g}, {})", a.kernel(), act("w")),
                        None => format!("{g} + {}", act("w")),
                    };
                    let _ = writeln!(s, "{ind}{g} = {};", act(&agg));
                } else {
                    declared[c.output][c.term] = true;
                    let _ = writeln!(s, "{ind}{}", l.var(&g, &act("w")));
                }
            }
        }
    }
    if fast {
        for (j, d) in declared.iter().enumerate() {
            for (t, used) in d.iter().enumerate() {
                if *used {
                    let _ = writeln!(s, "{ind}chk{} += g{j}_{t} - g{j}_{t};", nchk % 8);
                    nchk += 1;
                }
            }
        }
        let _ = writeln!(
            s,
            "{ind}if (!((((chk0 + chk1) + (chk2 + chk3)) + ((chk4 + chk5) + (chk6 + chk7))) == {})) {{ {} }}",
            l.lit(0.0),
            l.bail()
        );
    }
    for (j, o) in e.outputs().iter().enumerate() {
        let _ = writeln!(s, "{ind}// output {j}: {}", o.name);
        if !o.enabled {
            let _ = writeln!(s, "{ind}{}", l.set_out(j, &l.lit(f64::NAN)));
            continue;
        }
        let order = &e.activation_order()[j];
        let _ = writeln!(s, "{ind}{{");
        let ind2 = "        ";
        let init = if order.is_empty() { f64::NAN } else { 0.0 };
        let _ = writeln!(s, "{ind2}{}", l.var("ws", &l.lit(init)));
        let _ = writeln!(s, "{ind2}{}", l.var("sw", &l.lit(0.0)));
        for &t in order {
            let z = match &o.terms[t].1 {
                OutputTerm::Constant(c) => l.lit(*c),
                OutputTerm::Linear {
                    coefficients,
                    constant,
                } => format!("({})", linear(coefficients, *constant, l)),
            };
            let _ = writeln!(s, "{ind2}ws += g{j}_{t} * {z};");
            let _ = writeln!(s, "{ind2}sw += g{j}_{t};");
        }
        let f = match o.defuzzifier {
            Defuzzifier::WeightedAverage => "weighted_average",
            Defuzzifier::WeightedSum => "weighted_sum",
        };
        let _ = writeln!(s, "{ind2}{}", l.var("v", &format!("{f}(ws, sw)")));
        if !o.default.is_nan() {
            let _ = writeln!(
                s,
                "{ind2}if ({}) {{ v = {}; }}",
                l.is_nan("v"),
                l.lit(o.default)
            );
        }
        if o.lock_range {
            let _ = writeln!(
                s,
                "{ind2}v = clip(v, {}, {});",
                l.lit(o.minimum),
                l.lit(o.maximum)
            );
        }
        let _ = writeln!(s, "{ind2}{}", l.set_out(j, "v"));
        let _ = writeln!(s, "{ind}}}");
    }
    s
}

/// A C / Rust identifier from the engine's name (`engine` if it has none).
pub fn ident(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert_str(0, "engine");
    }
    s
}
