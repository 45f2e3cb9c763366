"""Rolling a teacher through scenes and labelling states for :func:`fit_rule_base`.

A *teacher* is one of

* a controller kind (``"harmonic"``), a ``[controller]`` dict (``{"kind": "khatib",
  "eta": 0.5}``) or one of our ``Controller`` objects (its kind and gains): it is run on each
  scene's own arm and obstacles (a harmonic field is built per scene) by ``simulate_batch``,
  and its command ``tau_command`` (before any torque shaping) is the label;
* a Python callable ``teacher(q, qdot, q_goal, t, obstacles) -> tau`` (rad, rad/s, rad, s,
  a list of ``Obstacle``; N m, a pair): rolled in Python with ``TwoLinkArm.step`` at the
  scene's control rate, substeps and integrator (no contact handling: a run that reaches
  its goal and settles stops, any other runs its full duration).

For every recorded state the *student* (the fuzzy controller being fitted, with its
memberships, ``d_a``, ``kd``, ``kp``) is asked what it would see: ``e_f = q - q_d`` and the
signed clipped distance ``d`` per joint (``+inf`` when nothing is sensed), through
``FuzzyController.control``. The label of joint ``i`` is what the teacher applies beyond
the student's fixed terms, eq. (17): ``y_i = tau_i - G_i(q) + kd_i qdot_i + kp_i e_f_i``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _native
from .._native import Controller, FuzzyController, InputError, InputTypeError, Scenario
from ..scenario import with_changes

FloatArray = npt.NDArray[np.float64]
TeacherFn = Callable[..., Any]

__all__ = ["Samples", "teacher_config", "roll_teacher", "relabel", "student_samples"]


@dataclass
class Samples:
    """Per joint: the student's inputs ``e`` (rad), ``d`` (m, inf = unsensed) and the
    label ``y`` (N m), as lists of arrays (one per scene and round)."""

    e: list[list[FloatArray]] = field(default_factory=lambda: [[], []])
    d: list[list[FloatArray]] = field(default_factory=lambda: [[], []])
    y: list[list[FloatArray]] = field(default_factory=lambda: [[], []])

    def add(self, e: FloatArray, d: FloatArray, y: FloatArray) -> None:
        for j in range(2):
            self.e[j].append(e[:, j].copy())
            self.d[j].append(d[:, j].copy())
            self.y[j].append(y[:, j].copy())

    def joint(self, j: int) -> tuple[FloatArray, FloatArray, FloatArray]:
        def cat(xs: list[FloatArray]) -> FloatArray:
            return np.concatenate(xs) if xs else np.zeros(0)

        return cat(self.e[j]), cat(self.d[j]), cat(self.y[j])


def teacher_config(teacher: Any) -> dict[str, Any] | None:
    """The ``[controller]`` dict of a kind, dict or Controller teacher; None for a callable."""
    if isinstance(teacher, str):
        return {"kind": teacher}
    if isinstance(teacher, Mapping):
        if "kind" not in teacher:
            raise InputError("a teacher dict needs a 'kind' key (a [controller] table)")
        return dict(teacher)
    if isinstance(teacher, Controller):
        gains = {k: v for k, v in dict(teacher.gains).items() if v is not None}
        return {"kind": teacher.name, **gains}
    if callable(teacher):
        return None
    raise InputTypeError(
        "`teacher` must be a controller kind, a [controller] dict, a Controller or a callable "
        f"(q, qdot, q_goal, t, obstacles) -> tau, got {type(teacher).__name__}"
    )


def _stride(scene: Scenario, dt: float | None) -> int:
    rate = float(scene.sim["control_rate"])
    if dt is None:
        return 1
    return max(1, int(round(dt * rate)))


def _student(scene: Scenario, gains: Mapping[str, Any]) -> FuzzyController:
    return FuzzyController(scene.arm, **{k: v for k, v in gains.items() if k != "table"})


def student_samples(
    scene: Scenario,
    gains: Mapping[str, Any],
    t: FloatArray,
    q: FloatArray,
    qdot: FloatArray,
    tau: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(e, d, y)`` (n, 2) each for the states ``t, q, qdot`` and applied torques ``tau``
    of a run on ``scene`` (module docs)."""
    ctrl = _student(scene, gains)
    obstacles = scene.obstacles
    goal = scene.goal
    rng = float(scene.sim["sensing_range"])
    n = t.size
    e = np.empty((n, 2))
    d = np.empty((n, 2))
    for k in range(n):
        out = ctrl.control(q[k], qdot[k], goal, float(t[k]), obstacles, rng)
        d[k] = out.d
    # The rule base's error input e_f = q - q_d (docs/design.md section 1), not the
    # observation's e (q_d - q for every controller).
    e[:] = q - np.asarray(goal, dtype=np.float64)
    g = ctrl.gains
    kd = np.broadcast_to(np.asarray(g["kd"], dtype=np.float64), (2,))
    kp = np.broadcast_to(np.asarray(g["kp"], dtype=np.float64), (2,))
    grav = np.asarray(scene.arm.gravity(q)).reshape(n, 2) if n else np.zeros((0, 2))
    y = tau - grav + kd * qdot + kp * e
    return e, d, y


def _python_rollout(
    scene: Scenario, teacher: TeacherFn, stride: int
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    sim = scene.sim
    arm = scene.arm
    obstacles = scene.obstacles
    goal = np.asarray(scene.goal, dtype=np.float64)
    rate = float(sim["control_rate"])
    sub = int(sim["substeps"])
    h = 1.0 / rate
    integ = str(sim["integrator"])
    ticks = int(math.floor(float(sim["duration"]) * rate + 1e-9))
    tol, settle_speed = float(sim["goal_tolerance"]), float(sim["settle_speed"])
    settle_ticks = int(round(float(sim["settle_time"]) * rate))
    q = np.asarray(scene.start, dtype=np.float64).copy()
    qdot = np.asarray(scene.start_qdot, dtype=np.float64).copy()
    rows: list[tuple[float, FloatArray, FloatArray, FloatArray]] = []
    settled = 0
    for k in range(ticks):
        t = k * h
        tau = np.asarray(teacher(q.copy(), qdot.copy(), goal.copy(), t, obstacles), dtype=np.float64)
        if tau.shape != (2,) or not np.isfinite(tau).all():
            raise InputError(
                f"the teacher returned {tau!r} at t = {t} s on scene {scene.name!r}; "
                "expected 2 finite torques (N m)"
            )
        if k % stride == 0:
            rows.append((t, q.copy(), qdot.copy(), tau))
        for _ in range(sub):
            q, qdot = arm.step(q, qdot, tau, h / sub, integ)
        near = np.abs(goal - q).max() <= tol and np.abs(qdot).max() <= settle_speed
        settled = settled + 1 if near else 0
        if sim["stop_on_settle"] and settled > settle_ticks:
            break
    if not rows:
        z = np.zeros((0, 2))
        return np.zeros(0), z, z, z
    return (
        np.array([r[0] for r in rows]),
        np.array([r[1] for r in rows]),
        np.array([r[2] for r in rows]),
        np.array([r[3] for r in rows]),
    )


def _batch(
    runs: list[Scenario], threads: int | None, skipped: list[tuple[str, str]]
) -> list[Any]:
    """``simulate_batch`` of ``runs``; if one cannot run (a harmonic field that cannot be
    built for a scene, say), the runs one by one, the failures as None with their message
    in ``skipped``."""
    try:
        return list(_native.simulate_batch(runs, threads=threads))
    except _native.PyfuzzyError:
        out: list[Any] = []
        for s in runs:
            try:
                out.append(_native.simulate(s))
            except _native.PyfuzzyError as e:
                skipped.append((s.name, str(e)))
                out.append(None)
        return out


def _recorded(
    controller: dict[str, Any],
    scenes: Sequence[Scenario],
    dt: float | None,
    threads: int | None,
    skipped: list[tuple[str, str]],
) -> Iterator[tuple[Scenario, Any, slice, FloatArray, FloatArray, FloatArray]]:
    """``controller`` (a ``[controller]`` dict) run on every scene, recorded: for each
    scene it ran on, the scene, the result, the slice of its samples every ``dt`` s
    (:func:`_stride`) and those samples' ``t``, ``q``, ``qdot``. A scene it cannot run
    on is named in ``skipped`` (:func:`_batch`)."""
    runs = [
        with_changes(with_changes(s, replace=True, controller=controller), sim={"record": True})
        for s in scenes
    ]
    for s, r in zip(scenes, _batch(runs, threads, skipped)):
        if r is None:
            continue
        sl = slice(None, None, _stride(s, dt))
        yield s, r, sl, np.asarray(r.t)[sl], np.asarray(r.q)[sl], np.asarray(r.qdot)[sl]


def roll_teacher(
    teacher: Any,
    scenes: Sequence[Scenario],
    gains: Mapping[str, Any],
    dt: float | None,
    threads: int | None = None,
    skipped: list[tuple[str, str]] | None = None,
) -> tuple[Samples, list[dict[str, Any]]]:
    """The teacher's own runs on ``scenes``, sampled every ``dt`` s (None: every tick), as
    student samples; also the teacher runs' metrics. Scenes the teacher cannot run on are
    left out and named in ``skipped`` (scene name, error)."""
    cfg = teacher_config(teacher)
    out = Samples()
    metrics: list[dict[str, Any]] = []
    skipped = [] if skipped is None else skipped
    if cfg is not None:
        for s, r, sl, t, q, qdot in _recorded(cfg, scenes, dt, threads, skipped):
            e, d, y = student_samples(s, gains, t, q, qdot, np.asarray(r.tau_command)[sl])
            out.add(e, d, y)
            metrics.append(dict(r.metrics))
        return out, metrics
    for s in scenes:
        t, q, qdot, tau = _python_rollout(s, teacher, _stride(s, dt))
        e, d, y = student_samples(s, gains, t, q, qdot, tau)
        out.add(e, d, y)
        metrics.append({})
    return out, metrics


def relabel(
    teacher: Any,
    scenes: Sequence[Scenario],
    student_config: Mapping[str, Any],
    gains: Mapping[str, Any],
    dt: float | None,
    threads: int | None = None,
    skipped: list[tuple[str, str]] | None = None,
) -> tuple[Samples, list[dict[str, Any]]]:
    """DAgger: run the student (``student_config``, a fuzzy ``[controller]`` dict with its
    table) on ``scenes`` and label the states it visits with the teacher's torque there."""
    cfg = teacher_config(teacher)
    skipped = [] if skipped is None else skipped
    out = Samples()
    metrics: list[dict[str, Any]] = []
    for s, r, _, t, q, qdot in _recorded(dict(student_config), scenes, dt, threads, skipped):
        obstacles = s.obstacles
        goal = s.goal
        rng = float(s.sim["sensing_range"])
        tau = np.empty_like(q)
        if cfg is not None:
            try:
                tc = with_changes(s, replace=True, controller=cfg).controller()
            except _native.PyfuzzyError as err:
                skipped.append((s.name, str(err)))
                continue
            for i in range(t.size):
                tau[i] = tc.torque(q[i], qdot[i], goal, float(t[i]), obstacles, rng)
        else:
            for i in range(t.size):
                tau[i] = np.asarray(teacher(q[i].copy(), qdot[i].copy(), np.asarray(goal), float(t[i]), obstacles))
            if not np.isfinite(tau).all():
                raise InputError("the teacher returned a non-finite torque while relabelling")
        e, d, y = student_samples(s, gains, t, q, qdot, tau)
        out.add(e, d, y)
        metrics.append(dict(r.metrics))
    return out, metrics
