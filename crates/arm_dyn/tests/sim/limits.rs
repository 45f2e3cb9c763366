//! The known limits of the method (docs/design.md section 6), each with its scenario in
//! `scenarios/limits/` (and the Khatib U trap in `scenarios/u_trap.toml`), tested *as
//! limits*: each must show the failure it documents, never a success. The robust preset's
//! were traced with its untuned defaults (`common::untuned_robust_gains`,
//! `common::untuned_robust_safety`, pinned in the files that run it); each test also
//! asserts what the preset does now, with its tuned defaults. Run with
//! `cargo test -p arm_dyn --test sim limits:: -- --nocapture` to read the numbers.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::control::safety::config::ReturnSearch;
use arm_dyn::control::safety::SafetyConfig;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::model::joint_limit::{JointLimit, StopModel};
use arm_dyn::sim::outcome::StopReason;
use arm_dyn::sim::simulator::SimResult;
use arm_dyn::{Point, Vec2};

use crate::common::{load, run, untuned_robust_gains, untuned_robust_safety};
use crate::safety_limits::previous_preset;

pub(crate) fn report(label: &str, r: &SimResult) {
    let m = &r.metrics;
    let q2_max = r.trajectory.q.iter().fold(0.0f64, |a, q| a.max(q[1].abs()));
    eprintln!(
        "{label} [{}]: {:?}\n  success {} collided {} self {} final_error {:.4} rad final q {:.3?} \
         |q2|max {q2_max:.3}\n  min_clearance {:.4} m joint_path {:.3} rad max_step {:.2} N m/tick \
         peak_torque {:.1?} V rise {:?}",
        r.controller,
        m.stop_reason,
        m.success,
        m.collided,
        m.self_collided,
        m.final_error,
        [r.final_state.q.x, r.final_state.q.y],
        m.min_clearance,
        m.joint_path_length,
        m.max_torque_step,
        m.peak_torque,
        m.max_lyapunov_rise,
    );
}

/// What a robust preset makes of a `[safety]` table.
type SafetyFill = fn(SafetyConfig) -> SafetyConfig;

/// The robust preset with its untuned defaults (traced with them) and as it is now (tuned):
/// a label, the gains, and what the preset makes of a `[safety]` table (the tuned preset
/// fills it itself).
fn robust_presets() -> [(&'static str, FuzzyGains, SafetyFill); 2] {
    [
        (
            "robust preset before its tuned set",
            untuned_robust_gains(),
            untuned_robust_safety,
        ),
        ("robust preset", FuzzyGains::robust(), |c| c),
    ]
}

#[test]
fn stall_a_goal_near_an_obstacle_ends_off_the_goal() {
    let s = load("limits/stall_goal_near_obstacle.toml");
    let r = run(&s);
    report("stall near the goal", &r);
    let m = &r.metrics;
    assert!(
        matches!(m.stop_reason, StopReason::Stalled { .. }),
        "{:?}",
        m.stop_reason
    );
    assert!(!m.success && !m.collided);
    // docs/design.md: about 0.23 rad off for a goal 0.15 m from the obstacle.
    assert!(
        (0.1..0.4).contains(&m.final_error),
        "final error {}",
        m.final_error
    );

    // The robust preset without its goal fade (self-avoidance, anticipation, the safety
    // filter) parks short the same way: Table 2's CL/CR column still holds it off. With it
    // (the preset's default; its width was chosen on suite scenes, never on this one) the
    // distance inputs read far at the goal, the filter keeps the clearance, and the arm
    // settles on its goal without contact (docs/design.md sections 6 and 8). So with the
    // untuned defaults (traced with them) and with the tuned ones.
    for (label, gains, safety) in robust_presets() {
        let mut robust = s.clone();
        robust.safety = Some(safety(SafetyConfig::default()));
        robust.controller = ControllerConfig::Fuzzy(FuzzyGains {
            goal_fade: Some(0.0),
            ..gains
        });
        let r = run(&robust);
        report(
            &format!("stall near the goal, {label} without the goal fade"),
            &r,
        );
        assert!(
            matches!(r.metrics.stop_reason, StopReason::Stalled { .. }),
            "{label}: {:?}",
            r.metrics.stop_reason
        );
        robust.controller = ControllerConfig::Fuzzy(gains);
        let r = run(&robust);
        report(&format!("stall near the goal, {label} (goal fade)"), &r);
        assert!(
            r.metrics.success && !r.metrics.collided,
            "{label}: {:?}",
            r.metrics.stop_reason
        );
        assert!(r.metrics.min_clearance > 0.0, "{label}");
    }
}

#[test]
fn local_minimum_under_the_base_holds_the_paper_law_and_the_robust_return_leads_out() {
    let s = load("limits/local_minimum_under_base.toml");
    let r = run(&s);
    report("local minimum", &r);
    let m = &r.metrics;
    assert!(
        matches!(m.stop_reason, StopReason::Stalled { .. }),
        "{:?}",
        m.stop_reason
    );
    assert!(!m.success && !m.collided);
    let fold = r.final_state.q.y - s.goal_q().y;
    assert!(fold > 1.0, "q2 is only {fold} rad past its goal");
    // The robust preset is not purely reactive (docs/design.md section 6): its return takes
    // the straight way back once it is clear, and return's search plans round the disk
    // sooner. So with its defaults before the tuned set (traced with them) and with the
    // tuned ones (the preset now), whose straight course alone stalls short of the goal.
    for ((label, gains, safety), straight_reaches) in
        robust_presets().into_iter().zip([true, false])
    {
        let mut robust = s.clone();
        robust.controller = ControllerConfig::Fuzzy(gains);
        robust.safety = Some(safety(SafetyConfig::default()));
        let planned = run(&robust);
        report(&format!("local minimum, {label}"), &planned);
        robust.safety = Some(safety(SafetyConfig {
            return_search: Some(ReturnSearch::Straight),
            ..SafetyConfig::default()
        }));
        let straight = run(&robust);
        report(
            &format!("local minimum, {label}, return's straight course only"),
            &straight,
        );
        let (p, q) = (&planned.metrics, &straight.metrics);
        assert!(p.success && !p.collided && !q.collided, "{label}");
        assert_eq!(q.success, straight_reaches, "{label}: {:?}", q.stop_reason);
        let searched = p.time_to_goal.unwrap();
        assert!(
            q.time_to_goal.is_none_or(|t| searched + 5.0 < t),
            "{label}: {:?} against {:?}",
            p.time_to_goal,
            q.time_to_goal
        );
    }
}

#[test]
fn without_q2_limits_link_2_folds_through_link_1_and_it_is_reported() {
    let s = load("limits/self_collision_no_q2_limit.toml");
    let r = run(&s);
    report("no q2 limit", &r);
    let m = &r.metrics;
    assert!(
        matches!(m.stop_reason, StopReason::SelfCollision { .. }),
        "{:?}",
        m.stop_reason
    );
    assert!(m.self_collided && !m.success && m.self_collision_count == 1);

    // The remedy the simulator offers: a q2 stop. Both models keep link 2 off link 1.
    for (stop, name) in [
        (StopModel::default(), "spring-damper"),
        (StopModel::Inelastic, "inelastic"),
    ] {
        let mut limited = s.clone();
        limited.limits.q2 = Some(JointLimit {
            min: -2.6,
            max: 2.6,
            model: stop,
        });
        let r = run(&limited);
        report(&format!("q2 limited to +-2.6 rad ({name})"), &r);
        assert!(
            !r.metrics.self_collided,
            "{name}: {:?}",
            r.metrics.stop_reason
        );
        let q2_max = r.trajectory.q.iter().fold(0.0f64, |a, q| a.max(q[1].abs()));
        assert!(q2_max <= 2.6 + 0.02, "{name}: |q2| reached {q2_max}");
    }

    // The robust preset before its tuned set without the filter's swept barriers and
    // evasion (self-avoidance, the filter's q2 barrier at +-2.6 rad) does not lift this one:
    // the disk corners link 2, the filter puts the obstacle before the joint range, and the
    // arm still folds, later.
    let mut robust = s.clone();
    robust.controller = ControllerConfig::Fuzzy(untuned_robust_gains());
    let no_sweep = SafetyConfig {
        sweep_time: Some(0.0),
        evasion_horizon: Some(0.0),
        ..SafetyConfig::default()
    };
    robust.safety = Some(untuned_robust_safety(no_sweep));
    let r = run(&robust);
    report(
        "no q2 limit, robust preset before its tuned set, without the sweep",
        &r,
    );
    assert!(r.metrics.self_collided, "{:?}", r.metrics.stop_reason);
    assert!(r.metrics.stop_reason.time() > m.stop_reason.time());
    // With them (the previous preset: 1 s sweep, constant-velocity evasion; the sweep time
    // was chosen on suite scenes, never on this one) link 2 leaves the disk's path instead of
    // folding ahead of it, and so it does with the space-time search and return, no sweep,
    // and with the preset now (its tuned gains and filter): no contact of any kind, and
    // the arm ends at its goal (docs/design.md sections 6 and 8). The tuned set does so
    // even without evasion.
    let tuned = ControllerConfig::Fuzzy(FuzzyGains::robust());
    for (label, controller, safety) in [
        (
            "no q2 limit, the previous robust preset (swept barriers)",
            robust.controller,
            Some(untuned_robust_safety(previous_preset(
                SafetyConfig::default(),
            ))),
        ),
        (
            "no q2 limit, robust preset before its tuned set",
            robust.controller,
            Some(untuned_robust_safety(SafetyConfig::default())),
        ),
        ("no q2 limit, robust preset", tuned, None),
        (
            "no q2 limit, robust preset without the sweep",
            tuned,
            Some(no_sweep),
        ),
    ] {
        robust.controller = controller;
        robust.safety = safety;
        let r = run(&robust);
        report(label, &r);
        assert!(
            !r.metrics.self_collided && !r.metrics.collided,
            "{label}: {:?}",
            r.metrics.stop_reason
        );
        assert!(
            r.metrics.final_error < 0.01,
            "{label}: final error {}",
            r.metrics.final_error
        );
    }
}

#[test]
fn the_torque_steps_when_the_nearest_obstacle_changes_side() {
    let s = load("limits/torque_steps_side_change.toml");
    let r = run(&s);
    report("torque steps", &r);
    // docs/design.md: up to 12 N m per 1 ms tick.
    assert!(
        r.metrics.max_torque_step >= 8.0,
        "max step {}",
        r.metrics.max_torque_step
    );

    // The simulator's rate limit bounds it (state in the simulator, not the controller).
    let mut limited = s.clone();
    limited.limits.torque.rate_limit = Some([2000.0, 2000.0]);
    let rl = run(&limited);
    report("torque steps, rate limit 2000 N m/s", &rl);
    assert!(
        rl.metrics.max_torque_step <= 2.0 + 1e-9,
        "{}",
        rl.metrics.max_torque_step
    );
    assert!(!rl.metrics.collided);

    let mut filtered = s.clone();
    filtered.limits.torque.filter_time_constant = Some(0.01);
    let lp = run(&filtered);
    report("torque steps, low-pass 10 ms", &lp);
    assert!(lp.metrics.max_torque_step < 0.2 * r.metrics.max_torque_step);
}

#[test]
fn a_fast_head_on_obstacle_still_hits_the_arm() {
    let s = load("limits/fast_head_on_obstacle.toml");
    let r = run(&s);
    report("fast obstacle 0.8 m/s", &r);
    let m = &r.metrics;
    assert!(
        matches!(m.stop_reason, StopReason::Collision { obstacle: 2, .. }),
        "{:?}",
        m.stop_reason
    );
    assert!(m.collided && !m.success);

    // The same encounter (the disk reaches y = -1.4 m at t = 4 s) at lower speeds: the
    // margin shrinks as the obstacle gets faster.
    let mut margins = Vec::new();
    for v in [0.3, 0.4, 0.5, 0.6] {
        let mut slower = s.clone();
        let o = &mut slower.obstacles[2];
        o.center = Some(Point::new(-0.5, -1.4 - 4.0 * v));
        o.motion = Motion::ConstantVelocity {
            velocity: Vec2::new(0.0, v),
        };
        let r = run(&slower);
        eprintln!(
            "  {v} m/s: {:?}, min clearance {:.4} m",
            r.metrics.stop_reason, r.metrics.min_clearance
        );
        margins.push(r.metrics.min_clearance);
        assert!(!r.metrics.collided, "{v} m/s");
    }
    assert!(margins.windows(2).all(|w| w[1] < w[0]), "{margins:?}");

    // The robust preset (anticipation and the safety filter; never tuned on this scene)
    // answers the 0.8 m/s disk in time and reaches the goal, with its untuned defaults and
    // with its tuned ones.
    for (label, gains, safety) in robust_presets() {
        let mut robust = s.clone();
        robust.controller = ControllerConfig::Fuzzy(gains);
        robust.safety = Some(safety(SafetyConfig::default()));
        let r = run(&robust);
        report(&format!("fast obstacle 0.8 m/s, {label}"), &r);
        assert!(
            !r.metrics.collided && r.metrics.success,
            "{label}: {:?}",
            r.metrics.stop_reason
        );
    }
}

#[test]
fn the_harmonic_lyapunov_function_rises_with_a_moving_obstacle() {
    let s = load("limits/harmonic_moving_obstacle.toml");
    let r = run(&s);
    report("harmonic, moving obstacle, field rebuilt every 0.25 s", &r);
    let rise = r
        .metrics
        .max_lyapunov_rise
        .expect("harmonic has a potential");
    assert!(rise > 0.1, "V rose by only {rise} J");
}

#[test]
fn khatib_in_the_u_trap_is_reported_stuck_not_successful() {
    let s = load("u_trap.toml");
    let r = run(&s);
    report("Khatib in the U trap", &r);
    let m = &r.metrics;
    assert!(
        matches!(m.stop_reason, StopReason::Stalled { .. }),
        "{:?}",
        m.stop_reason
    );
    assert!(!m.success && !m.collided && m.time_to_goal.is_none());
    assert!(m.final_error > 0.5);
}

#[test]
fn joint_limit_models_validate() {
    assert!(JointLimit::new(-1.0, 1.0, StopModel::Inelastic).is_ok());
    assert!(JointLimit::new(1.0, -1.0, StopModel::default()).is_err());
}
