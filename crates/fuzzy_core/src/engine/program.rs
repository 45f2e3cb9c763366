//! Antecedents compiled once into postfix programs, so that an evaluation walks a flat
//! slice instead of a tree of boxes. The operations and their order are the tree's
//! (left operand, right operand, then the operator), so the results are the same bits.

use super::hedge::Hedge;
use super::norm::{SNormKind, TNormKind};
use super::rule::{Antecedent, RuleBlock};
use super::variable::InputVariable;
use alloc::vec::Vec;

/// One step of a compiled antecedent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Op {
    /// Push membership `slot` (flat index into the memberships) after the hedges
    /// `hedges[start..start + len]` (applied last to first).
    Mu {
        slot: usize,
        start: usize,
        len: usize,
    },
    /// Push a constant, then apply the hedges (`any`: 1; a disabled input: 0, no hedges).
    Const {
        value: f64,
        start: usize,
        len: usize,
    },
    /// Pop two, push the conjunction.
    And(TNormKind),
    /// Pop two, push the disjunction.
    Or(SNormKind),
    /// The whole program of a rule `x1 is A and x2 is B and ...` (left to right, no
    /// hedges, one operator): `t(t(mu[s0], mu[s1]), mu[s2])...` over
    /// `slots[start..start + len]`, the same operations as the tree, without the stack.
    AndChain {
        t: TNormKind,
        start: usize,
        len: usize,
    },
    /// As `AndChain` for `... or ... or ...`.
    OrChain {
        s: SNormKind,
        start: usize,
        len: usize,
    },
}

/// The compiled antecedents of an engine: one program per rule, hedges in one pool.
#[derive(Clone, Debug, PartialEq, Default)]
pub(crate) struct Programs {
    ops: Vec<Op>,
    /// `ops[bounds[r]..bounds[r + 1]]` is rule `r`'s program (rules of enabled blocks,
    /// in evaluation order).
    bounds: Vec<usize>,
    hedges: Vec<Hedge>,
    /// Membership slots of the chains.
    slots: Vec<usize>,
}

/// The slots of a left-deep chain of one operator (`want_and`) over plain propositions on
/// enabled inputs, or `None` if the antecedent is not of that shape.
fn chain(
    a: &Antecedent,
    want_and: bool,
    inputs: &[InputVariable],
    offsets: &[usize],
    out: &mut Vec<usize>,
) -> bool {
    match a {
        Antecedent::Is(p) => match p.term {
            Some(t) if p.hedges.is_empty() && inputs[p.input].enabled => {
                out.push(offsets[p.input] + t);
                true
            }
            _ => false,
        },
        Antecedent::And(l, r) if want_and => {
            matches!(**r, Antecedent::Is(_))
                && chain(l, want_and, inputs, offsets, out)
                && chain(r, want_and, inputs, offsets, out)
        }
        Antecedent::Or(l, r) if !want_and => {
            matches!(**r, Antecedent::Is(_))
                && chain(l, want_and, inputs, offsets, out)
                && chain(r, want_and, inputs, offsets, out)
        }
        _ => false,
    }
}

impl Programs {
    /// Compiles the rules of the enabled blocks, in order.
    pub(crate) fn new(
        inputs: &[InputVariable],
        input_offsets: &[usize],
        blocks: &[RuleBlock],
    ) -> Self {
        let mut p = Programs {
            bounds: alloc::vec![0],
            ..Default::default()
        };
        for b in blocks.iter().filter(|b| b.enabled) {
            for r in &b.rules {
                let mut slots = Vec::new();
                let start = p.slots.len();
                match &r.antecedent {
                    a @ Antecedent::And(..)
                        if chain(a, true, inputs, input_offsets, &mut slots) =>
                    {
                        p.slots.extend_from_slice(&slots);
                        p.ops.push(Op::AndChain {
                            t: b.conjunction.expect("validated"),
                            start,
                            len: slots.len(),
                        });
                    }
                    a @ Antecedent::Or(..)
                        if chain(a, false, inputs, input_offsets, &mut slots) =>
                    {
                        p.slots.extend_from_slice(&slots);
                        p.ops.push(Op::OrChain {
                            s: b.disjunction.expect("validated"),
                            start,
                            len: slots.len(),
                        });
                    }
                    a => p.compile(a, b, inputs, input_offsets),
                }
                p.bounds.push(p.ops.len());
            }
        }
        p
    }

    fn compile(
        &mut self,
        a: &Antecedent,
        b: &RuleBlock,
        inputs: &[InputVariable],
        offsets: &[usize],
    ) {
        match a {
            Antecedent::Is(prop) => {
                let start = self.hedges.len();
                if !inputs[prop.input].enabled {
                    self.ops.push(Op::Const {
                        value: 0.0,
                        start,
                        len: 0,
                    });
                    return;
                }
                match prop.term {
                    Some(t) => {
                        self.hedges.extend_from_slice(&prop.hedges);
                        self.ops.push(Op::Mu {
                            slot: offsets[prop.input] + t,
                            start,
                            len: prop.hedges.len(),
                        });
                    }
                    None => {
                        // `any` is last: it turns anything into 1, then the others apply.
                        let before = &prop.hedges[..prop.hedges.len() - 1];
                        self.hedges.extend_from_slice(before);
                        self.ops.push(Op::Const {
                            value: 1.0,
                            start,
                            len: before.len(),
                        });
                    }
                }
            }
            Antecedent::And(l, r) => {
                self.compile(l, b, inputs, offsets);
                self.compile(r, b, inputs, offsets);
                self.ops.push(Op::And(b.conjunction.expect("validated")));
            }
            Antecedent::Or(l, r) => {
                self.compile(l, b, inputs, offsets);
                self.compile(r, b, inputs, offsets);
                self.ops.push(Op::Or(b.disjunction.expect("validated")));
            }
        }
    }

    /// Runs rule `r`'s program on the memberships `mu` (`stack` is scratch space).
    #[inline]
    pub(crate) fn run(&self, r: usize, mu: &[f64], stack: &mut Vec<f64>) -> f64 {
        let ops = &self.ops[self.bounds[r]..self.bounds[r + 1]];
        match ops {
            [Op::AndChain { t, start, len }] => {
                let sl = &self.slots[*start..*start + *len];
                return sl[1..]
                    .iter()
                    .fold(mu[sl[0]], |acc, &k| t.compute(acc, mu[k]));
            }
            [Op::OrChain { s, start, len }] => {
                let sl = &self.slots[*start..*start + *len];
                return sl[1..]
                    .iter()
                    .fold(mu[sl[0]], |acc, &k| s.compute(acc, mu[k]));
            }
            _ => {}
        }
        stack.clear();
        let hedged = |mut v: f64, start: usize, len: usize| {
            for h in self.hedges[start..start + len].iter().rev() {
                v = h.apply(v);
            }
            v
        };
        for op in ops {
            match *op {
                Op::Mu { slot, start, len } => stack.push(hedged(mu[slot], start, len)),
                Op::Const { value, start, len } => stack.push(hedged(value, start, len)),
                Op::And(t) => {
                    let y = stack.pop().unwrap_or(f64::NAN);
                    let x = stack.pop().unwrap_or(f64::NAN);
                    stack.push(t.compute(x, y));
                }
                Op::Or(s) => {
                    let y = stack.pop().unwrap_or(f64::NAN);
                    let x = stack.pop().unwrap_or(f64::NAN);
                    stack.push(s.compute(x, y));
                }
                Op::AndChain { .. } | Op::OrChain { .. } => unreachable!("a whole program"),
            }
        }
        stack.pop().unwrap_or(f64::NAN)
    }
}
