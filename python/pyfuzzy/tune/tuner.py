"""``pyfuzzy.tune``: black-box tuning of scenario settings (controller gains) over scenes.

Ask and tell with CMA-ES (the ``cma`` package, extra ``pyfuzzy[tune]``) on the unit cube of
the :class:`.space.Space`. Each generation's candidates are run on the same scenes, all
of them in one ``simulate_batch`` (local threads) or as Dask tasks when given a
``client``; each candidate's score is ``objective(metrics, params)`` of its runs (lower is better,
default :func:`.objective.default_objective`).

Reproducible: the optimiser's random stream is its own (seeded, saved and restored around
each ``ask``), runs are deterministic, so the same seed and budget give the same result.
Resumable: with ``study=PATH`` every finished generation is appended to a JSON-lines file
(a header with the space, seed, population and a fingerprint of the scenes, then one line
per generation with its candidates, their metrics and scores); rerunning with the same
arguments replays the stored generations through the optimiser (checking that it asks for
the same points) and continues, so an interrupted run ends where an uninterrupted one does.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import sys
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager
from typing import Any, Iterator

import numpy as np

from .. import _native
from .._native import InputError, InputTypeError, Scenario
from ..scenario import scene_list
from .objective import default_objective, summarize
from .result import TuneResult
from .space import Space, nested

__all__ = ["tune", "candidate_scenes"]

Objective = Callable[[Sequence[dict[str, Any]], dict[str, Any]], float]

STUDY_VERSION = 1


def _need_cma() -> Any:
    try:
        import cma  # type: ignore[import-untyped]
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(f"pyfuzzy.tune needs the cma package ({e}); install pyfuzzy[tune]") from None
    return cma


def candidate_scenes(scenes: Sequence[Scenario], values: Mapping[str, Any], base: Mapping[str, Any] | None = None) -> list[Scenario]:
    """``scenes`` with ``base`` (a ``[controller]`` dict replacing theirs, if given) and the
    dotted overrides ``values`` applied (``{"controller.K": [20, 60]}``), recording off."""
    nested(values)  # the keys' shape checked once (a key inside a non-table value is an error)
    changes = {**values, "sim.record": False}
    out = []
    for s in scenes:
        if base is not None:
            s = s.replace({"controller": dict(base)})
        out.append(s.replace(changes))
    return out


def _run_scenes(scenes: list[Scenario]) -> list[dict[str, Any]]:
    """Dask task: scenarios (pickled by value) -> their metrics (imported by workers by name)."""
    return [dict(r.metrics) for r in _native.simulate_batch(scenes, threads=1, progress=False)]


def _evaluate(
    runs: list[list[Scenario]], threads: int | None, client: Any
) -> list[list[dict[str, Any]]]:
    flat = [s for rs in runs for s in rs]
    if client is None:
        metrics = [dict(r.metrics) for r in _native.simulate_batch(flat, threads=threads)]
    else:
        futures = [client.submit(_run_scenes, rs, pure=False) for rs in runs]
        per = client.gather(futures)
        metrics = [m for ms in per for m in ms]
    out = []
    k = 0
    for rs in runs:
        ms = metrics[k : k + len(rs)]
        for m, s in zip(ms, rs):
            m["duration"] = float(s.sim["duration"])
        out.append(ms)
        k += len(rs)
    return out


def _fingerprint(scenes: Sequence[Scenario], base: Mapping[str, Any] | None) -> str:
    h = hashlib.sha256()
    for s in scenes:
        h.update(s.to_toml().encode())
    h.update(json.dumps(base, sort_keys=True, default=str).encode())
    return h.hexdigest()[:16]


@contextmanager
def _own_rng(state: list[Any]) -> Iterator[None]:
    """Runs with numpy's global random state set to ``state[0]`` (cma draws from it) and
    stores it back afterwards; the caller's global state is restored."""
    outer = np.random.get_state()
    np.random.set_state(state[0])
    try:
        yield
    finally:
        state[0] = np.random.get_state()
        np.random.set_state(outer)


_STEP = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _lookup(tables: Any, key: str) -> Any:
    """The value at the dotted, indexed path ``key`` (``controller.K``,
    ``controller.table[1][2][3]``, ``obstacles[0].radius``) in nested dicts and lists, or
    None where the path does not lead."""
    v = tables
    for name, index in _STEP.findall(key):
        if name:
            v = v.get(name) if isinstance(v, dict) else None
        else:
            i = int(index)
            v = v[i] if isinstance(v, (list, tuple, np.ndarray)) and i < len(v) else None
        if v is None:
            return None
    return v


def _current(scene: Scenario, space: Space) -> dict[str, Any]:
    """Values of the space's keys in ``scene`` where known (its tables, the controller's
    gains with their defaults, e.g. one consequent ``controller.table[1][2][3]`` of a
    controller with a table, the safety filter's settings as a run uses them, or their
    defaults when the scene has no filter), the box centre otherwise: the optimiser's start."""
    out: dict[str, Any] = {}
    tables = scene.to_dict()
    tables["sim"] = {**tables.get("sim", {}), **dict(scene.sim)}
    if any(d.key.startswith("safety.") for d in space.dims):
        # A safety key tunes a filter that is on (candidate_scenes writes the table): start
        # it from the settings the run would use.
        safety = scene.safety
        if safety is None:
            safety = scene.replace({"safety": {}}).safety
        tables["safety"] = {**(safety or {}), **tables.get("safety", {})}
    if scene.controller_kind != "harmonic":
        tables["controller"] = {**tables.get("controller", {}), **dict(scene.controller().gains)}
    for d in space.dims:
        if d.key in out:
            continue
        v: Any = _lookup(tables, d.key)
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, (int, float)) and not isinstance(v, bool) and d.key in space.arrays:
            v = [float(v)] * space.arrays[d.key]
        ok = v is not None and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
            for x in (v if isinstance(v, list) else [v])
        )
        if ok:
            out[d.key] = v
        else:
            out[d.key] = [0.5 * (d.lo + d.hi)] * space.arrays[d.key] if d.key in space.arrays else 0.5 * (d.lo + d.hi)
    return out


def _progress_print(info: dict[str, Any]) -> None:
    b = info["best"]
    print(
        f"tune: generation {info['generation']}/{info['generations']}, {info['evaluations']} candidates, "
        f"best score {b['score']:.4g} (collisions {b['collision_rate']:.2f}, success {b['success_rate']:.2f}, "
        f"mean time {b['mean_time']:.2f} s)",
        file=sys.stderr,
        flush=True,
    )


def tune(
    space: Mapping[str, Any],
    scenes: Sequence[Scenario] | Scenario,
    objective: Objective | None = None,
    budget: int = 60,
    seed: int = 0,
    client: Any = None,
    *,
    base: Mapping[str, Any] | None = None,
    start: Mapping[str, Any] | None = None,
    popsize: int | None = None,
    sigma0: float = 0.25,
    study: str | os.PathLike[str] | None = None,
    threads: int | None = None,
    progress: bool | Callable[[dict[str, Any]], Any] | None = None,
) -> TuneResult:
    """Tunes the scenario settings of ``space`` on ``scenes`` (module docs).

    * ``space``: dotted key -> ``(lo, hi)`` or a list of them per joint (:mod:`.space`).
    * ``scenes``: Scenarios; every candidate runs on all of them.
    * ``objective``: ``(metrics, params) -> float``, lower is better: ``metrics`` the list of
      the candidate's runs' metrics (one per scene, each with its ``duration`` added),
      ``params`` its dotted values (default: collisions, then success, then time to goal).
    * ``budget``: candidates to evaluate (whole generations of ``popsize``: ``budget //
      popsize`` of them, at least one), besides the start point, which is evaluated first.
    * ``seed``: the optimiser's seed (int >= 0).
    * ``client``: a ``dask.distributed.Client``: each candidate's runs become one task.
    * ``base``: a ``[controller]`` dict replacing the scenes' controllers before the
      overrides (e.g. ``{"kind": "fuzzy"}``).
    * ``start``: dotted key -> value to start from (default: the first scene's values).
    * ``study``: a JSON-lines file to record to and resume from.
    * ``progress``: True prints the best so far after each generation (stderr); a callable
      gets a dict (generation, generations, evaluations, best).
    """
    cma = _need_cma()
    sp = Space(space)
    scenes = scene_list(scenes)
    for name, v, lo in (("budget", budget, 1), ("seed", seed, 0)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
            raise InputError(f"`{name}` must be an int >= {lo}, got {v!r}")
    if objective is not None and not callable(objective):
        raise InputTypeError(f"`objective` must be callable, got {type(objective).__name__}")
    obj: Objective = default_objective if objective is None else objective
    n = len(sp)
    lam = int(popsize) if popsize is not None else 4 + int(3 * math.log(max(n, 1)))
    if lam < 2:
        raise InputError(f"`popsize` must be >= 2, got {popsize!r}")
    if not (isinstance(sigma0, (int, float)) and 0 < sigma0 <= 1):
        raise InputError(f"`sigma0` must be in (0, 1] (a fraction of the box), got {sigma0!r}")
    generations = max(1, int(budget) // lam)
    if base is not None:
        scenes0 = [s.replace({"controller": dict(base)}) for s in scenes[:1]]
    else:
        scenes0 = scenes[:1]
    start_values = dict(_current(scenes0[0], sp))
    if start is not None:
        start_values.update(dict(start))
    x0 = sp.unit(start_values)
    # Validate the start (and the space's keys) on every scene once, with clear errors.
    candidate_scenes(scenes, sp.values(x0.tolist()), base)

    header = {
        "pyfuzzy_tune_study": STUDY_VERSION,
        "space": sp.describe(),
        "seed": int(seed),
        "popsize": lam,
        "sigma0": float(sigma0),
        "x0": x0.tolist(),
        "scenes": _fingerprint(scenes, base),
        "objective": getattr(obj, "__qualname__", repr(obj)),
    }
    stored: list[dict[str, Any]] = []
    study_name = "" if study is None else os.fspath(study)
    if study is not None and os.path.exists(study) and os.path.getsize(study) > 0:
        with open(study) as f:
            lines = [json.loads(line) for line in f if line.strip()]
        if not lines or lines[0].get("pyfuzzy_tune_study") != STUDY_VERSION:
            raise InputError(f"study {study_name!r} is not a pyfuzzy tune study file")
        old = lines[0]
        for k in header:
            if old.get(k) != header[k]:
                raise InputError(
                    f"study {study_name!r} was made with another {k!r} "
                    f"({old.get(k)!r}, now {header[k]!r}); use a new study file"
                )
        stored = lines[1:]

    rng_state = [np.random.RandomState(int(seed) + 1).get_state()]
    opts = {
        "seed": int(seed) + 1,  # cma takes 0 as "random"
        "bounds": [0.0, 1.0],
        "popsize": lam,
        "verbose": -9,
        "verb_log": 0,
        "verb_disp": 0,
        "maxfevals": float("inf"),
    }
    # cma does not support one dimension (its step-size limits fail on a 1-D problem,
    # pycma issues 86 and 302): a one-coordinate space gets a second, ignored coordinate.
    n = len(x0)
    pad = [0.5] if n == 1 else []
    with _own_rng(rng_state):
        es = cma.CMAEvolutionStrategy(x0.tolist() + pad, float(sigma0), opts)

    rows: list[dict[str, Any]] = []

    def record(gen: int, xs: list[list[float]], metrics: list[list[dict[str, Any]]], scores: list[float]) -> None:
        for x, ms, f in zip(xs, metrics, scores):
            vals = sp.values(x)
            rows.append({
                "candidate": len(rows), "generation": gen, "score": float(f),
                **summarize(ms), "params": vals, "unit": list(map(float, x)), "metrics": ms,
            })

    def run(xs: list[list[float]]) -> tuple[list[list[dict[str, Any]]], list[float]]:
        runs = [candidate_scenes(scenes, sp.values(x), base) for x in xs]
        metrics = _evaluate(runs, threads, client)
        scores = [float(obj(ms, sp.values(x))) for ms, x in zip(metrics, xs)]
        for f in scores:
            if not math.isfinite(f):
                raise InputError(f"the objective returned {f!r}; it must return a finite number")
        return metrics, scores

    def write(line: dict[str, Any]) -> None:
        if study is None:
            return
        new = not os.path.exists(study) or os.path.getsize(study) == 0
        with open(study, "a") as f:
            if new:
                f.write(json.dumps(header) + "\n")
            f.write(json.dumps(line, default=_json_default) + "\n")
            f.flush()
            os.fsync(f.fileno())

    # Generation 0: the start point alone (not told to the optimiser).
    if stored and stored[0].get("generation") == 0:
        g0 = stored.pop(0)
        record(0, g0["x"], g0["metrics"], g0["scores"])
    else:
        if stored:
            raise InputError(f"study {study_name!r} is damaged (no generation 0)")
        x_start = [x0.tolist()]
        m0, f0 = run(x_start)
        record(0, x_start, m0, f0)
        write({"generation": 0, "x": x_start, "metrics": m0, "scores": f0})
    report: Callable[[dict[str, Any]], Any] | None
    report = _progress_print if progress is True else (progress if callable(progress) else None)
    stopped = None
    for gen in range(1, generations + 1):
        with _own_rng(rng_state):
            asked = [list(map(float, x)) for x in es.ask()]
        X = [x[:n] for x in asked]
        if stored:
            line = stored.pop(0)
            if line.get("generation") != gen or not np.array_equal(np.asarray(line["x"]), np.asarray(X)):
                raise InputError(
                    f"study {study_name!r}: generation {gen} does not replay (another cma "
                    "version, or a damaged file); use a new study file"
                )
            metrics, scores = line["metrics"], line["scores"]
        else:
            metrics, scores = run(X)
            write({"generation": gen, "x": X, "metrics": metrics, "scores": scores})
        record(gen, X, metrics, scores)
        with _own_rng(rng_state):
            es.tell(asked, scores)
        if report is not None:
            best = min(rows, key=lambda r: r["score"])
            report({"generation": gen, "generations": generations, "evaluations": len(rows) - 1, "best": best})
        stop = es.stop()
        if stop:
            stopped = {k: (v if isinstance(v, (int, float, str)) else str(v)) for k, v in dict(stop).items()}
            break
    return TuneResult.from_rows(rows, sp, scenes, base, stopped)


def _json_default(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return str(v)
