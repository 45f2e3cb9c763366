"""The baselines through the public API: gains as keywords, the harmonic field."""

import numpy as np
import pytest

import pyfuzzy as pf


def test_gains_round_trip():
    c = pf.FuzzyController(E=(1.0, 2.0), K=(10.0, 50.0), Dm=0.1, Df=0.3, d_a=0.1, kd=(5, 9), kp=(1, 2))
    assert c.gains == {"E": [1.0, 2.0], "K": [10.0, 50.0], "Dm": [0.1, 0.1], "Df": [0.3, 0.3],
                       "d_a": [0.1, 0.1], "kd": [5.0, 9.0], "kp": [1.0, 2.0],
                       # the robust preset's keys at their defaults (the switches, None, are left out)
                       "preset": "paper", "fold_angle": 2.5, "lookahead": 0.25, "rate_smoothing": 0.02}
    assert c.name == "fuzzy" and pf.FuzzyReactive is pf.FuzzyController
    assert pf.PdGravity(kp=3.0).gains == {"kp": [3.0, 3.0], "kd": [8.0, 15.0]}
    k = pf.Khatib(eta=0.01, rho0=0.3)
    assert k.gains["eta"] == 0.01 and k.gains["rho0"] == 0.3 and k.name == "khatib"
    assert k.force_magnitude(0.5) == 0.0 and k.force_magnitude(0.1) > 0.0
    assert k.repulsive_potential(0.1) > 0.0
    assert pf.PdGravity().goal_potential((0.0, 0.0), (1.0, 1.0)) == pytest.approx(0.5 * (2 + 5))


def test_scenario_builds_its_controller():
    s = pf.paper_scenario("1a")
    c = s.controller()
    assert isinstance(c, pf.FuzzyController)
    assert c.gains["K"] == [15.0, 70.0]
    r = pf.simulate(s)
    # the controller reproduces the simulator's first commanded torque
    tau = c.torque(s.start, s.start_qdot, s.goal, 0.0, s.obstacles, sensing_range=s.sim["sensing_range"])
    np.testing.assert_allclose(tau, r.tau_command[0], atol=1e-9)


def test_harmonic_field_and_lyapunov():
    s = pf.paper_scenario("1b")
    h = pf.Harmonic(s.obstacles, s.goal)
    assert isinstance(h, pf.Harmonic) and h.name == "harmonic" and h.panel_count > 0
    np.testing.assert_allclose(h.goal, s.goal)
    assert h.potential(s.goal) == pytest.approx(0.0, abs=1e-9)
    assert h.potential(s.start) > 0.0
    assert np.all(np.isfinite(h.gradient(s.start)))
    assert h.lyapunov(s.goal, (0.0, 0.0)) == pytest.approx(0.0, abs=1e-9)
    out = h.control(s.start, (0.0, 0.0), s.goal, 0.0, s.obstacles)
    assert out.potential == pytest.approx(h.potential(s.start))
    hs = pf.with_changes(s, replace=True, controller={"kind": "harmonic"})
    r = pf.simulate(hs)
    assert r.controller == "harmonic"
    assert np.all(np.isfinite(r.V))
    m = r.metrics
    assert m["collided"] is False
    assert m["max_lyapunov_rise"] is not None and m["max_lyapunov_rise"] < 1e-3
