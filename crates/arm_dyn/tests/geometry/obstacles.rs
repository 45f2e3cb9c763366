//! Laws of obstacles and their motions (obstacle.rs, motion.rs): where an obstacle is
//! at time t, how fast it moves, and which parameters are rejected.

use std::f64::consts::PI;

use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, Shape};
use arm_dyn::{ArmError, Point, Vec2};
use proptest::prelude::*;

use crate::{close_pt, pt};

#[test]
fn static_obstacle_stays_at_its_center() {
    let o = Obstacle::boxed(pt(0.739, -1.531), Vec2::new(0.25, 0.08), 0.4).unwrap();
    for t in [-3.0, 0.0, 1.0, 1e6] {
        assert_eq!(o.pose_at(t), (pt(0.739, -1.531), 0.4));
        assert_eq!(o.velocity_at(t), Vec2::zeros());
    }
    assert_eq!(o.center(), pt(0.739, -1.531));
    assert_eq!(o.motion(), &Motion::Static);
    assert!(matches!(o.shape(), Shape::Box { .. }));
    assert_eq!(
        Obstacle::disk(pt(1.0, 1.0), 0.2).unwrap().pose_at(3.0).1,
        0.0
    );
    assert!((o.bounding_radius() - Vec2::new(0.25, 0.08).norm()).abs() < 1e-15);
}

/// The collision data's bounding radius (built from the shape's parameters) is bit for
/// bit the shape's own.
#[test]
fn precomputed_bounding_radius_is_the_shapes() {
    let shapes = [
        Shape::Disk { radius: 0.123 },
        Shape::Box {
            half_extents: Vec2::new(0.25, 0.08),
            angle: 0.4,
        },
        Shape::Polygon {
            vertices: vec![
                pt(-0.1, -0.2),
                pt(0.3, -0.05),
                pt(0.2, 0.31),
                pt(-0.17, 0.1),
            ],
        },
    ];
    for shape in shapes {
        let o = Obstacle::new(pt(0.7, -1.5), shape.clone()).unwrap();
        assert_eq!(
            o.bounding_radius().to_bits(),
            shape.bounding_radius().to_bits()
        );
    }
}

#[test]
fn constant_velocity_moves_start_plus_v_t() {
    // Case 2's moving disk: from (-0.5, -2.6) up at 0.3 m/s.
    let v = Vec2::new(0.0, 0.3);
    let o = Obstacle::disk(pt(-0.5, -2.6), 0.12)
        .unwrap()
        .with_motion(Motion::constant_velocity(v).unwrap())
        .unwrap();
    assert_eq!(o.position_at(0.0), pt(-0.5, -2.6));
    assert!(close_pt(o.position_at(5.0), pt(-0.5, -1.1), 1e-12));
    assert!(close_pt(o.position_at(-1.0), pt(-0.5, -2.9), 1e-12));
    assert_eq!(o.velocity_at(7.0), v);
    let w = Vec2::new(-0.2, 0.7);
    let m = Motion::constant_velocity(w).unwrap();
    assert!(close_pt(
        m.position_at(pt(1.0, 2.0), 2.5),
        pt(1.0 - 0.5, 2.0 + 1.75),
        1e-12
    ));
}

#[test]
fn waypoints_interpolate_linearly_and_hold_the_ends() {
    let m = Motion::waypoints(
        vec![1.0, 3.0, 4.0],
        vec![pt(0.0, 0.0), pt(2.0, 0.0), pt(2.0, 2.0)],
    )
    .unwrap();
    let start = pt(9.0, 9.0); // ignored: the path is absolute
                              // Holds the first point before the start, the last after the end.
    assert_eq!(m.position_at(start, -5.0), pt(0.0, 0.0));
    assert_eq!(m.position_at(start, 1.0), pt(0.0, 0.0));
    assert_eq!(m.position_at(start, 4.0), pt(2.0, 2.0));
    assert_eq!(m.position_at(start, 100.0), pt(2.0, 2.0));
    // Linear in between, continuous at the waypoints.
    assert!(close_pt(m.position_at(start, 2.0), pt(1.0, 0.0), 1e-15));
    assert_eq!(m.position_at(start, 3.0), pt(2.0, 0.0));
    assert!(close_pt(
        m.position_at(start, 3.0 - 1e-9),
        pt(2.0, 0.0),
        1e-8
    ));
    assert!(close_pt(m.position_at(start, 3.5), pt(2.0, 1.0), 1e-15));
    // Velocity: the active segment's slope (right derivative), zero outside.
    assert_eq!(m.velocity_at(0.0), Vec2::zeros());
    assert_eq!(m.velocity_at(2.0), Vec2::new(1.0, 0.0));
    assert_eq!(m.velocity_at(3.0), Vec2::new(0.0, 2.0));
    assert_eq!(m.velocity_at(4.0), Vec2::zeros());
    // A single waypoint: holds it forever.
    let one = Motion::waypoints(vec![2.0], vec![pt(1.0, -1.0)]).unwrap();
    for t in [0.0, 2.0, 5.0] {
        assert_eq!(one.position_at(start, t), pt(1.0, -1.0));
        assert_eq!(one.velocity_at(t), Vec2::zeros());
    }
    // Through an obstacle.
    let o = Obstacle::disk(pt(0.0, 0.0), 0.1)
        .unwrap()
        .with_motion(m)
        .unwrap();
    assert!(close_pt(o.position_at(2.0), pt(1.0, 0.0), 1e-15));
}

#[test]
fn circular_motion_keeps_its_radius_and_phase() {
    let (c, r, w, phase) = (pt(0.5, -1.0), 0.4, 0.8, 0.3);
    let m = Motion::circular(c, r, w, phase).unwrap();
    let start = pt(0.0, 0.0); // ignored
    let p0 = m.position_at(start, 0.0);
    assert!(close_pt(
        p0,
        c + Vec2::new(phase.cos(), phase.sin()) * r,
        1e-15
    ));
    // A quarter period later it is 90 degrees further, counter-clockwise.
    let p1 = m.position_at(start, PI / 2.0 / w);
    let q = phase + PI / 2.0;
    assert!(close_pt(p1, c + Vec2::new(q.cos(), q.sin()) * r, 1e-12));
    for i in 0..1000 {
        let t = f64::from(i) * 0.037 - 5.0;
        let p = m.position_at(start, t);
        assert!(((p - c).norm() - r).abs() < 1e-12, "t {t}");
        let v = m.velocity_at(t);
        assert!((v.norm() - r * w).abs() < 1e-12);
        assert!(v.dot(&(p - c)).abs() < 1e-12, "tangent");
        assert!((p - c).perp(&v) > 0.0, "counter-clockwise for w > 0");
    }
}

fn arb_motion() -> impl Strategy<Value = Motion> {
    prop_oneof![
        Just(Motion::Static),
        (-1.0..1.0f64, -1.0..1.0f64)
            .prop_map(|(x, y)| Motion::constant_velocity(Vec2::new(x, y)).unwrap()),
        prop::collection::vec((0.1..2.0f64, -2.0..2.0f64, -2.0..2.0f64), 1..6).prop_map(|steps| {
            let mut t = -1.0;
            let (mut times, mut points) = (Vec::new(), Vec::new());
            for (dt, x, y) in steps {
                t += dt;
                times.push(t);
                points.push(pt(x, y));
            }
            Motion::waypoints(times, points).unwrap()
        }),
        (
            -1.0..1.0f64,
            -1.0..1.0f64,
            0.0..1.0f64,
            -3.0..3.0f64,
            -PI..PI
        )
            .prop_map(|(x, y, r, w, ph)| Motion::circular(pt(x, y), r, w, ph).unwrap()),
    ]
}

proptest! {
    /// velocity_at is the time derivative of position_at (central differences, away from
    /// waypoint kinks).
    #[test]
    fn velocity_is_the_derivative_of_position(m in arb_motion(), t in -2.0..8.0f64) {
        let start = pt(0.3, -0.7);
        let h = 1e-6;
        if let Motion::Waypoints { times, .. } = &m {
            prop_assume!(times.iter().all(|&ti| (ti - t).abs() > 2.0 * h));
        }
        let fd = (m.position_at(start, t + h) - m.position_at(start, t - h)) / (2.0 * h);
        prop_assert!((fd - m.velocity_at(t)).norm() < 1e-6, "{:?} at {}: {:?} vs {:?}", m, t, fd, m.velocity_at(t));
    }

    /// Waypoint paths are continuous in time (binary search picks the right segment).
    #[test]
    fn waypoint_paths_are_continuous(m in arb_motion(), t in -2.0..8.0f64) {
        let start = pt(0.0, 0.0);
        let jump = (m.position_at(start, t + 1e-9) - m.position_at(start, t)).norm();
        prop_assert!(jump < 1e-7, "{:?} jumps by {} at {}", m, jump, t);
    }
}

#[test]
fn bad_obstacle_parameters_rejected_naming_the_parameter() {
    // Negative and zero radii, NaN center.
    assert_eq!(
        Obstacle::disk(pt(0.0, 0.0), -0.1),
        Err(ArmError::NotPositive {
            name: "radius",
            value: -0.1
        })
    );
    assert_eq!(
        Obstacle::disk(pt(0.0, 0.0), 0.0),
        Err(ArmError::NotPositive {
            name: "radius",
            value: 0.0
        })
    );
    assert!(matches!(
        Obstacle::disk(pt(f64::NAN, 0.0), 0.1),
        Err(ArmError::NonFinite { name: "center", .. })
    ));
    assert!(matches!(
        Obstacle::disk(pt(0.0, 0.0), f64::INFINITY),
        Err(ArmError::NonFinite { name: "radius", .. })
    ));
    // Boxes.
    assert_eq!(
        Obstacle::boxed(pt(0.0, 0.0), Vec2::new(0.1, -0.2), 0.0),
        Err(ArmError::NotPositive {
            name: "half_extents",
            value: -0.2
        })
    );
    assert!(matches!(
        Obstacle::boxed(pt(0.0, 0.0), Vec2::new(0.1, 0.2), f64::NAN),
        Err(ArmError::NonFinite { name: "angle", .. })
    ));
    // Polygons: too few, non-finite, clockwise, reflex vertex, collinear, repeated, star.
    let square = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
    assert!(Obstacle::polygon(pt(0.0, 0.0), square.to_vec()).is_ok());
    assert_eq!(
        Obstacle::polygon(pt(0.0, 0.0), vec![pt(0.0, 0.0), pt(1.0, 0.0)]),
        Err(ArmError::TooFew {
            name: "vertices",
            got: 2,
            min: 3
        })
    );
    assert!(matches!(
        Obstacle::polygon(
            pt(0.0, 0.0),
            vec![pt(0.0, 0.0), pt(1.0, f64::NAN), pt(0.0, 1.0)]
        ),
        Err(ArmError::NonFinite {
            name: "vertices",
            ..
        })
    ));
    let clockwise: Vec<Point> = square.iter().rev().copied().collect();
    assert_eq!(
        Obstacle::polygon(pt(0.0, 0.0), clockwise),
        Err(ArmError::NotConvex {
            name: "vertices",
            index: 1
        })
    );
    let dart = vec![
        pt(0.0, 0.0),
        pt(2.0, 0.0),
        pt(1.0, 0.5),
        pt(2.0, 2.0),
        pt(0.0, 2.0),
    ];
    assert_eq!(
        Obstacle::polygon(pt(0.0, 0.0), dart),
        Err(ArmError::NotConvex {
            name: "vertices",
            index: 2
        })
    );
    let collinear = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(2.0, 0.0), pt(1.0, 1.0)];
    assert_eq!(
        Obstacle::polygon(pt(0.0, 0.0), collinear),
        Err(ArmError::NotConvex {
            name: "vertices",
            index: 1
        })
    );
    let repeated = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 0.0), pt(0.0, 1.0)];
    assert!(matches!(
        Obstacle::polygon(pt(0.0, 0.0), repeated),
        Err(ArmError::NotConvex {
            name: "vertices",
            ..
        })
    ));
    let star: Vec<Point> = (0..5)
        .map(|i| {
            let a = 2.0 * PI * f64::from((2 * i) % 5) / 5.0;
            pt(a.cos(), a.sin())
        })
        .collect();
    assert!(matches!(
        Obstacle::polygon(pt(0.0, 0.0), star),
        Err(ArmError::NotConvex {
            name: "vertices",
            ..
        })
    ));
    // Motions: unordered or repeated times, mismatched lengths, empty, non-finite, negative radius.
    let p3 = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(2.0, 0.0)];
    assert_eq!(
        Motion::waypoints(vec![0.0, 2.0, 1.0], p3.clone()),
        Err(ArmError::NotIncreasing {
            name: "waypoints.times",
            index: 2
        })
    );
    assert_eq!(
        Motion::waypoints(vec![0.0, 0.0, 1.0], p3.clone()),
        Err(ArmError::NotIncreasing {
            name: "waypoints.times",
            index: 1
        })
    );
    assert!(matches!(
        Motion::waypoints(vec![0.0, 1.0], p3.clone()),
        Err(ArmError::OutOfRange {
            name: "waypoints.times",
            ..
        })
    ));
    assert_eq!(
        Motion::waypoints(vec![], vec![]),
        Err(ArmError::TooFew {
            name: "waypoints.points",
            got: 0,
            min: 1
        })
    );
    assert!(matches!(
        Motion::waypoints(vec![0.0, f64::NAN, 2.0], p3),
        Err(ArmError::NonFinite {
            name: "waypoints.times",
            ..
        })
    ));
    assert!(matches!(
        Motion::waypoints(vec![0.0], vec![pt(f64::INFINITY, 0.0)]),
        Err(ArmError::NonFinite {
            name: "waypoints.points",
            ..
        })
    ));
    assert!(matches!(
        Motion::constant_velocity(Vec2::new(f64::NAN, 0.0)),
        Err(ArmError::NonFinite {
            name: "velocity",
            ..
        })
    ));
    assert_eq!(
        Motion::circular(pt(0.0, 0.0), -1.0, 1.0, 0.0),
        Err(ArmError::Negative {
            name: "circular.radius",
            value: -1.0
        })
    );
    assert!(matches!(
        Motion::circular(pt(0.0, 0.0), 1.0, f64::NAN, 0.0),
        Err(ArmError::NonFinite {
            name: "circular.angular_velocity",
            ..
        })
    ));
    // with_motion validates motions built literally.
    let literal = Motion::Waypoints {
        times: vec![1.0, 1.0],
        points: vec![pt(0.0, 0.0), pt(1.0, 1.0)],
    };
    let o = Obstacle::disk(pt(0.0, 0.0), 0.1).unwrap();
    assert_eq!(
        o.with_motion(literal),
        Err(ArmError::NotIncreasing {
            name: "waypoints.times",
            index: 1
        })
    );
    // The message names the parameter.
    let msg = Obstacle::disk(pt(0.0, 0.0), -0.1).unwrap_err().to_string();
    assert!(msg.contains("radius") && msg.contains("-0.1"), "{msg}");
}

#[test]
fn obstacles_compare_by_shape_center_and_motion() {
    let a = Obstacle::disk(pt(0.0, 0.0), 0.1).unwrap();
    assert_eq!(a.clone(), a);
    assert_ne!(a, Obstacle::disk(pt(0.0, 0.0), 0.2).unwrap());
    assert_ne!(
        a,
        a.clone()
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 1.0)).unwrap())
            .unwrap()
    );
    assert_eq!(
        Obstacle::new(pt(0.0, 0.0), Shape::Disk { radius: 0.1 }).unwrap(),
        a
    );
}

#[test]
fn an_obstacle_config_needs_a_center_except_for_a_polygon() {
    use arm_dyn::geometry::obstacle::{ObstacleConfig, ObstacleConfigError};
    let disk = ObstacleConfig {
        center: None,
        shape: Shape::Disk { radius: 0.1 },
        motion: Motion::Static,
        name: None,
    };
    assert_eq!(
        disk.build().unwrap_err(),
        ObstacleConfigError::MissingCenter
    );
    let polygon = ObstacleConfig {
        shape: Shape::Polygon {
            vertices: vec![
                Point::new(1.0, 0.0),
                Point::new(1.2, 0.0),
                Point::new(1.1, 0.2),
            ],
        },
        ..disk.clone()
    };
    assert_eq!(polygon.build().unwrap().center(), Point::origin());
    let bad_motion = ObstacleConfig {
        center: Some(Point::new(1.0, 1.0)),
        motion: Motion::Waypoints {
            times: vec![1.0, 0.0],
            points: vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)],
        },
        ..disk
    };
    assert!(matches!(
        bad_motion.build(),
        Err(ObstacleConfigError::Motion(_))
    ));
}
