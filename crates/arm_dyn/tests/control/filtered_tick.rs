//! `Filtered::tick`, the whole filtered tick sensing once, is bit for bit what
//! `control_tick`'s sensing followed by `Filtered::torque_and_report` gives: the same
//! torque, observation, report and memory after every tick of a closed-loop run, over
//! random scenes (disks, boxes and polygons, static and moving, overlapping the arm,
//! duplicated so that the nearest ties, more obstacles than the filter tracks), sensing
//! ranges and filter settings.

use arm_dyn::control::filtered::{Filtered, FilteredState};
use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::control::safety::{SafetyConfig, SafetyFilter, DEFAULT_Q2_RANGE};
use arm_dyn::control::ControlInput;
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::sense;
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Point, Trig, Vec2};
use proptest::prelude::*;

const DT: f64 = 1e-3;

/// One obstacle: shape 0 disk, 1 box, 2 polygon (a triangle); centre, size, angle,
/// velocity (m/s; static when `moving` is false).
fn obstacle() -> impl Strategy<Value = Obstacle> {
    (
        0..3u8,
        (-2.2..2.2f64, -2.2..2.2f64),
        0.05..0.3f64,
        0.0..3.1f64,
        any::<bool>(),
        (-0.6..0.6f64, -0.6..0.6f64),
    )
        .prop_map(|(kind, (x, y), size, angle, moving, (vx, vy))| {
            let c = Point::new(x, y);
            let o = match kind {
                0 => Obstacle::disk(c, size),
                1 => Obstacle::boxed(c, Vec2::new(size, 0.6 * size), angle),
                _ => Obstacle::polygon(
                    c,
                    vec![
                        Point::new(-size, -size),
                        Point::new(size, -0.5 * size),
                        Point::new(0.0, size),
                    ],
                ),
            }
            .unwrap();
            if moving {
                o.with_motion(Motion::constant_velocity(Vec2::new(vx, vy)).unwrap())
                    .unwrap()
            } else {
                o
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn one_pass_tick_equals_sensing_then_filtering_bit_for_bit(
        mut obstacles in prop::collection::vec(obstacle(), 1..=10),
        duplicate in any::<bool>(),
        q in (-3.0..3.0f64, -2.5..2.5f64),
        range in prop::sample::select(vec![0.2, 0.6, 1.0, f64::INFINITY]),
        sweep in prop::sample::select(vec![None, Some(0.5), Some(1.0)]),
        robust in any::<bool>(),
    ) {
        if duplicate {
            // Equal separations from two obstacles: the lower index is the nearest.
            let first = obstacles[0].clone();
            obstacles.push(first);
        }
        let arm = TwoLinkArm::paper().with_torque_limits([150.0, 40.0]).unwrap();
        let gains = if robust { FuzzyGains::robust() } else { FuzzyGains::paper_defaults() };
        let filter = SafetyFilter::new(
            arm,
            SafetyConfig { sweep_time: sweep, ..SafetyConfig::default() },
            Some(DEFAULT_Q2_RANGE),
        )
        .unwrap();
        let guarded = Filtered {
            controller: FuzzyReactive::new(arm, gains).unwrap(),
            filter,
            obstacles: &obstacles,
            sensing_range: range,
        };
        let goal = Vec2::new(-1.0, 0.3);
        let (mut one, mut two) = (FilteredState::default(), FilteredState::default());
        let mut state = ArmState::at_rest(Vec2::new(q.0, q.1));
        for k in 0..60 {
            let t = k as f64 * DT;
            let (a, ra) = guarded.tick(&mut one, &arm, state, goal, t);
            let trig = Trig::new(state.q);
            let segments = arm.link_segments_at(&trig);
            let proximity = sense(&segments, arm.radius(), &obstacles, t, range);
            let input = ControlInput { t, state, goal, trig, segments, proximity: &proximity };
            let (b, rb) = guarded.torque_and_report(&mut two, &input);
            let bits = |v: Vec2| [v.x.to_bits(), v.y.to_bits()];
            prop_assert_eq!(bits(a.tau), bits(b.tau), "tick {}", k);
            prop_assert_eq!(format!("{:?}", a.observation), format!("{:?}", b.observation));
            prop_assert_eq!(format!("{ra:?}"), format!("{rb:?}"));
            prop_assert_eq!(format!("{one:?}"), format!("{two:?}"));
            if !a.tau.iter().all(|v| v.is_finite()) {
                break;
            }
            state = arm.step(&Rk4, &state, a.tau, DT);
        }
    }
}
