//! Capsule against a convex polygon, through parry2d-f64 (`contact` between a `Segment`
//! and a `ConvexPolygon`; GJK, and EPA when they intersect): about 0.2 us separated,
//! 1 us overlapping.

use parry2d_f64::math::Isometry;
use parry2d_f64::query::{self, PointQuery};
use parry2d_f64::shape::{ConvexPolygon, Segment};

use crate::geometry::capsule::LinkCapsule;
use crate::geometry::separation::{finish, Separation};
use crate::model::state::{Point, Vec2};

/// Closest point of the segment `a`-`b` to `q`: `a + lambda (b - a)`,
/// `lambda = clamp((q - a).(b - a) / |b - a|^2, 0, 1)` (0 for a degenerate segment).
/// Returns the point and `lambda`; `lambda == 0` gives exactly `a`.
#[inline(always)]
fn closest_on_segment(a: Point, b: Point, q: Point) -> (Point, f64) {
    let d = b - a;
    let dd = d.norm_squared();
    let lambda = if dd > 0.0 {
        ((q - a).dot(&d) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * lambda, lambda)
}

/// Convex polygon with its reference point at `c`, through parry: one `contact` query
/// between the axis (`Segment`) and the polygon with an infinite prediction distance
/// gives the axis' signed distance, the witnesses and the normal. The point on the link
/// is snapped onto the axis; when separated the normal is recomputed as
/// `(o - p)/|o - p|` so that it agrees exactly with the closest points.
pub(crate) fn capsule_polygon(
    capsule: &LinkCapsule,
    polygon: &ConvexPolygon,
    c: Point,
) -> Separation {
    let seg = Segment::new(capsule.a, capsule.b);
    let pose = Isometry::translation(c.x, c.y);
    let id = Isometry::identity();
    if let Ok(Some(ct)) = query::contact(&id, &seg, &pose, polygon, f64::INFINITY) {
        let (p, _) = closest_on_segment(capsule.a, capsule.b, ct.point1);
        let o = ct.point2;
        let normal1 = ct.normal1.into_inner();
        let normal = if ct.dist > 0.0 {
            (o - p).try_normalize(0.0).unwrap_or(normal1)
        } else {
            normal1
        };
        return finish(capsule.radius, ct.dist, p, o, normal);
    }
    polygon_fallback(capsule, polygon, &pose)
}

/// Used only if parry's GJK/EPA gives up, which happens when the axis just touches the
/// polygon: reports contact (`delta = 0`) at the closest pair among the endpoints
/// projected on the boundary and the vertices projected on the axis.
#[cold]
fn polygon_fallback(
    capsule: &LinkCapsule,
    polygon: &ConvexPolygon,
    pose: &Isometry<f64>,
) -> Separation {
    let mut best = (f64::INFINITY, capsule.a, capsule.a);
    for end in [capsule.a, capsule.b] {
        let o = polygon.project_point(pose, &end, false).point;
        let dist2 = (o - end).norm_squared();
        if dist2 < best.0 {
            best = (dist2, end, o);
        }
    }
    for v in polygon.points() {
        let o = pose * v;
        let (p, _) = closest_on_segment(capsule.a, capsule.b, o);
        let dist2 = (o - p).norm_squared();
        if dist2 < best.0 {
            best = (dist2, p, o);
        }
    }
    let (_, p, o) = best;
    let centroid = polygon
        .points()
        .iter()
        .fold(Vec2::zeros(), |s, v| s + v.coords)
        / polygon.points().len() as f64;
    let normal = (o - p)
        .try_normalize(0.0)
        .or_else(|| (pose * Point::from(centroid) - p).try_normalize(0.0))
        .unwrap_or_else(Vec2::x);
    finish(capsule.radius, 0.0, p, o, normal)
}
