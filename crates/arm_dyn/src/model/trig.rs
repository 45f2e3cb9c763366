//! The sines and cosines of one joint configuration, computed once and shared.
//!
//! Everything the arm model evaluates at a configuration `q` (kinematics, `M`, `C`, `G`)
//! needs `sin`/`cos` of `q1`, `q2` and `q1 + q2`. [`Trig::new`] computes them with two
//! `sin_cos` calls and the angle-addition formulas; the arm's `*_at` functions
//! ([`crate::model::arm::TwoLinkArm::link_segments_at`], [`crate::model::arm::TwoLinkArm::gravity_at`])
//! take a `Trig` so that one control tick pays for the trigonometry once: the segments
//! for sensing and the controller's `G(q)` share it through
//! [`crate::control::ControlInput::trig`]. The functions taking `q` build the same
//! `Trig` internally, so both routes give bit-identical results.
//!
//! A `Trig` depends on `q` only, not on the arm's parameters.

use crate::elementary::sin_cos;
use crate::model::state::Vec2;

/// `sin`/`cos` of `q1`, `q2` and `q1 + q2` (angles in rad, docs/design.md section 1). Build it
/// with [`Trig::new`]; the fields are public for reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trig {
    /// `sin q1`.
    pub s1: f64,
    /// `cos q1`.
    pub c1: f64,
    /// `sin q2`.
    pub s2: f64,
    /// `cos q2`.
    pub c2: f64,
    /// `sin(q1 + q2)`, the absolute angle of link 2 (from the downward vertical).
    pub s12: f64,
    /// `cos(q1 + q2)`.
    pub c12: f64,
}

impl Trig {
    /// Two `sin_cos` calls (`q1`, `q2`) and the addition formulas
    /// `sin(q1 + q2) = s1 c2 + c1 s2`, `cos(q1 + q2) = c1 c2 - s1 s2` (error a few ulp).
    /// About 15 to 25 ns. A non-finite `q` gives NaN entries.
    #[inline(always)]
    pub fn new(q: Vec2) -> Self {
        Self::from_sin_cos(sin_cos(q.x), sin_cos(q.y))
    }

    /// From `(sin q1, cos q1)` and `(sin q2, cos q2)` already at hand (a grid of joint
    /// angles reuses each joint's pair): the addition formulas of [`Trig::new`], bit for bit.
    #[inline(always)]
    pub fn from_sin_cos((s1, c1): (f64, f64), (s2, c2): (f64, f64)) -> Self {
        Self {
            s1,
            c1,
            s2,
            c2,
            s12: s1 * c2 + c1 * s2,
            c12: c1 * c2 - s1 * s2,
        }
    }
}
