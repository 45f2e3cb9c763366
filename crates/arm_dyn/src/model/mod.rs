//! The plant model: the two-link arm's parameters, its kinematics and dynamics, and the
//! mechanical stop of the elbow. Everything here is a function of the joint state alone;
//! nothing knows about obstacles or controllers.
//!
//! * [`state`]: `Vec2`, `Mat2`, `Point`, [`state::ArmState`].
//! * [`arm`]: [`arm::TwoLinkArm`] (the paper's preset and the physical constructor).
//! * [`trig`]: the sines and cosines of one configuration, shared within a tick.
//! * [`kinematics`]: elbow, tip, link segments, Jacobians.
//! * [`dynamics`]: M, C, G, friction, inverse and forward dynamics (eqs. 1-3).
//! * [`joint_limit`]: the optional q2 stop.
//! * [`arm_config`]: the `[arm]` table of a scenario, from which a `TwoLinkArm` is built.
//! * [`per_joint`]: reading `[joint 1, joint 2]` or one number for both.

pub mod arm;
pub mod arm_config;
pub mod dynamics;
pub mod joint_limit;
pub mod kinematics;
pub mod per_joint;
pub mod state;
pub mod trig;
