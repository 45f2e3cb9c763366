//! The parameters of the two-link arm: dynamic coefficients, link geometry, friction,
//! gravity and optional torque limits.
//!
//! # Model
//!
//! Every rigid (or rigid-plus-geared-rotor) planar two-link arm in a vertical plane, with
//! the joint angles of docs/design.md section 1 (measured from the downward vertical, positive
//! counter-clockwise, `q2` relative to link 1), has the dynamics of the paper's eq. (2)
//!
//! ```text
//! tau = M(q) qddot + C(q, qdot) qdot + G(q) + F_d qdot
//! ```
//!
//! with six coefficients `a1..a4`, `b1, b2` (see [`Coefficients`]):
//!
//! ```text
//! M(q)       = [ a1 + 2 a2 cos q2    a3 + a2 cos q2 ]                      kg m^2
//!              [ a3 + a2 cos q2      a4             ]
//! C(q, qdot) = a2 sin q2 [ -q2dot   -(q1dot + q2dot) ]                     kg m^2 / s
//!                        [  q1dot    0               ]
//! G(q)       = g [ b1 sin q1 + b2 sin(q1 + q2) ]                           N m
//!                [ b2 sin(q1 + q2)             ]
//! F_d        = diag(f1, f2)                                                N m s
//! ```
//!
//! `C` is built from the Christoffel symbols of `M`, so `Mdot - 2C` is skew-symmetric, and
//! `G = dP/dq` for the potential energy `P = g (b1 (1 - cos q1) + b2 (1 - cos(q1 + q2)))`
//! (zero when the arm hangs straight down). The paper's section V arm is
//! `a1 = 9.77, a2 = 1.01, a3 = 1.26, a4 = 1.12, b1 = 8.1, b2 = 1.13` ([`TwoLinkArm::paper`]).
//!
//! `a3` and `a4` are kept separate on purpose: a rigid arm without rotor inertia has
//! `a3 = a4`, the paper's arm has `a3 = 1.26 > a4 = 1.12` (docs/design.md section 2). With the
//! rotor inertias on the diagonal ([`PhysicalParams`]) a physical arm has `a3 <= a4`, so
//! the closest one matches `a1, a2, a4, b1, b2` (hence `C`, `G`, `M11`, `M22` exactly) and
//! has `M12` lower than the paper's by `a3 - a4 = 0.14` kg m^2 (tested in
//! `tests/dynamics_laws.rs`). A rotor's gyroscopic coupling does not close the gap for a
//! reduction gear either: rotor 2 carried by link 1 with ratio `n` and inertia `J` adds
//! `n J` to `M12` but `n^2 J` to `M22`.
//!
//! # Geometry
//!
//! The link lengths `l1, l2` (m) and the capsule radius (m) are used by the kinematics and
//! the collision geometry only; the dynamics use the coefficients alone. For the paper
//! preset `l1 = a2 / b2 = 1.01 / 1.13` follows from the coefficients (`a2 = m2 l1 lc2`,
//! `b2 = m2 lc2`), `l2` is free (default 0.9 m).
//!
//! A [`TwoLinkArm`] is `Copy`, 14 `f64` plus a flag, and never allocates. Every constructor
//! and setter validates its input and reports the offending parameter by name.

use crate::error::{finite, non_negative, positive, ArmError};
use serde::{Deserialize, Serialize};

/// The paper's damping gain `K_D = diag(8, 15)` (N m s), section V. It belongs to the
/// controllers (eq. 14, 16, 17); it lives here next to the paper's arm so the presets can
/// take both from one place.
pub const PAPER_KD: [f64; 2] = [8.0, 15.0];

/// The gravitational acceleration the paper uses, `g = 9.81` m/s^2 (section V).
pub const PAPER_GRAVITY: f64 = 9.81;

/// Length of link 1 of the paper's arm, `l1 = a2 / b2 = 1.01 / 1.13 = 0.8938` m (docs/design.md
/// section 2: `m2 l1 lc2 = 1.01` and `m2 lc2 = 1.13`).
pub const PAPER_L1: f64 = 1.01 / 1.13;

/// Length of link 2 of the paper's arm, 0.9 m (the paper gives none; docs/design.md section 2).
pub const PAPER_L2: f64 = 0.9;

/// Default capsule radius of both links, 0.05 m (docs/design.md section 2).
pub const DEFAULT_RADIUS: f64 = 0.05;

/// The six dynamic coefficients of the two-link arm (see the [module docs](self)).
///
/// Units: `a1..a4` in kg m^2, `b1, b2` in kg m (they multiply `g` to give N m).
/// For a rigid arm built by [`TwoLinkArm::from_physical`]:
///
/// ```text
/// a1 = I1 + m1 lc1^2 + I2 + m2 (l1^2 + lc2^2) + Ir1
/// a2 = m2 l1 lc2
/// a3 = I2 + m2 lc2^2
/// a4 = I2 + m2 lc2^2 + Ir2
/// b1 = m1 lc1 + m2 l1
/// b2 = m2 lc2
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// Constant part of `M11` (kg m^2).
    pub a1: f64,
    /// Coupling coefficient: `M11 = a1 + 2 a2 cos q2`, `M12 = a3 + a2 cos q2`, and the
    /// Coriolis/centrifugal factor `a2 sin q2` (kg m^2).
    pub a2: f64,
    /// Constant part of `M12 = M21` (kg m^2).
    pub a3: f64,
    /// `M22` (kg m^2), constant.
    pub a4: f64,
    /// Gravity coefficient of link 1 about joint 1 (kg m): `G1 = g (b1 sin q1 + b2 sin(q1+q2))`.
    pub b1: f64,
    /// Gravity coefficient of link 2 about joint 2 (kg m): `G2 = g b2 sin(q1 + q2)`.
    pub b2: f64,
}

impl Coefficients {
    /// The paper's section V coefficients: `a1 = 9.77, a2 = 1.01, a3 = 1.26, a4 = 1.12,
    /// b1 = 8.1, b2 = 1.13`.
    pub const PAPER: Coefficients = Coefficients {
        a1: 9.77,
        a2: 1.01,
        a3: 1.26,
        a4: 1.12,
        b1: 8.1,
        b2: 1.13,
    };

    /// Checks that every coefficient is finite and that `M(q)` is positive definite for
    /// every `q2`, with a margin against numerical singularity.
    ///
    /// `det M = (a1 + 2 a2 c)(a4) - (a3 + a2 c)^2` with `c = cos q2` is a concave quadratic
    /// in `c`, so it is positive on `[-1, 1]` iff it is positive at `c = +-1`; together with
    /// `a4 > 0` that makes `M` positive definite for all `q2` (Sylvester). Required at
    /// `c = +-1`: `det M > 1e-12 M11 M22` (so `1 - M12^2 / (M11 M22) > 1e-12`); the paper's
    /// arm has 0.61 at `q2 = 0` and 0.99 at `q2 = pi`.
    pub fn validate(&self) -> Result<(), ArmError> {
        finite("a1", self.a1)?;
        finite("a2", self.a2)?;
        finite("a3", self.a3)?;
        positive("a4", self.a4)?;
        finite("b1", self.b1)?;
        finite("b2", self.b2)?;
        for (c, name) in [(1.0, "det M(q2 = 0)"), (-1.0, "det M(q2 = pi)")] {
            let m11 = self.a1 + 2.0 * self.a2 * c;
            let m12 = self.a3 + self.a2 * c;
            let det = m11 * self.a4 - m12 * m12;
            let margin = 1e-12 * m11 * self.a4;
            if det.is_nan() || det <= 0.0 || det <= margin {
                return Err(ArmError::OutOfRange {
                    name,
                    value: det,
                    expected:
                        "> 1e-12 M11 M22 (the mass matrix must be positive definite for all q2)",
                });
            }
        }
        Ok(())
    }
}

fn default_gravity() -> f64 {
    PAPER_GRAVITY
}

/// Physical parameters of a two-link arm, input of [`TwoLinkArm::from_physical`].
///
/// Per-link arrays are `[link 1, link 2]`. SI units. The rotor inertias are the motors'
/// inertias reflected through their gearboxes (`Ir = n^2 J_rotor`) and are modelled on the
/// diagonal of `M` only: rotor `i` spins at `n_i qdot_i` relative to the link carrying it,
/// and the gyroscopic coupling between a rotor and the links (an `M12` term `n2 J_rotor2`)
/// is neglected, the usual approximation for large gear ratios.
///
/// `Default` is two uniform slender rods of 1 kg and 1 m (COM at mid-link,
/// `I = m l^2 / 12`), no rotor inertia, no friction, `g = 9.81`; see also
/// [`PhysicalParams::uniform_rods`].
///
/// Deserialises with `rotor_inertias`, `friction` (default zero) and `gravity`
/// (default 9.81) optional, the other fields required.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalParams {
    /// Link masses `m1, m2` (kg), > 0.
    pub masses: [f64; 2],
    /// Link lengths `l1, l2` (m), joint to joint and elbow to tip, > 0.
    pub lengths: [f64; 2],
    /// Distances `lc1, lc2` (m) of each link's centre of mass from its own joint, along the
    /// link, in `[0, l_i]`.
    pub com: [f64; 2],
    /// Link inertias `I1, I2` about their centres of mass (kg m^2), >= 0.
    pub inertias: [f64; 2],
    /// Reflected rotor inertias `Ir1, Ir2` (kg m^2), >= 0, added to `M11` and `M22`.
    #[serde(default)]
    pub rotor_inertias: [f64; 2],
    /// Viscous friction coefficients, the diagonal of `F_d` (N m s), >= 0.
    #[serde(default, deserialize_with = "crate::model::per_joint::per_joint")]
    pub friction: [f64; 2],
    /// Gravitational acceleration `g` (m/s^2) along -y, finite (0 for a horizontal arm).
    #[serde(default = "default_gravity")]
    pub gravity: f64,
}

impl PhysicalParams {
    /// Two uniform slender rods: COM at mid-link, `I_i = m_i l_i^2 / 12`, no rotor inertia,
    /// no friction, `g = 9.81`. Not validated here; [`TwoLinkArm::from_physical`] does it.
    pub fn uniform_rods(masses: [f64; 2], lengths: [f64; 2]) -> Self {
        Self {
            masses,
            lengths,
            com: [0.5 * lengths[0], 0.5 * lengths[1]],
            inertias: [
                masses[0] * lengths[0] * lengths[0] / 12.0,
                masses[1] * lengths[1] * lengths[1] / 12.0,
            ],
            rotor_inertias: [0.0; 2],
            friction: [0.0; 2],
            gravity: PAPER_GRAVITY,
        }
    }

    /// Checks every parameter, naming the first offending one (e.g. `"masses[1]"`).
    pub fn validate(&self) -> Result<(), ArmError> {
        const MASS: [&str; 2] = ["masses[0]", "masses[1]"];
        const LENGTH: [&str; 2] = ["lengths[0]", "lengths[1]"];
        const COM: [&str; 2] = ["com[0]", "com[1]"];
        const COM_RANGE: [&str; 2] = ["in [0, lengths[0]]", "in [0, lengths[1]]"];
        const INERTIA: [&str; 2] = ["inertias[0]", "inertias[1]"];
        const ROTOR: [&str; 2] = ["rotor_inertias[0]", "rotor_inertias[1]"];
        const FRICTION: [&str; 2] = ["friction[0]", "friction[1]"];
        for i in 0..2 {
            positive(MASS[i], self.masses[i])?;
            at_most_length(LENGTH[i], self.lengths[i])?;
            let lc = finite(COM[i], self.com[i])?;
            if !(0.0..=self.lengths[i]).contains(&lc) {
                return Err(ArmError::OutOfRange {
                    name: COM[i],
                    value: lc,
                    expected: COM_RANGE[i],
                });
            }
            non_negative(INERTIA[i], self.inertias[i])?;
            non_negative(ROTOR[i], self.rotor_inertias[i])?;
            non_negative(FRICTION[i], self.friction[i])?;
        }
        finite("gravity", self.gravity)?;
        Ok(())
    }

    /// The Euler-Lagrange coefficients of these parameters (formulas in [`Coefficients`]).
    /// Not validated.
    pub fn coefficients(&self) -> Coefficients {
        let [m1, m2] = self.masses;
        let [l1, _] = self.lengths;
        let [lc1, lc2] = self.com;
        let [i1, i2] = self.inertias;
        let [ir1, ir2] = self.rotor_inertias;
        let link2_about_joint2 = i2 + m2 * lc2 * lc2;
        Coefficients {
            a1: i1 + m1 * lc1 * lc1 + i2 + m2 * (l1 * l1 + lc2 * lc2) + ir1,
            a2: m2 * l1 * lc2,
            a3: link2_about_joint2,
            a4: link2_about_joint2 + ir2,
            b1: m1 * lc1 + m2 * l1,
            b2: m2 * lc2,
        }
    }
}

impl Default for PhysicalParams {
    fn default() -> Self {
        Self::uniform_rods([1.0, 1.0], [1.0, 1.0])
    }
}

/// A planar two-link arm in a vertical plane: dynamic coefficients, link lengths, capsule
/// radius, viscous friction, gravity and optional symmetric torque limits.
///
/// Build it with [`TwoLinkArm::paper`], [`TwoLinkArm::from_physical`] or
/// [`TwoLinkArm::from_coefficients`], then adjust with the `with_*` setters (each validates
/// and returns `Result`). The dynamics live in `dynamics.rs`, the kinematics in
/// `kinematics.rs`, both as methods of this type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoLinkArm {
    pub(crate) c: Coefficients,
    pub(crate) gravity: f64,
    pub(crate) lengths: [f64; 2],
    pub(crate) radius: f64,
    pub(crate) friction: [f64; 2],
    pub(crate) torque_limits: Option<[f64; 2]>,
}

impl TwoLinkArm {
    /// The paper's arm (section V), exactly: `M, C, G` as printed
    /// ([`Coefficients::PAPER`]), `g = 9.81` m/s^2, `l1 = 1.01 / 1.13` m, `l2 = 0.9` m,
    /// capsule radius 0.05 m, no friction (`F_d = 0`), no torque limits. Pair it with
    /// [`PAPER_KD`] for the controllers.
    pub fn paper() -> Self {
        Self {
            c: Coefficients::PAPER,
            gravity: PAPER_GRAVITY,
            lengths: [PAPER_L1, PAPER_L2],
            radius: DEFAULT_RADIUS,
            friction: [0.0; 2],
            torque_limits: None,
        }
    }

    /// An arm from its coefficients and link lengths (m); `g = 9.81`, radius 0.05 m, no
    /// friction, no torque limits. Rejects non-finite coefficients, `a4 <= 0`, a mass
    /// matrix that is not positive definite for every `q2`, and non-positive lengths.
    pub fn from_coefficients(c: Coefficients, lengths: [f64; 2]) -> Result<Self, ArmError> {
        c.validate()?;
        Self { c, ..Self::paper() }.with_lengths(lengths)
    }

    /// An arm from physical parameters, by Euler-Lagrange (formulas in [`Coefficients`]).
    ///
    /// Every parameter is validated (see [`PhysicalParams::validate`]); the resulting mass
    /// matrix must also be positive definite for every `q2` ([`Coefficients::validate`]),
    /// which fails only for degenerate mass distributions: link 2 without inertia about the
    /// elbow (`I2 = lc2 = Ir2 = 0`, error on `a4`), or point masses on the joint axes with
    /// no inertia, so that some motion at `q2 = 0` or `pi` has zero kinetic energy (error on
    /// `det M`). Lengths, friction and gravity are taken from `p`; radius 0.05 m, no torque
    /// limits.
    pub fn from_physical(p: PhysicalParams) -> Result<Self, ArmError> {
        p.validate()?;
        let c = p.coefficients();
        c.validate()?;
        Ok(Self {
            c,
            gravity: p.gravity,
            lengths: p.lengths,
            radius: DEFAULT_RADIUS,
            friction: p.friction,
            torque_limits: None,
        })
    }

    /// Sets the link lengths `[l1, l2]` (m, each finite and > 0). Geometry only: the
    /// dynamic coefficients are unchanged (for the paper preset only `l2` is really free;
    /// for a physical arm rebuild it with [`TwoLinkArm::from_physical`] instead).
    pub fn with_lengths(mut self, lengths: [f64; 2]) -> Result<Self, ArmError> {
        at_most_length("lengths[0]", lengths[0])?;
        at_most_length("lengths[1]", lengths[1])?;
        self.lengths = lengths;
        Ok(self)
    }

    /// Sets the capsule radius of both links (m, finite and > 0).
    pub fn with_radius(mut self, radius: f64) -> Result<Self, ArmError> {
        self.radius = at_most_length("radius", radius)?;
        Ok(self)
    }

    /// Sets the viscous friction diagonal `F_d = diag(f1, f2)` (N m s, each finite, >= 0).
    pub fn with_friction(mut self, friction: [f64; 2]) -> Result<Self, ArmError> {
        non_negative("friction[0]", friction[0])?;
        non_negative("friction[1]", friction[1])?;
        self.friction = friction;
        Ok(self)
    }

    /// Sets the gravitational acceleration `g` (m/s^2, along -y; finite, any sign; 0 gives
    /// an arm moving in a horizontal plane).
    pub fn with_gravity(mut self, gravity: f64) -> Result<Self, ArmError> {
        self.gravity = finite("gravity", gravity)?;
        Ok(self)
    }

    /// Sets symmetric per-joint torque limits `|tau_i| <= limits[i]` (N m), applied by
    /// [`TwoLinkArm::saturate`]. Each limit must be > 0; `f64::INFINITY` leaves that joint
    /// unlimited; NaN is rejected.
    pub fn with_torque_limits(mut self, limits: [f64; 2]) -> Result<Self, ArmError> {
        for (name, value) in [
            ("torque_limits[0]", limits[0]),
            ("torque_limits[1]", limits[1]),
        ] {
            if value.is_nan() {
                return Err(ArmError::NonFinite { name, value });
            }
            if value <= 0.0 {
                return Err(ArmError::NotPositive { name, value });
            }
        }
        self.torque_limits = Some(limits);
        Ok(self)
    }

    /// Removes the torque limits.
    pub fn without_torque_limits(mut self) -> Self {
        self.torque_limits = None;
        self
    }

    /// The dynamic coefficients `a1..a4, b1, b2`.
    #[inline]
    pub fn coefficients(&self) -> Coefficients {
        self.c
    }

    /// Gravitational acceleration `g` (m/s^2), acting along -y.
    #[inline]
    pub fn gravity_acceleration(&self) -> f64 {
        self.gravity
    }

    /// Link lengths `[l1, l2]` (m).
    #[inline]
    pub fn lengths(&self) -> [f64; 2] {
        self.lengths
    }

    /// Length of link 1, base to elbow (m).
    #[inline]
    pub fn l1(&self) -> f64 {
        self.lengths[0]
    }

    /// Length of link 2, elbow to tip (m).
    #[inline]
    pub fn l2(&self) -> f64 {
        self.lengths[1]
    }

    /// Reach `l1 + l2` (m): the largest base-to-tip distance.
    #[inline]
    pub fn reach(&self) -> f64 {
        self.lengths[0] + self.lengths[1]
    }

    /// Capsule radius of both links (m).
    #[inline]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The viscous friction diagonal `[f1, f2]` of `F_d` (N m s).
    #[inline]
    pub fn friction_coefficients(&self) -> [f64; 2] {
        self.friction
    }

    /// The torque limits `[limit1, limit2]` (N m), `None` when unlimited.
    #[inline]
    pub fn torque_limits(&self) -> Option<[f64; 2]> {
        self.torque_limits
    }
}

impl Default for TwoLinkArm {
    /// The paper's arm, [`TwoLinkArm::paper`].
    fn default() -> Self {
        Self::paper()
    }
}

/// Longest link (m) accepted: the distance maths squares lengths, and at 1e155 m that
/// overflowed (a 0.17 m penetration went unreported). A kilometre arm is already absurd.
pub const MAX_LINK_LENGTH: f64 = 1.0e6;

/// `> 0`, finite and at most [`MAX_LINK_LENGTH`].
fn at_most_length(name: &'static str, v: f64) -> Result<f64, ArmError> {
    positive(name, v)?;
    if v > MAX_LINK_LENGTH {
        return Err(ArmError::OutOfRange {
            name,
            value: v,
            expected: "<= 1e6 m (MAX_LINK_LENGTH)",
        });
    }
    Ok(v)
}
