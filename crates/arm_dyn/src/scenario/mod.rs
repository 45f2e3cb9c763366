//! Scenarios as plain data: the arm, the controller and its gains, start, goal, obstacles,
//! simulation settings and limits, read from TOML.
//!
//! Two entry points give the same result and the same errors: [`Scenario::from_toml_str`]
//! (TOML text) and [`Scenario::from_value`] (a [`toml::Value`], e.g. converted from the
//! dict Python's `tomllib` returns). Both deserialize through [`crate::scenario::value_de`], so every
//! error names its key path; then [`Scenario::validate`] builds the arm, the obstacles,
//! the controller and the settings, and reports semantic errors ([`ArmError`]s) under
//! the key they came from. [`Scenario::run`] builds a [`Simulator`] and runs it.
//!
//! # Schema (units SI: m, rad, s, N m; defaults in parentheses)
//!
//! ```toml
//! name = "paper_case1a"                # ("")
//! description = "what it shows"        # ("")
//!
//! [arm]                                # (the paper's arm)
//! preset = "paper"                     # "paper" | "physical" ("paper")
//! # paper: lengths ([0.894, 0.9]: geometry only), radius (0.05), friction ([0, 0]),
//! #        gravity (9.81), torque_limits (none)
//! # physical: masses, lengths, com, inertias (required), rotor_inertias ([0, 0]),
//! #           friction ([0, 0]), gravity (9.81), radius (0.05), torque_limits (none)
//!
//! [controller]                         # required
//! kind = "fuzzy"                       # "fuzzy" | "pd_gravity" | "khatib" | "harmonic"
//! # fuzzy (FuzzyGains::paper_defaults): E, K, Dm, Df, d_a, kd, kp (attractive P term)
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
//! ```
//!
//! Unknown keys are errors everywhere (`deny_unknown_fields`), so a typo never silently
//! falls back to a default.

pub mod scene_gen;
pub mod value_de;

use std::fmt;
use std::path::Path;

use serde::{Deserialize, Deserializer};

use crate::control::any_controller::AnyController;
use crate::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use crate::control::harmonic::{HarmonicController, HarmonicParams};
use crate::control::khatib::{Khatib, KhatibGains};
use crate::control::pd_gravity::{PdGains, PdGravity};
use crate::error::ArmError;
use crate::geometry::motion::Motion;
use crate::geometry::obstacle::{Obstacle, Shape};
use crate::geometry::proximity;
use crate::geometry::self_collision::{self_separation, DEFAULT_EXCLUSION_RADII};
use crate::integrate::Scheme;
use crate::model::arm::{PhysicalParams, TwoLinkArm};
use crate::model::joint_limit::{
    JointLimit, StopModel, DEFAULT_STOP_DAMPING, DEFAULT_STOP_STIFFNESS,
};
use crate::model::state::{ArmState, Point, Vec2};
use crate::sim::simulator::{Limits, SimConfig, SimResult, Simulator};
use crate::sim::torque_shaping::TorqueShaping;
use value_de::Tags;

/// Why a scenario could not be read or built. Keys are paths like `obstacles[2].radius`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScenarioError {
    /// The text is not valid TOML.
    Syntax {
        /// The TOML parser's message.
        message: String,
        /// 1-based line of the error (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        column: usize,
    },
    /// The TOML is valid but does not match the schema: unknown or missing key, wrong
    /// type, wrong array length, unknown `kind`.
    Parse {
        /// Where.
        key: String,
        /// What was wrong and what was expected.
        message: String,
    },
    /// Every key is well-formed but a value is not admissible (e.g. a negative mass, a
    /// non-convex polygon, the arm overlapping an obstacle at the start).
    Invalid {
        /// Where.
        key: String,
        /// What was wrong and what was expected.
        message: String,
    },
    /// A scenario file could not be read.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
}

impl ScenarioError {
    /// The key path the error is about (`""` for the whole document or a file error).
    pub fn key(&self) -> &str {
        match self {
            ScenarioError::Parse { key, .. } | ScenarioError::Invalid { key, .. } => key,
            ScenarioError::Syntax { .. } | ScenarioError::Io { .. } => "",
        }
    }

    fn invalid(key: impl Into<String>, message: impl Into<String>) -> Self {
        ScenarioError::Invalid {
            key: key.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioError::Syntax {
                message,
                line,
                column,
            } => write!(f, "invalid TOML at line {line}, column {column}: {message}"),
            ScenarioError::Parse { key, message } | ScenarioError::Invalid { key, message } => {
                if key.is_empty() {
                    write!(f, "{message}")
                } else {
                    write!(f, "{key}: {message}")
                }
            }
            ScenarioError::Io { path, message } => write!(f, "{path}: {message}"),
        }
    }
}

impl std::error::Error for ScenarioError {}

/// The name an [`ArmError`] gives its parameter, if any.
fn arm_error_name(e: &ArmError) -> Option<&'static str> {
    match *e {
        ArmError::NonFinite { name, .. }
        | ArmError::NotPositive { name, .. }
        | ArmError::Negative { name, .. }
        | ArmError::OutOfRange { name, .. }
        | ArmError::TooFew { name, .. }
        | ArmError::NotConvex { name, .. }
        | ArmError::NotIncreasing { name, .. } => Some(name),
        ArmError::Singular { .. } => None,
    }
}

/// An [`ArmError`] raised while building the part of the scenario at `prefix`, as
/// [`ScenarioError::Invalid`] with the key `prefix.name` (the parameter renamed by
/// `renames` from the Rust field name to the scenario key), or `prefix` alone when the
/// error names no key (e.g. a mass matrix that is not positive definite).
fn arm_error(prefix: &str, renames: &[(&str, &str)], e: ArmError) -> ScenarioError {
    let message = e.to_string();
    let key = match arm_error_name(&e) {
        Some(name)
            if name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_[].".contains(c)) =>
        {
            let (base, rest) = name.split_at(name.find('[').unwrap_or(name.len()));
            let base = renames
                .iter()
                .find(|(from, _)| *from == base)
                .map_or(base, |(_, to)| *to);
            let name = format!("{base}{rest}");
            if prefix.is_empty() {
                name
            } else {
                format!("{prefix}.{name}")
            }
        }
        _ => prefix.to_owned(),
    };
    ScenarioError::Invalid { key, message }
}

/// Per-joint values `[joint 1, joint 2]`; in TOML an array of two numbers, or one number
/// for both joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerJoint(pub [f64; 2]);

impl<'de> Deserialize<'de> for PerJoint {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = PerJoint;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or an array of 2 numbers [joint 1, joint 2]")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<PerJoint, E> {
                Ok(PerJoint([v, v]))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<PerJoint, E> {
                Ok(PerJoint([v as f64, v as f64]))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<PerJoint, E> {
                Ok(PerJoint([v as f64, v as f64]))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut s: A,
            ) -> Result<PerJoint, A::Error> {
                let a: f64 = s
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(0, &self))?;
                let b: f64 = s
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(1, &self))?;
                if s.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    return Err(serde::de::Error::invalid_length(3, &self));
                }
                Ok(PerJoint([a, b]))
            }
        }
        d.deserialize_any(V)
    }
}

/// `[arm]`: which arm (module docs). Tag key `preset`, default `"paper"`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ArmSpec {
    /// The paper's arm ([`TwoLinkArm::paper`]) with optional overrides.
    Paper(PaperArmSpec),
    /// An arm from physical parameters ([`TwoLinkArm::from_physical`]).
    Physical(PhysicalArmSpec),
}

impl Default for ArmSpec {
    fn default() -> Self {
        ArmSpec::Paper(PaperArmSpec::default())
    }
}

/// Overrides of the paper's arm. Every field optional.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperArmSpec {
    /// Link lengths (m), geometry only (`[1.01 / 1.13, 0.9]`).
    pub lengths: Option<[f64; 2]>,
    /// Capsule radius (m) (0.05).
    pub radius: Option<f64>,
    /// Viscous friction (N m s) (`[0, 0]`).
    pub friction: Option<PerJoint>,
    /// Gravity (m/s^2) (9.81).
    pub gravity: Option<f64>,
    /// Symmetric torque limits (N m) (none).
    pub torque_limits: Option<PerJoint>,
}

/// A physical arm: [`PhysicalParams`] plus geometry and torque limits.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalArmSpec {
    /// Link masses (kg).
    pub masses: [f64; 2],
    /// Link lengths (m).
    pub lengths: [f64; 2],
    /// COM distances from each link's joint (m).
    pub com: [f64; 2],
    /// Link inertias about their COMs (kg m^2).
    pub inertias: [f64; 2],
    /// Reflected rotor inertias (kg m^2) (`[0, 0]`).
    pub rotor_inertias: Option<[f64; 2]>,
    /// Viscous friction (N m s) (`[0, 0]`).
    pub friction: Option<PerJoint>,
    /// Gravity (m/s^2) (9.81).
    pub gravity: Option<f64>,
    /// Capsule radius (m) (0.05).
    pub radius: Option<f64>,
    /// Symmetric torque limits (N m) (none).
    pub torque_limits: Option<PerJoint>,
}

/// `[controller]`: which law and its gains (module docs). Tag key `kind`, required.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerSpec {
    /// [`FuzzyReactive`].
    Fuzzy(FuzzySpec),
    /// [`PdGravity`].
    PdGravity(PdGravitySpec),
    /// [`Khatib`].
    Khatib(KhatibSpec),
    /// [`HarmonicController`].
    Harmonic(HarmonicSpec),
}

impl ControllerSpec {
    /// The `kind` string.
    pub fn kind(&self) -> &'static str {
        match self {
            ControllerSpec::Fuzzy(_) => "fuzzy",
            ControllerSpec::PdGravity(_) => "pd_gravity",
            ControllerSpec::Khatib(_) => "khatib",
            ControllerSpec::Harmonic(_) => "harmonic",
        }
    }
}

/// Gains of the fuzzy controller under the paper's names; unset ones take
/// [`FuzzyGains::paper_defaults`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FuzzySpec {
    /// `E` (rad): error range.
    #[serde(rename = "E")]
    pub e_range: Option<PerJoint>,
    /// `K` (N m): torque gain.
    #[serde(rename = "K")]
    pub torque_gain: Option<PerJoint>,
    /// `Dm` (m): peaks of L and R.
    #[serde(rename = "Dm")]
    pub d_mid: Option<PerJoint>,
    /// `Df` (m): start of FL and FR.
    #[serde(rename = "Df")]
    pub d_far: Option<PerJoint>,
    /// `d_a` (m): minimum approach distance.
    pub d_a: Option<PerJoint>,
    /// `K_D` (N m s).
    pub kd: Option<PerJoint>,
    /// Attractive P term (N m/rad) (0).
    pub kp: Option<PerJoint>,
}

/// The renames from [`FuzzyGains`] field names to the scenario keys (for error keys).
const FUZZY_KEYS: &[(&str, &str)] = &[
    ("e_range", "E"),
    ("torque_gain", "K"),
    ("d_mid", "Dm"),
    ("d_far", "Df"),
    ("approach", "d_a"),
    ("kp_attract", "kp"),
];

impl FuzzySpec {
    /// The gains, unset entries from [`FuzzyGains::paper_defaults`].
    pub fn gains(&self) -> FuzzyGains {
        let d = FuzzyGains::paper_defaults();
        let pick = |v: Option<PerJoint>, def: [f64; 2]| v.map_or(def, |p| p.0);
        FuzzyGains {
            e_range: pick(self.e_range, d.e_range),
            torque_gain: pick(self.torque_gain, d.torque_gain),
            d_mid: pick(self.d_mid, d.d_mid),
            d_far: pick(self.d_far, d.d_far),
            approach: pick(self.d_a, d.approach),
            kd: pick(self.kd, d.kd),
            kp_attract: pick(self.kp, d.kp_attract),
        }
    }
}

/// Gains of PD plus gravity; unset ones take [`PdGains::paper_defaults`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PdGravitySpec {
    /// `K_p` (N m/rad).
    pub kp: Option<PerJoint>,
    /// `K_D` (N m s).
    pub kd: Option<PerJoint>,
}

impl PdGravitySpec {
    /// The gains.
    pub fn gains(&self) -> PdGains {
        let d = PdGains::paper_defaults();
        PdGains {
            kp: self.kp.map_or(d.kp, |p| p.0),
            kd: self.kd.map_or(d.kd, |p| p.0),
        }
    }
}

/// Gains of Khatib's controller; unset ones take [`KhatibGains::defaults`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KhatibSpec {
    /// Goal-well stiffness (N m/rad).
    pub kp: Option<PerJoint>,
    /// Damping (N m s).
    pub kd: Option<PerJoint>,
    /// Repulsion strength (N m^3).
    pub eta: Option<f64>,
    /// Influence distance (m).
    pub rho0: Option<f64>,
    /// Guard distance (m).
    pub rho_min: Option<f64>,
}

impl KhatibSpec {
    /// The gains.
    pub fn gains(&self) -> KhatibGains {
        let d = KhatibGains::defaults();
        KhatibGains {
            kp: self.kp.map_or(d.kp, |p| p.0),
            kd: self.kd.map_or(d.kd, |p| p.0),
            eta: self.eta.unwrap_or(d.eta),
            rho0: self.rho0.unwrap_or(d.rho0),
            rho_min: self.rho_min.unwrap_or(d.rho_min),
        }
    }
}

/// The joint box of the harmonic field (rad).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DomainSpec {
    /// Lower corner (rad).
    pub lo: [f64; 2],
    /// Upper corner (rad).
    pub hi: [f64; 2],
}

/// Parameters of the harmonic controller; unset ones take [`HarmonicParams::default`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicSpec {
    /// Damping (N m s), also the C-space scaling.
    pub kd: Option<PerJoint>,
    /// Sink strength `c_g` (J).
    pub sink_strength: Option<f64>,
    /// Goal-ball radius (rad, in `z`).
    pub eps: Option<f64>,
    /// Clearance samples per axis.
    pub grid: Option<usize>,
    /// Contour level (m).
    pub contour_level: Option<f64>,
    /// Contour simplification tolerance (rad).
    pub simplify_tol: Option<f64>,
    /// Longest panel (rad).
    pub max_panel_len: Option<f64>,
    /// Sampled joint box (`[-pi, pi]^2`).
    pub domain: Option<DomainSpec>,
}

impl HarmonicSpec {
    /// The parameters.
    pub fn params(&self) -> HarmonicParams {
        let d = HarmonicParams::default();
        HarmonicParams {
            kd: self.kd.map_or(d.kd, |p| p.0),
            sink_strength: self.sink_strength.unwrap_or(d.sink_strength),
            eps: self.eps.unwrap_or(d.eps),
            grid: self.grid.unwrap_or(d.grid),
            contour_level: self.contour_level.unwrap_or(d.contour_level),
            simplify_tol: self.simplify_tol.unwrap_or(d.simplify_tol),
            max_panel_len: self.max_panel_len.unwrap_or(d.max_panel_len),
            domain: self
                .domain
                .map_or(d.domain, |dom| crate::control::harmonic::cspace::Domain {
                    lo: Vec2::from(dom.lo),
                    hi: Vec2::from(dom.hi),
                }),
        }
    }
}

/// `[start]`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// Joint angles (rad).
    pub q: [f64; 2],
    /// Joint velocities (rad/s) (`[0, 0]`).
    pub qdot: Option<[f64; 2]>,
}

/// `[goal]`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalSpec {
    /// Goal joint angles `q_d` (rad).
    pub q: [f64; 2],
}

/// One `[[obstacles]]` entry. Tag key `shape`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObstacleSpec {
    /// A disk.
    Disk(DiskSpec),
    /// An oriented box.
    Box(BoxSpec),
    /// A convex polygon.
    Polygon(PolygonSpec),
}

/// A disk obstacle.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskSpec {
    /// Center at t = 0 (m).
    pub center: [f64; 2],
    /// Radius (m).
    pub radius: f64,
    /// Motion (static).
    pub motion: Option<MotionSpec>,
    /// A label.
    pub name: Option<String>,
}

/// A box obstacle.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Center at t = 0 (m).
    pub center: [f64; 2],
    /// Half side lengths along the box's axes (m).
    pub half_extents: [f64; 2],
    /// Orientation (rad, CCW) (0).
    pub angle: Option<f64>,
    /// Motion (static).
    pub motion: Option<MotionSpec>,
    /// A label.
    pub name: Option<String>,
}

/// A convex polygon obstacle.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonSpec {
    /// Reference point at t = 0 (m) (`[0, 0]`).
    pub center: Option<[f64; 2]>,
    /// Vertices relative to `center` (m), counter-clockwise, strictly convex.
    pub vertices: Vec<[f64; 2]>,
    /// Motion (static).
    pub motion: Option<MotionSpec>,
    /// A label.
    pub name: Option<String>,
}

impl ObstacleSpec {
    /// The motion table, if any.
    pub fn motion(&self) -> Option<&MotionSpec> {
        match self {
            ObstacleSpec::Disk(d) => d.motion.as_ref(),
            ObstacleSpec::Box(b) => b.motion.as_ref(),
            ObstacleSpec::Polygon(p) => p.motion.as_ref(),
        }
    }

    /// The label, if any.
    pub fn name(&self) -> Option<&str> {
        match self {
            ObstacleSpec::Disk(d) => d.name.as_deref(),
            ObstacleSpec::Box(b) => b.name.as_deref(),
            ObstacleSpec::Polygon(p) => p.name.as_deref(),
        }
    }

    /// The validated obstacle; errors keyed under `prefix` (e.g. `obstacles[2]`).
    pub fn build(&self, prefix: &str) -> Result<Obstacle, ScenarioError> {
        let (center, shape) = match self {
            ObstacleSpec::Disk(d) => (d.center, Shape::Disk { radius: d.radius }),
            ObstacleSpec::Box(b) => (
                b.center,
                Shape::Box {
                    half_extents: Vec2::from(b.half_extents),
                    angle: b.angle.unwrap_or(0.0),
                },
            ),
            ObstacleSpec::Polygon(p) => (
                p.center.unwrap_or([0.0; 2]),
                Shape::Polygon {
                    vertices: p.vertices.iter().map(|v| Point::new(v[0], v[1])).collect(),
                },
            ),
        };
        let o = Obstacle::new(Point::new(center[0], center[1]), shape)
            .map_err(|e| arm_error(prefix, &[], e))?;
        match self.motion() {
            None => Ok(o),
            Some(m) => {
                let motion_key = format!("{prefix}.motion");
                o.with_motion(m.build())
                    .map_err(|e| arm_error(&motion_key, MOTION_KEYS, e))
            }
        }
    }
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

/// An obstacle's `motion` table. Tag key `kind`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionSpec {
    /// Does not move.
    Static,
    /// `position = center + velocity t`.
    ConstantVelocity {
        /// Velocity (m/s).
        velocity: [f64; 2],
    },
    /// Piecewise linear through absolute points.
    Waypoints {
        /// Times (s), strictly increasing.
        times: Vec<f64>,
        /// Positions (m).
        points: Vec<[f64; 2]>,
    },
    /// Uniform circular motion about an absolute center.
    Circular {
        /// Circle center (m).
        center: [f64; 2],
        /// Circle radius (m).
        radius: f64,
        /// Angular velocity (rad/s, CCW).
        angular_velocity: f64,
        /// Angle at t = 0 (rad) (0).
        phase: Option<f64>,
    },
}

impl MotionSpec {
    /// The motion (validated by [`Obstacle::with_motion`]).
    pub fn build(&self) -> Motion {
        match self {
            MotionSpec::Static => Motion::Static,
            MotionSpec::ConstantVelocity { velocity } => Motion::ConstantVelocity {
                velocity: Vec2::from(*velocity),
            },
            MotionSpec::Waypoints { times, points } => Motion::Waypoints {
                times: times.clone(),
                points: points.iter().map(|p| Point::new(p[0], p[1])).collect(),
            },
            MotionSpec::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => Motion::Circular {
                center: Point::new(center[0], center[1]),
                radius: *radius,
                angular_velocity: *angular_velocity,
                phase: phase.unwrap_or(0.0),
            },
        }
    }
}

/// `[sim]`: every key optional, defaults of [`SimConfig::default`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSpec {
    /// See [`SimConfig::duration`].
    pub duration: Option<f64>,
    /// See [`SimConfig::control_rate`].
    pub control_rate: Option<f64>,
    /// See [`SimConfig::substeps`].
    pub substeps: Option<u32>,
    /// See [`SimConfig::integrator`].
    pub integrator: Option<Scheme>,
    /// See [`SimConfig::goal_tolerance`].
    pub goal_tolerance: Option<f64>,
    /// See [`SimConfig::settle_speed`].
    pub settle_speed: Option<f64>,
    /// See [`SimConfig::settle_time`].
    pub settle_time: Option<f64>,
    /// See [`SimConfig::stall_speed`].
    pub stall_speed: Option<f64>,
    /// See [`SimConfig::stall_time`].
    pub stall_time: Option<f64>,
    /// See [`SimConfig::sensing_range`].
    pub sensing_range: Option<f64>,
    /// See [`SimConfig::near_distance`].
    pub near_distance: Option<f64>,
    /// See [`SimConfig::stop_on_settle`].
    pub stop_on_settle: Option<bool>,
    /// See [`SimConfig::stop_on_stall`].
    pub stop_on_stall: Option<bool>,
    /// See [`SimConfig::stop_on_collision`].
    pub stop_on_collision: Option<bool>,
    /// See [`SimConfig::detect_self_collision`].
    pub detect_self_collision: Option<bool>,
    /// See [`SimConfig::self_collision_exclusion`].
    pub self_collision_exclusion: Option<f64>,
    /// See [`SimConfig::record`].
    pub record: Option<bool>,
    /// See [`SimConfig::replan_period`]: the harmonic field is rebuilt for the
    /// obstacles' current poses at this period (s); other controllers ignore it.
    pub replan_period: Option<f64>,
}

impl SimSpec {
    /// The settings, unset keys from [`SimConfig::default`] (not validated).
    pub fn config(&self) -> SimConfig {
        let d = SimConfig::default();
        SimConfig {
            duration: self.duration.unwrap_or(d.duration),
            control_rate: self.control_rate.unwrap_or(d.control_rate),
            substeps: self.substeps.unwrap_or(d.substeps),
            integrator: self.integrator.unwrap_or(d.integrator),
            goal_tolerance: self.goal_tolerance.unwrap_or(d.goal_tolerance),
            settle_speed: self.settle_speed.unwrap_or(d.settle_speed),
            settle_time: self.settle_time.unwrap_or(d.settle_time),
            stall_speed: self.stall_speed.unwrap_or(d.stall_speed),
            stall_time: self.stall_time.unwrap_or(d.stall_time),
            sensing_range: self.sensing_range.unwrap_or(d.sensing_range),
            near_distance: self.near_distance.unwrap_or(d.near_distance),
            stop_on_settle: self.stop_on_settle.unwrap_or(d.stop_on_settle),
            stop_on_stall: self.stop_on_stall.unwrap_or(d.stop_on_stall),
            stop_on_collision: self.stop_on_collision.unwrap_or(d.stop_on_collision),
            detect_self_collision: self
                .detect_self_collision
                .unwrap_or(d.detect_self_collision),
            self_collision_exclusion: self.self_collision_exclusion.or(d.self_collision_exclusion),
            record: self.record.unwrap_or(d.record),
            replan_period: self.replan_period.or(d.replan_period),
        }
    }
}

/// The stop model of a `q2` limit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopKind {
    /// [`StopModel::SpringDamper`] (default).
    #[default]
    SpringDamper,
    /// [`StopModel::Inelastic`].
    Inelastic,
}

/// `limits.q2`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Q2LimitSpec {
    /// Lower bound (rad).
    pub min: f64,
    /// Upper bound (rad).
    pub max: f64,
    /// The stop model (`"spring_damper"`).
    pub stop: Option<StopKind>,
    /// Spring-damper stiffness (N m/rad) (1e4).
    pub stiffness: Option<f64>,
    /// Spring-damper damping (N m s/rad) (100).
    pub damping: Option<f64>,
}

/// `[limits]`: all optional, all off by default.
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsSpec {
    /// Mechanical stop of `q2`.
    pub q2: Option<Q2LimitSpec>,
    /// Torque rate limit (N m/s).
    pub torque_rate_limit: Option<PerJoint>,
    /// Low-pass time constant (s).
    pub torque_filter_time_constant: Option<f64>,
}

impl LimitsSpec {
    /// The validated limits; errors keyed under `limits`.
    pub fn build(&self) -> Result<Limits, ScenarioError> {
        let q2 = match self.q2 {
            None => None,
            Some(l) => {
                let model = match l.stop.unwrap_or_default() {
                    StopKind::SpringDamper => StopModel::SpringDamper {
                        stiffness: l.stiffness.unwrap_or(DEFAULT_STOP_STIFFNESS),
                        damping: l.damping.unwrap_or(DEFAULT_STOP_DAMPING),
                    },
                    StopKind::Inelastic => {
                        if l.stiffness.is_some() || l.damping.is_some() {
                            let key = if l.stiffness.is_some() {
                                "limits.q2.stiffness"
                            } else {
                                "limits.q2.damping"
                            };
                            return Err(ScenarioError::invalid(
                                key,
                                "only with stop = \"spring_damper\"",
                            ));
                        }
                        StopModel::Inelastic
                    }
                };
                Some(
                    JointLimit::new(l.min, l.max, model)
                        .map_err(|e| arm_error("limits", &[], e))?,
                )
            }
        };
        let limits = Limits {
            q2,
            torque: TorqueShaping {
                rate_limit: self.torque_rate_limit.map(|p| p.0),
                filter_time_constant: self.torque_filter_time_constant,
            },
        };
        limits.validate().map_err(|e| arm_error("limits", &[], e))?;
        Ok(limits)
    }
}

/// A complete scenario (module docs for the TOML layout and the defaults). Plain data:
/// edit the fields freely, then [`Scenario::validate`] or [`Scenario::run`].
#[derive(Clone, Debug, PartialEq, Deserialize)]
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
    pub arm: ArmSpec,
    /// The controller.
    pub controller: ControllerSpec,
    /// The initial state.
    pub start: StartSpec,
    /// The goal.
    pub goal: GoalSpec,
    /// The obstacles, in index order (none).
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// Simulation settings.
    #[serde(default)]
    pub sim: SimSpec,
    /// Limits (all off).
    #[serde(default)]
    pub limits: LimitsSpec,
}

/// The tagged tables of the schema (see [`crate::scenario::value_de`]).
const TAGS: Tags = &[
    ("ArmSpec", "preset", Some("paper")),
    ("ControllerSpec", "kind", None),
    ("ObstacleSpec", "shape", None),
    ("MotionSpec", "kind", None),
];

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

impl Scenario {
    /// Parses and validates TOML text (module docs). Errors: [`ScenarioError::Syntax`]
    /// for invalid TOML, then as [`Scenario::from_value`].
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
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text)
    }

    /// Deserializes and validates a scenario from a TOML value (a table). Errors:
    /// [`ScenarioError::Parse`] (schema) and [`ScenarioError::Invalid`] (values), each
    /// with the key path.
    pub fn from_value(value: &toml::Value) -> Result<Self, ScenarioError> {
        if !value.is_table() {
            return Err(ScenarioError::Parse {
                key: String::new(),
                message: format!("expected a table, got {}", value.type_str()),
            });
        }
        let s: Scenario = value_de::from_value(value, TAGS).map_err(|e| ScenarioError::Parse {
            key: e.path_string(),
            message: e.message,
        })?;
        s.validate()?;
        Ok(s)
    }

    /// Checks every value: builds the arm, the obstacles, the settings, the limits and
    /// the controller (for the harmonic controller only its parameters are checked here;
    /// the field itself is built by [`Scenario::simulator`], which may still fail), and
    /// rejects a start where the arm overlaps an obstacle or itself.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let arm = self.build_arm()?;
        let obstacles = self.build_obstacles()?;
        self.sim_config()?;
        self.limits.build()?;
        self.check_start(&arm, &obstacles)?;
        match &self.controller {
            ControllerSpec::Harmonic(h) => h
                .params()
                .validate()
                .map_err(|e| arm_error("controller", &[], e)),
            _ => self.build_controller(&arm, &obstacles).map(|_| ()),
        }
    }

    fn check_start(&self, arm: &TwoLinkArm, obstacles: &[Obstacle]) -> Result<(), ScenarioError> {
        let q = Vec2::from(self.start.q);
        for (k, v) in q.iter().chain(self.goal.q.iter()).enumerate() {
            if !v.is_finite() {
                let key = if k < 2 {
                    format!("start.q[{k}]")
                } else {
                    format!("goal.q[{}]", k - 2)
                };
                return Err(ScenarioError::invalid(
                    key,
                    format!("must be finite, got {v}"),
                ));
            }
        }
        if let Some(v) = self.start.qdot.iter().flatten().find(|v| !v.is_finite()) {
            return Err(ScenarioError::invalid(
                "start.qdot",
                format!("must be finite, got {v}"),
            ));
        }
        let segments = arm.link_segments(q);
        let p = proximity::sense(&segments, arm.radius(), obstacles, 0.0, f64::INFINITY);
        for (i, l) in p.links.iter().enumerate() {
            if let Some(l) = l.filter(|l| l.separation.penetration > 0.0) {
                return Err(ScenarioError::invalid(
                    "start.q",
                    format!(
                        "link {} overlaps obstacles[{}] at the start (depth {:.4} m)",
                        i + 1,
                        l.obstacle,
                        l.separation.penetration
                    ),
                ));
            }
        }
        let cfg = self.sim.config();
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

    /// The plant; errors keyed under `arm`.
    pub fn build_arm(&self) -> Result<TwoLinkArm, ScenarioError> {
        let e = |err| arm_error("arm", &[], err);
        let (arm, radius, torque_limits) = match &self.arm {
            ArmSpec::Paper(p) => {
                let mut arm = TwoLinkArm::paper();
                if let Some(l) = p.lengths {
                    arm = arm.with_lengths(l).map_err(e)?;
                }
                if let Some(f) = p.friction {
                    arm = arm.with_friction(f.0).map_err(e)?;
                }
                if let Some(g) = p.gravity {
                    arm = arm.with_gravity(g).map_err(e)?;
                }
                (arm, p.radius, p.torque_limits)
            }
            ArmSpec::Physical(p) => {
                let params = PhysicalParams {
                    masses: p.masses,
                    lengths: p.lengths,
                    com: p.com,
                    inertias: p.inertias,
                    rotor_inertias: p.rotor_inertias.unwrap_or([0.0; 2]),
                    friction: p.friction.map_or([0.0; 2], |f| f.0),
                    gravity: p.gravity.unwrap_or(crate::model::arm::PAPER_GRAVITY),
                };
                (
                    TwoLinkArm::from_physical(params).map_err(e)?,
                    p.radius,
                    p.torque_limits,
                )
            }
        };
        let arm = match radius {
            Some(r) => arm.with_radius(r).map_err(e)?,
            None => arm,
        };
        match torque_limits {
            Some(t) => arm.with_torque_limits(t.0).map_err(e),
            None => Ok(arm),
        }
    }

    /// The obstacles, in order; errors keyed `obstacles[i]...`.
    pub fn build_obstacles(&self) -> Result<Vec<Obstacle>, ScenarioError> {
        self.obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| o.build(&format!("obstacles[{i}]")))
            .collect()
    }

    /// The controller for `arm` (its model of the plant) and, for the harmonic field,
    /// the `obstacles` posed at `t = 0`; errors keyed under `controller`.
    pub fn build_controller(
        &self,
        arm: &TwoLinkArm,
        obstacles: &[Obstacle],
    ) -> Result<AnyController, ScenarioError> {
        let arm = *arm;
        Ok(match &self.controller {
            ControllerSpec::Fuzzy(f) => FuzzyReactive::new(arm, f.gains())
                .map_err(|e| arm_error("controller", FUZZY_KEYS, e))?
                .into(),
            ControllerSpec::PdGravity(p) => PdGravity::new(arm, p.gains())
                .map_err(|e| arm_error("controller", &[], e))?
                .into(),
            ControllerSpec::Khatib(k) => Khatib::new(arm, k.gains())
                .map_err(|e| arm_error("controller", &[], e))?
                .into(),
            ControllerSpec::Harmonic(h) => {
                HarmonicController::new(arm, obstacles, Vec2::from(self.goal.q), h.params())
                    .map_err(|e| arm_error("controller", &[], e))?
                    .into()
            }
        })
    }

    /// The validated settings; errors keyed under `sim`.
    pub fn sim_config(&self) -> Result<SimConfig, ScenarioError> {
        let c = self.sim.config();
        c.validate().map_err(|e| arm_error("sim", &[], e))?;
        Ok(c)
    }

    /// The validated limits; errors keyed under `limits`.
    pub fn plant_limits(&self) -> Result<Limits, ScenarioError> {
        self.limits.build()
    }

    /// The initial state.
    pub fn start_state(&self) -> ArmState {
        ArmState::new(
            Vec2::from(self.start.q),
            Vec2::from(self.start.qdot.unwrap_or([0.0; 2])),
        )
    }

    /// The goal `q_d` (rad).
    pub fn goal_q(&self) -> Vec2 {
        Vec2::from(self.goal.q)
    }

    /// The simulator of this scenario (builds and validates everything).
    pub fn simulator(&self) -> Result<Simulator<AnyController>, ScenarioError> {
        let arm = self.build_arm()?;
        let obstacles = self.build_obstacles()?;
        self.check_start(&arm, &obstacles)?;
        let controller = self.build_controller(&arm, &obstacles)?;
        let config = self.sim_config()?;
        let limits = self.plant_limits()?;
        Simulator::new(
            arm,
            controller,
            obstacles,
            self.start_state(),
            self.goal_q(),
        )
        .and_then(|s| s.with_config(config))
        .and_then(|s| s.with_limits(limits))
        .map_err(|e| arm_error("", &[], e))
    }

    /// Builds the simulator and runs it. With `sim.replan_period` set, a harmonic
    /// controller's field is rebuilt at that period for the obstacles posed at the current
    /// time ([`HarmonicController::rebuilt_at`]; a failed rebuild keeps the previous
    /// field); the other controllers need no rebuild.
    pub fn run(&self) -> Result<SimResult, ScenarioError> {
        let sim = self.simulator()?;
        Ok(sim.run_replanning(|c, obstacles, t| match c {
            AnyController::Harmonic(h) => h.rebuilt_at(obstacles, t).ok().map(Into::into),
            _ => None,
        }))
    }
}

// ---------------------------------------------------------------------------------------
// Writing scenarios back out (the inverse of `from_value`, e.g. to save a random scene).

fn fv(x: f64) -> toml::Value {
    toml::Value::Float(x)
}

fn pair(v: [f64; 2]) -> toml::Value {
    toml::Value::Array(vec![fv(v[0]), fv(v[1])])
}

fn points(v: &[[f64; 2]]) -> toml::Value {
    toml::Value::Array(v.iter().map(|p| pair(*p)).collect())
}

/// A table from `(key, value)` pairs, skipping the `None`s.
fn table<const N: usize>(entries: [(&str, Option<toml::Value>); N]) -> toml::Table {
    entries
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| (k.to_owned(), v)))
        .collect()
}

/// `Some(v)` unless `v` is an empty table.
fn non_empty(v: toml::Value) -> Option<toml::Value> {
    match &v {
        toml::Value::Table(t) if t.is_empty() => None,
        _ => Some(v),
    }
}

fn str_value(s: &str) -> Option<toml::Value> {
    Some(toml::Value::String(s.to_owned()))
}

impl MotionSpec {
    fn toml_value(&self) -> toml::Value {
        let t = match self {
            MotionSpec::Static => table([("kind", str_value("static"))]),
            MotionSpec::ConstantVelocity { velocity } => table([
                ("kind", str_value("constant_velocity")),
                ("velocity", Some(pair(*velocity))),
            ]),
            MotionSpec::Waypoints { times, points: p } => table([
                ("kind", str_value("waypoints")),
                (
                    "times",
                    Some(toml::Value::Array(times.iter().map(|t| fv(*t)).collect())),
                ),
                ("points", Some(points(p))),
            ]),
            MotionSpec::Circular {
                center,
                radius,
                angular_velocity,
                phase,
            } => table([
                ("kind", str_value("circular")),
                ("center", Some(pair(*center))),
                ("radius", Some(fv(*radius))),
                ("angular_velocity", Some(fv(*angular_velocity))),
                ("phase", phase.map(fv)),
            ]),
        };
        toml::Value::Table(t)
    }
}

impl ObstacleSpec {
    fn toml_value(&self) -> toml::Value {
        let t = match self {
            ObstacleSpec::Disk(d) => table([
                ("shape", str_value("disk")),
                ("name", d.name.as_deref().and_then(str_value)),
                ("center", Some(pair(d.center))),
                ("radius", Some(fv(d.radius))),
                ("motion", d.motion.as_ref().map(MotionSpec::toml_value)),
            ]),
            ObstacleSpec::Box(b) => table([
                ("shape", str_value("box")),
                ("name", b.name.as_deref().and_then(str_value)),
                ("center", Some(pair(b.center))),
                ("half_extents", Some(pair(b.half_extents))),
                ("angle", b.angle.map(fv)),
                ("motion", b.motion.as_ref().map(MotionSpec::toml_value)),
            ]),
            ObstacleSpec::Polygon(p) => table([
                ("shape", str_value("polygon")),
                ("name", p.name.as_deref().and_then(str_value)),
                ("center", p.center.map(pair)),
                ("vertices", Some(points(&p.vertices))),
                ("motion", p.motion.as_ref().map(MotionSpec::toml_value)),
            ]),
        };
        toml::Value::Table(t)
    }
}

impl ArmSpec {
    fn toml_value(&self) -> toml::Value {
        let pj = |v: Option<PerJoint>| v.map(|p| pair(p.0));
        let t = match self {
            ArmSpec::Paper(p) => table([
                ("preset", str_value("paper")),
                ("lengths", p.lengths.map(pair)),
                ("radius", p.radius.map(fv)),
                ("friction", pj(p.friction)),
                ("gravity", p.gravity.map(fv)),
                ("torque_limits", pj(p.torque_limits)),
            ]),
            ArmSpec::Physical(p) => table([
                ("preset", str_value("physical")),
                ("masses", Some(pair(p.masses))),
                ("lengths", Some(pair(p.lengths))),
                ("com", Some(pair(p.com))),
                ("inertias", Some(pair(p.inertias))),
                ("rotor_inertias", p.rotor_inertias.map(pair)),
                ("friction", pj(p.friction)),
                ("gravity", p.gravity.map(fv)),
                ("radius", p.radius.map(fv)),
                ("torque_limits", pj(p.torque_limits)),
            ]),
        };
        toml::Value::Table(t)
    }
}

impl ControllerSpec {
    fn toml_value(&self) -> toml::Value {
        let pj = |v: Option<PerJoint>| v.map(|p| pair(p.0));
        let t = match self {
            ControllerSpec::Fuzzy(f) => table([
                ("kind", str_value("fuzzy")),
                ("E", pj(f.e_range)),
                ("K", pj(f.torque_gain)),
                ("Dm", pj(f.d_mid)),
                ("Df", pj(f.d_far)),
                ("d_a", pj(f.d_a)),
                ("kd", pj(f.kd)),
                ("kp", pj(f.kp)),
            ]),
            ControllerSpec::PdGravity(p) => table([
                ("kind", str_value("pd_gravity")),
                ("kp", pj(p.kp)),
                ("kd", pj(p.kd)),
            ]),
            ControllerSpec::Khatib(k) => table([
                ("kind", str_value("khatib")),
                ("kp", pj(k.kp)),
                ("kd", pj(k.kd)),
                ("eta", k.eta.map(fv)),
                ("rho0", k.rho0.map(fv)),
                ("rho_min", k.rho_min.map(fv)),
            ]),
            ControllerSpec::Harmonic(h) => table([
                ("kind", str_value("harmonic")),
                ("kd", pj(h.kd)),
                ("sink_strength", h.sink_strength.map(fv)),
                ("eps", h.eps.map(fv)),
                ("grid", h.grid.map(|g| toml::Value::Integer(g as i64))),
                ("contour_level", h.contour_level.map(fv)),
                ("simplify_tol", h.simplify_tol.map(fv)),
                ("max_panel_len", h.max_panel_len.map(fv)),
                (
                    "domain",
                    h.domain.map(|d| {
                        toml::Value::Table(table([
                            ("lo", Some(pair(d.lo))),
                            ("hi", Some(pair(d.hi))),
                        ]))
                    }),
                ),
            ]),
        };
        toml::Value::Table(t)
    }
}

impl SimSpec {
    fn toml_value(&self) -> toml::Value {
        let b = |v: Option<bool>| v.map(toml::Value::Boolean);
        toml::Value::Table(table([
            ("duration", self.duration.map(fv)),
            ("control_rate", self.control_rate.map(fv)),
            (
                "substeps",
                self.substeps.map(|n| toml::Value::Integer(n.into())),
            ),
            (
                "integrator",
                self.integrator.map(|i| {
                    toml::Value::String(
                        match i {
                            Scheme::Rk4 => "rk4",
                            Scheme::SemiImplicitEuler => "semi_implicit_euler",
                        }
                        .to_owned(),
                    )
                }),
            ),
            ("goal_tolerance", self.goal_tolerance.map(fv)),
            ("settle_speed", self.settle_speed.map(fv)),
            ("settle_time", self.settle_time.map(fv)),
            ("stall_speed", self.stall_speed.map(fv)),
            ("stall_time", self.stall_time.map(fv)),
            ("sensing_range", self.sensing_range.map(fv)),
            ("near_distance", self.near_distance.map(fv)),
            ("stop_on_settle", b(self.stop_on_settle)),
            ("stop_on_stall", b(self.stop_on_stall)),
            ("stop_on_collision", b(self.stop_on_collision)),
            ("detect_self_collision", b(self.detect_self_collision)),
            (
                "self_collision_exclusion",
                self.self_collision_exclusion.map(fv),
            ),
            ("record", b(self.record)),
            ("replan_period", self.replan_period.map(fv)),
        ]))
    }
}

impl LimitsSpec {
    fn toml_value(&self) -> toml::Value {
        toml::Value::Table(table([
            (
                "q2",
                self.q2.map(|l| {
                    toml::Value::Table(table([
                        ("min", Some(fv(l.min))),
                        ("max", Some(fv(l.max))),
                        (
                            "stop",
                            l.stop.and_then(|s| {
                                str_value(match s {
                                    StopKind::SpringDamper => "spring_damper",
                                    StopKind::Inelastic => "inelastic",
                                })
                            }),
                        ),
                        ("stiffness", l.stiffness.map(fv)),
                        ("damping", l.damping.map(fv)),
                    ]))
                }),
            ),
            (
                "torque_rate_limit",
                self.torque_rate_limit.map(|p| pair(p.0)),
            ),
            (
                "torque_filter_time_constant",
                self.torque_filter_time_constant.map(fv),
            ),
        ]))
    }
}

impl Scenario {
    /// The scenario as a TOML value, the inverse of [`Scenario::from_value`]: unset
    /// optional keys are left out (so defaults stay defaults), every number is written as
    /// a float except `substeps` and `grid`, and `from_value(&s.to_value())` gives `s`
    /// back. Not validated.
    pub fn to_value(&self) -> toml::Value {
        let mut t = table([
            ("name", str_value(&self.name)),
            ("description", str_value(&self.description)),
            ("arm", Some(self.arm.toml_value())),
            ("controller", Some(self.controller.toml_value())),
            (
                "start",
                Some(toml::Value::Table(table([
                    ("q", Some(pair(self.start.q))),
                    ("qdot", self.start.qdot.map(pair)),
                ]))),
            ),
            (
                "goal",
                Some(toml::Value::Table(table([("q", Some(pair(self.goal.q)))]))),
            ),
            ("sim", non_empty(self.sim.toml_value())),
            ("limits", non_empty(self.limits.toml_value())),
        ]);
        if !self.obstacles.is_empty() {
            t.insert(
                "obstacles".to_owned(),
                toml::Value::Array(
                    self.obstacles
                        .iter()
                        .map(ObstacleSpec::toml_value)
                        .collect(),
                ),
            );
        }
        toml::Value::Table(t)
    }

    /// The scenario as TOML text ([`Scenario::to_value`], written by the `toml` crate:
    /// tables as `[section]`, obstacles as `[[obstacles]]`; comments are not kept).
    pub fn to_toml_string(&self) -> String {
        let toml::Value::Table(t) = self.to_value() else {
            unreachable!("to_value returns a table")
        };
        // Strings, numbers (inf and nan included), booleans, arrays and tables: always
        // representable in TOML.
        toml::to_string(&t).expect("a table of plain values serializes")
    }
}
