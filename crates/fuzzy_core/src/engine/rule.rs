//! Rules and rule blocks: `if <antecedent> then <out> is <term> [and ...] [with <weight>]`.

use super::hedge::Hedge;
use super::norm::{SNormKind, TNormKind};
use alloc::boxed::Box;
use alloc::string::String;
use alloc::vec::Vec;

/// `input is [hedges] term`, or `input is [hedges] any` (then `term` is `None`).
#[derive(Clone, Debug, PartialEq)]
pub struct Proposition {
    /// Index of the input variable.
    pub input: usize,
    /// Hedges as written, applied right to left.
    pub hedges: Vec<Hedge>,
    /// Index of the term in the input; `None` for `any` (the last hedge).
    pub term: Option<usize>,
}

/// An antecedent: propositions joined by `and` (the block's conjunction) and `or` (its
/// disjunction); `and` binds tighter, both associate to the left, parentheses group.
#[derive(Clone, Debug, PartialEq)]
pub enum Antecedent {
    /// One proposition.
    Is(Proposition),
    /// `left and right`
    And(Box<Antecedent>, Box<Antecedent>),
    /// `left or right`
    Or(Box<Antecedent>, Box<Antecedent>),
}

impl Antecedent {
    /// Whether an `and` (`want_and`) or an `or` occurs anywhere.
    pub fn uses(&self, want_and: bool) -> bool {
        match self {
            Antecedent::Is(_) => false,
            Antecedent::And(l, r) => want_and || l.uses(want_and) || r.uses(want_and),
            Antecedent::Or(l, r) => !want_and || l.uses(want_and) || r.uses(want_and),
        }
    }

    /// Every proposition, left to right.
    pub fn propositions(&self) -> Vec<&Proposition> {
        let mut out = Vec::new();
        fn walk<'a>(a: &'a Antecedent, out: &mut Vec<&'a Proposition>) {
            match a {
                Antecedent::Is(p) => out.push(p),
                Antecedent::And(l, r) | Antecedent::Or(l, r) => {
                    walk(l, out);
                    walk(r, out);
                }
            }
        }
        walk(self, &mut out);
        out
    }
}

/// `output is [hedges] term` in a consequent.
#[derive(Clone, Debug, PartialEq)]
pub struct Conclusion {
    /// Index of the output variable.
    pub output: usize,
    /// Hedges as written: they modify the rule's activation degree (right to left) and,
    /// as in fuzzylite, the modified degree carries over to the conclusions after it.
    pub hedges: Vec<Hedge>,
    /// Index of the term in the output.
    pub term: usize,
}

/// One rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Rule {
    /// The `if` part.
    pub antecedent: Antecedent,
    /// The `then` part (at least one conclusion).
    pub conclusions: Vec<Conclusion>,
    /// Multiplies the antecedent's degree (`with w`; 1 when left out).
    pub weight: f64,
}

/// A block of rules sharing their operators.
#[derive(Clone, Debug, PartialEq)]
pub struct RuleBlock {
    /// Its name (may be empty).
    pub name: String,
    /// `false`: its rules never fire.
    pub enabled: bool,
    /// The `and` operator (required if a rule uses `and`).
    pub conjunction: Option<TNormKind>,
    /// The `or` operator (required if a rule uses `or`).
    pub disjunction: Option<SNormKind>,
    /// Kept for export only: Takagi-Sugeno defuzzifiers do not use the implication.
    pub implication: Option<TNormKind>,
    /// The rules, in order (the order matters for the summation order).
    pub rules: Vec<Rule>,
}

impl RuleBlock {
    /// An enabled block with the given operators and no rules (no implication).
    pub fn new(conjunction: Option<TNormKind>, disjunction: Option<SNormKind>) -> Self {
        RuleBlock {
            name: String::new(),
            enabled: true,
            conjunction,
            disjunction,
            implication: None,
            rules: Vec::new(),
        }
    }
}
