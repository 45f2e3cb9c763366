//! Any controller behind the safety filter, as one [`Controller`] for a user's own loop
//! ([`crate::control::control_tick`], a firmware loop): [`Filtered`] commands
//! `filter(controller.torque(..))`, the filter sensing the given obstacles;
//! [`Filtered::tick`] runs a whole tick with one pass over them (the controller's sensing
//! taken from the filter's separations). The simulator
//! does not need it: it runs the filter itself after its torque shaping
//! ([`crate::sim::simulator::Simulator::with_safety`]).

use crate::control::safety::{HalfPlane, SafetyFilter, SafetyReport, SafetyState, MAX_BARRIERS};
use crate::control::{ControlInput, ControlOutput, Controller};
use crate::geometry::obstacle::Obstacle;
use crate::geometry::proximity::Proximity;
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};
use crate::Trig;

/// `controller` with `filter` applied to its torque (module docs); the filter senses
/// `obstacles` (posed at each tick's `t`) within `sensing_range` (m). Cost: the
/// controller's tick plus the filter's; no allocation. With a filter that defers its
/// evaluations (`[safety] evaluation_delay`) the ticks never evaluate: the caller runs
/// [`SafetyFilter::evaluate`] and delivers to `memory.filter` ([`SafetyState::deliver`]),
/// e.g. by [`crate::control::safety::evaluation_task::EvaluationTask`].
#[derive(Clone, Copy, Debug)]
pub struct Filtered<'a, C> {
    /// The nominal controller.
    pub controller: C,
    /// The filter applied to its torque.
    pub filter: SafetyFilter,
    /// What the filter senses.
    pub obstacles: &'a [Obstacle],
    /// The filter's sensing range (m, `f64::INFINITY` = unlimited).
    pub sensing_range: f64,
}

/// The memory of a [`Filtered`] run: the controller's and the filter's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FilteredState<S> {
    /// The nominal controller's memory.
    pub controller: S,
    /// The filter's memory (its sensed clearance history).
    pub filter: SafetyState,
}

impl<C: Controller> Filtered<'_, C> {
    /// The filtered command and what the filter did; `tau` of the output is the filtered
    /// torque (N m), the observation the controller's.
    #[inline]
    pub fn torque_and_report(
        &self,
        state: &mut FilteredState<C::State>,
        input: &ControlInput<'_>,
    ) -> (ControlOutput, SafetyReport) {
        let nominal = self.controller.torque(&mut state.controller, input);
        let (tau, report) = self.filter.filter(
            &mut state.filter,
            input,
            self.obstacles,
            self.sensing_range,
            nominal.tau,
        );
        (
            ControlOutput {
                tau,
                observation: nominal.observation,
            },
            report,
        )
    }
}

impl<C: Controller> Filtered<'_, C> {
    /// One whole tick of a user's loop behind the filter, sensing once: bit for bit what
    /// [`crate::control::control_tick`] followed by the filter gives
    /// ([`Self::torque_and_report`] on that tick's input), but the controller's sensing
    /// (each link's nearest obstacle within `sensing_range`) is taken from the filter's
    /// own link-obstacle separations instead of a second pass over the obstacles. Poses
    /// `arm` (the plant) at `state.q`; `goal` (rad), `t` (s). Cost: one [`Trig::new`], the
    /// filter's separations and rows, the controller's `torque`, one projection; no
    /// allocation.
    pub fn tick(
        &self,
        memory: &mut FilteredState<C::State>,
        arm: &TwoLinkArm,
        state: ArmState,
        goal: Vec2,
        t: f64,
    ) -> (ControlOutput, SafetyReport) {
        let trig = Trig::new(state.q);
        let segments = arm.link_segments_at(&trig);
        let unsensed = Proximity::default();
        let mut input = ControlInput {
            t,
            state,
            goal,
            trig,
            segments,
            proximity: &unsensed,
        };
        let mut rows = [HalfPlane::NONE; MAX_BARRIERS];
        let mut sensed = Proximity::default();
        let (n, barrier_min) = self.filter.barriers_sensing::<true>(
            &mut memory.filter,
            &input,
            self.obstacles,
            self.sensing_range,
            &mut rows,
            &mut sensed,
        );
        input.proximity = &sensed;
        let nominal = self.controller.torque(&mut memory.controller, &input);
        let (tau, report) = self.filter.guard(
            &mut memory.filter,
            &input,
            self.obstacles,
            self.sensing_range,
            &rows[..n],
            barrier_min,
            nominal.tau,
        );
        (
            ControlOutput {
                tau,
                observation: nominal.observation,
            },
            report,
        )
    }
}

impl<C: Controller> Controller for Filtered<'_, C> {
    type State = FilteredState<C::State>;

    #[inline]
    fn torque(&self, state: &mut Self::State, input: &ControlInput<'_>) -> ControlOutput {
        self.torque_and_report(state, input).0
    }

    fn name(&self) -> &'static str {
        self.controller.name()
    }
}
