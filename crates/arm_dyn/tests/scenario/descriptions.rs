//! Built values described back as data: `ArmConfig::of`, `ObstacleConfig::of` and
//! `ControllerConfig::of` build the same plant, obstacle and law again (the road every
//! Python object travels by when pickled or put into a scenario), and the `coefficients`
//! arm preset reads and writes like the others.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::{Obstacle, ObstacleConfig, Shape};
use arm_dyn::model::arm::{Coefficients, PhysicalParams, TwoLinkArm};
use arm_dyn::model::arm_config::ArmConfig;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::scenario::Scenario;
use arm_dyn::{Point, Vec2};

fn arms() -> Vec<TwoLinkArm> {
    let paper = TwoLinkArm::paper();
    vec![
        paper,
        paper
            .with_gravity(3.5)
            .and_then(|a| a.with_friction([0.1, 0.2]))
            .and_then(|a| a.with_torque_limits([40.0, f64::INFINITY]))
            .and_then(|a| a.with_radius(0.07))
            .and_then(|a| a.with_lengths([0.8, 0.7]))
            .unwrap(),
        TwoLinkArm::from_physical(PhysicalParams::uniform_rods([2.0, 1.5], [0.8, 0.7])).unwrap(),
        TwoLinkArm::from_coefficients(
            Coefficients {
                a1: 3.0,
                a2: 0.4,
                a3: 0.5,
                a4: 0.6,
                b1: 2.0,
                b2: 0.5,
            },
            [1.0, 0.9],
        )
        .unwrap(),
    ]
}

#[test]
fn arm_config_of_builds_the_same_arm_bit_for_bit() {
    for arm in arms() {
        let c = ArmConfig::of(&arm);
        assert_eq!(c.build().unwrap(), arm);
        let paper = arm.coefficients() == Coefficients::PAPER;
        assert_eq!(matches!(c, ArmConfig::Paper(_)), paper);
    }
}

#[test]
fn the_coefficients_preset_round_trips_through_toml() {
    for arm in arms() {
        let mut s = PaperCase::Case1b.scenario();
        s.arm = ArmConfig::of(&arm);
        let text = s.to_toml_string().unwrap();
        let back = Scenario::from_toml_str(&text).unwrap();
        assert_eq!(back, s, "{text}");
        assert_eq!(back.build_arm().unwrap(), arm);
    }
    let bad = "[arm]\npreset = \"coefficients\"\na1 = 1.0\n";
    let text = format!("{}{bad}", "name = \"x\"\n");
    let e = Scenario::from_toml_str(&format!(
        "{}\n[controller]\nkind = \"fuzzy\"\n[start]\nq = [0.1, 0.2]\n[goal]\nq = [0.3, 0.2]\n",
        text
    ))
    .unwrap_err();
    assert!(e.key().starts_with("arm"), "{e}");
}

#[test]
fn obstacle_config_of_builds_the_same_obstacle() {
    let obstacles = [
        Obstacle::disk(Point::new(1.0, 0.5), 0.2).unwrap(),
        Obstacle::boxed(Point::new(-1.0, 0.5), Vec2::new(0.2, 0.1), 0.3)
            .unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.3)).unwrap())
            .unwrap(),
        Obstacle::polygon(
            Point::new(0.0, -1.5),
            vec![
                Point::new(0.0, 0.0),
                Point::new(0.3, 0.0),
                Point::new(0.0, 0.3),
            ],
        )
        .unwrap(),
    ];
    for o in obstacles {
        let c = ObstacleConfig::of(&o, Some("x".to_owned()));
        assert_eq!(c.build().unwrap(), o);
        assert_eq!(c.name.as_deref(), Some("x"));
    }
}

#[test]
fn a_polygon_without_center_equals_one_at_the_origin() {
    let shape = Shape::Polygon {
        vertices: vec![
            Point::new(0.0, 0.0),
            Point::new(0.3, 0.0),
            Point::new(0.0, 0.3),
        ],
    };
    let none = ObstacleConfig {
        center: None,
        shape: shape.clone(),
        motion: Motion::Static,
        name: None,
    };
    let origin = ObstacleConfig {
        center: Some(Point::origin()),
        ..none.clone()
    };
    assert_eq!(none, origin);
    let disk = ObstacleConfig {
        center: None,
        shape: Shape::Disk { radius: 0.1 },
        ..none.clone()
    };
    let disk_at_origin = ObstacleConfig {
        center: Some(Point::origin()),
        ..disk.clone()
    };
    assert_ne!(
        disk, disk_at_origin,
        "a disk without center is not at the origin"
    );
}

#[test]
fn controller_config_of_gives_back_the_gains() {
    let arm = TwoLinkArm::paper();
    let mut g = FuzzyGains::paper_defaults();
    g.torque_gain = [20.0, 70.0];
    for c in [
        ControllerConfig::Fuzzy(g),
        ControllerConfig::PdGravity(Default::default()),
        ControllerConfig::Khatib(arm_dyn::control::khatib::KhatibGains::defaults()),
    ] {
        let built = c.build(&arm, &[], Vec2::zeros()).unwrap();
        assert_eq!(ControllerConfig::of(&built), c);
    }
}
