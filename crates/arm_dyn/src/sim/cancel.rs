//! Runs that another thread can stop: a shared flag (set by a Ctrl-C handler, a GUI, a
//! time-out) that the loop reads every few thousand plant steps, so a run of any length
//! ends within milliseconds of the flag being set. Without a flag ([`Simulator::run`])
//! the loop pays one untaken branch per tick.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::control::Controller;
use crate::geometry::obstacle::Obstacle;
pub use crate::sim::config::{cancel_poll_ticks, CANCEL_POLL_STEPS};
use crate::sim::result::SimResult;
use crate::sim::simulator::Simulator;
use crate::sim::trajectory::Trajectory;

impl<C: Controller> Simulator<C> {
    /// [`Simulator::run_replanning`] that ends early once `cancel` is set: `None` then
    /// (a run cut short has no meaningful result), else the run's result, bit-identical
    /// to [`Simulator::run_replanning`]'s.
    pub fn run_replanning_cancellable<F>(&self, replan: F, cancel: &AtomicBool) -> Option<SimResult>
    where
        F: FnMut(&C, &[Obstacle], f64) -> Option<C>,
    {
        let r = self.run_impl(replan, Trajectory::default(), Some(cancel));
        (!cancel.load(Ordering::Relaxed)).then_some(r)
    }

    /// [`Simulator::run`] that ends early once `cancel` is set (`None` then).
    pub fn run_cancellable(&self, cancel: &AtomicBool) -> Option<SimResult> {
        self.run_replanning_cancellable(|_, _, _| None, cancel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::paper::PaperCase;
    use crate::scenario::Scenario;

    #[test]
    fn a_set_flag_ends_the_run_and_a_clear_one_changes_nothing() {
        let scn: Scenario = PaperCase::Case2.scenario();
        let sim = scn.simulator().unwrap();
        let flag = AtomicBool::new(false);
        let plain = sim.run();
        let cancellable = sim.run_cancellable(&flag).unwrap();
        assert_eq!(format!("{plain:?}"), format!("{cancellable:?}"));
        flag.store(true, Ordering::Relaxed);
        assert!(sim.run_cancellable(&flag).is_none());
    }

    #[test]
    fn poll_interval_counts_plant_steps() {
        assert_eq!(cancel_poll_ticks(1), 4096);
        assert_eq!(cancel_poll_ticks(8), 512);
        assert_eq!(cancel_poll_ticks(1_000_000), 1);
        assert_eq!(cancel_poll_ticks(0), 4096);
    }
}
