//! The `[safety]` table: the filter's settings ([`SafetyConfig`], module docs of
//! [`crate::control::safety`]).

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, ArmError};

/// Seconds between evasion's evaluations
/// ([`crate::control::safety::evasion`]; `evaluation_delay` stays below it).
pub const EVASION_PERIOD: f64 = 0.05;
// `validate`'s message for `evaluation_delay` states this period.
const _: () = assert!(EVASION_PERIOD == 0.05);

/// The `[safety]` table (module docs). Every key optional.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SafetyConfig {
    /// Whether the filter runs (`true`; `false` switches off one implied by a preset).
    pub enabled: bool,
    /// `k0` (1/s^2) of `h'' + k1 h' + k0 h >= 0`. Finite, >= 0.
    pub k0: f64,
    /// `k1` (1/s). Finite, >= 0. The rows guarantee `h >= 0` (from a start where they hold)
    /// only with real poles of `s^2 + k1 s + k0`, `k1^2 >= 4 k0` (the defaults: a double pole
    /// at -6 1/s); complex poles are accepted, and then `h` may dip into the margin.
    pub k1: f64,
    /// `margin` (m): the clearance kept, `h = s - margin`. Finite, >= 0.
    pub margin: f64,
    /// Whether joint 2's range (the scenario's `[limits.q2]`) is a barrier too.
    pub joint_range: bool,
    /// `joint_margin` (rad) kept from each q2 bound. Finite, >= 0.
    pub joint_margin: f64,
    /// `rate_smoothing` (s): the smoothing time `T_r` of the sensed closing speed. Finite, >= 0.
    pub rate_smoothing: f64,
    /// `torque_bound` (N m per joint): the box of the projection for an arm without torque
    /// limits (with limits, the limits). A barrier pair nearly parallel in torque space can
    /// otherwise ask for thousands of N m. Finite, > 0 (`[500, 200]`).
    pub torque_bound: [f64; 2],
    /// `sweep_time` (s): a moving obstacle's barrier is the clearance to the region it
    /// sweeps in the next `sweep_time` seconds at its sensed velocity (module docs).
    /// Finite, >= 0; 0 is off. Absent: [`crate::control::safety::ROBUST_SWEEP_TIME`] (0)
    /// behind the robust preset, else 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sweep_time: Option<f64>,
    /// `evasion_horizon` (s): the look ahead of evasion, which takes over the nominal torque
    /// when holding the course would meet a sensed obstacle's predicted path
    /// ([`crate::control::safety::evasion`]). Finite, >= 0; 0 is off. Absent:
    /// [`crate::control::safety::evasion::ROBUST_EVASION_HORIZON`] behind the robust preset, else 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evasion_horizon: Option<f64>,
    /// `return_clearance` (m): with evasion on, an evaluation that finds the course clear of
    /// movers but the arm away from its goal also rolls out the straight joint-space course
    /// to the goal, and tracks it when it keeps this clearance from every sensed obstacle
    /// ([`crate::control::safety::evasion`], "return"). Finite, >= 0; 0 is off. Absent:
    /// [`crate::control::safety::evasion::ROBUST_RETURN_CLEARANCE`] behind the robust
    /// preset, else off.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub return_clearance: Option<f64>,
    /// `evasion_search`: how evasion finds the velocity to track, `"velocities"` (the 25
    /// constant joint velocities of [`crate::control::safety::evasion`]) or `"space_time"`
    /// (a search over joint-space cells and time, [`crate::control::safety::space_time`]).
    /// Absent: [`crate::control::safety::evasion::ROBUST_EVASION_SEARCH`] (`"space_time"`)
    /// behind the robust preset, else `"velocities"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evasion_search: Option<EvasionSearch>,
    /// `return_search`: what return does when the straight course to the goal is blocked,
    /// `"straight"` (nothing: the controller's torque) or `"space_time"` (the first step of
    /// evasion's space-time search toward the goal, [`crate::control::safety::evasion`],
    /// "Return"). Absent: [`crate::control::safety::evasion::ROBUST_RETURN_SEARCH`]
    /// (`"space_time"`) behind the robust preset, else `"straight"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub return_search: Option<ReturnSearch>,
    /// `evaluation_delay` (s): evasion's evaluations out of the filter's tick, for a
    /// real-time loop that runs them in a task of its own (an evaluation with the
    /// space-time searches takes up to a few ms: BENCHMARKS.md, "Tick costs over whole
    /// runs"). Set, the tick never evaluates: it tracks the velocity last handed to
    /// [`crate::control::safety::SafetyState::deliver`] (none: the nominal torque), and
    /// the caller runs [`crate::control::safety::SafetyFilter::evaluate`] on the memory a
    /// tick left. The simulator does so at the in-tick schedule (every
    /// [`EVASION_PERIOD`]) and delivers each result at
    /// the first tick at or after `t + evaluation_delay`, never the evaluating tick itself
    /// (so 0 is one tick late): [`crate::control::safety::evaluation_task::EvaluationTask`],
    /// which a user's loop can use too. Finite, `0 <= delay < EVASION_PERIOD` (one result in flight).
    /// Absent: evaluations in the tick.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluation_delay: Option<f64>,
}

/// What return does when its straight course is blocked (`[safety] return_search`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReturnSearch {
    /// Nothing: the controller's torque.
    #[default]
    Straight,
    /// The first step of the space-time search toward the goal.
    SpaceTime,
}

/// How evasion finds the joint velocity to track (`[safety] evasion_search`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EvasionSearch {
    /// The best of 25 constant joint velocities held over the horizon.
    #[default]
    Velocities,
    /// The first step of the best course through joint-space cells and time.
    SpaceTime,
}

impl Default for SafetyConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            k0: 36.0,
            k1: 12.0,
            margin: 0.02,
            joint_range: true,
            joint_margin: 0.05,
            rate_smoothing: 0.0,
            torque_bound: [500.0, 200.0],
            sweep_time: None,
            evasion_horizon: None,
            return_clearance: None,
            evasion_search: None,
            return_search: None,
            evaluation_delay: None,
        }
    }
}

impl SafetyConfig {
    /// Checks every number (field docs); errors name the key.
    pub fn validate(&self) -> Result<(), ArmError> {
        non_negative("k0", self.k0)?;
        non_negative("k1", self.k1)?;
        non_negative("margin", self.margin)?;
        non_negative("joint_margin", self.joint_margin)?;
        non_negative("rate_smoothing", self.rate_smoothing)?;
        positive("torque_bound[0]", self.torque_bound[0])?;
        positive("torque_bound[1]", self.torque_bound[1])?;
        if let Some(t) = self.sweep_time {
            non_negative("sweep_time", t)?;
        }
        if let Some(t) = self.evasion_horizon {
            non_negative("evasion_horizon", t)?;
        }
        if let Some(c) = self.return_clearance {
            non_negative("return_clearance", c)?;
        }
        if let Some(d) = self.evaluation_delay {
            non_negative("evaluation_delay", d)?;
            if d >= EVASION_PERIOD {
                return Err(ArmError::OutOfRange {
                    name: "evaluation_delay",
                    value: d,
                    expected: "< 0.05 s (evasion's period: one result in flight)",
                });
            }
        }
        Ok(())
    }
}
