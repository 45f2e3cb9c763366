//! [`SimResult`]: what a run of [`crate::sim::simulator::Simulator`] returns, and the
//! recorder that writes it row by row.

use crate::model::state::ArmState;
use crate::sim::metrics::{Metrics, MetricsAccumulator};
use crate::sim::trajectory::{Sample, Trajectory};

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

/// What a run writes row by row: the streaming metrics and, if `record`, the trajectory.
pub(crate) struct Recorder {
    pub(crate) acc: MetricsAccumulator,
    pub(crate) trajectory: Trajectory,
    pub(crate) record: bool,
}

impl Recorder {
    /// One row: into the metrics, and into the trajectory when recording.
    #[inline]
    pub(crate) fn row(&mut self, s: &Sample) {
        self.acc.observe(s);
        if self.record {
            self.trajectory.push(s);
        }
    }
}
