//! [`Separation`]: how far a link capsule is from an obstacle, and where.
//!
//! For a convex obstacle `O` and the capsule's axis `S` (the segment `a`-`b`), let
//! `delta` be the signed distance between `S` and `O`: their Euclidean distance when
//! disjoint, minus the depth of the minimum translation separating them when they
//! intersect. The capsule's signed distance to `O` is then exactly `delta - radius` (the
//! capsule is `S` grown by `radius`), and a [`Separation`] splits it into a gap
//! (`distance >= 0`) and a depth (`penetration >= 0`). Every query of
//! [`crate::geometry::distance`] computes `delta` and its witnesses and ends in
//! `finish`.

use crate::model::state::{Point, Vec2};

/// How far a link capsule is from an obstacle, and where.
///
/// With `s = delta - radius` the capsule's signed distance (module docs):
/// `distance = max(s, 0)` and `penetration = max(-s, 0)`, so at most one is non-zero
/// and both are zero when touching.
///
/// * Separated or shallow overlap (the axis is outside the obstacle): `point_on_link` and
///   `point_on_obstacle` are the closest points of the axis and of the obstacle,
///   `normal = (point_on_obstacle - point_on_link) / |...|`, and
///   `|point_on_obstacle - point_on_link| = delta`.
/// * Axis inside the obstacle: `normal` is the direction of the minimum translation
///   (moving the link by `-penetration * normal` makes it touch),
///   `point_on_obstacle` is the obstacle's extreme boundary point against `normal`,
///   `point_on_link` a point of the axis (boxes and polygons: an extreme point along
///   `normal`, for boxes the middle of the contact when several tie; disks: the axis
///   point nearest the centre, and when the centre is on the axis the normal is the
///   axis' left normal), and
///   `(point_on_link + radius normal - point_on_obstacle) . normal = penetration`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Separation {
    /// Gap (m) between the capsule's surface and the obstacle, >= 0; 0 when touching or
    /// overlapping.
    pub distance: f64,
    /// Penetration depth (m) when overlapping, >= 0; else 0.
    pub penetration: f64,
    /// Closest point on the link's axis, the segment `a`-`b` (m, base frame).
    pub point_on_link: Point,
    /// Closest point on the obstacle's boundary (m, base frame).
    pub point_on_obstacle: Point,
    /// Unit vector from the link toward the obstacle (base frame).
    pub normal: Vec2,
}

impl Separation {
    /// Signed distance (m): `distance - penetration` (< 0 when overlapping).
    #[inline]
    pub fn signed_distance(&self) -> f64 {
        self.distance - self.penetration
    }

    /// True when the capsule and the obstacle overlap (`penetration > 0`).
    #[inline]
    pub fn is_overlapping(&self) -> bool {
        self.penetration > 0.0
    }
}

/// Builds a [`Separation`] from the axis' signed distance `delta` (see module docs).
#[inline(always)]
pub(crate) fn finish(
    radius: f64,
    delta: f64,
    point_on_link: Point,
    point_on_obstacle: Point,
    normal: Vec2,
) -> Separation {
    let s = delta - radius;
    // `0.0 - s` rather than `-s`: touching gives +0.0, never -0.0.
    // Two selects of one comparison, not a select of pairs (which compiles to mask
    // shuffles); the same values.
    let outside = s > 0.0;
    let distance = if outside { s } else { 0.0 };
    let penetration = if outside { 0.0 } else { 0.0 - s };
    Separation {
        distance,
        penetration,
        point_on_link,
        point_on_obstacle,
        normal,
    }
}
