//! The squeeze (docs/design.md section 8): a disk crossing the arm's sweep along a
//! horizontal line through the goal pose, and one rising at the side. The cell nearest the
//! goal that clears the crossing disk for 3 s lies just ahead of it; an evasion that keeps
//! taking it retreats ahead of the disk, folded across its path, until joint 2's range or
//! the rising disk stops it, and the disk hits link 2. Three scenes of suite family
//! `two_movers` (seeds 7, 17 and 4, scenes 64, 49 and 91; speeds up to 0.4 m/s) where the
//! robust preset with evasion's 3 s hold alone was hit at 6.7, 6.35 and 6.31 s. With the
//! 8 s hold tier the search leaves the path and the arm reaches its goal. The tier and the
//! 0.16 m margin were chosen on suite seeds 3-17, of which these scenes are three. What is
//! left of the squeeze is a limit, tested as one below. Three more scenes of the family, at
//! 0.4-0.6 m/s, guard swept returns (evasion's search, not the controller, takes the arm
//! when return's search finds nothing that holds clear of the movers), and a `rising`
//! scene that it does so only when evasion's course goes through every layer.

use arm_dyn::scenario::Scenario;
use arm_dyn::sim::outcome::StopReason;

use crate::common::{run, with_tuned_robust_preset, with_untuned_robust_preset};

/// A two_movers scene of the suite: start and goal (rad), the rising disk's x (m), start y
/// (m), speed (m/s) and radius (m), and the crossing disk's start (m), speed (m/s, signed
/// along x) and radius (m).
fn scene(
    start: [f64; 2],
    goal: [f64; 2],
    rising: [f64; 4],
    crossing: ([f64; 2], f64, f64),
) -> Scenario {
    let ([cx, cy], cv, cr) = crossing;
    scene_with(
        start,
        goal,
        rising,
        &format!(
            r#"
[[obstacles]]
shape = "disk"
center = [{cx}, {cy}]
radius = {cr}
motion = {{ kind = "constant_velocity", velocity = [{cv}, 0.0] }}
"#
        ),
    )
}

/// A rising scene of the suite (the paper's box and static disk, the suite's arm, the
/// robust preset with the untuned defaults these scenes were traced with,
/// [`with_untuned_robust_preset`]): start and goal (rad) and the rising disk's x (m), start y
/// (m), speed (m/s) and radius (m).
fn rising_scene(start: [f64; 2], goal: [f64; 2], rising: [f64; 4]) -> Scenario {
    scene_with(start, goal, rising, "")
}

/// [`rising_scene`] with `more` (TOML: further obstacles) appended.
fn scene_with(start: [f64; 2], goal: [f64; 2], rising: [f64; 4], more: &str) -> Scenario {
    let [rx, ry, rv, rr] = rising;
    Scenario::from_toml_str(&format!(
        r#"
name = "squeeze"
[arm]
preset = "paper"
torque_limits = [150.0, 40.0]
[controller]
kind = "fuzzy"
preset = "robust"
[start]
q = [{}, {}]
[goal]
q = [{}, {}]
[limits.q2]
min = -2.6
max = 2.6
stop = "spring_damper"
[[obstacles]]
shape = "box"
center = [1.3, 0.5]
half_extents = [0.25, 0.08]
[[obstacles]]
shape = "disk"
center = [-1.3, 0.25]
radius = 0.15
[[obstacles]]
shape = "disk"
center = [{rx}, {ry}]
radius = {rr}
motion = {{ kind = "constant_velocity", velocity = [0.0, {rv}] }}
{more}"#,
        start[0], start[1], goal[0], goal[1]
    ))
    .map(|s| with_untuned_robust_preset(&s))
    .expect("a valid scene")
}

#[test]
fn evasion_leaves_a_crossing_disks_path_rather_than_retreat_ahead_of_it() {
    let scenes = [
        (
            "two_movers 7/64",
            scene(
                [-0.9247, 0.1879],
                [1.1895, 0.1113],
                [-1.2797, -2.4216, 0.3821, 0.12],
                ([2.5257, -0.4559], -0.3057, 0.1342),
            ),
        ),
        (
            "two_movers 17/49",
            scene(
                [-1.197, 0.334],
                [0.8468, 0.3325],
                [-0.8019, -2.5448, 0.3966, 0.12],
                ([2.1576, -0.6273], -0.328, 0.1115),
            ),
        ),
        (
            "two_movers 4/91",
            scene(
                [1.1513, 0.1643],
                [-0.959, 0.39],
                [1.4478, -2.5884, 0.1972, 0.12],
                ([-2.5814, -0.5646], 0.3582, 0.1245),
            ),
        ),
    ];
    assert_all_reach_their_goals(&scenes);
}

/// Swept returns (docs/design.md section 8): when return's search finds no cell that, held
/// still, stays clear of the movers, evasion's search takes the arm if its course goes
/// through every layer, where the controller took it before. Three two_movers scenes of
/// suite seeds 4, 6 and 8 (scenes 60, 51 and 88, movers at 0.4-0.6 m/s, chosen among the
/// dev seeds where the change was measured): return's search is swept from 2.2, 2.0 and
/// 3.5 s on, and with the controller holding the arm then the rising disk hit link 2 at 4.0
/// and 3.8 s and the crossing disk at 5.7 s. With evasion the arm reaches its goal.
#[test]
// 0.5235 m/s is a disk's speed, not pi / 6.
#[allow(clippy::approx_constant)]
fn a_swept_return_hands_the_arm_to_evasion_rather_than_to_the_controller() {
    let scenes = [
        (
            "two_movers 4/60 (0.4-0.6 m/s)",
            scene(
                [-1.1983, 0.1248],
                [1.0537, 0.4446],
                [-0.4368, -2.7235, 0.5579, 0.12],
                ([-2.529, -0.7893], 0.4616, 0.1265),
            ),
        ),
        (
            "two_movers 6/51 (0.4-0.6 m/s)",
            scene(
                [-1.176, 0.1776],
                [1.0076, 0.1137],
                [-0.4028, -2.6542, 0.5743, 0.12],
                ([2.1458, -0.8092], -0.4003, 0.1307),
            ),
        ),
        (
            "two_movers 8/88 (0.4-0.6 m/s)",
            scene(
                [0.9695, 0.3596],
                [-0.8614, 0.4338],
                [0.8024, -2.4693, 0.5235, 0.12],
                ([-2.5608, -0.6491], 0.4283, 0.1331),
            ),
        ),
    ];
    assert_all_reach_their_goals(&scenes);
}

/// Swept returns take evasion's course only when it goes through every layer. Suite family
/// `rising`, seed 8, scene 18 (a dev scene, 0.23 m/s): return's search is swept from
/// about 11.4 s on, when evasion's deepest course reaches 5 of its 24 layers; taking that
/// step led the arm into a shrinking pocket and the rising disk hit link 2 at 12.9 s. Left to
/// the controller there, as the preset does, the arm reaches its goal.
#[test]
fn a_swept_return_stays_with_the_controller_when_evasion_has_no_whole_course() {
    let s = rising_scene(
        [0.9386, 0.1676],
        [-1.1589, 0.1899],
        [-0.8006, -2.7402, 0.2303, 0.12],
    );
    assert_all_reach_their_goals(&[("rising 8/18", s)]);
}

/// Each labelled scene reaches its goal without a collision, with the untuned defaults it
/// was traced with (the scene's) and with the preset's tuned ones.
fn assert_all_reach_their_goals(scenes: &[(&str, Scenario)]) {
    for (label, s) in scenes {
        assert_reaches(label, s);
        assert_reaches(
            &format!("{label}, tuned defaults"),
            &with_tuned_robust_preset(s),
        );
    }
}

/// `s` reaches its goal without a contact of any kind.
fn assert_reaches(label: &str, s: &Scenario) {
    let m = run(s).metrics;
    eprintln!(
        "{label}: {:?}, min clearance {:.3} m",
        m.stop_reason, m.min_clearance
    );
    assert!(
        m.success && !m.collided && !m.self_collided,
        "{label}: {:?}",
        m.stop_reason
    );
}

/// A limit (docs/design.md section 6): after an escape upward beside the box, the rising
/// disk squeezes the arm against it (`scenarios/limits/squeeze_rising_disk_box.toml`, a
/// held-out suite scene found after the measurement). The robust preset with its untuned
/// defaults (which the file pins, as traced) is hit by the rising disk; the test asserts the
/// failure it documents, and that the tuned defaults pass the scene.
#[test]
fn a_rising_disk_still_squeezes_the_escaped_arm_against_the_box() {
    let s = crate::common::load("limits/squeeze_rising_disk_box.toml");
    let r = run(&s);
    let m = &r.metrics;
    eprintln!(
        "squeeze against the box, robust preset before its tuned set: {:?}, evading {:?} of the ticks",
        m.stop_reason, m.safety_evasion_fraction
    );
    assert!(
        matches!(m.stop_reason, StopReason::Collision { obstacle: 2, .. }),
        "{:?}",
        m.stop_reason
    );
    assert_tuned_preset_passes(&s, "squeeze against the box");
}

/// The preset now (its tuned gains and filter) on `s`, a limit's scene traced with its
/// defaults before the tuned set (`s` pins those): the goal without a contact of any kind.
fn assert_tuned_preset_passes(s: &Scenario, label: &str) {
    assert_reaches(
        &format!("{label}, robust preset"),
        &with_tuned_robust_preset(s),
    );
}

/// A limit (docs/design.md section 6): the crossing disk catches the folded arm ahead of it
/// (`scenarios/limits/crossing_disk_under_the_shoulder.toml`, held-out suite scene 82/65,
/// traced after the measurement). The robust preset with its untuned defaults (pinned in
/// the file, as traced) is hit on link 2 by the crossing disk,
/// though a way out exists with the arm's dynamics and torque limits: from the run's own
/// state at 3.0 s, PD plus gravity behind the barriers alone (no evasion) to the raised pose
/// q = (1.6, 0.42) reaches it without a collision, and the crossing disk has passed below
/// the arm by then (left of the shoulder). The test asserts both: the failure, and that the
/// scene is not one no controller could pass; and that the tuned defaults pass it.
#[test]
fn a_crossing_disk_catches_the_folded_arm_though_a_way_out_exists() {
    use arm_dyn::control::config::ControllerConfig;
    use arm_dyn::control::pd_gravity::PdGains;
    use arm_dyn::control::safety::SafetyConfig;
    use arm_dyn::geometry::motion::Motion;
    use arm_dyn::model::kinematics::Link;
    use arm_dyn::Vec2;

    let s = crate::common::load("limits/crossing_disk_under_the_shoulder.toml");
    let r = run(&s);
    let m = &r.metrics;
    eprintln!(
        "crossing disk under the shoulder, robust preset before its tuned set: {:?}, evading {:?} of the ticks",
        m.stop_reason, m.safety_evasion_fraction
    );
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

    let tr = &r.trajectory;
    let k =
        tr.t.iter()
            .position(|&t| t >= 3.0)
            .expect("the run reaches 3.0 s");
    let t0 = tr.t[k];
    let mut way_out = s.clone();
    way_out.start.q = Vec2::from(tr.q[k]);
    way_out.start.qdot = Vec2::from(tr.qdot[k]);
    way_out.goal.q = Vec2::new(1.6, 0.42);
    way_out.controller = ControllerConfig::PdGravity(PdGains::default());
    way_out.safety = Some(SafetyConfig::default());
    // The obstacles where they are at t0 (each of this scene is static or moves at a
    // constant velocity from its center, so moving the center shifts its motion in time).
    for o in &mut way_out.obstacles {
        assert!(matches!(
            o.motion,
            Motion::Static | Motion::ConstantVelocity { .. }
        ));
        o.center = o.center.map(|c| o.motion.position_at(c, t0));
    }
    let w = run(&way_out);
    let wm = &w.metrics;
    let crossing = &s.obstacles[3];
    let center = crossing.center.expect("the crossing disk has a center");
    let passed = crossing.motion.position_at(center, t0 + wm.final_time).x;
    eprintln!(
        "way out from {t0:.3} s: {:?} at {:.3} s, min clearance {:.3} m, crossing disk at x = {passed:.3} m",
        wm.stop_reason,
        t0 + wm.final_time,
        wm.min_clearance
    );
    assert!(
        wm.success && !wm.collided && !wm.self_collided,
        "{:?}",
        wm.stop_reason
    );
    assert!(
        passed < 0.0,
        "the crossing disk has not passed the arm: x = {passed}"
    );
    assert_tuned_preset_passes(&s, "crossing disk under the shoulder");
}

/// A limit of the preset as it is now (docs/design.md section 6): its tuned defaults are
/// squeezed between the rising disk and the box (`scenarios/limits/squeeze_tuned_preset_box.toml`,
/// held-out suite scene 140/19, one of their two collisions at up to 0.4 m/s in 24,000 held-out
/// moving scenes). Link 2 touches the box with the rising disk a few millimetres away, after
/// the filter could not hold its rows within the torque limits for hundreds of ticks; the
/// untuned defaults, on the same scene, reach the goal. The test asserts both.
#[test]
fn the_tuned_preset_is_squeezed_between_the_rising_disk_and_the_box() {
    use arm_dyn::geometry::proximity::link_clearances;
    use arm_dyn::model::kinematics::Link;
    use arm_dyn::Vec2;

    let s = crate::common::load("limits/squeeze_tuned_preset_box.toml");
    assert!(s.safety.is_none(), "the preset's own filter");
    let r = run(&s);
    let m = &r.metrics;
    eprintln!(
        "squeeze between the rising disk and the box, robust preset: {:?}, {:?} infeasible ticks",
        m.stop_reason, m.safety_infeasible_ticks
    );
    assert!(
        matches!(
            m.stop_reason,
            StopReason::Collision {
                link: Link::Second,
                obstacle: 0,
                ..
            }
        ),
        "{:?}",
        m.stop_reason
    );
    let infeasible = m.safety_infeasible_ticks.expect("filter metrics");
    assert!(infeasible > 100, "{infeasible} infeasible ticks");
    // Squeezed: at the contact the rising disk is within a centimetre of link 2 too.
    let t = m.stop_reason.time();
    let q = Vec2::from(*r.trajectory.q.last().expect("a recorded run"));
    let arm = s.build_arm().expect("the scene's arm");
    let disk = s.obstacles[2].build().expect("the rising disk");
    let [_, near] = link_clearances(&arm.link_segments(q), arm.radius(), &[disk], t);
    assert!(near < 0.01, "the rising disk is {near} m from link 2");

    let u = run(&with_untuned_robust_preset(&s)).metrics;
    eprintln!("  untuned defaults: {:?}", u.stop_reason);
    assert!(
        u.success && !u.collided && !u.self_collided,
        "{:?}",
        u.stop_reason
    );
}
