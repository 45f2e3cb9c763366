//! Python values <-> arm_dyn's schema, in one place:
//!
//! * Python -> [`toml::Value`] ([`to_toml`]): a dict as `tomllib` returns it (or keyword
//!   arguments gathered into one), then read by arm_dyn's own deserializer
//!   ([`arm_dyn::scenario::part_from_value`]), so defaults, key names and errors are
//!   arm_dyn's, the same as for a file.
//! * arm_dyn -> Python ([`node_to_py`], [`to_py`]): any type with a serde `Serialize`
//!   (scenarios, settings, gains, metrics) through arm_dyn's [`Node`] tree: maps to dicts,
//!   sequences to lists, `None` to `None`. No field is listed here.

use arm_dyn::scenario::value_ser::Node;
use arm_dyn::scenario::{part_from_value, part_to_node, ScenarioError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::convert::type_name;
use crate::errors::{input_err, raise, type_err, Class};

/// A schema error in a Python value (`ScenarioError` of kind `Parse`, keyed).
fn parse_err(py: Python<'_>, msg: String, key: &str) -> PyErr {
    raise(py, Class::Scenario, msg, "Parse", Some(key), None)
}

/// Deepest nesting of tables and arrays [`to_toml`] reads (the deepest scenario key is 4
/// levels down; the TOML parser's own limit is about 80). Deeper values, a list that
/// contains itself included, are a `ScenarioError` naming the key path, never a stack
/// overflow.
pub const MAX_DEPTH: usize = 64;

/// The objects hook of [`to_toml_with`]: the table an object stands for (a scene object's
/// description in the file layout), or `None` for any other value.
pub type Objects = for<'py> fn(&Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>>;

/// A Python value (as `tomllib` returns it; tuples and numpy arrays and scalars accepted)
/// -> `toml::Value`; `path` is the key path and `source` the prefix of error messages.
pub fn to_toml(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    path: &str,
    source: &str,
) -> PyResult<toml::Value> {
    to_toml_at(py, obj, path, source, None, 0)
}

/// [`to_toml`] where `objects` may stand, anywhere in the value, for a table (the scene
/// objects of `Scenario(...)`). The one walk over a Python value, so the one
/// [`MAX_DEPTH`] bound covers every conversion path.
pub fn to_toml_with(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    path: &str,
    source: &str,
    objects: Objects,
) -> PyResult<toml::Value> {
    to_toml_at(py, obj, path, source, Some(objects), 0)
}

fn to_toml_at(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    path: &str,
    source: &str,
    objects: Option<Objects>,
    depth: usize,
) -> PyResult<toml::Value> {
    if depth > MAX_DEPTH {
        return Err(parse_err(
            py,
            format!(
                "{source}: {path}: nested deeper than {MAX_DEPTH} tables or arrays (or a value that contains itself)"
            ),
            path,
        ));
    }
    if let Some(table) = objects.map(|f| f(obj)).transpose()?.flatten() {
        return to_toml_at(py, &table, path, source, objects, depth + 1);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        return match obj.extract::<i64>() {
            Ok(i) => Ok(toml::Value::Integer(i)),
            Err(_) => Err(parse_err(
                py,
                format!("{source}: {path}: integer out of the 64-bit range"),
                path,
            )),
        };
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(toml::Value::Float(f.value()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_str()?.to_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, v) in d.iter() {
            let k: String = k.extract().map_err(|_| {
                parse_err(
                    py,
                    format!("{source}: {path}: table keys must be strings"),
                    path,
                )
            })?;
            let sub = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            t.insert(k, to_toml_at(py, &v, &sub, source, objects, depth + 1)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        let mut a = toml::value::Array::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            a.push(to_toml_at(
                py,
                &v?,
                &format!("{path}[{i}]"),
                source,
                objects,
                depth + 1,
            )?);
        }
        return Ok(toml::Value::Array(a));
    }
    // numpy arrays and scalars: via tolist().
    if obj.hasattr("tolist")? {
        let l = obj.call_method0("tolist")?;
        if !l.is(obj) {
            return to_toml_at(py, &l, path, source, objects, depth + 1);
        }
    }
    Err(parse_err(
        py,
        format!(
            "{source}: {path}: unsupported value of type {} (expected a table, array, string, number or boolean)",
            type_name(obj)
        ),
        path,
    ))
}

/// arm_dyn's [`Node`] tree -> the Python value (dicts, lists, `None`).
pub fn node_to_py<'py>(py: Python<'py>, n: &Node) -> PyResult<Bound<'py, PyAny>> {
    Ok(match n {
        Node::None => py.None().into_bound(py),
        Node::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Node::Int(i) => i.into_pyobject(py)?.into_any(),
        Node::UInt(u) => u.into_pyobject(py)?.into_any(),
        // NaN is "not defined" (a metric of a diverged run): None, never a silent NaN.
        Node::Float(f) if f.is_nan() => py.None().into_bound(py),
        Node::Float(f) => PyFloat::new(py, *f).into_any(),
        Node::Str(s) => PyString::new(py, s).into_any(),
        Node::Seq(items) => {
            let items: PyResult<Vec<Bound<'py, PyAny>>> =
                items.iter().map(|x| node_to_py(py, x)).collect();
            PyList::new(py, items?)?.into_any()
        }
        Node::Map(entries) => {
            let d = PyDict::new(py);
            for (k, x) in entries {
                d.set_item(k, node_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// Any serializable arm_dyn value as Python (in the scenario file layout).
pub fn to_py<'py, T: Serialize + ?Sized>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let node = part_to_node(value).map_err(|e| input_err(e.to_string()))?;
    node_to_py(py, &node)
}

/// A `toml::Value` as the Python value `tomllib` would give (datetimes as strings).
pub fn toml_to_py<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => PyString::new(py, s).into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => PyFloat::new(py, *f).into_any(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        toml::Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any(),
        toml::Value::Array(a) => {
            let items: PyResult<Vec<Bound<'py, PyAny>>> =
                a.iter().map(|x| toml_to_py(py, x)).collect();
            PyList::new(py, items?)?.into_any()
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, toml_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// Keyword arguments (those not `None`) read as one schema part `T` by arm_dyn, so
/// defaults and key names are the core's. With `finite`, floats must be finite
/// (`InputError` naming the argument: no gain takes NaN or inf; tables inside are left to
/// the core); otherwise the part's own `validate` judges them. A schema error (wrong type, wrong length) is an
/// `InputTypeError`/`InputError` naming the argument.
pub fn from_kwargs<T: DeserializeOwned>(
    py: Python<'_>,
    kwargs: &[(&str, Option<&Bound<'_, PyAny>>)],
    finite: bool,
) -> PyResult<T> {
    let mut t = toml::Table::new();
    for (name, v) in kwargs {
        let Some(v) = v.filter(|v| !v.is_none()) else {
            continue;
        };
        let value = to_toml(py, v, name, "arguments").map_err(|_| {
            type_err(format!(
                "`{name}` must be a number or a pair of numbers, got {}",
                type_name(v)
            ))
        })?;
        if finite {
            check_finite(name, &value)?;
        }
        t.insert((*name).to_owned(), value);
    }
    part_from_value(&toml::Value::Table(t), "").map_err(|e| match e {
        ScenarioError::Parse { key, message } if message.starts_with("invalid type") => {
            type_err(format!("`{key}`: {message}"))
        }
        other => input_err(format!("`{}`: {}", other.key(), other)),
    })
}

fn check_finite(name: &str, v: &toml::Value) -> PyResult<()> {
    match v {
        toml::Value::Float(f) if !f.is_finite() => {
            Err(input_err(format!("`{name}` must be finite, got {f}")))
        }
        toml::Value::Array(a) => a
            .iter()
            .enumerate()
            .try_for_each(|(i, x)| check_finite(&format!("{name}[{i}]"), x)),
        _ => Ok(()),
    }
}
