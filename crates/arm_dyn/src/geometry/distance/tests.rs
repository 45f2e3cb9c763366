//! [`super::nearest_on_sweep`] against taking the whole separation at every pose.

use proptest::prelude::*;

use super::{nearest_on_sweep, separation_prepared, Prepared};
use crate::geometry::capsule::LinkCapsule;
use crate::geometry::obstacle::Obstacle;
use crate::model::state::{Point, Vec2};

/// Every pose's whole separation, the first strictly nearer one kept (the rule
/// `nearest_on_sweep` must reproduce bit for bit).
fn every_pose(
    prep: &Prepared,
    obstacle: &Obstacle,
    position: Point,
    sweep: Vec2,
    samples: usize,
) -> super::Separation {
    let mut sep = separation_prepared(prep, obstacle, position);
    for k in 1..=samples {
        let at = position + sweep * (k as f64 / samples as f64);
        let other = separation_prepared(prep, obstacle, at);
        if other.signed_distance() < sep.signed_distance() {
            sep = other;
        }
    }
    sep
}

fn arb_obstacle() -> impl Strategy<Value = Obstacle> {
    let centre = || (-1.0..1.0f64, -1.0..1.0f64);
    prop_oneof![
        (centre(), 0.01..0.5f64)
            .prop_map(|((x, y), r)| Obstacle::disk(Point::new(x, y), r).unwrap()),
        (centre(), 0.01..0.4f64, 0.01..0.4f64, -3.2..3.2f64).prop_map(|((x, y), hx, hy, a)| {
            Obstacle::boxed(Point::new(x, y), Vec2::new(hx, hy), a).unwrap()
        }),
        (centre(), 0.05..0.4f64).prop_map(|((x, y), r)| {
            let v = [(r, 0.0), (0.0, r), (-r, -0.5 * r)].map(|(a, b)| Point::new(a, b));
            Obstacle::polygon(Point::new(x, y), v.to_vec()).unwrap()
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The same separation, bit for bit, for disks, boxes and polygons, sweeps of any
    /// direction (or none), capsules of any length (or a point) and overlapping poses.
    #[test]
    fn nearest_on_sweep_is_the_nearest_pose_bit_for_bit(
        obstacle in arb_obstacle(),
        (ax, ay, bx, by) in (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
        point in any::<bool>(),
        flat in any::<bool>(),
        radius in 0.0..0.1f64,
        (sx, sy) in (-1.0..1.0f64, -1.0..1.0f64),
        axis in 0..3usize,
        samples in 1..6usize,
    ) {
        let a = Point::new(ax, ay);
        // A horizontal capsule swept horizontally: poses tie on signed distance.
        let b = if point { a } else if flat { Point::new(bx, ay) } else { Point::new(bx, by) };
        let prep = Prepared::new(&LinkCapsule::new(a, b, radius));
        // Sweeps along an axis too (ties between poses are then more likely).
        let sweep = match axis { 0 => Vec2::new(sx, sy), 1 => Vec2::new(sx, 0.0), _ => Vec2::new(0.0, sy) };
        let position = obstacle.position_at(0.0);
        let at_position = separation_prepared(&prep, &obstacle, position);
        let got = nearest_on_sweep(&prep, &obstacle, position, sweep, samples, at_position);
        let want = every_pose(&prep, &obstacle, position, sweep, samples);
        let bits = |s: &super::Separation| [
            s.distance, s.penetration, s.point_on_link.x, s.point_on_link.y,
            s.point_on_obstacle.x, s.point_on_obstacle.y, s.normal.x, s.normal.y,
        ].map(f64::to_bits);
        prop_assert_eq!(bits(&got), bits(&want));
    }
}
