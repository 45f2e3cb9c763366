//! The link distances of a `TwoLinkArm` among obstacles (arm_dyn's
//! `geometry::proximity`): the free functions behind the `TwoLinkArm` methods of the same
//! names (arm/mod.rs).

use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::geometry::proximity;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::Vec2;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyList;

use super::obstacle::obstacle_list;
use super::results::{
    link_distances_object, link_proximity, DistancesRecord, PyLinkDistances, PyLinkProximity,
};
use crate::convert::{finite, float, pair, vec2};
use crate::errors::arm_input_err;

/// The `approach` argument d_a (m): a float, one per joint, or None (the default).
fn approach_pair(obj: Option<&Bound<'_, PyAny>>) -> PyResult<[f64; 2]> {
    // The default d_a is the fuzzy controller's (0.15 m per joint).
    let default = FuzzyGains::paper_defaults().approach;
    let v = match obj {
        None => default,
        Some(o) if o.is_none() => default,
        Some(o) => {
            if let Ok(x) = float("approach", o) {
                [x, x]
            } else {
                pair("approach", o)?
            }
        }
    };
    proximity::check_approach(v, ["approach[0]", "approach[1]"]).map_err(arm_input_err)
}

/// The `sensing_range` argument (m): >= 0, inf = unlimited.
pub fn sensing_range_arg(sensing_range: f64) -> PyResult<f64> {
    proximity::check_sensing_range(sensing_range).map_err(arm_input_err)
}

/// The nearest obstacle to each link at configuration q (rad) and time t (s):
/// [LinkProximity or None, LinkProximity or None] (None: nothing within
/// `sensing_range`, m).
pub fn sense<'py>(
    arm: &TwoLinkArm,
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    obstacles: &Bound<'py, PyAny>,
    t: f64,
    sensing_range: f64,
) -> PyResult<Bound<'py, PyList>> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let p = proximity::sense(
        &seg,
        arm.radius(),
        &obs,
        finite("t", t)?,
        sensing_range_arg(sensing_range)?,
    );
    let items: PyResult<Vec<Option<PyLinkProximity>>> = p
        .links
        .iter()
        .map(|l| l.as_ref().map(|l| link_proximity(py, l)).transpose())
        .collect();
    let objs: PyResult<Vec<Py<PyAny>>> = items?
        .into_iter()
        .map(|o| match o {
            None => Ok(py.None()),
            Some(v) => Ok(Py::new(py, v)?.into_any()),
        })
        .collect();
    PyList::new(py, objs?)
}

/// The per-joint distances (docs/design.md section 3) at q (rad), time t (s): joint 1 sees
/// the nearer of both links' nearest obstacles, joint 2 link 2's; the side is judged
/// from the joint's axis; `d = side * max(clearance - approach, 0)` (eq. 11 clipped;
/// `approach` d_a in m, a float or one per joint, default 0.15).
pub fn link_distances(
    arm: &TwoLinkArm,
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    obstacles: &Bound<'_, PyAny>,
    t: f64,
    approach: Option<&Bound<'_, PyAny>>,
    sensing_range: f64,
) -> PyResult<PyLinkDistances> {
    let q: Vec2 = vec2("q", q)?;
    let da = approach_pair(approach)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let p = proximity::sense(
        &seg,
        arm.radius(),
        &obs,
        finite("t", t)?,
        sensing_range_arg(sensing_range)?,
    );
    let jd = proximity::joint_distances(&seg, &p);
    let inputs = proximity::distance_inputs(&jd, da);
    link_distances_object(
        py,
        DistancesRecord {
            joint1: jd[0],
            joint2: jd[1],
            link1: p.links[0],
            link2: p.links[1],
            d: inputs.d,
            clearance: inputs.clearance,
            side: inputs.side,
        },
    )
}

/// Each link's clearance (m) to the nearest obstacle at q, t: (2,), 0 when touching
/// or overlapping, inf without obstacles.
pub fn link_clearances<'py>(
    arm: &TwoLinkArm,
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    obstacles: &Bound<'py, PyAny>,
    t: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    let seg = arm.link_segments(q);
    let c = proximity::link_clearances(&seg, arm.radius(), &obs, finite("t", t)?);
    Ok(PyArray1::from_slice(py, &c))
}

/// The end effector's distance (m) to the nearest obstacle at q, t (0 inside, inf
/// without obstacles): the quantity of the paper's figures 11-14.
pub fn tip_clearance(
    arm: &TwoLinkArm,
    q: &Bound<'_, PyAny>,
    obstacles: &Bound<'_, PyAny>,
    t: f64,
) -> PyResult<f64> {
    let q: Vec2 = vec2("q", q)?;
    let obs = obstacle_list(obstacles)?;
    Ok(
        proximity::nearest_to_point(arm.tip(q), &obs, finite("t", t)?)
            .map_or(f64::INFINITY, |l| l.separation.distance),
    )
}
