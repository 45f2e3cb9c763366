//! The evaluating task of a filter that defers evasion's evaluations (`[safety]
//! evaluation_delay`, [`crate::control::safety::SafetyConfig::evaluation_delay`]):
//! [`EvaluationTask`], the schedule and the one result in flight, for the simulator and for
//! a user's own loop. What is evaluated is the filter's ([`SafetyFilter::evaluate`]); the
//! task says when, and when the result takes effect.
//!
//! # The law (times in s)
//!
//! With `d` the filter's `evaluation_delay`:
//!
//! * **Schedule.** After the tick at `t` the task evaluates, on the memory that tick left,
//!   when [`evaluation_due`]`(last, t)`: at the first tick, then at the first tick
//!   [`EVASION_PERIOD`] (0.05 s) or more after the last evaluation, the schedule the
//!   in-tick evaluations keep.
//! * **Delivery.** A result evaluated after the tick at `t` is handed to the memory before
//!   the first tick at or after `t + d` (the sum rounded to `f64`), never before it, and
//!   never to the evaluating tick itself: with `d = 0` the next tick tracks it.
//! * **One result in flight.** `d < EVASION_PERIOD` (the settings' bound): the last
//!   result was due at `last + d`, before the next evaluation's tick, so it was delivered
//!   there, before that evaluation (a `debug_assert` checks it). Ticks must come in
//!   increasing time; a new run takes a new task (and a fresh `SafetyState`).
//!
//! [`EvaluationTask::evaluate`] runs the evaluation in the call, after the tick: what the
//! simulator plays, and what a loop that must reproduce the simulator's run does. A
//! real-time loop that runs the evaluations in a task of its own (another thread or core)
//! keeps the same law: on a copy of the memory of the ticks [`evaluation_due`] names,
//! delivered no earlier than `t + d`.
//!
//! # Cost
//!
//! Nothing between evaluations (a comparison or two per call); when one is due, one
//! evaluation ([`SafetyFilter::evaluate`]: up to a few ms with the space-time searches,
//! BENCHMARKS.md). No allocation.
//!
//! # A user's loop
//!
//! ```
//! use arm_dyn::control::filtered::{Filtered, FilteredState};
//! use arm_dyn::control::pd_gravity::PdGravity;
//! use arm_dyn::control::safety::evaluation_task::EvaluationTask;
//! use arm_dyn::control::safety::{SafetyConfig, SafetyFilter};
//! use arm_dyn::geometry::motion::Motion;
//! use arm_dyn::geometry::obstacle::Obstacle;
//! use arm_dyn::integrate::rk4::Rk4;
//! use arm_dyn::model::arm::TwoLinkArm;
//! use arm_dyn::{ArmState, Point, Vec2};
//!
//! let arm = TwoLinkArm::paper();
//! let config = SafetyConfig {
//!     evasion_horizon: Some(1.0),
//!     evaluation_delay: Some(0.005),
//!     ..SafetyConfig::default()
//! };
//! let filter = SafetyFilter::new(arm, config, Some([-2.6, 2.6]))?;
//! let mover = Obstacle::disk(Point::new(1.5, -1.0), 0.1)?
//!     .with_motion(Motion::constant_velocity(Vec2::new(-0.4, 0.0))?)?;
//! let obstacles = [mover];
//! let range = 1.0;
//! let guarded = Filtered {
//!     controller: PdGravity::paper(),
//!     filter,
//!     obstacles: &obstacles,
//!     sensing_range: range,
//! };
//! let mut memory = FilteredState::default();
//! let mut task = EvaluationTask::of(&guarded.filter).expect("the filter defers");
//! let (goal, dt) = (Vec2::new(1.0, 0.5), 1e-3);
//! let mut state = ArmState::new(Vec2::zeros(), Vec2::zeros());
//! let mut evaluations = 0;
//! for k in 0..200 {
//!     let t = k as f64 * dt;
//!     task.deliver(&mut memory.filter, t); // before the tick
//!     let (out, _report) = guarded.tick(&mut memory, &arm, state, goal, t);
//!     // After the tick, on the memory it left (here, in the loop).
//!     let (f, m) = (&guarded.filter, &memory.filter);
//!     if task.evaluate(t, || f.evaluate(m, state, goal, t, &obstacles, range)) {
//!         evaluations += 1;
//!     }
//!     state = arm.step(&Rk4, &state, out.tau, dt);
//! }
//! assert_eq!(evaluations, 4); // every 0.05 s from t = 0
//! # Ok::<(), arm_dyn::ArmError>(())
//! ```

use crate::control::safety::config::EVASION_PERIOD;
use crate::control::safety::evasion::evaluation_due;
use crate::control::safety::state::SafetyState;
use crate::control::safety::SafetyFilter;
use crate::model::state::Vec2;

/// The task that evaluates evasion out of a deferring filter's ticks (module docs: the
/// law, the cost, a loop): the delay, the last evaluation's time and the one result in
/// flight. One per run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EvaluationTask {
    /// Seconds from an evaluation to its delivery (`evaluation_delay`).
    delay: f64,
    /// Time (s) of the last evaluation; NaN before the first.
    last: f64,
    /// The result not yet delivered.
    pending: Option<Pending>,
}

/// An evaluation's result in flight ([`EvaluationTask::pending`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pending {
    /// When it is due (s): the evaluation's time plus the delay.
    pub due: f64,
    /// The joint velocity (rad/s) to track, or `None` for the nominal torque.
    pub velocity: Option<Vec2>,
}

impl EvaluationTask {
    /// The task of `filter` when it defers its evaluations
    /// ([`SafetyFilter::defers_evaluations`]), else `None` (its ticks evaluate).
    pub fn of(filter: &SafetyFilter) -> Option<Self> {
        let delay = filter.config().evaluation_delay?;
        // The filter's settings are validated: 0 <= delay < EVASION_PERIOD.
        debug_assert!((0.0..EVASION_PERIOD).contains(&delay));
        Some(Self {
            delay,
            last: f64::NAN,
            pending: None,
        })
    }

    /// Before the tick at `t` (s): hands `memory` the result in flight if it is due
    /// (`due <= t`, [`SafetyState::deliver`]); whether it did.
    pub fn deliver(&mut self, memory: &mut SafetyState, t: f64) -> bool {
        match self.pending {
            Some(p) if p.due <= t => {
                memory.deliver(p.velocity);
                self.pending = None;
                true
            }
            _ => false,
        }
    }

    /// After the tick at `t` (s): when the schedule calls for an evaluation, runs
    /// `evaluation` and puts its result in flight; whether it did. `evaluation` is the
    /// filter's evaluation of that tick on the memory the tick left, e.g.
    /// `|| filter.evaluate(&memory, state, goal, t, obstacles, sensing_range)`
    /// ([`SafetyFilter::evaluate`]: bit for bit the in-tick choice); it runs only when due.
    pub fn evaluate(&mut self, t: f64, evaluation: impl FnOnce() -> Option<Vec2>) -> bool {
        if !evaluation_due(self.last, t) {
            return false;
        }
        self.last = t;
        // One result in flight: the last one was due at `last + delay`, earlier than this
        // evaluation (delay < EVASION_PERIOD), and so delivered before this tick.
        debug_assert!(
            self.pending.is_none(),
            "a result lost undelivered at t = {t}"
        );
        self.pending = Some(Pending {
            due: t + self.delay,
            velocity: evaluation(),
        });
        true
    }

    /// Seconds from an evaluation to its delivery (the filter's `evaluation_delay`).
    pub fn delay(&self) -> f64 {
        self.delay
    }

    /// Time (s) of the last evaluation; NaN before the first.
    pub fn last_evaluation(&self) -> f64 {
        self.last
    }

    /// The result in flight, if any: its due time and velocity.
    pub fn pending(&self) -> Option<Pending> {
        self.pending
    }
}
