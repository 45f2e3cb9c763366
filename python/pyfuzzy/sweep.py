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
from ._errors import input_error, type_error
from .progress import Progress, ProgressArg
from .report import format_value
from .scenario import with_changes

__all__ = ["random_scenes", "sweep", "summarize", "summarize_metrics", "write_csv", "run_sweep",
           "fit_harmonic_eps", "CSV_COLUMNS", "CHUNK"]

#: Columns of the sweep CSV (metric keys; peak/rms torques are split per joint).
CSV_COLUMNS = [
    "seed", "name", "obstacles", "controller", "success", "collided", "self_collided",
    "stop_reason", "time_to_goal", "final_time", "final_error", "min_clearance",
    "joint_path_length", "tip_path_length", "peak_torque_1", "peak_torque_2",
    "rms_torque_1", "rms_torque_2", "max_torque_step", "peak_speed_near", "peak_speed_far",
    "tip_speed_near", "tip_speed_far", "approach_rate_near", "approach_rate_far",
    "harmonic_eps",
]


def _count(name: str, value: Any) -> int:
    """A non-negative integer argument, or the documented errors naming it
    (``InputTypeError`` for a bool or a non-integer, ``InputError`` below 0)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise type_error(name, f"`{name}` must be an integer, got {type(value).__name__}")
    if value < 0:
        raise input_error(name, value, f"`{name}` must be >= 0, got {value}")
    return value


def random_scenes(count: int, seed: int = 1, **config: Any) -> list[_native.Scenario]:
    """``count`` scenes from consecutive seeds ``seed, seed + 1, ...``; ``config`` goes to
    :func:`pyfuzzy.random_scene` (controller=, sim=, obstacles=, ...)."""
    count = _count("count", count)
    return [_native.random_scene(seed + i, **config) for i in range(count)]


def sweep(
    count: int,
    seed: int = 1,
    threads: int | None = None,
    progress: ProgressArg = None,
    **config: Any,
) -> tuple[list[int], list[_native.Scenario], list[_native.SimResult]]:
    """Runs ``count`` random scenes; returns (seeds, scenes, results). ``progress`` as in
    :func:`pyfuzzy.simulate_batch` (a bar only when stderr is a terminal by default)."""
    from .batch import simulate_batch

    scenes = random_scenes(count, seed, **config)
    results = simulate_batch(scenes, threads=threads, progress=progress)
    return [seed + i for i in range(count)], scenes, results


def _row(seed: int, scene: _native.Scenario, result: _native.SimResult) -> dict[str, Any]:
    m = result.metrics
    row = {k: m.get(k) for k in CSV_COLUMNS if k in m}
    ctrl = scene.to_dict()["controller"]
    row.update(
        seed=seed,
        name=scene.name,
        obstacles=len(scene.obstacles),
        controller=result.controller,
        harmonic_eps=ctrl.get("eps") if ctrl.get("kind") == "harmonic" else None,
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
#: chunk of scenes and results (recording off), whatever ``count`` is, and Ctrl-C loses
#: at most the chunk in progress (its rows are not written; every finished chunk's are).
CHUNK = 64

#: :func:`fit_harmonic_eps` halves ``eps`` at most this many times (0.4 rad -> 0.4 mrad).
EPS_HALVINGS = 10


def fit_harmonic_eps(scene: _native.Scenario) -> tuple[_native.Scenario, float | None]:
    """A harmonic-controller scene whose goal ball fits: the scene itself when its field
    builds, else the scene with ``controller.eps`` halved until it does.

    The field of a harmonic controller needs the goal ball (radius ``eps`` in the scaled
    C-space, 0.4 rad by default) free of C-obstacles and dominated by the goal sink;
    a random scene's goal is only guaranteed 0.1 m of link clearance, so a fixed default
    fails for about 4 scenes in 10. Returns (scene, the eps used, None when unchanged);
    a failure other than ``eps`` (or after :data:`EPS_HALVINGS`) is raised as is.
    """
    table = scene.to_dict()["controller"]
    if table.get("kind") != "harmonic":
        return scene, None
    kept: dict[str, Any] = {k: v for k, v in table.items() if k in _HARMONIC_ARGS}
    eps: float | None = None
    for _ in range(EPS_HALVINGS + 1):
        if eps is not None:
            kept["eps"] = eps
        try:
            _native.Harmonic(scene.obstacles, scene.goal, scene.arm, **kept)
        except _native.ArmError as e:
            if e.param != "eps" or e.value is None:
                raise
            eps = float(e.value) / 2
            continue
        if eps is None:
            return scene, None
        return with_changes(scene, controller={"eps": eps}), eps
    raise input_error("controller.eps", eps, f"{scene.name}: no goal ball down to eps = {eps} "
                      "rad fits between the goal and the obstacles")


#: The `[controller]` keys of a harmonic scene that `Harmonic(...)` takes as arguments.
_HARMONIC_ARGS = ("kd", "sink_strength", "eps", "grid", "contour_level", "simplify_tol",
                  "max_panel_len", "domain")


def run_sweep(
    count: int = 100,
    seed: int = 1,
    threads: int | None = None,
    csv_path: str | Path | None = "sweep.csv",
    controller: str = "fuzzy",
    progress: ProgressArg = None,
    duration: float | None = None,
    out: TextIO | None = None,
) -> int:
    """The ``pyfuzzy sweep`` command: run, print a summary table, write the CSV.

    The CSV is opened before any work (an unwritable path fails at once) and every chunk
    of :data:`CHUNK` scenes is written and flushed as it finishes; the scenes record no
    trajectory (nothing here reports one), so memory does not grow with ``count``. On
    Ctrl-C the rows written so far stay in the file and ``KeyboardInterrupt`` propagates.
    ``progress`` as in :func:`pyfuzzy.simulate_batch` (default: a bar only on a terminal).
    A harmonic sweep fits each scene's goal ball (:func:`fit_harmonic_eps`; the CSV's
    ``harmonic_eps`` column says which eps ran).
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
    fitted = 0
    t0 = time.perf_counter()
    try:
        w = None
        if f is not None:
            w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
            w.writeheader()
            f.flush()
        with Progress(progress, count, desc="sweep") as bar:
            for start in range(0, count, CHUNK):
                n = min(CHUNK, count - start)
                seeds = [seed + start + i for i in range(n)]
                scenes = []
                for s in seeds:
                    scene, eps = fit_harmonic_eps(
                        _native.random_scene(s, controller=controller, sim=sim))
                    fitted += eps is not None
                    scenes.append(scene)
                results = _native.simulate_batch(scenes, threads=threads, progress=bar.callback(start))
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
    dt = time.perf_counter() - t0
    summary = summarize_metrics(kept)
    print(f"{count} random scenes (seeds {seed}..{seed + count - 1}, controller {controller}) in {dt:.2f} s", file=out)
    width = max(len(k) for k in summary)
    for k, v in summary.items():
        print(f"  {k.ljust(width)}  {format_value(v)}", file=out)
    if fitted:
        print(f"  (harmonic: the goal ball eps was reduced in {fitted} of {count} scenes to fit "
              "between goal and obstacles; see the harmonic_eps column)", file=out)
    if csv_path:
        print(f"wrote {csv_path}", file=out)
    return 0
