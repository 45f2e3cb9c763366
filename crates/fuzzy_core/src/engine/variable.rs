//! Input and output variables: range, range locking, terms; for outputs also the
//! default value, the aggregation of activations of one term and the defuzzifier.

use super::norm::SNormKind;
use super::term::{InputTerm, OutputTerm};
use alloc::string::String;
use alloc::vec::Vec;

/// An input variable.
#[derive(Clone, Debug, PartialEq)]
pub struct InputVariable {
    /// Its name (an identifier).
    pub name: String,
    /// `false`: every proposition on it has degree 0 (fuzzylite's `enabled: false`).
    pub enabled: bool,
    /// Range minimum.
    pub minimum: f64,
    /// Range maximum.
    pub maximum: f64,
    /// Clamp the input into `[minimum, maximum]` before anything else (`lock-range`).
    pub lock_range: bool,
    /// Named terms.
    pub terms: Vec<(String, InputTerm)>,
}

impl InputVariable {
    /// An enabled, unlocked input variable without terms.
    pub fn new(name: impl Into<String>, minimum: f64, maximum: f64) -> Self {
        InputVariable {
            name: name.into(),
            enabled: true,
            minimum,
            maximum,
            lock_range: false,
            terms: Vec::new(),
        }
    }

    /// Adds a term (builder style).
    pub fn with_term(mut self, name: impl Into<String>, term: InputTerm) -> Self {
        self.terms.push((name.into(), term));
        self
    }
}

/// How an output's activated terms become a number (fuzzylite's weighted defuzzifiers of
/// type TakagiSugeno).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Defuzzifier {
    /// `sum(w z) / sum(w)`
    WeightedAverage,
    /// `sum(w z)`, computed as fuzzylite does: `(sum(w z) / sum(w)) * sum(w)` (NaN, not 0,
    /// when all weights are 0).
    WeightedSum,
}

impl Defuzzifier {
    /// fuzzylite's class name.
    pub const fn name(self) -> &'static str {
        match self {
            Defuzzifier::WeightedAverage => "WeightedAverage",
            Defuzzifier::WeightedSum => "WeightedSum",
        }
    }
}

/// An output variable.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputVariable {
    /// Its name (an identifier).
    pub name: String,
    /// `false`: no rule activates it and its value is NaN.
    pub enabled: bool,
    /// Range minimum.
    pub minimum: f64,
    /// Range maximum.
    pub maximum: f64,
    /// Clamp the value (after the default is applied) into the range.
    pub lock_range: bool,
    /// The value when nothing fired (the defuzzified value is NaN); NaN for none.
    pub default: f64,
    /// Combines the activation degrees of one term hit by several rules; `None` sums
    /// them (fuzzylite's `aggregation: none`, which it treats as UnboundedSum).
    pub aggregation: Option<SNormKind>,
    /// The defuzzifier.
    pub defuzzifier: Defuzzifier,
    /// Named terms.
    pub terms: Vec<(String, OutputTerm)>,
}

impl OutputVariable {
    /// An enabled, unlocked output without terms: weighted average, no aggregation,
    /// default NaN.
    pub fn new(name: impl Into<String>, minimum: f64, maximum: f64) -> Self {
        OutputVariable {
            name: name.into(),
            enabled: true,
            minimum,
            maximum,
            lock_range: false,
            default: f64::NAN,
            aggregation: None,
            defuzzifier: Defuzzifier::WeightedAverage,
            terms: Vec::new(),
        }
    }

    /// Adds a term (builder style).
    pub fn with_term(mut self, name: impl Into<String>, term: OutputTerm) -> Self {
        self.terms.push((name.into(), term));
        self
    }
}
