//! Self-collision of the two-link arm: link 2 folding through link 1 (docs/design.md section 6).
//!
//! The paper's arm has no joint limits, so reactive avoidance can spin link 2 through
//! link 1. Both links are capsules of radius `r` (m) around their axes. At the elbow the
//! two capsules always overlap (they share the joint), so the check leaves out the part
//! of link 2 within `exclusion` (m) of the elbow:
//!
//! ```text
//! self-collision  <=>  dist( [elbow + exclusion u2, tip], [base, elbow] ) < 2 r
//! ```
//!
//! with `u2` the unit direction of link 2. The signed separation is that segment distance
//! minus `2 r` (negative = depth of the overlap, m).
//!
//! With the interior elbow angle `alpha = pi - |q2|` (q2 wrapped to `(-pi, pi]`), a point of
//! link 2 at distance `s` from the elbow lies `s sin(alpha)` from link 1's axis (when its
//! foot falls on link 1), so the check fires once `exclusion * sin(alpha) < 2 r`, i.e. for
//! `|q2| > pi - asin(2 r / exclusion)`. The default exclusion,
//! [`DEFAULT_EXCLUSION_RADII`] = 6 radii (0.3 m for the paper's 0.05 m links), flags folds
//! beyond `|q2| = pi - asin(1/3) = 160.5 deg`, and a crossing of `q2 = +-pi` (link 2 lying
//! on link 1) always. An exclusion of at least `l2` disables the check; with
//! `l1 < exclusion - 2 r` link 2 can fold over the base without being flagged.
//!
//! Cost: four point-segment distances and an intersection test, about 10 ns; no allocation.

use crate::model::state::{Point, Vec2};

/// Default length of link 2 left out at the elbow, in capsule radii (module docs).
pub const DEFAULT_EXCLUSION_RADII: f64 = 6.0;

/// Distance (m) from `p` to the segment `a`-`b` (a point when `a == b`).
#[inline]
pub fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let s = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * s)).norm()
}

#[inline]
fn orient(a: Point, b: Point, c: Point) -> f64 {
    let (u, v): (Vec2, Vec2) = (b - a, c - a);
    u.x * v.y - u.y * v.x
}

/// Distance (m) between the segments `a0`-`a1` and `b0`-`b1` in the plane: 0 when they
/// intersect or touch, else the smallest of the four endpoint-to-segment distances (the
/// closest pair of two disjoint segments always involves an endpoint).
pub fn segment_segment_distance(a0: Point, a1: Point, b0: Point, b1: Point) -> f64 {
    let d1 = orient(b0, b1, a0);
    let d2 = orient(b0, b1, a1);
    let d3 = orient(a0, a1, b0);
    let d4 = orient(a0, a1, b1);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return 0.0;
    }
    point_segment_distance(a0, b0, b1)
        .min(point_segment_distance(a1, b0, b1))
        .min(point_segment_distance(b0, a0, a1))
        .min(point_segment_distance(b1, a0, a1))
}

/// Signed separation (m) of link 2 (without its first `exclusion` m from the elbow) from
/// link 1, both capsules of `radius` (module docs): the gap when positive, minus the
/// overlap depth when negative. `f64::INFINITY` when `exclusion >= l2` (nothing left to
/// check). `segments = [(base, elbow), (elbow, tip)]` (m).
pub fn self_separation(segments: &[(Point, Point); 2], radius: f64, exclusion: f64) -> f64 {
    let (base, elbow) = segments[0];
    let (_, tip) = segments[1];
    let link2 = tip - elbow;
    let l2 = link2.norm();
    if exclusion.is_nan() || exclusion >= l2 {
        return f64::INFINITY;
    }
    let start = elbow + link2 * (exclusion / l2);
    segment_segment_distance(start, tip, base, elbow) - 2.0 * radius
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::arm::TwoLinkArm;
    use core::f64::consts::PI;

    #[test]
    fn segment_distance_cases() {
        let p = Point::new;
        // Crossing.
        assert_eq!(
            segment_segment_distance(p(-1., 0.), p(1., 0.), p(0., -1.), p(0., 1.)),
            0.0
        );
        // Parallel, 1 apart.
        let d = segment_segment_distance(p(0., 0.), p(1., 0.), p(0., 1.), p(1., 1.));
        assert!((d - 1.0).abs() < 1e-15);
        // T shape, endpoint 0.5 above.
        let d = segment_segment_distance(p(-1., 0.), p(1., 0.), p(0., 0.5), p(0., 2.));
        assert!((d - 0.5).abs() < 1e-15);
    }

    #[test]
    fn paper_arm_fires_beyond_160_degrees_only() {
        let arm = TwoLinkArm::paper();
        let r = arm.radius();
        let excl = DEFAULT_EXCLUSION_RADII * r;
        let threshold = PI - (2.0 * r / excl).asin();
        for &q1 in &[-1.0, 0.0, 0.7] {
            for &(q2, hit) in &[
                (0.0, false),
                (2.0, false),
                (threshold - 0.01, false),
                (threshold + 0.01, true),
                (PI, true),
                (-PI + 0.001, true),
                (-(threshold - 0.01), false),
            ] {
                let seg = arm.link_segments(Vec2::new(q1, q2));
                let s = self_separation(&seg, r, excl);
                assert_eq!(s < 0.0, hit, "q = ({q1}, {q2}): separation {s}");
            }
        }
    }

    #[test]
    fn exclusion_longer_than_link_disables() {
        let arm = TwoLinkArm::paper();
        let seg = arm.link_segments(Vec2::new(0.0, PI));
        assert_eq!(self_separation(&seg, 0.05, 1.0), f64::INFINITY);
    }
}
