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

use serde::{Deserialize, Serialize};

use crate::error::ArmError;
use crate::model::arm::{
    PhysicalParams, TwoLinkArm, DEFAULT_RADIUS, PAPER_GRAVITY, PAPER_L1, PAPER_L2,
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
        };
        let arm = arm.with_radius(radius)?;
        match torque_limits {
            Some(t) => arm.with_torque_limits(t),
            None => Ok(arm),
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
        }
    }
}
