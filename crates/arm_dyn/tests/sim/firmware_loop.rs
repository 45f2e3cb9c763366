//! Zero allocations per control tick, for every controller of the crate: the loop of
//! `examples/firmware_loop.rs` (read state, sense, torque, write; 1 kHz, RK4 plant of the
//! paper's arm, docs/design.md section 5's Case 2 scene), re-implemented with the public API
//! under the target's counting allocator (`common::counting_alloc`).
//!
//! The counter is per thread (the test harness runs tests on several threads), so only
//! the allocations of the loop being measured are counted.

use arm_dyn::control::fuzzy_reactive::FuzzyReactive;
use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::khatib::Khatib;
use arm_dyn::control::pd_gravity::PdGravity;
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::sense;
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Vec2};

use crate::common::counting_alloc::{allocations, assert_counting};
use crate::common::{paper_obstacles, PAPER_GOAL, PAPER_START};

const DT: f64 = 1e-3;
const TICKS: usize = 3000;
const SENSING_RANGE: f64 = 1.0;

/// Case 2: Case 1b plus the disk moving up at 0.3 m/s.
fn case2() -> Vec<Obstacle> {
    paper_obstacles(PaperCase::Case2)
}

struct Run {
    /// Allocations counted over all loop bodies.
    allocations: usize,
    /// Ticks whose body allocated.
    ticks_allocating: usize,
    final_state: ArmState,
}

/// The firmware loop: per tick read the plant, sense, compute the torque, write it, and
/// let the plant advance one period under the held torque.
fn run<C: Controller>(controller: &C, obstacles: &[Obstacle]) -> Run {
    let arm = TwoLinkArm::paper();
    let mut state = ArmState::at_rest(PAPER_START);
    let mut tau = Vec2::zeros();
    let (mut total, mut ticks_allocating) = (0, 0);
    let mut memory = C::State::default();
    for k in 0..TICKS {
        let before = allocations();
        let t = k as f64 * DT;
        let read = state;
        let trig = Trig::new(read.q);
        let segments = arm.link_segments_at(&trig);
        let proximity = sense(&segments, arm.radius(), obstacles, t, SENSING_RANGE);
        let out = controller.torque(
            &mut memory,
            &ControlInput {
                t,
                state: read,
                goal: PAPER_GOAL,
                trig,
                segments,
                proximity: &proximity,
            },
        );
        tau = if out.tau.iter().all(|v| v.is_finite()) {
            out.tau
        } else {
            tau
        };
        state = arm.step(&Rk4, &state, tau, DT);
        let n = allocations() - before;
        total += n;
        ticks_allocating += usize::from(n > 0);
    }
    Run {
        allocations: total,
        ticks_allocating,
        final_state: state,
    }
}

fn assert_no_allocation<C: Controller>(controller: &C, obstacles: &[Obstacle]) {
    // The counter works: a deliberate allocation is seen.
    assert_counting();

    let r = run(controller, obstacles);
    assert_eq!(
        (r.allocations, r.ticks_allocating),
        (0, 0),
        "{}: {} allocations in {} of {TICKS} ticks",
        controller.name(),
        r.allocations,
        r.ticks_allocating
    );
    assert!(
        r.final_state.is_finite(),
        "{}: {:?}",
        controller.name(),
        r.final_state
    );
}

#[test]
fn fuzzy_tick_allocates_nothing() {
    assert_no_allocation(&FuzzyReactive::paper(), &case2());
}

/// Case 2 plus a fourth obstacle (the criterion bench's scene), so that the filter sees
/// rows on both links.
fn four_obstacles() -> Vec<Obstacle> {
    let mut o = case2();
    o.push(Obstacle::boxed(arm_dyn::Point::new(0.6, -1.2), Vec2::new(0.15, 0.1), 0.4).unwrap());
    o
}

#[test]
fn robust_fuzzy_tick_allocates_nothing_with_and_without_the_safety_filter() {
    use arm_dyn::control::filtered::Filtered;
    use arm_dyn::control::fuzzy_reactive::FuzzyGains;
    use arm_dyn::control::safety::config::EvasionSearch;
    use arm_dyn::control::safety::{SafetyConfig, SafetyFilter, DEFAULT_Q2_RANGE};
    let arm = TwoLinkArm::paper()
        .with_torque_limits([150.0, 40.0])
        .unwrap();
    let robust = FuzzyReactive::new(arm, FuzzyGains::robust()).unwrap();
    let obstacles = four_obstacles();
    assert_no_allocation(&robust, &obstacles);
    let filter = SafetyFilter::new(arm, SafetyConfig::default(), Some(DEFAULT_Q2_RANGE)).unwrap();
    let (obstacles, sensing_range) = (&obstacles[..], SENSING_RANGE);
    let guarded = Filtered {
        controller: robust,
        filter,
        obstacles,
        sensing_range,
    };
    assert_no_allocation(&guarded, obstacles);
    let pd = Filtered {
        controller: PdGravity::paper(),
        filter,
        obstacles,
        sensing_range,
    };
    assert_no_allocation(&pd, obstacles);
    // The one-pass tick (`Filtered::tick`: sensing, the rows, the controller, the
    // projection) too.
    assert_counting();
    let mut memory = Default::default();
    let mut state = ArmState::at_rest(PAPER_START);
    let before = allocations();
    for k in 0..TICKS {
        let (out, _) = guarded.tick(&mut memory, &arm, state, PAPER_GOAL, k as f64 * DT);
        state = arm.step(&Rk4, &state, out.tau, DT);
    }
    assert_eq!(allocations() - before, 0, "Filtered::tick allocated");
    assert!(state.is_finite(), "{state:?}");

    // With the robust preset's own filter (its tuned barriers and sweep, evasion with each
    // search, and return with its search), ticks that
    // evaluate and evade included: the static box and disk, and a disk 0.5 m to the right of
    // the tip heading for it at 0.3 m/s.
    let tip = arm.link_segments(PAPER_START)[1].1;
    let mut threatened: Vec<Obstacle> = case2().into_iter().take(2).collect();
    threatened.push(
        Obstacle::disk(tip + Vec2::new(0.5, 0.0), 0.12)
            .unwrap()
            .with_motion(Motion::constant_velocity(Vec2::new(-0.3, 0.0)).unwrap())
            .unwrap(),
    );
    let obstacles = &threatened[..];
    for search in [EvasionSearch::Velocities, EvasionSearch::SpaceTime] {
        let config = SafetyConfig {
            evasion_search: Some(search),
            ..SafetyConfig::robust()
        };
        let evading = Filtered {
            controller: robust,
            filter: SafetyFilter::new(arm, config, Some(DEFAULT_Q2_RANGE)).unwrap(),
            obstacles,
            sensing_range,
        };
        let mut memory = Default::default();
        let mut state = ArmState::at_rest(PAPER_START);
        let (before, mut evaded) = (allocations(), 0);
        for k in 0..TICKS {
            let (out, report) = evading.tick(&mut memory, &arm, state, PAPER_GOAL, k as f64 * DT);
            evaded += usize::from(report.evading);
            state = arm.step(&Rk4, &state, out.tau, DT);
        }
        assert_eq!(
            allocations() - before,
            0,
            "{search:?}: Filtered::tick allocated"
        );
        assert!(evaded > 0, "{search:?}: evasion never took over");
    }
}

#[test]
fn pd_gravity_tick_allocates_nothing() {
    assert_no_allocation(&PdGravity::paper(), &case2());
}

#[test]
fn khatib_tick_allocates_nothing() {
    assert_no_allocation(&Khatib::paper(), &case2());
}

#[test]
fn harmonic_tick_allocates_nothing() {
    // The field is built from the static obstacles, Case 1b's (setup, allocates); the tick
    // only evaluates it.
    let arm = TwoLinkArm::paper();
    let statics = paper_obstacles(PaperCase::Case1b);
    let c = HarmonicController::new(arm, &statics, PAPER_GOAL, HarmonicParams::default()).unwrap();
    assert_no_allocation(&c, &case2());
}
