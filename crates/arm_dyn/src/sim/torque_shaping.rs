//! Torque post-processing between the controller and the plant (docs/design.md section 6: the
//! fuzzy law steps its torque by up to 12 N m per 1 ms tick when the nearest obstacle
//! changes side, a chattering risk on hardware).
//!
//! Each control tick the commanded torque `u_k` (N m) goes through, in this order:
//!
//! 1. an optional first-order low-pass of time constant `T` (s), discretised exactly for a
//!    command held over the tick `dt`: `y_k = y_{k-1} + (1 - exp(-dt / T)) (u_k - y_{k-1})`;
//! 2. an optional rate limit `r` (N m/s per joint): the output may change by at most
//!    `r dt` per tick, `z_k = z_{k-1} + clamp(y_k - z_{k-1}, -r dt, r dt)`;
//! 3. the arm's torque limits ([`TwoLinkArm::saturate`]).
//!
//! The rate limiter's memory is the *saturated* output (anti-windup: it never runs ahead of
//! what the motor delivers), and since saturation is 1-Lipschitz the applied torque changes
//! by at most `r dt` per tick. Both filters start at the first command (`y_0 = z_0 = u_0`),
//! so the first tick passes unchanged: the gravity compensation is there from `t = 0`
//! instead of the arm dropping while a filter charges.
//!
//! The state lives here, in the simulator, never in the controller (whose `torque` is
//! `&self`). Everything is off by default; the cost is a handful of flops per tick.

use crate::elementary::exp_m1;
use crate::error::{positive, ArmError};
use crate::geometry::math::clamp_checked_bounds;
use crate::model::arm::TwoLinkArm;
use crate::model::state::Vec2;

/// Configuration of the post-processing (module docs). `Default`: all off.
///
/// In a scenario file its keys sit directly in `[limits]`: `torque_rate_limit`
/// (`[joint 1, joint 2]` or one number) and `torque_filter_time_constant`.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TorqueShaping {
    /// Rate limit per joint (N m/s), each > 0 (`f64::INFINITY` leaves a joint unlimited).
    #[serde(
        rename = "torque_rate_limit",
        deserialize_with = "crate::model::per_joint::per_joint_opt"
    )]
    pub rate_limit: Option<[f64; 2]>,
    /// Time constant of the first-order low-pass (s), > 0.
    #[serde(rename = "torque_filter_time_constant")]
    pub filter_time_constant: Option<f64>,
}

impl TorqueShaping {
    /// Checks the invariants. Errors name `"torque_rate_limit[i]"` or
    /// `"torque_filter_time_constant"`.
    pub fn validate(&self) -> Result<(), ArmError> {
        if let Some(r) = self.rate_limit {
            for (name, v) in [
                ("torque_rate_limit[0]", r[0]),
                ("torque_rate_limit[1]", r[1]),
            ] {
                if v.is_nan() {
                    return Err(ArmError::NonFinite { name, value: v });
                }
                if v <= 0.0 {
                    return Err(ArmError::NotPositive { name, value: v });
                }
            }
        }
        if let Some(tc) = self.filter_time_constant {
            positive("torque_filter_time_constant", tc)?;
        }
        Ok(())
    }
}

/// The running state of [`TorqueShaping`] for one simulation at tick `dt`.
#[derive(Clone, Copy, Debug)]
pub struct TorqueShaper {
    /// Filter gain `1 - exp(-dt / T)`; `None` without a filter.
    alpha: Option<f64>,
    /// Largest change per tick `r dt` (N m); `None` without a rate limit.
    max_step: Option<Vec2>,
    filtered: Option<Vec2>,
    output: Option<Vec2>,
}

impl TorqueShaper {
    /// A fresh shaper for ticks of `dt` seconds (> 0). `shaping` should be validated.
    pub fn new(shaping: &TorqueShaping, dt: f64) -> Self {
        Self {
            alpha: shaping.filter_time_constant.map(|tc| -exp_m1(-dt / tc)),
            max_step: shaping.rate_limit.map(|r| Vec2::new(r[0] * dt, r[1] * dt)),
            filtered: None,
            output: None,
        }
    }

    /// The torque to apply this tick (N m) for the command `command` (N m). NaN
    /// propagates (the simulator reports it as divergence).
    #[inline]
    pub fn apply(&mut self, command: Vec2, arm: &TwoLinkArm) -> Vec2 {
        let y = match (self.alpha, self.filtered) {
            (Some(a), Some(prev)) => prev + (command - prev) * a,
            _ => command,
        };
        self.filtered = Some(y);
        let z = match (self.max_step, self.output) {
            (Some(m), Some(prev)) => {
                let d = y - prev;
                prev + Vec2::new(
                    clamp_checked_bounds(d.x, -m.x, m.x),
                    clamp_checked_bounds(d.y, -m.y, m.y),
                )
            }
            _ => y,
        };
        let out = arm.saturate(z);
        self.output = Some(out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn off_by_default_is_identity_plus_saturation() {
        let arm = TwoLinkArm::paper().with_torque_limits([10.0, 5.0]).unwrap();
        let mut s = TorqueShaper::new(&TorqueShaping::default(), 1e-3);
        assert_eq!(s.apply(Vec2::new(3.0, -2.0), &arm), Vec2::new(3.0, -2.0));
        assert_eq!(s.apply(Vec2::new(30.0, -20.0), &arm), Vec2::new(10.0, -5.0));
    }

    #[test]
    fn rate_limit_bounds_the_step() {
        let arm = TwoLinkArm::paper();
        let shaping = TorqueShaping {
            rate_limit: Some([1000.0, 500.0]),
            filter_time_constant: None,
        };
        let mut s = TorqueShaper::new(&shaping, 1e-3);
        assert_eq!(s.apply(Vec2::zeros(), &arm), Vec2::zeros());
        let a = s.apply(Vec2::new(12.0, -12.0), &arm);
        assert!((a - Vec2::new(1.0, -0.5)).norm() < 1e-12);
    }

    #[test]
    fn low_pass_step_response() {
        let arm = TwoLinkArm::paper();
        let shaping = TorqueShaping {
            rate_limit: None,
            filter_time_constant: Some(0.01),
        };
        let dt = 1e-3;
        let mut s = TorqueShaper::new(&shaping, dt);
        s.apply(Vec2::zeros(), &arm);
        let mut y = Vec2::zeros();
        for _ in 0..10 {
            y = s.apply(Vec2::new(1.0, 2.0), &arm);
        }
        // After one time constant: 1 - exp(-1).
        let expect = 1.0 - (-1.0f64).exp();
        assert!((y.x - expect).abs() < 1e-12 && (y.y - 2.0 * expect).abs() < 1e-12);
    }
}
