//! Distance, closest points and penetration between a link capsule and an obstacle.
//!
//! A link is a capsule: the set of points within `radius` (m) of its axis, the segment
//! `a`-`b` (base frame, m). For a convex obstacle `O` and the axis `S`, let `delta` be the
//! signed distance between `S` and `O`: their Euclidean distance when disjoint, minus the
//! depth of the minimum translation separating them when they intersect. The capsule's
//! signed distance to `O` is then exactly `delta - radius` (the capsule is `S` grown by
//! `radius`), and [`Separation`] splits it into a gap (`distance >= 0`) and a depth
//! (`penetration >= 0`).
//!
//! # Implementation
//!
//! Costs: minimum times on the development machine (AMD EPYC, 2 cores), one call of
//! [`capsule_obstacle`] including its per-capsule set-up.
//!
//! * Disk: closed form, point-segment distance (about 9 ns).
//! * Box: closed form in the box frame (about 21 ns): when the separating axis theorem
//!   (SAT, axes: the two box axes and the segment normal) finds a separating axis, the
//!   distance is the smallest of the two endpoint-to-box distances and of the distances
//!   from the two corners extreme across the segment to it (the closest pair of two
//!   disjoint convex polygons always involves a vertex of one of them); otherwise the
//!   penetration depth is the smallest SAT overlap (exact for convex polygons in the
//!   plane).
//! * Polygon: parry2d-f64 (`contact` between a `Segment` and a `ConvexPolygon`; GJK, and
//!   EPA when they intersect), about 0.2 us separated, 1 us overlapping.
//! * [`capsule_obstacle_parry`]: every shape through parry's `Capsule`, the reference the
//!   fast paths are tested against.
//!
//! Every parry type and call of the crate lives in this file (and the precomputed
//! `Collider` stored in each obstacle), so moving to another parry touches only this
//! file. parry2d-f64 0.25 is built on the same nalgebra as the crate: its `Point2`,
//! `Vector2`, `Isometry2` are [`Point`], [`Vec2`] and nalgebra's `Isometry2<f64>`.
//!
//! No query allocates.

use parry2d_f64::math::Isometry;
use parry2d_f64::query::{self, ClosestPoints, PointQuery};
use parry2d_f64::shape::{Ball, Capsule, ConvexPolygon, Cuboid, Segment, Shape as ParryShape};

use crate::error::{finite, non_negative, ArmError};
use crate::geometry::obstacle::{Obstacle, Shape};
use crate::model::state::{Point, Vec2};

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
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// Precomputed collision data of an obstacle's shape: the fast-path parameters and the
/// parry shape. Built once by [`Obstacle`]'s constructors.
#[derive(Clone, Debug)]
pub(crate) struct Collider {
    kind: Kind,
    bounding_radius: f64,
}

#[derive(Clone, Debug)]
enum Kind {
    Disk {
        ball: Ball,
    },
    /// `cos`, `sin` of the box angle (the rotation from the box frame to the base frame).
    Box {
        cuboid: Cuboid,
        angle: f64,
        cos: f64,
        sin: f64,
    },
    Polygon {
        polygon: ConvexPolygon,
    },
}

impl Collider {
    /// True for a disk: the cheapest exact query, visited first by [`crate::geometry::proximity::sense`]
    /// so that its distance can cull boxes and polygons.
    #[inline(always)]
    pub(crate) fn is_disk(&self) -> bool {
        matches!(self.kind, Kind::Disk { .. })
    }

    /// Collision data of a validated shape. Errors only if parry rejects a polygon that
    /// passed [`Shape::validate`] (a zero-length edge), reported as `NotConvex`.
    pub(crate) fn new(shape: &Shape) -> Result<Self, ArmError> {
        let kind = match shape {
            Shape::Disk { radius } => Kind::Disk {
                ball: Ball::new(*radius),
            },
            Shape::Box {
                half_extents,
                angle,
            } => {
                let (sin, cos) = angle.sin_cos();
                Kind::Box {
                    cuboid: Cuboid::new(*half_extents),
                    angle: *angle,
                    cos,
                    sin,
                }
            }
            Shape::Polygon { vertices } => {
                // Vertices were checked strictly convex and CCW: keep them as given.
                let polygon = ConvexPolygon::from_convex_polyline_unmodified(vertices.clone())
                    .ok_or(ArmError::NotConvex {
                        name: "vertices",
                        index: 0,
                    })?;
                Kind::Polygon { polygon }
            }
        };
        Ok(Self {
            kind,
            bounding_radius: shape.bounding_radius(),
        })
    }

    /// See [`Shape::bounding_radius`].
    #[inline]
    pub(crate) fn bounding_radius(&self) -> f64 {
        self.bounding_radius
    }

    /// The parry shape and its placement with the reference point at `position`.
    fn parry_posed(&self, position: Point) -> (&dyn ParryShape, Isometry<f64>) {
        match &self.kind {
            Kind::Disk { ball } => (ball, Isometry::translation(position.x, position.y)),
            Kind::Box { cuboid, angle, .. } => (cuboid, Isometry::new(position.coords, *angle)),
            Kind::Polygon { polygon } => (polygon, Isometry::translation(position.x, position.y)),
        }
    }
}

/// The 2-D cross product `u.x v.y - u.y v.x` (the z of the 3-D cross product): > 0 when
/// `v` points to the left of `u` (counter-clockwise from it).
#[inline(always)]
pub(crate) fn cross(u: Vec2, v: Vec2) -> f64 {
    u.x * v.y - u.y * v.x
}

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

/// Per-capsule quantities shared by every obstacle of one query (computed once per link
/// and tick by [`crate::geometry::proximity::sense`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prepared {
    pub(crate) cap: LinkCapsule,
    /// `b - a`.
    d: Vec2,
    /// `1 / |b - a|^2`, 0 for a point.
    inv_dd: f64,
}

impl Prepared {
    #[inline(always)]
    pub(crate) fn new(cap: &LinkCapsule) -> Self {
        let d = cap.b - cap.a;
        let dd = d.norm_squared();
        let inv_dd = if dd > 0.0 { 1.0 / dd } else { 0.0 };
        Self {
            cap: *cap,
            d,
            inv_dd,
        }
    }

    /// The point of the axis closest to `q`: `a + lambda d`,
    /// `lambda = clamp((q - a).d / |d|^2, 0, 1)`; `lambda == 0` gives exactly `a`.
    #[inline(always)]
    fn closest(&self, q: Point) -> Point {
        let lambda = fclamp((q - self.cap.a).dot(&self.d) * self.inv_dd, 0.0, 1.0);
        self.cap.a + self.d * lambda
    }
}

/// [`capsule_obstacle_at`] for a prepared capsule.
#[inline(always)]
pub(crate) fn separation_prepared(
    prep: &Prepared,
    obstacle: &Obstacle,
    position: Point,
) -> Separation {
    match &obstacle.collider().kind {
        Kind::Disk { ball } => disk_separation(prep, position, ball.radius),
        Kind::Box {
            cuboid, cos, sin, ..
        } => box_separation(prep, position, cuboid.half_extents, *cos, *sin),
        Kind::Polygon { polygon } => polygon_separation(&prep.cap, polygon, position),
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
    match &obstacle.collider().kind {
        Kind::Disk { ball } => {
            Quick::Signed(disk_separation(prep, position, ball.radius).signed_distance())
        }
        Kind::Box {
            cuboid, cos, sin, ..
        } => {
            if beyond_cutoff(prep, obstacle, position, cutoff) {
                Quick::Beyond
            } else {
                Quick::Signed(
                    box_separation(prep, position, cuboid.half_extents, *cos, *sin)
                        .signed_distance(),
                )
            }
        }
        Kind::Polygon { polygon } => {
            if beyond_cutoff(prep, obstacle, position, cutoff) {
                Quick::Beyond
            } else {
                Quick::Full(polygon_separation(&prep.cap, polygon, position))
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

/// The reference implementation: the same quantities as [`capsule_obstacle`], all
/// through parry (`Capsule` vs `Ball` / `Cuboid` / `ConvexPolygon`): `distance`, then
/// `closest_points` when separated, `contact` (EPA) when overlapping. `None` when parry
/// fails (reports a shape pair unsupported, or its GJK/EPA gives up). For tests and
/// benchmarks; slower than [`capsule_obstacle`] and, on the capsule's round ends,
/// accurate to GJK's relative tolerance (about 5e-8) only.
pub fn capsule_obstacle_parry(
    capsule: &LinkCapsule,
    obstacle: &Obstacle,
    t: f64,
) -> Option<Separation> {
    let (shape, pose) = obstacle.collider().parry_posed(obstacle.position_at(t));
    let cap = Capsule::new(capsule.a, capsule.b, capsule.radius);
    let id = Isometry::identity();
    let r = capsule.radius;
    let gap = query::distance(&id, &cap, &pose, shape).ok()?;
    if gap > 0.0 {
        match query::closest_points(&id, &cap, &pose, shape, f64::INFINITY).ok()? {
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
        let c = query::contact(&id, &cap, &pose, shape, 0.0).ok()??;
        Some(Separation {
            distance: 0.0,
            penetration: (-c.dist).max(0.0),
            point_on_link: c.point1 - c.normal1.into_inner() * r,
            point_on_obstacle: c.point2,
            normal: c.normal1.into_inner(),
        })
    }
}

/// `min` of two finite numbers, without `f64::min`'s NaN handling (one `minsd`).
#[inline(always)]
fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `max` of two finite numbers, without `f64::max`'s NaN handling (one `maxsd`).
#[inline(always)]
fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// `x` clamped to `[lo, hi]` (`lo <= hi`), without `f64::clamp`'s range assertion; a NaN
/// `x` gives `lo`.
#[inline(always)]
fn fclamp(x: f64, lo: f64, hi: f64) -> f64 {
    fmin(fmax(x, lo), hi)
}

/// Builds a [`Separation`] from the axis' signed distance `delta` (see module docs).
#[inline(always)]
fn finish(
    radius: f64,
    delta: f64,
    point_on_link: Point,
    point_on_obstacle: Point,
    normal: Vec2,
) -> Separation {
    let s = delta - radius;
    // `0.0 - s` rather than `-s`: touching gives +0.0, never -0.0.
    let (distance, penetration) = if s > 0.0 { (s, 0.0) } else { (0.0, 0.0 - s) };
    Separation {
        distance,
        penetration,
        point_on_link,
        point_on_obstacle,
        normal,
    }
}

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
fn disk_separation(prep: &Prepared, q: Point, radius_o: f64) -> Separation {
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

/// Oriented box centred at `c` with half extents `h`, rotated by the angle whose
/// cosine and sine are `cos`, `sin`. Works in the box frame (`v_local = R^T (v - c)`),
/// see [`segment_box_local`], and maps the result back (`v = c + R v_local`).
#[inline(always)]
fn box_separation(prep: &Prepared, c: Point, h: Vec2, cos: f64, sin: f64) -> Separation {
    let to_local = |v: Vec2| Vec2::new(cos * v.x + sin * v.y, cos * v.y - sin * v.x);
    let to_world = |v: Vec2| Vec2::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y);
    let a = to_local(prep.cap.a - c);
    let d = to_local(prep.d);
    let (delta, p, o, n) = segment_box_local(a, d, h, prep.inv_dd);
    finish(
        prep.cap.radius,
        delta,
        c + to_world(p),
        c + to_world(o),
        to_world(n),
    )
}

/// Segment `a`-`b` (`b = a + d`) against the box `[-h.x, h.x] x [-h.y, h.y]`, all in the
/// box frame; `inv_dd = 1/|d|^2` (0 for a point).
/// Returns `(delta, p, o, n)`: the axis' signed distance, the point on the segment, the
/// point on the box boundary and the unit normal from segment to box (see [`Separation`]).
///
/// SAT axes and overlaps, for escaping (moving the segment) along `+axis` / `-axis`:
/// x: `h.x - min x`, `max x + h.x`; y alike; the segment normal `u = rot90(d)/|d|`:
/// `e - u.a`, `u.a + e`, `e = h.x |u.x| + h.y |u.y|` the box's half-width along `u`.
/// The segment and the box intersect iff all six are > 0; the depth is then the
/// smallest (box axes win ties), and the normal is minus the escape direction.
///
/// When disjoint, the closest pair is an endpoint with its clamp onto the box, or a
/// corner with its projection onto the segment. In the second case the pair's difference
/// is perpendicular to the segment, so the corner is the box's extreme point toward the
/// segment's line, `k = sgn(w.a) (h.x sgn w.x, h.y sgn w.y)` with `w = rot90(d)`; and if
/// that line crosses the box the pair involves an endpoint anyway (the box then contains
/// a chord of the line beyond an endpoint, and the triangle of that chord and the corner
/// is nearer to the endpoint than the corner is to the segment). So the two endpoints and
/// that corner suffice; the code tests both corners `+-(h.x sgn w.x, h.y sgn w.y)`, which
/// do not wait for the sign of `w.a` (shorter dependency chain, measured faster).
#[inline(always)]
fn segment_box_local(a: Vec2, d: Vec2, h: Vec2, inv_dd: f64) -> (f64, Vec2, Vec2, Vec2) {
    let b = a + d;
    let proper = inv_dd > 0.0;
    let (min_x, max_x) = if a.x <= b.x { (a.x, b.x) } else { (b.x, a.x) };
    let (min_y, max_y) = if a.y <= b.y { (a.y, b.y) } else { (b.y, a.y) };
    let sep = [h.x - min_x, max_x + h.x, h.y - min_y, max_y + h.y];
    // Segment normal axis, unnormalised: w = rot90(d); the segment projects to w.a,
    // the box to [-ew, ew].
    let w = Vec2::new(-d.y, d.x);
    let sw = w.dot(&a);
    let ew = h.x * w.x.abs() + h.y * w.y.abs();
    let separated_box = fmin(fmin(sep[0], sep[1]), fmin(sep[2], sep[3])) <= 0.0;
    let separated_w = proper && sw.abs() >= ew;

    if separated_box || separated_w {
        // Disjoint or touching.
        let clamp = |p: Vec2| Vec2::new(fclamp(p.x, -h.x, h.x), fclamp(p.y, -h.y, h.y));
        let (qa, qb) = (clamp(a), clamp(b));
        let (mut best, mut p, mut o) = ((a - qa).norm_squared(), a, qa);
        let db = (b - qb).norm_squared();
        if db < best {
            (best, p, o) = (db, b, qb);
        }
        // The corners extreme along +w and -w (one of them is the one toward the line;
        // testing both keeps them independent of w.a, which is shorter in latency).
        let k_plus = Vec2::new(
            if w.x >= 0.0 { h.x } else { -h.x },
            if w.y >= 0.0 { h.y } else { -h.y },
        );
        for k in [k_plus, -k_plus] {
            let lambda = fclamp((k - a).dot(&d) * inv_dd, 0.0, 1.0);
            let pk = a + d * lambda;
            let dk = (k - pk).norm_squared();
            if dk < best {
                (best, p, o) = (dk, pk, k);
            }
        }
        let delta = best.sqrt();
        let n = if delta > 0.0 {
            (o - p) / delta
        } else if separated_box {
            // Touching: the separating box axis, pointing from segment to box.
            let i = (0..4).find(|&i| sep[i] <= 0.0).unwrap_or(0);
            [-Vec2::x(), Vec2::x(), -Vec2::y(), Vec2::y()][i]
        } else {
            let u = w * inv_dd.sqrt();
            if sw > 0.0 {
                -u
            } else {
                u
            }
        };
        return (delta, p, o, n);
    }

    // Intersecting: minimum translation by SAT.
    let (mut depth, mut axis) = (sep[0], 0usize);
    for (i, &s) in sep.iter().enumerate().skip(1) {
        if s < depth {
            (depth, axis) = (s, i);
        }
    }
    let mut u_axis = None;
    if proper {
        let inv_len = inv_dd.sqrt();
        let (su, e) = (sw * inv_len, ew * inv_len);
        let u = w * inv_len;
        for (s, sign) in [(e - su, 1.0), (su + e, -1.0)] {
            if s < depth {
                depth = s;
                u_axis = Some((u, sign));
            }
        }
    }
    let (p, o, n) = match u_axis {
        Some((u, sign)) => {
            // Escape along sign*u; the box's extreme corner along sign*u.
            let su = u * sign;
            let k = Vec2::new(
                if su.x >= 0.0 { h.x } else { -h.x },
                if su.y >= 0.0 { h.y } else { -h.y },
            );
            let lambda = fclamp((k - a).dot(&d) * inv_dd, 0.0, 1.0);
            (a + d * lambda, k, -su)
        }
        None => {
            // Box axis k (0 = x, 1 = y), escape sign s: normal -s e_k. The segment's
            // extreme point minimising s x_k; the box face x_k = s h_k.
            let (k, s) = (axis / 2, if axis % 2 == 0 { 1.0 } else { -1.0 });
            let j = 1 - k;
            let sd = s * d[k];
            let lambda = if sd > 0.0 {
                0.0
            } else if sd < 0.0 {
                1.0
            } else if d[j] != 0.0 {
                // The whole segment is extreme: take the middle of its part within the face.
                let (lo, hi) = if a[j] <= b[j] {
                    (a[j], b[j])
                } else {
                    (b[j], a[j])
                };
                let m = 0.5 * (fmax(lo, -h[j]) + fmin(hi, h[j]));
                fclamp((m - a[j]) / d[j], 0.0, 1.0)
            } else {
                0.0
            };
            let p = a + d * lambda;
            let mut o = p;
            o[k] = s * h[k];
            o[j] = fclamp(p[j], -h[j], h[j]);
            let mut n = Vec2::zeros();
            n[k] = -s;
            (p, o, n)
        }
    };
    (-depth, p, o, n)
}

/// Convex polygon with its reference point at `c`, through parry: one `contact` query
/// between the axis (`Segment`) and the polygon with an infinite prediction distance
/// gives the axis' signed distance, the witnesses and the normal. The point on the link
/// is snapped onto the axis; when separated the normal is recomputed as
/// `(o - p)/|o - p|` so that it agrees exactly with the closest points.
fn polygon_separation(capsule: &LinkCapsule, polygon: &ConvexPolygon, c: Point) -> Separation {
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
