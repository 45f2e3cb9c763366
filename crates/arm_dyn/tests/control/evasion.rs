//! Evasion (`[safety] evasion_horizon`, `control::safety::evasion`): it takes over before
//! the barriers have to when holding the course meets a mover's predicted path, its torque
//! is `G(q) + K_v (v - qdot)`, and it leaves a scene without movers to the filter alone, bit
//! for bit; return (`return_clearance`) takes the straight course to a goal it finds clear
//! and leaves the controller alone when that course meets an obstacle.

use arm_dyn::control::safety::evasion::{EVASION_GAIN, RETURN_MIN_ERROR, RETURN_SPEED};
use arm_dyn::control::safety::{
    SafetyConfig, SafetyFilter, SafetyReport, SafetyState, DEFAULT_Q2_RANGE,
};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::link_clearances;
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Point, Vec2};

const DT: f64 = 1e-3;

fn arm() -> TwoLinkArm {
    TwoLinkArm::paper()
        .with_torque_limits([150.0, 40.0])
        .unwrap()
}

fn filter(evasion: f64) -> SafetyFilter {
    let config = SafetyConfig {
        evasion_horizon: Some(evasion),
        ..SafetyConfig::default()
    };
    SafetyFilter::new(arm(), config, Some(DEFAULT_Q2_RANGE)).unwrap()
}

struct Run {
    first_active: Option<usize>,
    first_evading: Option<usize>,
    min_clearance: f64,
    /// The smallest joint error `|goal - q|_1` (rad) after a step.
    closest: f64,
    torques: Vec<[u64; 2]>,
}

/// The arm from rest at `q0` under the nominal torque `G(q) + push` behind `f`, goal
/// `goal`, among `obstacles` for `seconds`; `check(state, tau, report)` sees every tick's
/// filtered torque before the step.
fn drive(
    f: &SafetyFilter,
    (q0, goal): (Vec2, Vec2),
    push: Vec2,
    obstacles: &[Obstacle],
    seconds: f64,
    mut check: impl FnMut(&ArmState, Vec2, &SafetyReport),
) -> Run {
    let a = arm();
    let mut memory = SafetyState::default();
    let mut state = ArmState::at_rest(q0);
    let mut run = Run {
        first_active: None,
        first_evading: None,
        min_clearance: f64::INFINITY,
        closest: f64::INFINITY,
        torques: Vec::new(),
    };
    for k in 0..(seconds / DT) as usize {
        let t = k as f64 * DT;
        let nominal = a.gravity(state.q) + push;
        let (tau, report) = f.filter_state(&mut memory, state, goal, t, obstacles, 1.0, nominal);
        check(&state, tau, &report);
        if report.active && !report.evading {
            run.first_active.get_or_insert(k);
        }
        if report.evading {
            run.first_evading.get_or_insert(k);
        }
        run.torques.push([tau.x.to_bits(), tau.y.to_bits()]);
        state = a.step(&Rk4, &state, tau, DT);
        let c = link_clearances(&a.link_segments(state.q), a.radius(), obstacles, t + DT);
        run.min_clearance = run.min_clearance.min(c[0].min(c[1]));
        let e = goal - state.q;
        run.closest = run.closest.min(e.x.abs() + e.y.abs());
    }
    run
}

/// [`drive`] holding the goal at `q0`; an evading tick's torque must track a velocity of
/// the grid with the fixed gains (before the barriers, which may still change it).
fn hold(f: &SafetyFilter, q0: Vec2, push: Vec2, obstacles: &[Obstacle], seconds: f64) -> Run {
    let a = arm();
    drive(
        f,
        (q0, q0),
        push,
        obstacles,
        seconds,
        |state, tau, report| {
            if report.evading && !report.active {
                let g = a.gravity(state.q);
                let v = Vec2::new(
                    (tau.x - g.x) / EVASION_GAIN[0] + state.qdot.x,
                    (tau.y - g.y) / EVASION_GAIN[1] + state.qdot.y,
                );
                let step = 1.2 * 0.5;
                for c in [v.x, v.y] {
                    let r = c / step;
                    assert!(
                        (r - r.round()).abs() < 1e-6 && r.abs() <= 2.0 + 1e-9,
                        "{v:?}"
                    );
                }
            }
        },
    )
}

#[test]
fn evasion_moves_the_arm_out_of_a_movers_path_before_the_barriers_have_to() {
    let q = Vec2::new(0.3, 0.4);
    let tip = arm().link_segments(q)[1].1;
    // A disk heading for the tip at 0.3 m/s from 0.8 m away.
    let disk = Obstacle::disk(Point::new(tip.x + 0.8, tip.y), 0.12)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(-0.3, 0.0)).unwrap())
        .unwrap();
    let plain = hold(
        &filter(0.0),
        q,
        Vec2::zeros(),
        std::slice::from_ref(&disk),
        4.0,
    );
    let evading = hold(&filter(3.0), q, Vec2::zeros(), &[disk], 4.0);
    assert_eq!(plain.first_evading, None);
    let (first_active, first_evading) =
        (plain.first_active.unwrap(), evading.first_evading.unwrap());
    // The look ahead: the 3 s rollout sees the path about a second and more before the
    // barriers start pushing.
    assert!(
        first_evading + 1000 < first_active,
        "evading at tick {first_evading}, barriers at {first_active}"
    );
    assert!(evading.min_clearance > 0.0, "{}", evading.min_clearance);
}

#[test]
fn evasion_leaves_a_scene_without_movers_to_the_barriers_bit_for_bit() {
    // The arm driven counter-clockwise into a static disk where its tip is headed (0.3 rad
    // on about the base): the barriers act, evasion must not.
    let q = Vec2::new(0.3, 0.4);
    let tip = arm().link_segments(q)[1].1;
    let (s, c) = 0.3f64.sin_cos();
    let ahead = Point::new(c * tip.x - s * tip.y, s * tip.x + c * tip.y);
    let obstacles = [Obstacle::disk(ahead, 0.12).unwrap()];
    let push = Vec2::new(60.0, 10.0);
    let plain = hold(&filter(0.0), q, push, &obstacles, 2.0);
    let on = hold(&filter(3.0), q, push, &obstacles, 2.0);
    assert!(
        plain.first_active.is_some(),
        "the barriers must act in this scene"
    );
    assert_eq!(on.first_evading, None);
    assert_eq!(plain.torques, on.torques);
}

fn filter_returning(clearance: f64) -> SafetyFilter {
    let config = SafetyConfig {
        evasion_horizon: Some(3.0),
        return_clearance: Some(clearance),
        ..SafetyConfig::default()
    };
    SafetyFilter::new(arm(), config, Some(DEFAULT_Q2_RANGE)).unwrap()
}

/// [`drive`] from rest at `q0` under `G(q)` toward `goal`: the torques, whether any tick
/// evaded, and the smallest joint error `|e|_1`. The first tick, if it evades unfiltered,
/// must track return's course from rest.
fn toward(
    f: &SafetyFilter,
    q0: Vec2,
    goal: Vec2,
    obstacles: &[Obstacle],
    seconds: f64,
) -> (Vec<[u64; 2]>, bool, f64) {
    let a = arm();
    let mut first = true;
    let run = drive(
        f,
        (q0, goal),
        Vec2::zeros(),
        obstacles,
        seconds,
        |_, tau, report| {
            if std::mem::take(&mut first) && report.evading && !report.active {
                // Return's course: v = e / max(T_e, |e|_inf / RETURN_SPEED), tracked with the
                // evasion gains from rest.
                let e = goal - q0;
                let v = e / 3.0f64.max(e.x.abs().max(e.y.abs()) / RETURN_SPEED);
                let g = a.gravity(q0);
                assert!(
                    (tau.x - g.x - EVASION_GAIN[0] * v.x).abs() < 1e-9,
                    "{tau:?}"
                );
                assert!(
                    (tau.y - g.y - EVASION_GAIN[1] * v.y).abs() < 1e-9,
                    "{tau:?}"
                );
            }
        },
    );
    (run.torques, run.first_evading.is_some(), run.closest)
}

#[test]
fn return_takes_the_straight_course_to_a_goal_it_finds_clear() {
    let (q0, goal) = (Vec2::new(0.3, 0.4), Vec2::new(1.5, 0.1));
    let far = [Obstacle::disk(Point::new(-1.5, -1.5), 0.1).unwrap()];
    let (_, evaded_off, e_off) = toward(&filter(3.0), q0, goal, &far, 8.0);
    let (_, evaded_on, e_on) = toward(&filter_returning(0.1), q0, goal, &far, 8.0);
    // Off, nothing moves the arm (the nominal torque only holds it against gravity).
    assert!(!evaded_off && (e_off - 1.5).abs() < 1e-6, "{e_off}");
    // On, it tracks the course until the goal is within RETURN_MIN_ERROR (the course
    // slows as it nears the goal: e / T_e).
    assert!(evaded_on && e_on <= RETURN_MIN_ERROR, "{e_on}");
}

#[test]
fn return_leaves_the_controller_alone_when_the_course_meets_an_obstacle() {
    // A static disk on the straight course of link 2's tip, halfway to the goal.
    let (q0, goal) = (Vec2::new(0.3, 0.4), Vec2::new(1.5, 0.1));
    let mid = arm().link_segments((q0 + goal) * 0.5)[1].1;
    let blocking = [Obstacle::disk(mid, 0.12).unwrap()];
    let (off, _, _) = toward(&filter(3.0), q0, goal, &blocking, 2.0);
    let (on, evaded, _) = toward(&filter_returning(0.1), q0, goal, &blocking, 2.0);
    assert!(!evaded);
    assert_eq!(off, on);
}
