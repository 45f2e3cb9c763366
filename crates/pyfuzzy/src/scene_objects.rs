//! Scenes from objects: the Python objects a scenario can be spelled with (`TwoLinkArm`,
//! `Disk`/`Box`/`Polygon`, `Motion`, a `Controller`) replaced, anywhere in a dict or
//! list, by their tables in the file layout (`[arm]`, `[[obstacles]]`, `motion`,
//! `[controller]`: the same descriptions they pickle as), so that objects and TOML are two
//! spellings read by the one loader. Also the shorthands of the `Scenario(...)`
//! constructor: `start=`/`goal=` as a bare q pair, `controller=` as a kind name, and the
//! arm taken from a controller object when `arm` is not given.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::model::arm_config::ArmConfig;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};

use crate::arm::PyArm;
use crate::controllers::PyController;
use crate::errors::{raise, Class};
use crate::geometry::{PyMotion, PyObstacle};
use crate::travel::state;

/// `obj` with every scene object in it replaced by its table (other values as they are).
pub fn tables<'py>(py: Python<'py>, obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    if let Ok(a) = obj.cast::<PyArm>() {
        return state(py, &ArmConfig::of(&a.get().inner));
    }
    if let Ok(o) = obj.cast::<PyObstacle>() {
        return state(py, &o.get().config());
    }
    if let Ok(m) = obj.cast::<PyMotion>() {
        return state(py, &m.get().inner);
    }
    if let Ok(c) = obj.cast::<PyController>() {
        return state(py, &ControllerConfig::of(&c.get().inner));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let out = PyDict::new(py);
        for (k, v) in d.iter() {
            out.set_item(k, tables(py, &v)?)?;
        }
        return Ok(out.into_any());
    }
    if obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        let items: PyResult<Vec<Bound<'py, PyAny>>> =
            obj.try_iter()?.map(|v| tables(py, &v?)).collect();
        return Ok(PyList::new(py, items?)?.into_any());
    }
    Ok(obj.clone())
}

/// A scenario dict (file layout, objects allowed, the constructor's shorthands) as the
/// plain dict the loader reads; `source` prefixes errors.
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
        out.set_item(&key, tables(py, &v)?)?;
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
