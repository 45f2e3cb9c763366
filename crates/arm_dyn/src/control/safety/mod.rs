//! A safety filter around any controller: an exponential control barrier function (CBF)
//! per sensed link-obstacle clearance, and optionally on joint 2's range, enforced each
//! tick as the smallest change of the nominal torque within the torque limits.
//!
//! # Barriers (per tick, from this tick's sensing and the filter's own history)
//!
//! For link `i` with a sensed nearest obstacle: `p` its closest point on the link's axis,
//! `n` the unit normal from the link toward the obstacle, `s_i` the capsule's signed
//! clearance (m, [`crate::geometry::separation::Separation::signed_distance`]):
//!
//! ```text
//! h_i   = s_i - margin                                          barrier (m)
//! g_i   = J_p(q)^T n,  g_ik = cross(p - joint_k, n)             (m per rad; 0 for k = 2 on link 1)
//! h_i'  = -r_i       (closing speed r_i of the sensed history, crate::control::clearance_rate;
//!                     -g_i . qdot, i.e. obstacle at rest, until that history exists)
//! h_i'' = -g_i . qddot - n . a_drift,   qddot = M^-1 tau + qddot_0,   qddot_0 = M^-1 (-C qdot - G - F qdot)
//! a_drift = qdot_1 rot90(p') [+ qdot_2 rot90(p' - e')]          centripetal part of p'' (m/s^2)
//! ```
//!
//! (`p' = J_p qdot`, `e'` the elbow's velocity, `rot90(x, y) = (-y, x)`; the rotation of `n`
//! and the obstacle's acceleration are neglected, the obstacle's velocity enters only
//! through the sensed `h'`.) The exponential CBF condition of relative degree two,
//!
//! ```text
//! h'' + k1 h' + k0 h >= 0        (k0 1/s^2, k1 1/s; poles of s^2 + k1 s + k0 in the left half-plane)
//! ```
//!
//! is linear in the torque: `a_i . tau >= c_i` with `a_i = -M^-1 g_i` and
//! `c_i = g_i . qddot_0 + n . a_drift - k1 h_i' - k0 h_i` (m/s^2). With `joint_range` and a
//! q2 range `[lo, hi]`, the bound q2 is nearer to adds the exact barrier
//! `h_q = hi - margin_q - q2` (or `q2 - lo - margin_q`), rad, `h_q' = -/+ qdot_2`,
//! `h_q'' = -/+ qddot_2`: the arm never drives itself into its stop (nor folds link 2 onto
//! link 1, which lies beyond it).
//!
//! # The per-tick problem
//!
//! `min |tau - tau_nom|^2` subject to the rows above and the arm's torque limits
//! ([`projection::project`]: exact, at most 29 candidate points, no heap). When the rows
//! cannot all hold within the limits the filter returns the torque that minimises the
//! worst shortfall and reports the tick infeasible.
//!
//! # Settings ([`SafetyConfig`], the `[safety]` table of a scenario)
//!
//! `enabled`, `k0`, `k1`, `margin` (m), `joint_range` (bool), `joint_margin` (rad),
//! `rate_smoothing` (s, `T_r` of the closing-speed estimate). Defaults: `k1 = 12` 1/s,
//! `k0 = 36` 1/s^2 (a double pole at -6 1/s: an approach at 0.4 m/s is answered from about
//! 0.13 m on), `margin = 0.02` m, `joint_range = true`, `joint_margin = 0.05` rad,
//! `rate_smoothing = 0`. The q2 range is the scenario's `[limits.q2]`, or
//! [`DEFAULT_Q2_RANGE`] without one (inside the geometric fold of link 2 onto link 1,
//! about 2.8 rad for the paper's arm).
//!
//! Cost: one `M^-1`, one forward dynamics at zero torque, two rows; when the nominal torque
//! already satisfies every row (most ticks) the projection ends after one check.

pub mod projection;

/// The q2 range (rad) of the joint barrier when a scenario has no `[limits.q2]`: the
/// suite's realistic elbow range, below the angle (about 2.8 rad for the paper's arm) where
/// link 2's capsule meets link 1's.
pub const DEFAULT_Q2_RANGE: [f64; 2] = [-2.6, 2.6];

use serde::{Deserialize, Serialize};

use crate::control::clearance_rate::ClearanceRates;
use crate::control::ControlInput;
use crate::error::{finite, non_negative, ArmError};
use crate::geometry::math::cross;
use crate::model::arm::TwoLinkArm;
use crate::model::state::Vec2;
pub use projection::{project, HalfPlane, Projection, MAX_BARRIERS};

/// The `[safety]` table (module docs). Every key optional.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SafetyConfig {
    /// Whether the filter runs (`true`; `false` switches off one implied by a preset).
    pub enabled: bool,
    /// `k0` (1/s^2) of `h'' + k1 h' + k0 h >= 0`. Finite, >= 0.
    pub k0: f64,
    /// `k1` (1/s). Finite, >= 0.
    pub k1: f64,
    /// `margin` (m): the clearance kept, `h = s - margin`. Finite, >= 0.
    pub margin: f64,
    /// Whether joint 2's range (the scenario's `[limits.q2]`) is a barrier too.
    pub joint_range: bool,
    /// `joint_margin` (rad) kept from each q2 bound. Finite, >= 0.
    pub joint_margin: f64,
    /// `rate_smoothing` (s): the smoothing time `T_r` of the sensed closing speed. Finite, >= 0.
    pub rate_smoothing: f64,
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
        Ok(())
    }
}

/// The filter's memory of one run: the sensed clearances of its previous tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SafetyState {
    /// Closing speed per link (the `h'` estimate).
    pub rates: ClearanceRates,
}

/// What the filter did in one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyReport {
    /// The torque was changed.
    pub active: bool,
    /// The rows could not all hold within the torque limits.
    pub infeasible: bool,
    /// Smallest link-obstacle barrier value `h_i` (m) this tick; `INFINITY` when nothing
    /// is sensed.
    pub barrier_min: f64,
}

/// The filter: settings, the arm model (M, C, G, friction, torque limits) and joint 2's
/// range, all fixed; per-run memory in [`SafetyState`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyFilter {
    arm: TwoLinkArm,
    config: SafetyConfig,
    q2_range: Option<[f64; 2]>,
}

impl SafetyFilter {
    /// A filter for `arm` with validated `config`; `q2_range` (rad, `[lo, hi]`) is the
    /// joint's range, used when `config.joint_range`.
    pub fn new(
        arm: TwoLinkArm,
        config: SafetyConfig,
        q2_range: Option<[f64; 2]>,
    ) -> Result<Self, ArmError> {
        config.validate()?;
        if let Some([lo, hi]) = q2_range {
            finite("q2.min", lo)?;
            finite("q2.max", hi)?;
        }
        Ok(Self {
            arm,
            config,
            q2_range,
        })
    }

    /// The settings.
    pub fn config(&self) -> &SafetyConfig {
        &self.config
    }

    /// The barrier rows `a . tau >= c` of this tick (module docs) and the smallest
    /// link-obstacle barrier value (m); updates the closing-speed memory.
    pub fn barriers(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
    ) -> ([HalfPlane; MAX_BARRIERS], usize, f64) {
        let cfg = &self.config;
        let rates = state
            .rates
            .update(input.t, input.proximity, cfg.rate_smoothing);
        let (q, qdot) = (input.state.q, input.state.qdot);
        let minv = self.arm.inverse_mass_matrix(q);
        let qddot0 = self.arm.forward_dynamics(q, qdot, Vec2::zeros());
        let (base, elbow) = input.segments[0];
        let elbow_vel = Vec2::new(-(elbow - base).y, (elbow - base).x) * qdot.x;
        let mut rows = [HalfPlane {
            a: [0.0; 2],
            c: 0.0,
        }; MAX_BARRIERS];
        let mut n_rows = 0;
        let mut barrier_min = f64::INFINITY;
        for (i, link) in input.proximity.links.iter().enumerate() {
            let Some(link) = link else { continue };
            let sep = &link.separation;
            let (p, n) = (sep.point_on_link, sep.normal);
            let h = sep.signed_distance() - cfg.margin;
            barrier_min = barrier_min.min(h);
            let r1 = p - base;
            let g = if i == 0 {
                Vec2::new(cross(r1, n), 0.0)
            } else {
                Vec2::new(cross(r1, n), cross(p - elbow, n))
            };
            let rot = |v: Vec2| Vec2::new(-v.y, v.x);
            let p_vel = rot(r1) * qdot.x
                + if i == 0 {
                    Vec2::zeros()
                } else {
                    rot(p - elbow) * qdot.y
                };
            let drift = rot(p_vel) * qdot.x
                + if i == 0 {
                    Vec2::zeros()
                } else {
                    rot(p_vel - elbow_vel) * qdot.y
                };
            let h_dot = if state.rates.is_valid(i) {
                -rates[i]
            } else {
                -g.dot(&qdot)
            };
            let a = -(minv * g);
            let c = g.dot(&qddot0) + n.dot(&drift) - cfg.k1 * h_dot - cfg.k0 * h;
            rows[n_rows] = HalfPlane { a: [a.x, a.y], c };
            n_rows += 1;
        }
        if let (true, Some([lo, hi])) = (cfg.joint_range, self.q2_range) {
            // The bound q2 is nearer to; s = +1 for the upper one (h = hi - m - q2).
            let s = if q.y >= 0.5 * (lo + hi) { 1.0 } else { -1.0 };
            let h = if s > 0.0 { hi - q.y } else { q.y - lo } - cfg.joint_margin;
            let h_dot = -s * qdot.y;
            let row2 = Vec2::new(minv[(1, 0)], minv[(1, 1)]);
            let a = -row2 * s;
            let c = s * qddot0.y - cfg.k1 * h_dot - cfg.k0 * h;
            rows[n_rows] = HalfPlane { a: [a.x, a.y], c };
            n_rows += 1;
        }
        (rows, n_rows, barrier_min)
    }

    /// The filtered torque (N m) for the nominal `tau` of this tick, and what the filter
    /// did. Never allocates; NaN in gives NaN out (reported infeasible).
    pub fn filter(
        &self,
        state: &mut SafetyState,
        input: &ControlInput<'_>,
        tau: Vec2,
    ) -> (Vec2, SafetyReport) {
        let (rows, n, barrier_min) = self.barriers(state, input);
        let (lo, hi) = match self.arm.torque_limits() {
            Some([l1, l2]) => ([-l1, -l2], [l1, l2]),
            None => ([f64::NEG_INFINITY; 2], [f64::INFINITY; 2]),
        };
        // Saturation alone is not the filter's doing (the simulator saturates anyway).
        let tau = self.arm.saturate(tau);
        let nominal = [tau.x, tau.y];
        let out = project(&rows[..n], nominal, lo, hi);
        let filtered = Vec2::new(out.tau[0], out.tau[1]);
        (
            filtered,
            SafetyReport {
                active: out.tau != nominal,
                infeasible: !out.feasible,
                barrier_min,
            },
        )
    }
}
