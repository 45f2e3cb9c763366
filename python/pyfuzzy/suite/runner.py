"""Runs every suite scene with every controller and keeps one small record per run.

Runs go through :func:`pyfuzzy.simulate_batch` (one scene per call, one Rust thread, the
GIL released) on ``jobs`` Python worker threads, so that a scene whose controller cannot
be built (e.g. a harmonic field whose goal ball touches a C-obstacle) is recorded as
``not_built`` with its reason instead of failing the whole batch. Recording is off.

The simulation results are deterministic (bit-identical across runs, thread counts and
machines of the same float semantics). The wall time of each run is measured around its
call, outside the results, and only feeds the *compute per tick* column.
"""

from __future__ import annotations

import concurrent.futures as cf
import os
import time
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from .. import _native
from .controllers import ControllerSpec
from .families import SuiteScene

__all__ = ["RunRecord", "run_all", "scenario_of", "OUTCOMES", "METRIC_KEYS", "default_jobs"]

#: The mutually exclusive outcomes of a run: the simulator's stop reasons, plus
#: ``not_built`` (the scenario's controller could not be built for this scene).
OUTCOMES = ("goal_reached", "collision", "self_collision", "stalled", "time_limit", "diverged", "not_built")

#: The per-run metrics a record keeps.
METRIC_KEYS = ("time_to_goal", "joint_path_length", "min_clearance", "max_torque_step", "final_error", "ticks",
               "safety_active_fraction", "safety_infeasible_ticks", "min_barrier", "safety_evasion_fraction")


@dataclass(frozen=True)
class RunRecord:
    """One run: the scene (family, index, generator seed, fastest obstacle speed), the
    controller, the outcome, the kept metrics (None where not defined) and the wall time
    (s) of the call. ``reason`` holds the error of a ``not_built`` run."""

    family: str
    index: int
    seed: int
    speed: float
    controller: str
    outcome: str
    metrics: dict[str, Any]
    wall: float
    reason: str = ""

    def row(self) -> dict[str, Any]:
        """The record as one CSV row."""
        return {
            "family": self.family, "index": self.index, "seed": self.seed, "speed": self.speed,
            "controller": self.controller, "outcome": self.outcome,
            **{k: self.metrics.get(k) for k in METRIC_KEYS}, "wall_s": self.wall, "reason": self.reason,
        }


def default_jobs() -> int:
    """Worker threads by default: the CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def scenario_of(scene: SuiteScene, spec: ControllerSpec) -> _native.Scenario:
    """The scenario a suite run of ``scene`` by ``spec`` simulates: the controller's table,
    its ``[sim]`` keys for movers when the scene has one, its extra tables. Raises
    ``ScenarioError`` when the tables do not make a valid scenario."""
    return scene.scenario(spec.controller, spec.moving_sim if scene.moving else {}, spec.extra)


def _run_one(scene: SuiteScene, spec: ControllerSpec) -> RunRecord:
    t0 = time.perf_counter()
    try:
        scn = scenario_of(scene, spec)
        (res,) = _native.simulate_batch([scn], threads=1, progress=False)
    except _native.ScenarioError as e:
        return RunRecord(scene.family, scene.index, scene.seed, scene.speed, spec.name, "not_built", {},
                         time.perf_counter() - t0, str(e))
    wall = time.perf_counter() - t0
    m = res.metrics
    kept = {k: m.get(k) for k in METRIC_KEYS}
    return RunRecord(scene.family, scene.index, scene.seed, scene.speed, spec.name, str(m["stop_reason"]), kept, wall)


def run_all(
    scenes: Sequence[SuiteScene],
    controllers: Sequence[ControllerSpec],
    jobs: int | None = None,
    progress: Callable[[int, int], Any] | None = None,
) -> list[RunRecord]:
    """Every scene with every controller on ``jobs`` threads (default :func:`default_jobs`);
    records in scene-major, controller-minor order. ``progress(done, total)`` is called
    from this thread as runs finish. On Ctrl-C the runs not started are cancelled and
    ``KeyboardInterrupt`` propagates (runs in progress end within their own duration)."""
    tasks = [(s, c) for s in scenes for c in controllers]
    total = len(tasks)
    out: list[RunRecord | None] = [None] * total
    n_jobs = default_jobs() if jobs is None else jobs
    if progress is not None:
        progress(0, total)
    pool = cf.ThreadPoolExecutor(max_workers=max(1, n_jobs), thread_name_prefix="pyfuzzy-suite")
    try:
        futures = {pool.submit(_run_one, s, c): i for i, (s, c) in enumerate(tasks)}
        done = 0
        for fut in cf.as_completed(futures):
            out[futures[fut]] = fut.result()
            done += 1
            if progress is not None:
                progress(done, total)
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return [r for r in out if r is not None]
