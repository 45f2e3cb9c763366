//! What a controller object is, as data: its arm (`[arm]` table), its `[controller]`
//! table and, for the harmonic field, the scene the field was built for. Pickling and
//! `==` of every `Controller` go through it (travel.rs); building goes back through
//! arm_dyn's own constructors, so a restored controller is the same law bit for bit.

use arm_dyn::control::any_controller::AnyController;
use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::harmonic::HarmonicController;
use arm_dyn::geometry::obstacle::{Obstacle, ObstacleConfig, ObstacleConfigError};
use arm_dyn::model::arm_config::ArmConfig;
use arm_dyn::Vec2;
use pyo3::prelude::*;
use serde::{Deserialize, Serialize};

use crate::errors::{arm_err, type_err};

/// A controller's description (module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerState {
    /// The controller's model of the arm.
    pub arm: ArmConfig,
    /// The law and its gains.
    pub controller: ControllerConfig,
    /// The harmonic field's scene (absent for the other laws).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<FieldScene>,
}

/// The scene a harmonic field was built for: the goal (rad), the time the obstacles were
/// posed at (s), and the obstacles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldScene {
    /// The goal q_d (rad).
    pub goal: [f64; 2],
    /// The time the obstacles were posed at (s).
    pub t: f64,
    /// The obstacles, as `[[obstacles]]` tables.
    pub obstacles: Vec<ObstacleConfig>,
}

impl FieldScene {
    /// The scene of a field built for `goal` among `obstacles` posed at `t`.
    pub fn new(goal: Vec2, t: f64, obstacles: &[Obstacle]) -> Self {
        Self {
            goal: [goal.x, goal.y],
            t,
            obstacles: obstacles
                .iter()
                .map(|o| ObstacleConfig::of(o, None))
                .collect(),
        }
    }
}

impl ControllerState {
    /// The description of `c` (`field`: the scene of a harmonic controller).
    pub fn of(c: &AnyController, field: Option<&FieldScene>) -> Self {
        Self {
            arm: ArmConfig::of(c.arm()),
            controller: ControllerConfig::of(c),
            field: match c {
                AnyController::Harmonic(_) => field.cloned(),
                AnyController::Fuzzy(_)
                | AnyController::PdGravity(_)
                | AnyController::Khatib(_) => None,
            },
        }
    }

    /// The controller it describes (validated by arm_dyn's constructors).
    pub fn build(&self) -> PyResult<AnyController> {
        let arm = self.arm.build().map_err(arm_err)?;
        match (&self.controller, &self.field) {
            (ControllerConfig::Harmonic(p), Some(f)) => {
                let obs = f
                    .obstacles
                    .iter()
                    .map(|o| {
                        o.build().map_err(|e| match e {
                            ObstacleConfigError::MissingCenter => {
                                type_err("Harmonic: an obstacle of the state has no center")
                            }
                            ObstacleConfigError::Shape(e) | ObstacleConfigError::Motion(e) => {
                                arm_err(e)
                            }
                        })
                    })
                    .collect::<PyResult<Vec<_>>>()?;
                let goal = Vec2::new(f.goal[0], f.goal[1]);
                Ok(
                    HarmonicController::with_obstacles_at(arm, &obs, f.t, goal, *p)
                        .map_err(arm_err)?
                        .into(),
                )
            }
            (ControllerConfig::Harmonic(_), None) => {
                Err(type_err("Harmonic: the state has no `field` scene"))
            }
            (c, _) => c.build(&arm, &[], Vec2::zeros()).map_err(arm_err),
        }
    }
}
