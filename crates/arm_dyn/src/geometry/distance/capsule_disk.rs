//! Capsule against a disk, closed form: one point-segment distance (about 9 ns).

use crate::geometry::distance::prepared::Prepared;
use crate::geometry::separation::{finish, Separation};
use crate::model::state::{Point, Vec2};

/// The left unit normal `rot90(b - a) / |b - a|` of the axis, or +x for a point.
#[inline]
fn axis_left_normal(a: Point, b: Point) -> Vec2 {
    let d = b - a;
    Vec2::new(-d.y, d.x)
        .try_normalize(0.0)
        .unwrap_or_else(Vec2::x)
}

/// Disk of radius `radius_o` centred at `q`: with `p` the point of the axis closest to
/// `q`, `delta = |q - p| - radius_o`, `normal = (q - p) / |q - p|`,
/// `point_on_obstacle = q - radius_o normal`. When `q` lies on the axis the normal is
/// the axis' left normal (+x for a point capsule): a deterministic choice.
#[inline(always)]
pub(crate) fn capsule_disk(prep: &Prepared, q: Point, radius_o: f64) -> Separation {
    let p = prep.closest(q);
    let v = q - p;
    let len = v.norm();
    let normal = if len > 0.0 {
        v / len
    } else {
        axis_left_normal(prep.cap.a, prep.cap.b)
    };
    finish(
        prep.cap.radius,
        len - radius_o,
        p,
        q - normal * radius_o,
        normal,
    )
}
