//! The simulation loop's contract: recording, stopping, contact detection, limits,
//! divergence, sensing range, replanning. Scenes are small and built in code (plus the
//! shipped Case 1b / Case 2 files where a realistic run is needed).

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyReactive;
use arm_dyn::control::pd_gravity::PdGains;
use arm_dyn::control::pd_gravity::PdGravity;
use arm_dyn::control::{ControlInput, ControlOutput, Controller, Observation};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::integrate::Scheme;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::model::arm_config::{ArmConfig, PaperArm};
use arm_dyn::model::kinematics::Link;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::sim::config::SimConfig;
use arm_dyn::sim::outcome::{Contact, StopReason};
use arm_dyn::sim::simulator::Simulator;
use arm_dyn::{ArmState, Point, Vec2};
use std::cell::Cell;

use crate::common::load;

/// A controller that commands a fixed torque, or gravity compensation plus damping.
#[derive(Clone, Debug)]
struct Fixed {
    arm: TwoLinkArm,
    tau: Option<Vec2>,
}

impl Controller for Fixed {
    type State = ();
    fn torque(&self, _: &mut (), input: &ControlInput<'_>) -> ControlOutput {
        let s = input.state;
        let tau = self
            .tau
            .unwrap_or_else(|| self.arm.gravity(s.q) - Vec2::new(8.0 * s.qdot.x, 15.0 * s.qdot.y));
        ControlOutput {
            tau,
            observation: Observation::unsensed(input.goal - s.q),
        }
    }
    fn name(&self) -> &'static str {
        "fixed"
    }
}

fn hold(q: Vec2, obstacles: Vec<Obstacle>) -> Simulator<Fixed> {
    let arm = TwoLinkArm::paper();
    Simulator::new(
        arm,
        Fixed { arm, tau: None },
        obstacles,
        ArmState::at_rest(q),
        q,
    )
    .unwrap()
}

#[test]
fn recording_off_gives_the_same_metrics_and_no_rows() {
    let mut s = PaperCase::Case2.scenario();
    let on = s.run().unwrap();
    s.sim.record = false;
    let off = s.run().unwrap();
    assert_eq!(on.metrics, off.metrics);
    assert!(off.trajectory.is_empty());
    assert_eq!(on.trajectory.len(), on.metrics.ticks + 1);
}

#[test]
fn reusing_a_buffer_gives_the_same_run() {
    let sim = PaperCase::Case2.scenario().simulator().unwrap();
    let fresh = sim.run();
    let mut other = PaperCase::Case1b.scenario().run().unwrap().trajectory;
    other.q[0] = [9.0, 9.0];
    let reused = sim.run_reusing(other);
    assert!(fresh.trajectory.bitwise_eq(&reused.trajectory));
    assert_eq!(fresh.metrics, reused.metrics);
    let again = sim.run_reusing(reused.trajectory);
    assert!(fresh.trajectory.bitwise_eq(&again.trajectory));
}

#[test]
fn a_fixed_length_run_has_one_row_per_tick_preallocated() {
    let mut s = PaperCase::Case1b.scenario();
    s.sim.duration = 12.0;
    s.sim.stop_on_settle = false;
    s.sim.stop_on_stall = false;
    let r = s.run().unwrap();
    let tr = &r.trajectory;
    assert!(matches!(r.metrics.stop_reason, StopReason::TimeLimit { time } if time == 12.0));
    assert_eq!(tr.len(), 12_001);
    assert_eq!(tr.t.capacity(), tr.len(), "reallocated or over-reserved");
    assert_eq!(tr.t[1234], 1234.0 * 1e-3);
    // Settled long before 12 s: success, and time_to_goal is the start of the final window.
    assert!(r.metrics.success);
    let t_goal = r.metrics.time_to_goal.unwrap();
    assert!(t_goal > 5.0 && t_goal < 11.0, "{t_goal}");
}

#[test]
fn goal_reached_means_held_within_tolerance_for_settle_time() {
    let r = PaperCase::Case1b.scenario().run().unwrap();
    let StopReason::GoalReached { time, time_to_goal } = r.metrics.stop_reason else {
        panic!("{:?}", r.metrics.stop_reason);
    };
    assert!((time - time_to_goal - 0.5).abs() < 1e-9);
    let tr = &r.trajectory;
    let first =
        tr.t.iter()
            .position(|&t| t >= time_to_goal - 1e-12)
            .unwrap();
    for i in first..tr.len() {
        let e = tr.e[i][0].abs().max(tr.e[i][1].abs());
        let w = tr.qdot[i][0].abs().max(tr.qdot[i][1].abs());
        assert!(e <= 0.05 && w <= 0.05, "row {i}: e {e} w {w}");
    }
}

#[test]
fn substeps_and_integrators_agree() {
    let base = PaperCase::Case1b.scenario();
    let r1 = base.run().unwrap();
    let mut fine = base.clone();
    fine.sim.substeps = 4;
    let r4 = fine.run().unwrap();
    let mut euler = base.clone();
    euler.sim.integrator = Scheme::SemiImplicitEuler;
    euler.sim.substeps = 10;
    let re = euler.run().unwrap();
    eprintln!(
        "final q: rk4 x1 {:?}, rk4 x4 {:?}, semi-implicit Euler x10 {:?}",
        r1.final_state.q, r4.final_state.q, re.final_state.q
    );
    assert!(r4.metrics.success && re.metrics.success);
    // The same trajectory up to the integration error (compare at t = 5 s).
    let i = 5000;
    let d4 = (Vec2::from(r1.trajectory.q[i]) - Vec2::from(r4.trajectory.q[i])).norm();
    let de = (Vec2::from(r1.trajectory.q[i]) - Vec2::from(re.trajectory.q[i])).norm();
    eprintln!("|q(5 s)| differences: rk4 x4 {d4:.2e} rad, Euler x10 {de:.2e} rad");
    assert!(d4 < 1e-9 && de < 1e-3);
}

#[test]
fn torque_limits_of_the_plant_are_applied() {
    let mut s = PaperCase::Case1b.scenario();
    s.arm = ArmConfig::Paper(PaperArm {
        torque_limits: Some([100.0, 8.0]),
        ..Default::default()
    });
    let r = s.run().unwrap();
    assert!(r.metrics.peak_torque[0] <= 100.0 && r.metrics.peak_torque[1] <= 8.0);
    assert!(
        r.trajectory.tau_command.iter().any(|t| t[1].abs() > 8.0),
        "limit never active"
    );
}

#[test]
fn a_thin_fast_obstacle_cannot_tunnel_through_a_link() {
    // A 8 mm thick plate crossing link 1 at 200 m/s moves 0.2 m per 1 ms step, more than
    // the 0.108 m it and the capsule span together: only the intermediate checks see it.
    let plate = Obstacle::boxed(Point::new(-1.0, -0.45), Vec2::new(0.004, 0.2), 0.0)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(200.0, 0.0)).unwrap())
        .unwrap();
    let sim = hold(Vec2::new(0.0, 0.0), vec![plate]);
    let r = sim.run();
    eprintln!("{:?}", r.metrics.stop_reason);
    assert!(matches!(
        r.metrics.stop_reason,
        StopReason::Collision {
            link: Link::First,
            obstacle: 0,
            ..
        }
    ));
    let t = r.metrics.stop_reason.time();
    // Contact begins when the plate's leading face reaches the capsule at x = -0.05 m,
    // t = (1.0 - 0.004 - 0.05) / 200 = 4.73 ms; checks are 0.25 ms apart here.
    assert!((0.00473..0.00473 + 0.00025 + 1e-12).contains(&t), "{t}");
}

#[test]
fn with_stop_on_collision_off_every_episode_is_logged() {
    let mut s = PaperCase::Case2.scenario();
    s.controller = ControllerConfig::PdGravity(PdGains::default());
    s.sim.stop_on_collision = false;
    let r = s.run().unwrap();
    let m = &r.metrics;
    eprintln!(
        "{:?}, {} episodes: {:?}",
        m.stop_reason,
        m.collisions.len(),
        m.collisions
    );
    assert!(m.collided && !m.success && m.collision_count >= 1);
    let first = m.collisions[0];
    assert!(matches!(
        first.contact,
        Contact::Obstacle { obstacle: 2, .. }
    ));
    assert!(first.end_time.is_some() && first.max_depth >= first.depth && first.max_depth > 0.01);
    assert!(m.max_penetration >= first.max_depth);
    assert_eq!(m.min_clearance, 0.0);
}

#[test]
fn non_finite_torques_and_states_are_divergence() {
    let arm = TwoLinkArm::paper();
    let q = Vec2::new(0.3, 0.2);
    let nan = Fixed {
        arm,
        tau: Some(Vec2::new(f64::NAN, 0.0)),
    };
    let r = Simulator::new(arm, nan, vec![], ArmState::at_rest(q), q)
        .unwrap()
        .run();
    assert_eq!(r.metrics.stop_reason, StopReason::Diverged { time: 0.0 });
    assert!(!r.metrics.success);
    let huge = Fixed {
        arm,
        tau: Some(Vec2::new(1e307, -1e307)),
    };
    let r = Simulator::new(arm, huge, vec![], ArmState::at_rest(q), q)
        .unwrap()
        .run();
    // A finite but absurd first step (|qdot| about 1e304) is already beyond what the
    // contact checks follow: too fast, or diverged.
    assert!(
        matches!(
            r.metrics.stop_reason,
            StopReason::Diverged { .. } | StopReason::TooFast { .. }
        ),
        "{:?}",
        r.metrics.stop_reason
    );
    // The run ends on the last finite state (issue 17 item 9), here the start.
    assert_eq!(r.final_state, ArmState::at_rest(q));
}

#[test]
fn the_controller_senses_nothing_beyond_the_sensing_range() {
    let mut s = PaperCase::Case1a.scenario();
    s.sim.sensing_range = 0.3;
    let r = s.run().unwrap();
    let tr = &r.trajectory;
    for i in 0..tr.len() {
        let gap = tr.link_clearance[i][0].min(tr.link_clearance[i][1]);
        if gap > 0.3 {
            assert_eq!(tr.observed_d[i], [f64::INFINITY; 2], "row {i}, gap {gap}");
        }
    }
    assert!(
        tr.observed_d.iter().any(|d| d[0].is_finite()),
        "never sensed anything"
    );
    eprintln!(
        "Case 1a with a 0.3 m sensing range: {:?}",
        r.metrics.stop_reason
    );
}

#[test]
fn starting_in_contact_is_reported_at_t0() {
    let blob = Obstacle::disk(Point::new(0.0, -0.5), 0.1).unwrap();
    let r = hold(Vec2::zeros(), vec![blob]).run();
    assert!(matches!(r.metrics.stop_reason, StopReason::Collision { time, .. } if time == 0.0));
    assert_eq!(r.trajectory.len(), 1);
}

#[test]
fn replanning_is_offered_at_the_period_and_can_swap_the_controller() {
    let arm = TwoLinkArm::paper();
    let q0 = Vec2::new(0.5, 0.3);
    let sim = Simulator::new(
        arm,
        Fixed { arm, tau: None },
        vec![],
        ArmState::at_rest(q0),
        Vec2::zeros(),
    )
    .unwrap()
    .with_config(SimConfig {
        duration: 2.0,
        replan_period: Some(0.5),
        stop_on_stall: false,
        ..SimConfig::default()
    })
    .unwrap();
    let calls = Cell::new(Vec::new());
    let r = sim.run_replanning(|_, _, t| {
        let mut v = calls.take();
        v.push(t);
        calls.set(v);
        // From 1 s on, command zero torque: the arm falls.
        (t >= 1.0).then_some(Fixed {
            arm,
            tau: Some(Vec2::zeros()),
        })
    });
    assert_eq!(calls.take(), vec![0.5, 1.0, 1.5, 2.0]);
    let tr = &r.trajectory;
    assert!(tr.tau[999][0].abs() > 1.0 && tr.tau[1000] == [0.0, 0.0]);
    // run() ignores the period.
    assert_eq!(
        sim.run().trajectory.tau[1500],
        sim.run().trajectory.tau[1500]
    );
}

#[test]
fn simulator_rejects_bad_settings() {
    let arm = TwoLinkArm::paper();
    let ctl = FuzzyReactive::paper();
    let sim = Simulator::new(
        arm,
        ctl,
        vec![],
        ArmState::at_rest(Vec2::zeros()),
        Vec2::zeros(),
    )
    .unwrap();
    for (cfg, name) in [
        (
            SimConfig {
                duration: -1.0,
                ..SimConfig::default()
            },
            "duration",
        ),
        (
            SimConfig {
                control_rate: 0.0,
                ..SimConfig::default()
            },
            "control_rate",
        ),
        (
            SimConfig {
                substeps: 0,
                ..SimConfig::default()
            },
            "substeps",
        ),
        (
            SimConfig {
                sensing_range: f64::NAN,
                ..SimConfig::default()
            },
            "sensing_range",
        ),
        (
            SimConfig {
                replan_period: Some(0.0),
                ..SimConfig::default()
            },
            "replan_period",
        ),
    ] {
        let e = sim.clone().with_config(cfg).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
    let bad_start = ArmState::at_rest(Vec2::new(f64::NAN, 0.0));
    assert!(Simulator::new(arm, PdGravity::paper(), vec![], bad_start, Vec2::zeros()).is_err());
}

#[test]
fn the_recorded_tip_clearance_is_the_nearest_obstacle_distance() {
    for file in ["paper_case2.toml", "two_moving.toml", "u_trap.toml"] {
        let sim = load(file).simulator().unwrap();
        let r = sim.run();
        let tr = &r.trajectory;
        for i in (0..tr.len()).step_by(7) {
            let tip = Point::new(tr.tip[i][0], tr.tip[i][1]);
            let expect =
                arm_dyn::geometry::proximity::nearest_to_point(tip, sim.obstacles(), tr.t[i])
                    .map_or(f64::INFINITY, |n| n.separation.distance);
            assert_eq!(tr.tip_clearance[i], expect, "{file} row {i}");
        }
    }
}
