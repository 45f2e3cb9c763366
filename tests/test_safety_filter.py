"""pyfuzzy.SafetyFilter, the safety filter for a user's own loop: a numpy loop of the robust
controller behind it is the simulator's run bit for bit, it leaves a torque alone when
nothing is near, a reset (or a copy) starts a fresh run, and bad settings name the key."""

from __future__ import annotations

import pickle
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy.suite.controllers import ROBUST_MINED3

LIMITS = (150.0, 40.0)
DT = 1e-3


def arm() -> pf.TwoLinkArm:
    return pf.TwoLinkArm.paper().with_torque_limits(LIMITS)


def rising_disk_scene() -> pf.Scenario:
    """Case 2 with a disk rising at 0.4 m/s from (0.4, -2.6) under the torque-limited arm:
    the robust preset's evasion (with its return and return's search) takes over in nearly every
    tick and the barriers act in 3-6 % (return's straight course only: 70 % and 8-16 %)."""
    data = pf.paper_scenario("2").to_dict()
    data["controller"] = {"kind": "fuzzy", "preset": "robust"}
    data["arm"] = {"preset": "paper", "torque_limits": list(LIMITS)}
    data["obstacles"][2]["center"] = [0.4, -2.6]
    data["obstacles"][2]["motion"]["velocity"] = [0.0, 0.4]
    data["sim"] = {"duration": 8.0, "sensing_range": 1.0}
    return pf.Scenario.from_dict(data)


@pytest.mark.parametrize("search", [None, "velocities", "space_time", "no_evasion"])
def test_a_numpy_loop_of_the_robust_controller_behind_the_filter_is_the_simulators_run(search: str | None) -> None:
    scene = rising_disk_scene()
    if search == "no_evasion":
        scene = scene.replace({"safety.evasion_horizon": 0.0})
    elif search is not None:
        scene = scene.replace({"safety.evasion_search": search})
    r = pf.simulate(scene)
    ctl = pf.FuzzyController.robust(arm())
    # The robust preset's filter: round 3's tuned barrier gains, margin, sweep time (5.6 ms)
    # and evasion horizon (the space-time search unless told, return at 0.1 m;
    # scenario.safety), as the suite publishes them.
    settings = scene.safety
    assert settings is not None
    tuned = {**ROBUST_MINED3["safety"], **({"evasion_horizon": 0.0} if search == "no_evasion" else {})}
    assert {k: settings[k] for k in tuned} == tuned
    assert (settings["evasion_search"], settings["return_clearance"]) == (
        search if search in ("velocities", "space_time") else "space_time", 0.1)
    assert settings["return_search"] == "space_time"
    sf = pf.SafetyFilter(arm(), **{k: v for k, v in settings.items() if k != "enabled"})
    goal = np.asarray(scene.to_dict()["goal"]["q"], float)
    q, qd = np.asarray(scene.to_dict()["start"]["q"], float), np.zeros(2)
    qs, reports = [], []
    for k in range(len(r.t)):
        t = k * DT
        qs.append(q)
        tau = ctl.torque(q, qd, goal, t, scene.obstacles, 1.0)
        tau, report = sf.filter(tau, q, qd, t, scene.obstacles, 1.0, q_goal=goal)
        reports.append(report)
        q, qd = arm().step(q, qd, tau, DT)
    np.testing.assert_array_equal(np.array(qs), np.asarray(r.q))
    active = np.mean([rep["active"] for rep in reports[:-1]])
    assert active == pytest.approx(r.metrics["safety_active_fraction"], abs=1e-12)
    # The space-time search keeps the arm off every barrier here (the filter never acts);
    # the constant velocities and the barriers alone exercise the filter's rows.
    assert active > 0.02 if search in ("velocities", "no_evasion") else active == 0.0
    assert sum(rep["infeasible"] for rep in reports[:-1]) == r.metrics["safety_infeasible_ticks"]
    assert min(rep["barrier_min"] for rep in reports) == pytest.approx(r.metrics["min_barrier"], abs=1e-12)
    evading = np.mean([rep["evading"] for rep in reports[:-1]])
    assert evading == pytest.approx(r.metrics["safety_evasion_fraction"], abs=1e-12)
    assert evading == 0.0 if search == "no_evasion" else evading > 0


@pytest.mark.parametrize("delay", [0.0, 0.007])
def test_a_numpy_loop_that_evaluates_out_of_the_tick_is_the_simulators_deferred_run(delay: float) -> None:
    """`evaluation_delay`: the filter's own ticks never evaluate; a loop that calls
    `evaluate` after each tick the 0.05 s schedule calls for and `deliver`s the result to the
    first tick at or after t + delay is the simulator's run bit for bit, and another run than
    the in-tick one."""
    scene = rising_disk_scene().replace({"safety.evaluation_delay": delay})
    r = pf.simulate(scene)
    settings = scene.safety
    assert settings is not None and settings["evaluation_delay"] == delay
    ctl = pf.FuzzyController.robust(arm())
    sf = pf.SafetyFilter(arm(), **{k: v for k, v in settings.items() if k != "enabled"})
    goal = np.asarray(scene.to_dict()["goal"]["q"], float)
    q, qd = np.asarray(scene.to_dict()["start"]["q"], float), np.zeros(2)
    qs, evading = [], []
    at, pending = float("nan"), None
    for k in range(len(r.t)):
        t = k * DT
        qs.append(q)
        if pending is not None and pending[0] <= t:
            sf.deliver(pending[1])
            pending = None
        tau = ctl.torque(q, qd, goal, t, scene.obstacles, 1.0)
        tau, report = sf.filter(tau, q, qd, t, scene.obstacles, 1.0, q_goal=goal)
        evading.append(report["evading"])
        # The schedule written out (not `SafetyFilter.evaluation_due`, the one the
        # simulator's task keeps): this loop checks that task independently.
        if not 0.0 <= t - at < 0.05:
            at = t
            pending = (t + delay, sf.evaluate(q, qd, t, scene.obstacles, 1.0, q_goal=goal))
        q, qd = arm().step(q, qd, tau, DT)
    np.testing.assert_array_equal(np.array(qs), np.asarray(r.q))
    assert np.mean(evading[:-1]) == pytest.approx(r.metrics["safety_evasion_fraction"], abs=1e-12)
    assert np.mean(evading) > 0.2
    in_tick = pf.simulate(rising_disk_scene())
    assert not np.array_equal(np.asarray(in_tick.q)[-1], np.asarray(r.q)[-1])


def test_evaluation_due_is_the_schedule_of_every_0_05_s() -> None:
    """`SafetyFilter.evaluation_due(last, t)`: due the first time (last NaN), then once
    0.05 s have passed, or when time went back; the ticks it picks from a 1 kHz loop are the
    written-out rule's."""
    due = pf.SafetyFilter.evaluation_due
    assert due(float("nan"), 0.0) and due(float("nan"), 3.2)
    assert not due(1.0, 1.0) and not due(1.0, 1.049) and due(1.0, 1.05) and due(1.0, 0.999)
    assert due(np.float64(0.0), 1) and not due(0, np.float64(0.01))
    with pytest.raises(pf.InputTypeError, match="last"):
        due("0", 0.1)  # type: ignore[arg-type]

    def ticks(rule: Callable[[float, float], bool]) -> list[int]:
        picked, at = [], float("nan")
        for k in range(1000):
            if rule(at, k * DT):
                picked.append(k)
                at = k * DT
        return picked

    written = ticks(lambda last, t: not 0.0 <= t - last < 0.05)
    assert ticks(due) == written and written[:3] == [0, 50, 100] and len(written) > 15


def test_a_deferring_filter_without_deliveries_never_evades_and_bad_velocities_are_refused() -> None:
    """On the rising-disk run's own states, where the in-tick filter evades, a deferring one
    without deliveries never does; a delivered velocity is tracked from the next call."""
    scene = rising_disk_scene()
    r = pf.simulate(scene)
    settings = {k: v for k, v in (scene.safety or {}).items() if k != "enabled"}
    in_tick = pf.SafetyFilter(arm(), **settings)
    deferring = pf.SafetyFilter(arm(), **(settings | {"evaluation_delay": 0.0}))
    goal = np.asarray(scene.to_dict()["goal"]["q"], float)
    evaded = 0
    for k in range(0, len(r.t) - 1):
        q, qd, t = np.asarray(r.q)[k], np.asarray(r.qdot)[k], float(np.asarray(r.t)[k])
        g = arm().gravity(q)
        evaded += in_tick.filter(g, q, qd, t, scene.obstacles, 1.0, q_goal=goal)[1]["evading"]
        assert not deferring.filter(g, q, qd, t, scene.obstacles, 1.0, q_goal=goal)[1]["evading"], k
    assert evaded > 1000
    deferring.deliver([0.3, -0.2])
    _, report = deferring.filter(g, q, qd, t + DT, scene.obstacles, 1.0, q_goal=goal)
    assert report["evading"]
    with pytest.raises(pf.InputError, match=r"velocity\[1\]"):
        deferring.deliver([0.0, float("nan")])
    with pytest.raises(pf.ScenarioError, match="evaluation_delay"):
        scene.replace({"safety.evaluation_delay": 0.05})


def test_the_preset_evades_by_the_space_time_search_unless_told_otherwise() -> None:
    """The preset's run is the space-time search's (the same trajectory as asking for it),
    and the constant-velocity search gives another one: the key reaches the filter."""
    scene = rising_disk_scene()
    runs = {k: pf.simulate(scene.replace({"safety.evasion_search": k}) if k else scene)
            for k in (None, "space_time", "velocities")}
    np.testing.assert_array_equal(np.asarray(runs[None].q), np.asarray(runs["space_time"].q))
    assert not np.array_equal(np.asarray(runs[None].q)[-1], np.asarray(runs["velocities"].q)[-1])


def test_return_search_leads_out_of_a_park_the_straight_course_leaves_the_arm_in() -> None:
    """The arm folded beside Case 2's box with its goal across it (a pose two_movers scenes
    park in after an escape), the movers gone: with return's straight course only the
    fuzzy law keeps the arm more than 1 rad from its goal (1.28 rad at 20 s with the tuned
    gains; 2.03 rad, parked, with the preset's defaults before them); the preset's return
    search leads it round to the goal."""
    d = rising_disk_scene().to_dict()
    d["obstacles"] = [o for o in d["obstacles"] if "motion" not in o]
    d["start"], d["goal"] = {"q": [2.17, 2.38]}, {"q": [1.2, 0.34]}
    d["sim"]["duration"] = 20.0
    scene = pf.Scenario.from_dict(d)
    planned = pf.simulate(scene).metrics
    straight = pf.simulate(scene.replace({"safety.return_search": "straight"})).metrics
    assert planned["success"] and not planned["collided"], planned["stop_reason"]
    assert planned["safety_evasion_fraction"] > 0.1
    assert not straight["success"] and straight["final_error"] > 1.0, straight["stop_reason"]
    assert straight["safety_evasion_fraction"] == 0.0


def test_nothing_near_leaves_the_torque_alone_and_a_near_mover_changes_it() -> None:
    sf = pf.SafetyFilter(arm())
    tau, report = sf.filter((20.0, -5.0), (0.3, 0.2), (0.0, 0.0))
    np.testing.assert_array_equal(tau, [20.0, -5.0])
    assert report == {"active": False, "infeasible": False, "barrier_min": np.inf, "evading": False}
    # A disk 3 cm below link 2's tip, closing at 0.5 m/s, while the nominal torque drives
    # the tip down into it: the filter holds it back.
    q = np.array([0.0, 0.0])  # the arm hangs straight down; the tip at (0, -1.79)
    tip = arm().tip(q)
    disk = pf.Disk((tip[0] + 0.05 + 0.03 + 0.1, tip[1]), 0.1,
                   motion=pf.Motion.constant_velocity((-0.5, 0.0)))
    sf.reset()
    pushed = []
    for k in range(3):
        tau, report = sf.filter((0.0, 20.0), q, (0.0, 0.0), k * DT, [disk])
        pushed.append((tau, report))
    tau, report = pushed[-1]
    assert report["active"] and tau[1] < 20.0
    assert report["barrier_min"] < 0.05


def run(sf: pf.SafetyFilter, disk: pf.Obstacle) -> list[tuple[list[float], dict[str, Any]]]:
    out = []
    for k in range(5):
        tau, rep = sf.filter((0.0, 30.0), (0.0, 0.1 * k), (0.0, 1.0), k * DT, [disk])
        out.append((tau.tolist(), rep))
    return out


def test_reset_and_copies_start_a_fresh_run_with_the_same_settings() -> None:
    disk = pf.Disk((0.25, -1.75), 0.1, motion=pf.Motion.constant_velocity((-0.5, 0.0)))
    sf = pf.SafetyFilter(arm(), margin=0.03, sweep_time=0.5, q2_range=(-2.4, 2.4))
    first = run(sf, disk)
    assert first[0] != first[1]  # the history matters
    sf.reset()
    assert run(sf, disk) == first
    copy = pickle.loads(pickle.dumps(sf))
    assert copy == sf and copy != pf.SafetyFilter(arm())
    assert run(copy, disk) == first
    assert copy.settings["margin"] == 0.03 and copy.q2_range == (-2.4, 2.4)
    assert copy.arm.torque_limits == LIMITS


@pytest.mark.parametrize(
    "kwargs, error, key",
    [
        ({"margin": -1.0}, pf.ArmError, "margin"),
        ({"k0": float("nan")}, pf.InputError, "k0"),
        ({"torque_bound": (0.0, 1.0)}, pf.ArmError, "torque_bound[0]"),
        ({"q2_range": (1.0, 0.0)}, pf.ArmError, "q2.max"),
        ({"joint_range": "yes"}, pf.InputTypeError, "joint_range"),
        ({"return_clearance": -0.1}, pf.ArmError, "return_clearance"),
        ({"return_clearance": float("inf")}, pf.InputError, "return_clearance"),
        ({"evasion_search": "astar"}, pf.InputError, "evasion_search"),
        ({"evasion_search": 3}, pf.InputTypeError, "evasion_search"),
        ({"return_search": "planned"}, pf.InputError, "return_search"),
        ({"return_search": 1.0}, pf.InputTypeError, "return_search"),
        ({"evaluation_delay": -0.001}, pf.ArmError, "evaluation_delay"),
        ({"evaluation_delay": 0.05}, pf.ArmError, "evaluation_delay"),
        ({"evaluation_delay": float("nan")}, pf.InputError, "evaluation_delay"),
        ({"arm": 3}, pf.InputTypeError, "arm"),
    ],
)
def test_bad_settings_name_the_key(kwargs: dict[str, Any], error: type, key: str) -> None:
    with pytest.raises(error, match=key.replace("[", r"\[")):
        pf.SafetyFilter(**({"arm": arm()} | kwargs))


def test_bad_tick_input_names_the_argument() -> None:
    sf = pf.SafetyFilter(arm())
    with pytest.raises(pf.InputError, match="tau"):
        sf.filter((np.nan, 0.0), (0.0, 0.0), (0.0, 0.0))
    with pytest.raises(pf.InputError, match="sensing_range"):
        sf.filter((0.0, 0.0), (0.0, 0.0), (0.0, 0.0), sensing_range=-1.0)
    with pytest.raises(TypeError):
        sf.filter((0.0, 0.0), (0.0, 0.0), (0.0, 0.0), 0.0, [3])


def test_return_drives_the_arm_to_a_clear_goal_only_when_it_is_on() -> None:
    """``return_clearance`` (with evasion on): the straight joint-space course to a goal the
    rollout finds clear is tracked; off, the nominal torque (gravity alone here) is kept."""
    a = arm()
    goal = np.array([1.2, 0.1])

    def run(sf: pf.SafetyFilter) -> tuple[float, bool]:
        q, qd = np.array([0.2, 0.4]), np.zeros(2)
        evaded = False
        for k in range(6000):
            tau, report = sf.filter(a.gravity(q), q, qd, k * DT, [], 1.0, q_goal=goal)
            evaded |= report["evading"]
            q, qd = a.step(q, qd, tau, DT)
        return float(np.abs(goal - q).sum()), evaded

    off = run(pf.SafetyFilter(a, evasion_horizon=3.0))
    on = run(pf.SafetyFilter(a, evasion_horizon=3.0, return_clearance=0.1))
    assert off == (pytest.approx(1.3), False)
    assert on[1] and on[0] < 0.35, on


def test_the_robust_filter_is_the_one_a_robust_scenario_runs_and_a_keyword_overrides_one_setting() -> None:
    """``SafetyFilter.robust(arm)`` holds exactly the settings a ``preset = "robust"``
    scenario's filter runs with (its tuned ones, not the constructor's generic defaults); a
    keyword changes that setting only, and None keeps the preset's."""
    scene = rising_disk_scene()
    used = scene.safety
    assert used is not None
    robust = pf.SafetyFilter.robust(arm()).settings
    assert robust == used
    assert robust["k0"] != pf.SafetyFilter(arm()).settings["k0"]
    wider = pf.SafetyFilter.robust(arm(), margin=0.06, k1=None).settings
    assert wider == {**used, "margin": 0.06}
    with pytest.raises(pf.ArmError, match="margin"):
        pf.SafetyFilter.robust(arm(), margin=-1.0)
    for bogus in (0.1, None):
        with pytest.raises(TypeError, match="bogus"):
            pf.SafetyFilter.robust(arm(), bogus=bogus)  # type: ignore[call-arg]
