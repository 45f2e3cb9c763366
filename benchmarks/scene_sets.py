"""What the fitting and tuning scripts (fit_paper_claim.py, tune_moving.py, tune_suite.py)
share: seeded random scenes, the output folder, the evaluation of a controller on scenes it
was not fitted or tuned on, and a tuning run's figures, Pareto table and training summary.

Imported by those scripts from this folder (``.venv/bin/python benchmarks/<script>.py``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pyfuzzy as pf
from pyfuzzy.fit.rollout import _batch
from pyfuzzy.tune import summarize


def random_scenes(first_seed: int, count: int, moving_probability: float) -> list[pf.Scenario]:
    """``count`` random scenes, seeds ``first_seed``, ``first_seed + 1``, ..."""
    return [pf.random_scene(seed, moving_probability=moving_probability)
            for seed in range(first_seed, first_seed + count)]


def out_dir(path: str) -> Path:
    """The ``--out`` folder, created if needed."""
    out = Path(path)
    out.mkdir(parents=True, exist_ok=True)
    return out


def evaluate(controller: dict[str, Any] | None, scenes: list[pf.Scenario], *,
             skip_unbuildable: bool = False) -> dict[str, Any]:
    """``summarize`` of the runs of ``controller`` (None: the scenes' own) on ``scenes``,
    without recording, each run's metrics with its ``duration``. ``skip_unbuildable``: a
    scene the controller cannot run on (a harmonic field that cannot be built there) is
    left out and counted in ``skipped``; else it raises."""
    runs = scenes if controller is None else [pf.with_changes(s, replace=True, controller=controller) for s in scenes]
    runs = [pf.with_changes(s, sim={"record": False}) for s in runs]
    skipped: list[tuple[str, str]] = []
    results = _batch(runs, None, skipped) if skip_unbuildable else pf.simulate_batch(runs)
    ms = []
    for s, r in zip(runs, results):
        if r is None:
            continue
        m = dict(r.metrics)
        m["duration"] = float(s.sim["duration"])
        ms.append(m)
    out = summarize(ms)
    if skip_unbuildable:
        out["skipped"] = len(skipped)
    return out


#: The columns of a tuning run's training summary (``train_summary``).
SUMMARY_KEYS = ("score", "collision_rate", "success_rate", "mean_time")


def write_tune_outputs(r: Any, out: Path, stem: str) -> None:
    """A ``TuneResult``'s convergence and Pareto figures and its Pareto front as CSV:
    ``{stem}_convergence.png``, ``{stem}_pareto.png``, ``{stem}_pareto.csv`` in ``out``."""
    r.plot_convergence(out / f"{stem}_convergence.png")
    r.plot_pareto(out / f"{stem}_pareto.png")
    r.write_pareto_csv(out / f"{stem}_pareto.csv")


def train_summary(r: Any, start_label: str) -> dict[str, dict[str, Any]]:
    """The training scenes' score, collision and success rates and mean time of the start
    point (under ``start_label``) and of the best candidate (``"tuned"``)."""
    return {start_label: {k: r.start[k] for k in SUMMARY_KEYS},
            "tuned": {k: r.best_row[k] for k in SUMMARY_KEYS}}
