//! PD plus gravity, the paper's eq. (14): the classical baseline.
//!
//! # Public API
//!
//! ```text
//! pub struct PdGains { pub kp: [f64; 2], pub kd: [f64; 2] }     // N m/rad, N m s
//! impl PdGains   { pub const fn paper_defaults() -> Self; pub fn validate(&self) -> Result<(), ArmError> }
//! impl Default for PdGains                                      // = paper_defaults()
//! pub struct PdGravity                                          // Copy, 152 bytes
//! impl PdGravity {
//!     pub fn new(arm: TwoLinkArm, gains: PdGains) -> Result<Self, ArmError>;
//!     pub fn paper() -> Self;                                   // paper arm, default gains
//!     pub fn arm(&self) -> &TwoLinkArm;
//!     pub fn gains(&self) -> &PdGains;
//!     pub fn goal_potential(&self, q: Vec2, goal: Vec2) -> f64; // 1/2 e^T Kp e, J
//! }
//! impl Controller for PdGravity                                 // name() = "pd_gravity"
//! ```
//!
//! # Law
//!
//! With the tracking error `e = q_d - q` (eq. 12, rad) and `edot = -qdot` (eq. 13):
//!
//! ```text
//! T = G(q) + K_p e + K_D edot = G(q) + K_p (q_d - q) - K_D qdot          (14)   N m
//! ```
//!
//! `K_p = diag(kp)`, `K_D = diag(kd)`. Obstacles are ignored: this is the baseline that
//! goes straight for the goal (and collides in docs/design.md section 5, Case 2). With
//! `K_p, K_D > 0` the goal is globally asymptotically stable (Appendix B); the
//! constructor accepts zero gains too (gravity compensation only, or no damping) for
//! experiments, and then nothing is promised.
//!
//! Reported [`Observation`]: `e = q_d - q`, `d = [INFINITY; 2]` (no sensing used),
//! `potential = Some(1/2 e^T K_p e)` (J), the well whose negative gradient is `K_p e`
//! (with the kinetic energy, the Lyapunov function of Appendix B).
//!
//! Cost: `G` from the tick's shared [`crate::model::trig::Trig`] plus a dozen flops, a few ns;
//! no allocation, no panic. A non-finite state or goal gives a non-finite torque (IEEE
//! propagation through `G` and the products), which the simulator reports as divergence.

use serde::{Deserialize, Serialize};

use crate::control::{ControlInput, ControlOutput, Controller, Observation};
use crate::error::{non_negative, ArmError};
use crate::model::arm::{TwoLinkArm, PAPER_KD};
use crate::model::per_joint::per_joint;
use crate::model::state::{ArmState, Vec2};

/// Gains of [`PdGravity`]: `K_p = diag(kp)` (N m/rad), `K_D = diag(kd)` (N m s). The
/// `[controller]` table of `kind = "pd_gravity"` (every key optional,
/// [`PdGains::paper_defaults`]; a gain is `[joint 1, joint 2]` or one number for both).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PdGains {
    /// Proportional gain per joint (N m/rad), finite, >= 0.
    #[serde(deserialize_with = "per_joint")]
    pub kp: [f64; 2],
    /// Damping gain per joint (N m s), finite, >= 0.
    #[serde(deserialize_with = "per_joint")]
    pub kd: [f64; 2],
}

impl PdGains {
    /// `kp = (2, 5)` N m/rad, `kd = K_D = (8, 15)` N m s (the paper's, section V).
    ///
    /// The paper gives no `K_p`. These match the small-error stiffness of the fuzzy
    /// preset, `K_i * 0.1 / (E_i / 2) = (2.0, 4.67)` N m/rad (Table 2's Z-SP slope,
    /// docs/design.md section 3), so the two are compared at equal stiffness near the goal and at
    /// a similar far-field torque (`2 N m/rad x 2 rad = 4 N m` against the fuzzy joint 1's
    /// `0.3 x 15 = 4.5 N m`). Joint 1 (inertia `M11 ~ 11.7 kg m^2` at `q2 = 0.3`) is then
    /// damped at `zeta = 8 / (2 sqrt(2 x 11.7)) = 0.83`, joint 2 (`M22 = 1.12`) is
    /// overdamped (time constant `K_D2 / K_p2 = 3 s`); both settle in about 10 s.
    pub const fn paper_defaults() -> Self {
        Self {
            kp: [2.0, 5.0],
            kd: PAPER_KD,
        }
    }

    /// Every gain finite and >= 0. Errors name the entry: `"kp[0]"`, `"kd[1]"`, ...
    pub fn validate(&self) -> Result<(), ArmError> {
        const KP: [&str; 2] = ["kp[0]", "kp[1]"];
        const KD: [&str; 2] = ["kd[0]", "kd[1]"];
        for i in 0..2 {
            non_negative(KP[i], self.kp[i])?;
            non_negative(KD[i], self.kd[i])?;
        }
        Ok(())
    }
}

impl Default for PdGains {
    fn default() -> Self {
        Self::paper_defaults()
    }
}

/// PD plus gravity, eq. (14) (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdGravity {
    arm: TwoLinkArm,
    gains: PdGains,
}

impl PdGravity {
    /// A controller for `arm` (its `G` is compensated) with validated `gains`.
    pub fn new(arm: TwoLinkArm, gains: PdGains) -> Result<Self, ArmError> {
        gains.validate()?;
        Ok(Self { arm, gains })
    }

    /// The paper's arm with [`PdGains::paper_defaults`].
    pub fn paper() -> Self {
        Self {
            arm: TwoLinkArm::paper(),
            gains: PdGains::paper_defaults(),
        }
    }

    /// The arm model whose gravity torque is compensated.
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// The gains.
    pub fn gains(&self) -> &PdGains {
        &self.gains
    }

    /// The goal well `1/2 (q_d - q)^T K_p (q_d - q)` (J) at `q` (rad).
    #[inline]
    pub fn goal_potential(&self, q: Vec2, goal: Vec2) -> f64 {
        let e = goal - q;
        0.5 * (self.gains.kp[0] * e.x * e.x + self.gains.kp[1] * e.y * e.y)
    }
}

impl Controller for PdGravity {
    /// Memoryless: the law is a function of this tick's input only.
    type State = ();

    /// Eq. (14): `T = G(q) + K_p (q_d - q) - K_D qdot` (N m).
    #[inline]
    fn torque(&self, _memory: &mut (), input: &ControlInput<'_>) -> ControlOutput {
        let ArmState { q, qdot } = input.state;
        let e = input.goal - q;
        let [kp1, kp2] = self.gains.kp;
        let [kd1, kd2] = self.gains.kd;
        let tau = self.arm.gravity_at(&input.trig)
            + Vec2::new(kp1 * e.x - kd1 * qdot.x, kp2 * e.y - kd2 * qdot.y);
        ControlOutput {
            tau,
            observation: Observation {
                potential: Some(self.goal_potential(q, input.goal)),
                ..Observation::unsensed(e)
            },
        }
    }

    fn name(&self) -> &'static str {
        "pd_gravity"
    }
}
