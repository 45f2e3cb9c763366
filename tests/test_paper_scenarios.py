"""docs/design.md section 5: the paper's reference scenarios through the public API."""

import numpy as np
import pytest

import pyfuzzy as pf


@pytest.mark.parametrize("case", ["1a", "1b", "2"])
def test_goal_reached_without_collision(paper_results, case):
    r = paper_results[case]
    m = r.metrics
    assert m["success"] is True
    assert m["collided"] is False and m["self_collided"] is False
    assert m["stop_reason"] == "goal_reached"
    assert m["final_error"] <= 0.05
    assert m["time_to_goal"] is not None and 0 < m["time_to_goal"] <= m["final_time"]
    assert m["min_clearance"] > 0.0
    # the recorded final state agrees with the metric
    goal = r.scenario.goal
    assert np.max(np.abs(goal - r.q[-1])) <= 0.05


def test_case1a_takes_the_long_way_round(paper_results):
    long_way = paper_results["1a"].metrics["joint_path_length"]
    short_way = paper_results["1b"].metrics["joint_path_length"]
    assert long_way > 1.5 * short_way
    assert 3.0 < long_way < 5.0
    assert 1.5 < short_way < 2.6
    # the elbow folds in 1a (q2 well above its start and goal of 0.3 rad)
    assert paper_results["1a"].q[:, 1].max() > 1.2
    assert paper_results["1b"].q[:, 1].max() < 1.0


def test_case1a_tip_slower_near_obstacles(paper_results):
    m = paper_results["1a"].metrics
    assert m["tip_speed_near"] is not None and m["tip_speed_far"] is not None
    assert m["tip_speed_near"] < m["tip_speed_far"]


def test_case1b_never_near(paper_results):
    m = paper_results["1b"].metrics
    assert m["tip_speed_near"] is None and m["approach_rate_near"] is None
    assert m["peak_speed_near"] is None


def test_case2_progress_slows_near_moving_obstacle(paper_results):
    m = paper_results["2"].metrics
    assert m["approach_rate_near"] is not None
    assert m["approach_rate_near"] < m["approach_rate_far"]
    # it even reverses: the arm gets out of the moving obstacle's way
    assert m["approach_rate_near"] < 0.0


def test_case2_pd_gravity_collides(paper_results):
    m = paper_results["2_pd"].metrics
    assert paper_results["2_pd"].controller == "pd_gravity"
    assert m["collided"] is True and m["success"] is False
    assert m["stop_reason"] == "collision"
    assert m["collision_count"] >= 1
    assert m["collisions"][0]["kind"] == "obstacle"
    assert m["stop"]["obstacle"] == 2  # the moving disk


@pytest.mark.parametrize("case", ["1a", "1b", "2"])
def test_result_arrays_are_consistent(paper_results, case):
    r = paper_results[case]
    n = len(r)
    assert r.t.shape == (n,) and r.q.shape == (n, 2) and r.qdot.shape == (n, 2)
    for name in ("tau", "tau_command", "e", "observed_e", "d", "tip", "clearances"):
        assert getattr(r, name).shape == (n, 2), name
    for name in ("tip_speed", "tip_clearance", "potential", "V"):
        assert getattr(r, name).shape == (n,), name
    assert np.all(np.diff(r.t) > 0)
    np.testing.assert_allclose(r.e, r.scenario.goal - r.q, atol=1e-12)
    # One sign convention for every recorded error (docs/design.md section 1): the fuzzy
    # law's own input e_f = q - q_d (erratum) is recorded as observed_e = -e_f = e.
    np.testing.assert_array_equal(r.observed_e, r.e)
    arm = r.scenario.arm
    np.testing.assert_allclose(r.tip, arm.tip(r.q), atol=1e-9)
    assert np.all(np.isnan(r.V))  # no potential for the fuzzy law
    assert r.metrics["ticks"] == n - 1
    np.testing.assert_allclose(r.final_q, r.q[-1])


def test_metrics_contract(paper_results):
    m = paper_results["1a"].metrics
    for key, kind in [
        ("success", bool), ("collided", bool), ("final_error", float), ("min_clearance", float),
        ("joint_path_length", float), ("tip_path_length", float), ("max_torque_step", float),
    ]:
        assert isinstance(m[key], kind), key
    for key in ("peak_torque", "rms_torque"):
        assert len(m[key]) == 2 and all(v >= 0 for v in m[key])
    for key in ("peak_speed_near", "peak_speed_far", "tip_speed_near", "tip_speed_far",
                "approach_rate_near", "approach_rate_far", "time_to_goal"):
        assert key in m


def test_simulate_is_deterministic():
    s = pf.paper_scenario("1b")
    a, b = pf.simulate(s), pf.simulate(s)
    np.testing.assert_array_equal(a.q, b.q)
    assert a.metrics == b.metrics


def test_simulate_batch_in_input_order(paper_results):
    scns = [pf.paper_scenario(c) for c in ("2", "1a", "1b")]
    calls = []
    out = pf.simulate_batch(scns, threads=2, progress=lambda d, n: calls.append((d, n)))
    assert [r.scenario.name for r in out] == ["paper_case2", "paper_case1a", "paper_case1b"]
    for r, c in zip(out, ("2", "1a", "1b")):
        np.testing.assert_array_equal(r.q, paper_results[c].q)
    assert calls and calls[-1] == (3, 3)
    assert pf.simulate_batch([], progress=False) == []
    single = pf.simulate_batch(scns[:1], threads=None, progress=False)
    assert len(single) == 1


def test_with_changes_and_shipped_scenarios():
    s = pf.with_changes(pf.paper_scenario("1b"), sim={"duration": 2.0})
    r = pf.simulate(s)
    assert r.metrics["stop_reason"] == "time_limit"
    assert r.t[-1] == pytest.approx(2.0)
    assert set(pf.shipped_scenarios()) >= {"paper_case1a", "paper_case1b", "paper_case2"}
