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

__all__ = ["random_scenes", "sweep", "summarize", "summarize_metrics", "write_csv", "run_sweep",
           "CSV_COLUMNS", "CHUNK"]

#: Columns of the sweep CSV (metric keys; peak/rms torques are split per joint).
CSV_COLUMNS = [
    "seed", "name", "obstacles", "controller", "success", "collided", "self_collided",
    "stop_reason", "time_to_goal", "final_time", "final_error", "min_clearance",
    "joint_path_length", "tip_path_length", "peak_torque_1", "peak_torque_2",
    "rms_torque_1", "rms_torque_2", "max_torque_step", "peak_speed_near", "peak_speed_far",
    "tip_speed_near", "tip_speed_far", "approach_rate_near", "approach_rate_far",
]


def _count(name: str, value: Any) -> int:
    """A non-negative integer argument, or the documented errors naming it
    (``InputTypeError`` for a bool or a non-integer, ``InputError`` below 0)."""
    if isinstance(value, bool) or not isinstance(value, int):
        e: Exception = _native.InputTypeError(f"`{name}` must be an integer, got {type(value).__name__}")
        kind, bad = "Type", None
    elif value < 0:
        e = _native.InputError(f"`{name}` must be >= 0, got {value}")
        kind, bad = "Input", float(value) if value > -1e308 else -math.inf
    else:
        return value
    e.kind, e.param, e.value = kind, name, bad  # type: ignore[attr-defined]
    raise e


def random_scenes(count: int, seed: int = 1, **config: Any) -> list[_native.Scenario]:
    """``count`` scenes from consecutive seeds ``seed, seed + 1, ...``; ``config`` goes to
    :func:`pyfuzzy.random_scene` (controller=, sim=, obstacles=, ...)."""
    count = _count("count", count)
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
    return summarize_metrics([r.metrics for r in results])


#: The metrics :func:`summarize_metrics` reads (all a streamed sweep keeps per scene).
SUMMARY_KEYS = ("success", "collided", "self_collided", "stop_reason", "time_to_goal",
                "final_error", "min_clearance", "joint_path_length")


def summarize_metrics(ms: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """:func:`summarize` over metrics dicts (only :data:`SUMMARY_KEYS` are read)."""
    n = len(ms)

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


#: Scenes generated and run at a time by :func:`run_sweep`: memory stays bounded by one
#: chunk of scenes and results (recording off), whatever ``count`` is.
CHUNK = 256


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
    """The ``pyfuzzy sweep`` command: run, print a summary table, write the CSV.

    The CSV is opened before any work (an unwritable path fails at once) and every chunk
    of :data:`CHUNK` scenes is written and flushed as it finishes; the scenes record no
    trajectory (nothing here reports one), so memory does not grow with ``count``. On
    Ctrl-C the rows written so far stay in the file and ``KeyboardInterrupt`` propagates.
    """
    count = _count("count", count)
    out = sys.stdout if out is None else out
    sim: dict[str, Any] = {"record": False}
    if duration is not None:
        sim["duration"] = float(duration)
    f = None
    if csv_path:
        p = Path(csv_path)
        if p.is_dir():
            raise IsADirectoryError(f"--csv {str(p)!r} is a directory")
        f = p.open("w", newline="")
    kept: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    try:
        w = None
        if f is not None:
            w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
            w.writeheader()
            f.flush()
        for start in range(0, count, CHUNK):
            n = min(CHUNK, count - start)
            seeds = [seed + start + i for i in range(n)]
            scenes = [_native.random_scene(s, controller=controller, sim=sim) for s in seeds]
            report: Callable[[int, int], Any] | bool = False
            if progress:
                done_before = start

                def report(done: int, _total: int, _base: int = done_before) -> None:
                    _progress_bar(_base + done, count)

            results = _native.simulate_batch(scenes, threads=threads, progress=report)
            for s, sc, r in zip(seeds, scenes, results):
                if w is not None:
                    w.writerow({k: ("" if v is None else v) for k, v in _row(s, sc, r).items()})
                kept.append({k: r.metrics[k] for k in SUMMARY_KEYS})
            if f is not None:
                f.flush()
    except KeyboardInterrupt:
        if f is not None:
            print(f"\ninterrupted after {len(kept)} of {count} scenes; their rows are in {csv_path}",
                  file=sys.stderr)
        raise
    finally:
        if f is not None:
            f.close()
    if progress:
        print(file=sys.stderr)
    dt = time.perf_counter() - t0
    summary = summarize_metrics(kept)
    print(f"{count} random scenes (seeds {seed}..{seed + count - 1}, controller {controller}) in {dt:.2f} s", file=out)
    width = max(len(k) for k in summary)
    for k, v in summary.items():
        print(f"  {k.ljust(width)}  {format_value(v)}", file=out)
    if csv_path:
        print(f"wrote {csv_path}", file=out)
    return 0


def _progress_bar(done: int, total: int) -> None:
    width = 30
    filled = width * done // total if total else width
    print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total}", end="", file=sys.stderr, flush=True)
