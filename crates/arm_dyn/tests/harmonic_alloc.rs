//! `Controller::torque` of the harmonic controller does not allocate (controller.rs
//! contract): counted by a global allocator. One test in this binary, so no other
//! test's allocations are counted.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams};
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::sense;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Point, Vec2};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn torque_does_not_allocate() {
    let arm = TwoLinkArm::paper();
    let obstacles = vec![
        Obstacle::boxed(Point::new(0.739, -1.531), Vec2::new(0.25, 0.08), 0.0).unwrap(),
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).unwrap(),
    ];
    let goal = Vec2::new(-1.0, 0.3);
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
    let before = ALLOCATIONS.load(Ordering::Relaxed);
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
        let out = ctrl.torque(&input);
        sum += out.tau.x + out.observation.potential.unwrap_or(0.0);
    }
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert!(sum.is_finite());
    assert_eq!(after - before, 0, "torque allocated");
}
