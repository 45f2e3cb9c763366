//! The whole simulator tick, not only the controller, allocates nothing, and random
//! simulations never panic or put a NaN where a number is promised.
//!
//! * **Zero allocations per tick** (extends `firmware_loop.rs`, which counts the
//!   controller's tick in a hand-written loop): `Simulator::run` with recording off,
//!   torque shaping (rate limit and low-pass) and the `q2` joint limit on (both stop
//!   models), two substeps, a finite sensing range, for every controller. The count of a
//!   run of `2n` ticks must equal that of a run of `n` ticks: whatever the run allocates
//!   is set-up, none of it scales with the ticks. (A new contact episode is the one
//!   documented exception, so the scenes here are contact-free; the test checks it.)
//! * **Random simulations** (proptest, `PROPTEST_CASES`, default modest): random scenes
//!   (`scene_gen`, moving obstacles up to 3 m/s) under random settings, controllers and
//!   limits, start velocities up to 50 rad/s: no panic, the run stops by its duration,
//!   a finite final state and finite rows always, finite metrics unless it reports
//!   `Diverged` or `TooFast`.
//!
//! The counter is per thread (`common::counting_alloc`, shared with `firmware_loop.rs`).

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyReactive;
use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::khatib::Khatib;
use arm_dyn::control::pd_gravity::PdGravity;
use arm_dyn::control::Controller;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::integrate::Scheme;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::model::joint_limit::{JointLimit, StopModel};
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::scenario::scene_gen::{random_scene, SceneGenConfig};
use arm_dyn::scenario::Scenario;
use arm_dyn::sim::config::{Limits, SimConfig};
use arm_dyn::sim::outcome::StopReason;
use arm_dyn::sim::simulator::Simulator;
use arm_dyn::sim::torque_shaping::TorqueShaping;
use arm_dyn::{ArmState, Point, Vec2};
use proptest::prelude::*;

use crate::common::counting_alloc::{allocations, assert_counting};
use crate::common::{paper_obstacles, proptest_config, PAPER_GOAL, PAPER_START};

/// Out of reach (the arm reaches 1.794 m) but sensed: for the baselines, which would hit
/// Case 2's obstacles. One moves (on a circle), one is a polygon.
fn far_scene() -> Vec<Obstacle> {
    vec![
        Obstacle::boxed(Point::new(2.4, 0.5), Vec2::new(0.25, 0.08), 0.3).unwrap(),
        Obstacle::disk(Point::new(-2.3, 0.25), 0.15).unwrap(),
        Obstacle::disk(Point::new(0.0, -2.6), 0.12)
            .unwrap()
            .with_motion(Motion::circular(Point::new(0.0, -2.6), 0.2, 1.0, 0.0).unwrap())
            .unwrap(),
        Obstacle::polygon(
            Point::new(0.0, 2.5),
            vec![
                Point::new(-0.2, -0.1),
                Point::new(0.2, -0.1),
                Point::new(0.0, 0.2),
            ],
        )
        .unwrap(),
    ]
}

fn limits(model: StopModel) -> Limits {
    Limits {
        q2: Some(JointLimit::new(-2.6, 2.6, model).unwrap()),
        torque: TorqueShaping {
            rate_limit: Some([2000.0, 2000.0]),
            filter_time_constant: Some(0.005),
        },
    }
}

/// Allocations of one run of `duration` s (recording off, stops off) and its stop reason.
fn run_counted<C: Controller + Clone>(
    controller: &C,
    obstacles: &[Obstacle],
    duration: f64,
    model: StopModel,
    scheme: Scheme,
) -> (usize, StopReason, usize) {
    let cfg = SimConfig {
        duration,
        substeps: 2,
        integrator: scheme,
        sensing_range: 1.0,
        record: false,
        stop_on_settle: false,
        stop_on_stall: false,
        ..SimConfig::default()
    };
    let sim = Simulator::new(
        TwoLinkArm::paper(),
        controller.clone(),
        obstacles.to_vec(),
        ArmState::at_rest(PAPER_START),
        PAPER_GOAL,
    )
    .unwrap()
    .with_config(cfg)
    .unwrap()
    .with_limits(limits(model))
    .unwrap();
    let before = allocations();
    let r = sim.run();
    let n = allocations() - before;
    assert!(r.trajectory.is_empty());
    assert!(r.final_state.is_finite());
    (n, r.metrics.stop_reason, r.metrics.collisions.len())
}

fn assert_ticks_allocate_nothing<C: Controller + Clone>(controller: &C, obstacles: &[Obstacle]) {
    assert_counting();
    for (model, scheme) in [
        (StopModel::default(), Scheme::Rk4),
        (StopModel::Inelastic, Scheme::SemiImplicitEuler),
    ] {
        let (short, r1, c1) = run_counted(controller, obstacles, 3.0, model, scheme);
        let (long, r2, c2) = run_counted(controller, obstacles, 6.0, model, scheme);
        let name = controller.name();
        assert!(
            matches!(r1, StopReason::TimeLimit { .. })
                && matches!(r2, StopReason::TimeLimit { .. }),
            "{name}: {r1:?} {r2:?}"
        );
        assert_eq!((c1, c2), (0, 0), "{name}: contact-free scene");
        assert_eq!(
            short, long,
            "{name} ({model:?}, {scheme:?}): {short} allocations in 3000 ticks, {long} in 6000"
        );
    }
}

#[test]
fn simulator_tick_allocates_nothing_fuzzy() {
    // Case 2 (docs/design.md section 5): the fuzzy arm avoids all three obstacles.
    assert_ticks_allocate_nothing(&FuzzyReactive::paper(), &paper_obstacles(PaperCase::Case2));
}

#[test]
fn simulator_tick_allocates_nothing_pd_gravity() {
    assert_ticks_allocate_nothing(&PdGravity::paper(), &far_scene());
}

#[test]
fn simulator_tick_allocates_nothing_khatib() {
    assert_ticks_allocate_nothing(&Khatib::paper(), &far_scene());
}

#[test]
fn simulator_tick_allocates_nothing_harmonic() {
    let statics: Vec<Obstacle> = far_scene().into_iter().take(2).collect();
    let c = HarmonicController::new(
        TwoLinkArm::paper(),
        &statics,
        PAPER_GOAL,
        HarmonicParams::default(),
    )
    .unwrap();
    assert_ticks_allocate_nothing(&c, &far_scene());
}

fn controller_spec(k: usize) -> ControllerConfig {
    let controller = match k {
        0 => toml::toml! { kind = "fuzzy" },
        1 => toml::toml! { kind = "fuzzy"
        kp = [1.0, 10.0] },
        2 => toml::toml! { kind = "pd_gravity" },
        _ => toml::toml! { kind = "khatib" },
    };
    let mut doc = toml::Table::new();
    doc.insert("controller".into(), controller.into());
    doc.insert("start".into(), toml::toml! { q = [0.0, 0.3] }.into());
    doc.insert("goal".into(), toml::toml! { q = [0.0, 0.5] }.into());
    Scenario::from_value(&toml::Value::Table(doc))
        .unwrap()
        .controller
}

proptest! {
    #![proptest_config(proptest_config(256))]

    #[test]
    fn random_simulations_are_total(
        seed in any::<u64>(),
        k in 0usize..4,
        moving in 0.0..1.0f64,
        max_speed in 0.0..3.0f64,
        qdot in proptest::array::uniform2(prop_oneof![3 => -2.0..2.0f64, 1 => -50.0..50.0f64]),
        rate in prop_oneof![Just(1000.0), 50.0..5000.0f64],
        substeps in 1u32..4,
        euler in any::<bool>(),
        range in prop_oneof![Just(f64::INFINITY), 0.0..1.0f64],
        q2_limit in any::<bool>(),
        shaping in any::<bool>(),
        stop_on_collision in any::<bool>(),
    ) {
        let gen = SceneGenConfig {
            moving_probability: moving,
            max_speed,
            controller: controller_spec(k),
            sim: SimConfig {
                duration: 1.0,
                control_rate: rate,
                substeps,
                integrator: if euler { Scheme::SemiImplicitEuler } else { Scheme::Rk4 },
                sensing_range: range,
                stop_on_collision,
                ..SimConfig::default()
            },
            ..SceneGenConfig::default()
        };
        let mut s = random_scene(seed, &gen);
        s.start.qdot = Vec2::from(qdot);
        if q2_limit {
            s.limits = Limits {
                q2: Some(JointLimit { min: -2.6, max: 2.6, model: StopModel::Inelastic }),
                torque: TorqueShaping {
                    rate_limit: shaping.then_some([500.0, 500.0]),
                    filter_time_constant: shaping.then_some(0.01),
                },
            };
        }
        let r = match s.run() {
            Ok(r) => r,
            Err(e) => {
                prop_assert!(!e.to_string().is_empty());
                return Ok(());
            }
        };
        let m = &r.metrics;
        prop_assert!(m.stop_reason.time() <= 1.0 + 1.0 / rate + 1e-9);
        // Every run, diverged or not, ends on a finite state with finite rows (item 9).
        prop_assert!(r.final_state.is_finite());
        prop_assert!(!m.final_error.is_infinite());
        for k in 0..r.trajectory.len() {
            let traj = &r.trajectory;
            let row = traj.q[k].iter().chain(&traj.qdot[k]).chain(&traj.tau[k]);
            prop_assert!(row.clone().all(|v| v.is_finite()), "row {k}");
        }
        if !matches!(m.stop_reason, StopReason::Diverged { .. } | StopReason::TooFast { .. }) {
            let traj = &r.trajectory;
            for k in 0..traj.len() {
                let row = traj.q[k].iter().chain(&traj.qdot[k]).chain(&traj.tau[k]).chain(&traj.tip[k]);
                prop_assert!(row.clone().all(|v| v.is_finite()), "row {k}");
                prop_assert!(!traj.tip_clearance[k].is_nan() && !traj.tip_speed[k].is_nan());
                prop_assert!(traj.link_clearance[k].iter().all(|v| !v.is_nan()));
            }
            for x in m.peak_torque.iter().chain(&m.rms_torque).chain([&m.joint_path_length, &m.tip_path_length]) {
                prop_assert!(x.is_finite(), "{m:?}");
            }
        }
    }
}
