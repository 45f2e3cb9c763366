//! The paper's section V cases as shipped in `scenarios/` (docs/design.md section 5), run with the
//! fuzzy controller and the prototype gains of docs/design.md section 3, plus the baselines on the
//! same scenes. Run with `cargo test -p arm_dyn --test scenario paper_cases:: -- --nocapture` to read
//! the measured metrics.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::harmonic::HarmonicParams;
use arm_dyn::control::pd_gravity::PdGains;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::scenario::Scenario;
use arm_dyn::sim::outcome::StopReason;
use arm_dyn::sim::simulator::SimResult;
use arm_dyn::{Point, Vec2};

use crate::common::{load, paper_obstacles, run, PAPER_GOAL, PAPER_START};

fn opt(v: Option<f64>) -> String {
    v.map_or("-".to_owned(), |v| format!("{v:.4}"))
}

fn report(label: &str, r: &SimResult) {
    let m = &r.metrics;
    eprintln!(
        "{label} [{}]: {:?}\n  success {} collided {} self {} time_to_goal {} final_error {:.4} rad \
         min_clearance {:.4} m\n  joint_path {:.3} rad tip_path {:.3} m peak_torque {:.1?} rms {:.1?} \
         max_step {:.2} N m/tick\n  tip_speed near {} far {} m/s | peak_tip near {} far {} | \
         approach near {} far {} rad/s | V rise {}",
        r.controller,
        m.stop_reason,
        m.success,
        m.collided,
        m.self_collided,
        opt(m.time_to_goal),
        m.final_error,
        m.min_clearance,
        m.joint_path_length,
        m.tip_path_length,
        m.peak_torque,
        m.rms_torque,
        m.max_torque_step,
        opt(m.tip_speed_near),
        opt(m.tip_speed_far),
        opt(m.peak_tip_speed_near),
        opt(m.peak_tip_speed_far),
        opt(m.approach_rate_near),
        opt(m.approach_rate_far),
        opt(m.max_lyapunov_rise),
    );
}

fn straight_line(s: &Scenario) -> f64 {
    (s.goal_q() - s.start_state().q).norm()
}

#[test]
fn case_1a_takes_the_long_way_round_without_collision_and_slows_near_obstacles() {
    let r1a = run(&PaperCase::Case1a.scenario());
    let r1b = run(&PaperCase::Case1b.scenario());
    report("Case 1a", &r1a);
    let m = &r1a.metrics;
    assert!(m.success, "{:?}", m.stop_reason);
    assert!(!m.collided && !m.self_collided && m.collisions.is_empty());
    assert!(m.final_error <= 0.05);
    let ratio = m.joint_path_length / r1b.metrics.joint_path_length;
    eprintln!("  joint path 1a / 1b = {ratio:.3}");
    assert!(
        ratio >= 1.5,
        "1a path {} vs 1b {}",
        m.joint_path_length,
        r1b.metrics.joint_path_length
    );
    let (near, far) = (m.tip_speed_near.unwrap(), m.tip_speed_far.unwrap());
    assert!(near < far, "mean tip speed near {near} >= far {far}");
}

#[test]
fn case_1b_goes_nearly_straight() {
    let s = PaperCase::Case1b.scenario();
    let r = run(&s);
    report("Case 1b", &r);
    let m = &r.metrics;
    assert!(m.success, "{:?}", m.stop_reason);
    assert!(!m.collided && !m.self_collided);
    let line = straight_line(&s);
    let excess = (m.joint_path_length - line).abs() / line;
    eprintln!(
        "  joint path {:.4} rad vs straight line {line:.4} rad: {:.2}%",
        m.joint_path_length,
        100.0 * excess
    );
    assert!(excess <= 0.10);
}

#[test]
fn case_2_avoids_the_moving_obstacle_and_progress_slows_near_it() {
    let r = run(&PaperCase::Case2.scenario());
    report("Case 2", &r);
    let m = &r.metrics;
    assert!(m.success, "{:?}", m.stop_reason);
    assert!(!m.collided && !m.self_collided && m.collisions.is_empty());
    let (near, far) = (m.approach_rate_near.unwrap(), m.approach_rate_far.unwrap());
    assert!(near < far, "approach rate near {near} >= far {far}");
}

#[test]
fn pd_plus_gravity_collides_in_case_2() {
    let mut s = PaperCase::Case2.scenario();
    s.controller = ControllerConfig::PdGravity(PdGains::default());
    let r = run(&s);
    report("Case 2, PD plus gravity", &r);
    let m = &r.metrics;
    assert!(m.collided && !m.success);
    assert!(matches!(m.stop_reason, StopReason::Collision { .. }));
}

/// Appendix B, proof 2: with static obstacles `V = j_art + 1/2 qdot^T M qdot` is
/// non-increasing along the closed loop of (16) (`Vdot = -qdot^T K_D qdot`). Sampled at
/// 1 kHz, RK4's error and the rounding of `j_art` (a sum over ~hundreds of panels) are the
/// only way for it to rise; the tolerance is 1e-9 of the initial value.
#[test]
fn harmonic_lyapunov_function_never_rises_on_static_scenes() {
    for file in ["paper_case1a.toml", "paper_case1b.toml", "free_space.toml"] {
        let mut s = load(file);
        s.controller = ControllerConfig::Harmonic(HarmonicParams::default());
        let r = run(&s);
        report(&format!("{file}, harmonic"), &r);
        let v0 = r.trajectory.lyapunov[0];
        let rise = r
            .metrics
            .max_lyapunov_rise
            .expect("the harmonic controller has a potential");
        eprintln!("  V(0) = {v0:.4} J, largest rise {rise:.3e} J");
        assert!(
            rise <= 1e-9 * v0.abs().max(1.0),
            "{file}: V rose by {rise} J"
        );
        assert!(!r.metrics.collided, "{file}: {:?}", r.metrics.stop_reason);
    }
}

#[test]
fn the_same_scenario_twice_gives_bit_identical_trajectories() {
    for case in [PaperCase::Case1a, PaperCase::Case2] {
        let (file, s) = (case.file_name(), case.scenario());
        let (a, b) = (run(&s), run(&s));
        assert!(a.trajectory.bitwise_eq(&b.trajectory), "{file}");
        assert_eq!(a.metrics, b.metrics);
        assert_eq!(a.final_state.q.x.to_bits(), b.final_state.q.x.to_bits());
        eprintln!("{file}: {} rows bit-identical", a.trajectory.len());
    }
}

/// The scenes the other targets take from `PaperCase` (`common::paper_obstacles`,
/// `PAPER_START`, `PAPER_GOAL`) are docs/design.md section 5's, and the compiled-in files are
/// the shipped ones.
#[test]
fn the_paper_cases_are_spec_section_5() {
    let box_at = |x, y| Obstacle::boxed(Point::new(x, y), Vec2::new(0.25, 0.08), 0.0).unwrap();
    let disk = Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap();
    let rising = Obstacle::disk(Point::new(-0.5, -2.6), 0.12)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.3)).unwrap())
        .unwrap();
    let case_1b = vec![box_at(1.3, 0.5), disk.clone()];
    assert_eq!(
        paper_obstacles(PaperCase::Case1a),
        vec![box_at(0.739, -1.531), disk]
    );
    assert_eq!(paper_obstacles(PaperCase::Case1b), case_1b);
    assert_eq!(
        paper_obstacles(PaperCase::Case2),
        [case_1b, vec![rising]].concat()
    );
    for case in PaperCase::ALL {
        let s = case.scenario();
        assert_eq!(s, load(case.file_name()), "Case {case}");
        assert_eq!(s.start_state(), arm_dyn::ArmState::at_rest(PAPER_START));
        assert_eq!(s.goal_q(), PAPER_GOAL);
    }
}
