//! [`SimResult`]: what a run of [`crate::sim::simulator::Simulator`] returns.

use crate::model::state::ArmState;
use crate::sim::metrics::Metrics;
use crate::sim::trajectory::Trajectory;

/// The outcome of [`crate::sim::simulator::Simulator::run`].
#[derive(Clone, Debug, PartialEq)]
pub struct SimResult {
    /// The metrics (always computed).
    pub metrics: Metrics,
    /// The recorded rows (empty when recording is off).
    pub trajectory: Trajectory,
    /// The state when the run stopped.
    pub final_state: ArmState,
    /// The controller's name ([`crate::control::Controller::name`]).
    pub controller: &'static str,
}
