//! Laws of sensing (proximity.rs): nearest obstacle per link and per joint, the side
//! rule of docs/design.md sections 1 and 3, and eq. (11)'s signed clipped distance.

use std::f64::consts::PI;

use arm_dyn::geometry::capsule::LinkCapsule;
use arm_dyn::geometry::distance::capsule_obstacle;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::geometry::proximity::{
    joint_distances, link_clearances, nearest_to_capsule, nearest_to_point, sense, side,
    signed_clipped_distance, JointDistance, Proximity,
};
use arm_dyn::geometry::separation::Separation;
use arm_dyn::{Point, Vec2};
use proptest::prelude::*;

use crate::{disk, pt};

const L1: f64 = 0.8938;
const L2: f64 = 0.9;
const R: f64 = 0.05;

/// docs/design.md section 1: elbow = l1 (sin q1, -cos q1), tip = elbow + l2 (sin(q1+q2), -cos(q1+q2)).
fn segments(q1: f64, q2: f64) -> [(Point, Point); 2] {
    let base = pt(0.0, 0.0);
    let elbow = pt(L1 * q1.sin(), -L1 * q1.cos());
    let tip = elbow + Vec2::new(L2 * (q1 + q2).sin(), -L2 * (q1 + q2).cos());
    [(base, elbow), (elbow, tip)]
}

fn joints(segs: &[(Point, Point); 2], obstacles: &[Obstacle]) -> [Option<JointDistance>; 2] {
    joint_distances(segs, &sense(segs, R, obstacles, 0.0, f64::INFINITY))
}

#[test]
fn side_sign_on_hand_made_configurations() {
    // Arm hanging straight down (q = 0). A positive torque at joint 1 turns the arm
    // counter-clockwise about the base: the elbow moves along d/dq1 [l1 sin q1, -l1 cos q1]
    // = l1 (cos q1, sin q1) = (+l1, 0), toward +x. An obstacle at x > 0 beside link 1 is
    // therefore on the LEFT: p = (0, -0.5), o - p = (+0.4, 0),
    // cross(p - J, o - p) = 0 * 0 - (-0.5) * 0.4 = +0.2 > 0 -> side = -1 (d < 0).
    let down = segments(0.0, 0.0);
    let [j1, j2] = joints(&down, &[disk(0.5, -0.5, 0.1)]);
    let j1 = j1.unwrap();
    assert_eq!((j1.side, j1.link, j1.obstacle), (-1.0, 0, 0));
    assert!((j1.clearance - (0.5 - 0.1 - R)).abs() < 1e-12);
    assert!((j1.point_on_link - pt(0.0, -0.5)).norm() < 1e-12);
    assert!((j1.point_on_obstacle - pt(0.4, -0.5)).norm() < 1e-12);
    // Joint 2 sees the same disk from link 2 (nearest point = the elbow = its axis):
    // p - J = 0, so the link direction (0, -1) stands in: cross((0,-1), n) with n pointing
    // up and right is > 0 -> left, the side toward which link 2 swings under +torque 2.
    assert_eq!(j2.unwrap().side, -1.0);
    // Mirror image: obstacle at x < 0 -> right (+1).
    let [j1, _] = joints(&down, &[disk(-0.5, -0.5, 0.1)]);
    assert_eq!(j1.unwrap().side, 1.0);

    // Link 2 horizontal to the right (q1 = pi/2, q2 = 0): +torque 2 lifts the tip
    // (rot90(tip - elbow) = (0, +l2)), so an obstacle above link 2 is on the left.
    let flat = segments(PI / 2.0, 0.0);
    let [_, j2] = joints(&flat, &[disk(1.3, 0.3, 0.1)]);
    let j2 = j2.unwrap();
    assert_eq!((j2.side, j2.link), (-1.0, 1));
    let [_, j2] = joints(&flat, &[disk(1.3, -0.3, 0.1)]);
    assert_eq!(j2.unwrap().side, 1.0);
    // The same obstacle above link 2 seen by joint 1 is also on its left (the whole arm
    // turns counter-clockwise, lifting link 2).
    let [j1, _] = joints(&flat, &[disk(1.3, 0.3, 0.1)]);
    assert_eq!((j1.unwrap().side, j1.unwrap().link), (-1.0, 1));

    // An obstacle beyond the elbow's back end for joint 2 (closest point = elbow = J):
    // link 2 points +x, the obstacle is up and behind: cross((1, 0), n) = n.y > 0 -> left.
    let [_, j2] = joints(&flat, &[disk(0.5, 0.4, 0.1)]);
    let j2 = j2.unwrap();
    assert_eq!(j2.point_on_link, flat[1].0);
    assert_eq!(j2.side, -1.0);

    // Straight along the ray from the joint through p (below the hanging tip): the
    // cross product is exactly 0, documented choice: right (+1).
    let [j1, j2] = joints(&down, &[disk(0.0, -2.5, 0.1)]);
    assert_eq!((j1.unwrap().side, j2.unwrap().side), (1.0, 1.0));

    // Overlapping: the capsule overlaps the disk whose centre is just right of the axis
    // (axis inside the disk): still left, by the normal.
    let [j1, _] = joints(&down, &[disk(0.02, -0.5, 0.1)]);
    let j1 = j1.unwrap();
    assert_eq!((j1.side, j1.clearance), (-1.0, 0.0));
    // A box straddling link 1, mostly on its right (x > 0) side: the minimum translation
    // moves the link to -x, the obstacle is on the left.
    let b = Obstacle::boxed(pt(0.05, -0.5), Vec2::new(0.1, 0.1), 0.0).unwrap();
    let [j1, _] = joints(&down, &[b]);
    assert_eq!(j1.unwrap().side, -1.0);

    // The `side` helper on its own.
    let link = (pt(0.0, 0.0), pt(1.0, 0.0));
    assert_eq!(
        side(pt(0.0, 0.0), &link, pt(0.5, 0.0), Vec2::new(0.0, 1.0)),
        -1.0
    );
    assert_eq!(
        side(pt(0.0, 0.0), &link, pt(0.5, 0.0), Vec2::new(0.0, -1.0)),
        1.0
    );
}

fn arb_obstacle() -> impl Strategy<Value = Obstacle> {
    let c = (-2.0..2.0f64, -2.3..1.0f64);
    prop_oneof![
        (c.clone(), 0.05..0.3f64).prop_map(|((x, y), r)| disk(x, y, r)),
        (c.clone(), 0.03..0.3f64, 0.03..0.3f64, -PI..PI).prop_map(|((x, y), hx, hy, a)| {
            Obstacle::boxed(pt(x, y), Vec2::new(hx, hy), a).unwrap()
        }),
        (c, 3usize..7, 0.05..0.3f64, 0.0..1.0f64).prop_map(|((x, y), n, s, ph)| {
            let v: Vec<Point> = (0..n)
                .map(|i| {
                    let a = 2.0 * PI * (i as f64 + ph) / n as f64;
                    pt(s * a.cos(), s * a.sin())
                })
                .collect();
            Obstacle::polygon(pt(x, y), v).unwrap()
        }),
    ]
}

/// The mirror image x -> -x of an obstacle: disk centre mirrored, box angle negated,
/// polygon vertices mirrored and reversed (to stay counter-clockwise).
fn mirror(o: &Obstacle) -> Obstacle {
    let c = o.center();
    let mc = pt(-c.x, c.y);
    match o.shape() {
        Shape::Disk { radius } => Obstacle::disk(mc, *radius).unwrap(),
        Shape::Box {
            half_extents,
            angle,
        } => Obstacle::boxed(mc, *half_extents, -angle).unwrap(),
        Shape::Polygon { vertices } => Obstacle::polygon(
            mc,
            vertices
                .iter()
                .rev()
                .map(|v| pt(-v.x, v.y))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    }
}

/// True when the nearest choice is unambiguous: the best separation (per link and the
/// joint-1 choice between links) beats the runner-up by `margin`.
fn unambiguous(segs: &[(Point, Point); 2], obstacles: &[Obstacle], margin: f64) -> bool {
    let mut best_per_link = [f64::INFINITY; 2];
    for (k, s) in segs.iter().enumerate() {
        let cap = LinkCapsule::from_segment(s, R);
        let mut d: Vec<f64> = obstacles
            .iter()
            .map(|o| capsule_obstacle(&cap, o, 0.0).signed_distance())
            .collect();
        d.sort_by(f64::total_cmp);
        if d.len() > 1 && d[1] - d[0] < margin {
            return false;
        }
        best_per_link[k] = d[0];
    }
    (best_per_link[0] - best_per_link[1]).abs() >= margin
}

/// The cross product behind the side is clearly non-zero (not the documented tie).
fn clear_side(segs: &[(Point, Point); 2], jd: &JointDistance, joint: usize) -> bool {
    let j = segs[joint].0;
    let lever = jd.point_on_link - j;
    let lever = if lever.norm() < 1e-9 {
        segs[jd.link].1 - segs[jd.link].0
    } else {
        lever
    };
    let n = jd.point_on_obstacle - jd.point_on_link;
    n.norm() > 1e-6 && lever.perp(&n).abs() > 1e-6 * lever.norm() * n.norm()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// Mirroring arm (q -> -q) and obstacles (x -> -x) keeps every clearance and flips
    /// every side.
    #[test]
    fn mirroring_the_scene_flips_the_side(
        q1 in -PI..PI, q2 in -2.5..2.5f64, obstacles in prop::collection::vec(arb_obstacle(), 1..4),
    ) {
        let segs = segments(q1, q2);
        prop_assume!(unambiguous(&segs, &obstacles, 1e-6));
        let mirrored: Vec<Obstacle> = obstacles.iter().map(mirror).collect();
        let msegs = segments(-q1, -q2);
        let (a, b) = (joints(&segs, &obstacles), joints(&msegs, &mirrored));
        for joint in 0..2 {
            let (Some(a), Some(b)) = (a[joint], b[joint]) else {
                prop_assert!(a[joint].is_none() && b[joint].is_none());
                continue;
            };
            prop_assert_eq!((a.link, a.obstacle), (b.link, b.obstacle));
            prop_assert!((a.clearance - b.clearance).abs() < 1e-9, "{:?} vs {:?}", a, b);
            if a.clearance > 1e-6 && clear_side(&segs, &a, joint) {
                prop_assert_eq!(a.side, -b.side, "joint {}: {:?} vs {:?}", joint + 1, a, b);
            }
        }
    }

    /// The side predicts how a small positive joint rotation changes the distance: on
    /// the left (-1) it shrinks, on the right (+1) it grows (first-order: d(dist)/d(theta)
    /// = -cross(p - J, n)).
    #[test]
    fn side_matches_small_rotation_oracle(
        q1 in -PI..PI, q2 in -2.5..2.5f64, obstacles in prop::collection::vec(arb_obstacle(), 1..4),
    ) {
        let segs = segments(q1, q2);
        let jds = joints(&segs, &obstacles);
        let h = 1e-5;
        for joint in 0..2 {
            let Some(jd) = jds[joint] else { continue };
            if jd.clearance <= 1e-4 {
                continue;
            }
            let distance_after = |theta: f64| {
                let (s, c) = theta.sin_cos();
                let j = segs[joint].0;
                let turn = |p: Point| j + Vec2::new(c * (p - j).x - s * (p - j).y, s * (p - j).x + c * (p - j).y);
                let seg = segs[jd.link];
                // Joint 1 turns both links about the base; joint 2 turns link 2 about the elbow.
                let cap = LinkCapsule::new(turn(seg.0), turn(seg.1), R);
                capsule_obstacle(&cap, &obstacles[jd.obstacle], 0.0).distance
            };
            let (plus, minus) = (distance_after(h) - jd.clearance, jd.clearance - distance_after(-h));
            // Only where the first-order change is clear and consistent on both sides.
            if plus.abs() > 1e-3 * h && minus.abs() > 1e-3 * h && plus.signum() == minus.signum() {
                let expected = if plus < 0.0 { -1.0 } else { 1.0 };
                prop_assert_eq!(jd.side, expected, "joint {}: {:?}, change {} {}", joint + 1, jd, plus, minus);
            }
        }
    }

    /// `sense` (ranks boxes and polygons by bounding circle, skips what a lower bound rules
    /// out, computes the likely winner in full once) finds the same nearest obstacle, with
    /// the same whole separation, as the plain loop over all obstacles in index order,
    /// with or without a sensing range, under every kind of motion and with exact ties
    /// (a repeated obstacle: the lower index wins); and `nearest_to_capsule` agrees.
    #[test]
    fn sense_matches_brute_force(
        q1 in -PI..PI, q2 in -2.5..2.5f64, obstacles in prop::collection::vec(arb_obstacle(), 0..8),
        range in prop_oneof![Just(f64::INFINITY), 0.0..1.0f64], t in 0.0..3.0f64,
        repeat in prop::option::of(0usize..8),
    ) {
        let mut obstacles: Vec<Obstacle> = obstacles
            .into_iter()
            .enumerate()
            .map(|(i, o)| {
                let c = o.position_at(0.0);
                let motion = match i % 4 {
                    0 => Motion::Static,
                    1 => Motion::constant_velocity(Vec2::new(0.1, 0.2)).unwrap(),
                    2 => Motion::circular(c, 0.2, 1.5, 0.3).unwrap(),
                    _ => Motion::waypoints(vec![0.0, 1.0, 2.5], vec![c, c + Vec2::new(0.3, -0.2), c])
                        .unwrap(),
                };
                o.with_motion(motion).unwrap()
            })
            .collect();
        if let Some(r) = repeat.filter(|&r| r < obstacles.len()) {
            let o = obstacles[r].clone();
            obstacles.push(o);
        }
        let segs = segments(q1, q2);
        let got = sense(&segs, R, &obstacles, t, range);
        for (k, s) in segs.iter().enumerate() {
            let cap = LinkCapsule::from_segment(s, R);
            let mut best: Option<(usize, Separation)> = None;
            for (i, o) in obstacles.iter().enumerate() {
                let sep = capsule_obstacle(&cap, o, t);
                if sep.distance <= range
                    && best.is_none_or(|(_, b)| sep.signed_distance() < b.signed_distance())
                {
                    best = Some((i, sep));
                }
            }
            let got_k = got.links[k].map(|l| (l.obstacle, l.separation));
            prop_assert_eq!(got_k, best);
            prop_assert_eq!(nearest_to_capsule(&cap, &obstacles, t, range), got.links[k]);
        }
    }
}

#[test]
fn signed_clipped_distance_keeps_signed_zero() {
    let jd = |clearance: f64, side: f64| JointDistance {
        clearance,
        side,
        link: 0,
        obstacle: 0,
        point_on_link: pt(0.0, 0.0),
        point_on_obstacle: pt(0.0, 0.0),
    };
    let d_a = 0.15;
    // Beyond d_a: side * (d_o - d_a).
    assert!((signed_clipped_distance(&jd(0.4, -1.0), d_a) + 0.25).abs() < 1e-15);
    assert!((signed_clipped_distance(&jd(0.4, 1.0), d_a) - 0.25).abs() < 1e-15);
    // Within d_a, touching, overlapping: zero with the side's sign bit.
    for clearance in [0.1, d_a, 0.0] {
        let left = signed_clipped_distance(&jd(clearance, -1.0), d_a);
        let right = signed_clipped_distance(&jd(clearance, 1.0), d_a);
        assert_eq!(left, 0.0);
        assert_eq!(right, 0.0);
        assert!(left.is_sign_negative(), "left at {clearance}: {left}");
        assert!(right.is_sign_positive(), "right at {clearance}: {right}");
    }
    // End to end: an obstacle on link 1's left within d_a gives -0.0.
    let down = segments(0.0, 0.0);
    let [j1, _] = joints(&down, &[disk(0.2, -0.5, 0.05)]);
    let d = signed_clipped_distance(&j1.unwrap(), d_a);
    assert!(d == 0.0 && d.is_sign_negative());
    let [j1, _] = joints(&down, &[disk(-0.2, -0.5, 0.05)]);
    let d = signed_clipped_distance(&j1.unwrap(), d_a);
    assert!(d == 0.0 && d.is_sign_positive());
}

#[test]
fn joint2_ignores_link1() {
    // Hanging arm. Obstacle 0 right beside link 1 (clearance 0.05), obstacle 1 farther
    // from link 2 (clearance 0.25) on the other side.
    let down = segments(0.0, 0.0);
    let near_link1 = disk(0.2, -0.2, 0.1);
    let near_link2 = disk(-0.45, -1.4, 0.15);
    let obstacles = [near_link1, near_link2];
    let [j1, j2] = joints(&down, &obstacles);
    let (j1, j2) = (j1.unwrap(), j2.unwrap());
    assert_eq!((j1.link, j1.obstacle, j1.side), (0, 0, -1.0));
    assert!((j1.clearance - 0.05).abs() < 1e-12);
    assert_eq!((j2.link, j2.obstacle, j2.side), (1, 1, 1.0));
    assert!((j2.clearance - 0.25).abs() < 1e-12);
    // Only the link-1 obstacle: joint 1 sees it, joint 2 sees it from link 2 (farther),
    // and with a sensing range that excludes it from link 2, nothing.
    let only = [disk(0.2, -0.2, 0.1)];
    let p = sense(&down, R, &only, 0.0, 0.3);
    assert!(p.links[0].is_some() && p.links[1].is_none());
    let [j1, j2] = joint_distances(&down, &p);
    assert_eq!(j1.unwrap().link, 0);
    assert!(j2.is_none());
    // Joint 1 takes link 2's obstacle when it is the nearer one.
    let [j1, _] = joints(&down, &[disk(0.3, -0.4, 0.1), disk(0.2, -1.5, 0.1)]);
    assert_eq!((j1.unwrap().link, j1.unwrap().obstacle), (1, 1));
}

#[test]
fn sensing_range_and_empty_scenes() {
    let down = segments(0.0, 0.0);
    assert_eq!(
        sense(&down, R, &[], 0.0, f64::INFINITY),
        Proximity::default()
    );
    assert_eq!(joint_distances(&down, &Proximity::default()), [None, None]);
    // Beyond the range: not sensed; overlapping: always sensed, even with range 0.
    let far = [disk(1.5, -0.5, 0.1)];
    assert_eq!(sense(&down, R, &far, 0.0, 1.0), Proximity::default());
    assert!(sense(&down, R, &far, 0.0, 1.36).links[0].is_some());
    let touching = [disk(0.1, -0.5, 0.1)];
    assert!(sense(&down, R, &touching, 0.0, 0.0).links[0].is_some());
    // Ties go to the lower index.
    let twins = [disk(0.5, -0.5, 0.1), disk(-0.5, -0.5, 0.1)];
    assert_eq!(
        sense(&down, R, &twins, 0.0, f64::INFINITY).links[0]
            .unwrap()
            .obstacle,
        0
    );
}

#[test]
fn clearance_helpers_for_metrics() {
    let down = segments(0.0, 0.0);
    let tip = down[1].1;
    let obstacles = [disk(0.5, -0.5, 0.1), disk(0.0, -2.5, 0.2)];
    let n = nearest_to_point(tip, &obstacles, 0.0).unwrap();
    assert_eq!(n.obstacle, 1);
    assert!((n.separation.distance - (2.5 - (L1 + L2) - 0.2)).abs() < 1e-12);
    assert!(nearest_to_point(tip, &[], 0.0).is_none());
    let c = link_clearances(&down, R, &obstacles, 0.0);
    assert!((c[0] - (0.5 - 0.1 - R)).abs() < 1e-12);
    assert!((c[1] - (2.5 - (L1 + L2) - 0.2 - R)).abs() < 1e-12);
    assert_eq!(link_clearances(&down, R, &[], 0.0), [f64::INFINITY; 2]);
}
