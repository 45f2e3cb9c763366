//! Scenarios as plain data: the arm, the controller and its gains, start, goal, obstacles,
//! simulation settings and limits, read from and written to TOML.
//!
//! **One schema.** A [`Scenario`]'s fields are the runtime configuration types themselves
//! ([`ArmConfig`], [`ControllerConfig`] holding each law's gains, [`ArmState`],
//! [`ObstacleConfig`] holding a [`crate::geometry::obstacle::Shape`] and a
//! [`crate::geometry::motion::Motion`], [`SimConfig`], [`Limits`]): they derive serde, their
//! defaults are their `Default`s and their checks their `validate`s, so a setting is added
//! in one place. [`LAYOUT`] says how they sit in a file (tag keys, flattened fields);
//! [`value_de`] reads that layout with exact key paths and [`value_ser`] writes it.
//!
//! **One road.** [`Scenario::from_file`], [`Scenario::from_toml_str`] and
//! [`Scenario::from_value`] (a [`toml::Value`], e.g. from a Python dict) parse once and
//! validate once ([`Scenario::validate`]: builds the arm, the obstacles, the settings, the
//! limits and the controller; only the harmonic field itself is left to
//! [`Scenario::simulator`]). Every error names its key path (`obstacles[2].radius`,
//! `controller.Df[0]`) and, for text, its line and column. [`Scenario::to_value`] and
//! [`Scenario::to_toml_string`] write it back, keys at their defaults left out, and read
//! back equal.
//!
//! # Schema (units SI: m, rad, s, N m; defaults in parentheses)
//!
//! ```toml
//! name = "paper_case1a"                # ("")
//! description = "what it shows"        # ("")
//!
//! [arm]                                # (the paper's arm)
//! preset = "paper"                     # "paper" | "physical" | "coefficients" ("paper")
//! # paper: lengths ([0.894, 0.9]: geometry only), radius (0.05), friction ([0, 0]),
//! #        gravity (9.81), torque_limits (none)
//! # physical: masses, lengths, com, inertias (required), rotor_inertias ([0, 0]),
//! #           friction ([0, 0]), gravity (9.81), radius (0.05), torque_limits (none)
//! # coefficients: a1, a2, a3, a4, b1, b2, lengths (required), radius (0.05),
//! #           friction ([0, 0]), gravity (9.81), torque_limits (none)
//!
//! [controller]                         # required
//! kind = "fuzzy"                       # "fuzzy" | "pd_gravity" | "khatib" | "harmonic"
//! # fuzzy (FuzzyGains::paper_defaults; with preset = "robust", FuzzyGains::robust's tuned
//! #   gains): E, K, Dm, Df, d_a, kd, kp (attractive P term),
//! #   table, preset ("paper" | "robust"), self_avoidance, anticipation, fold_angle,
//! #   lookahead, rate_smoothing, goal_fade (docs/design.md section 8)
//! # pd_gravity (PdGains::paper_defaults): kp, kd
//! # khatib (KhatibGains::defaults): kp, kd, eta, rho0, rho_min
//! # harmonic (HarmonicParams::default): kd, sink_strength, eps, grid, contour_level,
//! #          simplify_tol, max_panel_len, domain = { lo = [..], hi = [..] }
//! # A per-joint gain is [joint 1, joint 2] or one number for both.
//!
//! [start]
//! q = [1.0, 0.3]                       # required
//! qdot = [0.0, 0.0]                    # ([0, 0])
//!
//! [goal]
//! q = [-1.0, 0.3]                      # required
//!
//! [[obstacles]]                        # (none)
//! shape = "box"                        # "disk" | "box" | "polygon"
//! center = [0.739, -1.531]             # required for disk and box; polygon ([0, 0])
//! half_extents = [0.25, 0.08]          # box; angle (0, rad CCW)
//! # disk: radius; polygon: vertices = [[x, y], ...] relative to center, CCW, convex
//! name = "obstacle 1"                  # optional label
//! motion = { kind = "constant_velocity", velocity = [0.0, 0.3] }
//! # motion kinds: "static" (default), "constant_velocity" { velocity },
//! #   "waypoints" { times, points }, "circular" { center, radius, angular_velocity, phase (0) }
//!
//! [sim]                                # SimConfig::default()
//! duration = 30.0
//! control_rate = 1000.0
//! substeps = 1
//! integrator = "rk4"                   # "rk4" | "semi_implicit_euler"
//! goal_tolerance = 0.05
//! settle_speed = 0.05
//! settle_time = 0.5
//! stall_speed = 0.01
//! stall_time = 3.0
//! sensing_range = inf
//! near_distance = 0.3
//! stop_on_settle = true
//! stop_on_stall = true
//! stop_on_collision = true
//! detect_self_collision = true
//! self_collision_exclusion = 0.3       # (6 capsule radii)
//! record = true
//! replan_period = 0.5                  # harmonic only: rebuild the field (never)
//!
//! [limits]                             # (all off)
//! q2 = { min = -2.6, max = 2.6, stop = "spring_damper", stiffness = 1e4, damping = 100 }
//! torque_rate_limit = [2000.0, 2000.0] # N m/s
//! torque_filter_time_constant = 0.005  # s
//!
//! [safety]                             # (none; the robust preset implies its own)
//! enabled = true                       # false: off, also under the robust preset
//! k0 = 36.0                            # 1/s^2, h'' + k1 h' + k0 h >= 0 (robust: 199.1)
//! k1 = 12.0                            # 1/s (robust: 6.190)
//! margin = 0.02                        # m kept from every sensed obstacle (robust: 0.0472)
//! joint_range = true                   # q2's range ([limits.q2], else +-2.6 rad) as a barrier
//! joint_margin = 0.05                  # rad
//! rate_smoothing = 0.0                 # s, smoothing of the sensed closing speed
//! torque_bound = [500.0, 200.0]        # N m, the box for an arm without torque limits
//! ```
//!
//! Unknown keys are errors everywhere (`deny_unknown_fields`), so a typo never silently
//! falls back to a default.

pub mod error;
pub mod overrides;
pub mod paper;
mod safety;
pub mod scene_gen;
pub mod value_de;
pub mod value_ser;
mod write;

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::control::any_controller::AnyController;
use crate::control::config::ControllerConfig;
use crate::control::safety::SafetyConfig;
use crate::error::ArmError;
use crate::geometry::obstacle::{Obstacle, ObstacleConfig, ObstacleConfigError};
use crate::geometry::proximity;
use crate::geometry::self_collision::{self_separation, DEFAULT_EXCLUSION_RADII};
use crate::model::arm::TwoLinkArm;
use crate::model::arm_config::ArmConfig;
use crate::model::state::{ArmState, Vec2};
use crate::sim::config::{Limits, SimConfig, MAX_SWEEP_CHECKS};
use crate::sim::simulator::{SimResult, Simulator};
use error::arm_error;
pub use error::ScenarioError;
use value_de::Layout;

/// How the schema's types sit in a scenario file (see [`value_de`]): the tag key of each
/// tagged enum (with its default variant), and the fields whose keys sit in their
/// parent's table.
pub static LAYOUT: Layout = Layout {
    tags: &[
        ("ArmConfig", "preset", Some("paper")),
        ("ControllerConfig", "kind", None),
        ("Shape", "shape", None),
        ("Motion", "kind", None),
        ("StopModel", "stop", Some("spring_damper")),
    ],
    flatten: &[
        ("ObstacleConfig", "shape"),
        ("PhysicalArm", "params"),
        ("CoefficientsArm", "coefficients"),
        ("JointLimit", "model"),
        ("Limits", "torque"),
    ],
};

/// The `[goal]` table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// Goal joint angles `q_d` (rad).
    pub q: Vec2,
}

/// Largest `|q|` (rad) of a start or goal: a million radians; beyond, `q_d - q` loses
/// the precision the controller and the metrics need (a goal at 1e200 rad made
/// `approach_rate_far` NaN).
pub const MAX_ANGLE: f64 = 1.0e6;

/// A complete scenario (module docs for the TOML layout and the defaults). Plain data:
/// edit the fields freely, then [`Scenario::validate`] or [`Scenario::run`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A short identifier (`""`).
    #[serde(default)]
    pub name: String,
    /// What the scenario shows (`""`).
    #[serde(default)]
    pub description: String,
    /// The arm (the paper's).
    #[serde(default)]
    pub arm: ArmConfig,
    /// The controller and its gains.
    pub controller: ControllerConfig,
    /// The initial state (`qdot` zero when absent).
    pub start: ArmState,
    /// The goal.
    pub goal: Goal,
    /// The obstacles, in index order (none).
    #[serde(default)]
    pub obstacles: Vec<ObstacleConfig>,
    /// Simulation settings.
    #[serde(default)]
    pub sim: SimConfig,
    /// Limits (all off).
    #[serde(default)]
    pub limits: Limits,
    /// The safety filter around the controller ([`SafetyConfig`]; none, unless the
    /// controller is the robust fuzzy preset, which runs it with the defaults).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safety: Option<SafetyConfig>,
}

/// 1-based (line, column) of byte `offset` in `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let column = String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count()
        + 1;
    (line, column)
}

/// Motion error names -> keys of the motion table.
const MOTION_KEYS: &[(&str, &str)] = &[
    ("waypoints.times", "times"),
    ("waypoints.points", "points"),
    ("circular.center", "center"),
    ("circular.radius", "radius"),
    ("circular.angular_velocity", "angular_velocity"),
    ("circular.phase", "phase"),
];

/// Everything of a scenario that is built before the controller.
struct Parts {
    arm: TwoLinkArm,
    obstacles: Vec<Obstacle>,
    config: SimConfig,
    limits: Limits,
}

impl Scenario {
    /// Parses and validates TOML text (module docs). Errors: [`ScenarioError::Syntax`]
    /// (with line and column) for invalid TOML, then as [`Scenario::from_value`].
    pub fn from_toml_str(text: &str) -> Result<Self, ScenarioError> {
        let table: toml::Table = toml::from_str(text).map_err(|e| {
            let (line, column) = e.span().map_or((0, 0), |s| line_column(text, s.start));
            ScenarioError::Syntax {
                message: e.message().trim().to_owned(),
                line,
                column,
            }
        })?;
        Self::from_value(&toml::Value::Table(table))
    }

    /// Reads, parses and validates a scenario file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Io {
            path: path.display().to_string(),
            message: format!("cannot read the scenario file: {e}"),
        })?;
        Self::from_toml_str(&text)
    }

    /// Deserializes and validates a scenario from a TOML value (a table). Errors:
    /// [`ScenarioError::Parse`] (schema) and [`ScenarioError::Invalid`] (values), each
    /// with the key path.
    pub fn from_value(value: &toml::Value) -> Result<Self, ScenarioError> {
        let s = Self::from_value_unchecked(value)?;
        s.validate()?;
        Ok(s)
    }

    /// Deserializes without the semantic checks of [`Scenario::validate`] (schema errors
    /// only): for building a scenario up in steps.
    pub fn from_value_unchecked(value: &toml::Value) -> Result<Self, ScenarioError> {
        if !value.is_table() {
            return Err(ScenarioError::Parse {
                key: String::new(),
                message: format!("expected a table, got {}", value.type_str()),
            });
        }
        value_de::from_value(value, &LAYOUT).map_err(|e| ScenarioError::Parse {
            key: e.path_string(),
            message: e.message,
        })
    }

    /// Checks every value: builds the arm, the obstacles, the settings, the limits and
    /// the controller (for the harmonic controller only its parameters: the field itself
    /// is built by [`Scenario::simulator`], which may still fail), and rejects a start
    /// where the arm overlaps an obstacle or itself.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let parts = self.parts()?;
        self.safety_filter(&parts.arm, &parts.limits)?;
        match &self.controller {
            ControllerConfig::Harmonic(h) => {
                h.validate().map_err(|e| arm_error("controller", &[], e))
            }
            _ => self
                .build_controller(&parts.arm, &parts.obstacles)
                .map(|_| ()),
        }
    }

    fn parts(&self) -> Result<Parts, ScenarioError> {
        let arm = self.build_arm()?;
        let obstacles = self.build_obstacles()?;
        let config = self.sim_config()?;
        let limits = self.plant_limits()?;
        self.check_start(&arm, &obstacles, &config)?;
        self.check_reach(&arm, &obstacles, &config, &limits)?;
        Ok(Parts {
            arm,
            obstacles,
            config,
            limits,
        })
    }

    fn check_start(
        &self,
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
        cfg: &SimConfig,
    ) -> Result<(), ScenarioError> {
        let fields = [
            ("start.q", self.start.q),
            ("goal.q", self.goal.q),
            ("start.qdot", self.start.qdot),
        ];
        for (key, v) in fields {
            for (k, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    let key = if key == "start.qdot" {
                        key.to_owned()
                    } else {
                        format!("{key}[{k}]")
                    };
                    return Err(ScenarioError::invalid_value(
                        key,
                        format!("must be finite, got {x}"),
                        *x,
                    ));
                }
            }
        }
        let segments = arm.link_segments(self.start.q);
        let p = proximity::sense(&segments, arm.radius(), obstacles, 0.0, f64::INFINITY);
        for (i, l) in p.links.iter().enumerate() {
            if let Some(l) = l.filter(|l| l.separation.penetration > 0.0) {
                return Err(ScenarioError::invalid_value(
                    "start.q",
                    format!(
                        "link {} overlaps obstacles[{}] at the start (depth {:.4} m)",
                        i + 1,
                        l.obstacle,
                        l.separation.penetration
                    ),
                    l.separation.penetration,
                ));
            }
        }
        let exclusion = cfg
            .self_collision_exclusion
            .unwrap_or(DEFAULT_EXCLUSION_RADII * arm.radius());
        if cfg.detect_self_collision && self_separation(&segments, arm.radius(), exclusion) < 0.0 {
            return Err(ScenarioError::invalid(
                "start.q",
                "link 2 overlaps link 1 at the start (self-collision)",
            ));
        }
        Ok(())
    }

    /// What the simulator cannot honour, refused up front (issue 17): an obstacle so fast
    /// that the contact checks of one substep ([`MAX_SWEEP_CHECKS`], half of them kept for
    /// the arm's own travel) could not follow it: `speed * h <= 512 * radius`, so no
    /// collision can pass between two checks unseen; angles beyond [`MAX_ANGLE`] (rad),
    /// whose errors lose all precision; a start or goal `q2` outside `limits.q2`.
    fn check_reach(
        &self,
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
        cfg: &SimConfig,
        limits: &Limits,
    ) -> Result<(), ScenarioError> {
        let h = cfg.dt() / f64::from(cfg.substeps);
        let fastest = (MAX_SWEEP_CHECKS / 2) as f64 * arm.radius() / h;
        for (i, o) in obstacles.iter().enumerate() {
            let v = o.motion().max_speed();
            if v.is_nan() || v > fastest {
                return Err(ScenarioError::invalid_value(
                    format!("obstacles[{i}].motion"),
                    format!(
                        "moves at up to {v:e} m/s, faster than the {fastest:e} m/s the contact \
                         checks follow (512 link radii per substep); raise sim.substeps or \
                         sim.control_rate"
                    ),
                    v,
                ));
            }
        }
        for (key, q) in [("start.q", self.start.q), ("goal.q", self.goal.q)] {
            for (k, x) in q.iter().enumerate() {
                if x.abs() > MAX_ANGLE {
                    return Err(ScenarioError::invalid_value(
                        format!("{key}[{k}]"),
                        format!("must be within +-{MAX_ANGLE:e} rad, got {x:e}"),
                        *x,
                    ));
                }
            }
            if let Some(l) = &limits.q2 {
                if !(l.min..=l.max).contains(&q.y) {
                    return Err(ScenarioError::invalid_value(
                        format!("{key}[1]"),
                        format!(
                            "must be within limits.q2 [{}, {}], got {}",
                            l.min, l.max, q.y
                        ),
                        q.y,
                    ));
                }
            }
        }
        Ok(())
    }

    /// The plant; errors keyed under `arm`.
    pub fn build_arm(&self) -> Result<TwoLinkArm, ScenarioError> {
        self.arm.build().map_err(|e| arm_error("arm", &[], e))
    }

    /// The obstacles, in order; errors keyed `obstacles[i]...` (`obstacles[i].motion...`
    /// for the motion).
    pub fn build_obstacles(&self) -> Result<Vec<Obstacle>, ScenarioError> {
        self.obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let prefix = format!("obstacles[{i}]");
                o.build().map_err(|e| match e {
                    ObstacleConfigError::MissingCenter => ScenarioError::Parse {
                        key: format!("{prefix}.center"),
                        message: "missing required key (a disk and a box need a center)".to_owned(),
                    },
                    ObstacleConfigError::Shape(e) => arm_error(&prefix, &[], e),
                    ObstacleConfigError::Motion(e) => {
                        arm_error(&format!("{prefix}.motion"), MOTION_KEYS, e)
                    }
                })
            })
            .collect()
    }

    /// The controller for `arm` (its model of the plant) and, for the harmonic field,
    /// the `obstacles` posed at `t = 0` ([`Scenario::controller_config`]: the robust
    /// preset's defaults that depend on the filter resolved); errors keyed under `controller`.
    pub fn build_controller(
        &self,
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
    ) -> Result<AnyController, ScenarioError> {
        self.controller_config()
            .build(arm, obstacles, self.goal.q)
            .map_err(|e| arm_error("controller", &[], e))
    }

    /// The validated settings; errors keyed under `sim`.
    pub fn sim_config(&self) -> Result<SimConfig, ScenarioError> {
        self.sim.validate().map_err(|e| arm_error("sim", &[], e))?;
        Ok(self.sim)
    }

    /// The validated limits; errors keyed under `limits`.
    pub fn plant_limits(&self) -> Result<Limits, ScenarioError> {
        self.limits
            .validate()
            .map_err(|e| arm_error("limits", &[], e))?;
        Ok(self.limits)
    }

    /// The initial state.
    pub fn start_state(&self) -> ArmState {
        self.start
    }

    /// The goal `q_d` (rad).
    pub fn goal_q(&self) -> Vec2 {
        self.goal.q
    }

    /// The simulator of this scenario (builds and validates everything, the harmonic field
    /// included).
    pub fn simulator(&self) -> Result<Simulator<AnyController>, ScenarioError> {
        let Parts {
            arm,
            obstacles,
            config,
            limits,
        } = self.parts()?;
        let controller = self.build_controller(&arm, &obstacles)?;
        let safety = self.safety_filter(&arm, &limits)?;
        Simulator::new(arm, controller, obstacles, self.start, self.goal.q)
            .and_then(|s| s.with_config(config))
            .and_then(|s| s.with_limits(limits))
            .map(|s| s.with_safety(safety))
            .map_err(|e: ArmError| arm_error("", &[], e))
    }

    /// Builds the simulator and runs it. With `sim.replan_period` set, a harmonic
    /// controller's field is rebuilt at that period for the obstacles posed at the current
    /// time ([`crate::control::harmonic::HarmonicController::rebuilt_at`]; a failed
    /// rebuild keeps the previous field); the other controllers need no rebuild.
    pub fn run(&self) -> Result<SimResult, ScenarioError> {
        let sim = self.simulator()?;
        Ok(sim.run_replanning(|c, obstacles, t| match c {
            AnyController::Harmonic(h) => h.rebuilt_at(obstacles, t).ok().map(Into::into),
            AnyController::Fuzzy(_) | AnyController::PdGravity(_) | AnyController::Khatib(_) => {
                None
            }
        }))
    }

    /// [`Scenario::run`] that ends early once `cancel` is set from another thread (read
    /// every few thousand plant steps, [`crate::sim::cancel`]): `Ok(None)` then.
    pub fn run_cancellable(
        &self,
        cancel: &std::sync::atomic::AtomicBool,
    ) -> Result<Option<SimResult>, ScenarioError> {
        let sim = self.simulator()?;
        Ok(sim.run_replanning_cancellable(
            |c, obstacles, t| match c {
                AnyController::Harmonic(h) => h.rebuilt_at(obstacles, t).ok().map(Into::into),
                AnyController::Fuzzy(_)
                | AnyController::PdGravity(_)
                | AnyController::Khatib(_) => None,
            },
            cancel,
        ))
    }
}

/// Reads one part of a scenario from a TOML value in the file layout (a `[controller]` or
/// `[sim]` table, a gain set, a [`scene_gen::SceneGenConfig`]...), with the defaults and
/// key checks of a whole file; schema errors keyed under `prefix` (`"controller"`,
/// `""` for none). Values are not validated: that is the part's own `validate`.
pub fn part_from_value<T: serde::de::DeserializeOwned>(
    value: &toml::Value,
    prefix: &str,
) -> Result<T, ScenarioError> {
    value_de::from_value(value, &LAYOUT).map_err(|e| {
        let path = e.path_string();
        let key = match (prefix.is_empty(), path.is_empty()) {
            (true, _) => path,
            (false, true) => prefix.to_owned(),
            (false, false) if path.starts_with('[') => format!("{prefix}{path}"),
            (false, false) => format!("{prefix}.{path}"),
        };
        ScenarioError::Parse {
            key,
            message: e.message,
        }
    })
}

/// A part of a scenario in the file layout as a [`value_ser::Node`] tree (`None` fields
/// kept), for fronts that have a null (Python).
pub fn part_to_node<T: Serialize + ?Sized>(value: &T) -> Result<value_ser::Node, ScenarioError> {
    value_ser::to_node(value, &LAYOUT).map_err(|e| ScenarioError::invalid("", e.0))
}
