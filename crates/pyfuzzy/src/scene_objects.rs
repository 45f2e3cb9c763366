//! Scenes from objects: the Python objects a scenario can be spelled with (`TwoLinkArm`,
//! `Disk`/`Box`/`Polygon`, `Motion`, a `Controller`) read, anywhere in a dict or
//! list, as their tables in the file layout (`[arm]`, `[[obstacles]]`, `motion`,
//! `[controller]`: the same descriptions they pickle as), so that objects and TOML are two
//! spellings read by the one loader. Also the shorthands of the `Scenario(...)`
//! constructor: `start=`/`goal=` as a bare q pair, `controller=` as a kind name, and the
//! arm taken from a controller object when `arm` is not given.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::model::arm_config::ArmConfig;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use crate::arm::PyArm;
use crate::controllers::PyController;
use crate::errors::{raise, Class};
use crate::geometry::{PyMotion, PyObstacle};
use crate::travel::state;
use crate::value::to_toml_with;

/// The table a scene object stands for (its description in the file layout, the same it
/// pickles as), or `None` for any other value.
fn table_of<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let py = obj.py();
    Ok(Some(if let Ok(a) = obj.cast::<PyArm>() {
        state(py, &ArmConfig::of(&a.get().inner))?
    } else if let Ok(o) = obj.cast::<PyObstacle>() {
        state(py, &o.get().config())?
    } else if let Ok(m) = obj.cast::<PyMotion>() {
        state(py, &m.get().inner)?
    } else if let Ok(c) = obj.cast::<PyController>() {
        state(py, &ControllerConfig::of(&c.get().inner))?
    } else {
        return Ok(None);
    }))
}

/// A Python value with scene objects anywhere in it (in dicts, lists, tuples) as
/// `toml::Value`: [`to_toml_with`], so the nesting bound (and its `ScenarioError` naming
/// the key) is the one of every other conversion.
pub fn to_toml_objects(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    path: &str,
    source: &str,
) -> PyResult<toml::Value> {
    to_toml_with(py, obj, path, source, table_of)
}

/// A scenario dict (file layout, objects allowed, the constructor's shorthands) with the
/// shorthands of its top-level keys spelled out (objects left in place, for
/// [`to_toml_objects`]); `source` prefixes errors.
pub fn scenario_tables<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyDict>,
    source: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (k, v) in data.iter() {
        let key: String = k.extract().map_err(|_| {
            raise(
                py,
                Class::Scenario,
                format!("{source}: table keys must be strings"),
                "Parse",
                None,
                None,
            )
        })?;
        let v = match key.as_str() {
            // start=(q1, q2), goal=(q1, q2): the bare joint angles.
            "start" | "goal" if v.cast::<PyDict>().is_err() => {
                let t = PyDict::new(py);
                t.set_item("q", &v)?;
                t.into_any()
            }
            // controller="pd_gravity": the kind with its default gains.
            "controller" if v.cast::<PyString>().is_ok() => {
                let t = PyDict::new(py);
                t.set_item("kind", &v)?;
                t.into_any()
            }
            _ => v.clone(),
        };
        out.set_item(&key, v)?;
    }
    // The arm of a controller object, unless `arm` is given (then they must agree).
    if let Some(c) = data.get_item("controller")? {
        if let Ok(c) = c.cast::<PyController>() {
            let carm = *c.get().inner.arm();
            match data.get_item("arm")? {
                None => out.set_item("arm", state(py, &ArmConfig::of(&carm))?)?,
                Some(a) => {
                    if let Ok(a) = a.cast::<PyArm>() {
                        if a.get().inner != carm {
                            return Err(raise(
                                py,
                                Class::Scenario,
                                format!(
                                    "{source}: controller: the controller was built for another arm than `arm` (pass the same TwoLinkArm to both, or only one)"
                                ),
                                "Invalid",
                                Some("controller"),
                                None,
                            ));
                        }
                    }
                }
            }
        }
    }
    Ok(out)
}
