//! The closed-form capsule-polygon separation (`capsule_polygon_closed`, the polygon path
//! of the `no_std` build) against parry's GJK/EPA (`capsule_obstacle`, the `std` path) on
//! random convex polygons and capsules: the law is that both compute the same signed
//! distance, and when separated the same closest points and normal.

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::{capsule_obstacle, capsule_polygon_closed};
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::Point;

/// A small deterministic generator (64-bit LCG, top 53 bits): uniform in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A strictly convex CCW polygon: 3 to 8 points on an ellipse at increasing angles.
fn polygon(rng: &mut Lcg) -> Vec<Point> {
    let n = 3 + (rng.next() * 6.0) as usize;
    let (rx, ry) = (rng.range(0.05, 0.6), rng.range(0.05, 0.6));
    let spin = rng.range(0.0, std::f64::consts::TAU);
    let step = std::f64::consts::TAU / n as f64;
    (0..n)
        .map(|i| {
            let a = spin + step * (i as f64 + rng.range(0.0, 0.6));
            Point::new(rx * a.cos(), ry * a.sin())
        })
        .collect()
}

#[test]
fn closed_form_polygon_matches_parry() {
    let mut rng = Lcg(0x5eed);
    let (mut separated, mut overlapping) = (0, 0);
    for _ in 0..3000 {
        let vertices = polygon(&mut rng);
        let center = Point::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
        let Ok(obstacle) = Obstacle::polygon(center, vertices.clone()) else {
            continue;
        };
        let a = Point::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let b = if rng.next() < 0.1 {
            a
        } else {
            Point::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
        };
        let cap = LinkCapsule::new(a, b, rng.range(0.0, 0.1));
        let parry = capsule_obstacle(&cap, &obstacle, 0.0);
        let Shape::Polygon { vertices } = obstacle.shape() else {
            unreachable!()
        };
        let closed = capsule_polygon_closed(&cap, vertices, center);
        let (s1, s2) = (closed.signed_distance(), parry.signed_distance());
        assert!(
            (s1 - s2).abs() <= 1e-7,
            "signed distance {s1} vs parry {s2}: capsule {cap:?}, polygon {vertices:?} at {center:?}"
        );
        if s2 > 1e-6 {
            separated += 1;
            assert!(
                (closed.point_on_link - parry.point_on_link).norm() <= 1e-6,
                "{closed:?} vs {parry:?}"
            );
            assert!(
                (closed.point_on_obstacle - parry.point_on_obstacle).norm() <= 1e-6,
                "{closed:?} vs {parry:?}"
            );
            assert!(
                (closed.normal - parry.normal).norm() <= 1e-6,
                "{closed:?} vs {parry:?}"
            );
        } else if s2 < -1e-6 {
            overlapping += 1;
        }
    }
    assert!(
        separated > 500 && overlapping > 200,
        "{separated} separated, {overlapping} overlapping cases"
    );
}
