"""``TuneResult``: the best settings, every candidate, the Pareto front, and their plots."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from .._native import Scenario
from .space import Space

__all__ = ["TuneResult", "pareto_front"]

_COLUMNS = ["candidate", "generation", "score", "collision_rate", "success_rate", "mean_time",
            "median_time_to_goal", "runs"]


def pareto_front(points: Sequence[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point dominates (both coordinates minimised; equal
    points: the first is kept), in increasing first coordinate."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1], i))
    front: list[int] = []
    best_y = float("inf")
    for i in order:
        if points[i][1] < best_y:
            front.append(i)
            best_y = points[i][1]
    return front


@dataclass
class TuneResult:
    """What :func:`pyfuzzy.tune` returns.

    * ``best``: the best candidate's ``[controller]`` table (a dict as in a scenario file);
      ``best_params`` its dotted values, ``best_row`` its history row.
    * ``best_tables``: the best candidate's tables by name, ``controller`` (= ``best``) and
      every other table a tuned key lives in (``safety`` for ``safety.k0``), whole.
    * ``start``: the history row of the start point (generation 0: the settings before).
    * ``rows``: every candidate as a dict (scores, summary, params, each run's metrics);
      ``history``: the same as a pandas DataFrame, one column per tuned coordinate.
    * ``pareto``: the candidates on the front of collision rate vs mean time to goal
      (a DataFrame); ``pareto_rows`` the same as dicts, ``write_pareto_csv(path)`` as CSV.
    * ``stopped``: the optimiser's stop condition when it converged before the budget.
    """

    rows: list[dict[str, Any]]
    space: Space
    best_index: int
    best: dict[str, Any]
    stopped: dict[str, Any] | None = None
    best_tables: dict[str, dict[str, Any]] = field(default_factory=dict)

    @staticmethod
    def from_rows(
        rows: list[dict[str, Any]], space: Space, scenes: Sequence[Scenario],
        base: Mapping[str, Any] | None, stopped: dict[str, Any] | None,
    ) -> "TuneResult":
        from .tuner import candidate_scenes

        bi = min(range(len(rows)), key=lambda i: (rows[i]["score"], i))
        s = candidate_scenes(scenes[:1], rows[bi]["params"], base)[0]
        # The best candidate's [controller] table and every other table a tuned key lives in
        # (e.g. ``safety``), whole, as its scenes have them; the tuned keys always shown,
        # even where they equal the defaults.
        d = s.to_dict()
        tables = {"controller": dict(d["controller"])}
        for key, v in rows[bi]["params"].items():
            section, _, name = key.partition(".")
            if isinstance(d.get(section), dict):
                tables.setdefault(section, dict(d[section]))
                if "." not in name and "[" not in name:
                    tables[section][name] = v
        best = tables["controller"]
        return TuneResult(rows=rows, space=space, best_index=bi, best=best, stopped=stopped, best_tables=tables)

    @property
    def best_row(self) -> dict[str, Any]:
        return self.rows[self.best_index]

    @property
    def best_params(self) -> dict[str, Any]:
        return dict(self.best_row["params"])

    @property
    def best_score(self) -> float:
        return float(self.best_row["score"])

    @property
    def start(self) -> dict[str, Any]:
        return self.rows[0]

    def _flat(self, r: dict[str, Any]) -> dict[str, Any]:
        out = {k: r.get(k) for k in _COLUMNS}
        for d in self.space.dims:
            v = r["params"][d.key]
            out[d.name] = v if d.index is None else v[d.index]
        return out

    @property
    def pareto_rows(self) -> list[dict[str, Any]]:
        pts = [(r["collision_rate"], r["mean_time"]) for r in self.rows]
        return [self._flat(self.rows[i]) for i in pareto_front(pts)]

    def write_pareto_csv(self, path: str | os.PathLike[str]) -> None:
        """The Pareto front (:attr:`pareto_rows`) as CSV, one row per candidate."""
        import csv

        rows = self.pareto_rows
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)

    @property
    def history(self) -> Any:
        import pandas as pd

        return pd.DataFrame([self._flat(r) for r in self.rows])

    @property
    def pareto(self) -> Any:
        import pandas as pd

        return pd.DataFrame(self.pareto_rows)

    def best_so_far(self) -> list[float]:
        out, b = [], float("inf")
        for r in self.rows:
            b = min(b, r["score"])
            out.append(b)
        return out

    def plot_convergence(self, path: str | os.PathLike[str] | None = None) -> Any:
        """Each candidate's score and the best so far against the candidate number."""
        import matplotlib

        if path is not None:
            matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4), constrained_layout=True)
        xs = list(range(len(self.rows)))
        ax.plot(xs, [r["score"] for r in self.rows], ".", alpha=0.5, label="candidate")
        ax.plot(xs, self.best_so_far(), "-", lw=2, label="best so far")
        ax.set_xlabel("candidate (0 = start)")
        ax.set_ylabel("score (lower is better)")
        if min(r["score"] for r in self.rows) > 0:
            ax.set_yscale("log")
        ax.legend()
        ax.set_title("tuning convergence")
        if path is not None:
            fig.savefig(path, dpi=120)
        return fig

    def plot_pareto(self, path: str | os.PathLike[str] | None = None) -> Any:
        """Collision rate vs mean time to goal of every candidate, the front joined."""
        import matplotlib

        if path is not None:
            matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4), constrained_layout=True)
        ax.scatter([r["mean_time"] for r in self.rows], [r["collision_rate"] for r in self.rows],
                   s=12, alpha=0.5, label="candidates")
        front = self.pareto_rows
        ax.plot([r["mean_time"] for r in front], [r["collision_rate"] for r in front], "o-",
                color="C3", label="Pareto front")
        s = self.start
        ax.plot([s["mean_time"]], [s["collision_rate"]], "k^", ms=9, label="start")
        b = self.best_row
        ax.plot([b["mean_time"]], [b["collision_rate"]], "g*", ms=14, label="best")
        ax.set_xlabel("mean time to goal (s; a failed run counts its final time)")
        ax.set_ylabel("collision rate")
        ax.legend()
        if path is not None:
            fig.savefig(path, dpi=120)
        return fig

    def summary(self) -> dict[str, Any]:
        keys = ["score", "collision_rate", "success_rate", "mean_time", "median_time_to_goal"]
        return {
            "best": self.best,
            "best_tables": self.best_tables,
            "best_params": self.best_params,
            "before": {k: self.start[k] for k in keys} | {"params": self.start["params"]},
            "after": {k: self.best_row[k] for k in keys},
            "candidates": len(self.rows),
            "pareto": self.pareto_rows,
            "stopped": self.stopped,
        }
