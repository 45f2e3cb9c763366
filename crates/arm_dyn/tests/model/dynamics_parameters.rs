//! Construction of the arm: the paper preset, the physical constructor, and rejection of
//! bad parameters naming the parameter.

use arm_dyn::model::arm::{Coefficients, PhysicalParams, TwoLinkArm, PAPER_KD};
use arm_dyn::{ArmError, Vec2};

#[test]
fn paper_preset_is_exactly_the_papers_arm() {
    let arm = TwoLinkArm::paper();
    let c = arm.coefficients();
    assert_eq!(
        (c.a1, c.a2, c.a3, c.a4, c.b1, c.b2),
        (9.77, 1.01, 1.26, 1.12, 8.1, 1.13)
    );
    assert_eq!(arm.gravity_acceleration(), 9.81);
    assert_eq!(arm.lengths(), [1.01 / 1.13, 0.9]);
    assert!((arm.l1() - 0.8938).abs() < 1e-4);
    assert_eq!(arm.radius(), 0.05);
    assert_eq!(arm.friction_coefficients(), [0.0, 0.0]);
    assert_eq!(arm.torque_limits(), None);
    assert_eq!(PAPER_KD, [8.0, 15.0]);
    assert_eq!(TwoLinkArm::default(), arm);
    // The printed matrices at one configuration.
    let (q, qdot) = (Vec2::new(0.7, -0.4), Vec2::new(0.3, 1.1));
    let (c2, s2) = (q.y.cos(), q.y.sin());
    let m = arm.mass_matrix(q);
    assert_eq!(
        (m[(0, 0)], m[(0, 1)], m[(1, 1)]),
        (9.77 + 2.02 * c2, 1.26 + 1.01 * c2, 1.12)
    );
    let cm = arm.coriolis_matrix(q, qdot);
    let expect = [-qdot.y, -(qdot.x + qdot.y), qdot.x, 0.0].map(|v| 1.01 * s2 * v);
    assert_eq!([cm[(0, 0)], cm[(0, 1)], cm[(1, 0)], cm[(1, 1)]], expect);
    let g = arm.gravity(q);
    let g_expect = Vec2::new(
        9.81 * (8.1 * q.x.sin() + 1.13 * (q.x + q.y).sin()),
        9.81 * 1.13 * (q.x + q.y).sin(),
    );
    assert!((g - g_expect).norm() < 1e-13);
}

#[test]
fn setters_change_one_thing_each() {
    let arm = TwoLinkArm::paper()
        .with_lengths([0.9, 1.1])
        .and_then(|a| a.with_radius(0.08))
        .and_then(|a| a.with_friction([0.2, 0.1]))
        .and_then(|a| a.with_gravity(0.0))
        .and_then(|a| a.with_torque_limits([50.0, 20.0]))
        .unwrap();
    assert_eq!(arm.coefficients(), Coefficients::PAPER);
    assert_eq!(arm.lengths(), [0.9, 1.1]);
    assert_eq!(arm.radius(), 0.08);
    assert_eq!(arm.friction_coefficients(), [0.2, 0.1]);
    assert_eq!(arm.gravity(Vec2::new(1.0, 1.0)), Vec2::zeros());
    assert_eq!(arm.torque_limits(), Some([50.0, 20.0]));
    assert_eq!(
        arm.friction(Vec2::new(2.0, -3.0)),
        Vec2::new(2.0 * 0.2, -3.0 * 0.1)
    );
}

fn name_of(e: ArmError) -> &'static str {
    match e {
        ArmError::NonFinite { name, .. }
        | ArmError::NotPositive { name, .. }
        | ArmError::Negative { name, .. }
        | ArmError::OutOfRange { name, .. }
        | ArmError::TooFew { name, .. }
        | ArmError::NotConvex { name, .. }
        | ArmError::NotIncreasing { name, .. } => name,
        ArmError::Singular { .. } => "singular",
    }
}

fn rejected(p: PhysicalParams) -> ArmError {
    TwoLinkArm::from_physical(p).expect_err("parameters should be rejected")
}

#[test]
fn bad_physical_parameters_are_rejected_naming_the_parameter() {
    let ok = PhysicalParams::uniform_rods([2.0, 1.0], [1.0, 0.8]);
    assert!(TwoLinkArm::from_physical(ok).is_ok());

    let e = rejected(PhysicalParams {
        masses: [2.0, f64::NAN],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::NonFinite {
                name: "masses[1]",
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("masses[1]"));
    let e = rejected(PhysicalParams {
        masses: [0.0, 1.0],
        ..ok
    });
    assert!(
        matches!(e, ArmError::NotPositive { name: "masses[0]", value } if value == 0.0),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        lengths: [-1.0, 0.8],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::NotPositive {
                name: "lengths[0]",
                ..
            }
        ),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        lengths: [1.0, f64::INFINITY],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::NonFinite {
                name: "lengths[1]",
                ..
            }
        ),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        inertias: [0.1, -0.01],
        ..ok
    });
    assert!(
        matches!(e, ArmError::Negative { name: "inertias[1]", value } if value == -0.01),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        com: [1.2, 0.4],
        ..ok
    });
    assert!(
        matches!(e, ArmError::OutOfRange { name: "com[0]", value, .. } if value == 1.2),
        "{e:?}"
    );
    assert!(e.to_string().contains("lengths[0]"), "{e}");
    let e = rejected(PhysicalParams {
        com: [0.5, -0.1],
        ..ok
    });
    assert!(
        matches!(e, ArmError::OutOfRange { name: "com[1]", .. }),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        rotor_inertias: [-1.0, 0.0],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::Negative {
                name: "rotor_inertias[0]",
                ..
            }
        ),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        friction: [0.0, -0.5],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::Negative {
                name: "friction[1]",
                ..
            }
        ),
        "{e:?}"
    );
    let e = rejected(PhysicalParams {
        gravity: f64::NAN,
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::NonFinite {
                name: "gravity",
                ..
            }
        ),
        "{e:?}"
    );
    // Link 2 with all its mass on the elbow axis and no inertia: M22 = 0, singular.
    let e = rejected(PhysicalParams {
        com: [0.5, 0.0],
        inertias: [0.1, 0.0],
        ..ok
    });
    assert!(
        matches!(e, ArmError::NotPositive { name: "a4", .. }),
        "{e:?}"
    );
    // Point masses, link 1's on the base axis: with the arm straight (q2 = 0) a rotation of
    // joint 1 balanced by joint 2 (l1 q1dot = -lc2 (q1dot + q2dot)) keeps both masses still.
    let e = rejected(PhysicalParams {
        com: [0.0, 0.4],
        inertias: [0.0, 0.0],
        ..ok
    });
    assert!(
        matches!(
            e,
            ArmError::OutOfRange {
                name: "det M(q2 = 0)",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn bad_setter_arguments_are_rejected_naming_the_parameter() {
    let arm = TwoLinkArm::paper();
    let cases: [(Result<TwoLinkArm, ArmError>, &str); 9] = [
        (arm.with_radius(0.0), "radius"),
        (arm.with_radius(f64::NAN), "radius"),
        (arm.with_lengths([0.5, -0.9]), "lengths[1]"),
        (arm.with_friction([-0.1, 0.0]), "friction[0]"),
        (arm.with_gravity(f64::INFINITY), "gravity"),
        (arm.with_torque_limits([f64::NAN, 1.0]), "torque_limits[0]"),
        (arm.with_torque_limits([1.0, 0.0]), "torque_limits[1]"),
        (arm.with_torque_limits([1.0, -2.0]), "torque_limits[1]"),
        (
            arm.with_torque_limits([-f64::INFINITY, 1.0]),
            "torque_limits[0]",
        ),
    ];
    for (result, name) in cases {
        let e = result.expect_err(name);
        assert_eq!(name_of(e), name, "{e:?}");
    }
}

#[test]
fn coefficients_must_give_a_positive_definite_mass_matrix() {
    let lengths = [1.0, 1.0];
    assert!(TwoLinkArm::from_coefficients(Coefficients::PAPER, lengths).is_ok());
    // det M(q2 = 0) = (a1 + 2 a2) a4 - (a3 + a2)^2 < 0.
    let bad = Coefficients {
        a3: 3.0,
        ..Coefficients::PAPER
    };
    let e = TwoLinkArm::from_coefficients(bad, lengths).unwrap_err();
    assert!(
        matches!(
            e,
            ArmError::OutOfRange {
                name: "det M(q2 = 0)",
                ..
            }
        ),
        "{e:?}"
    );
    // Positive at q2 = 0 but not at q2 = pi.
    let bad = Coefficients {
        a1: 1.0,
        a2: 0.45,
        a3: 0.0,
        a4: 1.0,
        b1: 1.0,
        b2: 1.0,
    };
    let e = TwoLinkArm::from_coefficients(bad, lengths).unwrap_err();
    assert!(
        matches!(
            e,
            ArmError::OutOfRange {
                name: "det M(q2 = pi)",
                ..
            }
        ),
        "{e:?}"
    );
    let e = TwoLinkArm::from_coefficients(
        Coefficients {
            b1: f64::NAN,
            ..Coefficients::PAPER
        },
        lengths,
    )
    .unwrap_err();
    assert!(matches!(e, ArmError::NonFinite { name: "b1", .. }), "{e:?}");
    let e = TwoLinkArm::from_coefficients(Coefficients::PAPER, [0.0, 1.0]).unwrap_err();
    assert!(
        matches!(
            e,
            ArmError::NotPositive {
                name: "lengths[0]",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn uniform_rods_have_the_textbook_coefficients() {
    // Two uniform rods of mass m, length l: a2 = m l^2 / 2, a3 = a4 = m l^2 / 3,
    // a1 = 5 m l^2 / 3, b1 = 3 m l / 2, b2 = m l / 2.
    let (m, l) = (2.0, 0.5);
    let c = TwoLinkArm::from_physical(PhysicalParams::uniform_rods([m, m], [l, l]))
        .unwrap()
        .coefficients();
    let ml2 = m * l * l;
    for (got, want) in [
        (c.a1, 5.0 * ml2 / 3.0),
        (c.a2, ml2 / 2.0),
        (c.a3, ml2 / 3.0),
        (c.a4, ml2 / 3.0),
        (c.b1, 1.5 * m * l),
        (c.b2, 0.5 * m * l),
    ] {
        assert!((got - want).abs() < 1e-14, "{got} vs {want}");
    }
    assert_eq!(
        PhysicalParams::default(),
        PhysicalParams::uniform_rods([1.0, 1.0], [1.0, 1.0])
    );
}

#[test]
fn physical_params_deserialise_with_optional_fields_defaulted() {
    let p: PhysicalParams = toml::from_str(
        "masses = [2.0, 1.0]\nlengths = [1.0, 0.8]\ncom = [0.5, 0.4]\ninertias = [0.1, 0.05]\n",
    )
    .unwrap();
    assert_eq!(p.rotor_inertias, [0.0, 0.0]);
    assert_eq!(p.friction, [0.0, 0.0]);
    assert_eq!(p.gravity, 9.81);
    assert!(toml::from_str::<PhysicalParams>("masses = [2.0, 1.0]").is_err());
    assert!(toml::from_str::<PhysicalParams>(
        "masses = [2.0, 1.0]\nlengths = [1.0, 0.8]\ncom = [0.5, 0.4]\ninertias = [0.1, 0.05]\nmass = 3.0\n"
    )
    .is_err());
}
