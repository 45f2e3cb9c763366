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

pub mod arm;
pub mod dynamics;
pub mod joint_limit;
pub mod kinematics;
pub mod state;
pub mod trig;
