"""pyfuzzy.tune: finds the optimum of a synthetic objective, the same seed gives the same
answer, a resumed study ends where an uninterrupted run does, the Pareto front is the set
of non-dominated candidates, and bad spaces are rejected by name."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Sequence

import pytest

import pyfuzzy as pf

cma = pytest.importorskip("cma")

from pyfuzzy.tune import Space, pareto_front, tune  # noqa: E402


def tiny_scenes() -> list[pf.Scenario]:
    s = pf.paper_scenario("1b")
    return [pf.with_changes(s, sim={"duration": 0.05})]


def test_the_tuner_finds_the_optimum_of_a_synthetic_objective() -> None:
    def objective(metrics: Sequence[dict[str, Any]], params: dict[str, Any]) -> float:
        assert len(metrics) == 1 and "success" in metrics[0] and metrics[0]["duration"] == 0.05
        k = params["controller.K"]
        return (k[0] - 22.0) ** 2 / 100 + (k[1] - 41.0) ** 2 / 900 + (params["controller.kd"] - 9.0) ** 2 / 10

    space = {"controller.K": [(5.0, 30.0), (30.0, 100.0)], "controller.kd": (2.0, 20.0)}
    r = tune(space, tiny_scenes(), objective=objective, budget=240, seed=3)
    k = r.best_params["controller.K"]
    assert abs(k[0] - 22.0) < 0.5 and abs(k[1] - 41.0) < 1.5
    assert abs(r.best_params["controller.kd"] - 9.0) < 0.3
    assert r.best["kind"] == "fuzzy" and r.best["K"] == pytest.approx(k)
    assert r.best_so_far()[-1] == r.best_score <= r.start["score"]


def test_rule_consequents_tune_by_their_indexed_keys_from_the_scenes_table() -> None:
    """One cell of joint 2's table (row SP, column CL) and one of joint 1's: the start is
    the scene's own table (Table 2's values, not the box centre), the optimum is found,
    and ``best`` is the whole table with only those cells changed."""
    from pyfuzzy.fit import TABLE_2

    table = [[list(map(float, r)) for r in TABLE_2] for _ in range(2)]
    base = {"kind": "fuzzy", "table": table}
    space = {"controller.table[1][3][2]": (-0.5, 0.5), "controller.table[0][0][5]": (-0.5, 0.5)}

    def objective(metrics: Sequence[dict[str, Any]], params: dict[str, Any]) -> float:
        return (params["controller.table[1][3][2]"] - 0.17) ** 2 + (params["controller.table[0][0][5]"] + 0.23) ** 2

    r = tune(space, tiny_scenes(), objective=objective, budget=120, seed=1, base=base)
    assert r.start["params"] == pytest.approx(
        {"controller.table[1][3][2]": TABLE_2[3][2], "controller.table[0][0][5]": TABLE_2[0][5]}, abs=1e-12)
    assert abs(r.best_params["controller.table[1][3][2]"] - 0.17) < 0.01
    assert abs(r.best_params["controller.table[0][0][5]"] + 0.23) < 0.01
    want = [[row[:] for row in t] for t in table]
    want[1][3][2] = r.best_params["controller.table[1][3][2]"]
    want[0][0][5] = r.best_params["controller.table[0][0][5]"]
    assert r.best["table"] == want
    # The tuned table runs as a controller.
    assert pf.simulate(pf.with_changes(tiny_scenes()[0], replace=True, controller=r.best)).metrics["ticks"] > 0


def bowl_k(metrics: Sequence[dict[str, Any]], params: dict[str, Any]) -> float:
    k = params["controller.K"]
    return (k[0] - 12.0) ** 2 + (k[1] - 80.0) ** 2


def test_same_seed_same_answer_and_another_seed_searches_elsewhere() -> None:
    space = {"controller.K": [(5.0, 30.0), (30.0, 100.0)]}
    scenes = tiny_scenes()
    a = tune(space, scenes, bowl_k, budget=12, seed=1)
    b = tune(space, scenes, bowl_k, budget=12, seed=1)
    c = tune(space, scenes, bowl_k, budget=12, seed=2)
    assert [r["unit"] for r in a.rows] == [r["unit"] for r in b.rows]
    assert a.best == b.best
    assert [r["unit"] for r in a.rows[1:]] != [r["unit"] for r in c.rows[1:]]


def bowl(metrics: Sequence[dict[str, Any]], params: dict[str, Any]) -> float:
    """Synthetic: the run's final error plus a bowl in the gains (distinct scores)."""
    k = params["controller.K"]
    return metrics[0]["final_error"] + (k[0] - 12.0) ** 2 + (k[1] - 80.0) ** 2 / 10 + params["controller.d_a"]


def test_a_resumed_study_ends_where_an_uninterrupted_run_does(tmp_path: Path) -> None:
    space = {"controller.K": [(5.0, 30.0), (30.0, 100.0)], "controller.d_a": (0.05, 0.3)}
    scenes = tiny_scenes()
    full = tune(space, scenes, bowl, budget=28, seed=5, popsize=7)
    assert full.stopped is None and len(full.rows) == 1 + 28
    study = tmp_path / "study.jsonl"
    tune(space, scenes, bowl, budget=14, seed=5, popsize=7, study=study)  # "interrupted" after 2 generations
    lines = study.read_text().splitlines()
    assert len(lines) == 1 + 1 + 2 and json.loads(lines[0])["seed"] == 5
    resumed = tune(space, scenes, bowl, budget=28, seed=5, popsize=7, study=study)
    assert [r["unit"] for r in resumed.rows] == [r["unit"] for r in full.rows]
    assert [r["score"] for r in resumed.rows] == [r["score"] for r in full.rows]
    assert resumed.best == full.best
    assert len(study.read_text().splitlines()) == 1 + 1 + 4
    # Another seed against the same file is refused by name.
    with pytest.raises(pf.InputError, match="seed"):
        tune(space, scenes, bowl, budget=28, seed=6, popsize=7, study=study)


def test_history_pareto_and_plots(tmp_path: Path) -> None:
    pytest.importorskip("pandas")
    r = tune({"controller.K": [(5.0, 30.0), (30.0, 100.0)]}, tiny_scenes(), budget=6, seed=0)
    h = r.history
    assert list(h["candidate"]) == list(range(len(r.rows)))
    assert {"controller.K[0]", "controller.K[1]", "score", "collision_rate"} <= set(h.columns)
    assert len(r.pareto) >= 1
    r.plot_convergence(tmp_path / "c.png")
    r.plot_pareto(tmp_path / "p.png")
    assert (tmp_path / "c.png").stat().st_size > 0 and (tmp_path / "p.png").stat().st_size > 0


def test_pareto_front_is_the_non_dominated_set() -> None:
    pts = [(0.0, 5.0), (0.1, 3.0), (0.0, 6.0), (0.2, 3.0), (0.3, 1.0), (0.1, 2.0), (0.0, 5.0)]
    front = pareto_front(pts)
    assert front == [0, 5, 4]
    for i in range(len(pts)):
        dominated = any(
            pts[j][0] <= pts[i][0] and pts[j][1] <= pts[i][1] and pts[j] != pts[i] for j in range(len(pts))
        )
        assert (i in front) == (not dominated and pts.index(pts[i]) == i)


def test_bad_spaces_and_arguments_are_rejected_by_name() -> None:
    with pytest.raises(pf.InputError, match="controller.K"):
        Space({"controller.K": (5.0, 1.0)})
    with pytest.raises(pf.InputError, match="log"):
        Space({"controller.K": (0.0, 1.0, "log")})
    with pytest.raises(pf.InputError, match="dotted"):
        Space({"controller..K": (1.0, 2.0)})
    with pytest.raises(pf.InputError, match="space"):
        Space({})
    with pytest.raises(pf.InputError, match="budget"):
        tune({"controller.K": (5.0, 30.0)}, tiny_scenes(), budget=0)
    with pytest.raises(pf.ScenarioError, match="nonsense"):
        tune({"controller.nonsense": (5.0, 30.0)}, tiny_scenes(), budget=2)


@pytest.mark.parametrize("run", ["fit", "tune"])
def test_fit_and_tune_reject_bad_scenes_with_the_same_messages(run: str) -> None:
    def call(scenes: Any) -> Any:
        if run == "fit":
            return pf.fit_rule_base("harmonic", scenes)
        return tune({"controller.K": (5.0, 30.0)}, scenes, budget=2)

    with pytest.raises(pf.InputError, match=r"^`scenes` must hold at least one Scenario$"):
        call([])
    with pytest.raises(pf.InputTypeError, match=r"^`scenes\[1\]` must be a Scenario, got str$"):
        call([pf.paper_scenario("1a"), "1b"])


def test_a_dask_client_gives_the_same_result_as_local_threads() -> None:
    distributed = pytest.importorskip("distributed")
    space = {"controller.K": [(5.0, 30.0), (30.0, 100.0)]}
    scenes = [pf.with_changes(pf.paper_scenario("2"), sim={"duration": 0.3})]
    local = tune(space, scenes, bowl_k, budget=12, seed=4)
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None) as client:
        remote = tune(space, scenes, bowl_k, budget=12, seed=4, client=client)
    assert [r["unit"] for r in remote.rows] == [r["unit"] for r in local.rows]
    assert [r["metrics"] for r in remote.rows] == [r["metrics"] for r in local.rows]


def test_a_one_coordinate_space_tunes_even_on_a_flat_objective() -> None:
    """cma cannot run a 1-D problem (its step-size limits raise once sigma outgrows the
    bounds, which a flat objective provokes): the tuner pads an ignored coordinate."""
    def objective(metrics: Sequence[dict[str, Any]], params: dict[str, Any]) -> float:
        return (params["controller.kd"] - 9.0) ** 2

    r = tune({"controller.kd": (2.0, 20.0)}, tiny_scenes(), objective=objective, budget=60, seed=3)
    assert abs(r.best_params["controller.kd"] - 9.0) < 0.05
    assert list(r.history.columns).count("controller.kd") == 1
    flat = tune({"controller.kd": (2.0, 20.0)}, tiny_scenes(), objective=lambda m, p: 1.0, budget=40, seed=0)
    assert len(flat.history) > 1 and flat.best_score == 1.0
    assert flat.history["controller.kd"].between(2.0, 20.0).all()
