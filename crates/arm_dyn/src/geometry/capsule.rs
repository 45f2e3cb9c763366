//! [`LinkCapsule`]: a link as the points within a radius of a segment (its axis).

use crate::error::{finite, non_negative, ArmError};
use crate::model::state::Point;

/// A link as a capsule: the points within `radius` of the segment `a`-`b`.
/// Base frame, metres. `a == b` is allowed (a disk; `radius == 0` and `a == b` is a point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkCapsule {
    /// First end of the axis (for an arm link: the joint end), m.
    pub a: Point,
    /// Second end of the axis, m.
    pub b: Point,
    /// Radius (m), finite and >= 0.
    pub radius: f64,
}

impl LinkCapsule {
    /// A capsule, unchecked (a per-tick constructor: the arm validates its radius once).
    /// `radius` must be finite and >= 0 and the points finite; checked in debug builds.
    #[inline]
    pub fn new(a: Point, b: Point, radius: f64) -> Self {
        debug_assert!(
            radius >= 0.0 && radius.is_finite(),
            "capsule radius {radius}"
        );
        Self { a, b, radius }
    }

    /// A validated capsule. Errors: `NonFinite` naming `"capsule.a"` / `"capsule.b"`,
    /// `Negative`/`NonFinite` naming `"capsule.radius"`.
    pub fn try_new(a: Point, b: Point, radius: f64) -> Result<Self, ArmError> {
        for &c in a.coords.iter() {
            finite("capsule.a", c)?;
        }
        for &c in b.coords.iter() {
            finite("capsule.b", c)?;
        }
        non_negative("capsule.radius", radius)?;
        Ok(Self { a, b, radius })
    }

    /// The capsule of a link segment `(a, b)`, unchecked like [`LinkCapsule::new`].
    #[inline]
    pub fn from_segment(segment: &(Point, Point), radius: f64) -> Self {
        Self::new(segment.0, segment.1, radius)
    }

    /// A single point (a capsule of zero length and radius), e.g. the end effector.
    #[inline]
    pub fn point(p: Point) -> Self {
        Self {
            a: p,
            b: p,
            radius: 0.0,
        }
    }
}
