"""Scenes from objects and dotted overrides.

Laws: objects and TOML are two spellings of one scenario (constructor -> to_toml ->
from_toml == constructor; every shipped scenario taken apart into objects and put back
together == the original); `simulate`/`simulate_batch` take what `Scenario` takes;
`Scenario.replace` changes exactly the addressed key, validates again, and its errors name
the override and its value, never the base file.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import pyfuzzy as pf

SHIPPED = sorted(pf.shipped_scenarios().items())


def _objects_of(s: pf.Scenario) -> dict[str, Any]:
    """The scenario's parts as objects (plus the plain settings)."""
    d = s.to_dict()
    return {
        "name": s.name,
        "description": s.description,
        "arm": s.arm,
        "controller": s.controller(),
        "start": {"q": s.start, "qdot": s.start_qdot},
        "goal": s.goal,
        "obstacles": s.obstacles,
        "sim": d.get("sim"),
        "limits": d.get("limits"),
        "safety": d.get("safety"),
    }


@pytest.mark.parametrize("name,path", SHIPPED, ids=[n for n, _ in SHIPPED])
def test_a_shipped_scenario_rebuilt_from_its_objects_equals_the_original(name: str, path: Any) -> None:
    s = pf.load_scenario(path)
    back = pf.Scenario(**_objects_of(s))
    assert back == s
    assert pf.Scenario.from_toml(back.to_toml()) == s


def test_constructor_to_toml_from_toml_round_trip() -> None:
    arm = pf.TwoLinkArm.paper().with_friction((0.1, 0.2))
    ctrl = pf.FuzzyController(arm, K=(20, 70))
    obstacles = [
        pf.Disk((0.9, -1.2), 0.15, motion=pf.Motion.constant_velocity((0.0, 0.3)), name="ball"),
        pf.Box((-1.3, 0.5), (0.25, 0.08), angle=0.2),
        pf.Polygon([[0.0, 0.0], [0.3, 0.0], [0.0, 0.3]], center=(1.4, 1.2)),
    ]
    s = pf.Scenario(arm=arm, controller=ctrl, obstacles=obstacles, start=(1.0, 0.3), goal=(-1.0, 0.3),
                    sim={"duration": 2.0}, limits={"torque_filter_time_constant": 0.01}, name="mine")
    assert s.source is None and s.name == "mine"
    assert s.arm == arm and s.controller() == ctrl and s.obstacles == obstacles
    assert s.obstacle_names == ["ball", None, None]
    for again in (pf.Scenario.from_toml(s.to_toml()), pf.Scenario.from_dict(s.to_dict())):
        assert again == s
    # the dict spelling of the same scene is the same scenario
    d = pf.Scenario(arm={"friction": [0.1, 0.2]}, controller={"kind": "fuzzy", "K": [20, 70]},
                    obstacles=[o.__reduce__()[1][0] for o in obstacles], start={"q": [1.0, 0.3]},
                    goal={"q": [-1.0, 0.3]}, sim={"duration": 2.0},
                    limits={"torque_filter_time_constant": 0.01}, name="mine")
    assert d == s


def test_an_arm_that_is_not_the_papers_is_written_by_its_coefficients() -> None:
    arm = pf.TwoLinkArm.from_physical(masses=(2.0, 1.5), lengths=(0.9, 0.8))
    s = pf.Scenario(arm=arm, controller="pd_gravity", start=(0.3, 0.2), goal=(0.5, 0.1))
    assert 'preset = "coefficients"' in s.to_toml()
    assert s.arm == arm and pf.Scenario.from_toml(s.to_toml()) == s


def test_the_arm_of_a_controller_object_is_the_scenarios_unless_given() -> None:
    arm = pf.TwoLinkArm.paper().with_gravity(5.0)
    s = pf.Scenario(controller=pf.PdGravity(arm), start=(0.3, 0.2), goal=(0.5, 0.1))
    assert s.arm == arm
    with pytest.raises(pf.ScenarioError, match="another arm") as e:
        pf.Scenario(arm=pf.TwoLinkArm.paper(), controller=pf.PdGravity(arm), start=(0.3, 0.2), goal=(0.5, 0.1))
    assert e.value.param == "controller"


def test_constructor_errors_name_the_key() -> None:
    with pytest.raises(pf.ScenarioError, match=r"obstacles\[1\]\.radius") as e:
        pf.Scenario(controller="fuzzy", start=(1.0, 0.3), goal=(-1.0, 0.3),
                    obstacles=[pf.Disk((2, 2), 0.1), {"shape": "disk", "center": [2, -2], "radius": -1}])
    assert e.value.param == "obstacles[1].radius" and str(e.value).startswith("Scenario()")
    with pytest.raises(pf.ScenarioError, match="controller"):
        pf.Scenario(start=(1.0, 0.3), goal=(-1.0, 0.3))
    with pytest.raises(pf.ScenarioError, match="unsupported value"):
        pf.Scenario(controller="fuzzy", start=(1.0, 0.3), goal=(-1.0, 0.3), sim={"duration": object()})


def test_simulate_and_batch_take_what_scenario_takes() -> None:
    kw: dict[str, Any] = dict(controller=pf.FuzzyController(), start=(1.0, 0.3), goal=(-1.0, 0.3),
                              obstacles=[pf.Disk((-0.5, -1.6), 0.12)], sim={"duration": 0.5})
    ref = pf.simulate(pf.Scenario(**kw))
    assert pf.simulate(kw) == ref
    assert pf.simulate_batch([kw, pf.Scenario(**kw)], threads=2) == [ref, ref]
    with pytest.raises(TypeError, match=r"scenarios\[1\]"):
        pf.simulate_batch([kw, 3])
    with pytest.raises(pf.ScenarioError, match=r"scenarios\[0\]: goal"):
        pf.simulate_batch([{"controller": "fuzzy", "start": (1.0, 0.3)}])


# ----------------------------------------------------------------------------- replace


def test_replace_changes_only_the_addressed_keys() -> None:
    base = pf.paper_scenario("2")
    new = base.replace({"obstacles[2].motion.velocity": (0, 0.5), "controller.K": (20, 70), "sim.duration": 5})
    assert base == pf.paper_scenario("2")  # unchanged
    d, nd = base.to_dict(), new.to_dict()
    assert nd["obstacles"][2]["motion"]["velocity"] == [0, 0.5]
    assert nd["controller"]["K"] == [20, 70] and new.sim["duration"] == 5.0
    nd["obstacles"][2]["motion"]["velocity"] = d["obstacles"][2]["motion"]["velocity"]
    nd["controller"].pop("K")
    nd["sim"].pop("duration")
    d.get("sim", {}).pop("duration", None)
    assert pf.Scenario.from_dict(nd) == pf.Scenario.from_dict(d)
    assert new.source is None


def test_replace_accepts_objects_none_and_append() -> None:
    base = pf.paper_scenario("1a")
    n = len(base.obstacles)
    added = base.replace({f"obstacles[{n}]": pf.Disk((2.0, 2.0), 0.1, name="far")})
    assert len(added.obstacles) == n + 1 and added.obstacle_names[-1] == "far"
    assert added.replace({f"obstacles[{n}]": None}) == base
    pd = base.replace({"controller": pf.PdGravity(kp=3.0)})
    assert pd.controller() == pf.PdGravity(kp=3.0)
    back = pd.replace({"controller": base.to_dict()["controller"]})
    assert back == base
    assert "substeps" not in base.to_dict().get("sim", {})
    assert base.replace({"sim.substeps": 2}).replace({"sim.substeps": None}) == base
    assert base.replace({"sim.substeps": 2}) != base


def test_replace_errors_name_the_override_and_value_not_the_file() -> None:
    base = pf.paper_scenario("2")
    assert base.source is not None
    file = str(base.source)
    with pytest.raises(pf.ScenarioError) as e:
        base.replace({"obstacles[2].motion.velocity": (0.0, float("nan"))})
    msg = str(e.value)
    assert "obstacles[2].motion.velocity" in msg and "nan" in msg and file not in msg
    assert e.value.param == "obstacles[2].motion.velocity"
    # a static obstacle has no velocity to change: the missing kind is blamed on the override
    with pytest.raises(pf.ScenarioError, match=r"kind") as e:
        base.replace({"obstacles[0].motion.velocity": (0.0, 0.5)})
    assert e.value.param == "obstacles[0].motion.velocity"
    n = len(base.obstacles)
    with pytest.raises(pf.ScenarioError, match=rf"index 7 is out of range: the scenario has {n} obstacles") as e:
        base.replace({"obstacles[7].radius": 0.2})
    assert e.value.param == "obstacles[7].radius"
    with pytest.raises(pf.ScenarioError, match=r"sim\.durration.*unknown|unknown.*durration"):
        base.replace({"sim.durration": 5})
    with pytest.raises(pf.ScenarioError, match="not an override key"):
        base.replace({"sim..duration": 5})
    with pytest.raises(pf.ScenarioError, match=r"controller\.K.*= -1"):
        base.replace({"controller.K": -1})
    with pytest.raises(pf.ScenarioError, match="not a table"):
        base.replace({"sim.duration.x": 1})
    with pytest.raises(TypeError, match="mapping"):
        base.replace([("sim.duration", 1)])  # type: ignore[arg-type]


def test_replace_of_an_unaddressed_check_lists_the_overrides() -> None:
    base = pf.paper_scenario("1a")
    q = base.start
    tip = pf.TwoLinkArm.paper().tip(q)
    with pytest.raises(pf.ScenarioError, match=r"start\.q.*after the overrides obstacles\[0\]\.center"):
        base.replace({"obstacles[0].center": tuple(np.asarray(tip, dtype=float))})


def test_with_changes_takes_the_same_road() -> None:
    base = pf.paper_scenario("2")
    assert pf.with_changes(base, sim={"duration": 5.0}) == base.replace({"sim.duration": 5.0})
    pd = pf.with_changes(base, replace=True, controller={"kind": "pd_gravity"})
    assert pd.controller_kind == "pd_gravity"
    with pytest.raises(pf.ScenarioError) as e:
        pf.with_changes(base, sim={"duration": -1.0})
    assert str(base.source) not in str(e.value) and "sim.duration" in str(e.value)


def _self_containing() -> list:
    x: list = []
    x.append(x)
    return x


def _deep(n: int) -> list:
    x: list = [pf.Disk((0.9, -1.2), 0.15)]
    for _ in range(n):
        x = [x]
    return x


@pytest.mark.parametrize("make", [_self_containing, lambda: _deep(50_000)], ids=["self", "deep"])
def test_every_conversion_path_has_the_one_depth_bound(make) -> None:
    """Scenario(...), Scenario.replace, simulate(dict) and simulate_batch(dicts) read objects
    through the one bounded walk: a deep or self-containing value is a ScenarioError naming
    the key, never a stack overflow."""
    kw = dict(controller="fuzzy", start=(1.0, 0.3), goal=(-1.0, 0.3))
    calls = {
        "constructor": lambda: pf.Scenario(obstacles=make(), **kw),
        "override": lambda: pf.paper_scenario("2").replace({"obstacles": make()}),
        "dict": lambda: pf.simulate({"obstacles": make(), **kw}),
        "batch": lambda: pf.simulate_batch([{"obstacles": make(), **kw}], progress=False),
    }
    for what, call in calls.items():
        with pytest.raises(pf.ScenarioError) as info:
            call()
        assert info.value.kind == "Parse", what
        assert info.value.param.startswith("obstacles[0]"), (what, info.value.param)
        assert "nested deeper than 64" in str(info.value), what
