//! arm_dyn's `TwoLinkArm` in Python: parameters, dynamics, kinematics.
//!
//! Every per-configuration method takes 2-vectors (tuples, lists or float64 arrays of
//! shape (2,)) or batches of shape (..., 2) whose leading dimensions broadcast, and
//! returns numpy arrays (a float for scalar quantities of one configuration).
//!
//! The class and all its methods are here (one `#[pymethods]` block: PyO3 takes more
//! only with its `multiple-pymethods` feature, which pulls in `inventory`); `args`
//! converts the constructor and method arguments, `outputs` lays out the results.

mod args;
mod outputs;

use arm_dyn::model::arm::{Coefficients, TwoLinkArm};
use arm_dyn::{ArmState, Vec2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};

use crate::convert::{finite, float, map_vec2, pair, vec2, vec2_out};
use crate::errors::{arm_err, input_err};
use crate::geometry;
use crate::travel::{from_state, reduce, state, Reduced};
use args::{check_step, integrator_arg, link_arg, physical_params};
use arm_dyn::model::arm_config::ArmConfig;
use outputs::{coefficients_dict, mat, ArrayPair};

/// A planar two-link arm in a vertical plane (docs/design.md sections 1-2).
///
/// Frames: base at the origin, x right, y up, gravity along -y; joint angles from the
/// downward vertical, counter-clockwise positive (rad); q = (0, 0) hangs straight down.
/// Units SI: m, rad, s, kg, N m. Build it with `TwoLinkArm.paper()`,
/// `TwoLinkArm.from_physical(...)` or `TwoLinkArm.from_coefficients(...)`; it is
/// immutable: the `with_*` methods return a modified copy.
#[pyclass(frozen, skip_from_py_object, module = "pyfuzzy", name = "TwoLinkArm")]
#[derive(Clone)]
pub struct PyArm {
    pub inner: TwoLinkArm,
}

#[pymethods]
impl PyArm {
    /// The paper's arm (section V) exactly: M, C, G as printed, g = 9.81 m/s^2,
    /// l1 = 1.01/1.13 m, l2 = 0.9 m, capsule radius 0.05 m, no friction, no torque limits.
    #[staticmethod]
    fn paper() -> Self {
        Self {
            inner: TwoLinkArm::paper(),
        }
    }

    /// An arm from physical parameters by Euler-Lagrange (per-link pairs, SI units):
    /// masses (kg), lengths (m), com: distance of each COM from its joint (m, default
    /// mid-link), inertias about the COMs (kg m^2, default uniform rods m l^2 / 12),
    /// rotor_inertias reflected through the gears (kg m^2, default 0), friction: viscous
    /// F_d diagonal (N m s, default 0), gravity g (m/s^2, default 9.81).
    #[staticmethod]
    #[pyo3(signature = (*, masses, lengths, com = None, inertias = None, rotor_inertias = None, friction = None, gravity = 9.81))]
    fn from_physical(
        masses: &Bound<'_, PyAny>,
        lengths: &Bound<'_, PyAny>,
        com: Option<&Bound<'_, PyAny>>,
        inertias: Option<&Bound<'_, PyAny>>,
        rotor_inertias: Option<&Bound<'_, PyAny>>,
        friction: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::gravity)] gravity: f64,
    ) -> PyResult<Self> {
        let p = physical_params(
            masses,
            lengths,
            com,
            inertias,
            rotor_inertias,
            friction,
            gravity,
        )?;
        Ok(Self {
            inner: TwoLinkArm::from_physical(p).map_err(arm_err)?,
        })
    }

    /// An arm from the six dynamic coefficients (M11 = a1 + 2 a2 cos q2,
    /// M12 = a3 + a2 cos q2, M22 = a4; G = g [b1 sin q1 + b2 sin(q1+q2); b2 sin(q1+q2)])
    /// and the link lengths (m); g = 9.81, radius 0.05 m, no friction.
    #[staticmethod]
    #[pyo3(signature = (*, a1, a2, a3, a4, b1, b2, lengths))]
    fn from_coefficients(
        #[pyo3(from_py_with = crate::convert::real::a1)] a1: f64,
        #[pyo3(from_py_with = crate::convert::real::a2)] a2: f64,
        #[pyo3(from_py_with = crate::convert::real::a3)] a3: f64,
        #[pyo3(from_py_with = crate::convert::real::a4)] a4: f64,
        #[pyo3(from_py_with = crate::convert::real::b1)] b1: f64,
        #[pyo3(from_py_with = crate::convert::real::b2)] b2: f64,
        lengths: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let c = Coefficients {
            a1,
            a2,
            a3,
            a4,
            b1,
            b2,
        };
        Ok(Self {
            inner: TwoLinkArm::from_coefficients(c, pair("lengths", lengths)?).map_err(arm_err)?,
        })
    }

    /// A copy with other link lengths (m; geometry only, the dynamics are unchanged).
    fn with_lengths(&self, lengths: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: self
                .inner
                .with_lengths(pair("lengths", lengths)?)
                .map_err(arm_err)?,
        })
    }

    /// A copy with another capsule radius (m, > 0).
    fn with_radius(
        &self,
        #[pyo3(from_py_with = crate::convert::real::radius)] radius: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.with_radius(radius).map_err(arm_err)?,
        })
    }

    /// A copy with viscous friction F_d = diag(friction) (N m s, >= 0).
    fn with_friction(&self, friction: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: self
                .inner
                .with_friction(pair("friction", friction)?)
                .map_err(arm_err)?,
        })
    }

    /// A copy with gravitational acceleration g (m/s^2, along -y).
    fn with_gravity(
        &self,
        #[pyo3(from_py_with = crate::convert::real::g)] g: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.with_gravity(g).map_err(arm_err)?,
        })
    }

    /// A copy with symmetric torque limits |tau_i| <= limits[i] (N m, > 0, inf allowed);
    /// None removes them.
    #[pyo3(signature = (limits))]
    fn with_torque_limits(&self, limits: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let inner = match limits {
            None => self.inner.without_torque_limits(),
            Some(l) => {
                let v: [f64; 2] = crate::convert::pair_any("limits", l)?;
                self.inner.with_torque_limits(v).map_err(arm_err)?
            }
        };
        Ok(Self { inner })
    }

    /// The dynamic coefficients {'a1', 'a2', 'a3', 'a4' (kg m^2), 'b1', 'b2' (kg m)}.
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        coefficients_dict(py, &self.inner.coefficients())
    }

    /// Gravitational acceleration g (m/s^2), acting along -y.
    #[getter]
    fn g(&self) -> f64 {
        self.inner.gravity_acceleration()
    }

    /// Link lengths (l1, l2) (m).
    #[getter]
    fn lengths(&self) -> (f64, f64) {
        let [a, b] = self.inner.lengths();
        (a, b)
    }

    /// Reach l1 + l2 (m).
    #[getter]
    fn reach(&self) -> f64 {
        self.inner.reach()
    }

    /// Capsule radius of both links (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius()
    }

    /// Viscous friction diagonal (f1, f2) (N m s).
    #[getter]
    fn friction(&self) -> (f64, f64) {
        let [a, b] = self.inner.friction_coefficients();
        (a, b)
    }

    /// Torque limits (N m) or None.
    #[getter]
    fn torque_limits(&self) -> Option<(f64, f64)> {
        self.inner.torque_limits().map(|[a, b]| (a, b))
    }

    /// Mass matrix M(q) (kg m^2), shape (..., 2, 2).
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2, 2], |[q]| mat(a.mass_matrix(q)))
    }

    /// M(q)^-1 (1/(kg m^2)), shape (..., 2, 2).
    fn inverse_mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2, 2], |[q]| mat(a.inverse_mass_matrix(q)))
    }

    /// Coriolis/centrifugal matrix C(q, qdot) (Christoffel symbols, so Mdot - 2C is
    /// skew-symmetric), shape (..., 2, 2).
    fn coriolis_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[2, 2], |[q, v]| {
            mat(a.coriolis_matrix(q, v))
        })
    }

    /// dM/dt along qdot, shape (..., 2, 2).
    fn mass_matrix_derivative<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[2, 2], |[q, v]| {
            mat(a.mass_matrix_derivative(q, v))
        })
    }

    /// The Coriolis/centrifugal torque C(q, qdot) qdot (N m), shape (..., 2).
    fn coriolis_torque<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[2], |[q, v]| {
            a.coriolis_torque(q, v).into()
        })
    }

    /// Gravity torque G(q) (N m), the torque that holds the arm still at q, (..., 2).
    fn gravity<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2], |[q]| a.gravity(q).into())
    }

    /// Viscous friction torque F_d qdot (N m), (..., 2).
    fn friction_torque<'py>(
        &self,
        py: Python<'py>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["qdot"], [qdot], &[2], |[v]| a.friction(v).into())
    }

    /// tau = M(q) qddot + C(q, qdot) qdot + G(q) + F_d qdot (N m), eq. (2), (..., 2).
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        qddot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(
            py,
            ["q", "qdot", "qddot"],
            [q, qdot, qddot],
            &[2],
            |[q, v, acc]| a.inverse_dynamics(q, v, acc).into(),
        )
    }

    /// qddot = M^-1 (tau - C qdot - G - F_d qdot) (rad/s^2) under torque tau (N m,
    /// applied as given: see `saturate`), (..., 2).
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(
            py,
            ["q", "qdot", "tau"],
            [q, qdot, tau],
            &[2],
            |[q, v, t]| a.forward_dynamics(q, v, t).into(),
        )
    }

    /// Kinetic energy 1/2 qdot^T M qdot (J).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[], |[q, v]| {
            [a.kinetic_energy(q, v)]
        })
    }

    /// Potential energy g (b1 (1 - cos q1) + b2 (1 - cos(q1+q2))) (J), 0 hanging down.
    fn potential_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[], |[q]| [a.potential_energy(q)])
    }

    /// Total mechanical energy K + P (J).
    fn total_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[], |[q, v]| {
            [a.total_energy(q, v)]
        })
    }

    /// (kinetic, potential, total) energies (J), shape (..., 3).
    fn energies<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[3], |[q, v]| {
            let k = a.kinetic_energy(q, v);
            let p = a.potential_energy(q);
            [k, p, a.total_energy(q, v)]
        })
    }

    /// Power balance dE/dt = qdot^T (tau - F_d qdot) (W).
    fn energy_rate<'py>(
        &self,
        py: Python<'py>,
        qdot: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["qdot", "tau"], [qdot, tau], &[], |[v, t]| {
            [a.energy_rate(v, t)]
        })
    }

    /// tau clamped to the torque limits (unchanged without limits), (..., 2).
    fn saturate<'py>(
        &self,
        py: Python<'py>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["tau"], [tau], &[2], |[t]| a.saturate(t).into())
    }

    /// Elbow position l1 (sin q1, -cos q1) (m), (..., 2).
    fn elbow<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2], |[q]| {
            let p = a.elbow(q);
            [p.x, p.y]
        })
    }

    /// Tip (end-effector) position (m), (..., 2).
    fn tip<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2], |[q]| {
            let p = a.tip(q);
            [p.x, p.y]
        })
    }

    /// The link centre lines [[base, elbow], [elbow, tip]] (m), shape (..., 2, 2, 2):
    /// link, end, xy. The links are capsules of `radius` around them.
    fn link_segments<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2, 2, 2], |[q]| {
            let [(b, e), (e2, t)] = a.link_segments(q);
            [b.x, b.y, e.x, e.y, e2.x, e2.y, t.x, t.y]
        })
    }

    /// Tip Jacobian d tip / d q (m/rad), shape (..., 2, 2); det = l1 l2 sin q2.
    fn tip_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q"], [q], &[2, 2], |[q]| mat(a.tip_jacobian(q)))
    }

    /// Tip velocity J(q) qdot (m/s), (..., 2).
    fn tip_velocity<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        map_vec2(py, ["q", "qdot"], [q, qdot], &[2], |[q, v]| {
            a.tip_velocity(q, v).into()
        })
    }

    /// The point of `link` (0 or 1) at distance s (m) from its joint (m), (..., 2).
    fn point_on_link<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::link)] link: i64,
        #[pyo3(from_py_with = crate::convert::real::s)] s: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        let l = link_arg(link)?;
        let s = finite("s", s)?;
        map_vec2(py, ["q"], [q], &[2], |[q]| {
            let p = a.point_on_link(q, l, s);
            [p.x, p.y]
        })
    }

    /// Jacobian (m/rad) of the point of `link` at distance s from its joint, (..., 2, 2).
    fn point_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::link)] link: i64,
        #[pyo3(from_py_with = crate::convert::real::s)] s: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = self.inner;
        let l = link_arg(link)?;
        let s = finite("s", s)?;
        map_vec2(
            py,
            ["q"],
            [q],
            &[2, 2],
            |[q]| mat(a.point_jacobian(q, l, s)),
        )
    }

    /// One integrator step of h seconds under torque tau held constant (zero-order
    /// hold): returns (q, qdot) as numpy (2,) arrays. `integrator` is 'rk4' or
    /// 'semi_implicit_euler'. tau is applied as given (see `saturate`).
    #[pyo3(signature = (q, qdot, tau, h, integrator = "rk4"))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qdot: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        h: &Bound<'py, PyAny>,
        integrator: &str,
    ) -> PyResult<ArrayPair<'py>> {
        let scheme = integrator_arg(py, integrator)?;
        let h = float("h", h)?;
        if h <= 0.0 {
            return Err(input_err(format!("`h` must be > 0, got {h}")));
        }
        let s = ArmState::new(vec2("q", q)?, vec2("qdot", qdot)?);
        let tau: Vec2 = vec2("tau", tau)?;
        let n = self.inner.step(&scheme, &s, tau, h);
        check_step(&n, h)?;
        Ok((vec2_out(py, n.q), vec2_out(py, n.qdot)))
    }

    /// The nearest obstacle to each link at configuration q (rad) and time t (s):
    /// [LinkProximity or None] x 2 (None: nothing within `sensing_range`, m).
    #[pyo3(signature = (q, obstacles, t = 0.0, sensing_range = f64::INFINITY))]
    fn sense<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        obstacles: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
    ) -> PyResult<Bound<'py, pyo3::types::PyList>> {
        geometry::sense(&self.inner, py, q, obstacles, t, sensing_range)
    }

    /// The per-joint distances (docs/design.md section 3) at q (rad) and time t (s): joint 1
    /// sees the nearer of both links' nearest obstacles, joint 2 link 2's; the side is
    /// judged from the joint's axis (-1 left: a positive torque moves the link toward
    /// the obstacle; +1 right); d = side * max(clearance - approach, 0) (eq. 11 clipped,
    /// -0.0 on the left inside the approach distance; `approach` d_a in m, a float or
    /// one per joint, default 0.15). Returns a `LinkDistances`.
    #[pyo3(signature = (q, obstacles, t = 0.0, approach = None, sensing_range = f64::INFINITY))]
    fn link_distances(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        obstacles: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
        approach: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::convert::real::sensing_range)] sensing_range: f64,
    ) -> PyResult<geometry::PyLinkDistances> {
        geometry::link_distances(&self.inner, py, q, obstacles, t, approach, sensing_range)
    }

    /// Each link's clearance (m) to the nearest obstacle at q, t: shape (2,), 0 when
    /// touching or overlapping, inf without obstacles.
    #[pyo3(signature = (q, obstacles, t = 0.0))]
    fn link_clearances<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        obstacles: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
        geometry::link_clearances(&self.inner, py, q, obstacles, t)
    }

    /// The end effector's distance (m) to the nearest obstacle at q, t (0 inside, inf
    /// without obstacles): the quantity plotted in the paper's figures 11-14.
    #[pyo3(signature = (q, obstacles, t = 0.0))]
    fn tip_clearance(
        &self,
        q: &Bound<'_, PyAny>,
        obstacles: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::convert::real::t)] t: f64,
    ) -> PyResult<f64> {
        geometry::tip_clearance(&self.inner, q, obstacles, t)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyArm>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;
    /// Pickling: the arm's `[arm]` table (`ArmConfig::of`), built back exactly.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let arm = ArmConfig::of(&slf.get().inner);
        reduce(slf.as_any(), state(slf.py(), &arm)?)
    }
    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let arm = from_state::<ArmConfig>(cls.py(), state, "TwoLinkArm")?.build();
        arm.map(|inner| Self { inner }).map_err(arm_err)
    }

    fn __repr__(&self) -> String {
        outputs::repr(&self.inner)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyArm>()?;
    m.add("PAPER_KD", arm_dyn::model::arm::PAPER_KD.to_vec())?;
    m.add("PAPER_GRAVITY", arm_dyn::model::arm::PAPER_GRAVITY)?;
    Ok(())
}
