//! The known limits of the method (docs/design.md section 6), each with its scenario in
//! `scenarios/limits/` (and the Khatib U trap in `scenarios/u_trap.toml`), tested *as
//! limits*: each must show the failure it documents, never a success. Run with
//! `cargo test -p arm_dyn --test sim limits:: -- --nocapture` to read the numbers.

use arm_dyn::control::config::ControllerConfig;
use arm_dyn::control::fuzzy_reactive::FuzzyGains;
use arm_dyn::control::pd_gravity::PdGains;
use arm_dyn::control::safety::config::{EvasionSearch, ReturnSearch};
use arm_dyn::control::safety::SafetyConfig;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::model::joint_limit::{JointLimit, StopModel};
use arm_dyn::model::kinematics::Link;
use arm_dyn::sim::outcome::StopReason;
use arm_dyn::sim::simulator::SimResult;
use arm_dyn::{Point, Vec2};

use crate::common::{load, run};

fn report(label: &str, r: &SimResult) {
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
    // filter) parks short the same way: Table 2's CL/CR column still holds it off.
    let mut robust = s.clone();
    robust.controller = ControllerConfig::Fuzzy(FuzzyGains {
        goal_fade: Some(0.0),
        ..FuzzyGains::robust()
    });
    let r = run(&robust);
    report(
        "stall near the goal, robust preset without the goal fade",
        &r,
    );
    assert!(
        matches!(r.metrics.stop_reason, StopReason::Stalled { .. }),
        "{:?}",
        r.metrics.stop_reason
    );
    // With it (the preset's default; its width was chosen on suite scenes, never on this
    // one) the distance inputs read far at the goal, the filter keeps the clearance, and the
    // arm settles on its goal without contact (docs/design.md sections 6 and 8).
    robust.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    let r = run(&robust);
    report("stall near the goal, robust preset (goal fade)", &r);
    assert!(
        r.metrics.success && !r.metrics.collided,
        "{:?}",
        r.metrics.stop_reason
    );
    assert!(r.metrics.min_clearance > 0.0);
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
    // sooner.
    let mut robust = s.clone();
    robust.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    let planned = run(&robust);
    report("local minimum, robust preset", &planned);
    robust.safety = Some(SafetyConfig {
        return_search: Some(ReturnSearch::Straight),
        ..SafetyConfig::default()
    });
    let straight = run(&robust);
    report(
        "local minimum, robust preset, return's straight course only",
        &straight,
    );
    let (p, q) = (&planned.metrics, &straight.metrics);
    assert!(p.success && q.success && !p.collided && !q.collided);
    assert!(
        p.time_to_goal.unwrap() + 5.0 < q.time_to_goal.unwrap(),
        "{:?} against {:?}",
        p.time_to_goal,
        q.time_to_goal
    );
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

    // The robust preset without the filter's swept barriers (self-avoidance, the filter's
    // q2 barrier at +-2.6 rad) does not lift this one: the disk corners link 2, the filter
    // puts the obstacle before the joint range, and the arm still folds, later.
    let mut robust = s.clone();
    robust.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    robust.safety = Some(SafetyConfig {
        sweep_time: Some(0.0),
        evasion_horizon: Some(0.0),
        ..SafetyConfig::default()
    });
    let r = run(&robust);
    report("no q2 limit, robust preset without the sweep", &r);
    assert!(r.metrics.self_collided, "{:?}", r.metrics.stop_reason);
    assert!(r.metrics.stop_reason.time() > m.stop_reason.time());
    // With them (the previous preset: 1 s sweep, constant-velocity evasion; the sweep time
    // was chosen on suite scenes, never on this one) link 2 leaves the disk's path instead of
    // folding ahead of it, and so it does with the preset's evasion now (the space-time
    // search and return, no sweep): no contact of any kind, and the arm ends at its goal
    // (docs/design.md sections 6 and 8).
    for (label, safety) in [
        (
            "no q2 limit, the previous robust preset (swept barriers)",
            Some(previous_preset(SafetyConfig::default())),
        ),
        ("no q2 limit, robust preset", None),
    ] {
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
    // answers the 0.8 m/s disk in time and reaches the goal.
    let mut robust = s.clone();
    robust.controller = ControllerConfig::Fuzzy(FuzzyGains::robust());
    let r = run(&robust);
    report("fast obstacle 0.8 m/s, robust preset", &r);
    assert!(
        !r.metrics.collided && r.metrics.success,
        "{:?}",
        r.metrics.stop_reason
    );
}

/// docs/design.md section 8: the safety filter keeps the clearance by the smallest change of
/// torque, which folds the light link 2 first; a slow disk rising under the folded arm then
/// corners it at the elbow stop, where joint 1 alone cannot open the gap within its limit.
/// PD plus gravity meets it with or without the swept barriers, the robust preset without
/// them; with them the robust preset gets out of the disk's path and does not collide, but
/// is still on its way at the end of the scene, and with the constant-velocity evasion as
/// well (the preset before the space-time search) it reaches its goal. The preset with the
/// space-time search and return's straight course only (no sweep) does not collide either
/// but ends parked folded beside the static disk, 2.7 rad from its goal: a local minimum
/// after the escape. Return's search (the preset now) leads out of it to the goal (this
/// scene is of suite seed 2, on which the sweep time and the evasion horizon were chosen,
/// not return's search: SUITE.md has the held-out measurements).
#[test]
fn a_slow_mover_corners_the_folded_arm_behind_the_safety_filter() {
    let s = load("limits/filter_fold_corner.toml");
    assert!(s.safety.is_some(), "the scenario runs the filter");
    let robust = ControllerConfig::Fuzzy(FuzzyGains::robust());
    let with_sweep = |t: f64| {
        let mut c = s.safety.unwrap();
        c.sweep_time = Some(t);
        // Without evasion: the corner as the barriers alone meet it.
        c.evasion_horizon = Some(0.0);
        Some(c)
    };
    for (label, controller, safety) in [
        ("PD plus gravity + filter", s.controller, s.safety),
        (
            "PD plus gravity + swept filter",
            s.controller,
            with_sweep(1.0),
        ),
        ("robust preset without sweep", robust, with_sweep(0.0)),
    ] {
        let mut scene = s.clone();
        scene.controller = controller;
        scene.safety = safety;
        let r = run(&scene);
        report(&format!("fold corner, {label}"), &r);
        let m = &r.metrics;
        assert!(
            matches!(m.stop_reason, StopReason::Collision { obstacle: 2, .. }),
            "{label}: {:?}",
            m.stop_reason
        );
        // Folded onto the elbow stop (2.6 rad) when the disk arrives, after the filter
        // could not hold its rows within the torque limits for a long while.
        assert!(
            r.final_state.q.y.abs() > 2.55,
            "{label}: q2 {}",
            r.final_state.q.y
        );
        let infeasible = m.safety_infeasible_ticks.expect("filter metrics");
        assert!(infeasible > 100, "{label}: {infeasible} infeasible ticks");
    }
    // The robust preset with the swept barriers but without evasion leaves the disk's path
    // and does not collide, still on its way at the end; with the constant-velocity evasion
    // too (the previous preset: the look ahead sees the disk's path while the arm still
    // waits in it) it reaches its goal. Both were chosen on suite seed 2, of which this
    // scene is one.
    let mut scene = s.clone();
    scene.controller = robust;
    scene.safety = with_sweep(1.0);
    let r = run(&scene);
    report(
        "fold corner, robust preset (swept barriers, no evasion)",
        &r,
    );
    assert!(
        !r.metrics.collided && !r.metrics.success,
        "{:?}",
        r.metrics.stop_reason
    );
    scene.safety = s.safety.map(|c| SafetyConfig {
        evasion_horizon: None,
        ..previous_preset(c)
    });
    let r = run(&scene);
    report(
        "fold corner, the previous robust preset (swept barriers, constant-velocity evasion)",
        &r,
    );
    assert!(
        !r.metrics.collided && r.metrics.success,
        "{:?}",
        r.metrics.stop_reason
    );
    scene.safety = s.safety.map(|c| SafetyConfig {
        sweep_time: None,
        evasion_horizon: None,
        ..c
    });
    let r = run(&scene);
    report("fold corner, robust preset", &r);
    let m = &r.metrics;
    assert!(
        !m.collided && m.success,
        "{:?}, final error {}",
        m.stop_reason,
        m.final_error
    );
    let searched = m.time_to_goal.expect("success");
    // Without return's search (its straight course only) the arm stays clear of the disk
    // and, after the escape, waits folded beside the static disk: it parked there for good
    // before evasion's 8 s hold tier (2026-12-24); now it reaches the goal at 21.5 s, long
    // after return's search (7.1 s).
    scene.safety = scene.safety.map(|c| SafetyConfig {
        return_search: Some(ReturnSearch::Straight),
        ..c
    });
    let r = run(&scene);
    report(
        "fold corner, robust preset with return's straight course only",
        &r,
    );
    let m = &r.metrics;
    assert!(
        !m.collided && m.time_to_goal.is_none_or(|t| t > searched + 5.0),
        "{:?}, final error {}",
        m.stop_reason,
        m.final_error
    );
}

/// The robust preset's `[safety]` as it was before the space-time search: 1 s swept
/// barriers, the 25 constant velocities, no return (each key set, so the preset's present
/// defaults do not fill them).
fn previous_preset(c: SafetyConfig) -> SafetyConfig {
    SafetyConfig {
        sweep_time: Some(1.0),
        evasion_search: Some(EvasionSearch::Velocities),
        return_clearance: Some(0.0),
        ..c
    }
}

/// docs/design.md section 8, evasion's limit: a corner that no constant joint velocity
/// leaves. A disk crossing just under the shoulder makes link 1 swing ahead of it until it
/// lies above the disk's path, where link 2 hangs into that path below the static disk;
/// every one of evasion's 25 candidate velocities then collides within its rollout, the best
/// of them is to stand still, and the crossing disk touches link 2 (the robust preset as it
/// was, [`previous_preset`]; the preset now searches cells and time instead and leads out,
/// `space_time_search_leads_out_of_the_evasion_corner`). Without evasion the same preset
/// folds link 2 up behind the disk and reaches the goal, as Khatib's controller does; the
/// paper's law and PD plus gravity are hit by link 1 much earlier. (Suite seed 2, on which
/// evasion's settings were chosen: a limit of the design, not luck of a held-out scene.)
#[test]
fn evasion_holds_still_in_a_corner_no_constant_velocity_leaves() {
    let mut s = load("limits/evasion_corner_two_movers.toml");
    assert!(
        s.safety.is_some(),
        "the scenario runs the robust preset's filter"
    );
    s.safety = s.safety.map(previous_preset);
    let r = run(&s);
    report("evasion corner, the previous robust preset", &r);
    let m = &r.metrics;
    assert!(
        matches!(
            m.stop_reason,
            StopReason::Collision {
                link: Link::Second,
                obstacle: 3,
                ..
            }
        ),
        "{:?}",
        m.stop_reason
    );
    let evading = m.safety_evasion_fraction.expect("filter metrics");
    assert!(evading > 0.1, "evading in {evading} of the ticks");

    let mut no_evasion = s.clone();
    no_evasion.safety = s.safety.map(|c| SafetyConfig {
        evasion_horizon: Some(0.0),
        ..c
    });
    let r = run(&no_evasion);
    report("evasion corner, robust preset without evasion", &r);
    assert!(
        r.metrics.success && !r.metrics.collided,
        "{:?}",
        r.metrics.stop_reason
    );

    for (label, controller) in [
        (
            "the paper's law",
            ControllerConfig::Fuzzy(FuzzyGains::default()),
        ),
        (
            "PD plus gravity",
            ControllerConfig::PdGravity(PdGains::default()),
        ),
    ] {
        let mut scene = s.clone();
        scene.controller = controller;
        scene.safety = None;
        let r = run(&scene);
        report(&format!("evasion corner, {label}"), &r);
        assert!(
            matches!(
                r.metrics.stop_reason,
                StopReason::Collision {
                    link: Link::First,
                    obstacle: 3,
                    ..
                }
            ),
            "{label}: {:?}",
            r.metrics.stop_reason
        );
    }
}

/// The same corner with `evasion_search = "space_time"`: a course that bends (cells and
/// time, not one velocity held) leads out and the arm is never hit, keeping more than the
/// search's deepest margin (0.06 m; 0.0995 m measured, 0.16 m before evasion's 8 s hold
/// tier) from every obstacle, where the constant-velocity search above is hit. With the 1 s swept
/// barriers and no return it then parks folded beside the static disk (the local minimum
/// of docs/design.md section 6, 3 rad from the goal at the time limit); the robust preset
/// (the search, return, no sweep) reaches the goal. The search's settings were chosen on
/// suite seeds 1 and 3-9, not on this scene (seed 2).
#[test]
fn space_time_search_leads_out_of_the_evasion_corner() {
    let s = load("limits/evasion_corner_two_movers.toml");
    let mut searched = s.clone();
    searched.safety = s.safety.map(|c| SafetyConfig {
        evasion_search: Some(EvasionSearch::SpaceTime),
        ..previous_preset(c)
    });
    let r = run(&searched);
    report(
        "evasion corner, space-time search, swept barriers, no return",
        &r,
    );
    let m = &r.metrics;
    assert!(
        !m.collided && !m.self_collided && !m.success,
        "{:?}",
        m.stop_reason
    );
    assert!(
        m.min_clearance > 0.06,
        "min clearance {} m",
        m.min_clearance
    );
    let evading = m.safety_evasion_fraction.expect("filter metrics");
    assert!(evading > 0.05, "evading in {evading} of the ticks");

    let r = run(&s);
    report("evasion corner, robust preset", &r);
    assert!(
        r.metrics.success && !r.metrics.collided,
        "{:?}",
        r.metrics.stop_reason
    );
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
