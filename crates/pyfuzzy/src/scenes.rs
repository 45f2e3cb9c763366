//! arm_dyn's seeded random-scene generator (`scene_gen::random_scene`) in Python.

use arm_dyn::scenario::scene_gen::{random_scene as rust_random_scene, SceneGenConfig};
use arm_dyn::scenario::Scenario;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{count_arg, index_arg, pair};
use crate::errors::{arm_err, type_err};
use crate::sim::{scenario_err, PyScenario};

/// A `(lo, hi)` pair argument, or `default` when absent (checked by `SceneGenConfig::validate`).
fn range(name: &str, obj: Option<&Bound<'_, PyAny>>, default: (f64, f64)) -> PyResult<(f64, f64)> {
    match obj {
        None => Ok(default),
        Some(o) if o.is_none() => Ok(default),
        Some(o) => {
            let [a, b] = pair(name, o)?;
            Ok((a, b))
        }
    }
}

/// The `controller` and `sim` tables of a scenario, parsed and validated by arm_dyn's
/// scenario reader (a minimal scenario around them).
fn specs(
    py: Python<'_>,
    controller: Option<&Bound<'_, PyAny>>,
    sim: Option<&Bound<'_, PyAny>>,
) -> PyResult<Option<Scenario>> {
    if controller.is_none() && sim.is_none() {
        return Ok(None);
    }
    let d = PyDict::new(py);
    match controller {
        Some(c) if !c.is_none() => {
            let c = if let Ok(s) = c.extract::<String>() {
                let t = PyDict::new(py);
                t.set_item("kind", s)?;
                t.into_any()
            } else {
                c.clone()
            };
            d.set_item("controller", c)?;
        }
        _ => {
            let t = PyDict::new(py);
            t.set_item("kind", "fuzzy")?;
            d.set_item("controller", t)?;
        }
    }
    if let Some(s) = sim.filter(|s| !s.is_none()) {
        d.set_item("sim", s)?;
    }
    let q = PyDict::new(py);
    q.set_item("q", vec![0.0, 0.0])?;
    d.set_item("start", &q)?;
    d.set_item("goal", &q)?;
    let s = PyScenario::from_dict(py, d.as_any(), Some("random_scene".to_owned()))?;
    Ok(Some(s.inner))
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
    box_probability: Option<f64>,
    disk_radius: Option<&Bound<'_, PyAny>>,
    box_half_extent: Option<&Bound<'_, PyAny>>,
    center_distance: Option<&Bound<'_, PyAny>>,
    moving_probability: Option<f64>,
    max_speed: Option<f64>,
    q_range: Option<&Bound<'_, PyAny>>,
    min_goal_distance: Option<f64>,
    clearance: Option<f64>,
    max_attempts: Option<&Bound<'_, PyAny>>,
    controller: Option<&Bound<'_, PyAny>>,
    sim: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyScenario> {
    let d = SceneGenConfig::default();
    let seed = index_arg("seed", seed, u64::MAX)?;
    let obstacles = match obstacles {
        None => d.obstacles,
        Some(o) if o.is_none() => d.obstacles,
        Some(o) => {
            let (lo, hi): (Bound<'_, PyAny>, Bound<'_, PyAny>) = o
                .extract()
                .map_err(|_| type_err("`obstacles` must be a (min, max) pair of integers"))?;
            (
                count_arg("obstacles[0]", &lo)?,
                count_arg("obstacles[1]", &hi)?,
            )
        }
    };
    let max_attempts = match max_attempts {
        None => d.max_attempts,
        Some(o) if o.is_none() => d.max_attempts,
        Some(o) => count_arg("max_attempts", o)?,
    };
    let q_range = match q_range {
        None => d.q_range,
        Some(o) if o.is_none() => d.q_range,
        Some(o) => {
            let (a, b): (Bound<'_, PyAny>, Bound<'_, PyAny>) = o
                .extract()
                .map_err(|_| type_err("`q_range` must be ((lo1, hi1), (lo2, hi2)) in rad"))?;
            [
                range("q_range[0]", Some(&a), d.q_range[0])?,
                range("q_range[1]", Some(&b), d.q_range[1])?,
            ]
        }
    };
    let mut config = SceneGenConfig {
        obstacles,
        box_probability: box_probability.unwrap_or(d.box_probability),
        disk_radius: range("disk_radius", disk_radius, d.disk_radius)?,
        box_half_extent: range("box_half_extent", box_half_extent, d.box_half_extent)?,
        center_distance: range("center_distance", center_distance, d.center_distance)?,
        moving_probability: moving_probability.unwrap_or(d.moving_probability),
        max_speed: max_speed.unwrap_or(d.max_speed),
        q_range,
        min_goal_distance: min_goal_distance.unwrap_or(d.min_goal_distance),
        clearance: clearance.unwrap_or(d.clearance),
        max_attempts,
        controller: d.controller.clone(),
        sim: d.sim,
    };
    config.validate().map_err(arm_err)?;
    if let Some(s) = specs(py, controller, sim)? {
        config.controller = s.controller;
        config.sim = s.sim;
    }
    let scene = py.detach(|| rust_random_scene(seed, &config));
    let source = format!("random_scene(seed={seed})");
    scene
        .validate()
        .map_err(|e| scenario_err(py, &e, Some(&source)))?;
    PyScenario::generated(py, scene, source)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(random_scene, m)?)?;
    Ok(())
}
