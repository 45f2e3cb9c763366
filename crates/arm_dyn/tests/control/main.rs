//! Integration tests of `arm_dyn::control`: the fuzzy reactive controller, the baselines
//! (PD plus gravity, Khatib, harmonic potential) and `control_tick`.

#[path = "../common/mod.rs"]
mod common;

// The harmonic tick's allocation check (`harmonic::alloc`) counts with it.
#[global_allocator]
static GLOBAL: common::counting_alloc::Counting = common::counting_alloc::Counting;

mod control_tick;
mod deferred_evaluation;
mod evasion;
mod filtered_tick;
mod fuzzy_reactive;
mod harmonic;
mod khatib;
mod pd_gravity;
mod robust_preset;
mod safety;

use arm_dyn::control::{ControlInput, ControlOutput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{sense, Proximity};
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Trig, Vec2};

/// Runs one tick of `c` at `state` toward `goal` among `obstacles` at time `t`, everything
/// sensed (unlimited range); returns the output and what was sensed.
fn tick<C: Controller>(
    c: &C,
    arm: &TwoLinkArm,
    state: ArmState,
    goal: Vec2,
    obstacles: &[Obstacle],
    t: f64,
) -> (ControlOutput, Proximity) {
    let segments = arm.link_segments(state.q);
    let proximity = sense(&segments, arm.radius(), obstacles, t, f64::INFINITY);
    let out = c.torque(
        &mut C::State::default(),
        &ControlInput {
            t,
            state,
            goal,
            trig: Trig::new(state.q),
            segments,
            proximity: &proximity,
        },
    );
    (out, proximity)
}
