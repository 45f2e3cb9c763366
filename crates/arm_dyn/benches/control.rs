//! Cost of one full control tick, as the simulator and a firmware loop run it:
//! `link_segments` + `proximity::sense` (both links vs 4 obstacles) + the controller's
//! `torque` (for the fuzzy one: joint distances, both rule bases, `G`).
//!
//! ```text
//! cargo bench -p arm_dyn --bench control -- --warm-up-time 1 --measurement-time 3
//! ```
//!
//! Scene: docs/design.md section 5's Case 2 (box (1.3, 0.5) half (0.25, 0.08); disk (-1.3, 0.25)
//! r 0.15; disk r 0.12 from (-0.5, -2.6) moving up at 0.3 m/s) plus a fourth obstacle, a
//! box at (0.6, -1.2) half (0.15, 0.1) rotated 0.4 rad. States: a cycle of 512 states and
//! times taken every 20 ms from a closed-loop run of the fuzzy controller through that
//! scene, so that the obstacles are near, far, left and right as in a real run. Budget of
//! the fuzzy tick: 200 ns median.

use std::hint::black_box;

use arm_dyn::control::filtered::Filtered;
use arm_dyn::control::fuzzy_reactive::{FuzzyGains, FuzzyReactive};
use arm_dyn::control::khatib::Khatib;
use arm_dyn::control::pd_gravity::PdGravity;
use arm_dyn::control::safety::config::{EvasionSearch, ReturnSearch};
use arm_dyn::control::safety::evasion::{ROBUST_EVASION_HORIZON, ROBUST_RETURN_CLEARANCE};
use arm_dyn::control::safety::{SafetyConfig, SafetyFilter, SafetyState, DEFAULT_Q2_RANGE};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Point, Vec2};
use criterion::{criterion_group, criterion_main, Criterion};

mod common;

const GOAL: Vec2 = Vec2::new(-1.0, 0.3);
const SENSING_RANGE: f64 = 1.0;
const STATES: usize = 512;

/// One tick's trigonometry, link segments and sensing, precomputed.
type Sensed = (Trig, [(Point, Point); 2], Proximity);

/// Case 2 plus the rotated box of the module docs.
fn scene() -> Vec<Obstacle> {
    let mut obstacles = common::case2_obstacles();
    obstacles.push(Obstacle::boxed(Point::new(0.6, -1.2), Vec2::new(0.15, 0.1), 0.4).unwrap());
    obstacles
}

/// `(t, state)` every 20 ms of a 1 kHz closed-loop run of the fuzzy controller.
fn states(arm: &TwoLinkArm, obstacles: &[Obstacle]) -> Vec<(f64, ArmState)> {
    let c = FuzzyReactive::paper();
    let mut memory = Default::default();
    let mut state = ArmState::at_rest(Vec2::new(1.0, 0.3));
    let mut out = Vec::with_capacity(STATES);
    for k in 0..STATES * 20 {
        let t = k as f64 * 1e-3;
        if k % 20 == 0 {
            out.push((t, state));
        }
        let trig = Trig::new(state.q);
        let segments = arm.link_segments_at(&trig);
        let proximity = sense(&segments, arm.radius(), obstacles, t, SENSING_RANGE);
        let tau = c
            .torque(
                &mut memory,
                &ControlInput {
                    t,
                    state,
                    goal: GOAL,
                    trig,
                    segments,
                    proximity: &proximity,
                },
            )
            .tau;
        state = arm.step(&Rk4, &state, tau, 1e-3);
    }
    out
}

/// One full tick: kinematics, sensing, control law.
#[inline(always)]
fn tick<C: Controller>(
    c: &C,
    memory: &mut C::State,
    arm: &TwoLinkArm,
    obstacles: &[Obstacle],
    t: f64,
    state: ArmState,
) -> Vec2 {
    let trig = Trig::new(state.q);
    let segments = arm.link_segments_at(&trig);
    let proximity = sense(&segments, arm.radius(), obstacles, t, SENSING_RANGE);
    c.torque(
        memory,
        &ControlInput {
            t,
            state,
            goal: GOAL,
            trig,
            segments,
            proximity: &proximity,
        },
    )
    .tau
}

fn bench_tick<C: Controller>(
    cr: &mut Criterion,
    c: &C,
    arm: &TwoLinkArm,
    obstacles: &[Obstacle],
    cycle: &[(f64, ArmState)],
) {
    bench_named(
        cr,
        &format!("control_tick/{}", c.name()),
        c,
        arm,
        obstacles,
        cycle,
    );
}

fn bench_named<C: Controller>(
    cr: &mut Criterion,
    name: &str,
    c: &C,
    arm: &TwoLinkArm,
    obstacles: &[Obstacle],
    cycle: &[(f64, ArmState)],
) {
    let mut i = 0;
    let mut memory = C::State::default();
    cr.bench_function(name, |b| {
        b.iter(|| {
            i = common::next(i, cycle.len());
            let (t, state) = black_box(cycle[i]);
            tick(
                black_box(c),
                &mut memory,
                arm,
                black_box(obstacles),
                t,
                state,
            )
        })
    });
}

/// [`bench_named`] for [`Filtered::tick`], the whole tick sensing once.
fn bench_one_pass<C: Controller>(
    cr: &mut Criterion,
    name: &str,
    c: &Filtered<'_, C>,
    arm: &TwoLinkArm,
    cycle: &[(f64, ArmState)],
) {
    let mut i = 0;
    let mut memory = Default::default();
    cr.bench_function(name, |b| {
        b.iter(|| {
            i = common::next(i, cycle.len());
            let (t, state) = black_box(cycle[i]);
            black_box(c).tick(&mut memory, arm, state, GOAL, t).0.tau
        })
    });
}

fn control(cr: &mut Criterion) {
    let arm = TwoLinkArm::paper();
    let obstacles = scene();
    let cycle = states(&arm, &obstacles);
    bench_tick(cr, &FuzzyReactive::paper(), &arm, &obstacles, &cycle);
    bench_tick(cr, &PdGravity::paper(), &arm, &obstacles, &cycle);
    bench_tick(cr, &Khatib::paper(), &arm, &obstacles, &cycle);

    // The robust preset's controller (its tuned gains; anticipation and self-avoidance),
    // alone and behind the generic safety filter (no sweep, no evasion; the issue's budget:
    // 300 ns median for the filtered tick with 4 obstacles), and the filter around the
    // paper's law; the preset's own filter further below. The suite's arm: torque limits
    // 150 / 40 N m.
    let limited = arm.with_torque_limits([150.0, 40.0]).unwrap();
    let robust = FuzzyReactive::new(limited, FuzzyGains::robust()).unwrap();
    // A filter of the suite's arm and joint range, and a fuzzy law behind it among the scene.
    let filter_of =
        |config: SafetyConfig| SafetyFilter::new(limited, config, Some(DEFAULT_Q2_RANGE)).unwrap();
    let behind = |controller: FuzzyReactive, filter: SafetyFilter| Filtered {
        controller,
        filter,
        obstacles: &obstacles,
        sensing_range: SENSING_RANGE,
    };
    let filter = filter_of(SafetyConfig::default());
    bench_named(
        cr,
        "control_tick/fuzzy_robust",
        &robust,
        &limited,
        &obstacles,
        &cycle,
    );
    let guarded = behind(robust, filter);
    bench_named(
        cr,
        "control_tick/fuzzy_robust_filtered",
        &guarded,
        &limited,
        &obstacles,
        &cycle,
    );
    // The same tick sensing once (`Filtered::tick`: the controller's proximity from the
    // filter's separations), bit-identical to the two passes above.
    bench_one_pass(
        cr,
        "control_tick/fuzzy_robust_filtered_one_pass",
        &guarded,
        &limited,
        &cycle,
    );
    // The filter's swept barriers of movers (1 s; the previous robust preset's, off behind
    // the preset since its evasion became the space-time search).
    let guarded_swept = behind(
        robust,
        filter_of(SafetyConfig {
            sweep_time: Some(1.0),
            ..SafetyConfig::default()
        }),
    );
    bench_named(
        cr,
        "control_tick/fuzzy_robust_filtered_swept",
        &guarded_swept,
        &limited,
        &obstacles,
        &cycle,
    );
    bench_one_pass(
        cr,
        "control_tick/fuzzy_robust_filtered_swept_one_pass",
        &guarded_swept,
        &limited,
        &cycle,
    );
    // The robust preset's own filter between evaluations (its tuned barrier gains and
    // margin, its 5.6 ms sweep: the swept rows' cost; evasion off, whose evaluations every
    // 0.05 s are benched below), and the same tick with the untuned preset (the paper's
    // gains, the generic filter), side by side.
    let preset_guarded = behind(
        robust,
        filter_of(SafetyConfig {
            evasion_horizon: Some(0.0),
            ..SafetyConfig::robust()
        }),
    );
    bench_one_pass(
        cr,
        "control_tick/fuzzy_robust_preset_filter_one_pass",
        &preset_guarded,
        &limited,
        &cycle,
    );
    let untuned = FuzzyGains {
        preset: arm_dyn::control::fuzzy_preset::FuzzyPreset::Robust,
        ..FuzzyGains::paper_defaults()
    };
    let untuned_guarded = behind(FuzzyReactive::new(limited, untuned).unwrap(), filter);
    bench_one_pass(
        cr,
        "control_tick/fuzzy_robust_untuned_filtered_one_pass",
        &untuned_guarded,
        &limited,
        &cycle,
    );
    let paper_guarded = behind(
        FuzzyReactive::new(limited, FuzzyGains::paper_defaults()).unwrap(),
        filter,
    );
    bench_named(
        cr,
        "control_tick/fuzzy_paper_filtered",
        &paper_guarded,
        &limited,
        &obstacles,
        &cycle,
    );

    // Evasion's evaluations, by each search (evasion over the preset's horizon, 2.96 s, no sweep): at every fourth state of
    // the cycle a disk (r 0.12 m) 0.5 m from the tip heads for it at 0.3 m/s (its direction
    // turning from state to state), beside the scene's static box and disk; the filter's
    // memory primed 60 ms earlier (so the disk's velocity is sensed and the tick evaluates,
    // evasion's period being 50 ms). Printed: how many of the evaluations evade.
    let statics: Vec<Obstacle> = obstacles
        .iter()
        .filter(|o| o.motion() == &Motion::Static)
        .cloned()
        .collect();
    let evaluations: Vec<(f64, ArmState, Vec<Obstacle>)> = cycle
        .iter()
        .step_by(4)
        .enumerate()
        .map(|(k, &(t, state))| {
            let tip = limited.link_segments(state.q)[1].1;
            let (s, c) = (k as f64 * 0.7).sin_cos();
            let dir = Vec2::new(c, s);
            let velocity = -dir * 0.3;
            let at = tip + dir * 0.5;
            let mover = Obstacle::disk(at - velocity * t, 0.12)
                .unwrap()
                .with_motion(Motion::constant_velocity(velocity).unwrap())
                .unwrap();
            let mut scene = statics.clone();
            scene.push(mover);
            (t, state, scene)
        })
        .collect();
    for (name, search) in [
        ("velocities", EvasionSearch::Velocities),
        ("space_time", EvasionSearch::SpaceTime),
    ] {
        let filter = SafetyFilter::new(
            limited,
            SafetyConfig {
                evasion_horizon: Some(ROBUST_EVASION_HORIZON),
                evasion_search: Some(search),
                ..SafetyConfig::default()
            },
            Some(DEFAULT_Q2_RANGE),
        )
        .unwrap();
        // One filter tick at t from a memory, the nominal torque gravity alone.
        let tick = |filter: &SafetyFilter,
                    memory: &mut SafetyState,
                    t: f64,
                    state: ArmState,
                    scene: &[Obstacle]| {
            let g = limited.gravity(state.q);
            filter.filter_state(memory, state, GOAL, t, scene, SENSING_RANGE, g)
        };
        let primed: Vec<SafetyState> = evaluations
            .iter()
            .map(|(t, state, scene)| {
                let mut memory = SafetyState::default();
                tick(&filter, &mut memory, t - 0.06, *state, scene);
                memory
            })
            .collect();
        let evaded = evaluations
            .iter()
            .zip(&primed)
            .filter(|((t, state, scene), memory)| {
                let mut memory = **memory;
                tick(&filter, &mut memory, *t, *state, scene).1.evading
            })
            .count();
        println!(
            "evasion_evaluation/{name}: {evaded} of {} evaluations evade",
            evaluations.len()
        );
        let mut i = 0;
        cr.bench_function(&format!("evasion_evaluation/{name}"), |b| {
            b.iter(|| {
                i = common::next(i, evaluations.len());
                let (t, state, scene) = &evaluations[i];
                let mut memory = primed[i];
                tick(
                    black_box(&filter),
                    &mut memory,
                    *t,
                    *state,
                    black_box(scene),
                )
                .0
            })
        });
    }

    // Return's evaluations, by each return (evasion 2.96 s, return 0.1 m, no sweep): the
    // scene's static box and disk alone, each state of the cycle (every fourth) at rest
    // with its goal the state's mirror image (-q1, -q2), so that the straight course often
    // meets an obstacle and the space-time return plans around it. Printed: how many of
    // the evaluations track a return course.
    let homeward: Vec<(f64, ArmState, Vec2)> = cycle
        .iter()
        .step_by(4)
        .map(|&(t, state)| (t, ArmState::at_rest(state.q), -state.q))
        .collect();
    for (name, search) in [
        ("straight", ReturnSearch::Straight),
        ("space_time", ReturnSearch::SpaceTime),
    ] {
        let filter = SafetyFilter::new(
            limited,
            SafetyConfig {
                evasion_horizon: Some(ROBUST_EVASION_HORIZON),
                evasion_search: Some(EvasionSearch::SpaceTime),
                return_clearance: Some(ROBUST_RETURN_CLEARANCE),
                return_search: Some(search),
                ..SafetyConfig::default()
            },
            Some(DEFAULT_Q2_RANGE),
        )
        .unwrap();
        let tick = |memory: &mut SafetyState, t: f64, state: ArmState, goal: Vec2| {
            let g = limited.gravity(state.q);
            filter.filter_state(memory, state, goal, t, &statics, SENSING_RANGE, g)
        };
        let returning = homeward
            .iter()
            .filter(|&&(t, state, goal)| {
                tick(&mut SafetyState::default(), t, state, goal).1.evading
            })
            .count();
        println!(
            "return_evaluation/{name}: {returning} of {} evaluations return",
            homeward.len()
        );
        let mut i = 0;
        cr.bench_function(&format!("return_evaluation/{name}"), |b| {
            b.iter(|| {
                i = common::next(i, homeward.len());
                let (t, state, goal) = homeward[i];
                let mut memory = SafetyState::default();
                tick(&mut memory, t, state, black_box(goal)).0
            })
        });
    }

    // The parts of the fuzzy tick: sensing alone, and the control law on sensed input.
    let mut i = 0;
    cr.bench_function("control_parts/segments_and_sense", |b| {
        b.iter(|| {
            i = common::next(i, cycle.len());
            let (t, state) = black_box(cycle[i]);
            let trig = Trig::new(state.q);
            let segments = arm.link_segments_at(&trig);
            sense(
                &segments,
                arm.radius(),
                black_box(&obstacles),
                t,
                SENSING_RANGE,
            )
        })
    });
    let sensed: Vec<Sensed> = cycle
        .iter()
        .map(|&(t, s)| {
            let trig = Trig::new(s.q);
            let segments = arm.link_segments_at(&trig);
            (
                trig,
                segments,
                sense(&segments, arm.radius(), &obstacles, t, SENSING_RANGE),
            )
        })
        .collect();
    let fuzzy = FuzzyReactive::paper();
    let mut memory = Default::default();
    let mut i = 0;
    cr.bench_function("control_parts/fuzzy_torque", |b| {
        b.iter(|| {
            i = common::next(i, cycle.len());
            let (t, state) = black_box(cycle[i]);
            let (trig, segments, proximity) = black_box(&sensed[i]);
            black_box(&fuzzy)
                .torque(
                    &mut memory,
                    &ControlInput {
                        t,
                        state,
                        goal: GOAL,
                        trig: *trig,
                        segments: *segments,
                        proximity,
                    },
                )
                .tau
        })
    });
}

criterion_group!(benches, control);
criterion_main!(benches);
