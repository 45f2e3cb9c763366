//! `Controller::torque` of the harmonic controller does not allocate (controller.rs
//! contract): counted by the target's global allocator (`common::counting_alloc`), per
//! thread, so no other test's allocations are counted.

use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::proximity::sense;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Vec2};

use crate::common::counting_alloc::{allocations, assert_counting};
use crate::common::{paper_obstacles, PAPER_GOAL};

#[test]
fn torque_does_not_allocate() {
    let arm = TwoLinkArm::paper();
    let obstacles = paper_obstacles(PaperCase::Case1a);
    let goal = PAPER_GOAL;
    let ctrl = HarmonicController::new(arm, &obstacles, goal, HarmonicParams::default()).unwrap();
    let inputs: Vec<_> = (0..64)
        .map(|k| {
            let q = Vec2::new(1.0 - 0.03 * k as f64, 0.3 + 0.02 * k as f64);
            let state = ArmState::new(q, Vec2::new(-0.2, 0.1));
            let segments = arm.link_segments(q);
            let proximity = sense(&segments, arm.radius(), &obstacles, 0.0, f64::INFINITY);
            (state, segments, proximity)
        })
        .collect();
    assert_counting();
    let before = allocations();
    let mut sum = 0.0;
    for (state, segments, proximity) in &inputs {
        let input = ControlInput {
            t: 0.0,
            state: *state,
            goal,
            trig: Trig::new(state.q),
            segments: *segments,
            proximity,
        };
        let out = ctrl.torque(&mut (), &input);
        sum += out.tau.x + out.observation.potential.unwrap_or(0.0);
    }
    let after = allocations();
    assert!(sum.is_finite());
    assert_eq!(after - before, 0, "torque allocated");
}
