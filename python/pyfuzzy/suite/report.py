"""The suite's table: one row per family and controller, as Markdown, CSV and a PNG.

Definitions (per family and controller, over its ``n`` runs):

* ``success %``, ``collision %``, ``self-collision %``, ``stall %``, ``time limit %``,
  ``not built %`` (and ``diverged %`` in the CSV): the share of runs by outcome. The
  outcomes are mutually exclusive (a run stops at its first event: settled at the goal,
  a contact with an obstacle, link 2 on link 1, standing still away from the goal for
  ``sim.stall_time``, the duration), so these add up to 100 % and the counts to ``n``.
* ``median t_goal`` (s) and ``median joint path`` (rad): medians over the successful runs
  (the time the settled window began; the joint-space path length to there).
* ``min clearance`` (m): the smallest ``min_clearance`` over the runs that ran (negative =
  the deepest penetration of a collision).
* ``p99 torque step`` (N m): per run the largest change of the applied torque between two
  control ticks (``max_torque_step``, the larger joint), then the 99th percentile over the
  runs that ran (linear interpolation between order statistics).
* ``compute per tick`` (us): the summed wall time of the runs' calls (building the
  controller, harmonic rebuilds included) over their summed control ticks, with ``jobs``
  runs sharing the machine's cores. Measured outside the results; not deterministic.
* ``filter active %``, ``infeasible ticks``, ``min barrier`` (m), for controllers run with
  the safety filter (``-`` otherwise): the share of the runs' control ticks on which the
  filter changed the torque, the runs' summed ticks on which its constraints could not all
  hold within the torque limits, and the smallest barrier value ``clearance - margin`` it
  saw (negative: inside its margin).
* ``evading %``: the share of those ticks on which evasion (``[safety] evasion_horizon``)
  replaced the nominal torque.
* ``main failure``: the most frequent outcome other than success, with its count, and for
  ``not_built`` the reason of the first such run: how a family is a limit for a controller.
"""

from __future__ import annotations

import csv
import math
import statistics
from collections import Counter
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from .runner import OUTCOMES, RunRecord

__all__ = ["TABLE_COLUMNS", "aggregate", "markdown", "write_table_csv", "write_runs_csv",
           "speed_bins", "plot_speed", "SPEED_BIN"]

#: Columns of the table CSV (the Markdown shows a subset).
TABLE_COLUMNS = [
    "family", "controller", "n", *(f"{o}" for o in OUTCOMES), "success_pct", "collision_pct",
    "self_collision_pct", "stall_pct", "time_limit_pct", "diverged_pct", "not_built_pct",
    "median_time_to_goal_s", "median_joint_path_rad", "min_clearance_m", "p99_torque_step_Nm",
    "compute_per_tick_us", "filter_active_pct", "filter_infeasible_ticks", "min_barrier_m", "evading_pct",
    "main_failure",
]

#: Width (m/s) of the speed bins of the plot.
SPEED_BIN = 0.1

_PCT = {"success_pct": "goal_reached", "collision_pct": "collision", "self_collision_pct": "self_collision",
        "stall_pct": "stalled", "time_limit_pct": "time_limit", "diverged_pct": "diverged",
        "not_built_pct": "not_built"}


def _finite(values: Iterable[Any]) -> list[float]:
    return [float(v) for v in values if v is not None and math.isfinite(float(v))]


def _main_failure(runs: Sequence[RunRecord]) -> str:
    fails = Counter(r.outcome for r in runs if r.outcome != "goal_reached")
    if not fails:
        return ""
    outcome, k = fails.most_common(1)[0]
    text = f"{outcome} {k}/{len(runs)}"
    if outcome == "not_built":
        reason = next(r.reason for r in runs if r.outcome == "not_built")
        text += f" ({reason.splitlines()[0][:160]})"
    return text


def aggregate(records: Sequence[RunRecord]) -> list[dict[str, Any]]:
    """One row (``TABLE_COLUMNS``) per (family, controller), in first-seen order."""
    groups: dict[tuple[str, str], list[RunRecord]] = {}
    for r in records:
        groups.setdefault((r.family, r.controller), []).append(r)
    rows = []
    for (family, controller), runs in groups.items():
        n = len(runs)
        counts = Counter(r.outcome for r in runs)
        ok = [r for r in runs if r.outcome == "goal_reached"]
        ran = [r for r in runs if r.outcome != "not_built"]
        steps = _finite(r.metrics.get("max_torque_step") for r in ran)
        clear = _finite(r.metrics.get("min_clearance") for r in ran)
        t_goal = _finite(r.metrics.get("time_to_goal") for r in ok)
        path = _finite(r.metrics.get("joint_path_length") for r in ok)
        ticks = sum(int(r.metrics.get("ticks") or 0) for r in ran)
        row: dict[str, Any] = {"family": family, "controller": controller, "n": n}
        row.update({o: counts.get(o, 0) for o in OUTCOMES})
        row.update({k: 100.0 * counts.get(o, 0) / n for k, o in _PCT.items()})
        row["median_time_to_goal_s"] = statistics.median(t_goal) if t_goal else None
        row["median_joint_path_rad"] = statistics.median(path) if path else None
        row["min_clearance_m"] = min(clear) if clear else None
        row["p99_torque_step_Nm"] = float(np.percentile(steps, 99)) if steps else None
        row["compute_per_tick_us"] = 1e6 * sum(r.wall for r in ran) / ticks if ticks else None
        filt = [r for r in ran if r.metrics.get("safety_active_fraction") is not None]
        if filt:
            f_ticks = sum(int(r.metrics.get("ticks") or 0) for r in filt)
            active = sum(float(r.metrics["safety_active_fraction"]) * int(r.metrics.get("ticks") or 0) for r in filt)
            row["filter_active_pct"] = 100.0 * active / f_ticks if f_ticks else None
            row["filter_infeasible_ticks"] = sum(int(r.metrics.get("safety_infeasible_ticks") or 0) for r in filt)
            barriers = _finite(r.metrics.get("min_barrier") for r in filt)
            row["min_barrier_m"] = min(barriers) if barriers else None
            evading = sum(float(r.metrics.get("safety_evasion_fraction") or 0.0) * int(r.metrics.get("ticks") or 0)
                          for r in filt)
            row["evading_pct"] = 100.0 * evading / f_ticks if f_ticks else None
        else:
            row["filter_active_pct"] = row["filter_infeasible_ticks"] = row["min_barrier_m"] = None
            row["evading_pct"] = None
        row["main_failure"] = _main_failure(runs)
        rows.append(row)
    return rows


def _fmt(v: Any, digits: int = 2) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


_MD = [("controller", "controller", 0), ("n", "n", 0), ("success_pct", "success %", 0),
       ("collision_pct", "collision %", 0), ("self_collision_pct", "self-coll. %", 0),
       ("stall_pct", "stall %", 0), ("time_limit_pct", "time limit %", 0), ("not_built_pct", "not built %", 0),
       ("median_time_to_goal_s", "median t_goal (s)", 1), ("median_joint_path_rad", "median joint path (rad)", 2),
       ("min_clearance_m", "min clearance (m)", 3), ("p99_torque_step_Nm", "p99 torque step (N m)", 1),
       ("compute_per_tick_us", "compute/tick (us)", 2), ("filter_active_pct", "filter active %", 1),
       ("filter_infeasible_ticks", "infeasible ticks", 0), ("min_barrier_m", "min barrier (m)", 3),
       ("evading_pct", "evading %", 1), ("main_failure", "main failure", 0)]


def markdown(rows: Sequence[dict[str, Any]], families: dict[str, str] | None = None) -> str:
    """The table as Markdown: one section per family, one line per controller.
    ``families`` maps a family to a one-line description shown under its heading."""
    out: list[str] = []
    for family in dict.fromkeys(r["family"] for r in rows):
        out.append(f"### {family}")
        if families and family in families:
            out.append("")
            out.append(families[family])
        out.append("")
        out.append("| " + " | ".join(h for _, h, _ in _MD) + " |")
        out.append("|" + "|".join("---" if k in ("controller", "main_failure") else "---:" for k, _, _ in _MD) + "|")
        for r in rows:
            if r["family"] != family:
                continue
            cells = [_fmt(r[k], d) if k not in ("main_failure",) else (r[k] or "").replace("|", "/") for k, _, d in _MD]
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def _write(path: Path, columns: Sequence[str], rows: Iterable[dict[str, Any]]) -> Path:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(columns))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})
    return path


def write_table_csv(path: str | Path, rows: Sequence[dict[str, Any]]) -> Path:
    """The aggregated table, ``TABLE_COLUMNS``, empty cells for undefined values."""
    return _write(Path(path), TABLE_COLUMNS, rows)


def write_runs_csv(path: str | Path, records: Sequence[RunRecord]) -> Path:
    """One row per run (:meth:`RunRecord.row`)."""
    rows = [r.row() for r in records]
    columns = list(rows[0]) if rows else ["family", "index", "seed", "speed", "controller", "outcome"]
    return _write(Path(path), columns, rows)


def speed_bins(records: Sequence[RunRecord]) -> dict[str, list[tuple[float, int, float, float]]]:
    """Per controller: ``(bin centre m/s, runs, success rate, collision rate)`` for the
    runs grouped by their scene's fastest obstacle speed in bins of ``SPEED_BIN`` (static
    scenes form the bin at 0). A collision here is an obstacle collision."""
    groups: dict[str, dict[float, list[RunRecord]]] = {}
    for r in records:
        b = 0.0 if r.speed == 0.0 else (math.floor(r.speed / SPEED_BIN - 1e-9) + 0.5) * SPEED_BIN
        groups.setdefault(r.controller, {}).setdefault(round(b, 6), []).append(r)
    out = {}
    for c, bins in groups.items():
        out[c] = [
            (b, len(rs), sum(r.outcome == "goal_reached" for r in rs) / len(rs),
             sum(r.outcome == "collision" for r in rs) / len(rs))
            for b, rs in sorted(bins.items())
        ]
    return out


def plot_speed(path: str | Path, records: Sequence[RunRecord], title: str = "") -> Path:
    """PNG: success rate and collision rate against the fastest obstacle speed (binned,
    :func:`speed_bins`), one line per controller. Needs matplotlib (``pyfuzzy[plots]``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = speed_bins(records)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    for c, rows in data.items():
        x = [b for b, *_ in rows]
        axes[0].plot(x, [100 * s for _, _, s, _ in rows], marker="o", label=c)
        axes[1].plot(x, [100 * k for _, _, _, k in rows], marker="o", label=c)
    for ax, what in zip(axes, ("success", "collision")):
        ax.set_xlabel("fastest obstacle speed (m/s; 0 = static families)")
        ax.set_ylabel(f"{what} rate (%)")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(title or f"pyfuzzy suite: outcome against obstacle speed (bins of {SPEED_BIN} m/s)")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
