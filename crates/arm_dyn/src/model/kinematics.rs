//! Forward kinematics and Jacobians of the two-link arm.
//!
//! Frames (docs/design.md section 1): base at the origin, x right, y up; `q1` is the angle of
//! link 1 from the downward vertical, `q2` the angle of link 2 relative to link 1, both
//! counter-clockwise positive, rad. Positions in m, velocities in m/s.
//!
//! ```text
//! elbow = l1 (sin q1, -cos q1)
//! tip   = elbow + l2 (sin(q1 + q2), -cos(q1 + q2))
//! ```
//!
//! so `q = 0` hangs straight down, the tip at `(0, -(l1 + l2))`.
//!
//! Jacobians map joint velocities (rad/s) to workspace velocities (m/s),
//! `pdot = J(q) qdot`; their transposes map a workspace force (N) at the point to joint
//! torques (N m), `tau = J^T F` (Khatib's operational-space force at a closest point).
//! Column `i` is the velocity of the point per unit `qdot_i`: `z x (p - joint_i)` with
//! `z x (x, y) = (-y, x)`, for the joints that move the point, zero otherwise.
//!
//! Every function costs at most two `sin_cos` and allocates nothing.

use crate::elementary::sin_cos;
use crate::error::ArmError;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{Mat2, Point, Vec2};
use crate::model::trig::Trig;

/// One of the two links.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Link {
    /// Link 1, from the base (joint 1) to the elbow (joint 2); moved by `q1` only.
    First,
    /// Link 2, from the elbow to the tip; moved by `q1` and `q2`.
    Second,
}

impl serde::Serialize for Link {
    /// As its index, 0 or 1 (what tables and Python show).
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u64(self.index() as u64)
    }
}

impl Link {
    /// Both links, in order.
    pub const ALL: [Link; 2] = [Link::First, Link::Second];

    /// 0 for [`Link::First`], 1 for [`Link::Second`].
    #[inline]
    pub fn index(self) -> usize {
        match self {
            Link::First => 0,
            Link::Second => 1,
        }
    }
}

impl TryFrom<usize> for Link {
    type Error = ArmError;

    /// 0 -> [`Link::First`], 1 -> [`Link::Second`], else [`ArmError::OutOfRange`].
    fn try_from(index: usize) -> Result<Self, ArmError> {
        match index {
            0 => Ok(Link::First),
            1 => Ok(Link::Second),
            _ => Err(ArmError::OutOfRange {
                name: "link",
                value: index as f64,
                expected: "0 or 1",
            }),
        }
    }
}

impl TwoLinkArm {
    /// Elbow (joint 2) position `l1 (sin q1, -cos q1)` (m).
    #[inline]
    pub fn elbow(&self, q: Vec2) -> Point {
        let (s1, c1) = sin_cos(q.x);
        Point::new(self.lengths[0] * s1, -self.lengths[0] * c1)
    }

    /// Tip (end-effector) position `elbow + l2 (sin(q1+q2), -cos(q1+q2))` (m).
    #[inline]
    pub fn tip(&self, q: Vec2) -> Point {
        let t = Trig::new(q);
        let [l1, l2] = self.lengths;
        Point::new(l1 * t.s1 + l2 * t.s12, -l1 * t.c1 - l2 * t.c12)
    }

    /// The two link centre lines, `[(base, elbow), (elbow, tip)]` (m); the links are
    /// capsules of [`TwoLinkArm::radius`] around them.
    #[inline]
    pub fn link_segments(&self, q: Vec2) -> [(Point, Point); 2] {
        self.link_segments_at(&Trig::new(q))
    }

    /// [`TwoLinkArm::link_segments`] from precomputed sines and cosines of `q`
    /// (bit-identical to `link_segments(q)` for `trig = Trig::new(q)`): no trigonometry.
    #[inline]
    pub fn link_segments_at(&self, t: &Trig) -> [(Point, Point); 2] {
        let [l1, l2] = self.lengths;
        let elbow = Point::new(l1 * t.s1, -l1 * t.c1);
        let tip = Point::new(elbow.x + l2 * t.s12, elbow.y - l2 * t.c12);
        [(Point::origin(), elbow), (elbow, tip)]
    }

    /// The joint a link turns about (m): the base (origin) for [`Link::First`], the elbow
    /// for [`Link::Second`].
    #[inline]
    pub fn link_origin(&self, q: Vec2, link: Link) -> Point {
        match link {
            Link::First => Point::origin(),
            Link::Second => self.elbow(q),
        }
    }

    /// The point of `link` at distance `s` (m) from its joint along the link (`s` in
    /// `[0, l_k]` lies on the link; other values extrapolate the centre line).
    #[inline]
    pub fn point_on_link(&self, q: Vec2, link: Link, s: f64) -> Point {
        let t = Trig::new(q);
        match link {
            Link::First => Point::new(s * t.s1, -s * t.c1),
            Link::Second => {
                let l1 = self.lengths[0];
                Point::new(l1 * t.s1 + s * t.s12, -l1 * t.c1 - s * t.c12)
            }
        }
    }

    /// Jacobian `d p / d q` (m/rad) of the point of `link` at distance `s` (m) from its joint:
    ///
    /// ```text
    /// link 1: [[s cos q1, 0], [s sin q1, 0]]
    /// link 2: [[l1 cos q1 + s cos(q1+q2), s cos(q1+q2)],
    ///          [l1 sin q1 + s sin(q1+q2), s sin(q1+q2)]]
    /// ```
    ///
    /// `J^T F` is the joint torque (N m) equivalent to a force `F` (N) at that point.
    #[inline]
    pub fn point_jacobian(&self, q: Vec2, link: Link, s: f64) -> Mat2 {
        let t = Trig::new(q);
        match link {
            Link::First => Mat2::new(s * t.c1, 0.0, s * t.s1, 0.0),
            Link::Second => {
                let l1 = self.lengths[0];
                Mat2::new(
                    l1 * t.c1 + s * t.c12,
                    s * t.c12,
                    l1 * t.s1 + s * t.s12,
                    s * t.s12,
                )
            }
        }
    }

    /// Jacobian (m/rad) of the material point rigidly attached to `link` that is at `p` (m)
    /// now. `p` need not lie on the centre line (e.g. a closest point on the capsule
    /// surface): column `i` is `z x (p - joint_i)` for the joints moving `link`, zero for
    /// the others. Equals [`TwoLinkArm::point_jacobian`] for `p` on the centre line.
    #[inline]
    pub fn attached_point_jacobian(&self, q: Vec2, link: Link, p: Point) -> Mat2 {
        match link {
            Link::First => Mat2::new(-p.y, 0.0, p.x, 0.0),
            Link::Second => {
                let e = self.elbow(q);
                let (rx, ry) = (p.x - e.x, p.y - e.y);
                Mat2::new(-p.y, -ry, p.x, rx)
            }
        }
    }

    /// Tip Jacobian `d tip / d q` (m/rad), [`TwoLinkArm::point_jacobian`] of link 2 at
    /// `s = l2`. Singular when `sin q2 = 0` (`det J = l1 l2 sin q2`).
    #[inline]
    pub fn tip_jacobian(&self, q: Vec2) -> Mat2 {
        self.point_jacobian(q, Link::Second, self.lengths[1])
    }

    /// Tip velocity `J(q) qdot` (m/s).
    #[inline]
    pub fn tip_velocity(&self, q: Vec2, qdot: Vec2) -> Vec2 {
        self.tip_jacobian(q) * qdot
    }
}
