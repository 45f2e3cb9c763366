"""The paper's partitions as vectorised firing strengths (numpy), for fitting.

For one joint with error range ``E`` (rad), near and far distances ``Dm < Df`` (m), the
sets are those of :class:`pyfuzzy.PaperFis` (docs/design.md section 3): ``e_f`` in BN SN
Z SP BP peaking at ``-E, -E/2, 0, E/2, E`` (shoulders beyond), ``d`` in FL L CL | CR R FR
with the sign bit of ``d`` picking the side (``-0.0`` is left: CL; ``+0.0`` right: CR),
peaks ``0, Dm, Df`` of ``|d|`` on each side. Both inputs are partitions of unity, so a
sample fires at most 2 x 2 rules with weights summing to 1 and the controller's output is
``sum_k w_k c_k``: linear in the consequents ``c``. A joint that senses nothing
(``d = +inf``, what the controller reports then) is given the mean of the FL and FR
columns (``PaperFis.evaluate_unsensed``): weights ``mu_e / 2`` on both.

:func:`firing_strengths` returns that sparse form, 4 (cell, weight) pairs per sample,
cells numbered ``row * 6 + column`` (rows BN..BP, columns FL..FR). It equals the
engine's own ``PaperFis.firing_strengths`` to rounding (tests/test_fit.py checks it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from .._native import InputError

__all__ = ["Partition", "firing_strengths"]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class Partition:
    """One joint's sets: ``E`` (rad), ``Dm`` (m), ``Df`` (m), checked like PaperFis."""

    E: float
    Dm: float
    Df: float

    def __post_init__(self) -> None:
        for name in ("E", "Dm", "Df"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
                raise InputError(f"`{name}` must be a number, got {type(v).__name__}")
            if not math.isfinite(float(v)) or float(v) <= 0.0:
                raise InputError(f"`{name}` must be finite and > 0, got {v!r}")
        if not self.Df > self.Dm:
            raise InputError(f"`Df` must be > Dm ({self.Dm!r}), got {self.Df!r}")


def _locate(x: FloatArray, mid: float, end: float) -> tuple[IntArray, FloatArray]:
    """For magnitudes ``x >= 0`` among the peaks ``0, mid, end``: the lower peak's index
    (0 or 1) and the fraction towards the next one, saturating at 1 from ``end`` on."""
    upper = x >= mid
    lo = np.where(upper, mid, 0.0)
    width = np.where(upper, end - mid, mid)
    frac = np.minimum((x - lo) / width, 1.0)
    return upper.astype(np.int64), frac


@dataclass
class Factors:
    """Firing strengths in factored form, per sample: rows ``r0, r1`` of ``e`` with
    memberships ``mu0, mu1`` and columns ``c0, c1`` of ``d`` with ``nu0, nu1``; rule
    ``(r, c)`` fires with ``mu_r * nu_c``. ``key`` numbers the (r0, r1, c0, c1) pattern."""

    r0: IntArray
    r1: IntArray
    mu0: FloatArray
    mu1: FloatArray
    c0: IntArray
    c1: IntArray
    nu0: FloatArray
    nu1: FloatArray

    @property
    def key(self) -> IntArray:
        return ((self.r0 * 5 + self.r1) * 6 + self.c0) * 6 + self.c1

    def weights(self) -> FloatArray:
        """(n, 4): the weights of cells (r0, c0), (r0, c1), (r1, c0), (r1, c1)."""
        return np.stack(
            [self.mu0 * self.nu0, self.mu0 * self.nu1, self.mu1 * self.nu0, self.mu1 * self.nu1], axis=1
        )

    def cells(self) -> IntArray:
        """(n, 4): the cells (``row * 6 + column``) of :meth:`weights`."""
        a, b = self.r0 * 6, self.r1 * 6
        return np.stack([a + self.c0, a + self.c1, b + self.c0, b + self.c1], axis=1)


def factors(e: Any, d: Any, partition: Partition) -> Factors:
    """The factored firing strengths of samples ``e``, ``d`` (see :func:`firing_strengths`)."""
    ev = np.asarray(e, dtype=np.float64).ravel()
    dv = np.asarray(d, dtype=np.float64).ravel()
    if ev.shape != dv.shape:
        raise InputError(f"`e` and `d` must have the same length, got {ev.size} and {dv.size}")
    bad = ~np.isfinite(ev)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise InputError(f"`e[{k}]` must be finite, got {ev[k]!r}")
    bad = np.isnan(dv) | (dv == -np.inf)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise InputError(f"`d[{k}]` must be a number or +inf (nothing sensed), got {dv[k]!r}")
    p = partition
    # e: rows 2 -/+ (index, index + 1) on the side of the sign.
    ie, te = _locate(np.abs(ev), 0.5 * p.E, p.E)
    side = np.where(np.signbit(ev), -1, 1)
    r0 = 2 + side * ie
    r1 = r0 + side
    unsensed = dv == np.inf
    any_unsensed = bool(unsensed.any())
    dd = np.where(unsensed, 0.0, dv) if any_unsensed else dv
    jd, td = _locate(np.abs(dd), p.Dm, p.Df)
    neg = np.signbit(dd)
    dside = np.where(neg, -1, 1)
    c0 = np.where(neg, 2, 3) + dside * jd
    c1 = c0 + dside
    nu0, nu1 = 1.0 - td, td
    if any_unsensed:
        # Unsensed: columns FL and FR, half each.
        c0 = np.where(unsensed, 0, c0)
        c1 = np.where(unsensed, 5, c1)
        nu0 = np.where(unsensed, 0.5, nu0)
        nu1 = np.where(unsensed, 0.5, nu1)
    return Factors(r0, r1, 1.0 - te, te, c0, c1, nu0, nu1)


def firing_strengths(
    e: Any, d: Any, partition: Partition
) -> tuple[IntArray, FloatArray]:
    """Sparse firing strengths of ``n`` samples: ``(cells, weights)``, both shape
    ``(n, 4)``; ``cells`` in ``0..30`` (``row * 6 + column``), ``weights`` >= 0 summing to 1
    per sample (a cell may appear twice with weight 0). ``e``: ``e_f = q - q_d`` (rad);
    ``d``: the signed clipped distance (m), ``+inf`` where nothing is sensed. NaN, or an
    infinite ``e``, raises InputError naming the input and the first bad index."""
    f = factors(e, d, partition)
    return f.cells(), f.weights()


def dense(cells: IntArray, weights: FloatArray) -> FloatArray:
    """The (n, 30) dense matrix of sparse firing strengths (for tests and small n)."""
    n = cells.shape[0]
    a = np.zeros((n, 30))
    np.add.at(a, (np.repeat(np.arange(n), cells.shape[1]), cells.ravel()), weights.ravel())
    return a
