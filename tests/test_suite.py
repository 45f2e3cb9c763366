"""The scene benchmark suite (pyfuzzy.suite, ``pyfuzzy suite``): seeded families, valid
scenes, speeds in range, a table whose counts add up, and a CLI that checks its outputs
before it runs. Small counts: every test runs in seconds."""

from __future__ import annotations

import csv
import math
import os
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy.suite import families as fam
from pyfuzzy.suite import report
from pyfuzzy.suite.rng import SplitMix64, scene_seed

FAMILIES = list(fam.FAMILY_NAMES)


def test_splitmix64_is_the_reference_generator():
    # Steele, Lea and Flood's SplitMix64 from seed 0: the published first outputs (the
    # same generator as arm_dyn's scene_gen.rs).
    g = SplitMix64(0)
    assert [g.next_u64() for _ in range(3)] == [0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F]
    u = SplitMix64(5).random()
    assert 0.0 <= u < 1.0


@pytest.mark.parametrize("family", FAMILIES)
def test_a_seed_gives_the_same_scenes_and_other_seeds_differ(family):
    a = fam.generate(family, 3, seed=11)
    b = fam.generate(family, 3, seed=11)
    c = fam.generate(family, 3, seed=12)
    assert [s.data for s in a] == [s.data for s in b]
    assert [s.seed for s in a] == [s.seed for s in b]
    assert all(x.data != y.data for x, y in zip(a, c))
    # Scene i does not depend on how many scenes are asked for.
    assert fam.generate(family, 1, seed=11)[0].data == a[0].data
    # Scenes within one family differ from each other.
    assert len({repr(s.data["obstacles"]) + repr(s.data["start"]) for s in a}) == 3


def test_scene_seeds_separate_families_and_indices():
    seeds = {scene_seed(1, f, i) for f in FAMILIES for i in range(50)}
    assert len(seeds) == 50 * len(FAMILIES)


@pytest.mark.parametrize("family", FAMILIES)
def test_every_generated_scene_is_valid_and_collision_free_at_start_and_goal(family):
    arm = pf.TwoLinkArm.paper()
    for s in fam.generate(family, 4, seed=3):
        scn = s.scenario()  # validates (ScenarioError otherwise)
        assert fam.check_scene(s.data) is None
        assert scn.arm.torque_limits == fam.TORQUE_LIMITS
        lim = scn.to_dict()["limits"]["q2"]
        assert (lim["min"], lim["max"]) == (-2.6, 2.6)
        obstacles = scn.obstacles
        statics = [o for o in obstacles if o.motion.kind == "static"]
        movers = [o for o in obstacles if o.motion.kind != "static"]
        assert (len(movers) > 0) == s.moving
        assert min(arm.link_clearances(scn.start, obstacles, 0.0)) >= fam.START_MARGIN
        if statics:
            assert min(arm.link_clearances(scn.goal, statics, 0.0)) >= fam.GOAL_MARGIN
        duration = scn.sim["duration"]
        if movers:
            assert min(arm.link_clearances(scn.goal, movers, duration)) >= fam.GOAL_MARGIN
            # Every mover has left the reach before the end of the run.
            for o in movers:
                p = o.position_at(duration - fam.AFTER_EXIT + 1e-6)
                assert math.hypot(*p) > arm.reach + o.bounding_radius
        assert abs(scn.start[1]) <= 2.4 and abs(scn.goal[1]) <= 2.4


@pytest.mark.parametrize("family", ["rising", "crossing", "two_movers"])
@pytest.mark.parametrize("speed", [(0.1, 0.2), (0.35, 0.35), (0.5, 0.6)])
def test_speeds_land_in_the_requested_range(family, speed):
    scenes = fam.generate(family, 5, seed=2, speed=speed)
    for s in scenes:
        assert speed[0] <= s.speed <= speed[1]
        movers = [o for o in s.scenario().obstacles if o.motion.kind != "static"]
        speeds = [math.hypot(*o.motion.velocity_at(0.0)) for o in movers]
        assert all(speed[0] - 1e-12 <= v <= speed[1] + 1e-12 for v in speeds)
        assert math.isclose(max(speeds), s.speed, abs_tol=1e-12)


def test_static_families_have_no_movers_and_ignore_the_speed_range():
    for family in ("clutter", "narrow_gap", "goal_near_obstacle"):
        a = fam.generate(family, 2, seed=5, speed=(0.1, 0.2))
        b = fam.generate(family, 2, seed=5, speed=(0.5, 0.6))
        assert [s.data for s in a] == [s.data for s in b]
        assert all(s.speed == 0.0 and not s.moving for s in a)


def test_clutter_moves_the_paper_obstacles_by_at_most_0_15_m():
    base = {"disk": [(-1.3, 0.25)], "box": [(0.739, -1.531), (1.3, 0.5)]}
    for s in fam.generate("clutter", 10, seed=9):
        for o in s.data["obstacles"]:
            d = min(math.dist(o["center"], c) for c in base[o["shape"]])
            assert d <= 0.15 + 1e-4


def test_bad_arguments_are_refused_by_name():
    with pytest.raises(pf.InputError) as e:
        fam.generate("spiral", 1)
    assert e.value.param == "family"
    with pytest.raises(pf.InputError) as e:
        fam.generate("rising", 1, speed=(0.5, 0.1))
    assert e.value.param == "speed"
    with pytest.raises(pf.InputError) as e:
        fam.generate("rising", 1, speed=(-0.1, 0.1))
    assert e.value.param == "speed"
    with pytest.raises(pf.InputTypeError):
        fam.generate("rising", 1, speed="fast")
    with pytest.raises(pf.InputError) as e:
        fam.generate("rising", -1)
    assert e.value.param == "count"
    with pytest.raises(pf.InputError) as e:
        pf.suite(count=1, controllers=["fuzzy", "nope"])
    assert e.value.param == "controllers"


def test_generation_gives_up_after_max_attempts_with_the_reason():
    # At 1 mm/s no mover leaves the reach within the longest duration: every draw fails.
    with pytest.raises(pf.InputError) as e:
        fam.generate("rising", 1, speed=(0.001, 0.001), max_attempts=7)
    assert e.value.param == "max_attempts"
    assert "7 draws" in str(e.value) and "rising" in str(e.value)


@pytest.fixture(scope="module")
def small_suite():
    return pf.suite(families=["clutter", "rising", "goal_near_obstacle"], count=3, seed=1,
                    controllers=["fuzzy", "pd_gravity", "harmonic"], jobs=2, progress=False)


def test_the_table_counts_add_up_per_the_definitions(small_suite):
    res = small_suite
    assert len(res.records) == 3 * 3 * 3
    assert len(res.rows) == 3 * 3
    for row in res.rows:
        runs = [r for r in res.records if r.family == row["family"] and r.controller == row["controller"]]
        assert row["n"] == len(runs) == 3
        assert sum(row[o] for o in pf.suite.OUTCOMES) == row["n"]
        pct = sum(row[k] for k in ("success_pct", "collision_pct", "self_collision_pct", "stall_pct",
                                   "time_limit_pct", "diverged_pct", "not_built_pct"))
        assert math.isclose(pct, 100.0)
        assert row["goal_reached"] == sum(r.outcome == "goal_reached" for r in runs)
        assert math.isclose(row["success_pct"], 100.0 * row["goal_reached"] / row["n"])
        ok = [r.metrics["time_to_goal"] for r in runs if r.outcome == "goal_reached"]
        if ok:
            srt = sorted(ok)
            mid = (srt[(len(srt) - 1) // 2] + srt[len(srt) // 2]) / 2
            assert math.isclose(row["median_time_to_goal_s"], mid)
        else:
            assert row["median_time_to_goal_s"] is None
        ran = [r for r in runs if r.outcome != "not_built"]
        if ran:
            assert row["min_clearance_m"] == min(r.metrics["min_clearance"] for r in ran)
            steps = [r.metrics["max_torque_step"] for r in ran]
            assert min(steps) <= row["p99_torque_step_Nm"] <= max(steps)
            assert row["compute_per_tick_us"] > 0
        if row["goal_reached"] < row["n"]:
            assert row["main_failure"]  # a limit is shown with its reason


def test_runs_are_deterministic_and_the_same_scenes_serve_every_controller(small_suite):
    again = pf.suite(families=["rising"], count=3, seed=1, controllers=["fuzzy"], jobs=1, progress=False)
    first = [r for r in small_suite.records if r.family == "rising" and r.controller == "fuzzy"]
    assert [(r.outcome, r.metrics) for r in again.records] == [(r.outcome, r.metrics) for r in first]
    by_scene = {}
    for r in small_suite.records:
        by_scene.setdefault((r.family, r.index), set()).add((r.seed, r.speed))
    assert all(len(v) == 1 for v in by_scene.values())


def test_markdown_has_a_section_per_family_and_a_line_per_controller(small_suite):
    md = small_suite.markdown()
    for f in ("clutter", "rising", "goal_near_obstacle"):
        assert f"### {f}" in md
    assert md.count("| fuzzy |") == 3 and md.count("| harmonic |") == 3


def test_speed_bins_pool_runs_by_their_fastest_obstacle(small_suite):
    bins = report.speed_bins(small_suite.records)
    for c, rows in bins.items():
        assert sum(n for _, n, _, _ in rows) == sum(r.controller == c for r in small_suite.records)
        assert rows[0][0] == 0.0  # the static families
        for b, _n, s, k in rows:
            assert 0.0 <= s <= 1.0 and 0.0 <= k <= 1.0
            assert b == 0.0 or math.isclose((b / report.SPEED_BIN) % 1.0, 0.5)


def test_cli_writes_the_table_csv_and_png(tmp_path, capsys):
    from pyfuzzy.cli import main

    out = tmp_path / "out"
    code = main(["suite", "--families", "crossing", "--count", "1", "--controllers", "fuzzy,khatib",
                 "--seed", "4", "--out", str(out), "--jobs", "2", "--no-progress"])
    assert code == 0
    text = capsys.readouterr().out
    assert "### crossing" in text and "| khatib |" in text
    with (out / "table.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["controller"] for r in rows] == ["fuzzy", "khatib"]
    assert all(int(r["n"]) == 1 for r in rows)
    with (out / "runs.csv").open() as f:
        assert len(list(csv.DictReader(f))) == 2
    assert (out / "speed.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_exported_scenes_run_as_the_suite_ran_them(small_suite, tmp_path, capsys):
    from pyfuzzy.cli import main

    code = main(["suite", "--families", "clutter,rising,goal_near_obstacle", "--count", "3", "--seed", "1",
                 "--controllers", "fuzzy,pd_gravity,harmonic", "--export", str(tmp_path / "scenes")])
    assert code == 0
    assert "wrote 27 scenarios" in capsys.readouterr().out
    for r in small_suite.records:
        path = tmp_path / "scenes" / r.controller / r.family / f"{r.index:03d}.toml"
        if r.outcome == "not_built":  # the same reason, from the file
            with pytest.raises(pf.ScenarioError, match=re.escape(r.reason.split(": ")[-1][:40])):
                pf.simulate(pf.load_scenario(path))
            continue
        res = pf.simulate(pf.load_scenario(path))
        assert str(res.metrics["stop_reason"]) == r.outcome, path
        assert res.metrics["ticks"] == r.metrics["ticks"], path
        assert res.metrics["min_clearance"] == r.metrics["min_clearance"], path


@pytest.mark.skipif(os.geteuid() == 0 if hasattr(os, "geteuid") else False,
                    reason="root can write anywhere; the file-in-the-way case below still runs")
def test_cli_refuses_an_unwritable_directory_before_running(tmp_path, capsys):
    from pyfuzzy.cli import main

    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        assert main(["suite", "--count", "1", "--out", str(ro / "x")]) == 2
    finally:
        ro.chmod(0o700)
    assert "--out" in capsys.readouterr().err


def test_cli_refuses_an_output_path_that_is_a_file_before_running(tmp_path, capsys, monkeypatch):
    from pyfuzzy import suite as suite_module
    from pyfuzzy.cli import main

    calls = []
    monkeypatch.setattr(suite_module, "suite", lambda *a, **k: calls.append(1))
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    assert main(["suite", "--count", "1", "--out", str(blocker)]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and str(blocker) in err
    # table.csv is a directory in the way: refused as well, before anything runs.
    out = tmp_path / "out"
    (out / "table.csv").mkdir(parents=True)
    assert main(["suite", "--count", "1", "--out", str(out)]) == 2
    assert "table.csv" in capsys.readouterr().err
    assert calls == []


def test_pf_suite_is_the_function_and_the_subpackage():
    assert callable(pf.suite)
    assert pf.suite.families is fam
    from pyfuzzy.suite import suite as fn

    assert callable(fn) and fn is not pf.suite


def _published_best(name: str) -> dict[str, Any]:
    """The best candidate of ``docs/img/{name}.json`` (an output of ``benchmarks/tune_suite.py``)."""
    import json

    return json.loads((Path(__file__).parent.parent / "docs" / "img" / f"{name}.json").read_text())["best"]


def _runs_as_the_preset_with(name: str, tables: dict[str, dict[str, Any]], family: str) -> None:
    """The suite controller ``name`` is the robust preset with ``tables``' [controller] and
    [safety] tables, is available, and runs a scene of ``family`` with its filter on."""
    from pyfuzzy.suite.controllers import CONTROLLERS, available

    spec = CONTROLLERS[name]
    assert spec.controller == tables["controller"] and spec.controller["preset"] == "robust"
    assert spec.extra == {"safety": tables["safety"]}
    assert available(spec) is None
    scene = fam.generate(family, 1, seed=5)[0]
    res = pf.simulate(scene.scenario(spec.controller, {"record": False, "duration": 1.0}, spec.extra))
    assert res.metrics["safety_active_fraction"] is not None


def _tuned_keys(tables: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """A suite controller's tables as a tuning run's dotted keys, less the preset's name."""
    return {f"{section}.{k}": v for section, table in tables.items() for k, v in table.items()
            if (section, k) not in {("controller", "kind"), ("controller", "preset")}}


@pytest.mark.parametrize(("name", "constant", "published"), [
    ("robust_mined", "ROBUST_MINED", "tune_suite_mined"),
    ("robust_mined2", "ROBUST_MINED2", "tune_suite_mined2"),
    ("robust_mined3", "ROBUST_MINED3", "tune_suite_mined3"),
    ("robust_mined4", "ROBUST_MINED4", "tune_suite_mined4"),
    ("robust_one_round", "ROBUST_ONE_ROUND", "tune_suite_one_round"),
])
def test_a_mined_round_is_its_published_best_unrounded_and_runs(name: str, constant: str, published: str) -> None:
    """Each round of mined tuning (``robust_mined``, then each ``--start-from`` round, and the
    one round from the paper's gains on their mined scenes, ``robust_one_round``) carries
    exactly the best candidate of its ``docs/img/{published}.json`` (the set measured held
    out, so not rounded): every tuned key and nothing else beyond the preset, and builds."""
    from pyfuzzy.suite import controllers

    tables = getattr(controllers, constant)
    assert _tuned_keys(tables) == _published_best(published)
    _runs_as_the_preset_with(name, tables, "two_movers")


def test_robust_tuned_is_the_published_tuning_and_runs():
    """``robust_tuned`` carries the best candidate of ``docs/img/tune_suite_before_evasion.json``
    (the output of ``benchmarks/tune_suite.py`` before evasion was among its coordinates)
    rounded to 4 significant digits, and builds."""
    from pyfuzzy.suite.controllers import ROBUST_TUNED

    r4 = lambda v: [float(f"{x:.4g}") for x in v] if isinstance(v, list) else float(f"{v:.4g}")  # noqa: E731
    for key, v in _published_best("tune_suite_before_evasion").items():
        section, _, name = key.partition(".")
        assert ROBUST_TUNED[section][name] == r4(v), key
    _runs_as_the_preset_with("robust_tuned", ROBUST_TUNED, "rising")


def test_the_robust_presets_defaults_are_round_3s_published_best_and_the_untuned_set_is_the_paper_law_and_generic_filter():
    """``preset = "robust"`` with no other key runs exactly round 3's best candidate
    (``docs/img/tune_suite_mined3.json``), gains and filter, so ``robust`` and
    ``robust_mined3`` are one controller (bit-identical runs); ``robust_untuned`` (the defaults
    before) is the paper preset's gains with the filter behind another controller's defaults."""
    from pyfuzzy.suite.controllers import CONTROLLERS, ROBUST_UNTUNED

    base = pf.paper_scenario("2").to_dict()
    robust = pf.Scenario.from_dict({**base, "controller": {"kind": "fuzzy", "preset": "robust"}})
    gains, safety = robust.controller().gains, robust.safety
    assert safety is not None
    for key, v in _published_best("tune_suite_mined3").items():
        section, _, name = key.partition(".")
        got = (gains if section == "controller" else safety)[name]
        assert got == ([v, v] if name == "d_a" and not isinstance(v, list) else v), key
    assert pf.FuzzyController.robust().gains == gains
    for scene in fam.generate("two_movers", 3, seed=7, speed=(0.3, 0.5)):
        a, b = (pf.simulate(CONTROLLERS[n].on(scene.scenario())) for n in ("robust", "robust_mined3"))
        np.testing.assert_array_equal(np.asarray(a.q), np.asarray(b.q))
        assert a.metrics == b.metrics

    paper = pf.FuzzyController().gains
    untuned = ROBUST_UNTUNED["controller"]
    for name in ("K", "Df", "kd", "lookahead"):
        assert untuned[name] == paper[name], name
    assert [untuned["d_a"]] * 2 == paper["d_a"]
    generic = pf.Scenario.from_dict({**base, "controller": {"kind": "pd_gravity"}, "safety": {}}).safety
    assert generic is not None
    assert {k: generic[k] for k in ("k0", "k1", "margin")} == {k: ROBUST_UNTUNED["safety"][k] for k in ("k0", "k1", "margin")}
    # The limit files traced with the untuned defaults pin the same tables (their runs are
    # bit-identical to before the tuned set: benchmarks/trajectory_hashes.py).
    pinned = pf.shipped_scenarios()["limits/squeeze_rising_disk_box"]
    d = pf.load_scenario(pinned).to_dict()
    assert {k: v for k, v in d["controller"].items() if k != "kind"} == {
        k: ([v, v] if k == "d_a" else v) for k, v in untuned.items() if k != "kind"}
    assert d["safety"] == ROBUST_UNTUNED["safety"]
