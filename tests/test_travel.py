"""Everything travels: every public class of the native module pickles, deep-copies and
compares (==) by value, also across a `spawn` process pool; Scenario and SimResult round
trip bit for bit (NaN and inf inside arrays kept).

The list of classes is the module's own (``_native.__all__``): a new class without a
sample here, or without pickling, fails ``test_every_public_class_has_a_sample``.
"""

from __future__ import annotations

import copy
import inspect
import math
import multiprocessing
import pickle
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy import _native

DISK = pf.Disk((1.2, 0.9), 0.2, name="rock")


def _short(case: str, duration: float = 1.0, **sim: Any) -> pf.Scenario:
    d = pf.paper_scenario(case).to_dict()
    d["sim"] = {**d.get("sim", {}), "duration": duration, **sim}
    return pf.Scenario.from_dict(d)


# One or more samples per concrete class (factories: built fresh in each test).
SAMPLES: dict[str, list[Callable[[], Any]]] = {
    "Triangle": [lambda: pf.Triangle(-1.0, 0.0, 1.0)],
    "Trapezoid": [lambda: pf.Trapezoid(0.0, 1.0, 2.0, 3.0)],
    "LeftShoulder": [lambda: pf.LeftShoulder(0.0, 1.0)],
    "RightShoulder": [lambda: pf.RightShoulder(0.0, 1.0)],
    "Singleton": [lambda: pf.Singleton(0.5)],
    "Gaussian": [lambda: pf.Gaussian(0.0, 0.3)],
    "Evaluation": [
        lambda: pf.paper_fis(1.5, 0.05, 0.15).evaluate_with_weights(0.3, -0.02),
        lambda: pf.RuleList([[pf.Triangle(0, 1, 2)]], [((0,), 1.0)]).evaluate_with_weights(9.0),
    ],
    "SugenoGrid": [
        lambda: pf.paper_fis(1.5, 0.05, 0.15).to_grid(),
        lambda: pf.SugenoGrid([pf.Triangle(-1, 0, 1)], [pf.Gaussian(0, 1)], [[2.5]], fallback=-1.0),
    ],
    "RuleList": [
        lambda: pf.RuleList(
            [[pf.Triangle(-1, 0, 1), pf.Triangle(0, 1, 2)], [pf.Gaussian(0, 1)]],
            [((0, None), 1.0), ((1, 0), (0.5, [1.0, -2.0]))],
            tnorm="min",
            fallback=0.25,
        )
    ],
    "PaperFis": [lambda: pf.PaperFis(1.5, 0.05, 0.15, fallback=0.5)],
    "TwoLinkArm": [
        pf.TwoLinkArm.paper,
        lambda: pf.TwoLinkArm.paper().with_gravity(3.7).with_torque_limits((40.0, math.inf)).with_radius(0.07),
        lambda: pf.TwoLinkArm.from_physical(masses=(2.0, 1.5), lengths=(0.8, 0.7), friction=(0.1, 0.2)),
        lambda: pf.TwoLinkArm.from_coefficients(a1=3.0, a2=0.4, a3=0.5, a4=0.6, b1=2.0, b2=0.5, lengths=(1.0, 0.9)),
    ],
    "Motion": [
        pf.Motion.static,
        lambda: pf.Motion.constant_velocity((0.0, 0.3)),
        lambda: pf.Motion.waypoints([0.0, 1.0, 3.0], [[0.0, 0.0], [1.0, 0.5], [1.0, 1.0]]),
        lambda: pf.Motion.circular((0.1, 0.2), 0.5, -1.5, phase=0.3),
    ],
    "Disk": [lambda: DISK, lambda: pf.Disk((0.0, -1.5), 0.1, motion=pf.Motion.constant_velocity((0.2, 0.0)))],
    "Box": [lambda: pf.Box((1.0, 0.5), (0.25, 0.08), angle=0.3, name="shelf")],
    "Polygon": [lambda: pf.Polygon([[0.0, 0.0], [0.3, 0.0], [0.0, 0.3]], center=(1.0, 1.0))],
    "Separation": [lambda: DISK.point_separation((0.0, 0.0)), lambda: DISK.point_separation((1.2, 0.9))],
    "LinkProximity": [lambda: pf.TwoLinkArm.paper().sense((1.0, 0.3), [DISK])[0]],
    "JointDistance": [lambda: pf.TwoLinkArm.paper().link_distances((1.0, 0.3), [DISK]).joints[0]],
    "LinkDistances": [
        lambda: pf.TwoLinkArm.paper().link_distances((1.0, 0.3), [DISK]),
        lambda: pf.TwoLinkArm.paper().link_distances((1.0, 0.3), []),
    ],
    "ControlOutput": [
        lambda: pf.FuzzyController().control((1.0, 0.3), (0.0, 0.0), (-1.0, 0.3), obstacles=[DISK]),
        lambda: pf.PdGravity().control((1.0, 0.3), (0.0, 0.0), (-1.0, 0.3)),
    ],
    "FuzzyController": [pf.FuzzyController, lambda: pf.FuzzyController(pf.TwoLinkArm.paper().with_gravity(5.0), K=(20, 70), kp=1.0)],
    "PdGravity": [lambda: pf.PdGravity(kp=(3.0, 6.0))],
    "Khatib": [lambda: pf.Khatib(eta=0.01)],
    "Harmonic": [lambda: pf.Harmonic([DISK], (-1.0, 0.3), grid=24, t=0.5)],
    "SafetyFilter": [pf.SafetyFilter, lambda: pf.SafetyFilter(
        pf.TwoLinkArm.paper().with_torque_limits((150.0, 40.0)), margin=0.03, sweep_time=1.0, q2_range=(-2.0, 2.5))],
    "Scenario": [lambda: pf.paper_scenario("2"), lambda: pf.paper_scenario("1a")],
    "SimResult": [lambda: pf.simulate(_short("2"))],
    "Engine": [lambda: pf.Engine.paper(1.5, 0.05, 0.15)],
}

# Bases that are never instantiated themselves: their subclasses carry the samples.
ABSTRACT = {"Membership", "Obstacle", "Controller"}


def _public_classes() -> list[type]:
    return [
        obj
        for name in _native.__all__
        if inspect.isclass(obj := getattr(_native, name)) and not issubclass(obj, BaseException)
    ]


def _samples() -> list[tuple[str, Callable[[], Any]]]:
    return [(name, f) for name, fs in SAMPLES.items() for f in fs]


def test_every_public_class_has_a_sample() -> None:
    """A class added to the native module must be added to SAMPLES (and so must travel)."""
    names = {c.__name__ for c in _public_classes()}
    assert names - ABSTRACT - set(SAMPLES) == set()
    for base in ABSTRACT:
        for sub in getattr(_native, base).__subclasses__():
            assert sub.__name__ in SAMPLES


@pytest.mark.parametrize("name,make", _samples(), ids=[n for n, _ in _samples()])
def test_pickle_and_deepcopy_round_trip_equal(name: str, make: Callable[[], Any]) -> None:
    obj = make()
    assert type(obj).__name__ == name
    for proto in (2, pickle.HIGHEST_PROTOCOL):
        back = pickle.loads(pickle.dumps(obj, protocol=proto))
        assert type(back) is type(obj)
        assert back == obj
    assert copy.deepcopy(obj) == obj
    assert copy.copy(obj) == obj
    assert repr(copy.deepcopy(obj)) == repr(obj)


@pytest.mark.parametrize("name,make", _samples(), ids=[n for n, _ in _samples()])
def test_equality_is_by_value_and_hash_follows_it(name: str, make: Callable[[], Any]) -> None:
    a, b = make(), make()
    assert a == b and not (a != b)
    assert a != object() and a != None  # noqa: E711
    if isinstance(a, pf.Membership):
        assert hash(a) == hash(b)  # memberships hash by their parameters
    else:
        with pytest.raises(TypeError):
            hash(a)


@pytest.mark.parametrize(
    "a,b",
    [
        (lambda: pf.TwoLinkArm.paper(), lambda: pf.TwoLinkArm.paper().with_gravity(9.0)),
        (lambda: pf.Disk((1, 1), 0.2), lambda: pf.Disk((1, 1), 0.2, name="x")),
        (lambda: pf.FuzzyController(), lambda: pf.FuzzyController(K=(16, 70))),
        (lambda: pf.FuzzyController(), lambda: pf.PdGravity()),
        (lambda: pf.Harmonic([DISK], (-1, 0.3), grid=24), lambda: pf.Harmonic([DISK], (-1, 0.3), grid=24, t=1.0)),
        (lambda: pf.paper_scenario("1a"), lambda: pf.paper_scenario("1b")),
        (lambda: pf.simulate(_short("2", 0.5)), lambda: pf.simulate(_short("2", 0.6))),
        (lambda: pf.Triangle(0, 1, 2), lambda: pf.Triangle(0, 1, 3)),
        (lambda: pf.PaperFis(1.5, 0.05, 0.15), lambda: pf.PaperFis(1.5, 0.05, 0.2)),
        (lambda: pf.paper_fis(1.5, 0.05, 0.15).to_grid(), lambda: pf.paper_fis(1.5, 0.05, 0.2).to_grid()),
    ],
)
def test_different_values_compare_unequal(a: Callable[[], Any], b: Callable[[], Any]) -> None:
    assert a() != b()


def _bits(x: np.ndarray) -> bytes:
    return np.ascontiguousarray(x, dtype=np.float64).tobytes()


def test_sim_result_round_trips_bit_for_bit_with_nan_and_inf() -> None:
    r = pf.simulate(_short("2", 0.5, sensing_range=0.2))
    assert np.isnan(r.V).any() and np.isinf(r.d).any()  # the law has no V; d is inf when unsensed
    back = pickle.loads(pickle.dumps(r))
    for name in ("t", "q", "qdot", "tau", "tau_command", "e", "observed_e", "d", "tip", "tip_speed",
                 "tip_clearance", "clearances", "potential", "V", "final_q", "final_qdot"):
        assert _bits(getattr(back, name)) == _bits(getattr(r, name)), name
    assert back.metrics == r.metrics and back.controller == r.controller
    assert back.scenario == r.scenario and back.scenario is not None
    assert back.scenario.to_toml() == r.scenario.to_toml()


def test_scenario_round_trips_bit_for_bit() -> None:
    s = pf.paper_scenario("2")
    back = pickle.loads(pickle.dumps(s))
    assert back == s and back.to_toml() == s.to_toml() and back.source == s.source
    assert _bits(back.start) == _bits(s.start) and _bits(back.goal) == _bits(s.goal)
    # A run of the copy is the run of the original, bit for bit.
    assert pf.simulate(_short("2", 0.3)) == pf.simulate(pickle.loads(pickle.dumps(_short("2", 0.3))))


def test_a_restored_controller_computes_the_same_torques() -> None:
    for make in (pf.FuzzyController, pf.PdGravity, pf.Khatib, lambda: pf.Harmonic([DISK], (-1.0, 0.3), grid=24)):
        c = make()
        back = pickle.loads(pickle.dumps(c))
        for q in ((1.0, 0.3), (0.2, -0.4)):
            a = c.torque(q, (0.1, -0.2), (-1.0, 0.3), obstacles=[DISK])
            b = back.torque(q, (0.1, -0.2), (-1.0, 0.3), obstacles=[DISK])
            assert _bits(a) == _bits(b)


def test_exceptions_pickle_with_their_fields() -> None:
    with pytest.raises(pf.ArmError) as info:
        pf.Disk((0.0, 0.0), -1.0)
    back = pickle.loads(pickle.dumps(info.value))
    assert type(back) is pf.ArmError and str(back) == str(info.value)
    assert (back.kind, back.param, back.value) == ("NotPositive", "radius", -1.0)


def test_a_bad_state_is_a_clear_error() -> None:
    with pytest.raises(TypeError, match="TwoLinkArm"):
        pf.TwoLinkArm._from_state({"preset": "nope"})  # type: ignore[attr-defined]
    with pytest.raises(pf.ArmError, match="radius"):
        pf.Obstacle._from_state({"shape": "disk", "center": [0.0, 0.0], "radius": -1.0})  # type: ignore[attr-defined]


def _roundtrip_in_child(obj: Any) -> Any:
    return obj


def test_objects_cross_a_spawn_process_pool() -> None:
    objs = [f() for _, f in _samples()]
    scenes = [_short("2", 0.3), _short("1b", 0.3)]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        back = list(pool.map(copy.copy, objs))
        runs = list(pool.map(pf.simulate, scenes))
    for a, b in zip(objs, back):
        assert type(a) is type(b) and a == b
    for s, r in zip(scenes, runs):
        assert r == pf.simulate(s)


COLUMNS = ("t", "q", "qdot", "tau", "tau_command", "e", "observed_e", "d", "tip", "tip_speed",
           "tip_clearance", "clearances", "potential", "V", "final_q", "final_qdot")


def test_scenarios_and_results_cross_a_spawn_pool_bit_for_bit() -> None:
    """A Scenario and a SimResult sent to a `spawn` child and back, and a result computed
    in the child, are the local ones bit for bit (every column's bytes, NaN and inf
    included; the scenario's TOML and its start/goal bytes)."""
    scenes = [_short("2", 0.4, sensing_range=0.2),
              pf.Scenario(controller=pf.Khatib(), start=(1.0, 0.3), goal=(-1.0, 0.3),
                          obstacles=[DISK], sim={"duration": 0.4})]
    local = [pf.simulate(s) for s in scenes]
    assert np.isinf(local[0].d).any() and np.isnan(local[0].V).any()
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        scenes_back = list(pool.map(copy.copy, scenes))
        results_back = list(pool.map(copy.copy, local))
        results_child = list(pool.map(pf.simulate, scenes))
    for s, b in zip(scenes, scenes_back):
        assert b == s and b.to_toml() == s.to_toml() and b.source == s.source
        assert _bits(b.start) == _bits(s.start) and _bits(b.goal) == _bits(s.goal)
    for r, b, c in zip(local, results_back, results_child):
        for other in (b, c):
            assert other == r and other.metrics == r.metrics and other.controller == r.controller
            assert other.scenario == r.scenario
            for name in COLUMNS:
                assert _bits(getattr(other, name)) == _bits(getattr(r, name)), name
