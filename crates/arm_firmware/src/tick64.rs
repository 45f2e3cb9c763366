//! The f64 control tick: arm_dyn's [`control_tick`] (trigonometry, link segments, sensing,
//! the fuzzy law with `G(q)` from the shared sines) and [`TorqueShaper`] (the plant's
//! torque limits; no filter or rate limit in Case 2), exactly the simulator's per-tick work.

use arm_dyn::control::control_tick;
use arm_dyn::control::fuzzy_reactive::{FuzzyReactive, FuzzyState};
use arm_dyn::geometry::obstacle::Obstacle;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::sim::torque_shaping::{TorqueShaper, TorqueShaping};
use arm_dyn::{ArmState, Vec2};

use crate::case2::DT;
use crate::closed_loop::Tick;

/// The f64 tick over borrowed obstacles.
pub struct Tick64<'a> {
    /// The controller (its own arm model).
    pub controller: FuzzyReactive,
    /// The plant's torque limits come from here.
    pub arm: TwoLinkArm,
    /// What the distance sensors see.
    pub obstacles: &'a [Obstacle],
    /// `q_d` (rad).
    pub goal: Vec2,
    shaper: TorqueShaper,
    /// The controller's per-run memory (fresh at `new`).
    memory: FuzzyState,
}

impl<'a> Tick64<'a> {
    /// A tick with no torque filter or rate limit (the scenario's `[limits]`: none).
    pub fn new(
        controller: FuzzyReactive,
        arm: TwoLinkArm,
        obstacles: &'a [Obstacle],
        goal: Vec2,
    ) -> Self {
        Self {
            controller,
            arm,
            obstacles,
            goal,
            shaper: TorqueShaper::new(&TorqueShaping::default(), DT),
            memory: FuzzyState::default(),
        }
    }
}

impl Tick for Tick64<'_> {
    #[inline(never)]
    fn tick(&mut self, t: f64, state: &ArmState) -> Vec2 {
        let out = control_tick(
            &self.controller,
            &mut self.memory,
            &self.arm,
            *state,
            self.goal,
            self.obstacles,
            t,
            f64::INFINITY,
        );
        self.shaper.apply(out.tau, &self.arm)
    }
}
