//! Distance, closest points and penetration between a link capsule and an obstacle:
//! the [`Separation`] of a [`LinkCapsule`] from an [`Obstacle`], and the cheaper
//! quantities [`crate::geometry::proximity::sense`] asks for first.
//!
//! This file is the dispatch on the kind of the obstacle's precomputed collider
//! (`geometry/collider.rs`); each
//! closed-form or parry pair query is its own file, in the manner of parry's
//! `query/distance/distance_*_*.rs`:
//!
//! * `prepared.rs`: `Prepared`, the per-capsule constants shared by every obstacle.
//! * `capsule_disk.rs`: closed form, point-segment distance (about 9 ns).
//! * `capsule_box.rs`: closed form in the box frame, separating axes (about 21 ns).
//! * `capsule_polygon.rs`: parry2d-f64 (`contact` between a `Segment` and a
//!   `ConvexPolygon`; GJK, and EPA when they intersect), about 0.2 us separated, 1 us
//!   overlapping.
//! * `capsule_polygon_closed.rs`: [`capsule_polygon_closed`], separating axes and
//!   vertex-edge distances: the polygon path without `std`, and an independent check of
//!   the parry path with it.
//! * `parry_reference.rs`: [`capsule_obstacle_parry`], every shape through parry's
//!   `Capsule`, the reference the fast paths are tested against.
//!
//! Costs: minimum times on the development machine (AMD EPYC, 2 cores), one call of
//! [`capsule_obstacle`] including its per-capsule set-up.
//!
//! Every parry call of the crate lives in `capsule_polygon.rs` and `parry_reference.rs`
//! (the parry shapes are built by `geometry/collider.rs`), so moving to another
//! parry touches only those files. parry2d-f64 0.25 is built on the same nalgebra as the
//! crate: its `Point2`, `Vector2`, `Isometry2` are [`Point`], `Vec2` and nalgebra's
//! `Isometry2<f64>`.
//!
//! No query allocates.

mod capsule_box;
mod capsule_disk;
#[cfg(feature = "std")]
mod capsule_polygon;
mod capsule_polygon_closed;
#[cfg(feature = "std")]
mod parry_reference;
mod prepared;
#[cfg(test)]
mod tests;

pub use capsule_polygon_closed::capsule_polygon_closed;
#[cfg(feature = "std")]
pub use parry_reference::capsule_obstacle_parry;
pub(crate) use prepared::Prepared;

use crate::geometry::capsule::LinkCapsule;
use crate::geometry::collider::Kind;
use crate::geometry::distance::capsule_box::capsule_box;
use crate::geometry::distance::capsule_disk::capsule_disk;
#[cfg(feature = "std")]
use crate::geometry::distance::capsule_polygon::capsule_polygon;
#[cfg(not(feature = "std"))]
use crate::geometry::distance::capsule_polygon_closed::capsule_polygon_closed as capsule_polygon;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::separation::Separation;
use crate::model::state::{Point, Vec2};

/// Separation of `capsule` from `obstacle` at time `t` (s): the obstacle is posed with
/// [`Obstacle::position_at`]. See [`capsule_obstacle_at`].
#[inline]
pub fn capsule_obstacle(capsule: &LinkCapsule, obstacle: &Obstacle, t: f64) -> Separation {
    capsule_obstacle_at(capsule, obstacle, obstacle.position_at(t))
}

/// Separation of `capsule` from `obstacle` with the obstacle's reference point at
/// `position` (m, base frame) and its own fixed orientation. Closed form for disks and
/// boxes, parry for polygons (module docs). No allocation.
#[inline]
pub fn capsule_obstacle_at(
    capsule: &LinkCapsule,
    obstacle: &Obstacle,
    position: Point,
) -> Separation {
    separation_prepared(&Prepared::new(capsule), obstacle, position)
}

/// [`capsule_obstacle_at`] for a prepared capsule.
#[inline(always)]
pub(crate) fn separation_prepared(
    prep: &Prepared,
    obstacle: &Obstacle,
    position: Point,
) -> Separation {
    match obstacle.collider().kind() {
        Kind::Disk { radius } => capsule_disk(prep, position, *radius),
        Kind::Box {
            half_extents,
            cos,
            sin,
            ..
        } => capsule_box(prep, position, *half_extents, *cos, *sin),
        #[cfg(feature = "std")]
        Kind::Polygon { polygon } => capsule_polygon(&prep.cap, polygon, position),
        #[cfg(not(feature = "std"))]
        Kind::Polygon { vertices } => capsule_polygon(&prep.cap, vertices, position),
    }
}

/// The separation of the capsule `prep` from `obstacle` posed at `position + sweep k /
/// samples`, `k = 0 ..= samples`, with the smallest signed distance (the first such pose;
/// `at_position` is the separation at `k = 0`): what taking [`separation_prepared`] at
/// every pose and keeping the first strictly nearer one gives, bit for bit. Disks' and
/// boxes' poses are ranked by their closed-form signed distance alone (inlined, so the
/// compiler drops the witnesses and the normal) and the whole separation is computed for
/// the winner only; polygons take parry's whole separation at every pose. Out of line:
/// only pairs with a moving obstacle take it.
#[inline(never)]
pub(crate) fn nearest_on_sweep(
    prep: &Prepared,
    obstacle: &Obstacle,
    position: Point,
    sweep: Vec2,
    samples: usize,
    at_position: Separation,
) -> Separation {
    let pose = |k: usize| position + sweep * (k as f64 / samples as f64);
    // The first pose after `k = 0` strictly nearer than every earlier one, by `signed`.
    let nearest = |signed: &dyn Fn(Point) -> f64| {
        let mut best = (at_position.signed_distance(), None);
        for k in 1..=samples {
            let at = pose(k);
            let s = signed(at);
            if s < best.0 {
                best = (s, Some(at));
            }
        }
        best.1
    };
    let winner = match obstacle.collider().kind() {
        Kind::Disk { radius } => nearest(&|at| capsule_disk(prep, at, *radius).signed_distance()),
        Kind::Box {
            half_extents,
            cos,
            sin,
            ..
        } => nearest(&|at| capsule_box(prep, at, *half_extents, *cos, *sin).signed_distance()),
        #[allow(unreachable_patterns)]
        _ => {
            let mut sep = at_position;
            for k in 1..=samples {
                let other = separation_prepared(prep, obstacle, pose(k));
                if other.signed_distance() < sep.signed_distance() {
                    sep = other;
                }
            }
            return sep;
        }
    };
    match winner {
        Some(at) => separation_prepared(prep, obstacle, at),
        None => at_position,
    }
}

/// What [`crate::geometry::proximity::sense`] needs first: the signed distance only for the closed
/// forms (inlined, so the compiler drops the witnesses and the normal), the whole
/// separation for parry's polygons (too costly to compute twice), or nothing when a
/// lower bound already exceeds the cutoff.
pub(crate) enum Quick {
    /// The signed distance (m).
    Signed(f64),
    /// The whole separation.
    Full(Separation),
    /// The signed distance exceeds the cutoff.
    Beyond,
}

/// See [`Quick`]. Polygons whose bounding disk is farther than `cutoff` from the capsule
/// (`|position - closest axis point| > cutoff + bounding radius + radius`, tested on
/// squares) are not computed. Disks and boxes always are: their closed forms cost less
/// than a mispredicted test would.
#[inline(always)]
pub(crate) fn quick(prep: &Prepared, obstacle: &Obstacle, position: Point, cutoff: f64) -> Quick {
    match obstacle.collider().kind() {
        Kind::Disk { radius } => {
            Quick::Signed(capsule_disk(prep, position, *radius).signed_distance())
        }
        Kind::Box {
            half_extents,
            cos,
            sin,
            ..
        } => {
            if beyond_cutoff(prep, obstacle, position, cutoff) {
                Quick::Beyond
            } else {
                Quick::Signed(
                    capsule_box(prep, position, *half_extents, *cos, *sin).signed_distance(),
                )
            }
        }
        #[cfg(feature = "std")]
        Kind::Polygon { polygon } => {
            if beyond_cutoff(prep, obstacle, position, cutoff) {
                Quick::Beyond
            } else {
                Quick::Full(capsule_polygon(&prep.cap, polygon, position))
            }
        }
        #[cfg(not(feature = "std"))]
        Kind::Polygon { vertices } => {
            if beyond_cutoff(prep, obstacle, position, cutoff) {
                Quick::Beyond
            } else {
                Quick::Full(capsule_polygon(&prep.cap, vertices, position))
            }
        }
    }
}

/// True when the bounding circle of `obstacle` (posed at `position`) proves its signed
/// distance to the capsule exceeds `cutoff` (strictly: an obstacle at exactly `cutoff` is
/// still evaluated, so ties keep their lower-index rule). One point-segment distance.
#[inline(always)]
fn beyond_cutoff(prep: &Prepared, obstacle: &Obstacle, position: Point, cutoff: f64) -> bool {
    let reach = cutoff + obstacle.bounding_radius() + prep.cap.radius;
    reach < 0.0 || (position - prep.closest(position)).norm_squared() > reach * reach
}

/// `|position - closest axis point| - bounding radius - capsule radius` (m): a lower
/// bound on the signed distance, exact for disks. One point-segment distance.
#[inline(always)]
pub(crate) fn lower_bound(prep: &Prepared, obstacle: &Obstacle, position: Point) -> f64 {
    (position - prep.closest(position)).norm() - obstacle.bounding_radius() - prep.cap.radius
}

/// Separation of the point `p` (m) from `obstacle` at time `t`: `distance` is the
/// point's clearance (0 inside), `penetration` its depth inside. Same as a capsule of
/// zero length and radius.
#[inline]
pub fn point_obstacle(p: Point, obstacle: &Obstacle, t: f64) -> Separation {
    capsule_obstacle(&LinkCapsule::point(p), obstacle, t)
}

/// A lower bound (m) on the signed distance between `capsule` and `obstacle` posed at
/// `position`: the distance from the reference point to the axis, minus the
/// bounding radius and the capsule radius. Costs one point-segment distance; exact for
/// disks.
#[inline]
pub fn signed_distance_lower_bound(
    capsule: &LinkCapsule,
    obstacle: &Obstacle,
    position: Point,
) -> f64 {
    lower_bound(&Prepared::new(capsule), obstacle, position)
}
