//! A firmware-style fixed-rate control loop for the fuzzy reactive controller, proving
//! that a control tick allocates nothing.
//!
//! ```text
//! cargo run -p arm_dyn --example firmware_loop --release
//! ```
//!
//! Every tick of a simulated 1 kHz clock (5000 ticks, 5 s) the loop
//!
//! 1. reads the joint state (the "encoders": a simple RK4 plant of the paper's arm,
//!    [`TwoLinkArm::paper`], integrated between ticks with the torque held, as a DAC does),
//! 2. reads the obstacle distances (the "distance sensors": [`proximity::sense`] on
//!    docs/design.md section 5's Case 2 scene, a static box and disk plus a disk moving up at
//!    0.3 m/s, within a 1 m sensing range),
//! 3. computes the fuzzy torques ([`FuzzyReactive`], eq. 17, paper defaults),
//! 4. writes them to the plant.
//!
//! A counting `#[global_allocator]` (wrapping [`System`]) counts every `alloc`,
//! `alloc_zeroed` and `realloc`; the counter is read around the loop body only (setup
//! may allocate). The cost of steps 1-4 is timed with [`Instant`] into a buffer
//! allocated before the loop and sorted after it. The example prints the allocation
//! count and the tick cost (median, p99, max) and exits with status 1 if any tick
//! allocated.

use std::alloc::{GlobalAlloc, Layout, System};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use arm_dyn::control::fuzzy_reactive::FuzzyReactive;
use arm_dyn::control::{ControlInput, Controller};
use arm_dyn::geometry::motion::Motion;
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::geometry::proximity::{self, sense};
use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::Trig;
use arm_dyn::{ArmState, Point, Vec2};

/// Counts allocation calls, then delegates to the system allocator.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every method forwards to `System` with the caller's arguments unchanged; the
// counter is a relaxed atomic increment, which neither allocates nor unwinds.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded contract.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded contract.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded contract.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Control period (s): 1 kHz.
const DT: f64 = 1e-3;
/// Ticks to run: 5 s.
const TICKS: usize = 5000;
/// Obstacles farther than this (m) are not sensed.
const SENSING_RANGE: f64 = 1.0;

/// The simulated hardware: the paper's arm integrated by RK4 under a held torque.
struct Plant {
    arm: TwoLinkArm,
    state: ArmState,
    tau: Vec2,
}

impl Plant {
    /// The encoders.
    fn read(&self) -> ArmState {
        self.state
    }

    /// The motor drivers.
    fn write(&mut self, tau: Vec2) {
        self.tau = tau;
    }

    /// Physics between two ticks.
    fn advance(&mut self, h: f64) {
        self.state = self.arm.step(&Rk4, &self.state, self.tau, h);
    }
}

/// docs/design.md section 5, Case 2.
fn case2() -> Vec<Obstacle> {
    vec![
        Obstacle::boxed(Point::new(1.3, 0.5), Vec2::new(0.25, 0.08), 0.0).expect("box"),
        Obstacle::disk(Point::new(-1.3, 0.25), 0.15).expect("disk"),
        Obstacle::disk(Point::new(-0.5, -2.6), 0.12)
            .expect("disk")
            .with_motion(Motion::constant_velocity(Vec2::new(0.0, 0.3)).expect("velocity"))
            .expect("motion"),
    ]
}

fn main() -> ExitCode {
    // ---- setup (may allocate) ----
    let arm = TwoLinkArm::paper();
    let controller = FuzzyReactive::paper();
    let obstacles = case2();
    let goal = Vec2::new(-1.0, 0.3);
    let mut plant = Plant {
        arm,
        state: ArmState::at_rest(Vec2::new(1.0, 0.3)),
        tau: Vec2::zeros(),
    };
    let mut cost_ns = vec![0u64; TICKS];
    let mut min_clearance = f64::INFINITY;
    let mut allocations = 0usize;
    let mut diverged = false;

    // ---- the fixed-rate loop ----
    // The controller's per-run memory (its own sensing history), fresh for this run.
    let mut memory = Default::default();
    for (k, cost) in cost_ns.iter_mut().enumerate() {
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let t = k as f64 * DT;
        let start = Instant::now();
        let state = plant.read();
        let trig = Trig::new(state.q);
        let segments = arm.link_segments_at(&trig);
        let proximity = sense(&segments, arm.radius(), &obstacles, t, SENSING_RANGE);
        let out = controller.torque(
            &mut memory,
            &ControlInput {
                t,
                state,
                goal,
                trig,
                segments,
                proximity: &proximity,
            },
        );
        plant.write(out.tau);
        *cost = start.elapsed().as_nanos() as u64;
        // Bookkeeping of the demo, outside the timed part but inside the counted one.
        let clearances = proximity::link_clearances(&segments, arm.radius(), &obstacles, t);
        min_clearance = min_clearance.min(clearances[0]).min(clearances[1]);
        diverged |= !out.tau.iter().all(|v| v.is_finite());
        plant.advance(DT);
        allocations += ALLOCATIONS.load(Ordering::Relaxed) - before;
    }

    // ---- report (may allocate) ----
    cost_ns.sort_unstable();
    let pick = |p: f64| cost_ns[((TICKS - 1) as f64 * p).round() as usize];
    let q = plant.read().q;
    println!(
        "fuzzy controller, Case 2 scene, {TICKS} ticks at {:.0} Hz ({:.1} s simulated)",
        1.0 / DT,
        TICKS as f64 * DT
    );
    println!("allocations in the loop: {allocations} ({TICKS} ticks)");
    println!(
        "tick cost (read + sense + torque + write): median {} ns, p99 {} ns, max {} ns",
        pick(0.5),
        pick(0.99),
        cost_ns[TICKS - 1]
    );
    println!(
        "final q = ({:.3}, {:.3}) rad, goal ({:.3}, {:.3}), min link clearance {:.3} m",
        q.x, q.y, goal.x, goal.y, min_clearance
    );
    if diverged {
        eprintln!("error: non-finite torque");
        return ExitCode::FAILURE;
    }
    if allocations != 0 {
        eprintln!("error: the control loop allocated {allocations} times");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
