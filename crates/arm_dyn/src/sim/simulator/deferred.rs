//! Evasion's evaluations out of the filter's tick (`[safety] evaluation_delay`,
//! [`crate::control::safety::SafetyConfig::evaluation_delay`]): the simulator plays the
//! caller's task. After the tick at `t` it evaluates on the memory that tick left, at the
//! schedule the in-tick evaluations keep ([`evaluation_due`]), and before each later tick
//! it delivers a result whose time `t + delay` has come. Cost: one evaluation per period,
//! as in the tick.

use crate::control::safety::evasion::evaluation_due;
use crate::control::safety::{SafetyFilter, SafetyState};
use crate::control::ControlInput;
use crate::geometry::obstacle::Obstacle;
use crate::model::state::Vec2;

/// The task's schedule and its one result in flight.
pub(super) struct Deferred {
    /// Seconds from an evaluation to its delivery.
    delay: f64,
    /// Time (s) of the last evaluation; NaN before the first.
    at: f64,
    /// A result not yet delivered: when it is due (s) and the velocity (rad/s).
    pending: Option<(f64, Option<Vec2>)>,
}

impl Deferred {
    /// The task of `filter` when it defers its evaluations, else `None`.
    pub(super) fn of(filter: Option<&SafetyFilter>) -> Option<Self> {
        let delay = filter?.config().evaluation_delay?;
        Some(Self {
            delay,
            at: f64::NAN,
            pending: None,
        })
    }

    /// Before the tick at `t`: hands `memory` the result in flight if it is due.
    pub(super) fn deliver(&mut self, memory: &mut SafetyState, t: f64) {
        if let Some((due, velocity)) = self.pending {
            if due <= t {
                memory.deliver(velocity);
                self.pending = None;
            }
        }
    }

    /// After the tick at `input.t`, on the `memory` it left: evaluates when one is due and
    /// puts the result in flight.
    pub(super) fn evaluate(
        &mut self,
        filter: &SafetyFilter,
        memory: &SafetyState,
        input: &ControlInput<'_>,
        obstacles: &[Obstacle],
        sensing_range: f64,
    ) {
        let t = input.t;
        if !evaluation_due(self.at, t) {
            return;
        }
        self.at = t;
        // One result in flight: the last one was due at `at_before + delay`, earlier than
        // this evaluation (delay < EVASION_PERIOD), and so delivered before this tick.
        debug_assert!(
            self.pending.is_none(),
            "a result lost undelivered at t = {t}"
        );
        // The tick's own input (its arm's pose), as an in-tick evaluation reads it.
        let velocity = filter
            .evasion()
            .evaluate(memory, input, obstacles, sensing_range);
        self.pending = Some((t + self.delay, velocity));
    }
}
