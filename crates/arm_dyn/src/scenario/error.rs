//! [`ScenarioError`]: why a scenario could not be read or built, always with the key path
//! (`obstacles[2].radius`) or, for TOML text, the line and column; and the mapping of an
//! [`ArmError`] raised while building one part of a scenario onto its key.

use std::fmt;

use crate::error::ArmError;

/// Why a scenario could not be read or built. Keys are paths like `obstacles[2].radius`.
#[derive(Clone, Debug, PartialEq)]
pub enum ScenarioError {
    /// The text is not valid TOML.
    Syntax {
        /// The TOML parser's message.
        message: String,
        /// 1-based line of the error (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        column: usize,
    },
    /// The TOML is valid but does not match the schema: unknown or missing key, wrong
    /// type, wrong array length, unknown `kind`.
    Parse {
        /// Where.
        key: String,
        /// What was wrong and what was expected.
        message: String,
    },
    /// Every key is well-formed but a value is not admissible (e.g. a negative mass, a
    /// non-convex polygon, the arm overlapping an obstacle at the start).
    Invalid {
        /// Where.
        key: String,
        /// What was wrong and what was expected.
        message: String,
        /// The offending number, when the refusal is about one (a speed, an angle, a
        /// parameter of an [`ArmError`]); `None` for a structural refusal.
        value: Option<f64>,
    },
    /// A scenario file could not be read.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
}

impl ScenarioError {
    /// The key path the error is about (`""` for the whole document or a file error).
    pub fn key(&self) -> &str {
        match self {
            ScenarioError::Parse { key, .. } | ScenarioError::Invalid { key, .. } => key,
            ScenarioError::Syntax { .. } | ScenarioError::Io { .. } => "",
        }
    }

    /// The offending number of an `Invalid` error, if it has one.
    pub fn value(&self) -> Option<f64> {
        match self {
            ScenarioError::Invalid { value, .. } => *value,
            _ => None,
        }
    }

    pub(crate) fn invalid(key: impl Into<String>, message: impl Into<String>) -> Self {
        ScenarioError::Invalid {
            key: key.into(),
            message: message.into(),
            value: None,
        }
    }

    /// An `Invalid` error about the number `value`.
    pub(crate) fn invalid_value(
        key: impl Into<String>,
        message: impl Into<String>,
        value: f64,
    ) -> Self {
        ScenarioError::Invalid {
            key: key.into(),
            message: message.into(),
            value: Some(value),
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioError::Syntax {
                message,
                line,
                column,
            } => write!(f, "invalid TOML at line {line}, column {column}: {message}"),
            ScenarioError::Parse { key, message } | ScenarioError::Invalid { key, message, .. } => {
                if key.is_empty() {
                    write!(f, "{message}")
                } else {
                    write!(f, "{key}: {message}")
                }
            }
            ScenarioError::Io { path, message } => write!(f, "{path}: {message}"),
        }
    }
}

impl std::error::Error for ScenarioError {}

/// The value an [`ArmError`] is about (a count or an index as a float), if any.
fn arm_error_value(e: &ArmError) -> Option<f64> {
    match *e {
        ArmError::NonFinite { value, .. }
        | ArmError::NotPositive { value, .. }
        | ArmError::Negative { value, .. }
        | ArmError::OutOfRange { value, .. } => Some(value),
        ArmError::TooFew { got, .. } => Some(got as f64),
        ArmError::NotConvex { index, .. } | ArmError::NotIncreasing { index, .. } => {
            Some(index as f64)
        }
        ArmError::Singular { determinant } => Some(determinant),
    }
}

/// The name an [`ArmError`] gives its parameter, if any.
fn arm_error_name(e: &ArmError) -> Option<&'static str> {
    match *e {
        ArmError::NonFinite { name, .. }
        | ArmError::NotPositive { name, .. }
        | ArmError::Negative { name, .. }
        | ArmError::OutOfRange { name, .. }
        | ArmError::TooFew { name, .. }
        | ArmError::NotConvex { name, .. }
        | ArmError::NotIncreasing { name, .. } => Some(name),
        ArmError::Singular { .. } => None,
    }
}

/// An [`ArmError`] raised while building the part of the scenario at `prefix`, as
/// [`ScenarioError::Invalid`] with the key `prefix.name` (the parameter renamed by
/// `renames` from the Rust field name to the scenario key), or `prefix` alone when the
/// error names no key (e.g. a mass matrix that is not positive definite).
pub(crate) fn arm_error(prefix: &str, renames: &[(&str, &str)], e: ArmError) -> ScenarioError {
    let message = e.to_string();
    let key = match arm_error_name(&e) {
        Some(name)
            if name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_[].".contains(c)) =>
        {
            let (base, rest) = name.split_at(name.find('[').unwrap_or(name.len()));
            let base = renames
                .iter()
                .find(|(from, _)| *from == base)
                .map_or(base, |(_, to)| *to);
            let name = format!("{base}{rest}");
            if prefix.is_empty() {
                name
            } else {
                format!("{prefix}.{name}")
            }
        }
        _ => prefix.to_owned(),
    };
    ScenarioError::Invalid {
        key,
        message,
        value: arm_error_value(&e),
    }
}
