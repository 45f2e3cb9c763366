//! The robust fuzzy preset's mechanisms (`arm_dyn::control::fuzzy_preset`), each by its
//! law: with both switched off it is the paper's law bit for bit; self-avoidance keeps
//! `|q2|` inside the fold angle where the paper's law folds link 2 onto link 1;
//! anticipation answers a faster approach of the same geometry at a larger clearance; the
//! goal fade reads far at the goal (the arm rests on a goal within `d_a` of an obstacle)
//! and leaves the inputs alone beyond its width.

use arm_dyn::control::fuzzy_preset::{goal_faded, FuzzyPreset, ROBUST_GOAL_FADE};
use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::control::{control_tick, Controller};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::sim::config::SimConfig;
use arm_dyn::sim::simulator::Simulator;
use arm_dyn::{ArmState, Point, Vec2};
use proptest::prelude::*;

/// The robust preset's mechanisms on the paper's gains (the preset's own gains are tuned:
/// each law is checked with the gains held at the paper's).
fn robust(self_avoidance: bool, anticipation: bool) -> FuzzyReactive {
    FuzzyReactive::new(
        TwoLinkArm::paper(),
        FuzzyGains {
            self_avoidance: Some(self_avoidance),
            anticipation: Some(anticipation),
            goal_fade: Some(0.0),
            preset: FuzzyPreset::Robust,
            ..FuzzyGains::paper_defaults()
        },
    )
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn robust_preset_with_every_mechanism_off_is_the_paper_law_bit_for_bit(
        q1 in -3.0..3.0f64, q2 in -2.9..2.9f64,
        v1 in -2.0..2.0f64, v2 in -3.0..3.0f64,
        g1 in -3.0..3.0f64, g2 in -2.9..2.9f64,
        ox in -1.8..1.8f64, oy in -1.8..1.8f64, vy in -0.6..0.6f64,
    ) {
        let arm = TwoLinkArm::paper();
        let disk = Obstacle::disk(Point::new(ox, oy), 0.15).unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, vy)).unwrap()).unwrap();
        let obstacles = [disk];
        let (paper, off) = (FuzzyReactive::paper(), robust(false, false));
        let (mut m1, mut m2) = Default::default();
        for k in 0..3 {
            let t = k as f64 * 1e-3;
            let state = ArmState::new(Vec2::new(q1, q2), Vec2::new(v1, v2));
            let goal = Vec2::new(g1, g2);
            let a = control_tick(&paper, &mut m1, &arm, state, goal, &obstacles, t, f64::INFINITY);
            let b = control_tick(&off, &mut m2, &arm, state, goal, &obstacles, t, f64::INFINITY);
            prop_assert_eq!([a.tau.x.to_bits(), a.tau.y.to_bits()], [b.tau.x.to_bits(), b.tau.y.to_bits()]);
        }
    }

    #[test]
    fn goal_fade_moves_a_sensed_input_toward_far_keeping_its_side_and_nothing_beyond_its_width(
        d1 in -0.5..0.5f64, d2 in -0.5..0.5f64, e in 0.0..1.0f64, width in 0.01..0.6f64,
        sensed in any::<[bool; 2]>(),
    ) {
        let d_far = [0.15, 0.35];
        let d = [Some(d1).filter(|_| sensed[0]), Some(d2).filter(|_| sensed[1])];
        let out = goal_faded(d, e, width, d_far);
        for i in 0..2 {
            match (d[i], out[i]) {
                (None, None) => {}
                (Some(x), Some(y)) => {
                    prop_assert_eq!(x.is_sign_negative(), y.is_sign_negative());
                    if e >= width || x.abs() >= d_far[i] {
                        prop_assert_eq!(x.to_bits(), y.to_bits());
                    } else {
                        // Between |d| and Df, and farther the nearer the goal.
                        prop_assert!(y.abs() >= x.abs() && y.abs() <= d_far[i] + 1e-15);
                        let nearer = goal_faded(d, 0.5 * e, width, d_far)[i].unwrap();
                        prop_assert!(nearer.abs() >= y.abs() - 1e-15);
                    }
                }
                other => prop_assert!(false, "{other:?}"),
            }
        }
        // At the goal every sensed input reads far.
        for (x, df) in goal_faded(d, 0.0, width, d_far).iter().zip(d_far) {
            if let Some(x) = x {
                prop_assert!(x.abs() >= df - 1e-15);
            }
        }
    }
}

#[test]
fn with_the_goal_fade_the_arm_rests_on_a_goal_within_the_approach_distance_of_an_obstacle() {
    // At rest on the goal, a disk 0.05 m from link 2 (inside d_a = 0.15 m): Table 2's CL/CR
    // column pushes the arm off its goal, unless the fade reads the input as far there.
    let arm = TwoLinkArm::paper();
    let goal = Vec2::new(-1.0, 0.3);
    let [_, (elbow, tip)] = arm.link_segments(goal);
    let along = (tip - elbow).normalize();
    // Beside link 2's outer half: radius 0.1, 0.05 m off the capsule (radius 0.05).
    let center = elbow + (tip - elbow) * 0.75 + Vec2::new(-along.y, along.x) * 0.2;
    let disk = Obstacle::disk(center, 0.1).unwrap();
    let obstacles = [disk];
    let state = ArmState::at_rest(goal);
    let gravity = arm.gravity(goal);
    // One fresh tick of `c` at `state`.
    let tick = |c: &FuzzyReactive, state: ArmState| {
        let mut m = Default::default();
        control_tick(c, &mut m, &arm, state, goal, &obstacles, 0.0, f64::INFINITY)
    };
    let with_fade = |goal_fade: Option<f64>| {
        FuzzyReactive::new(
            arm,
            FuzzyGains {
                goal_fade,
                ..FuzzyGains::robust()
            },
        )
        .unwrap()
    };
    let (faded, without) = (with_fade(None), with_fade(Some(0.0)));
    assert_eq!(faded.gains().goal_fade_width(), ROBUST_GOAL_FADE);
    let (a, b) = (tick(&faded, state), tick(&without, state));
    assert!(
        b.observation.d[1].abs() == 0.0,
        "the disk is within d_a: {:?}",
        b.observation.d
    );
    assert!(
        (b.tau - gravity).norm() > 1.0,
        "without the fade: {:?}",
        b.tau - gravity
    );
    assert!(
        (a.tau - gravity).norm() < 1e-9,
        "with the fade: {:?}",
        a.tau - gravity
    );
    // 0.25 rad off the goal, beyond a width of 0.2 rad, the inputs (and the torque) are as without it.
    let off = ArmState::at_rest(goal + Vec2::new(0.25, -0.1));
    assert_eq!(
        tick(&with_fade(Some(0.2)), off).tau,
        tick(&without, off).tau
    );
}

/// Largest |q2| of a free-space run toward a goal `q2_goal` beyond the fold, without any
/// joint limit, and whether the run self-collided.
fn fold_run(c: FuzzyReactive, q2_goal: f64) -> (f64, bool) {
    let arm = TwoLinkArm::paper();
    let start = ArmState::at_rest(Vec2::new(0.2, 0.5 * q2_goal.signum()));
    let config = SimConfig {
        duration: 15.0,
        stop_on_collision: false,
        ..SimConfig::default()
    };
    let sim = Simulator::new(arm, c, Vec::new(), start, Vec2::new(-0.3, q2_goal))
        .unwrap()
        .with_config(config)
        .unwrap();
    let r = sim.run();
    let max = r
        .trajectory
        .q
        .iter()
        .map(|q| q[1].abs())
        .fold(0.0, f64::max);
    (max, r.metrics.self_collided)
}

#[test]
fn self_avoidance_keeps_q2_inside_the_fold_angle_where_the_paper_law_folds() {
    let fold = FuzzyGains::robust().fold_angle;
    for q2_goal in [3.0, -3.0] {
        let (paper_max, paper_folded) = fold_run(FuzzyReactive::paper(), q2_goal);
        assert!(
            paper_folded && paper_max > 2.8,
            "goal {q2_goal}: the paper's law should fold (max |q2| {paper_max})"
        );
        let (max, folded) = fold_run(robust(true, false), q2_goal);
        assert!(!folded, "goal {q2_goal}: self-avoidance self-collided");
        assert!(
            max <= fold,
            "goal {q2_goal}: max |q2| {max} beyond the fold angle {fold}"
        );
    }
}

/// The sensed clearance (m) at which joint 2 first answers a disk coming at link 2 from
/// the side at `speed` (m/s), the arm held at its goal (so without an obstacle the fuzzy
/// term is 0): the first tick whose fuzzy torque exceeds 1 N m.
fn reaction_clearance(c: &FuzzyReactive, speed: f64) -> f64 {
    let arm = TwoLinkArm::paper();
    let q = Vec2::new(0.3, 0.4);
    let state = ArmState::at_rest(q);
    let tip = arm.link_segments(q)[1].1;
    let disk = Obstacle::disk(Point::new(tip.x + 1.2, tip.y + 0.2), 0.1)
        .unwrap()
        .with_motion(Motion::constant_velocity(Vec2::new(-speed, 0.0)).unwrap())
        .unwrap();
    let obstacles = [disk];
    let g = arm.gravity(q);
    let mut memory = Default::default();
    for k in 0..20_000 {
        let t = k as f64 * 1e-3;
        let out = control_tick(c, &mut memory, &arm, state, q, &obstacles, t, f64::INFINITY);
        if (out.tau.y - g.y).abs() > 1.0 {
            let segments = arm.link_segments(q);
            let p = arm_dyn::geometry::proximity::sense(
                &segments,
                arm.radius(),
                &obstacles,
                t,
                f64::INFINITY,
            );
            return p.links[1].unwrap().separation.distance;
        }
    }
    panic!("no reaction at {speed} m/s");
}

#[test]
fn anticipation_reacts_earlier_to_a_faster_approach_of_the_same_geometry() {
    let paper = FuzzyReactive::paper();
    let (slow, fast) = (0.1, 0.4);
    let (p_slow, p_fast) = (
        reaction_clearance(&paper, slow),
        reaction_clearance(&paper, fast),
    );
    // The paper's law reads the distance only: the same clearance (within a tick's travel).
    assert!(
        (p_slow - p_fast).abs() <= fast * 1e-3 + 1e-9,
        "{p_slow} vs {p_fast}"
    );
    let anticipating = robust(false, true);
    let (a_slow, a_fast) = (
        reaction_clearance(&anticipating, slow),
        reaction_clearance(&anticipating, fast),
    );
    let t_a = anticipating.gains().lookahead;
    // c_ant = c - T_a r: the fast approach is answered about T_a (fast - slow) farther out.
    assert!(
        a_fast - a_slow >= 0.8 * t_a * (fast - slow),
        "fast {a_fast} m vs slow {a_slow} m (T_a {t_a} s)"
    );
    assert!(a_slow >= p_slow && a_fast > p_fast);
    let _ = anticipating.name();
}
