"""Studies (pyfuzzy.study): scenes from axes of overrides, results as a table, a metric
against a parameter with one line per controller."""

import math

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy.study import Study, StudyResults, flatten_metrics, plot_metric, to_dataframe

pd = pytest.importorskip("pandas")

PNG = b"\x89PNG\r\n\x1a\n"


def _short(scn, duration=1.0):
    return pf.with_changes(scn, sim={"duration": duration, "record": False})


@pytest.fixture(scope="module")
def runs():
    """Case 2 with the disk at three speeds under two controllers, built with with_changes
    (independent of grid) and their parameters."""
    base = _short(pf.paper_scenario("2"), 3.0)
    scenes, params = [], []
    for kind in ("fuzzy", "pd_gravity"):
        for v in (0.1, 0.3, 0.5):
            data = base.to_dict()
            data["obstacles"][2]["motion"]["velocity"] = [0.0, v]
            data["controller"] = {"kind": kind}
            scenes.append(pf.Scenario.from_dict(data))
            params.append({"speed": v, "controller": {"fuzzy": "fuzzy", "pd_gravity": "PD"}[kind]})
    results = pf.simulate_batch(scenes, progress=False)
    return scenes, params, StudyResults(results, params)


def test_grid_is_the_product_of_its_axes_each_scene_its_replace(runs):
    base = _short(pf.paper_scenario("2"), 3.0)
    axes = {
        "obstacles[2].motion.velocity": {0.1: (0.0, 0.1), 0.3: (0.0, 0.3), 0.5: (0.0, 0.5)},
        "controller": [{"kind": "fuzzy"}, {"kind": "pd_gravity"}],
        "sim.duration": [2.0, 3.0],
    }
    study = pf.grid(base, axes)
    assert len(study) == 3 * 2 * 2 and study.axes == tuple(axes)
    # First axis slowest; every scene is exactly base.replace of its point.
    i = 0
    for speed, vel in axes["obstacles[2].motion.velocity"].items():
        for ctrl in axes["controller"]:
            for dur in axes["sim.duration"]:
                change = {"obstacles[2].motion.velocity": vel, "controller": ctrl, "sim.duration": dur}
                assert study[i] == base.replace(change)
                assert study.params[i] == {"obstacles[2].motion.velocity": speed,
                                           "controller": ctrl["kind"], "sim.duration": dur}
                assert study.overrides[i] == change
                i += 1
    assert study[0].to_dict()["obstacles"][2]["motion"]["velocity"] == [0.0, 0.1]
    # The runs of the hand-built fixture are the grid's runs (same scenes, same results).
    scenes, params, results = runs
    part = pf.grid(base, {"controller": [{"kind": "fuzzy"}, {"kind": "pd_gravity"}],
                          "obstacles[2].motion.velocity": {v: (0.0, v) for v in (0.1, 0.3, 0.5)}})
    assert list(part) == scenes
    df = to_dataframe(pf.simulate_batch(part, progress=False))
    assert list(df.columns[:2]) == ["controller", "obstacles[2].motion.velocity"]
    assert list(df["min_clearance"]) == [r.metrics["min_clearance"] for r in results]


def test_grid_errors_name_the_override_and_the_axis():
    base = pf.paper_scenario("2")
    with pytest.raises(pf.ScenarioError) as info:
        pf.grid(base, {"obstacles[7].motion.velocity": [(0.0, 0.1)]})
    assert "obstacles[7]" in str(info.value) and "paper_case2" not in str(info.value)
    with pytest.raises(pf.ScenarioError, match="Kx"):
        pf.grid(base, {"controller.Kx": [1.0]})
    with pytest.raises(pf.InputError) as info:
        pf.grid(base, {"sim.duration": []})
    assert info.value.param == "axes['sim.duration']"
    with pytest.raises(pf.InputTypeError):
        pf.grid(base, {"sim.duration": 5.0})
    with pytest.raises(pf.InputTypeError):
        pf.grid(base.to_dict(), {"sim.duration": [5.0]})
    assert len(pf.grid(base, {})) == 1  # no axis: the base alone


def test_a_study_pickles_with_its_parameters():
    import pickle

    study = pf.grid(_short(pf.paper_scenario("1b")), {"controller.K": {"soft": (10, 40), "hard": (20, 70)}})
    back = pickle.loads(pickle.dumps(study))
    assert list(back) == list(study) and back.params == study.params and back.axes == study.axes
    res = pf.simulate_batch(back, progress=False)
    again = pickle.loads(pickle.dumps(res))
    assert isinstance(again, StudyResults) and again.params == [{"controller.K": "soft"}, {"controller.K": "hard"}]


def test_a_study_through_simulate_batch_keeps_its_parameters(runs):
    scenes, params, results = runs
    study = Study(scenes, params)
    assert len(study) == 6 and study[1] is scenes[1] and list(study) == scenes
    part = study[2:4]
    assert isinstance(part, Study) and part.params == tuple(params[2:4])
    again = pf.simulate_batch(study, threads=1, progress=False)
    assert isinstance(again, StudyResults) and again.params == params
    for a, b in zip(again, results):  # the same runs, bit for bit
        assert a.metrics == b.metrics
        np.testing.assert_array_equal(a.final_q, b.final_q)
    assert not isinstance(pf.simulate_batch(list(study), progress=False), StudyResults)
    with pytest.raises(pf.InputError):
        Study(scenes, params[:1])


def test_flatten_metrics_splits_joints_and_tables():
    m = {"a": 1.0, "peak_torque": [3.0, 4.0], "stop": {"kind": "goal_reached", "time": 2.0},
         "collisions": [{"start": 0.1}], "none": None, "ok": True}
    assert flatten_metrics(m) == {"a": 1.0, "peak_torque_1": 3.0, "peak_torque_2": 4.0,
                                  "stop.kind": "goal_reached", "stop.time": 2.0,
                                  "collisions": [{"start": 0.1}], "none": None, "ok": True}


def test_one_row_per_run_with_parameters_first_and_every_metric(runs):
    scenes, params, results = runs
    df = to_dataframe(results)
    assert len(df) == len(results)
    assert list(df.columns[:4]) == ["speed", "controller", "scene", "stop_reason"]
    # Parameters keep their column (labels), the rest comes from each result, in order.
    assert list(df["controller"]) == ["fuzzy"] * 3 + ["PD"] * 3
    assert list(df["speed"]) == [0.1, 0.3, 0.5] * 2
    for i, r in enumerate(results):
        flat = flatten_metrics(r.metrics)
        assert df.loc[i, "stop_reason"] == r.metrics["stop_reason"]
        assert df.loc[i, "scene"] == scenes[i].name
        for k, v in flat.items():
            cell = df.loc[i, k]
            if v is None:
                assert cell is None or (isinstance(cell, float) and math.isnan(cell)), k
            elif isinstance(v, float):
                assert cell == v, k  # bit for bit, not approximately
            elif isinstance(v, (bool, int, str)):
                assert cell == v, k
    assert df["min_clearance"].dtype == np.float64 and "peak_torque_2" in df.columns
    # A plain list: no parameter columns, the controller's name.
    plain = to_dataframe(list(results))
    assert list(plain.columns[:3]) == ["scene", "controller", "stop_reason"]
    assert list(plain["controller"]) == ["fuzzy"] * 3 + ["pd_gravity"] * 3
    with pytest.raises(pf.InputError) as info:
        to_dataframe(list(results), params=params[:2])
    assert info.value.param == "params"
    with pytest.raises(pf.InputTypeError) as info:
        to_dataframe([results[0], "x"])
    assert info.value.param == "results[1]"


def test_plot_metric_one_line_per_controller_png_300_dpi_and_svg(runs, tmp_path):
    from PIL import Image

    _, _, results = runs
    df = to_dataframe(results)
    path = tmp_path / "speed.png"
    fig = plot_metric(df, x="speed", y="min_clearance", path=path)
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.lines}
    assert set(lines) == {"fuzzy", "PD"}
    for label, line in lines.items():
        want = df[df["controller"] == label].sort_values("speed")
        np.testing.assert_array_equal(line.get_xdata(), want["speed"].to_numpy())
        np.testing.assert_array_equal(line.get_ydata(), want["min_clearance"].to_numpy())
    assert ax.get_ylabel() == "minimum link clearance (m)" and ax.get_xlabel() == "speed"
    assert path.read_bytes().startswith(PNG)
    dpi = Image.open(path).info["dpi"]
    assert round(dpi[0]) == 300
    svg = path.with_suffix(".svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    # Repeats at one (controller, x) are averaged; booleans are rates.
    twice = pd.concat([df, df.assign(min_clearance=df["min_clearance"] + 1.0)])
    fig = plot_metric(twice, x="speed", y="min_clearance")
    line = {ln.get_label(): ln for ln in fig.axes[0].lines}["fuzzy"]
    np.testing.assert_allclose(line.get_ydata(), df[df["controller"] == "fuzzy"]["min_clearance"] + 0.5)
    fig = plot_metric(df, x="speed", y="success", by=None)
    assert len(fig.axes[0].lines) == 1 and fig.axes[0].get_ylabel() == "success rate"


def test_plot_metric_names_a_bad_column(runs):
    df = to_dataframe(runs[2])
    with pytest.raises(pf.InputError) as info:
        plot_metric(df, x="nope", y="min_clearance")
    assert info.value.param == "x" and "nope" in str(info.value)
    with pytest.raises(pf.InputError) as info:
        plot_metric(df, x="speed", y="min_clearance", aggregate="mode")
    assert info.value.param == "aggregate"
    with pytest.raises(pf.InputTypeError) as info:
        plot_metric(df, x="stop_reason", y="min_clearance")
    assert info.value.param == "x"


def test_the_speed_clearance_study_script_runs_on_the_public_api(tmp_path):
    """benchmarks/study_speed_clearance.py (issue 13's closing note), on a small grid: one
    row per (controller, speed), three controllers, the PNG and the table written."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "benchmarks" / "study_speed_clearance.py"
    if not script.is_file():
        pytest.skip("not run from a source checkout")
    r = subprocess.run([sys.executable, str(script), "--speeds", "0.0", "0.6", "--duration", "3",
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=600,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(tmp_path / "speed_clearance.csv")
    assert len(df) == 6 and sorted(set(df["controller"])) == ["Khatib", "PD + gravity", "fuzzy"]
    assert sorted(set(df["speed"])) == [0.0, 0.6]
    assert df["min_clearance"].notna().all()
    assert (tmp_path / "speed_clearance.png").read_bytes().startswith(PNG)
    assert (tmp_path / "speed_clearance.svg").is_file()
