"""Seeded random scenes (arm_dyn's scene_gen) and the sweep command."""

import csv

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy import sweep
from pyfuzzy.cli import main


def test_random_scene_is_seeded():
    a, b, c = pf.random_scene(7), pf.random_scene(7), pf.random_scene(8)
    assert a.name == "random_7"
    np.testing.assert_array_equal(a.start, b.start)
    np.testing.assert_array_equal(a.goal, b.goal)
    assert [repr(o) for o in a.obstacles] == [repr(o) for o in b.obstacles]
    assert not np.array_equal(a.start, c.start)
    assert 1 <= len(a.obstacles) <= 4
    assert a.data == a.to_dict() and a.data["name"] == "random_7"
    r1, r2 = pf.simulate(a), pf.simulate(b)
    np.testing.assert_array_equal(r1.q, r2.q)


def test_random_scene_settings():
    s = pf.random_scene(3, obstacles=(2, 2), box_probability=0.0, controller="pd_gravity",
                        sim={"duration": 1.0})
    assert s.controller_kind == "pd_gravity" and s.sim["duration"] == 1.0
    assert all(o.kind == "disk" for o in s.obstacles) and len(s.obstacles) <= 2
    moving = pf.random_scene(3, moving_probability=1.0)
    assert all(o.motion.kind == "constant_velocity" for o in moving.obstacles)
    with pytest.raises(pf.ArmError, match="box_probability"):
        pf.random_scene(1, box_probability=2.0)
    with pytest.raises(pf.ScenarioError, match="kind"):
        pf.random_scene(1, controller="magic")
    longer = pf.with_changes(s, sim={"duration": 2.0})
    assert longer.sim["duration"] == 2.0 and longer.controller_kind == "pd_gravity"


def test_scenarios_round_trip_through_toml(tmp_path):
    for s in (pf.random_scene(5, moving_probability=0.5), pf.paper_scenario("2")):
        back = pf.Scenario.from_toml(s.to_toml())
        assert back.name == s.name
        np.testing.assert_array_equal(pf.simulate(back).q, pf.simulate(s).q)
        p = pf.save_scenario(s, tmp_path / f"{s.name}.toml")
        assert pf.load_scenario(p).to_dict() == s.to_dict()


def test_sweep_summary_and_csv(tmp_path, capsys):
    path = tmp_path / "sweep.csv"
    assert main(["sweep", "--count", "6", "--seed", "11", "--csv", str(path), "--duration", "5",
                 "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "success_rate" in out and "collision_rate" in out
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == 6 and [int(r["seed"]) for r in rows] == list(range(11, 17))
    assert set(sweep.CSV_COLUMNS) == set(rows[0])
    s = sweep.summarize(pf.simulate_batch([pf.random_scene(i, sim={"duration": 2.0}) for i in range(3)],
                                          progress=False))
    assert s["scenes"] == 3 and 0.0 <= s["success_rate"] <= 1.0
