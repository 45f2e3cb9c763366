//! Optional mechanical limits of the elbow angle `q2` (docs/design.md section 6: the paper has
//! none, and reactive avoidance can then fold link 2 through link 1).
//!
//! A limit is a range `[min, max]` (rad) of `q2` and one of two stop models:
//!
//! * [`StopModel::SpringDamper`] (default): a stiff one-sided spring-damper acting at
//!   joint 2 beyond the range, part of the plant dynamics (evaluated at every integrator
//!   stage). Beyond `max`, with the overshoot `x = q2 - max > 0`,
//!   `tau_stop = min(0, -k x - c q2dot)` (N m), and symmetrically below `min`
//!   (`tau_stop = max(0, k x' - c q2dot)`, `x' = min - q2 > 0`). The clamp keeps the stop
//!   from ever pulling the link into the wall while it rebounds. The defaults
//!   `k = 1e4` N m/rad and `c = 100` N m s/rad give the paper's arm (joint-2 effective
//!   inertia 0.68-1.11 kg m^2) a contact frequency of at most 121 rad/s, `omega h = 0.12`
//!   at the 1 ms step (well inside RK4's stability region), damping ratio >= 0.6, and an
//!   overshoot of about 0.01 rad under 100 N m.
//! * [`StopModel::Inelastic`]: a rigid stop. After each plant step, a `q2` beyond the range
//!   is projected back onto it and, if link 2 still moves outwards, an inelastic impulse
//!   `p` at joint 2 stops it: `qdot+ = qdot + M(q)^-1 [0, p]`, `p = -q2dot / (M^-1)_22`, so
//!   `q2dot+ = 0` and `q1dot` changes by the coupling `(M^-1)_12 p` (momentum of the
//!   constrained system is respected, kinetic energy is lost). Exact for a perfectly
//!   plastic stop, but non-smooth: RK4 is first order across an impact.
//!
//! Both are off unless a scenario sets `limits.q2`. Angles are not wrapped: `q2` is the
//! unwrapped joint angle the integrator carries.

use crate::error::{finite, non_negative, positive, ArmError};
use crate::model::arm::TwoLinkArm;
use crate::model::state::{ArmState, Vec2};

/// Default stop stiffness (N m/rad) of [`StopModel::SpringDamper`] (module docs).
pub const DEFAULT_STOP_STIFFNESS: f64 = 1.0e4;
/// Default stop damping (N m s/rad) of [`StopModel::SpringDamper`] (module docs).
pub const DEFAULT_STOP_DAMPING: f64 = 100.0;

/// How the stop at a joint limit behaves (module docs). In a file: `stop =
/// "spring_damper"` (default) with optional `stiffness` and `damping`, or `stop =
/// "inelastic"`, beside `min` and `max`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum StopModel {
    /// One-sided spring-damper beyond the range, inside the dynamics.
    SpringDamper {
        /// Stiffness `k` (N m/rad), > 0 ([`DEFAULT_STOP_STIFFNESS`]).
        #[serde(default = "default_stiffness")]
        stiffness: f64,
        /// Damping `c` (N m s/rad), >= 0 ([`DEFAULT_STOP_DAMPING`]).
        #[serde(default = "default_damping")]
        damping: f64,
    },
    /// Rigid, perfectly plastic stop: projection plus an inelastic impulse after each step.
    Inelastic,
}

fn default_stiffness() -> f64 {
    DEFAULT_STOP_STIFFNESS
}

fn default_damping() -> f64 {
    DEFAULT_STOP_DAMPING
}

impl Default for StopModel {
    /// A spring-damper with [`DEFAULT_STOP_STIFFNESS`] and [`DEFAULT_STOP_DAMPING`].
    fn default() -> Self {
        StopModel::SpringDamper {
            stiffness: DEFAULT_STOP_STIFFNESS,
            damping: DEFAULT_STOP_DAMPING,
        }
    }
}

/// A limit `min <= q2 <= max` (rad) of the elbow with its [`StopModel`] (in a file the
/// model's keys sit beside `min` and `max`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointLimit {
    /// Lower bound (rad), finite.
    pub min: f64,
    /// Upper bound (rad), finite, > `min`.
    pub max: f64,
    /// The stop.
    pub model: StopModel,
}

impl JointLimit {
    /// A validated limit. Errors: `NonFinite` (`"q2.min"`, `"q2.max"`), `OutOfRange`
    /// (`"q2.max"` not above `min`), `NotPositive` (`"q2.stiffness"`), `Negative`
    /// (`"q2.damping"`).
    pub fn new(min: f64, max: f64, model: StopModel) -> Result<Self, ArmError> {
        let l = Self { min, max, model };
        l.validate()?;
        Ok(l)
    }

    /// Checks the invariants (see [`JointLimit::new`]).
    pub fn validate(&self) -> Result<(), ArmError> {
        finite("q2.min", self.min)?;
        finite("q2.max", self.max)?;
        if self.max <= self.min {
            return Err(ArmError::OutOfRange {
                name: "q2.max",
                value: self.max,
                expected: "> q2.min",
            });
        }
        if let StopModel::SpringDamper { stiffness, damping } = self.model {
            positive("q2.stiffness", stiffness)?;
            non_negative("q2.damping", damping)?;
        }
        Ok(())
    }

    /// The stop's torque at joint 2 (N m) at elbow angle `q2` (rad) and speed `q2dot`
    /// (rad/s): the clamped spring-damper of the module docs beyond the range, 0 inside it
    /// and always 0 for [`StopModel::Inelastic`].
    #[inline]
    pub fn torque(&self, q2: f64, q2dot: f64) -> f64 {
        match self.model {
            StopModel::SpringDamper { stiffness, damping } => {
                if q2 > self.max {
                    (-stiffness * (q2 - self.max) - damping * q2dot).min(0.0)
                } else if q2 < self.min {
                    (stiffness * (self.min - q2) - damping * q2dot).max(0.0)
                } else {
                    0.0
                }
            }
            StopModel::Inelastic => 0.0,
        }
    }

    /// For [`StopModel::Inelastic`]: the state after the stop acted (module docs); the
    /// state unchanged inside the range and for the spring-damper.
    #[inline]
    pub fn project(&self, arm: &TwoLinkArm, state: ArmState) -> ArmState {
        if self.model != StopModel::Inelastic {
            return state;
        }
        let (bound, outward) = if state.q.y > self.max {
            (self.max, state.qdot.y > 0.0)
        } else if state.q.y < self.min {
            (self.min, state.qdot.y < 0.0)
        } else {
            return state;
        };
        let q = Vec2::new(state.q.x, bound);
        let mut qdot = state.qdot;
        if outward {
            let minv = arm.inverse_mass_matrix(q);
            let p = -qdot.y / minv[(1, 1)];
            qdot.x += minv[(0, 1)] * p;
            qdot.y = 0.0;
        }
        ArmState::new(q, qdot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_damper_is_one_sided() {
        let l = JointLimit::new(-1.0, 1.0, StopModel::default()).unwrap();
        assert_eq!(l.torque(0.5, 3.0), 0.0);
        assert!(l.torque(1.01, 0.0) < 0.0);
        // Rebounding fast: damping would pull into the wall; clamped to 0.
        assert_eq!(l.torque(1.001, -10.0), 0.0);
        assert!(l.torque(-1.01, 0.0) > 0.0);
        assert_eq!(l.torque(-1.001, 10.0), 0.0);
    }

    #[test]
    fn inelastic_stop_zeroes_q2dot_and_conserves_constrained_momentum() {
        let arm = TwoLinkArm::paper();
        let l = JointLimit::new(-1.0, 1.0, StopModel::Inelastic).unwrap();
        let s = ArmState::new(Vec2::new(0.3, 1.02), Vec2::new(0.5, 2.0));
        let p = l.project(&arm, s);
        assert_eq!(p.q, Vec2::new(0.3, 1.0));
        assert_eq!(p.qdot.y, 0.0);
        // The impulse acts on joint 2 only: the joint-1 generalized momentum is unchanged.
        let m = arm.mass_matrix(p.q);
        let before = (m * s.qdot).x;
        let after = (m * p.qdot).x;
        assert!((before - after).abs() < 1e-12, "{before} vs {after}");
        // Kinetic energy is lost, not gained.
        assert!(arm.kinetic_energy(p.q, p.qdot) <= arm.kinetic_energy(p.q, s.qdot));
    }

    #[test]
    fn validation_names_the_key() {
        let e = JointLimit::new(1.0, 1.0, StopModel::Inelastic).unwrap_err();
        assert!(matches!(e, ArmError::OutOfRange { name: "q2.max", .. }));
        let e = JointLimit::new(
            0.0,
            1.0,
            StopModel::SpringDamper {
                stiffness: 0.0,
                damping: 1.0,
            },
        )
        .unwrap_err();
        assert!(matches!(
            e,
            ArmError::NotPositive {
                name: "q2.stiffness",
                ..
            }
        ));
    }
}
