"""TwoLinkArm: parameters, dynamics, kinematics, batches."""

import numpy as np
import pytest

import pyfuzzy as pf


def test_paper_preset(arm):
    c = arm.coefficients
    assert c == {"a1": 9.77, "a2": 1.01, "a3": 1.26, "a4": 1.12, "b1": 8.1, "b2": 1.13}
    assert arm.g == 9.81 and arm.radius == 0.05
    assert arm.lengths == pytest.approx((1.01 / 1.13, 0.9))
    q = np.array([0.3, 0.7])
    M = arm.mass_matrix(q)
    c2 = np.cos(0.7)
    np.testing.assert_allclose(M, [[9.77 + 2.02 * c2, 1.26 + 1.01 * c2], [1.26 + 1.01 * c2, 1.12]])
    G = arm.gravity(q)
    np.testing.assert_allclose(G, 9.81 * np.array([8.1 * np.sin(0.3) + 1.13 * np.sin(1.0), 1.13 * np.sin(1.0)]))


def test_mass_matrix_spd_and_skew(arm, rng):
    for _ in range(50):
        q, qd = rng.uniform(-np.pi, np.pi, size=(2, 2))
        M = arm.mass_matrix(q)
        assert np.all(np.linalg.eigvalsh(M) > 0)
        S = arm.mass_matrix_derivative(q, qd) - 2 * arm.coriolis_matrix(q, qd)
        np.testing.assert_allclose(S, -S.T, atol=1e-12)
        np.testing.assert_allclose(arm.coriolis_matrix(q, qd) @ qd, arm.coriolis_torque(q, qd), atol=1e-12)


def test_inverse_forward_roundtrip(arm, rng):
    q, qd, qdd = rng.normal(size=(3, 2))
    tau = arm.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(arm.forward_dynamics(q, qd, tau), qdd, atol=1e-12)


def test_batches_equal_single_calls(arm, rng):
    q = rng.normal(size=(4, 3, 2))
    qd = rng.normal(size=(4, 3, 2))
    tau = rng.normal(size=(2,))  # broadcasts over the leading dimensions
    acc = arm.forward_dynamics(q, qd, tau)
    assert acc.shape == (4, 3, 2)
    np.testing.assert_allclose(acc[2, 1], arm.forward_dynamics(q[2, 1], qd[2, 1], tau))
    assert arm.mass_matrix(q).shape == (4, 3, 2, 2)
    assert arm.tip_jacobian(q).shape == (4, 3, 2, 2)
    assert arm.link_segments(q).shape == (4, 3, 2, 2, 2)
    ke = arm.kinetic_energy(q, qd)
    assert ke.shape == (4, 3)
    assert ke[1, 2] == pytest.approx(arm.kinetic_energy(q[1, 2], qd[1, 2]))
    en = arm.energies(q, qd)
    np.testing.assert_allclose(en[..., 2], en[..., 0] + en[..., 1])
    assert isinstance(arm.potential_energy((0.1, 0.2)), float)
    # strided input
    qs = rng.normal(size=(10, 4))[:, ::2]
    np.testing.assert_allclose(arm.tip(qs), arm.tip(np.ascontiguousarray(qs)))


def test_kinematics(arm):
    l1, l2 = arm.lengths
    np.testing.assert_allclose(arm.tip((0.0, 0.0)), [0.0, -(l1 + l2)], atol=1e-15)
    np.testing.assert_allclose(arm.elbow((np.pi / 2, 0.0)), [l1, 0.0], atol=1e-15)
    q = np.array([0.4, 0.9])
    J = arm.tip_jacobian(q)
    h = 1e-6
    num = np.stack([(arm.tip(q + h * e) - arm.tip(q - h * e)) / (2 * h) for e in np.eye(2)], axis=1)
    np.testing.assert_allclose(J, num, atol=1e-8)
    assert np.linalg.det(J) == pytest.approx(l1 * l2 * np.sin(0.9))
    seg = arm.link_segments(q)
    np.testing.assert_allclose(seg[1, 1], arm.tip(q))
    np.testing.assert_allclose(arm.point_on_link(q, 1, l2), arm.tip(q))
    np.testing.assert_allclose(arm.point_jacobian(q, 1, l2), J)


def test_from_physical_rigid_rods():
    a = pf.TwoLinkArm.from_physical(masses=(2.0, 1.0), lengths=(1.0, 0.8))
    c = a.coefficients
    assert c["a3"] == pytest.approx(c["a4"])  # rigid, no rotor inertia
    assert c["a2"] == pytest.approx(1.0 * 1.0 * 0.4)
    b = pf.TwoLinkArm.from_physical(masses=(2.0, 1.0), lengths=(1.0, 0.8), com=(0.5, 0.4),
                                    inertias=(2 / 12, 0.64 / 12), rotor_inertias=(0.0, 0.1),
                                    friction=(0.5, 0.2), gravity=9.0)
    assert b.coefficients["a4"] == pytest.approx(c["a4"] + 0.1)
    assert b.friction == (0.5, 0.2) and b.g == 9.0
    np.testing.assert_allclose(b.friction_torque((2.0, 1.0)), [1.0, 0.2])
    # power balance
    assert b.energy_rate((1.0, 2.0), (3.0, 1.0)) == pytest.approx(1 * 3 + 2 * 1 - (0.5 + 0.2 * 4))


def test_with_setters_and_saturation(arm):
    lim = arm.with_torque_limits((10.0, 5.0))
    np.testing.assert_array_equal(lim.saturate((20.0, -20.0)), [10.0, -5.0])
    assert lim.torque_limits == (10.0, 5.0)
    assert lim.with_torque_limits(None).torque_limits is None
    assert arm.with_radius(0.1).radius == 0.1
    assert arm.with_lengths((1.0, 1.0)).reach == 2.0
    assert arm.with_gravity(0.0).gravity((1.0, 1.0)).tolist() == [0.0, 0.0]
    assert arm == pf.TwoLinkArm.paper() and arm != lim


def test_step_integrates(arm):
    q, qd = arm.step((0.5, 0.0), (0.0, 0.0), arm.gravity((0.5, 0.0)), 1e-3)
    np.testing.assert_allclose(q, [0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(qd, [0.0, 0.0], atol=1e-12)
    q2, _ = arm.step((0.5, 0.0), (0.0, 0.0), (0.0, 0.0), 1e-3, integrator="semi_implicit_euler")
    assert q2[0] < 0.5
