//! What the `[safety]` table and the robust preset imply for a scenario: the filter's
//! settings and the filter itself, and the controller's defaults that depend on them
//! (docs/design.md section 8).

use crate::control::config::ControllerConfig;
use crate::control::safety::{SafetyConfig, SafetyFilter, DEFAULT_Q2_RANGE};
use crate::model::arm::TwoLinkArm;
use crate::scenario::error::{arm_error, ScenarioError};
use crate::scenario::Scenario;
use crate::sim::config::Limits;

impl Scenario {
    /// The safety settings that apply: the `[safety]` table if it is there (`None` when it
    /// says `enabled = false`), else the defaults for the robust fuzzy preset, else none.
    /// Behind the robust preset an absent key takes the preset's value
    /// ([`SafetyConfig::with_robust_defaults`]); `k0`, `k1` and `margin` are always set, to
    /// the values in effect ([`SafetyConfig::with_values_in_effect`]).
    pub fn safety_config(&self) -> Option<SafetyConfig> {
        let robust = matches!(&self.controller, ControllerConfig::Fuzzy(g) if g.preset.is_robust());
        let config = match self.safety {
            Some(c) => c.enabled.then_some(c),
            None => robust.then(SafetyConfig::default),
        }?;
        let config = if robust {
            config.with_robust_defaults()
        } else {
            config
        };
        Some(config.with_values_in_effect())
    }

    /// The safety filter of this scenario ([`Scenario::safety_config`]) for the plant
    /// `arm`, its joint barrier on `limits.q2` (or [`DEFAULT_Q2_RANGE`] without one);
    /// errors keyed under `safety`.
    pub fn safety_filter(
        &self,
        arm: &TwoLinkArm,
        limits: &Limits,
    ) -> Result<Option<SafetyFilter>, ScenarioError> {
        let Some(config) = self.safety_config() else {
            return Ok(None);
        };
        let range = limits.q2.map_or(DEFAULT_Q2_RANGE, |l| [l.min, l.max]);
        SafetyFilter::new(*arm, config, Some(range))
            .map(Some)
            .map_err(|e| arm_error("safety", &[], e))
    }

    /// The `[controller]` table as the run builds it: behind the robust preset without a
    /// safety filter ([`Scenario::safety_config`] `None`, e.g. `[safety] enabled = false`)
    /// an absent `goal_fade` is 0, since the fade trusts the filter to keep the clearance
    /// near the goal.
    pub fn controller_config(&self) -> ControllerConfig {
        let mut config = self.controller;
        if let ControllerConfig::Fuzzy(g) = &mut config {
            if g.preset.is_robust() && g.goal_fade.is_none() && self.safety_config().is_none() {
                g.goal_fade = Some(0.0);
            }
        }
        config
    }
}
