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


# --- issue 13: `sweep --controller harmonic`, streamed rows, Ctrl-C


def test_harmonic_sweep_fits_the_goal_ball_it_was_failing_on(tmp_path, capsys):
    # Seeds 1 and 3 failed with the default eps = 0.4 (the goal sink does not dominate /
    # a C-obstacle is inside the goal ball): a key the user never set.
    for seed in (1, 3):
        scene = pf.random_scene(seed, controller="harmonic", sim={"duration": 0.2})
        with pytest.raises(pf.ArmError) as info:
            pf.Harmonic(scene.obstacles, scene.goal, scene.arm)
        assert info.value.param == "eps"
        fitted, eps = sweep.fit_harmonic_eps(scene)
        assert eps is not None and eps < 0.4 and fitted.to_dict()["controller"]["eps"] == eps
        pf.Harmonic(fitted.obstacles, fitted.goal, fitted.arm, eps=eps)  # builds
        assert pf.simulate(fitted).metrics["final_time"] > 0
        # The largest such eps of the halving sequence: twice it fails.
        with pytest.raises(pf.ArmError):
            pf.Harmonic(scene.obstacles, scene.goal, scene.arm, eps=2 * eps)
    fuzzy = pf.random_scene(1, sim={"duration": 0.2})
    assert sweep.fit_harmonic_eps(fuzzy) == (fuzzy, None)
    path = tmp_path / "h.csv"
    assert main(["sweep", "--controller", "harmonic", "--count", "4", "--duration", "0.3",
                 "--csv", str(path), "--no-progress"]) == 0
    rows = list(csv.DictReader(path.open()))
    assert [r["controller"] for r in rows] == ["harmonic"] * 4
    assert rows[0]["harmonic_eps"] != "" and rows[1]["harmonic_eps"] == ""  # seed 2 fits as is
    assert "eps was reduced in 2 of 4" in capsys.readouterr().out


def test_interrupted_sweep_keeps_its_rows_and_exits_130(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    path = tmp_path / "big.csv"
    # SIGINT at its default in the child, however this test run was started (a shell
    # without job control starts background jobs with it ignored).
    p = subprocess.Popen([sys.executable, "-m", "pyfuzzy", "sweep", "--count", "100000",
                          "--duration", "1", "--csv", str(path), "--threads", "2"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if path.exists() and path.read_text().count("\n") > 1 + sweep.CHUNK:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 130, err
    text = path.read_text()
    assert text.endswith("\n")
    rows = list(csv.DictReader(text.splitlines()))
    # Every row written before the signal is kept, complete, in seed order.
    assert len(rows) >= sweep.CHUNK
    assert [int(r["seed"]) for r in rows] == list(range(1, len(rows) + 1))
    assert all(r["stop_reason"] for r in rows)
    assert "interrupted after" in err and str(path) in err
