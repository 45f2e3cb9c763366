//! The error enum of arm_dyn. Small and `Copy`: each variant names the offending
//! parameter and carries its value, so the Python side can say exactly what was wrong.

use core::fmt;

/// Why a constructor or a query of arm_dyn rejected its input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ArmError {
    /// A parameter that must be finite was NaN or infinite.
    NonFinite {
        /// Parameter name, e.g. `"masses[1]"`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter that must be strictly positive was zero or negative.
    NotPositive {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter that must be non-negative was negative.
    Negative {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter outside its admissible range.
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What was expected, e.g. `"<= lengths[1]"`.
        expected: &'static str,
    },
    /// A list (polygon vertices, waypoints) with too few entries.
    TooFew {
        /// Parameter name.
        name: &'static str,
        /// How many were given.
        got: usize,
        /// The minimum.
        min: usize,
    },
    /// A polygon that is not convex, or whose vertices are not counter-clockwise.
    NotConvex {
        /// Parameter name.
        name: &'static str,
        /// Index of the first offending vertex.
        index: usize,
    },
    /// Waypoint times (or other sequences) not strictly increasing.
    NotIncreasing {
        /// Parameter name.
        name: &'static str,
        /// Index of the first offending entry.
        index: usize,
    },
    /// The mass matrix became singular (should never happen for valid parameters).
    Singular {
        /// Its determinant.
        determinant: f64,
    },
}

impl fmt::Display for ArmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ArmError::NonFinite { name, value } => write!(f, "{name} must be finite, got {value}"),
            ArmError::NotPositive { name, value } => write!(f, "{name} must be > 0, got {value}"),
            ArmError::Negative { name, value } => write!(f, "{name} must be >= 0, got {value}"),
            ArmError::OutOfRange { name, value, expected } => {
                write!(f, "{name} must be {expected}, got {value}")
            }
            ArmError::TooFew { name, got, min } => {
                write!(f, "{name} needs at least {min} entries, got {got}")
            }
            ArmError::NotConvex { name, index } => write!(
                f,
                "{name} must be a convex polygon with counter-clockwise vertices (vertex {index} breaks it)"
            ),
            ArmError::NotIncreasing { name, index } => {
                write!(f, "{name} must be strictly increasing (entry {index} is not)")
            }
            ArmError::Singular { determinant } => {
                write!(f, "mass matrix is singular (determinant {determinant})")
            }
        }
    }
}

impl core::error::Error for ArmError {}

/// `Ok(v)` when `v` is finite, else [`ArmError::NonFinite`] naming `name`.
pub fn finite(name: &'static str, value: f64) -> Result<f64, ArmError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ArmError::NonFinite { name, value })
    }
}

/// `Ok(v)` when `v` is finite and > 0.
pub fn positive(name: &'static str, value: f64) -> Result<f64, ArmError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ArmError::NotPositive { name, value })
    }
}

/// `Ok(v)` when `v` is finite and >= 0.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, ArmError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(ArmError::Negative { name, value })
    }
}
