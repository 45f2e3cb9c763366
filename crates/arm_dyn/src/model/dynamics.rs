//! Rigid-body dynamics of the two-link arm: the paper's eq. (1)-(3) without the static
//! friction and disturbance terms,
//!
//! ```text
//! tau = M(q) qddot + C(q, qdot) qdot + G(q) + F_d qdot            (eq. 2, 3)
//! ```
//!
//! with `M, C, G` of section V in the general form of [`crate::model::arm`]:
//!
//! ```text
//! M(q)       = [ a1 + 2 a2 c2    a3 + a2 c2 ]          c2 = cos q2, s2 = sin q2
//!              [ a3 + a2 c2      a4         ]
//! C(q, qdot) = a2 s2 [ -q2dot   -(q1dot + q2dot) ]
//!                    [  q1dot    0               ]
//! G(q)       = g [ b1 sin q1 + b2 sin(q1 + q2) ;  b2 sin(q1 + q2) ]
//! ```
//!
//! Units: `q` rad, `qdot` rad/s, `qddot` rad/s^2, `tau` N m (joint 1 acts between base and
//! link 1, joint 2 between link 1 and link 2; positive torque accelerates the joint
//! counter-clockwise), energies J. Angles from the downward vertical (docs/design.md section 1).
//!
//! Properties (tested in `tests/dynamics_laws.rs`): `M` is symmetric positive definite for
//! every `q2`; `Mdot - 2C` is skew-symmetric (`C` from the Christoffel symbols of `M`);
//! `G = dP/dq`; hence along solutions `dE/dt = qdot^T (tau - F_d qdot)`, so without torque
//! the energy is conserved (`F_d = 0`) or decreases (`F_d > 0`).
//!
//! Everything here is allocation-free, branch-free (except [`TwoLinkArm::saturate`]) and
//! `#[inline]`; trigonometric functions are evaluated once per call: `sin_cos(q1)` and
//! `sin_cos(q2)`, with `sin(q1 + q2)`, `cos(q1 + q2)` by the addition formulas.

use crate::elementary::{cos, sin};
use crate::geometry::math::clamp_checked_bounds;
use crate::model::arm::{Coefficients, TwoLinkArm};
use crate::model::state::{Mat2, Vec2};
use crate::model::trig::Trig;

impl TwoLinkArm {
    /// `M11, M12, M22` at `cos q2 = c2`.
    #[inline(always)]
    fn mass_entries(&self, c2: f64) -> (f64, f64, f64) {
        let Coefficients { a1, a2, a3, a4, .. } = self.c;
        (a1 + 2.0 * a2 * c2, a3 + a2 * c2, a4)
    }

    /// The inertia (mass) matrix `M(q)` (kg m^2), section V / eq. (1):
    /// `[[a1 + 2 a2 cos q2, a3 + a2 cos q2], [a3 + a2 cos q2, a4]]`.
    /// Depends on `q2 = q.y` only; symmetric positive definite for every `q` (checked at
    /// construction). Cost: one `cos`.
    #[inline]
    pub fn mass_matrix(&self, q: Vec2) -> Mat2 {
        let (m11, m12, m22) = self.mass_entries(cos(q.y));
        Mat2::new(m11, m12, m12, m22)
    }

    /// `M(q)^-1` in closed form, `[[M22, -M12], [-M12, M11]] / det M` (1 / (kg m^2)).
    /// Cost: one `cos`, one division.
    #[inline]
    pub fn inverse_mass_matrix(&self, q: Vec2) -> Mat2 {
        self.inverse_mass_matrix_from_cos(cos(q.y))
    }

    /// [`TwoLinkArm::inverse_mass_matrix`] from precomputed sines and cosines of `q`
    /// (`trig.c2` for `cos q2`). Cost: one division, no trigonometry.
    #[inline]
    pub fn inverse_mass_matrix_at(&self, trig: &Trig) -> Mat2 {
        self.inverse_mass_matrix_from_cos(trig.c2)
    }

    #[inline(always)]
    fn inverse_mass_matrix_from_cos(&self, c2: f64) -> Mat2 {
        let (m11, m12, m22) = self.mass_entries(c2);
        let inv_det = 1.0 / (m11 * m22 - m12 * m12);
        Mat2::new(m22 * inv_det, -m12 * inv_det, -m12 * inv_det, m11 * inv_det)
    }

    /// The time derivative `Mdot = (dM/dq2) q2dot = -a2 sin q2 q2dot [[2, 1], [1, 0]]`
    /// (kg m^2 / s) along a motion with velocity `qdot`.
    #[inline]
    pub fn mass_matrix_derivative(&self, q: Vec2, qdot: Vec2) -> Mat2 {
        let k = -self.c.a2 * sin(q.y) * qdot.y;
        Mat2::new(2.0 * k, k, k, 0.0)
    }

    /// The Coriolis/centrifugal matrix from the Christoffel symbols of `M` (section V),
    /// `C = a2 sin q2 [[-q2dot, -(q1dot + q2dot)], [q1dot, 0]]` (kg m^2 / s), so that
    /// `Mdot - 2C` is skew-symmetric. Cost: one `sin`.
    #[inline]
    pub fn coriolis_matrix(&self, q: Vec2, qdot: Vec2) -> Mat2 {
        let h = self.c.a2 * sin(q.y);
        Mat2::new(-h * qdot.y, -h * (qdot.x + qdot.y), h * qdot.x, 0.0)
    }

    /// The Coriolis/centrifugal torque `C(q, qdot) qdot =
    /// a2 sin q2 [-(2 q1dot + q2dot) q2dot; q1dot^2]` (N m). Cost: one `sin`.
    #[inline]
    pub fn coriolis_torque(&self, q: Vec2, qdot: Vec2) -> Vec2 {
        let h = self.c.a2 * sin(q.y);
        Vec2::new(-h * (2.0 * qdot.x + qdot.y) * qdot.y, h * qdot.x * qdot.x)
    }

    /// The gravity torque `G(q) = g [b1 sin q1 + b2 sin(q1 + q2); b2 sin(q1 + q2)]` (N m),
    /// section V: the torque the motors must supply to hold the arm still at `q`
    /// (gravity acts along -y; `G = 0` hanging straight down, `q = 0`). `G = dP/dq` with
    /// `P` = [`TwoLinkArm::potential_energy`]. Cost: two `sin_cos`.
    #[inline]
    pub fn gravity(&self, q: Vec2) -> Vec2 {
        self.gravity_at(&Trig::new(q))
    }

    /// [`TwoLinkArm::gravity`] from precomputed sines and cosines of `q` (bit-identical
    /// to `gravity(q)` for `trig = Trig::new(q)`). Cost: four multiplications and an
    /// addition, no trigonometry.
    #[inline]
    pub fn gravity_at(&self, trig: &Trig) -> Vec2 {
        let g2 = self.gravity * self.c.b2 * trig.s12;
        Vec2::new(self.gravity * self.c.b1 * trig.s1 + g2, g2)
    }

    /// The viscous friction torque `F_d qdot = [f1 q1dot; f2 q2dot]` (N m), eq. (2).
    #[inline]
    pub fn friction(&self, qdot: Vec2) -> Vec2 {
        Vec2::new(self.friction[0] * qdot.x, self.friction[1] * qdot.y)
    }

    /// Inverse dynamics, eq. (2): the joint torque
    /// `tau = M(q) qddot + C(q, qdot) qdot + G(q) + F_d qdot` (N m) that produces the
    /// acceleration `qddot` (rad/s^2) at state `(q, qdot)`. Cost: two `sin_cos`.
    #[inline]
    pub fn inverse_dynamics(&self, q: Vec2, qdot: Vec2, qddot: Vec2) -> Vec2 {
        let t = Trig::new(q);
        let (m11, m12, m22) = self.mass_entries(t.c2);
        let (w1, w2) = (qdot.x, qdot.y);
        let h = self.c.a2 * t.s2;
        let g2 = self.gravity * self.c.b2 * t.s12;
        let g1 = self.gravity * self.c.b1 * t.s1 + g2;
        Vec2::new(
            m11 * qddot.x + m12 * qddot.y - h * (2.0 * w1 + w2) * w2 + g1 + self.friction[0] * w1,
            m12 * qddot.x + m22 * qddot.y + h * w1 * w1 + g2 + self.friction[1] * w2,
        )
    }

    /// Forward dynamics: the joint acceleration (rad/s^2)
    /// `qddot = M(q)^-1 (tau - C(q, qdot) qdot - G(q) - F_d qdot)` under the torque `tau`
    /// (N m), eq. (2) solved for `qddot`.
    ///
    /// Closed-form 2x2 solve (Cramer's rule, one division); `det M > 0` is guaranteed by
    /// the constructors, so the result is finite for finite input. `tau` is applied as given:
    /// call [`TwoLinkArm::saturate`] first to honour torque limits. Cost: two `sin_cos`, one
    /// division, ~25 flops, no allocation.
    #[inline]
    pub fn forward_dynamics(&self, q: Vec2, qdot: Vec2, tau: Vec2) -> Vec2 {
        self.forward_dynamics_at(&Trig::new(q), qdot, tau)
    }

    /// [`TwoLinkArm::forward_dynamics`] from precomputed sines and cosines of `q`
    /// (bit-identical to `forward_dynamics(q, ..)` for `trig = Trig::new(q)`). Cost: one
    /// division, ~25 flops, no trigonometry.
    #[inline]
    pub fn forward_dynamics_at(&self, t: &Trig, qdot: Vec2, tau: Vec2) -> Vec2 {
        let (m11, m12, m22) = self.mass_entries(t.c2);
        let (w1, w2) = (qdot.x, qdot.y);
        let h = self.c.a2 * t.s2;
        let g2 = self.gravity * self.c.b2 * t.s12;
        let g1 = self.gravity * self.c.b1 * t.s1 + g2;
        // r = tau - C qdot - G - F_d qdot
        let r1 = tau.x + h * (2.0 * w1 + w2) * w2 - g1 - self.friction[0] * w1;
        let r2 = tau.y - h * w1 * w1 - g2 - self.friction[1] * w2;
        let inv_det = 1.0 / (m11 * m22 - m12 * m12);
        Vec2::new(
            (m22 * r1 - m12 * r2) * inv_det,
            (m11 * r2 - m12 * r1) * inv_det,
        )
    }

    /// Kinetic energy `K = 1/2 qdot^T M(q) qdot` (J). Cost: one `cos`.
    #[inline]
    pub fn kinetic_energy(&self, q: Vec2, qdot: Vec2) -> f64 {
        let (m11, m12, m22) = self.mass_entries(cos(q.y));
        let (w1, w2) = (qdot.x, qdot.y);
        0.5 * (m11 * w1 * w1 + 2.0 * m12 * w1 * w2 + m22 * w2 * w2)
    }

    /// Potential energy `P = g (b1 (1 - cos q1) + b2 (1 - cos(q1 + q2)))` (J), zero at the
    /// hanging-down rest `q = 0`, so that `G(q) = dP/dq`. Evaluated as
    /// `2 g (b1 sin^2(q1/2) + b2 sin^2((q1+q2)/2))` to avoid cancellation near `q = 0`.
    #[inline]
    pub fn potential_energy(&self, q: Vec2) -> f64 {
        let h1 = sin(0.5 * q.x);
        let h12 = sin(0.5 * (q.x + q.y));
        2.0 * self.gravity * (self.c.b1 * h1 * h1 + self.c.b2 * h12 * h12)
    }

    /// Total mechanical energy `E = K + P` (J).
    #[inline]
    pub fn total_energy(&self, q: Vec2, qdot: Vec2) -> f64 {
        self.kinetic_energy(q, qdot) + self.potential_energy(q)
    }

    /// The power balance along solutions of eq. (2): `dE/dt = qdot^T (tau - F_d qdot)` (W),
    /// which follows from the skew-symmetry of `Mdot - 2C` and `G = dP/dq`.
    #[inline]
    pub fn energy_rate(&self, qdot: Vec2, tau: Vec2) -> f64 {
        qdot.dot(&(tau - self.friction(qdot)))
    }

    /// `tau` clamped component-wise to the torque limits, `tau_i` in
    /// `[-limit_i, limit_i]` (N m); `tau` unchanged when the arm has no limits. NaN stays NaN.
    #[inline]
    pub fn saturate(&self, tau: Vec2) -> Vec2 {
        match self.torque_limits {
            None => tau,
            Some([l1, l2]) => Vec2::new(
                clamp_checked_bounds(tau.x, -l1, l1),
                clamp_checked_bounds(tau.y, -l2, l2),
            ),
        }
    }

    /// True when `tau` is within the torque limits (always, when there are none).
    #[inline]
    pub fn within_torque_limits(&self, tau: Vec2) -> bool {
        match self.torque_limits {
            None => true,
            Some([l1, l2]) => tau.x.abs() <= l1 && tau.y.abs() <= l2,
        }
    }
}
