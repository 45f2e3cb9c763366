//! The `[safety]` table: the filter's settings ([`SafetyConfig`], module docs of
//! [`crate::control::safety`]).

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, ArmError};

/// Seconds between evasion's evaluations
/// ([`crate::control::safety::evasion`]; `evaluation_delay` stays below it).
pub const EVASION_PERIOD: f64 = 0.05;
// `validate`'s message for `evaluation_delay` states this period.
const _: () = assert!(EVASION_PERIOD == 0.05);

/// The filter's `k0` (1/s^2) when `[safety]` does not set one (with [`DEFAULT_K1`], a double
/// pole at -6 1/s: an approach at 0.4 m/s is answered from about 0.13 m on).
pub const DEFAULT_K0: f64 = 36.0;
/// The filter's `k1` (1/s) when `[safety]` does not set one.
pub const DEFAULT_K1: f64 = 12.0;
/// The filter's `margin` (m) when `[safety]` does not set one.
pub const DEFAULT_MARGIN: f64 = 0.02;

// Behind the robust preset: the third round of mined tuning (docs/img/tune_suite_mined3.json's
// `best`, unrounded), adopted with its gains (`crate::control::fuzzy_preset`).

/// `k0` (1/s^2) behind the robust preset when `[safety]` does not set one.
pub const ROBUST_K0: f64 = 199.11134922260698;
/// `k1` (1/s) behind the robust preset when `[safety]` does not set one.
pub const ROBUST_K1: f64 = 6.189976746409523;
/// `margin` (m) behind the robust preset when `[safety]` does not set one.
pub const ROBUST_MARGIN: f64 = 0.047171788446129244;

/// The `sweep_time` (s) of the filter behind the robust preset when `[safety]` does not set
/// one: 5.6 ms, the third round of mined tuning's (with the rest of the preset's defaults,
/// [`ROBUST_K0`]), a sweep of a few millimetres at the suite's speeds. (It was 1 s,
/// chosen on suite seed 2 among 0.5, 1 and 2 s before evasion existed; with the space-time
/// search the 1 s barriers cost collisions on sixteen held-out seeds, and it was 0 until the
/// tuned set was adopted: SUITE.md.)
pub const ROBUST_SWEEP_TIME: f64 = 0.005575136014147908;

/// The `evasion_horizon` (s) behind the robust preset when `[safety]` does not set one: the
/// third round of mined tuning's (with the rest of the preset's defaults,
/// [`ROBUST_K0`]); it was 3 s, chosen on suite seed 2 among 1, 1.5,
/// 2, 3 and 4 s.
pub const ROBUST_EVASION_HORIZON: f64 = 2.9623236802178545;

/// The `evasion_search` behind the robust preset when `[safety]` does not set one (its
/// settings chosen on suite seeds 1 and 3-9; SUITE.md measures it on seeds 18-33).
pub const ROBUST_EVASION_SEARCH: EvasionSearch = EvasionSearch::SpaceTime;

/// The `return_clearance` (m) behind the robust preset when `[safety]` does not set one
/// (chosen on suite seed 2 among 0.05, 0.1, 0.15 and 0.2 m; SUITE.md measures it on seeds
/// 18-33 with the space-time search).
pub const ROBUST_RETURN_CLEARANCE: f64 = 0.1;

/// The `return_search` behind the robust preset when `[safety]` does not set one (its
/// speed, horizon and the goal-pose test chosen on suite seeds 3-9; SUITE.md measures it on
/// seeds 34-49).
pub const ROBUST_RETURN_SEARCH: ReturnSearch = ReturnSearch::SpaceTime;

/// The `[safety]` table (module docs). Every key optional.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SafetyConfig {
    /// Whether the filter runs (`true`; `false` switches off one implied by a preset).
    pub enabled: bool,
    /// `k0` (1/s^2) of `h'' + k1 h' + k0 h >= 0`. Finite, >= 0. Absent: [`DEFAULT_K0`], or
    /// [`ROBUST_K0`] behind the robust preset ([`SafetyConfig::k0`] reads it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k0: Option<f64>,
    /// `k1` (1/s). Finite, >= 0. The rows guarantee `h >= 0` (from a start where they hold)
    /// only with real poles of `s^2 + k1 s + k0`, `k1^2 >= 4 k0` (the defaults: a double pole
    /// at -6 1/s); complex poles are accepted, and then `h` may dip into the margin (the
    /// robust preset's tuned pair has them: `-3.09 +- 13.8i` 1/s). Absent: [`DEFAULT_K1`], or
    /// [`ROBUST_K1`] behind the robust preset.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k1: Option<f64>,
    /// `margin` (m): the clearance kept, `h = s - margin`. Finite, >= 0. Absent:
    /// [`DEFAULT_MARGIN`], or [`ROBUST_MARGIN`] behind the robust preset.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin: Option<f64>,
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
    /// Finite, >= 0; 0 is off. Absent: [`ROBUST_SWEEP_TIME`] (5.6 ms) behind the robust
    /// preset, else 0.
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

impl SafetyConfig {
    /// `k0` (1/s^2): the key, else [`DEFAULT_K0`].
    pub fn k0(&self) -> f64 {
        self.k0.unwrap_or(DEFAULT_K0)
    }

    /// `k1` (1/s): the key, else [`DEFAULT_K1`].
    pub fn k1(&self) -> f64 {
        self.k1.unwrap_or(DEFAULT_K1)
    }

    /// `margin` (m): the key, else [`DEFAULT_MARGIN`].
    pub fn margin(&self) -> f64 {
        self.margin.unwrap_or(DEFAULT_MARGIN)
    }

    /// This table with `k0`, `k1` and `margin` set to the values in effect (absent: the
    /// generic defaults), as a filter holds it ([`crate::control::safety::SafetyFilter::config`]).
    pub fn with_values_in_effect(self) -> Self {
        SafetyConfig {
            k0: Some(self.k0()),
            k1: Some(self.k1()),
            margin: Some(self.margin()),
            ..self
        }
    }

    /// This table behind the robust preset: every absent key that the preset sets takes
    /// the preset's value ([`ROBUST_K0`], [`ROBUST_K1`], [`ROBUST_MARGIN`],
    /// [`crate::control::safety::ROBUST_SWEEP_TIME`],
    /// [`crate::control::safety::evasion::ROBUST_EVASION_HORIZON`], `evasion_search`
    /// [`crate::control::safety::evasion::ROBUST_EVASION_SEARCH`], `return_clearance`
    /// [`crate::control::safety::evasion::ROBUST_RETURN_CLEARANCE`], `return_search`
    /// [`crate::control::safety::evasion::ROBUST_RETURN_SEARCH`]); the keys given stay.
    pub fn with_robust_defaults(mut self) -> Self {
        self.k0.get_or_insert(ROBUST_K0);
        self.k1.get_or_insert(ROBUST_K1);
        self.margin.get_or_insert(ROBUST_MARGIN);
        self.sweep_time.get_or_insert(ROBUST_SWEEP_TIME);
        self.evasion_horizon.get_or_insert(ROBUST_EVASION_HORIZON);
        self.evasion_search.get_or_insert(ROBUST_EVASION_SEARCH);
        self.return_clearance.get_or_insert(ROBUST_RETURN_CLEARANCE);
        self.return_search.get_or_insert(ROBUST_RETURN_SEARCH);
        self
    }

    /// The filter a scenario runs behind the robust preset without a `[safety]` table.
    pub fn robust() -> Self {
        Self::default().with_robust_defaults()
    }
}

impl Default for SafetyConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            k0: None,
            k1: None,
            margin: None,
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
        non_negative("k0", self.k0())?;
        non_negative("k1", self.k1())?;
        non_negative("margin", self.margin())?;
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
