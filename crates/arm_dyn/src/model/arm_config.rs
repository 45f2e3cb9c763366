//! Which arm a scenario uses, as plain data: the `[arm]` table of a scenario file.
//!
//! The description ([`ArmConfig`]) is apart from the validated plant it builds
//! ([`TwoLinkArm`], its dynamic coefficients precomputed), as Pinocchio keeps its model
//! apart from its data. Every field has its default here, so a file, a Python dict and a
//! Rust literal mean the same thing:
//!
//! * `preset = "paper"` (default): [`TwoLinkArm::paper`] with optional overrides of the
//!   link lengths (geometry only), capsule radius, viscous friction, gravity and torque
//!   limits.
//! * `preset = "physical"`: [`TwoLinkArm::from_physical`] from masses, lengths, COM
//!   offsets, inertias (required), rotor inertias, friction, gravity (optional), plus the
//!   capsule radius and torque limits.
//! * `preset = "coefficients"`: [`TwoLinkArm::from_coefficients`] from `a1 .. b2` and the
//!   link lengths (required), plus radius, friction, gravity and torque limits: any
//!   [`TwoLinkArm`] exactly ([`ArmConfig::of`]).

use serde::{Deserialize, Serialize};

use crate::error::ArmError;
use crate::model::arm::{
    Coefficients, PhysicalParams, TwoLinkArm, DEFAULT_RADIUS, PAPER_GRAVITY, PAPER_L1, PAPER_L2,
};
use crate::model::per_joint::{per_joint, per_joint_opt};

/// The `[arm]` table (module docs). Tag key `preset`, default `"paper"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ArmConfig {
    /// The paper's arm with overrides.
    Paper(PaperArm),
    /// An arm from physical parameters.
    Physical(PhysicalArm),
    /// An arm from its dynamic coefficients.
    Coefficients(CoefficientsArm),
}

impl Default for ArmConfig {
    fn default() -> Self {
        ArmConfig::Paper(PaperArm::default())
    }
}

/// The paper's arm ([`TwoLinkArm::paper`]); every field defaults to the paper's value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PaperArm {
    /// Link lengths `[l1, l2]` (m), geometry only (`[1.01 / 1.13, 0.9]`).
    pub lengths: [f64; 2],
    /// Capsule radius of both links (m) (0.05).
    pub radius: f64,
    /// Viscous friction `F_d` (N m s) (`[0, 0]`).
    #[serde(deserialize_with = "per_joint")]
    pub friction: [f64; 2],
    /// Gravity (m/s^2, along -y) (9.81).
    pub gravity: f64,
    /// Symmetric torque limits (N m) (none).
    #[serde(deserialize_with = "per_joint_opt")]
    pub torque_limits: Option<[f64; 2]>,
}

impl Default for PaperArm {
    fn default() -> Self {
        Self {
            lengths: [PAPER_L1, PAPER_L2],
            radius: DEFAULT_RADIUS,
            friction: [0.0; 2],
            gravity: PAPER_GRAVITY,
            torque_limits: None,
        }
    }
}

/// An arm from physical parameters ([`TwoLinkArm::from_physical`]). In a file the keys of
/// `params` sit directly in `[arm]` beside `radius` and `torque_limits`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalArm {
    /// Masses, lengths, COM offsets, inertias, rotor inertias, friction, gravity.
    pub params: PhysicalParams,
    /// Capsule radius of both links (m) (0.05).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Symmetric torque limits (N m) (none).
    #[serde(default, deserialize_with = "per_joint_opt")]
    pub torque_limits: Option<[f64; 2]>,
}

fn default_radius() -> f64 {
    DEFAULT_RADIUS
}

fn default_gravity() -> f64 {
    PAPER_GRAVITY
}

/// An arm from its coefficients ([`TwoLinkArm::from_coefficients`]). In a file the keys of
/// `coefficients` (`a1`, `a2`, `a3`, `a4`, `b1`, `b2`) sit directly in `[arm]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoefficientsArm {
    /// `a1 .. b2` (kg m^2, kg m), [`Coefficients`].
    pub coefficients: Coefficients,
    /// Link lengths `[l1, l2]` (m).
    pub lengths: [f64; 2],
    /// Capsule radius of both links (m) (0.05).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Viscous friction `F_d` (N m s) (`[0, 0]`).
    #[serde(default, deserialize_with = "per_joint")]
    pub friction: [f64; 2],
    /// Gravity (m/s^2, along -y) (9.81).
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    /// Symmetric torque limits (N m) (none).
    #[serde(default, deserialize_with = "per_joint_opt")]
    pub torque_limits: Option<[f64; 2]>,
}

impl ArmConfig {
    /// The validated plant. Errors name the field (`radius`, `lengths[1]`,
    /// `torque_limits[0]`, `masses[0]`, ...), or [`ArmError::Singular`] for a mass matrix
    /// that is not positive definite.
    pub fn build(&self) -> Result<TwoLinkArm, ArmError> {
        let (arm, radius, torque_limits) = match self {
            ArmConfig::Paper(p) => (
                TwoLinkArm::paper()
                    .with_lengths(p.lengths)?
                    .with_friction(p.friction)?
                    .with_gravity(p.gravity)?,
                p.radius,
                p.torque_limits,
            ),
            ArmConfig::Physical(p) => (
                TwoLinkArm::from_physical(p.params)?,
                p.radius,
                p.torque_limits,
            ),
            ArmConfig::Coefficients(p) => (
                TwoLinkArm::from_coefficients(p.coefficients, p.lengths)?
                    .with_friction(p.friction)?
                    .with_gravity(p.gravity)?,
                p.radius,
                p.torque_limits,
            ),
        };
        let arm = arm.with_radius(radius)?;
        match torque_limits {
            Some(t) => arm.with_torque_limits(t),
            None => Ok(arm),
        }
    }

    /// The description of a built arm that builds it back exactly (`ArmConfig::of(&a)
    /// .build() == Ok(a)`): the `paper` preset when its coefficients are the paper's
    /// (lengths, radius, friction, gravity and torque limits are then plain settings),
    /// else `coefficients`. A `physical` description is not recovered (the masses are
    /// folded into the coefficients), but builds the same plant.
    pub fn of(arm: &TwoLinkArm) -> Self {
        let c = arm.coefficients();
        if c == Coefficients::PAPER {
            ArmConfig::Paper(PaperArm {
                lengths: arm.lengths(),
                radius: arm.radius(),
                friction: arm.friction_coefficients(),
                gravity: arm.gravity_acceleration(),
                torque_limits: arm.torque_limits(),
            })
        } else {
            ArmConfig::Coefficients(CoefficientsArm {
                coefficients: c,
                lengths: arm.lengths(),
                radius: arm.radius(),
                friction: arm.friction_coefficients(),
                gravity: arm.gravity_acceleration(),
                torque_limits: arm.torque_limits(),
            })
        }
    }

    /// The same preset with every optional field at its default, for leaving defaults out
    /// of saved files. A physical arm's required parameters are NaN here, which equals
    /// nothing, so a writer comparing against this never drops them.
    pub fn defaults_of_preset(&self) -> Self {
        match self {
            ArmConfig::Paper(_) => ArmConfig::Paper(PaperArm::default()),
            ArmConfig::Physical(_) => ArmConfig::Physical(PhysicalArm {
                params: PhysicalParams {
                    masses: [f64::NAN; 2],
                    lengths: [f64::NAN; 2],
                    com: [f64::NAN; 2],
                    inertias: [f64::NAN; 2],
                    rotor_inertias: [0.0; 2],
                    friction: [0.0; 2],
                    gravity: PAPER_GRAVITY,
                },
                radius: DEFAULT_RADIUS,
                torque_limits: None,
            }),
            ArmConfig::Coefficients(_) => ArmConfig::Coefficients(CoefficientsArm {
                coefficients: Coefficients {
                    a1: f64::NAN,
                    a2: f64::NAN,
                    a3: f64::NAN,
                    a4: f64::NAN,
                    b1: f64::NAN,
                    b2: f64::NAN,
                },
                lengths: [f64::NAN; 2],
                radius: DEFAULT_RADIUS,
                friction: [0.0; 2],
                gravity: PAPER_GRAVITY,
                torque_limits: None,
            }),
        }
    }
}
