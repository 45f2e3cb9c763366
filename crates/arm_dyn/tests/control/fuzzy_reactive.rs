//! Laws the fuzzy reactive controller (eq. 17, Table 2, docs/design.md sections 1 and 3) must
//! obey. Each test is named after the law it guards. Scenes are built from real
//! obstacles and sensed with `proximity::sense`, as the simulator does.

use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::control::{ControlInput, ControlOutput, Controller};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::model::arm::{TwoLinkArm, PAPER_KD};
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::Trig;
use arm_dyn::{ArmError, ArmState, Point, Vec2};
use fuzzy_core::paper_rule_base;
use proptest::prelude::*;

use crate::common::paper_obstacles;
use crate::tick;

/// The fuzzy part of the torque at rest with `K_pa = 0`: recomputed from the controller's
/// own inputs (its observation) so that no rounding of `T - G` blurs a sign. The
/// observation reports e = q_d - q (the one convention); Table 2's input is e_f = -e.
fn fuzzy_part(c: &FuzzyReactive, out: &ControlOutput) -> Vec2 {
    let d = out.observation.d.map(|d| (d != f64::INFINITY).then_some(d));
    c.fuzzy_torque(-out.observation.e, d)
}

const ERRORS: [f64; 11] = [
    -4.0, -2.0, -1.2, -0.7, -0.3, -0.01, 0.01, 0.4, 1.1, 2.5, 3.5,
];

/// Unit vector along link 1 / link 2 and its left normal (the direction a positive torque
/// of the joint moves the link's points, docs/design.md section 1): `rot90(u) = (-u.y, u.x)`.
fn link_frame(angle: f64) -> (Vec2, Vec2) {
    let u = Vec2::new(angle.sin(), -angle.cos());
    (u, Vec2::new(-u.y, u.x))
}

/// A disk of radius `r` whose surface is `clearance` (m) from link `link`'s capsule, beside
/// the point at `s` (fraction of the link's length), on the left (`side = -1`) or the
/// right (`side = +1`) of the link.
fn disk_beside(
    arm: &TwoLinkArm,
    q: Vec2,
    link: usize,
    s: f64,
    side: f64,
    clearance: f64,
    r: f64,
) -> Obstacle {
    let seg = arm.link_segments(q)[link];
    let angle = if link == 0 { q.x } else { q.x + q.y };
    let (_, left) = link_frame(angle);
    let p = seg.0 + (seg.1 - seg.0) * s;
    let c = p - left * side * (arm.radius() + clearance + r);
    Obstacle::disk(c, r).unwrap()
}

#[test]
fn fuzzy_torque_equals_gravity_at_goal_at_rest_without_obstacles() {
    let arm = TwoLinkArm::paper();
    let c = FuzzyReactive::new(arm, FuzzyGains::paper_defaults()).unwrap();
    for &q1 in &[-2.5, -1.0, 0.0, 0.3, 1.0, 2.9] {
        for &q2 in &[-2.0, 0.0, 0.3, 1.7] {
            let q = Vec2::new(q1, q2);
            let (out, _) = tick(&c, &arm, ArmState::at_rest(q), q, &[], 0.0);
            assert_eq!(out.tau, arm.gravity(q), "q = {q:?}");
            assert_eq!(out.observation.e, Vec2::zeros());
            assert_eq!(out.observation.d, [f64::INFINITY; 2]);
            assert_eq!(out.observation.potential, None);
        }
    }
    // Obstacles beyond the sensing range count as nothing sensed.
    let q = Vec2::new(0.7, -0.4);
    let far = [Obstacle::disk(Point::new(3.0, 3.0), 0.2).unwrap()];
    let segments = arm.link_segments(q);
    let proximity = sense(&segments, arm.radius(), &far, 0.0, 0.5);
    assert_eq!(proximity, Proximity::default());
    let out = c.torque(
        &mut Default::default(),
        &ControlInput {
            t: 0.0,
            state: ArmState::at_rest(q),
            goal: q,
            trig: Trig::new(q),
            segments,
            proximity: &proximity,
        },
    );
    assert_eq!(out.tau, arm.gravity(q));
}

#[test]
fn fuzzy_far_field_pushes_toward_goal() {
    // The erratum of docs/design.md section 1: with e_f = q - q_d fed to Table 2 every joint is
    // pushed toward its goal when nothing is sensed.
    let arm = TwoLinkArm::paper();
    let c = FuzzyReactive::paper();
    let q = Vec2::new(0.4, -0.2);
    for &e1 in &ERRORS {
        for &e2 in &ERRORS {
            let goal = q + Vec2::new(e1, e2); // q_d - q = (e1, e2)
            let (out, _) = tick(&c, &arm, ArmState::at_rest(q), goal, &[], 0.0);
            assert_eq!(
                out.observation.e,
                goal - q,
                "observation reports e = q_d - q (design.md section 1), not the law's e_f"
            );
            let tf = fuzzy_part(&c, &out);
            assert_eq!(out.tau, arm.gravity(q) + tf);
            for i in 0..2 {
                let e = [e1, e2][i];
                assert!(
                    tf[i] * e > 0.0,
                    "joint {i}: q_d - q = {e}, tau_fuzzy = {}",
                    tf[i]
                );
            }
        }
    }
    // The unsensed output is the mean of the FL and FR columns: at BP (e_f >= E) it is
    // (-0.3 - 0.1) / 2 = -0.2, at BN +0.2, scaled by K.
    let g = FuzzyGains::paper_defaults();
    let tf = c.fuzzy_torque(Vec2::new(2.0, 3.5), [None, None]);
    assert!((tf.x + 0.2 * g.torque_gain[0]).abs() < 1e-12);
    assert!((tf.y + 0.2 * g.torque_gain[1]).abs() < 1e-12);
    let tf = c.fuzzy_torque(Vec2::new(-2.0, -3.5), [None, None]);
    assert!((tf.x - 0.2 * g.torque_gain[0]).abs() < 1e-12);
    assert!((tf.y - 0.2 * g.torque_gain[1]).abs() < 1e-12);
}

#[test]
fn fuzzy_pushes_away_from_a_close_obstacle() {
    let arm = TwoLinkArm::paper();
    let c = FuzzyReactive::paper();
    let g = *c.gains();
    // "Close": the clipped distance below Dm, where the CL / CR column has weight.
    for (joint, link, q2_left, q2_right) in [(0usize, 0usize, -0.9, 0.9), (1, 1, 0.3, 0.3)] {
        let reach = g.approach[joint] + 0.8 * g.d_mid[joint];
        for &clearance in &[
            0.0,
            0.02,
            0.08,
            g.approach[joint],
            0.5 * (g.approach[joint] + reach),
            reach,
        ] {
            for &e in &ERRORS {
                for (side, q2) in [(-1.0, q2_left), (1.0, q2_right)] {
                    let q = Vec2::new(0.6, q2);
                    let mut goal = q;
                    goal[joint] -= e; // e_f = e for this joint
                    for (k, obstacle) in [
                        disk_beside(&arm, q, link, 0.6, side, clearance, 0.1),
                        // A box, long side facing the link.
                        {
                            let seg = arm.link_segments(q)[link];
                            let angle = if link == 0 { q.x } else { q.x + q.y };
                            let (_, left) = link_frame(angle);
                            let p = seg.0 + (seg.1 - seg.0) * 0.6;
                            let half = Vec2::new(0.12, 0.05);
                            let centre = p - left * side * (arm.radius() + clearance + half.y);
                            Obstacle::boxed(centre, half, angle + std::f64::consts::FRAC_PI_2)
                                .unwrap()
                        },
                    ]
                    .into_iter()
                    .enumerate()
                    {
                        let (out, prox) =
                            tick(&c, &arm, ArmState::at_rest(q), goal, &[obstacle], 0.0);
                        let sep = prox.links[link].unwrap().separation;
                        assert!(
                            (sep.distance - clearance).abs() < 1e-9,
                            "scene {k}: {sep:?}"
                        );
                        let d = out.observation.d[joint];
                        assert_eq!(d.is_sign_negative(), side < 0.0, "scene {k}: d = {d}");
                        let tf = fuzzy_part(&c, &out)[joint];
                        assert!(
                            tf * side > 0.0,
                            "joint {joint}, side {side}, clearance {clearance}, e_f {e}, scene {k}: tau_fuzzy = {tf}"
                        );
                    }
                }
            }
        }
    }
    // A moving obstacle is sensed where it is at time t.
    let q = Vec2::new(0.6, 0.3);
    let moving = disk_beside(&arm, q, 1, 0.6, -1.0, 0.02, 0.1);
    let start = moving.center() - Vec2::new(0.0, 1.0);
    let moving = Obstacle::disk(start, 0.1)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.5)).unwrap())
        .unwrap();
    let (out, _) = tick(
        &c,
        &arm,
        ArmState::at_rest(q),
        q,
        std::slice::from_ref(&moving),
        2.0,
    );
    assert!(fuzzy_part(&c, &out)[1] < 0.0);
}

#[test]
fn fuzzy_signed_zero_at_contact_selects_side() {
    let arm = TwoLinkArm::paper();
    let c = FuzzyReactive::paper();
    let k = c.gains().torque_gain;
    let q = Vec2::new(0.6, 0.3);
    // Within d_a (0.15 m), touching (0) and overlapping (-0.03): the clipped distance is a
    // signed zero, and the side alone selects CL (-0.1 at e = 0) or CR (+0.1).
    for &clearance in &[0.1, 0.0, -0.03] {
        for (side, expected) in [(-1.0, -0.1), (1.0, 0.1)] {
            let obstacle = disk_beside(&arm, q, 1, 0.7, side, clearance, 0.1);
            let (out, prox) = tick(&c, &arm, ArmState::at_rest(q), q, &[obstacle], 0.0);
            let sep = prox.links[1].unwrap().separation;
            assert!((sep.signed_distance() - clearance).abs() < 1e-9);
            let d = out.observation.d[1];
            assert_eq!(d, 0.0);
            assert_eq!(d.is_sign_negative(), side < 0.0, "side {side}: d = {d:?}");
            let tf = out.tau - arm.gravity(q);
            assert!(
                (tf.y - expected * k[1]).abs() < 1e-12,
                "side {side}: {tf:?}"
            );
            // Never the average of CL and CR (which is 0).
            assert!(tf.y.abs() > 0.05 * k[1]);
        }
    }
}

/// Independent recomputation of eq. (17) from the sensed proximity: per-joint nearest
/// obstacle, side from the cross product, eq. (11) clipped with its signed zero, Table 2
/// through `fuzzy_core::paper_rule_base` built here.
fn expected(
    arm: &TwoLinkArm,
    g: &FuzzyGains,
    state: ArmState,
    goal: Vec2,
    segments: &[(Point, Point); 2],
    prox: &Proximity,
) -> (Vec2, [f64; 2]) {
    let cross = |a: Vec2, b: Vec2| a.x * b.y - a.y * b.x;
    // Joint 1: the nearer link (signed distance, link 1 on ties); joint 2: link 2.
    let j1 = match (prox.links[0], prox.links[1]) {
        (Some(a), Some(b)) => Some(
            if b.separation.signed_distance() < a.separation.signed_distance() {
                (1, b)
            } else {
                (0, a)
            },
        ),
        (Some(a), None) => Some((0, a)),
        (None, Some(b)) => Some((1, b)),
        (None, None) => None,
    };
    let j2 = prox.links[1].map(|b| (1, b));
    let e_f = state.q - goal;
    let mut tau = arm.gravity(state.q);
    let mut ds = [f64::INFINITY; 2];
    for (i, near) in [j1, j2].into_iter().enumerate() {
        let fis = paper_rule_base::<f64>(g.e_range[i], g.d_mid[i], g.d_far[i]).unwrap();
        let t = match near {
            None => fis.eval_unsensed(e_f[i]),
            Some((link, lp)) => {
                let s = lp.separation;
                let joint = segments[i].0;
                let mut lever = s.point_on_link - joint;
                if lever == Vec2::zeros() {
                    lever = segments[link].1 - segments[link].0;
                }
                let left = cross(lever, s.normal) > 0.0;
                let excess = s.distance - g.approach[i];
                let d = match (excess > 0.0, left) {
                    (true, true) => -excess,
                    (true, false) => excess,
                    (false, true) => -0.0,
                    (false, false) => 0.0,
                };
                ds[i] = d;
                fis.eval(e_f[i], d)
            }
        };
        tau[i] += g.torque_gain[i] * t - g.kd[i] * state.qdot[i]
            + g.kp_attract[i] * (goal[i] - state.q[i]);
    }
    (tau, ds)
}

/// Case 2 of docs/design.md section 5 plus a fourth, rotated box.
fn case2() -> Vec<Obstacle> {
    let mut o = paper_obstacles(PaperCase::Case2);
    o.push(Obstacle::boxed(Point::new(0.6, -1.2), Vec2::new(0.15, 0.1), 0.4).unwrap());
    o
}

fn gains_variant() -> impl Strategy<Value = FuzzyGains> {
    prop_oneof![
        Just(FuzzyGains::paper_defaults()),
        Just(FuzzyGains {
            e_range: [1.0, 2.0],
            torque_gain: [20.0, 40.0],
            d_mid: [0.1, 0.1],
            d_far: [0.3, 0.25],
            approach: [0.05, 0.2],
            kd: [5.0, 10.0],
            kp_attract: [1.0, 10.0],
            table: None,
            ..FuzzyGains::paper_defaults()
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn fuzzy_controller_matches_paper_fis_directly(
        g in gains_variant(),
        q1 in -3.2..3.2f64, q2 in -3.0..3.0f64,
        v1 in -2.0..2.0f64, v2 in -3.0..3.0f64,
        d1 in -3.5..3.5f64, d2 in -3.5..3.5f64,
        t in 0.0..12.0f64,
    ) {
        let arm = TwoLinkArm::paper();
        let c = FuzzyReactive::new(arm, g).unwrap();
        let obstacles = case2();
        let state = ArmState::new(Vec2::new(q1, q2), Vec2::new(v1, v2));
        let goal = state.q + Vec2::new(d1, d2);
        let (out, prox) = tick(&c, &arm, state, goal, &obstacles, t);
        let segments = arm.link_segments(state.q);
        let (tau, ds) = expected(&arm, &g, state, goal, &segments, &prox);
        for i in 0..2 {
            prop_assert!((out.tau[i] - tau[i]).abs() <= 1e-12 * (1.0 + tau[i].abs()),
                "joint {}: {} vs {}", i, out.tau[i], tau[i]);
            // Bit-exact distance inputs, signed zero included.
            prop_assert_eq!(out.observation.d[i].to_bits(), ds[i].to_bits());
        }
        prop_assert_eq!(out.observation.e, goal - state.q);
    }
}

#[test]
fn fuzzy_attractive_p_term_adds_kp_times_error() {
    let arm = TwoLinkArm::paper();
    let kp = [1.0, 10.0];
    let base = FuzzyReactive::paper();
    let with_p = FuzzyReactive::new(
        arm,
        FuzzyGains {
            kp_attract: kp,
            ..FuzzyGains::paper_defaults()
        },
    )
    .unwrap();
    let obstacles = case2();
    let q = Vec2::new(0.8, 0.2);
    let qdot = Vec2::new(0.3, -0.5);
    let goal = Vec2::new(-1.0, 0.3);
    let (a, _) = tick(&base, &arm, ArmState::new(q, qdot), goal, &obstacles, 1.0);
    let (b, _) = tick(&with_p, &arm, ArmState::new(q, qdot), goal, &obstacles, 1.0);
    for i in 0..2 {
        let want = a.tau[i] + kp[i] * (goal[i] - q[i]);
        assert!((b.tau[i] - want).abs() < 1e-12);
    }
    // Damping: -K_D qdot with the paper's K_D.
    let (r, _) = tick(&base, &arm, ArmState::at_rest(q), goal, &obstacles, 1.0);
    for i in 0..2 {
        assert!((a.tau[i] - (r.tau[i] - PAPER_KD[i] * qdot[i])).abs() < 1e-12);
    }
}

#[test]
fn fuzzy_paper_defaults_are_spec_section_3() {
    let g = FuzzyGains::paper_defaults();
    assert_eq!(g.e_range, [1.5, 3.0]);
    assert_eq!(g.torque_gain, [15.0, 70.0]);
    assert_eq!(g.d_mid, [0.05, 0.20]);
    assert_eq!(g.d_far, [0.15, 0.35]);
    assert_eq!(g.approach, [0.15, 0.15]);
    assert_eq!(g.kd, PAPER_KD);
    assert_eq!(g.kp_attract, [0.0, 0.0]);
    assert_eq!(FuzzyGains::default(), g);
    let c = FuzzyReactive::paper();
    assert_eq!(c.name(), "fuzzy");
    assert_eq!(c.gains(), &g);
    assert_eq!(c.arm(), &TwoLinkArm::paper());
    for (i, fis) in c.rule_bases().iter().enumerate() {
        assert_eq!(
            fis,
            &paper_rule_base::<f64>(g.e_range[i], g.d_mid[i], g.d_far[i]).unwrap()
        );
    }
}

#[test]
fn fuzzy_gains_validation_names_the_parameter_by_its_scenario_key() {
    let arm = TwoLinkArm::paper();
    let ok = FuzzyGains::paper_defaults();
    let name = |g: FuzzyGains| match FuzzyReactive::new(arm, g) {
        Err(ArmError::NonFinite { name, .. })
        | Err(ArmError::NotPositive { name, .. })
        | Err(ArmError::Negative { name, .. })
        | Err(ArmError::OutOfRange { name, .. }) => name,
        other => panic!("expected an error, got {other:?}"),
    };
    assert_eq!(
        name(FuzzyGains {
            e_range: [0.0, 3.0],
            ..ok
        }),
        "E[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            e_range: [1.5, f64::NAN],
            ..ok
        }),
        "E[1]"
    );
    assert_eq!(
        name(FuzzyGains {
            torque_gain: [-1.0, 70.0],
            ..ok
        }),
        "K[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            d_mid: [0.05, -0.2],
            ..ok
        }),
        "Dm[1]"
    );
    assert_eq!(
        name(FuzzyGains {
            d_far: [0.05, 0.35],
            ..ok
        }),
        "Df[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            d_far: [0.15, f64::INFINITY],
            ..ok
        }),
        "Df[1]"
    );
    assert_eq!(
        name(FuzzyGains {
            approach: [0.15, -0.01],
            ..ok
        }),
        "d_a[1]"
    );
    assert_eq!(
        name(FuzzyGains {
            kd: [f64::NAN, 15.0],
            ..ok
        }),
        "kd[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            kp_attract: [0.0, -10.0],
            ..ok
        }),
        "kp[1]"
    );
    // Rejected by fuzzy_core only (an inverse width overflows): mapped onto the field.
    assert_eq!(
        name(FuzzyGains {
            e_range: [1e-309, 3.0],
            ..ok
        }),
        "E[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            d_mid: [1e-310, 0.2],
            d_far: [2e-310, 0.35],
            ..ok
        }),
        "Dm[0]"
    );
    assert_eq!(
        name(FuzzyGains {
            d_mid: [0.05, 1e-300],
            d_far: [0.15, 1e-300 + 1e-310],
            ..ok
        }),
        "Df[1]"
    );
    assert!(FuzzyGains {
        torque_gain: [0.0, 0.0],
        approach: [0.0, 0.0],
        kd: [0.0, 0.0],
        ..ok
    }
    .validate()
    .is_ok());
}

#[test]
fn fuzzy_non_finite_state_gives_non_finite_torque_without_panic() {
    let arm = TwoLinkArm::paper();
    let c = FuzzyReactive::paper();
    let obstacles = case2();
    let fine = Vec2::new(0.5, 0.2);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (q, qdot, goal) in [
            (Vec2::new(bad, 0.2), Vec2::zeros(), fine),
            (fine, Vec2::new(0.0, bad), fine),
            (fine, Vec2::zeros(), Vec2::new(bad, 0.0)),
        ] {
            let segments = arm.link_segments(if q.iter().all(|v| v.is_finite()) {
                q
            } else {
                fine
            });
            let proximity = sense(&segments, arm.radius(), &obstacles, 0.0, f64::INFINITY);
            let out = c.torque(
                &mut Default::default(),
                &ControlInput {
                    t: 0.0,
                    state: ArmState::new(q, qdot),
                    goal,
                    trig: Trig::new(q),
                    segments,
                    proximity: &proximity,
                },
            );
            assert!(
                out.tau.iter().any(|v| !v.is_finite()),
                "{q:?} {qdot:?} {goal:?}: {:?}",
                out.tau
            );
        }
    }
}
