//! The reference implementation of [`crate::geometry::distance::capsule_obstacle`]: every
//! shape through parry's `Capsule`, the reference the closed forms and the polygon path
//! are tested against.

use parry2d_f64::math::Isometry;
use parry2d_f64::query::{self, ClosestPoints};
use parry2d_f64::shape::{Capsule, Shape};

use crate::geometry::capsule::LinkCapsule;
use crate::geometry::obstacle::Obstacle;
use crate::geometry::separation::Separation;

/// The reference implementation: the same quantities as
/// [`capsule_obstacle`](crate::geometry::distance::capsule_obstacle), all
/// through parry (`Capsule` vs `Ball` / `Cuboid` / `ConvexPolygon`): `distance`, then
/// `closest_points` when separated, `contact` (EPA) when overlapping. `None` when parry
/// fails (reports a shape pair unsupported, or its GJK/EPA gives up). For tests and
/// benchmarks; slower than `capsule_obstacle` and, on the capsule's round ends,
/// accurate to GJK's relative tolerance (about 5e-8) only.
pub fn capsule_obstacle_parry(
    capsule: &LinkCapsule,
    obstacle: &Obstacle,
    t: f64,
) -> Option<Separation> {
    obstacle
        .collider()
        .with_parry(obstacle.position_at(t), |shape, pose| {
            separation_parry(capsule, shape, pose)
        })
}

/// [`capsule_obstacle_parry`] for a posed parry shape.
fn separation_parry(
    capsule: &LinkCapsule,
    shape: &dyn Shape,
    pose: &Isometry<f64>,
) -> Option<Separation> {
    let cap = Capsule::new(capsule.a, capsule.b, capsule.radius);
    let id = Isometry::identity();
    let r = capsule.radius;
    let gap = query::distance(&id, &cap, pose, shape).ok()?;
    if gap > 0.0 {
        match query::closest_points(&id, &cap, pose, shape, f64::INFINITY).ok()? {
            ClosestPoints::WithinMargin(p1, p2) => {
                let normal = (p2 - p1).try_normalize(0.0)?;
                Some(Separation {
                    distance: gap,
                    penetration: 0.0,
                    point_on_link: p1 - normal * r,
                    point_on_obstacle: p2,
                    normal,
                })
            }
            ClosestPoints::Intersecting | ClosestPoints::Disjoint => None,
        }
    } else {
        let c = query::contact(&id, &cap, pose, shape, 0.0).ok()??;
        Some(Separation {
            distance: 0.0,
            penetration: (-c.dist).max(0.0),
            point_on_link: c.point1 - c.normal1.into_inner() * r,
            point_on_obstacle: c.point2,
            normal: c.normal1.into_inner(),
        })
    }
}
