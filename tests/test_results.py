"""Results outside the process: SimResult.to_dict() is JSON-safe (NaN -> None, +-inf ->
"inf" / "-inf"), SimResult.save(path) / pf.load_result(path) round-trip a result (every
column bit for bit, the metrics, the scenario) through a .npz file read without pickle."""

from __future__ import annotations

import json
import math
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy.results import COLUMNS

SENSING = 0.2  # m: the distance input is inf (nothing sensed) for most of the run


def _run(case: str = "2", duration: float = 0.5) -> pf.SimResult:
    s = pf.paper_scenario(case).replace({"sim.duration": duration,
                                         "sim.sensing_range": SENSING})
    return pf.simulate(s)


def _bits(x: Any) -> bytes:
    return np.ascontiguousarray(x, dtype=np.float64).tobytes()


def _walk(v: Any) -> list[Any]:
    if isinstance(v, dict):
        return [x for k in v for x in _walk(v[k])]
    if isinstance(v, list):
        return [x for item in v for x in _walk(item)]
    return [v]


def test_sim_result_columns_match_the_class() -> None:
    r = _run(duration=0.05)
    assert set(COLUMNS) == set(r.__reduce__()[1][0]["columns"])


def test_to_dict_is_json_with_allow_nan_false() -> None:
    r = _run()
    assert np.isnan(r.V).any() and np.isinf(r.d).any()  # the fuzzy law has no V; d is inf when unsensed
    d = r.to_dict()
    text = json.dumps(d, allow_nan=False)  # raises ValueError on any NaN or inf left
    back = json.loads(text)
    assert back == d
    assert set(d) == {"controller", "scenario", "metrics", "columns"}
    assert set(d["columns"]) == set(COLUMNS)
    # The rule: NaN -> None, +inf -> "inf", -inf -> "-inf"; finite floats exact.
    V = r.V.tolist()
    assert [None if math.isnan(x) else x for x in V] == d["columns"]["V"]
    flat_d = [x for row in r.d.tolist() for x in row]
    got = [x for row in d["columns"]["d"] for x in row]
    assert got == ["inf" if x == math.inf else "-inf" if x == -math.inf else x for x in flat_d]
    assert "inf" in got
    assert d["columns"]["q"] == r.q.tolist()
    assert d["controller"] == r.controller and d["metrics"]["success"] == r.metrics["success"]
    assert r.scenario is not None and pf.Scenario.from_dict(d["scenario"]) == r.scenario
    assert not any(isinstance(x, float) and not math.isfinite(x) for x in _walk(d))


def test_to_dict_of_free_space_metrics_has_no_infinity() -> None:
    s = pf.load_scenario(pf.shipped_scenarios()["free_space"]).replace({"sim.duration": 0.3})
    r = pf.simulate(s)
    assert r.metrics["min_clearance"] == math.inf  # nothing to clear: json.dumps wrote Infinity
    with pytest.raises(ValueError):
        json.dumps(r.metrics, allow_nan=False)
    d = r.to_dict(trajectory=False)
    assert d["metrics"]["min_clearance"] == "inf"
    assert set(d["columns"]) == {"final_q", "final_qdot"}
    json.dumps(d, allow_nan=False)


def test_save_and_load_round_trip_bit_for_bit(tmp_path: Path) -> None:
    r = _run()
    p = r.save(tmp_path / "run.npz")
    assert p == tmp_path / "run.npz" and p.is_file()
    back = pf.load_result(p)
    assert back == r
    for n in COLUMNS:
        assert _bits(getattr(back, n)) == _bits(getattr(r, n)), n
        assert getattr(back, n).shape == getattr(r, n).shape, n
    assert back.metrics == r.metrics and back.controller == r.controller
    assert back.scenario is not None and r.scenario is not None
    assert back.scenario == r.scenario and back.scenario.to_toml() == r.scenario.to_toml()
    assert back.scenario.source == r.scenario.source
    # Saved again, the same bytes of every entry (the file itself: zip timestamps differ).
    p2 = back.save(tmp_path / "again.npz")
    with np.load(p) as a, np.load(p2) as b:
        assert a.files == b.files
        for k in a.files:
            assert a[k].tobytes() == b[k].tobytes(), k


def test_save_keeps_the_name_and_any_scenario(tmp_path: Path) -> None:
    scn = pf.Scenario(controller=pf.PdGravity(), start=(1.0, 0.3), goal=(-1.0, 0.3),
                      obstacles=[pf.Disk((0.9, -1.2), 0.15, motion=pf.Motion.constant_velocity((0, 0.3)))],
                      sim={"duration": 0.2})
    r = pf.simulate(scn)
    p = r.save(tmp_path / "no_suffix")
    assert p.name == "no_suffix" and p.is_file() and not (tmp_path / "no_suffix.npz").exists()
    back = pf.load_result(str(p))
    assert back == r and back.scenario == scn and back.scenario is not None
    assert back.scenario.source is None


def test_results_of_a_batch_round_trip(tmp_path: Path) -> None:
    scenes = [pf.random_scene(s, moving_probability=0.5, sim={"duration": 0.3}) for s in range(4)]
    for i, r in enumerate(pf.simulate_batch(scenes, progress=False)):
        assert pf.load_result(r.save(tmp_path / f"{i}.npz")) == r


def test_a_changed_column_is_a_different_result(tmp_path: Path) -> None:
    """The round trip test can fail: == sees one changed bit."""
    r = _run(duration=0.1)
    p = r.save(tmp_path / "r.npz")
    with np.load(p) as data:
        entries = {k: data[k] for k in data.files}
    entries["q"] = entries["q"].copy()
    entries["q"][3, 1] = np.nextafter(entries["q"][3, 1], np.inf)
    with open(tmp_path / "changed.npz", "wb") as f:
        np.savez(f, **entries)
    assert pf.load_result(tmp_path / "changed.npz") != r


def test_unreadable_or_foreign_files_name_the_file(tmp_path: Path) -> None:
    missing = tmp_path / "missing.npz"
    with pytest.raises(pf.InputError, match="missing.npz"):
        pf.load_result(missing)
    junk = tmp_path / "junk.npz"
    junk.write_text("not a zip")
    with pytest.raises(pf.InputError, match="junk.npz"):
        pf.load_result(junk)
    other = tmp_path / "other.npz"
    np.savez(other, x=np.arange(3.0))
    with pytest.raises(pf.InputError, match=r"other\.npz.*not a saved pyfuzzy result"):
        pf.load_result(other)
    # An object array would need pickle to read: refused, never unpickled.
    r = _run(duration=0.05)
    p = r.save(tmp_path / "r.npz")
    with np.load(p) as data:
        entries = {k: data[k] for k in data.files}
    entries["metrics"] = np.array([{"a": 1}], dtype=object)
    with open(tmp_path / "pickled.npz", "wb") as f:
        np.savez(f, **entries)
    with pytest.raises(pf.InputError, match="pickled.npz"):
        pf.load_result(tmp_path / "pickled.npz")
    assert zipfile.is_zipfile(p)


def test_a_bad_scenario_inside_names_the_file(tmp_path: Path) -> None:
    r = _run(duration=0.05)
    p = r.save(tmp_path / "r.npz")
    with np.load(p) as data:
        entries = {k: data[k] for k in data.files}
    entries["scenario"] = np.array(str(entries["scenario"][()]).replace("radius = 0.15", "radius = -0.15"))
    for source in ("", str(entries["scenario_source"][()])):  # unset, and the shipped file's path
        entries["scenario_source"] = np.array(source)
        with open(tmp_path / "bad.npz", "wb") as f:
            np.savez(f, **entries)
        with pytest.raises(pf.ScenarioError, match=r"bad\.npz.*radius"):
            pf.load_result(tmp_path / "bad.npz")


def test_save_to_an_unwritable_path_is_an_input_error(tmp_path: Path) -> None:
    r = _run(duration=0.05)
    with pytest.raises(pf.InputError, match="missing"):
        r.save(tmp_path / "missing" / "r.npz")


def test_a_column_of_the_wrong_shape_is_refused(tmp_path: Path) -> None:
    r = _run(duration=0.05)
    p = r.save(tmp_path / "r.npz")
    with np.load(p) as data:
        entries = {k: data[k] for k in data.files}
    entries["q"] = entries["q"][:-1]
    with open(tmp_path / "short.npz", "wb") as f:
        np.savez(f, **entries)
    with pytest.raises(pf.InputError, match=r"short\.npz.*column `q`"):
        pf.load_result(tmp_path / "short.npz")
