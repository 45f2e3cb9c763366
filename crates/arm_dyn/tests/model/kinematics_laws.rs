//! Laws of the arm's forward kinematics and Jacobians (docs/design.md section 1 frames).

use std::f64::consts::{FRAC_PI_2, PI};

use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::model::kinematics::Link;
use arm_dyn::{Mat2, Point, Vec2};
use proptest::prelude::*;

use crate::{angles, max_abs};

fn arms() -> impl Strategy<Value = TwoLinkArm> {
    (0.1..2.0f64, 0.1..2.0f64)
        .prop_map(|(l1, l2)| TwoLinkArm::paper().with_lengths([l1, l2]).unwrap())
}

fn close(a: Point, b: Point) -> bool {
    (a - b).norm() < 1e-12
}

/// Central-difference Jacobian of a point function.
fn fd_jacobian(f: impl Fn(Vec2) -> Point, q: Vec2) -> Mat2 {
    let eps = 1e-6;
    let col = |e: Vec2| (f(q + e * eps) - f(q - e * eps)) / (2.0 * eps);
    Mat2::from_columns(&[col(Vec2::x()), col(Vec2::y())])
}

#[test]
fn forward_kinematics_at_known_angles() {
    let arm = TwoLinkArm::paper();
    let (l1, l2) = (arm.l1(), arm.l2());
    assert!((l1 - 1.01 / 1.13).abs() < 1e-15 && l2 == 0.9);
    // Hanging straight down.
    assert!(close(arm.elbow(Vec2::zeros()), Point::new(0.0, -l1)));
    assert!(close(arm.tip(Vec2::zeros()), Point::new(0.0, -(l1 + l2))));
    // q1 = +90 deg (counter-clockwise from down): pointing right, along +x.
    assert!(close(
        arm.tip(Vec2::new(FRAC_PI_2, 0.0)),
        Point::new(l1 + l2, 0.0)
    ));
    // q1 = -90 deg: pointing left.
    assert!(close(
        arm.tip(Vec2::new(-FRAC_PI_2, 0.0)),
        Point::new(-(l1 + l2), 0.0)
    ));
    // Straight up.
    assert!(close(arm.tip(Vec2::new(PI, 0.0)), Point::new(0.0, l1 + l2)));
    // Elbow bent +90 deg: link 2 points right from a hanging link 1.
    assert!(close(
        arm.tip(Vec2::new(0.0, FRAC_PI_2)),
        Point::new(l2, -l1)
    ));
    // Folded back onto link 1.
    assert!(close(
        arm.tip(Vec2::new(0.0, PI)),
        Point::new(0.0, -(l1 - l2))
    ));
    assert!((arm.reach() - (l1 + l2)).abs() < 1e-15);
}

proptest! {
    #[test]
    fn link_lengths_are_preserved(arm in arms(), q in angles()) {
        let [(base, elbow), (elbow2, tip)] = arm.link_segments(q);
        prop_assert_eq!(base, Point::origin());
        prop_assert_eq!(elbow, elbow2);
        prop_assert!(close(elbow, arm.elbow(q)));
        prop_assert!(close(tip, arm.tip(q)));
        prop_assert!(((elbow - base).norm() - arm.l1()).abs() < 1e-12);
        prop_assert!(((tip - elbow).norm() - arm.l2()).abs() < 1e-12);
        prop_assert!(close(arm.link_origin(q, Link::First), base));
        prop_assert!(close(arm.link_origin(q, Link::Second), elbow));
        prop_assert!(close(arm.point_on_link(q, Link::First, arm.l1()), elbow));
        prop_assert!(close(arm.point_on_link(q, Link::Second, 0.0), elbow));
        prop_assert!(close(arm.point_on_link(q, Link::Second, arm.l2()), tip));
    }

    #[test]
    fn link_angles_follow_the_convention(arm in arms(), q in angles()) {
        // Link 1 at absolute angle q1 from the downward vertical, link 2 at q1 + q2.
        let [(base, elbow), (_, tip)] = arm.link_segments(q);
        let d1 = (elbow - base) / arm.l1();
        let d2 = (tip - elbow) / arm.l2();
        prop_assert!((d1 - Vec2::new(q.x.sin(), -q.x.cos())).norm() < 1e-12);
        prop_assert!((d2 - Vec2::new((q.x + q.y).sin(), -(q.x + q.y).cos())).norm() < 1e-12);
    }

    #[test]
    fn tip_jacobian_matches_finite_differences(arm in arms(), q in angles()) {
        let j = arm.tip_jacobian(q);
        let fd = fd_jacobian(|q| arm.tip(q), q);
        prop_assert!(max_abs(&(j - fd)) < 1e-8, "J = {}, finite differences {}", j, fd);
        // det J = l1 l2 sin q2.
        prop_assert!((j.determinant() - arm.l1() * arm.l2() * q.y.sin()).abs() < 1e-12);
    }

    #[test]
    fn point_jacobian_matches_finite_differences(arm in arms(), q in angles(), frac in 0.0..=1.0f64) {
        for link in Link::ALL {
            let s = frac * arm.lengths()[link.index()];
            let j = arm.point_jacobian(q, link, s);
            let fd = fd_jacobian(|q| arm.point_on_link(q, link, s), q);
            prop_assert!(max_abs(&(j - fd)) < 1e-8, "{:?}: J = {}, finite differences {}", link, j, fd);
            // The same point given by position.
            let p = arm.point_on_link(q, link, s);
            prop_assert!(max_abs(&(arm.attached_point_jacobian(q, link, p) - j)) < 1e-12);
        }
        // Link 1 points do not move with q2.
        let j1 = arm.point_jacobian(q, Link::First, frac * arm.l1());
        prop_assert_eq!(j1.column(1).into_owned(), Vec2::zeros());
    }

    #[test]
    fn attached_point_jacobian_matches_a_rigidly_carried_offset_point(
        arm in arms(), q in angles(), frac in 0.0..=1.0f64, off in -0.2..0.2f64,
    ) {
        // A point off the centre line (e.g. on the capsule surface), carried rigidly by the link.
        for link in Link::ALL {
            let s = frac * arm.lengths()[link.index()];
            let carried = |q: Vec2| {
                let dir = (arm.point_on_link(q, link, s + 1.0) - arm.point_on_link(q, link, s)).normalize();
                let normal = Vec2::new(-dir.y, dir.x);
                arm.point_on_link(q, link, s) + normal * off
            };
            let j = arm.attached_point_jacobian(q, link, carried(q));
            let fd = fd_jacobian(carried, q);
            prop_assert!(max_abs(&(j - fd)) < 1e-8, "{:?}: J = {}, finite differences {}", link, j, fd);
        }
    }

    #[test]
    fn tip_velocity_is_jacobian_times_qdot(arm in arms(), q in angles(),
        qdot in (-5.0..5.0f64, -5.0..5.0f64).prop_map(|(a, b)| Vec2::new(a, b))) {
        let eps = 1e-6;
        let fd = (arm.tip(q + qdot * eps) - arm.tip(q - qdot * eps)) / (2.0 * eps);
        prop_assert!((arm.tip_velocity(q, qdot) - fd).norm() < 1e-7 * (1.0 + qdot.norm()));
    }
}

#[test]
fn link_indices_round_trip() {
    for link in Link::ALL {
        assert_eq!(Link::try_from(link.index()), Ok(link));
    }
    assert!(Link::try_from(2).is_err());
}
