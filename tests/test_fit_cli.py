"""``pyfuzzy fit`` and ``pyfuzzy tune``: they run from the command line, write what they
say, the written [controller] tables load in a scenario, and bad input exits 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import pyfuzzy as pf
from pyfuzzy.cli import main
from pyfuzzy.suite.controllers import ROBUST_MINED3


def test_pyfuzzy_fit_writes_the_figure_summary_and_a_loadable_controller(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = str(pf.paper_scenario_path("1a"))
    png, js, toml = tmp_path / "fit.png", tmp_path / "fit.json", tmp_path / "ctrl.toml"
    rc = main(["fit", "--scenario", path, "--duration", "3", "--antisymmetric", "--dt", "0.02",
               "--png", str(png), "--json", str(js), "--controller-toml", str(toml)])
    assert rc == 0
    out = capsys.readouterr().out
    assert "joint 1: fitted consequents" in out and "sign agreement" in out
    assert png.stat().st_size > 0
    summary = json.loads(js.read_text())
    assert len(summary["consequents"]) == 2 and len(summary["vs_table2"]) == 2
    text = toml.read_text()
    assert text.startswith("[controller]") and "table" in text
    s = pf.Scenario.from_toml(text + '[start]\nq = [1.0, 0.3]\n[goal]\nq = [-1.0, 0.3]\n[sim]\nduration = 0.5\n')
    assert pf.simulate(s).controller == "fuzzy"


def test_pyfuzzy_tune_runs_and_writes_its_tables(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("cma")
    path = str(pf.paper_scenario_path("1b"))
    csv, toml, study = tmp_path / "p.csv", tmp_path / "best.toml", tmp_path / "s.jsonl"
    argv = ["tune", "--space", "controller.K=5:30,30:100", "--scenario", path, "--duration", "0.2",
            "--budget", "6", "--seed", "2", "--pareto-csv", str(csv), "--controller-toml", str(toml),
            "--study", str(study), "--no-progress"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "best [controller]" in out
    assert csv.read_text().startswith("candidate,")
    assert "K = [" in toml.read_text()
    n = len(study.read_text().splitlines())
    assert main(argv) == 0  # resumes: nothing new to run
    assert len(study.read_text().splitlines()) == n


def test_bad_cli_input_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tune", "--space", "controller.K=5", "--count", "1"]) == 2
    assert "controller.K" in capsys.readouterr().err
    assert main(["fit", "--scenario", "/nonexistent.toml"]) == 2


class _Stop(Exception):
    pass


def _capture_scenes(monkeypatch: pytest.MonkeyPatch, module: str) -> list[list[pf.Scenario]]:
    """Replaces ``module`` (fit_rule_base or tune) by a stub that records the scenes it is
    given and stops the command; returns the record."""
    seen: list[list[pf.Scenario]] = []

    def capture(_first: object, scenes: list[pf.Scenario], *args: object, **kwargs: object) -> None:
        seen.append(scenes)
        raise _Stop

    monkeypatch.setattr(module, capture)
    return seen


@pytest.mark.parametrize(
    ("argv", "module", "first_seed", "moving_probability"),
    [
        (["fit", "--count", "3", "--seed", "7", "--moving"], "pyfuzzy.fit.rule_base.fit_rule_base", 7, 0.5),
        (["fit", "--count", "2"], "pyfuzzy.fit.rule_base.fit_rule_base", 1, 0.0),
        (["tune", "--space", "controller.K=5:30", "--count", "3", "--scene-seed", "40", "--moving"],
         "pyfuzzy.tune.tuner.tune", 40, 1.0),
        (["tune", "--space", "controller.K=5:30", "--count", "2"], "pyfuzzy.tune.tuner.tune", 1000, 0.0),
    ],
)
def test_random_scenes_of_fit_and_tune(argv: list[str], module: str, first_seed: int, moving_probability: float,
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """``--count`` seeded scenes from ``--seed`` (fit) / ``--scene-seed`` (tune); ``--moving``
    gives moving obstacles with probability 0.5 (fit) / 1.0 (tune); ``--duration`` applies."""
    seen = _capture_scenes(monkeypatch, module)
    with pytest.raises(_Stop):
        main(argv + ["--duration", "1.5"])
    count = int(argv[argv.index("--count") + 1])
    want = [pf.with_changes(pf.random_scene(first_seed + i, moving_probability=moving_probability),
                            sim={"duration": 1.5}) for i in range(count)]
    assert [s.to_toml() for s in seen[0]] == [s.to_toml() for s in want]


@pytest.mark.parametrize("command", [["fit"], ["tune", "--space", "controller.K=5:30"]])
def test_family_scenes_of_fit_and_tune_are_the_suites(command: list[str], monkeypatch: pytest.MonkeyPatch) -> None:
    """``--family`` (repeatable): ``--count`` scenes of each suite family, suite seed
    ``--family-seed``, movers' speeds ``--speed``; ``--duration`` still applies."""
    from pyfuzzy.suite.families import generate

    module = "pyfuzzy.fit.rule_base.fit_rule_base" if command[0] == "fit" else "pyfuzzy.tune.tuner.tune"
    seen = _capture_scenes(monkeypatch, module)
    with pytest.raises(_Stop):
        main(command + ["--family", "rising", "--family", "clutter", "--count", "2", "--family-seed", "5",
                        "--speed", "0.2:0.3", "--duration", "1.5"])
    want = [pf.with_changes(s.scenario(), sim={"duration": 1.5})
            for f in ("rising", "clutter") for s in generate(f, 2, seed=5, speed=(0.2, 0.3))]
    assert [s.to_toml() for s in seen[0]] == [s.to_toml() for s in want]
    assert [s.name for s in seen[0]] == ["suite/rising/5/0", "suite/rising/5/1", "suite/clutter/5/0", "suite/clutter/5/1"]


def test_tune_with_a_suite_controller_tunes_its_filter_from_the_settings_a_run_uses(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``--controller robust`` is the suite's robust preset; a ``safety.*`` key starts from
    the filter's settings behind it (the values a run of the preset uses), and the best
    ``[safety]`` table is printed and written beside ``[controller]``, loadable."""
    pytest.importorskip("cma")
    toml = tmp_path / "best.toml"
    argv = ["tune", "--family", "rising", "--count", "1", "--family-seed", "2", "--speed", "0.1:0.4",
            "--duration", "2", "--controller", "robust", "--space", "safety.margin=0:0.1",
            "--space", "safety.sweep_time=0:2", "--budget", "4", "--no-progress", "--controller-toml", str(toml)]
    assert main(argv) == 0
    out = capsys.readouterr().out
    used = pf.Scenario.from_dict({**pf.paper_scenario("2").to_dict(),
                                  "controller": {"kind": "fuzzy", "preset": "robust"}}).safety
    assert used is not None
    assert f"'safety.margin': {used['margin']!r}, 'safety.sweep_time': {used['sweep_time']!r}}}" in out.splitlines()[0]
    assert "best [safety]:" in out
    text = toml.read_text()
    assert '[controller]\nkind = "fuzzy"' in text and 'preset = "robust"' in text and "\n[safety]\n" in text
    s = pf.Scenario.from_toml(text + '[start]\nq = [1.0, 0.3]\n[goal]\nq = [-1.0, 0.3]\n')
    best = json.loads(next(line for line in out.splitlines() if line.startswith("best [safety]:")).split(":", 1)[1])
    assert s.safety is not None and s.safety["margin"] == best["margin"] and s.safety["sweep_time"] == best["sweep_time"]


@pytest.mark.parametrize(
    ("extra", "names"),
    [
        (["--family", "rising", "--speed", "0.4"], "--speed"),
        (["--family", "rising", "--speed", "a:b"], "--speed"),
        (["--family", "nowhere"], "nowhere"),
        (["--family", "rising", "--scenario", "x.toml"], "--family"),
        (["--family", "rising", "--speed", "0.5:0.1"], "speed"),
    ],
)
def test_bad_family_input_exits_2_naming_it(extra: list[str], names: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tune", "--space", "controller.K=5:30", "--count", "1", *extra]) == 2
    assert names in capsys.readouterr().err


def test_scenario_safety_is_the_filter_a_run_uses() -> None:
    d = pf.paper_scenario("2").to_dict()
    assert pf.Scenario.from_dict(d).safety is None
    robust = {**d, "controller": {"kind": "fuzzy", "preset": "robust"}}
    s = pf.Scenario.from_dict(robust).safety
    # Round 3's tuned filter (the suite's robust_mined3), with evasion's searches and return.
    assert s is not None and {k: s[k] for k in ROBUST_MINED3["safety"]} == ROBUST_MINED3["safety"]
    assert (s["evasion_search"], s["return_clearance"], s["return_search"]) == ("space_time", 0.1, "space_time")
    assert pf.Scenario.from_dict({**robust, "safety": {"enabled": False}}).safety is None
    pd = pf.Scenario.from_dict({**d, "controller": {"kind": "pd_gravity"}, "safety": {"margin": 0.03}}).safety
    # Behind another controller the generic defaults, k0, k1 and margin as in effect.
    assert pd is not None and (pd["k0"], pd["k1"], pd["margin"]) == (36.0, 12.0, 0.03) and "sweep_time" not in pd
