//! Errors of the general engine and of its FLL / FIS formats.

use alloc::string::{String, ToString};
use core::fmt;

/// Why an engine, or the FLL / FIS text describing it, was rejected.
///
/// Every variant carries the 1-based `line` of the text it comes from (`None` when the
/// engine was built in code, or the problem is not tied to one line).
#[derive(Clone, Debug, PartialEq)]
pub enum EngineError {
    /// The text does not follow the format: `expected` says what was expected there,
    /// `found` what was found.
    Syntax {
        /// 1-based line.
        line: Option<usize>,
        /// What the format requires there.
        expected: String,
        /// What the text has.
        found: String,
    },
    /// A valid fuzzylite or MATLAB feature this engine does not implement (refused by name,
    /// never ignored): a Mamdani defuzzifier, `lock-previous`, an activation other than
    /// General, ...
    Unsupported {
        /// 1-based line.
        line: Option<usize>,
        /// The feature, by its name in the format.
        feature: String,
    },
    /// Two variables, or two terms of one variable, share a name (which would make a
    /// rule ambiguous).
    Duplicate {
        /// 1-based line.
        line: Option<usize>,
        /// `"variable"` or `"term"`.
        what: &'static str,
        /// The repeated name.
        name: String,
    },
    /// A rule names a variable or term that does not exist.
    Unknown {
        /// 1-based line.
        line: Option<usize>,
        /// `"variable"`, `"input variable"`, `"output variable"` or `"term"`.
        what: &'static str,
        /// The name as written.
        name: String,
    },
    /// A value is out of its domain (a NaN parameter, a Linear term without one
    /// coefficient per input, a rule using `and` in a block without conjunction, ...).
    Invalid {
        /// 1-based line.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// More inputs than [`super::MAX_INPUTS`], or no input / no output.
    Capacity {
        /// `"inputs"` or `"outputs"`.
        what: &'static str,
        /// How many the engine has.
        len: usize,
        /// The allowed range.
        min: usize,
        /// The allowed range.
        max: usize,
    },
}

impl EngineError {
    /// `Invalid` without a line.
    pub fn invalid(message: impl fmt::Display) -> Self {
        EngineError::Invalid {
            line: None,
            message: message.to_string(),
        }
    }

    /// `Syntax` without a line.
    pub fn syntax(expected: impl fmt::Display, found: impl fmt::Display) -> Self {
        EngineError::Syntax {
            line: None,
            expected: expected.to_string(),
            found: found.to_string(),
        }
    }

    /// `Unsupported` without a line.
    pub fn unsupported(feature: impl fmt::Display) -> Self {
        EngineError::Unsupported {
            line: None,
            feature: feature.to_string(),
        }
    }

    /// The 1-based line, if any.
    pub fn line(&self) -> Option<usize> {
        match self {
            EngineError::Syntax { line, .. }
            | EngineError::Unsupported { line, .. }
            | EngineError::Duplicate { line, .. }
            | EngineError::Unknown { line, .. }
            | EngineError::Invalid { line, .. } => *line,
            EngineError::Capacity { .. } => None,
        }
    }

    /// The same error at `line` (kept if it already has one).
    pub fn at(mut self, at: usize) -> Self {
        match &mut self {
            EngineError::Syntax { line, .. }
            | EngineError::Unsupported { line, .. }
            | EngineError::Duplicate { line, .. }
            | EngineError::Unknown { line, .. }
            | EngineError::Invalid { line, .. } => {
                if line.is_none() {
                    *line = Some(at);
                }
            }
            EngineError::Capacity { .. } => {}
        }
        self
    }

    /// The variant's name (`"Syntax"`, `"Unsupported"`, ...).
    pub fn kind(&self) -> &'static str {
        match self {
            EngineError::Syntax { .. } => "Syntax",
            EngineError::Unsupported { .. } => "Unsupported",
            EngineError::Duplicate { .. } => "Duplicate",
            EngineError::Unknown { .. } => "Unknown",
            EngineError::Invalid { .. } => "Invalid",
            EngineError::Capacity { .. } => "Capacity",
        }
    }
}

impl fmt::Display for EngineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(line) = self.line() {
            write!(f, "line {line}: ")?;
        }
        match self {
            EngineError::Syntax {
                expected, found, ..
            } => write!(f, "expected {expected}, found {found}"),
            EngineError::Unsupported { feature, .. } => write!(f, "unsupported: {feature}"),
            EngineError::Duplicate { what, name, .. } => {
                write!(f, "duplicate {what} name '{name}'")
            }
            EngineError::Unknown { what, name, .. } => write!(f, "unknown {what} '{name}'"),
            EngineError::Invalid { message, .. } => f.write_str(message),
            EngineError::Capacity {
                what,
                len,
                min,
                max,
                ..
            } => write!(f, "{len} {what}, expected {min} to {max}"),
        }
    }
}

impl core::error::Error for EngineError {}
