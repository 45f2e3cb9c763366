//! Obstacles, their motions and the link distances (arm_dyn's obstacle, motion,
//! capsule, separation, distance and proximity modules) in Python.
//!
//! * `motion`: `Motion`;
//! * `obstacle`: `Obstacle` and its subclasses `Disk`, `Box`, `Polygon`, and the
//!   conversions `obstacle_object` (Rust -> the right subclass) and `obstacle_list`
//!   (Python list -> Rust);
//! * `results`: the result classes `Separation`, `LinkProximity`, `JointDistance`,
//!   `LinkDistances`;
//! * `proximity`: the free functions behind the `TwoLinkArm` methods `sense`,
//!   `link_distances`, `link_clearances` and `tip_clearance`.

mod motion;
mod obstacle;
mod proximity;
mod results;

use pyo3::prelude::*;

pub use motion::PyMotion;
pub use obstacle::{obstacle_list, obstacle_object, PyObstacle};
use obstacle::{PyBox, PyDisk, PyPolygon};
pub use proximity::{link_clearances, link_distances, sense, sensing_range_arg, tip_clearance};
pub use results::PyLinkDistances;
use results::{PyJointDistance, PyLinkProximity, PySeparation};

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMotion>()?;
    m.add_class::<PyObstacle>()?;
    m.add_class::<PyDisk>()?;
    m.add_class::<PyBox>()?;
    m.add_class::<PyPolygon>()?;
    m.add_class::<PySeparation>()?;
    m.add_class::<PyLinkProximity>()?;
    m.add_class::<PyJointDistance>()?;
    m.add_class::<PyLinkDistances>()?;
    Ok(())
}
