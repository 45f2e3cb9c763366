//! Khatib's FIRAS artificial potential (Force Involving an Artificial Repulsion from the
//! Surface, the paper's section III-A, ref. \[2\]) with a quadratic goal well: the
//! gradient-of-a-potential baseline, eq. (16) with Khatib's `j_art`.
//!
//! # Public API
//!
//! ```text
//! pub struct KhatibGains { pub kp: [f64; 2], pub kd: [f64; 2],   // N m/rad, N m s
//!                          pub eta: f64, pub rho0: f64, pub rho_min: f64 } // N m^3, m, m
//! impl KhatibGains { pub const fn defaults() -> Self; pub fn validate(&self) -> Result<(), ArmError> }
//! impl Default for KhatibGains                                    // = defaults()
//! pub struct Repulsion { pub torque: Vec2, pub force: Vec2, pub point: Point,
//!                        pub rho: f64, pub potential: f64 }
//! pub struct Khatib                                               // Copy, 176 bytes
//! impl Khatib {
//!     pub fn new(arm: TwoLinkArm, gains: KhatibGains) -> Result<Self, ArmError>;
//!     pub fn paper() -> Self;                                     // paper arm, defaults
//!     pub fn arm(&self) -> &TwoLinkArm;
//!     pub fn gains(&self) -> &KhatibGains;
//!     pub fn force_magnitude(&self, rho: f64) -> f64;             // |F| (N)
//!     pub fn repulsive_potential(&self, rho: f64) -> f64;         // U_rep (J)
//!     pub fn goal_potential(&self, q: Vec2, goal: Vec2) -> f64;   // j_goal (J)
//!     pub fn repulsion(&self, segments: &[(Point, Point); 2], link: Link,
//!                      lp: &LinkProximity) -> Repulsion;
//! }
//! impl Controller for Khatib                                      // name() = "khatib"
//! ```
//!
//! # Law
//!
//! Potential (J), `q` in rad:
//!
//! ```text
//! j_art(q)  = j_goal(q) + sum_k U_rep(rho_k(q))
//! j_goal(q) = 1/2 (q - q_d)^T K_p (q - q_d)
//! U_rep(rho) = 1/2 eta (1/rho - 1/rho0)^2      rho_min <= rho < rho0
//!            = 0                               rho >= rho0
//!            = U_rep(rho_min) + F(rho_min) (rho_min - rho)       rho < rho_min (guard)
//! ```
//!
//! `rho_k` (m) is the signed distance between link `k`'s capsule and the nearest obstacle
//! to that link ([`Separation::signed_distance`]: the gap, or minus the penetration
//! depth). The FIRAS force on link `k` (N), along the unit vector from the obstacle
//! toward the link, `n_away = -normal` ([`Separation::normal`] points from the link to
//! the obstacle):
//!
//! ```text
//! F_k = F(rho_k) n_away,  F(rho) = -dU_rep/drho = eta (1/rho - 1/rho0) / rho^2  (rho < rho0)
//! ```
//!
//! is applied at the closest point `p_k` of the link and mapped to joint torques by the
//! Jacobian of that material point, `J_p^T F_k`
//! ([`TwoLinkArm::attached_point_jacobian`]: `tau_i = cross(p_k - J_i, F_k)` for the
//! joints `i` moving link `k`, `J_1` the base, `J_2` the elbow). The control law (16) is
//!
//! ```text
//! T = G(q) - K_p (q - q_d) + sum_k J_pk^T F_k - K_D qdot          N m
//! ```
//!
//! and `- K_p (q - q_d) + sum_k J_pk^T F_k = -grad_q j_art` wherever the closest points are
//! unique and the nearest obstacle of each link does not switch (`d rho / d q = -normal^T
//! J_p`, the envelope theorem); `tests/controllers_khatib.rs` checks it by finite
//! differences.
//!
//! # Guard, penetration, limits
//!
//! * `rho` is replaced by `max(rho, rho_min)` in the force, so the force is bounded by
//!   `F(rho_min)`; below `rho_min`, and when the capsule penetrates the obstacle
//!   (`rho < 0`), the force keeps that maximum and the potential continues linearly (its
//!   slope is exactly the maximum force), so `j_art` stays C1 and the torque stays its
//!   negative gradient. Inside an obstacle the direction is the minimum translation
//!   (pushes the link out the shortest way).
//! * The force vanishes at and beyond `rho0` and is continuous there (`F(rho0) = 0`, and
//!   `U_rep` is C1 at `rho0`).
//! * It only sees each link's *nearest* obstacle ([`crate::geometry::proximity::sense`]), not the
//!   sum over all obstacles of Khatib's formulation: when two obstacles are within `rho0`
//!   of the same link, only the nearer one repels it, and the torque jumps when the
//!   nearest obstacle switches. Both links may be repelled by the same obstacle.
//! * FIRAS has local minima (an obstacle between the arm and its goal can hold it where
//!   repulsion and attraction balance; the paper's motivation for harmonic potentials).
//!
//! Reported [`Observation`]: `e = q_d - q` (eq. 12), `d` = the clearances (m, >= 0) the
//! joints' forces came from (joint 1: the nearer of the two links, it is moved by both;
//! joint 2: link 2), `INFINITY` when not sensed; `potential = Some(j_art(q))` (J).
//!
//! Cost: `G` from the tick's shared [`crate::model::trig::Trig`] plus about 15 flops per link
//! within `rho0`, about 20 ns; no allocation, no panic; a non-finite state gives a non-finite torque.
//!
//! [`Separation::signed_distance`]: crate::geometry::separation::Separation::signed_distance
//! [`Separation::normal`]: crate::geometry::separation::Separation::normal

use crate::control::{ControlInput, ControlOutput, Controller, Observation};
use crate::error::{non_negative, positive, ArmError};
use crate::geometry::math::cross;
use serde::{Deserialize, Serialize};

use crate::geometry::proximity::LinkProximity;
use crate::model::arm::{TwoLinkArm, PAPER_KD};
use crate::model::kinematics::Link;
use crate::model::per_joint::per_joint;
use crate::model::state::{ArmState, Point, Vec2};

/// Gains of [`Khatib`] (module docs for the formulas). The `[controller]` table of
/// `kind = "khatib"` (every key optional, [`KhatibGains::defaults`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KhatibGains {
    /// Goal-well stiffness `K_p` per joint (N m/rad), finite, >= 0.
    #[serde(deserialize_with = "per_joint")]
    pub kp: [f64; 2],
    /// Damping `K_D` per joint (N m s), finite, >= 0.
    #[serde(deserialize_with = "per_joint")]
    pub kd: [f64; 2],
    /// Repulsion strength `eta` (N m^3 = J m^2), finite, >= 0.
    pub eta: f64,
    /// Influence distance `rho0` (m): no repulsion at clearance `>= rho0`. Finite,
    /// `> rho_min`.
    pub rho0: f64,
    /// Guard distance `rho_min` (m), finite, > 0: the force saturates at `F(rho_min)`.
    pub rho_min: f64,
}

impl KhatibGains {
    /// `kp = (2, 5)` N m/rad and `kd = (8, 15)` N m s (as [`crate::control::pd_gravity::PdGains`],
    /// so the baselines share one goal well), `eta = 0.002` N m^3, `rho0 = 0.25` m,
    /// `rho_min = 0.02` m.
    ///
    /// Scale: the goal well's torque is at most a few N m (2 N m/rad x 2 rad at joint 1);
    /// the repulsion `F(rho)` is 1.2 N at `rho = 0.1` m, 12.8 N at 0.05 m and saturates at
    /// `F(rho_min) = 230` N, far above the largest goal torque over a lever of about 1 m,
    /// so an obstacle in the way holds the arm off it. Its stiffness at `rho_min`,
    /// `dF/drho = eta (3 / rho^4 - 2 / (rho0 rho^3)) = 3.6e4` N/m, gives joint
    /// frequencies of about 200 rad/s on the paper's arm, `0.2` rad per 1 ms tick, well
    /// inside RK4's stability limit (about 2.8). In an open scene (nothing within `rho0`)
    /// the law is PD plus gravity.
    ///
    /// Measured (paper arm, start `(1.0, 0.3)`, goal `(-1.0, 0.3)`, RK4 at 1 kHz, 25 s,
    /// sensing range 1 m, docs/design.md section 5's scenes): open scene, Case 1b and Case 2 reach
    /// the goal within 0.003 rad without contact (Case 2: minimum clearance 0.04 m from
    /// the moving disk, which PD plus gravity hits); Case 1a stops in a FIRAS local
    /// minimum 1.37 rad short of the goal, held off the box (0.04 m), as expected of the
    /// method.
    pub const fn defaults() -> Self {
        Self {
            kp: [2.0, 5.0],
            kd: PAPER_KD,
            eta: 0.002,
            rho0: 0.25,
            rho_min: 0.02,
        }
    }

    /// Gains finite and >= 0, `rho_min > 0`, `rho0 > rho_min`. Errors name the entry:
    /// `"kp[0]"`, `"kd[1]"`, `"eta"`, `"rho_min"`, `"rho0"`.
    pub fn validate(&self) -> Result<(), ArmError> {
        const KP: [&str; 2] = ["kp[0]", "kp[1]"];
        const KD: [&str; 2] = ["kd[0]", "kd[1]"];
        for i in 0..2 {
            non_negative(KP[i], self.kp[i])?;
            non_negative(KD[i], self.kd[i])?;
        }
        non_negative("eta", self.eta)?;
        positive("rho_min", self.rho_min)?;
        positive("rho0", self.rho0)?;
        if self.rho0 <= self.rho_min {
            return Err(ArmError::OutOfRange {
                name: "rho0",
                value: self.rho0,
                expected: "> rho_min",
            });
        }
        Ok(())
    }
}

impl Default for KhatibGains {
    fn default() -> Self {
        Self::defaults()
    }
}

/// The FIRAS repulsion on one link (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Repulsion {
    /// `J_p^T F` (N m): the joint torques equivalent to the force (joint 2's entry is 0
    /// for link 1).
    pub torque: Vec2,
    /// `F` (N, base frame), from the obstacle toward the link; zero beyond `rho0`.
    pub force: Vec2,
    /// `p` (m): the point of the link's axis where it is applied (the closest point).
    pub point: Point,
    /// The signed distance `rho` (m) it was computed from (before the guard).
    pub rho: f64,
    /// `U_rep(rho)` (J).
    pub potential: f64,
}

/// FIRAS repulsion plus a quadratic goal well (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Khatib {
    arm: TwoLinkArm,
    gains: KhatibGains,
}

impl Khatib {
    /// A controller for `arm` with validated `gains`.
    pub fn new(arm: TwoLinkArm, gains: KhatibGains) -> Result<Self, ArmError> {
        gains.validate()?;
        Ok(Self { arm, gains })
    }

    /// The paper's arm with [`KhatibGains::defaults`].
    pub fn paper() -> Self {
        Self {
            arm: TwoLinkArm::paper(),
            gains: KhatibGains::defaults(),
        }
    }

    /// The arm model (gravity, geometry).
    pub fn arm(&self) -> &TwoLinkArm {
        &self.arm
    }

    /// The gains.
    pub fn gains(&self) -> &KhatibGains {
        &self.gains
    }

    /// `|F|` (N) at signed clearance `rho` (m): `eta (1/r - 1/rho0) / r^2` with
    /// `r = max(rho, rho_min)` for `rho < rho0`, else 0. Continuous, non-increasing.
    #[inline]
    pub fn force_magnitude(&self, rho: f64) -> f64 {
        let KhatibGains {
            eta, rho0, rho_min, ..
        } = self.gains;
        if rho >= rho0 {
            return 0.0;
        }
        let r = if rho > rho_min { rho } else { rho_min };
        eta * (1.0 / r - 1.0 / rho0) / (r * r)
    }

    /// `U_rep` (J) at signed clearance `rho` (m): `1/2 eta (1/rho - 1/rho0)^2` on
    /// `[rho_min, rho0)`, 0 beyond, continued linearly with slope `-F(rho_min)` below
    /// `rho_min` (and inside the obstacle). C1 everywhere; `-dU/drho` =
    /// [`Khatib::force_magnitude`].
    #[inline]
    pub fn repulsive_potential(&self, rho: f64) -> f64 {
        let KhatibGains {
            eta, rho0, rho_min, ..
        } = self.gains;
        if rho >= rho0 {
            return 0.0;
        }
        if rho >= rho_min {
            let u = 1.0 / rho - 1.0 / rho0;
            return 0.5 * eta * u * u;
        }
        let u = 1.0 / rho_min - 1.0 / rho0;
        0.5 * eta * u * u + eta * u / (rho_min * rho_min) * (rho_min - rho)
    }

    /// `j_goal = 1/2 (q - q_d)^T K_p (q - q_d)` (J) at `q` (rad).
    #[inline]
    pub fn goal_potential(&self, q: Vec2, goal: Vec2) -> f64 {
        let e = q - goal;
        0.5 * (self.gains.kp[0] * e.x * e.x + self.gains.kp[1] * e.y * e.y)
    }

    /// The repulsion on `link` from its nearest obstacle `lp`, the links being at
    /// `segments` (`[(base, elbow), (elbow, tip)]`, m; those of [`ControlInput`]).
    ///
    /// `torque = J_p^T F` evaluated as `tau_i = cross(p - J_i, F)` with the joint axes
    /// taken from `segments` (equal to [`TwoLinkArm::attached_point_jacobian`]`^T F` at the
    /// same configuration, without recomputing the kinematics).
    #[inline]
    pub fn repulsion(
        &self,
        segments: &[(Point, Point); 2],
        link: Link,
        lp: &LinkProximity,
    ) -> Repulsion {
        let s = &lp.separation;
        let rho = s.signed_distance();
        let magnitude = self.force_magnitude(rho);
        let force = -s.normal * magnitude;
        let p = s.point_on_link;
        let tau1 = cross(p - segments[0].0, force);
        let torque = match link {
            Link::First => Vec2::new(tau1, 0.0),
            Link::Second => Vec2::new(tau1, cross(p - segments[1].0, force)),
        };
        Repulsion {
            torque,
            force,
            point: p,
            rho,
            potential: self.repulsive_potential(rho),
        }
    }
}

impl Controller for Khatib {
    /// Memoryless: the law is a function of this tick's input only.
    type State = ();

    /// `T = G(q) - K_p (q - q_d) + sum_k J_pk^T F_k - K_D qdot` (N m), module docs.
    #[inline]
    fn torque(&self, _memory: &mut (), input: &ControlInput<'_>) -> ControlOutput {
        let ArmState { q, qdot } = input.state;
        let e = input.goal - q;
        let [kp1, kp2] = self.gains.kp;
        let [kd1, kd2] = self.gains.kd;
        let mut tau = self.arm.gravity_at(&input.trig)
            + Vec2::new(kp1 * e.x - kd1 * qdot.x, kp2 * e.y - kd2 * qdot.y);
        let mut potential = self.goal_potential(q, input.goal);
        let mut clearance = [f64::INFINITY; 2];
        for (link, lp) in Link::ALL.iter().zip(input.proximity.links.iter()) {
            if let Some(lp) = lp {
                let r = self.repulsion(&input.segments, *link, lp);
                tau += r.torque;
                potential += r.potential;
                let d = lp.separation.distance;
                if d < clearance[0] {
                    clearance[0] = d;
                }
                if *link == Link::Second {
                    clearance[1] = d;
                }
            }
        }
        ControlOutput {
            tau,
            observation: Observation {
                e,
                d: clearance,
                potential: Some(potential),
            },
        }
    }

    fn name(&self) -> &'static str {
        "khatib"
    }
}
