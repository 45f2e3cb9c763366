//! Capsule against a convex polygon, closed form (no parry, no heap): the polygon path of
//! the `no_std` build, and with `std` a second, independent implementation that the tests
//! hold against parry's GJK/EPA (`tests/geometry`). Cost linear in the vertex count.
//!
//! With `S` the capsule's axis `a`-`b` and `P` the polygon (vertices `v_i`, CCW, strictly
//! convex, posed at `c`):
//!
//! * **Overlap test and depth (separating axes).** For a direction `u` (unit, from the link
//!   toward the obstacle) the axis must move by `-pen(u) u` to clear `P`, with
//!   `pen(u) = max_S s.u - min_P p.u`. The candidates are the polygon's inward edge normals
//!   `-n_i` and the axis' two normals `+-m`, which contain the minimum translation of two
//!   convex polygons in the plane. If every candidate has `pen > 0` the two overlap and
//!   `delta = -min pen`, `normal` its `u`, `point_on_obstacle` the vertex minimising `p.u`,
//!   `point_on_link` the axis end maximising `s.u` (`a` on a tie).
//! * **Otherwise disjoint** (or touching): the distance of two disjoint convex polygons is
//!   reached between a vertex of one and an edge of the other, so `delta` is the least of
//!   `|a - edge|`, `|b - edge|` over the edges and `|v_i - S|` over the vertices;
//!   `normal = (o - p) / delta` (at `delta = 0`, the best separating axis).

use crate::elementary::sqrt;
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::separation::{finish, Separation};
use crate::model::state::{Point, Vec2};

/// The point of the segment `a`-`b` closest to `q` (`a` for a degenerate segment).
#[inline(always)]
fn closest_on_segment(a: Point, b: Point, q: Point) -> Point {
    let d = b - a;
    let dd = d.norm_squared();
    if dd > 0.0 {
        a + d * ((q - a).dot(&d) / dd).clamp(0.0, 1.0)
    } else {
        a
    }
}

/// Separation of `capsule` from the convex polygon with `vertices` (m, CCW, strictly
/// convex, relative to the reference point) posed at `c` (m, base frame); see the module
/// docs. No allocation.
pub fn capsule_polygon_closed(capsule: &LinkCapsule, vertices: &[Point], c: Point) -> Separation {
    let (a, b) = (capsule.a, capsule.b);
    let n = vertices.len();
    let v = |i: usize| c + vertices[i % n].coords;

    // Separating axes: the least penetration and its direction.
    let (mut pen, mut normal) = (f64::INFINITY, Vec2::x());
    for i in 0..n {
        let (p0, p1) = (v(i), v(i + 1));
        let e = p1 - p0;
        let outward = Vec2::new(e.y, -e.x) / sqrt(e.norm_squared());
        let depth = p0.coords.dot(&outward) - a.coords.dot(&outward).min(b.coords.dot(&outward));
        if depth < pen {
            (pen, normal) = (depth, -outward);
        }
    }
    let d = b - a;
    let dl = sqrt(d.norm_squared());
    if dl > 0.0 {
        let m = Vec2::new(-d.y, d.x) / dl;
        for u in [m, -m] {
            let lowest = (0..n)
                .map(|i| v(i).coords.dot(&u))
                .fold(f64::INFINITY, f64::min);
            let depth = a.coords.dot(&u) - lowest;
            if depth < pen {
                (pen, normal) = (depth, u);
            }
        }
    }

    if pen > 0.0 {
        let mut o = v(0);
        for i in 1..n {
            if v(i).coords.dot(&normal) < o.coords.dot(&normal) {
                o = v(i);
            }
        }
        let p = if b.coords.dot(&normal) > a.coords.dot(&normal) {
            b
        } else {
            a
        };
        return finish(capsule.radius, -pen, p, o, normal);
    }

    // Disjoint or touching: the closest vertex-edge pair.
    let mut best = (f64::INFINITY, a, a);
    for i in 0..n {
        let (p0, p1) = (v(i), v(i + 1));
        for end in [a, b] {
            let o = closest_on_segment(p0, p1, end);
            let dist2 = (o - end).norm_squared();
            if dist2 < best.0 {
                best = (dist2, end, o);
            }
        }
        let p = closest_on_segment(a, b, p0);
        let dist2 = (p0 - p).norm_squared();
        if dist2 < best.0 {
            best = (dist2, p, p0);
        }
    }
    let (dist2, p, o) = best;
    let delta = sqrt(dist2);
    if delta > 0.0 {
        normal = (o - p) / delta;
    }
    finish(capsule.radius, delta, p, o, normal)
}
