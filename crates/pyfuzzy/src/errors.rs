//! The Python exception tree and the mapping of the Rust error enums onto it.
//!
//! ```text
//! PyfuzzyError(Exception)                 base of everything pyfuzzy raises
//! ├── FuzzyError(PyfuzzyError, ValueError)     fuzzy_core::FuzzyError
//! ├── ArmError(PyfuzzyError, ValueError)       arm_dyn::ArmError
//! ├── ScenarioError(PyfuzzyError, ValueError)  arm_dyn scenario files (file, key, expected)
//! ├── InputError(PyfuzzyError, ValueError)     a bad value at the binding boundary
//! │                                            (NaN/inf, wrong shape, ragged/empty tables)
//! └── InputTypeError(PyfuzzyError, TypeError)  a wrong Python type or numpy dtype
//! ```
//!
//! The classes need two bases each (so `except ValueError` keeps working), which
//! `create_exception!` cannot express: they are built once with `type(name, bases, ns)`
//! and cached. Every mapped error carries attributes for programmatic use: `kind` (the
//! Rust variant's name), `param` (the offending parameter, or `None`) and `value` (its
//! value, or `None`; for an `InputTypeError` the type or dtype given, a `str`).
//!
//! Each Rust error enum is mapped in exactly one `match` ([`fuzzy_err`], [`arm_err`],
//! `scenario::scenario_err`).

use pyo3::exceptions::{PyException, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};

/// The cached exception classes.
pub struct Exceptions {
    pub base: Py<PyType>,
    pub fuzzy: Py<PyType>,
    pub arm: Py<PyType>,
    pub scenario: Py<PyType>,
    pub input: Py<PyType>,
    pub input_type: Py<PyType>,
}

static EXCEPTIONS: PyOnceLock<Exceptions> = PyOnceLock::new();

fn make_type<'py>(
    py: Python<'py>,
    name: &str,
    bases: &[Bound<'py, PyType>],
    doc: &str,
) -> PyResult<Py<PyType>> {
    let ns = PyDict::new(py);
    ns.set_item("__module__", "pyfuzzy")?;
    ns.set_item("__doc__", doc)?;
    let bases = PyTuple::new(py, bases)?;
    let ty = py.get_type::<PyType>().call1((name, bases, ns))?;
    Ok(ty.cast_into::<PyType>()?.unbind())
}

fn build(py: Python<'_>) -> PyResult<Exceptions> {
    let value_error = py.get_type::<PyValueError>();
    let type_error = py.get_type::<PyTypeError>();
    let base = make_type(
        py,
        "PyfuzzyError",
        &[py.get_type::<PyException>()],
        "Base class of every error raised by pyfuzzy.\n\nAttributes: `kind` (the Rust \
         error variant, e.g. 'NonFinite'), `param` (the offending parameter or None), \
         `value` (its value or None).",
    )?;
    let b = base.bind(py).clone();
    let fuzzy = make_type(
        py,
        "FuzzyError",
        &[b.clone(), value_error.clone()],
        "A membership function, rule base or FIS preset was rejected (fuzzy_core::FuzzyError).",
    )?;
    let arm = make_type(
        py,
        "ArmError",
        &[b.clone(), value_error.clone()],
        "An arm, obstacle, motion, controller or simulation parameter was rejected \
         (arm_dyn::ArmError).",
    )?;
    let scenario = make_type(
        py,
        "ScenarioError",
        &[b.clone(), value_error.clone()],
        "A scenario (TOML file or dict) is invalid; the message names the file, the key \
         and what was expected.",
    )?;
    let input = make_type(
        py,
        "InputError",
        &[b.clone(), value_error],
        "A value passed to pyfuzzy is unusable: NaN or infinite, wrong shape, empty or \
         ragged.",
    )?;
    let input_type = make_type(
        py,
        "InputTypeError",
        &[b, type_error],
        "A value passed to pyfuzzy has the wrong Python type or numpy dtype.",
    )?;
    Ok(Exceptions {
        base,
        fuzzy,
        arm,
        scenario,
        input,
        input_type,
    })
}

/// The exception classes (built on first use).
pub fn exceptions(py: Python<'_>) -> PyResult<&Exceptions> {
    EXCEPTIONS.get_or_try_init(py, || build(py))
}

/// Which class of the tree.
#[derive(Clone, Copy, Debug)]
pub enum Class {
    Fuzzy,
    Arm,
    Scenario,
    Input,
    InputType,
}

/// An instance of `class` with message `msg` and the `kind`/`param`/`value` attributes.
pub fn raise(
    py: Python<'_>,
    class: Class,
    msg: String,
    kind: &str,
    param: Option<&str>,
    value: Option<f64>,
) -> PyErr {
    let make = || -> PyResult<PyErr> {
        let exc = exceptions(py)?;
        let ty = match class {
            Class::Fuzzy => &exc.fuzzy,
            Class::Arm => &exc.arm,
            Class::Scenario => &exc.scenario,
            Class::Input => &exc.input,
            Class::InputType => &exc.input_type,
        };
        let obj = ty.bind(py).call1((msg.clone(),))?;
        obj.setattr("kind", kind)?;
        obj.setattr("param", param)?;
        obj.setattr("value", value)?;
        Ok(PyErr::from_value(obj))
    };
    match make() {
        Ok(e) => e,
        // Building the exception itself failed (out of memory...): still raise something.
        Err(_) => PyValueError::new_err(msg),
    }
}

/// The argument a message is about: the name in backticks it starts with
/// ("`q` must have shape (..., 2), ..." -> `q`), so that every argument error fills
/// `param` (issue 17 item 10).
fn leading_param(msg: &str) -> Option<&str> {
    let rest = msg.strip_prefix('`')?;
    let name = &rest[..rest.find('`')?];
    (!name.is_empty()).then_some(name)
}

/// A bad value at the boundary (`InputError`, a `ValueError`); `param` is the argument
/// named in backticks at the start of the message.
pub fn input_err(msg: impl Into<String>) -> PyErr {
    let msg = msg.into();
    let param = leading_param(&msg).map(str::to_owned);
    Python::attach(|py| raise(py, Class::Input, msg, "Input", param.as_deref(), None))
}

/// A bad value naming the parameter and its value (`InputError`).
pub fn input_value_err(param: &str, value: f64, msg: impl Into<String>) -> PyErr {
    Python::attach(|py| {
        raise(
            py,
            Class::Input,
            msg.into(),
            "Input",
            Some(param),
            Some(value),
        )
    })
}

/// What a type message says was given: the text after its last "got " up to the end or a
/// parenthesised detail ("`h` must be a float, got str" -> "str").
fn given_type(msg: &str) -> Option<&str> {
    let rest = &msg[msg.rfind("got ")? + 4..];
    let given = rest.split(" (").next()?.trim_end_matches(['.', ';']);
    (!given.is_empty()).then_some(given)
}

/// A wrong type or dtype (`InputTypeError`, a `TypeError`); `param` as for [`input_err`],
/// `value` the type or dtype given (a `str`, from the message's "got ...").
pub fn type_err(msg: impl Into<String>) -> PyErr {
    let msg = msg.into();
    let param = leading_param(&msg).map(str::to_owned);
    let given = given_type(&msg).map(str::to_owned);
    Python::attach(|py| {
        let e = raise(py, Class::InputType, msg, "Type", param.as_deref(), None);
        if let Some(g) = given {
            let _ = e.value(py).setattr("value", g);
        }
        e
    })
}

/// `fuzzy_core::FuzzyError` -> `pyfuzzy.FuzzyError`. The single mapping of that enum.
pub fn fuzzy_err(e: fuzzy_core::FuzzyError) -> PyErr {
    use fuzzy_core::FuzzyError as F;
    let msg = e.to_string();
    let (kind, param, value): (&str, Option<&str>, Option<f64>) = match e {
        F::NonFinite { param, value } => ("NonFinite", Some(param), Some(value)),
        F::Unordered { param, value, .. } => ("Unordered", Some(param), Some(value)),
        F::NotPositive { param, value } => ("NotPositive", Some(param), Some(value)),
        F::ZeroWidth { param, value } => ("ZeroWidth", Some(param), Some(value)),
        F::Empty { param } => ("Empty", Some(param), None),
        F::Capacity { param, len, .. } => ("Capacity", Some(param), Some(len as f64)),
        F::SetIndex { index, .. } => ("SetIndex", Some("rules"), Some(index as f64)),
        F::LengthMismatch { param, len, .. } => ("LengthMismatch", Some(param), Some(len as f64)),
        F::RuleArity { len, .. } => ("RuleArity", Some("rules"), Some(len as f64)),
    };
    Python::attach(|py| raise(py, Class::Fuzzy, msg, kind, param, value))
}

/// `arm_dyn::ArmError` -> `pyfuzzy.ArmError`.
pub fn arm_err(e: arm_dyn::ArmError) -> PyErr {
    arm_err_as(Class::Arm, e)
}

/// An `arm_dyn::ArmError` from checking a function argument -> `pyfuzzy.InputError`, the
/// argument's name in backticks as in every argument error.
pub fn arm_input_err(e: arm_dyn::ArmError) -> PyErr {
    arm_err_as(Class::Input, e)
}

/// The single mapping of `arm_dyn::ArmError`'s variants.
fn arm_err_as(class: Class, e: arm_dyn::ArmError) -> PyErr {
    use arm_dyn::ArmError as A;
    let mut msg = e.to_string();
    let (kind, param, value): (&str, Option<&str>, Option<f64>) = match e {
        A::NonFinite { name, value } => ("NonFinite", Some(name), Some(value)),
        A::NotPositive { name, value } => ("NotPositive", Some(name), Some(value)),
        A::Negative { name, value } => ("Negative", Some(name), Some(value)),
        A::OutOfRange { name, value, .. } => ("OutOfRange", Some(name), Some(value)),
        A::TooFew { name, got, .. } => ("TooFew", Some(name), Some(got as f64)),
        A::NotConvex { name, index } => ("NotConvex", Some(name), Some(index as f64)),
        A::NotIncreasing { name, index } => ("NotIncreasing", Some(name), Some(index as f64)),
        A::Singular { determinant } => ("Singular", None, Some(determinant)),
    };
    if let (Class::Input, Some(name)) = (class, param) {
        if let Some(rest) = msg.strip_prefix(name) {
            msg = format!("`{name}`{rest}");
        }
    }
    Python::attach(|py| raise(py, class, msg, kind, param, value))
}

/// `fuzzy_core::engine::EngineError` -> `pyfuzzy.FuzzyError` (the single mapping of that
/// enum): the message starts with the file (if any) and names the line; `kind` is the
/// variant (`Syntax`, `Unsupported`, `Duplicate`, `Unknown`, `Invalid`, `Capacity`),
/// `param` the name or feature concerned (if any), `value` the 1-based line (if any).
pub fn engine_err(e: fuzzy_core::engine::EngineError, file: Option<&std::path::Path>) -> PyErr {
    use fuzzy_core::engine::EngineError as E;
    let msg = match file {
        Some(f) => format!("{}: {e}", f.display()),
        None => e.to_string(),
    };
    let line = e.line().map(|l| l as f64);
    let (kind, param): (&str, Option<String>) = match &e {
        E::Syntax { .. } => ("Syntax", None),
        E::Unsupported { feature, .. } => ("Unsupported", Some(feature.clone())),
        E::Duplicate { name, .. } => ("Duplicate", Some(name.clone())),
        E::Unknown { name, .. } => ("Unknown", Some(name.clone())),
        E::Invalid { .. } => ("Invalid", None),
        E::Capacity { what, len, .. } => ("Capacity", Some(format!("{what}: {len}"))),
    };
    Python::attach(|py| raise(py, Class::Fuzzy, msg, kind, param.as_deref(), line))
}

/// Registers the classes as module attributes.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let exc = exceptions(py)?;
    m.add("PyfuzzyError", exc.base.bind(py))?;
    m.add("FuzzyError", exc.fuzzy.bind(py))?;
    m.add("ArmError", exc.arm.bind(py))?;
    m.add("ScenarioError", exc.scenario.bind(py))?;
    m.add("InputError", exc.input.bind(py))?;
    m.add("InputTypeError", exc.input_type.bind(py))?;
    Ok(())
}
