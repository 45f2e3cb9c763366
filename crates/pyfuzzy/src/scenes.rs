//! arm_dyn's seeded random-scene generator (`scene_gen::random_scene`) in Python.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::scenario::part_from_value;
use arm_dyn::scenario::scene_gen::{
    random_scene as rust_random_scene, SceneGenConfig, MAX_SCENE_ATTEMPTS, MAX_SCENE_OBSTACLES,
};
use arm_dyn::sim::config::SimConfig;
use pyo3::prelude::*;
use pyo3::types::PyFloat;

use crate::convert::{float_any, index_arg};
use crate::errors::{arm_err, type_err};
use crate::scenario::{scenario_err, PyScenario};
use crate::value::{from_kwargs, to_toml};

/// The `controller` (a `[controller]` table, or just its kind) and `sim` (a `[sim]` table)
/// arguments, read by arm_dyn with the defaults and errors of a scenario file.
fn tables(
    py: Python<'_>,
    controller: Option<&Bound<'_, PyAny>>,
    sim: Option<&Bound<'_, PyAny>>,
    config: &mut SceneGenConfig,
) -> PyResult<()> {
    let src = "random_scene";
    if let Some(c) = controller.filter(|c| !c.is_none()) {
        let value = match c.extract::<String>() {
            Ok(kind) => {
                let mut t = toml::Table::new();
                t.insert("kind".to_owned(), toml::Value::String(kind));
                toml::Value::Table(t)
            }
            Err(_) => to_toml(py, c, "controller", src)?,
        };
        let parsed: ControllerConfig =
            part_from_value(&value, "controller").map_err(|e| scenario_err(py, &e, Some(src)))?;
        config.controller = parsed;
    }
    if let Some(s) = sim.filter(|s| !s.is_none()) {
        let value = to_toml(py, s, "sim", src)?;
        let parsed: SimConfig =
            part_from_value(&value, "sim").map_err(|e| scenario_err(py, &e, Some(src)))?;
        config.sim = parsed;
    }
    Ok(())
}

/// random_scene(seed, *, obstacles=(1, 4), box_probability=0.5, disk_radius=(0.08, 0.2),
/// box_half_extent=(0.04, 0.25), center_distance=(0.5, 2.0), moving_probability=0.0,
/// max_speed=0.3, q_range=((-1.5, 1.5), (-1.5, 1.5)), min_goal_distance=0.5,
/// clearance=0.1, max_attempts=200, controller=None, sim=None) -> Scenario
///
/// A seeded random scene (arm_dyn's scene_gen, its own SplitMix64 generator: the same
/// seed and settings give the same scene on every machine). The paper's arm; start and
/// goal uniform in `q_range` (rad) at least `min_goal_distance` apart; 1..4 disks and
/// boxes with centres `center_distance` (m) from the base, each kept only if both links
/// clear it by `clearance` (m) at the start and at the goal; a fraction
/// `moving_probability` moves at a constant velocity below `max_speed` (m/s).
/// `controller` is a scenario `[controller]` table (a dict, or just its kind as a str;
/// default the fuzzy controller with the paper's gains); `sim` a `[sim]` table.
#[pyfunction]
#[pyo3(signature = (seed, *, obstacles = None, box_probability = None, disk_radius = None, box_half_extent = None, center_distance = None, moving_probability = None, max_speed = None, q_range = None, min_goal_distance = None, clearance = None, max_attempts = None, controller = None, sim = None))]
#[allow(clippy::too_many_arguments)]
pub fn random_scene(
    py: Python<'_>,
    seed: &Bound<'_, PyAny>,
    obstacles: Option<&Bound<'_, PyAny>>,
    box_probability: Option<&Bound<'_, PyAny>>,
    disk_radius: Option<&Bound<'_, PyAny>>,
    box_half_extent: Option<&Bound<'_, PyAny>>,
    center_distance: Option<&Bound<'_, PyAny>>,
    moving_probability: Option<&Bound<'_, PyAny>>,
    max_speed: Option<&Bound<'_, PyAny>>,
    q_range: Option<&Bound<'_, PyAny>>,
    min_goal_distance: Option<&Bound<'_, PyAny>>,
    clearance: Option<&Bound<'_, PyAny>>,
    max_attempts: Option<&Bound<'_, PyAny>>,
    controller: Option<&Bound<'_, PyAny>>,
    sim: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyScenario> {
    let seed = index_arg("seed", seed, u64::MAX)?;
    // Counts are checked here (an integer in range, named); everything else, defaults
    // included, is arm_dyn's `SceneGenConfig` as read from these arguments.
    if let Some(o) = obstacles.filter(|o| !o.is_none()) {
        let (lo, hi): (Bound<'_, PyAny>, Bound<'_, PyAny>) = o
            .extract()
            .map_err(|_| type_err("`obstacles` must be a (min, max) pair of integers"))?;
        // Bounded here (InputError naming the entry) so that no count reaches the
        // generator's allocation or the i64 range of the schema reader.
        index_arg("obstacles[0]", &lo, MAX_SCENE_OBSTACLES as u64)?;
        index_arg("obstacles[1]", &hi, MAX_SCENE_OBSTACLES as u64)?;
    }
    if let Some(o) = max_attempts.filter(|o| !o.is_none()) {
        index_arg("max_attempts", o, MAX_SCENE_ATTEMPTS as u64)?;
    }
    // Numbers checked here (a bool or a str is an InputTypeError naming the argument).
    let f = |name: &str, v: Option<&Bound<'_, PyAny>>| -> PyResult<Option<Bound<'_, PyAny>>> {
        match v.filter(|v| !v.is_none()) {
            None => Ok(None),
            Some(v) => Ok(Some(PyFloat::new(py, float_any(name, v)?).into_any())),
        }
    };
    let (bp, mp, ms, mgd, cl) = (
        f("box_probability", box_probability)?,
        f("moving_probability", moving_probability)?,
        f("max_speed", max_speed)?,
        f("min_goal_distance", min_goal_distance)?,
        f("clearance", clearance)?,
    );
    let mut config: SceneGenConfig = from_kwargs(
        py,
        &[
            ("obstacles", obstacles),
            ("box_probability", bp.as_ref()),
            ("disk_radius", disk_radius),
            ("box_half_extent", box_half_extent),
            ("center_distance", center_distance),
            ("moving_probability", mp.as_ref()),
            ("max_speed", ms.as_ref()),
            ("q_range", q_range),
            ("min_goal_distance", mgd.as_ref()),
            ("clearance", cl.as_ref()),
            ("max_attempts", max_attempts),
        ],
        false,
    )?;
    config.validate().map_err(arm_err)?;
    tables(py, controller, sim, &mut config)?;
    let scene = py.detach(|| rust_random_scene(seed, &config));
    PyScenario::checked(py, scene, format!("random_scene(seed={seed})"))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(random_scene, m)?)?;
    Ok(())
}
