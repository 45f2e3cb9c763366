"""Sweeps: batches of seeded random scenes (arm_dyn's scene generator) run in Rust
threads, summarised in a table and written to a CSV file."""

from __future__ import annotations

import csv
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence, TextIO

from . import _native
from .report import format_value

__all__ = ["random_scenes", "sweep", "summarize", "write_csv", "run_sweep", "CSV_COLUMNS"]

#: Columns of the sweep CSV (metric keys; peak/rms torques are split per joint).
CSV_COLUMNS = [
    "seed", "name", "obstacles", "controller", "success", "collided", "self_collided",
    "stop_reason", "time_to_goal", "final_time", "final_error", "min_clearance",
    "joint_path_length", "tip_path_length", "peak_torque_1", "peak_torque_2",
    "rms_torque_1", "rms_torque_2", "max_torque_step", "peak_speed_near", "peak_speed_far",
    "tip_speed_near", "tip_speed_far", "approach_rate_near", "approach_rate_far",
]


def random_scenes(count: int, seed: int = 1, **config: Any) -> list[_native.Scenario]:
    """``count`` scenes from consecutive seeds ``seed, seed + 1, ...``; ``config`` goes to
    :func:`pyfuzzy.random_scene` (controller=, sim=, obstacles=, ...)."""
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    return [_native.random_scene(seed + i, **config) for i in range(count)]


def sweep(
    count: int,
    seed: int = 1,
    threads: int | None = None,
    progress: bool | Callable[[int, int], Any] | None = True,
    **config: Any,
) -> tuple[list[int], list[_native.Scenario], list[_native.SimResult]]:
    """Runs ``count`` random scenes; returns (seeds, scenes, results)."""
    scenes = random_scenes(count, seed, **config)
    results = _native.simulate_batch(scenes, threads=threads, progress=progress)
    return [seed + i for i in range(count)], scenes, results


def _row(seed: int, scene: _native.Scenario, result: _native.SimResult) -> dict[str, Any]:
    m = result.metrics
    row = {k: m.get(k) for k in CSV_COLUMNS if k in m}
    row.update(
        seed=seed,
        name=scene.name,
        obstacles=len(scene.obstacles),
        controller=result.controller,
        peak_torque_1=m["peak_torque"][0],
        peak_torque_2=m["peak_torque"][1],
        rms_torque_1=m["rms_torque"][0],
        rms_torque_2=m["rms_torque"][1],
    )
    return row


def write_csv(
    path: str | Path,
    seeds: Sequence[int],
    scenes: Sequence[_native.Scenario],
    results: Sequence[_native.SimResult],
) -> Path:
    """One row per scene (``CSV_COLUMNS``; empty cells for None)."""
    path = Path(path)
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        w.writeheader()
        for s, sc, r in zip(seeds, scenes, results):
            w.writerow({k: ("" if v is None else v) for k, v in _row(s, sc, r).items()})
    return path


def summarize(results: Iterable[_native.SimResult]) -> dict[str, Any]:
    """Rates and medians over a batch of results."""
    results = list(results)
    n = len(results)
    ms = [r.metrics for r in results]

    def rate(pred: Callable[[dict[str, Any]], bool]) -> float:
        return sum(1 for m in ms if pred(m)) / n if n else math.nan

    def med(key: str) -> float | None:
        vals: list[float] = [m[key] for m in ms if m.get(key) is not None and math.isfinite(m[key])]
        return statistics.median(vals) if vals else None

    return {
        "scenes": n,
        "success_rate": rate(lambda m: m["success"]),
        "collision_rate": rate(lambda m: m["collided"]),
        "self_collision_rate": rate(lambda m: m["self_collided"]),
        "stalled_rate": rate(lambda m: m["stop_reason"] == "stalled"),
        "time_limit_rate": rate(lambda m: m["stop_reason"] == "time_limit"),
        "median_time_to_goal": med("time_to_goal"),
        "median_final_error": med("final_error"),
        "median_min_clearance": med("min_clearance"),
        "median_joint_path_length": med("joint_path_length"),
    }


def run_sweep(
    count: int = 100,
    seed: int = 1,
    threads: int | None = None,
    csv_path: str | Path | None = "sweep.csv",
    controller: str = "fuzzy",
    progress: bool = True,
    duration: float | None = None,
    out: TextIO | None = None,
) -> int:
    """The ``pyfuzzy sweep`` command: run, print a summary table, write the CSV."""
    out = sys.stdout if out is None else out
    sim = {"duration": float(duration)} if duration is not None else None
    t0 = time.perf_counter()
    seeds, scenes, results = sweep(count, seed, threads=threads, progress=progress,
                                   controller=controller, sim=sim)
    dt = time.perf_counter() - t0
    s = summarize(results)
    print(f"{count} random scenes (seeds {seed}..{seed + count - 1}, controller {controller}) in {dt:.2f} s", file=out)
    width = max(len(k) for k in s)
    for k, v in s.items():
        print(f"  {k.ljust(width)}  {format_value(v)}", file=out)
    if csv_path:
        p = write_csv(csv_path, seeds, scenes, results)
        print(f"wrote {p}", file=out)
    return 0
