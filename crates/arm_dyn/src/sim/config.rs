//! The settings of a run ([`SimConfig`]: rate, duration, integrator, stop rules, sensing,
//! recording) and the optional plant and actuator limits ([`Limits`]); the bounds that
//! keep every accepted configuration's work finite.

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, ArmError};
use crate::integrate::Scheme;
use crate::model::joint_limit::JointLimit;
use crate::sim::torque_shaping::TorqueShaping;

/// Most intermediate contact checks within one substep (module docs).
pub const MAX_SWEEP_CHECKS: usize = 1024;

/// Most control ticks of one run (`duration * control_rate`), 10^8 (a day at 1 kHz); keeps
/// the preallocated trajectory within reason.
pub const MAX_TICKS: f64 = 1.0e8;

/// Most plant steps of one run (`duration * control_rate * substeps`), 10^9: with
/// [`MAX_TICKS`] this bounds the work of any accepted configuration (a `substeps` of
/// `u32::MAX` would otherwise make a run of 4e12 steps per simulated second).
pub const MAX_PLANT_STEPS: f64 = 1.0e9;

/// Most rows a recorded run may hold (`duration * control_rate + 2` with `record = true`):
/// 4e6 rows of [`RECORDED_ROW_BYTES`] are 736 MB (66 minutes at 1 kHz). Longer runs must
/// set `record = false` (metrics are computed either way); the error states the bytes
/// the run would have needed, before anything is allocated.
pub const MAX_RECORDED_ROWS: f64 = 4.0e6;

/// Bytes of one recorded row ([`crate::sim::trajectory::Trajectory`]: 5 scalar and 9
/// pair columns of `f64`).
pub const RECORDED_ROW_BYTES: f64 = 184.0;

/// Simulation settings: the `[sim]` table of a scenario file, every key optional.
/// `Default` gives the documented defaults ([`crate::sim::simulator`] module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    /// Simulated time limit (s), > 0. Default 30.
    pub duration: f64,
    /// Control rate (Hz), > 0. Default 1000.
    pub control_rate: f64,
    /// Plant steps per control tick, >= 1. Default 1.
    pub substeps: u32,
    /// Integration scheme. Default RK4.
    pub integrator: Scheme,
    /// Goal tolerance on `|q_d - q|_inf` (rad), > 0. Default 0.05.
    pub goal_tolerance: f64,
    /// Largest `|qdot|_inf` (rad/s) counted as settled, >= 0. Default 0.05.
    pub settle_speed: f64,
    /// How long the goal condition must hold (s), >= 0. Default 0.5.
    pub settle_time: f64,
    /// `|qdot|_inf` (rad/s) below which the arm counts as not moving, >= 0. Default 0.01.
    pub stall_speed: f64,
    /// How long the arm may stand still away from the goal before the run is declared
    /// stalled (s), > 0. Default 3.
    pub stall_time: f64,
    /// Obstacles farther than this from a link (gap, m) are not sensed by the controller.
    /// Non-negative; `f64::INFINITY` (default) senses everything. Contacts and metrics
    /// always use every obstacle.
    pub sensing_range: f64,
    /// The near/far split of the metrics (m), >= 0. Default 0.3.
    pub near_distance: f64,
    /// Stop when settled at the goal. Default true.
    pub stop_on_settle: bool,
    /// Stop when stalled. Default true.
    pub stop_on_stall: bool,
    /// Stop at the first contact. Default true.
    pub stop_on_collision: bool,
    /// Detect self-collisions (link 2 folding onto link 1). Default true.
    pub detect_self_collision: bool,
    /// Length of link 2 left out at the elbow by the self-collision check (m), >= 0;
    /// `None` (default) = [`crate::geometry::self_collision::DEFAULT_EXCLUSION_RADII`] capsule radii.
    pub self_collision_exclusion: Option<f64>,
    /// Record the trajectory. Default true. Metrics are computed either way.
    pub record: bool,
    /// Period (s, > 0) at which [`crate::sim::simulator::Simulator::run_replanning`] offers to rebuild the
    /// controller for the obstacles' current poses; `None` (default): never.
    pub replan_period: Option<f64>,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            duration: 30.0,
            control_rate: 1000.0,
            substeps: 1,
            integrator: Scheme::Rk4,
            goal_tolerance: 0.05,
            settle_speed: 0.05,
            settle_time: 0.5,
            stall_speed: 0.01,
            stall_time: 3.0,
            sensing_range: f64::INFINITY,
            near_distance: 0.3,
            stop_on_settle: true,
            stop_on_stall: true,
            stop_on_collision: true,
            detect_self_collision: true,
            self_collision_exclusion: None,
            record: true,
            replan_period: None,
        }
    }
}

impl SimConfig {
    /// Checks every field; errors name it (`"duration"`, `"control_rate"`, ...).
    pub fn validate(&self) -> Result<(), ArmError> {
        positive("duration", self.duration)?;
        positive("control_rate", self.control_rate)?;
        let ticks = self.duration * self.control_rate;
        if ticks > MAX_TICKS {
            return Err(ArmError::OutOfRange {
                name: "duration",
                value: self.duration,
                expected: "<= 1e8 / control_rate (at most 1e8 control ticks)",
            });
        }
        if self.substeps == 0 {
            return Err(ArmError::NotPositive {
                name: "substeps",
                value: 0.0,
            });
        }
        if ticks * f64::from(self.substeps) > MAX_PLANT_STEPS {
            return Err(ArmError::OutOfRange {
                name: "substeps",
                value: f64::from(self.substeps),
                expected: "<= 1e9 plant steps per run (duration * control_rate * substeps)",
            });
        }
        if self.record && ticks + 2.0 > MAX_RECORDED_ROWS {
            return Err(ArmError::OutOfRange {
                name: "record",
                value: (ticks + 2.0).ceil() * RECORDED_ROW_BYTES,
                expected: "false for runs of more than 4e6 control ticks (184 bytes a recorded \
                           row, 736 MB at most); the bytes this run would record",
            });
        }
        positive("goal_tolerance", self.goal_tolerance)?;
        non_negative("settle_speed", self.settle_speed)?;
        non_negative("settle_time", self.settle_time)?;
        non_negative("stall_speed", self.stall_speed)?;
        positive("stall_time", self.stall_time)?;
        crate::geometry::proximity::check_sensing_range(self.sensing_range)?;
        non_negative("near_distance", self.near_distance)?;
        if let Some(x) = self.self_collision_exclusion {
            non_negative("self_collision_exclusion", x)?;
        }
        if let Some(p) = self.replan_period {
            positive("replan_period", p)?;
        }
        Ok(())
    }

    /// The control period `1 / control_rate` (s).
    pub fn dt(&self) -> f64 {
        1.0 / self.control_rate
    }

    /// Control ticks of a full-length run, `round(duration * control_rate)`, at least 1.
    pub fn ticks(&self) -> usize {
        ((self.duration * self.control_rate).round() as usize).max(1)
    }
}

/// Optional limits of the plant and the actuators; all off by default (docs/design.md
/// section 6). The arm's own torque limits ([`crate::model::arm::TwoLinkArm::with_torque_limits`]) apply in
/// any case. The `[limits]` table of a scenario file: `q2 = { min, max, stop, stiffness,
/// damping }`, and the torque shaping keys (`torque_rate_limit`,
/// `torque_filter_time_constant`) directly in the table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// Mechanical stop of the elbow angle `q2`.
    pub q2: Option<JointLimit>,
    /// Torque rate limit and low-pass filter.
    pub torque: TorqueShaping,
}

impl Limits {
    /// Checks the joint limit and the torque shaping.
    pub fn validate(&self) -> Result<(), ArmError> {
        if let Some(l) = &self.q2 {
            l.validate()?;
        }
        self.torque.validate()
    }
}

/// Plant steps between two reads of a run's cancel flag ([`crate::sim::cancel`]) (a few milliseconds of simulation at most:
/// a plant step with contact checks costs well under a microsecond).
pub const CANCEL_POLL_STEPS: usize = 4096;

/// Ticks between two reads of the cancel flag for `substeps` plant steps per tick (at least 1).
pub fn cancel_poll_ticks(substeps: usize) -> usize {
    (CANCEL_POLL_STEPS / substeps.max(1)).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recording_beyond_the_row_bound_is_refused_with_its_bytes() {
        // Issue 17 item 3: duration = 1e5 s at 1 kHz recorded needed about 20 GB.
        let long = SimConfig {
            duration: 1e5,
            ..SimConfig::default()
        };
        match long.validate() {
            Err(ArmError::OutOfRange {
                name: "record",
                value,
                ..
            }) => {
                assert_eq!(value, (1e8 + 2.0) * RECORDED_ROW_BYTES);
            }
            other => panic!("{other:?}"),
        }
        let unrecorded = SimConfig {
            record: false,
            ..long
        };
        unrecorded.validate().unwrap();
        // The bound leaves room: an hour at 1 kHz is recorded.
        let hour = SimConfig {
            duration: 3600.0,
            ..SimConfig::default()
        };
        hour.validate().unwrap();
    }
}
