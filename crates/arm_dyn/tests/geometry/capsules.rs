//! Laws of the link-capsule vs obstacle separation (geometry/distance/): closed forms on
//! hand-made scenes, penetration depth, and agreement of the fast paths with parry.

use std::f64::consts::{FRAC_1_SQRT_2, PI};

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::{capsule_obstacle, capsule_obstacle_parry, point_obstacle};
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::geometry::separation::Separation;
use arm_dyn::{Point, Vec2};
use proptest::prelude::*;

use crate::{close_pt, disk, pt};

const EPS: f64 = 1e-12;

fn rot(angle: f64, v: Vec2) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Distance from `q` to the segment a-b, computed independently of the library: the
/// smaller endpoint distance, or the perpendicular distance when the foot falls inside.
fn point_segment_distance(q: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let ends = (q - a).norm().min((q - b).norm());
    let len = d.norm();
    if len == 0.0 {
        return ends;
    }
    let along = (q - a).dot(&d) / len;
    if along > 0.0 && along < len {
        ends.min(((q - a).x * d.y - (q - a).y * d.x).abs() / len)
    } else {
        ends
    }
}

/// Signed distance of `x` to the boundary of the obstacle's shape posed at `c` (> 0
/// outside, < 0 inside), computed independently for disks and boxes.
fn shape_signed_distance(shape: &Shape, c: Point, x: Point) -> f64 {
    match shape {
        Shape::Disk { radius } => (x - c).norm() - radius,
        Shape::Box {
            half_extents,
            angle,
        } => {
            let l = rot(-angle, x - c);
            let q = Vec2::new(l.x.abs() - half_extents.x, l.y.abs() - half_extents.y);
            let outside = Vec2::new(q.x.max(0.0), q.y.max(0.0)).norm();
            outside + q.x.max(q.y).min(0.0)
        }
        Shape::Polygon { vertices } => {
            let n = vertices.len();
            let mut inside_depth = f64::NEG_INFINITY;
            let mut out = f64::INFINITY;
            for i in 0..n {
                let (v0, v1) = (c + vertices[i].coords, c + vertices[(i + 1) % n].coords);
                let e = v1 - v0;
                let outward = Vec2::new(e.y, -e.x) / e.norm();
                inside_depth = inside_depth.max((x - v0).dot(&outward));
                out = out.min(point_segment_distance(x, v0, v1));
            }
            if inside_depth > 0.0 {
                out
            } else {
                inside_depth
            }
        }
    }
}

/// The invariants every [`Separation`] must satisfy, whatever the shape:
/// exactly one of distance/penetration non-zero (or both zero), the normal a unit
/// vector, p on the axis, o on the boundary, and `(o - p) . n = signed + radius`
/// (the axis' signed distance); when the axis is outside, `o - p = (signed + r) n`.
fn check_invariants(
    cap: &LinkCapsule,
    obstacle: &Obstacle,
    t: f64,
    s: &Separation,
    tol: f64,
) -> Result<(), String> {
    let c = obstacle.position_at(t);
    let r = cap.radius;
    let fail = |what: &str| Err(format!("{what}: {s:?} for {cap:?} vs {obstacle:?}"));
    if !(s.distance >= 0.0 && s.penetration >= 0.0 && (s.distance == 0.0 || s.penetration == 0.0)) {
        return fail("distance/penetration not a split of the signed distance");
    }
    if !close(s.normal.norm(), 1.0, 1e-9) {
        return fail("normal not unit");
    }
    if point_segment_distance(s.point_on_link, cap.a, cap.b) > tol {
        return fail("point_on_link off the axis");
    }
    if shape_signed_distance(obstacle.shape(), c, s.point_on_obstacle).abs() > tol {
        return fail("point_on_obstacle off the boundary");
    }
    let delta = s.signed_distance() + r;
    if !close(
        (s.point_on_obstacle - s.point_on_link).dot(&s.normal),
        delta,
        tol,
    ) {
        return fail("(o - p) . n != signed distance of the axis");
    }
    if delta > tol && !close_pt(s.point_on_link + s.normal * delta, s.point_on_obstacle, tol) {
        return fail("o - p not along the normal");
    }
    Ok(())
}

#[test]
fn capsule_to_disk_distance_matches_closed_form() {
    let cap = LinkCapsule::new(pt(0.0, 0.0), pt(2.0, 0.0), 0.1);
    // Beside the segment: foot inside it.
    let o = disk(1.0, 1.0, 0.3);
    let s = capsule_obstacle(&cap, &o, 0.0);
    assert!(close(s.distance, 0.6, EPS) && s.penetration == 0.0, "{s:?}");
    assert!(close_pt(s.point_on_link, pt(1.0, 0.0), EPS));
    assert!(close_pt(s.point_on_obstacle, pt(1.0, 0.7), EPS));
    assert!(close(s.normal.y, 1.0, EPS));
    // Beyond the end b: the end cap is nearest.
    let o = disk(3.0, 1.0, 0.5);
    let s = capsule_obstacle(&cap, &o, 0.0);
    assert!(close(s.distance, 2f64.sqrt() - 0.6, EPS), "{s:?}");
    assert_eq!(s.point_on_link, pt(2.0, 0.0));
    assert!(close_pt(
        s.point_on_obstacle,
        pt(3.0 - 0.5 * FRAC_1_SQRT_2, 1.0 - 0.5 * FRAC_1_SQRT_2),
        EPS
    ));
    // Before the end a.
    let o = disk(-1.0, 0.0, 0.2);
    let s = capsule_obstacle(&cap, &o, 0.0);
    assert!(close(s.distance, 0.7, EPS));
    assert_eq!(s.point_on_link, pt(0.0, 0.0));
    assert!(close(s.normal.x, -1.0, EPS));
    // A point (the end effector) vs a disk.
    let s = point_obstacle(pt(0.0, 2.0), &disk(0.0, 0.0, 0.5), 0.0);
    assert!(close(s.distance, 1.5, EPS));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Random capsules and disks: the gap is max(dist(center, axis) - R - r, 0).
    #[test]
    fn capsule_to_disk_distance_matches_closed_form_random(
        ax in -2.0..2.0f64, ay in -2.0..2.0f64, bx in -2.0..2.0f64, by in -2.0..2.0f64,
        r in 0.0..0.2f64, cx in -2.0..2.0f64, cy in -2.0..2.0f64, rr in 0.01..0.6f64,
    ) {
        let cap = LinkCapsule::new(pt(ax, ay), pt(bx, by), r);
        let o = disk(cx, cy, rr);
        let s = capsule_obstacle(&cap, &o, 0.0);
        let expected = point_segment_distance(pt(cx, cy), cap.a, cap.b) - rr - r;
        prop_assert!(close(s.signed_distance(), expected, 1e-12), "{:?} vs {}", s, expected);
        check_invariants(&cap, &o, 0.0, &s, 1e-9).map_err(TestCaseError::fail)?;
    }
}

#[test]
fn capsule_to_box_face_and_corner_distance_matches_closed_form() {
    let b = Obstacle::boxed(pt(0.0, 0.0), Vec2::new(1.0, 0.5), 0.0).unwrap();
    // Face: a vertical segment facing the +x face (closest points not unique).
    let cap = LinkCapsule::new(pt(3.0, -1.0), pt(3.0, 1.0), 0.1);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(close(s.distance, 1.9, EPS), "{s:?}");
    assert!(close(s.normal.x, -1.0, EPS));
    assert!(close(s.point_on_obstacle.x, 1.0, EPS) && s.point_on_obstacle.y.abs() <= 0.5);
    assert!(close(s.point_on_link.y, s.point_on_obstacle.y, EPS));
    check_invariants(&cap, &b, 0.0, &s, 1e-12).unwrap();
    // Face below, horizontal segment partly over the box.
    let cap = LinkCapsule::new(pt(0.5, -1.5), pt(4.0, -1.5), 0.05);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(close(s.distance, 0.95, EPS), "{s:?}");
    assert!(close(s.normal.y, 1.0, EPS));
    // Corner: the segment x + y = 2.5 from (2, 0.5) to (1, 1.5); the corner (1, 0.5) is the
    // box's extreme point along (1, 1), at 1/sqrt(2) from the line, foot (1.5, 1.0).
    let cap = LinkCapsule::new(pt(2.0, 0.5), pt(1.0, 1.5), 0.02);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(close(s.distance, FRAC_1_SQRT_2 - 0.02, EPS), "{s:?}");
    assert!(close_pt(s.point_on_link, pt(1.5, 1.0), EPS));
    assert!(close_pt(s.point_on_obstacle, pt(1.0, 0.5), EPS));
    assert!(close_pt(
        Point::from(s.normal),
        pt(-FRAC_1_SQRT_2, -FRAC_1_SQRT_2),
        EPS
    ));
    // Corner against an end cap.
    let cap = LinkCapsule::new(pt(4.0, 4.5), pt(5.0, 4.5), 0.5);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(close(s.distance, 5.0 - 0.5, EPS), "{s:?}");
    assert_eq!(s.point_on_link, pt(4.0, 4.5));
    assert!(close_pt(s.point_on_obstacle, pt(1.0, 0.5), EPS));

    // The same scenes rotated and translated with the box: same distances, moved points.
    for &(angle, cx, cy) in &[(0.3, 1.3, 0.5), (-2.0, -0.7, 1.1), (PI / 2.0, 0.0, -1.0)] {
        let c = pt(cx, cy);
        let rb = Obstacle::boxed(c, Vec2::new(1.0, 0.5), angle).unwrap();
        let place = |p: Point| c + rot(angle, p.coords);
        for (a, bb, r, d) in [
            (pt(3.0, -1.0), pt(3.0, 1.0), 0.1, 1.9),
            (pt(2.0, 0.5), pt(1.0, 1.5), 0.02, FRAC_1_SQRT_2 - 0.02),
            (pt(4.0, 4.5), pt(5.0, 4.5), 0.5, 4.5),
        ] {
            let cap = LinkCapsule::new(place(a), place(bb), r);
            let s = capsule_obstacle(&cap, &rb, 0.0);
            assert!(close(s.distance, d, 1e-12), "angle {angle}: {s:?}");
            check_invariants(&cap, &rb, 0.0, &s, 1e-12).unwrap();
        }
    }
}

#[test]
fn penetration_depth_reported_when_overlapping() {
    let cap = LinkCapsule::new(pt(0.0, 0.0), pt(2.0, 0.0), 0.1);
    // Disk overlapping the capsule, axis outside the disk: depth R + r - dist = 0.3 - 0.25.
    let s = capsule_obstacle(&cap, &disk(1.0, 0.25, 0.2), 0.0);
    assert!(
        s.distance == 0.0 && close(s.penetration, 0.05, EPS),
        "{s:?}"
    );
    assert!(s.is_overlapping() && close(s.signed_distance(), -0.05, EPS));
    assert!(close(s.normal.y, 1.0, EPS));
    // Axis inside the disk: depth 0.3 + 0.1 - 0.2 = 0.2, point on the obstacle's boundary.
    let s = capsule_obstacle(&cap, &disk(1.0, 0.2, 0.3), 0.0);
    assert!(close(s.penetration, 0.2, EPS), "{s:?}");
    assert!(close_pt(s.point_on_obstacle, pt(1.0, -0.1), EPS));
    // Disk centre on the axis: depth R + r, normal the axis' left normal (documented).
    let s = capsule_obstacle(&cap, &disk(1.0, 0.0, 0.3), 0.0);
    assert!(
        close(s.penetration, 0.4, EPS) && close(s.normal.y, 1.0, EPS),
        "{s:?}"
    );
    // Touching: both zero.
    let s = capsule_obstacle(&cap, &disk(1.0, 0.5, 0.4), 0.0);
    assert!(s.distance < 1e-15 && s.penetration < 1e-15, "{s:?}");

    let b = Obstacle::boxed(pt(0.0, 0.0), Vec2::new(1.0, 0.5), 0.0).unwrap();
    // Axis crossing the box near its top face: escape up by 0.1, plus the radius.
    let cap = LinkCapsule::new(pt(-3.0, 0.4), pt(3.0, 0.4), 0.05);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(
        close(s.penetration, 0.15, 1e-12) && close(s.normal.y, -1.0, 1e-12),
        "{s:?}"
    );
    check_invariants(&cap, &b, 0.0, &s, 1e-12).unwrap();
    // Axis outside the box but the capsule overlapping it.
    let cap = LinkCapsule::new(pt(-3.0, 0.55), pt(3.0, 0.55), 0.1);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(
        close(s.penetration, 0.05, 1e-12) && close(s.normal.y, -1.0, 1e-12),
        "{s:?}"
    );
    // An end poking into the +x face by 0.2: escape +x.
    let cap = LinkCapsule::new(pt(0.8, 0.1), pt(3.0, 0.3), 0.0);
    let s = capsule_obstacle(&cap, &b, 0.0);
    assert!(
        close(s.penetration, 0.2, 1e-12) && close(s.normal.x, -1.0, 1e-12),
        "{s:?}"
    );
    assert_eq!(s.point_on_link, pt(0.8, 0.1));
    assert!(close_pt(s.point_on_obstacle, pt(1.0, 0.1), 1e-12));
    // Segment across the middle along a diagonal: escape along its normal, 0.75 * 2/sqrt(2)... checked against parry.
    let cap = LinkCapsule::new(pt(-2.0, -2.0), pt(2.0, 2.0), 0.05);
    let s = capsule_obstacle(&cap, &b, 0.0);
    let reference = capsule_obstacle_parry(&cap, &b, 0.0).unwrap();
    assert!(
        close(s.penetration, reference.penetration, 1e-6),
        "{s:?} vs {reference:?}"
    );
    assert!(
        close(s.penetration, 1.5 * FRAC_1_SQRT_2 + 0.05, 1e-12),
        "{s:?}"
    );
    check_invariants(&cap, &b, 0.0, &s, 1e-12).unwrap();
    // A point inside: its depth.
    let s = point_obstacle(pt(0.2, 0.3), &b, 0.0);
    assert!(
        close(s.penetration, 0.2, 1e-12) && close(s.normal.y, -1.0, 1e-12),
        "{s:?}"
    );
}

/// A random obstacle (disk or box) near the origin, and capsules, some forced through it.
fn arb_obstacle() -> impl Strategy<Value = Obstacle> {
    let center = (-1.5..1.5f64, -1.5..1.5f64);
    prop_oneof![
        (center.clone(), 0.02..0.6f64).prop_map(|((x, y), r)| Obstacle::disk(pt(x, y), r).unwrap()),
        (center.clone(), 0.02..0.6f64, 0.02..0.6f64, -PI..PI).prop_map(|((x, y), hx, hy, a)| {
            Obstacle::boxed(pt(x, y), Vec2::new(hx, hy), a).unwrap()
        }),
        // Axis-aligned boxes, to meet segments parallel to faces.
        (center, 0.02..0.6f64, 0.02..0.6f64, 0..4u8).prop_map(|((x, y), hx, hy, k)| {
            Obstacle::boxed(pt(x, y), Vec2::new(hx, hy), f64::from(k) * PI / 2.0).unwrap()
        }),
    ]
}

fn arb_capsule_near(o: &Obstacle) -> impl Strategy<Value = LinkCapsule> {
    let c = o.center();
    prop_oneof![
        // Anywhere.
        (
            -2.5..2.5f64,
            -2.5..2.5f64,
            -2.5..2.5f64,
            -2.5..2.5f64,
            0.0..0.2f64
        )
            .prop_map(|(ax, ay, bx, by, r)| LinkCapsule::new(pt(ax, ay), pt(bx, by), r)),
        // Through a point close to the obstacle's centre: overlapping.
        (
            -0.3..0.3f64,
            -0.3..0.3f64,
            -PI..PI,
            0.0..1.5f64,
            0.0..1.5f64,
            0.0..0.2f64
        )
            .prop_map(move |(ox, oy, dir, s0, s1, r)| {
                let m = c + Vec2::new(ox, oy);
                let u = Vec2::new(dir.cos(), dir.sin());
                LinkCapsule::new(m - u * s0, m + u * s1, r)
            }),
        // Axis-parallel segments (parallel to the faces of axis-aligned boxes).
        (
            -2.5..2.5f64,
            -2.5..2.5f64,
            -2.0..2.0f64,
            any::<bool>(),
            0.0..0.2f64
        )
            .prop_map(|(x, y, len, vertical, r)| {
                let d = if vertical {
                    Vec2::new(0.0, len)
                } else {
                    Vec2::new(len, 0.0)
                };
                LinkCapsule::new(pt(x, y), pt(x, y) + d, r)
            }),
    ]
}

fn arb_scene() -> impl Strategy<Value = (Obstacle, LinkCapsule)> {
    arb_obstacle().prop_flat_map(|o| {
        let caps = arb_capsule_near(&o);
        (Just(o), caps)
    })
}

/// Moving the capsule by `-normal * (penetration + margin)` separates it (parry says so):
/// the reported normal is a direction of a minimum translation, given that the depth
/// equals parry's (the minimum).
fn separates_after_translation(
    cap: &LinkCapsule,
    o: &Obstacle,
    s: &Separation,
    margin: f64,
) -> bool {
    let shift = -s.normal * (s.penetration + margin);
    let moved = LinkCapsule::new(cap.a + shift, cap.b + shift, cap.radius);
    capsule_obstacle_parry(&moved, o, 0.0)
        .is_some_and(|m| m.distance > 0.0 && m.distance < 2.0 * margin)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// The closed-form disk and box paths agree with parry's GJK/EPA on random scenes,
    /// about half of them overlapping: same signed distance, consistent witnesses, and
    /// in overlap a normal along which the reported depth separates the shapes.
    #[test]
    fn fast_paths_agree_with_parry((o, cap) in arb_scene()) {
        let s = capsule_obstacle(&cap, &o, 0.0);
        check_invariants(&cap, &o, 0.0, &s, 1e-9).map_err(TestCaseError::fail)?;
        let Some(reference) = capsule_obstacle_parry(&cap, &o, 0.0) else {
            // parry's EPA may give up on exact contact; nothing to compare with.
            return Ok(());
        };
        // GJK stops at a relative gap of ~5e-8; EPA on the capsule's round ends is
        // coarser (up to 6.3e-6 measured over 2e5 random overlaps).
        let tol = 1e-7 * (1.0 + s.signed_distance().abs());
        let tol_epa = if reference.penetration > 0.0 { 2e-5 } else { tol };
        prop_assert!(
            close(s.signed_distance(), reference.signed_distance(), tol_epa),
            "fast {:?}\nparry {:?}", s, reference
        );
        // Tight check against parry on the bare axis (polytopes, no round ends):
        // capsule signed distance = axis signed distance - radius.
        let axis = LinkCapsule::new(cap.a, cap.b, 0.0);
        if let Some(axis_reference) = capsule_obstacle_parry(&axis, &o, 0.0) {
            prop_assert!(
                close(s.signed_distance(), axis_reference.signed_distance() - cap.radius, 1e-9),
                "fast {:?}\nparry axis {:?}", s, axis_reference
            );
        }
        if s.distance > 1e-6 {
            // Separated: the closest points realise parry's distance; where parry's pair
            // is unique (not a face parallel to the axis) it is ours.
            prop_assert!(close((s.point_on_obstacle - s.point_on_link).norm() - cap.radius, reference.distance, tol));
            prop_assert!(s.normal.dot(&reference.normal) > 1.0 - 1e-3 || s.distance < 1e-3,
                "normals {:?} vs {:?}", s.normal, reference.normal);
        }
        if s.penetration > 1e-6 {
            prop_assert!(separates_after_translation(&cap, &o, &s, 1e-6), "{:?}", s);
        }
    }
}

fn box_as_polygon(c: Point, h: Vec2, angle: f64) -> Obstacle {
    let corners = [(-h.x, -h.y), (h.x, -h.y), (h.x, h.y), (-h.x, h.y)];
    let vertices: Vec<Point> = corners
        .iter()
        .map(|&(x, y)| Point::from(rot(angle, Vec2::new(x, y))))
        .collect();
    Obstacle::polygon(c, vertices).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// A box and the polygon of its four corners are the same obstacle: the polygon path
    /// (parry) gives the box path's (closed form) distance and depth.
    #[test]
    fn polygon_matches_equivalent_box(
        (cx, cy) in (-1.5..1.5f64, -1.5..1.5f64), hx in 0.02..0.6f64, hy in 0.02..0.6f64, angle in -PI..PI,
        ax in -2.5..2.5f64, ay in -2.5..2.5f64, bx in -2.5..2.5f64, by in -2.5..2.5f64, r in 0.0..0.2f64,
        through in any::<bool>(),
    ) {
        let (c, h) = (pt(cx, cy), Vec2::new(hx, hy));
        let boxed = Obstacle::boxed(c, h, angle).unwrap();
        let polygon = box_as_polygon(c, h, angle);
        // Half the cases pass the axis near the centre (overlap).
        let cap = if through {
            LinkCapsule::new(c + Vec2::new(ax, ay) * 0.1, c + Vec2::new(bx, by), r)
        } else {
            LinkCapsule::new(pt(ax, ay), pt(bx, by), r)
        };
        let sb = capsule_obstacle(&cap, &boxed, 0.0);
        let sp = capsule_obstacle(&cap, &polygon, 0.0);
        // Both exact on polytopes (measured 2e-15 over 2e5 cases).
        prop_assert!(close(sb.signed_distance(), sp.signed_distance(), 1e-9), "box {:?}\npolygon {:?}", sb, sp);
        check_invariants(&cap, &polygon, 0.0, &sp, 1e-7).map_err(TestCaseError::fail)?;
        if sp.penetration > 1e-6 {
            prop_assert!(separates_after_translation(&cap, &boxed, &sp, 1e-6), "{:?}", sp);
        }
    }

    /// The production polygon path agrees with the parry capsule reference on general
    /// convex polygons (random regular-ish polygons, moving along a constant velocity).
    #[test]
    fn polygon_path_agrees_with_parry_capsule(
        (cx, cy) in (-1.5..1.5f64, -1.5..1.5f64), n in 3usize..9, size in 0.05..0.6f64, phase in 0.0..1.0f64,
        ax in -2.5..2.5f64, ay in -2.5..2.5f64, bx in -2.5..2.5f64, by in -2.5..2.5f64, r in 0.0..0.2f64,
        t in 0.0..2.0f64,
    ) {
        let vertices: Vec<Point> = (0..n)
            .map(|i| {
                let a = 2.0 * PI * (i as f64 + phase) / n as f64;
                pt(size * a.cos() * (1.0 + 0.3 * (i % 2) as f64), size * a.sin())
            })
            .collect();
        let Ok(o) = Obstacle::polygon(pt(cx, cy), vertices) else {
            // The stretch made it non-convex: not a polygon case.
            return Ok(());
        };
        let o = o.with_motion(arm_dyn::geometry::motion::Motion::constant_velocity(Vec2::new(-0.2, 0.1)).unwrap()).unwrap();
        let cap = LinkCapsule::new(pt(ax, ay), pt(bx, by), r);
        let s = capsule_obstacle(&cap, &o, t);
        check_invariants(&cap, &o, t, &s, 1e-7).map_err(TestCaseError::fail)?;
        if let Some(reference) = capsule_obstacle_parry(&cap, &o, t) {
            // See fast_paths_agree_with_parry for the tolerances.
            let tol = if reference.penetration > 0.0 { 2e-5 } else { 1e-7 * (1.0 + s.signed_distance().abs()) };
            prop_assert!(close(s.signed_distance(), reference.signed_distance(), tol), "{:?}\n{:?}", s, reference);
        }
    }
}

#[test]
fn moving_obstacle_is_posed_at_query_time() {
    // Case 2's moving disk: r = 0.12 from (-0.5, -2.6) up at 0.3 m/s.
    let o = Obstacle::disk(pt(-0.5, -2.6), 0.12)
        .unwrap()
        .with_motion(
            arm_dyn::geometry::motion::Motion::constant_velocity(Vec2::new(0.0, 0.3)).unwrap(),
        )
        .unwrap();
    let cap = LinkCapsule::new(pt(-2.0, -1.1), pt(2.0, -1.1), 0.05);
    assert!(close(
        capsule_obstacle(&cap, &o, 0.0).distance,
        1.5 - 0.17,
        1e-12
    ));
    assert!(close(
        capsule_obstacle(&cap, &o, 5.0).penetration,
        0.17,
        1e-12
    ));
}
