"""The controllers drive a plant written here in plain numpy: the paper's M, C, G
(section V, g = 9.81) integrated with RK4, the torque held over each 1 ms tick."""

import numpy as np
import pytest

import pyfuzzy as pf

G = 9.81


def paper_plant_accel(q, qd, tau):
    """qddot = M^-1 (tau - C qdot - G) with the paper's printed matrices."""
    q1, q2 = q
    c2, s2 = np.cos(q2), np.sin(q2)
    M = np.array([[9.77 + 2.02 * c2, 1.26 + 1.01 * c2], [1.26 + 1.01 * c2, 1.12]])
    C = 1.01 * s2 * np.array([[-qd[1], -(qd[0] + qd[1])], [qd[0], 0.0]])
    Gv = G * np.array([8.1 * np.sin(q1) + 1.13 * np.sin(q1 + q2), 1.13 * np.sin(q1 + q2)])
    return np.linalg.solve(M, tau - C @ qd - Gv)


def rk4(q, qd, tau, h):
    k1v = paper_plant_accel(q, qd, tau)
    k1q = qd
    k2v = paper_plant_accel(q + h / 2 * k1q, qd + h / 2 * k1v, tau)
    k2q = qd + h / 2 * k1v
    k3v = paper_plant_accel(q + h / 2 * k2q, qd + h / 2 * k2v, tau)
    k3q = qd + h / 2 * k2v
    k4v = paper_plant_accel(q + h * k3q, qd + h * k3v, tau)
    k4q = qd + h * k3v
    return (q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q),
            qd + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v))


def run(controller, obstacles, q0, goal, seconds, h=1e-3):
    q, qd = np.array(q0, float), np.zeros(2)
    arm = pf.TwoLinkArm.paper()
    min_clear = np.inf
    for k in range(int(seconds / h)):
        t = k * h
        tau = controller.torque(q, qd, goal, t, obstacles)
        q, qd = rk4(q, qd, tau, h)
        if obstacles and k % 20 == 0:
            min_clear = min(min_clear, float(arm.link_clearances(q, obstacles, t + h).min()))
    return q, qd, min_clear


def test_numpy_plant_matches_the_rust_model(arm, rng):
    for _ in range(20):
        q, qd, tau = rng.normal(size=(3, 2)) * 2
        np.testing.assert_allclose(arm.forward_dynamics(q, qd, tau), paper_plant_accel(q, qd, tau), rtol=1e-10, atol=1e-10)


def test_fuzzy_controller_drives_external_plant_to_goal():
    obstacles = [pf.Box((1.3, 0.5), (0.25, 0.08)), pf.Disk((-1.3, 0.25), 0.15)]  # Case 1b
    goal = np.array([-1.0, 0.3])
    q, qd, min_clear = run(pf.FuzzyController(), obstacles, (1.0, 0.3), goal, seconds=20.0)
    assert np.max(np.abs(goal - q)) < 0.05
    assert np.max(np.abs(qd)) < 0.1
    assert min_clear > 0.0


def test_pd_gravity_drives_external_plant_to_goal():
    goal = np.array([0.5, -0.4])
    q, qd, _ = run(pf.PdGravity(kp=(20.0, 20.0), kd=(30.0, 15.0)), [], (0.0, 0.0), goal, seconds=6.0)
    assert np.max(np.abs(goal - q)) < 0.02


def test_control_output_reports_observation(arm):
    c = pf.FuzzyController(arm)
    obs = [pf.Disk((0.6, -0.6), 0.1)]
    out = c.control((0.5, 0.2), (0.0, 0.0), (-1.0, 0.3), 0.0, obs)
    # e = q_d - q for every controller; the fuzzy law's own input is e_f = -e.
    np.testing.assert_allclose(out.e, [-1.5, 0.1])
    ld = arm.link_distances((0.5, 0.2), obs, approach=0.15)
    np.testing.assert_allclose(out.d, ld.d)
    assert out.potential is None
    np.testing.assert_allclose(out.tau, c.torque((0.5, 0.2), (0.0, 0.0), (-1.0, 0.3), 0.0, obs))
    # unsensed joints report inf, and the torque uses the unsensed output
    far = c.control((0.5, 0.2), (0.0, 0.0), (-1.0, 0.3), 0.0, obs, sensing_range=0.01)
    assert np.all(np.isinf(far.d))
    fb = c.rule_bases
    expected = arm.gravity((0.5, 0.2)) + np.array(
        [15.0 * fb[0].evaluate_unsensed(1.5), 70.0 * fb[1].evaluate_unsensed(-0.1)]
    )
    np.testing.assert_allclose(far.tau, expected, atol=1e-12)


def test_fuzzy_torque_matches_rule_bases():
    c = pf.FuzzyController(E=(1.0, 2.0), K=10.0)
    f1, f2 = c.rule_bases
    tau = c.fuzzy_torque((0.3, -0.2), (-0.1, None))
    np.testing.assert_allclose(tau, [10 * f1.evaluate(0.3, -0.1), 10 * f2.evaluate_unsensed(-0.2)])
    assert c.gains["K"] == [10.0, 10.0]


@pytest.mark.parametrize("cls", [pf.FuzzyController, pf.PdGravity, pf.Khatib])
def test_controllers_hold_the_goal(cls, arm):
    c = cls(arm)
    q = np.array([0.4, -0.2])
    # at the goal and at rest, free space: only gravity compensation remains
    np.testing.assert_allclose(c.torque(q, (0, 0), q), arm.gravity(q), atol=1e-9)
    assert isinstance(c, pf.Controller)
