//! Numbers in FLL and FIS text: parsed like Python's `float` (`nan`, `inf`, `-inf`,
//! exponents), written in the shortest form that reads back to the same `f64`.

use crate::engine::EngineError;
use alloc::string::String;

/// Parses one number; `what` names it in the error.
pub fn parse(s: &str, what: &str) -> Result<f64, EngineError> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| EngineError::syntax(format_args!("a number ({what})"), format_args!("'{s}'")))
}

/// The shortest text that parses back to exactly `v`: `nan`, `inf`, `-inf`, `0.1`, `3`,
/// `1e-7`, `-0`.
pub fn write(v: f64) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let s = alloc::format!("{v:?}");
    match s.strip_suffix(".0") {
        Some(t) => t.into(),
        None => s,
    }
}
