"""Scores of a candidate from its runs' metrics (lower is better).

:func:`summarize` gives the per-candidate figures every history row carries:
``collision_rate`` (runs that hit an obstacle or themselves), ``success_rate``,
``mean_time`` (time to goal, a failed run counted at its final time, s) and
``median_time_to_goal`` (over the successful runs, s; None if none succeeded), and
``max_time``: the longest scene duration (the tuner adds each run's ``duration``, s, to its
metrics), so that the time term is on the same scale for every candidate.
:func:`default_objective` ranks by collisions, then success, then time:
``1e4 collision_rate + 1e2 (1 - success_rate) + mean_time / max_time`` (strictly
lexicographic for fewer than 100 scenes: one collision more always costs more than any
gain in success, one success more more than any gain in time).
"""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from typing import Any

__all__ = ["summarize", "default_objective"]


def summarize(metrics: Sequence[dict[str, Any]]) -> dict[str, Any]:
    n = len(metrics)
    if n == 0:
        return {"runs": 0, "collision_rate": 0.0, "success_rate": 0.0, "mean_time": 0.0,
                "max_time": 0.0, "median_time_to_goal": None}
    coll = [bool(m.get("collided")) or bool(m.get("self_collided")) for m in metrics]
    succ = [bool(m.get("success")) for m in metrics]
    times = [
        float(m["time_to_goal"]) if s and m.get("time_to_goal") is not None else float(m.get("final_time") or 0.0)
        for m, s in zip(metrics, succ)
    ]
    ttg = [float(m["time_to_goal"]) for m, s in zip(metrics, succ) if s and m.get("time_to_goal") is not None]
    return {
        "runs": n,
        "collision_rate": sum(coll) / n,
        "success_rate": sum(succ) / n,
        "mean_time": sum(times) / n,
        "max_time": max(max(float(m.get("duration") or 0.0) for m in metrics), max(times), 1e-9),
        "median_time_to_goal": statistics.median(ttg) if ttg else None,
    }


def default_objective(metrics: Sequence[dict[str, Any]], params: Any = None) -> float:
    """Collisions, then success, then time to goal (module docs); ``params`` unused."""
    s = summarize(metrics)
    return float(1e4 * s["collision_rate"] + 1e2 * (1.0 - s["success_rate"]) + s["mean_time"] / s["max_time"])
