"""``fit_rule_base``: the consequents of the paper's rule base fitted to a teacher.

See :mod:`.rollout` for teachers and labels, :mod:`.memberships` for the firing strengths
and :mod:`.solve` for the least squares. The fitted tables are in N m (the torque each rule
commands, ``K_i`` times the dimensionless consequent); ``FitResult.controller`` runs them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from .._native import FuzzyController, InputError, InputTypeError, PaperFis, Scenario
from ..scenario import scene_list
from .memberships import Factors, Partition, factors
from .result import FitResult
from .rollout import Samples, relabel, roll_teacher, teacher_config
from .solve import NormalEquations, solve

FloatArray = npt.NDArray[np.float64]

__all__ = ["fit_rule_base", "fit_samples", "TABLE_2"]

#: Table 2 of the paper (dimensionless), rows BN..BP of e_f, columns FL..FR of d.
TABLE_2: FloatArray = np.asarray(PaperFis(1.0, 0.1, 0.2).table)

_MEMBERSHIP_KEYS = ("E", "Dm", "Df")
_GAIN_KEYS = ("K", "d_a", "kd", "kp")


def fit_samples(
    e: Any,
    d: Any,
    y: Any,
    E: float,
    Dm: float,
    Df: float,
    *,
    antisymmetric: bool = False,
    bounds: tuple[Any, Any] | None = None,
    ridge: float = 0.0,
    prior: Any = None,
) -> tuple[FloatArray, npt.NDArray[np.bool_], FloatArray]:
    """One joint's 5 x 6 consequents (units of ``y``) from samples: inputs ``e`` (rad,
    ``e_f = q - q_d``), ``d`` (m, signed clipped distance, ``+inf`` unsensed), targets ``y``.
    Returns ``(table, visited, residuals)``: ``visited`` marks the cells some sample fired,
    ``residuals = y - prediction``. Options as in :func:`fit_rule_base`."""
    f = factors(e, d, Partition(E, Dm, Df))
    ne = NormalEquations.from_factors(f, y)
    table = solve(ne, antisymmetric=antisymmetric, ridge=ridge, prior=prior, bounds=bounds)
    return table, (ne.mass > 0).reshape(5, 6), _residuals(f, table, y)


def _residuals(f: Factors, table: FloatArray, y: Any) -> FloatArray:
    t = table.ravel()
    a, b = f.r0 * 6, f.r1 * 6
    pred = f.mu0 * (f.nu0 * t[a + f.c0] + f.nu1 * t[a + f.c1]) + f.mu1 * (
        f.nu0 * t[b + f.c0] + f.nu1 * t[b + f.c1]
    )
    out: FloatArray = np.asarray(y, dtype=np.float64).ravel() - pred
    return out


def _pair(name: str, v: Any) -> tuple[float, float]:
    a = np.broadcast_to(np.asarray(v, dtype=np.float64), (2,))
    return float(a[0]), float(a[1])


def _student_gains(memberships: Any, gains: Mapping[str, Any] | None) -> dict[str, Any]:
    base = dict(FuzzyController().gains)
    base.pop("table", None)
    if memberships is not None:
        if isinstance(memberships, FuzzyController):
            m = {k: memberships.gains[k] for k in _MEMBERSHIP_KEYS}
        elif isinstance(memberships, Mapping):
            unknown = set(memberships) - set(_MEMBERSHIP_KEYS)
            if unknown:
                raise InputError(
                    f"`memberships`: unknown key {sorted(unknown)[0]!r} (expected E, Dm, Df)"
                )
            m = dict(memberships)
        else:
            raise InputTypeError(
                "`memberships` must be a dict of E, Dm, Df or a FuzzyController, got "
                f"{type(memberships).__name__}"
            )
        base.update(m)
    if gains is not None:
        unknown = set(gains) - set(_GAIN_KEYS)
        if unknown:
            raise InputError(f"`gains`: unknown key {sorted(unknown)[0]!r} (expected K, d_a, kd, kp)")
        base.update(dict(gains))
    # Validated once by the controller itself (errors name the key).
    ctrl = FuzzyController(**base)
    out = dict(ctrl.gains)
    out.pop("table", None)
    if min(_pair("K", out["K"])) <= 0.0:
        raise InputError(f"`K` must be > 0 for a fitted table (tables = K * consequents), got {out['K']!r}")
    return out


def _per_joint_table(name: str, v: Any, allow_inf: bool = False) -> FloatArray:
    a = np.asarray(v, dtype=np.float64)
    if a.ndim == 0 or a.shape == (5, 6):
        a = np.broadcast_to(a, (2, 5, 6))
    if a.shape != (2, 5, 6):
        raise InputError(f"`{name}` must be a number, shape (5, 6) or (2, 5, 6), got {a.shape}")
    if np.isnan(a).any() or (not allow_inf and not np.isfinite(a).all()):
        raise InputError(f"`{name}` must have {'no NaN' if allow_inf else 'finite'} entries")
    out: FloatArray = np.array(a, dtype=np.float64)
    return out


def fit_rule_base(
    teacher: Any,
    scenes: Sequence[Scenario] | Scenario,
    memberships: Any = None,
    *,
    gains: Mapping[str, Any] | None = None,
    antisymmetric: bool = False,
    bounds: tuple[Any, Any] | None = None,
    ridge: float = 0.0,
    prior: Any = "table2",
    dagger: int = 0,
    dt: float | None = 0.01,
    threads: int | None = None,
) -> FitResult:
    """Fits the paper's rule base (one 5 x 6 table per joint) to ``teacher`` on ``scenes``.

    * ``teacher``: a controller kind (``"harmonic"``), a ``[controller]`` dict, a
      ``Controller`` or a callable ``(q, qdot, q_goal, t, obstacles) -> tau``
      (:mod:`pyfuzzy.fit.rollout`).
    * ``memberships``: the student's sets, a dict of ``E`` (rad), ``Dm``, ``Df`` (m), each
      one number or a pair per joint, or a FuzzyController to take them from; default the
      paper's (``E = (1.5, 3.0)``, ``Dm = (0.05, 0.2)``, ``Df = (0.15, 0.35)``).
    * ``gains``: the student's other gains ``K`` (N m per unit; the fitted table is divided
      by it for the controller), ``d_a``, ``kd``, ``kp``; default the paper's.
    * ``antisymmetric``: tie ``T(-e, -d) = -T(e, d)`` (15 unknowns per joint).
    * ``bounds``: ``(lo, hi)`` in N m, numbers or (5, 6) / (2, 5, 6) arrays.
    * ``ridge``: ``lambda ||T - prior||^2`` (lambda in units of squared firing strength,
      i.e. comparable to a count of samples); cells no sample fires take the prior anyway.
    * ``prior``: ``"table2"`` (``K`` times Table 2), ``"zero"``, or an array in N m.
    * ``dagger``: rounds of DAgger (roll the fitted controller, label the states it visits
      with the teacher, refit on everything so far).
    * ``dt``: sampling interval of the runs (s; None = every control tick).

    Scenes the teacher cannot run on (a harmonic field that cannot be built there) are left
    out and listed in ``FitResult.skipped``.
    """
    scenes = scene_list(scenes)
    if isinstance(dagger, bool) or not isinstance(dagger, int) or dagger < 0:
        raise InputError(f"`dagger` must be an int >= 0, got {dagger!r}")
    if dt is not None and (isinstance(dt, bool) or not np.isfinite(dt) or dt <= 0):
        raise InputError(f"`dt` must be > 0 s or None, got {dt!r}")
    g = _student_gains(memberships, gains)
    K = np.asarray(_pair("K", g["K"]))
    if isinstance(prior, str):
        if prior == "table2":
            prior_t = K[:, None, None] * TABLE_2[None]
        elif prior == "zero":
            prior_t = np.zeros((2, 5, 6))
        else:
            raise InputError(f"`prior` must be 'table2', 'zero' or an array, got {prior!r}")
    else:
        prior_t = _per_joint_table("prior", prior)
    lo_t = hi_t = None
    if bounds is not None:
        if not isinstance(bounds, (tuple, list)) or len(bounds) != 2:
            raise InputError("`bounds` must be a pair (lo, hi)")
        lo_t = _per_joint_table("bounds[0]", bounds[0], allow_inf=True)
        hi_t = _per_joint_table("bounds[1]", bounds[1], allow_inf=True)
    parts = [Partition(*(_pair(k, g[k])[j] for k in _MEMBERSHIP_KEYS)) for j in range(2)]

    skipped: list[tuple[str, str]] = []
    samples, teacher_metrics = roll_teacher(teacher, scenes, g, dt, threads, skipped)
    if not teacher_metrics and teacher_config(teacher) is not None:
        raise InputError(
            f"the teacher could not run on any scene (first: {skipped[0][0]}: {skipped[0][1]})"
        )
    rounds: list[dict[str, Any]] = []

    def fit(s: Samples) -> tuple[FloatArray, npt.NDArray[np.bool_], FloatArray, list[FloatArray]]:
        tables = np.zeros((2, 5, 6))
        mass = np.zeros((2, 5, 6))
        res: list[FloatArray] = []
        for j in range(2):
            e, d, y = s.joint(j)
            f = factors(e, d, parts[j])
            ne = NormalEquations.from_factors(f, y)
            b = None if lo_t is None or hi_t is None else (lo_t[j], hi_t[j])
            tables[j] = solve(ne, antisymmetric=antisymmetric, ridge=ridge, prior=prior_t[j], bounds=b)
            mass[j] = ne.mass.reshape(5, 6)
            res.append(_residuals(f, tables[j], y))
        return tables, mass > 0, mass, res

    tables, visited, mass, residuals = fit(samples)
    rounds.append(_round_info(0, samples, residuals, teacher_metrics))
    for r in range(1, dagger + 1):
        cfg = _config(g, tables, K)
        extra, student_metrics = relabel(teacher, scenes, cfg, g, dt, threads, skipped)
        for j in range(2):
            samples.e[j] += extra.e[j]
            samples.d[j] += extra.d[j]
            samples.y[j] += extra.y[j]
        tables, visited, mass, residuals = fit(samples)
        rounds.append(_round_info(r, samples, residuals, student_metrics))
    return FitResult(
        tables=tables,
        visited=visited,
        mass=mass,
        residuals=residuals,
        gains=g,
        config=_config(g, tables, K),
        rounds=rounds,
        antisymmetric=antisymmetric,
        skipped=skipped,
    )


def _config(g: Mapping[str, Any], tables: FloatArray, K: FloatArray) -> dict[str, Any]:
    cfg = {"kind": "fuzzy", **{k: v for k, v in g.items() if v is not None}}
    cfg["table"] = (tables / K[:, None, None]).tolist()
    return cfg


def _round_info(
    r: int, s: Samples, residuals: list[FloatArray], metrics: list[dict[str, Any]]
) -> dict[str, Any]:
    rms = [float(np.sqrt(np.mean(x**2))) if x.size else float("nan") for x in residuals]
    ok = [m.get("success") for m in metrics if m]
    return {
        "round": r,
        "samples": [int(sum(a.size for a in s.y[j])) for j in range(2)],
        "rms": rms,
        "runs_succeeded": None if not ok else int(sum(bool(x) for x in ok)),
        "runs": len(metrics),
    }
