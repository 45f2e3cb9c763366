"""Least squares for the consequents of one joint's 5 x 6 rule base.

Model: a sample with sparse firing strengths ``w`` (:func:`..memberships.firing_strengths`)
and target ``y`` (N m) is ``y ~ sum_k w_k T_k``, ``T`` the 30 consequents in N m (the gain K
times the dimensionless table). The normal equations ``H = A^T A``, ``g = A^T y`` are
accumulated from the factored form (:meth:`NormalEquations.from_factors`: 18 ``bincount``
passes over the samples), so 10^6 samples cost about 0.1 s and no (n, 30) matrix is formed.

Options, all on the 30 x 30 system:

* ``antisymmetric``: ``T(-e, -d) = -T(e, d)``, i.e. cell ``(i, j)`` is minus cell
  ``(4 - i, 5 - j)``; 15 unknowns ``x`` with ``T = P x`` (``P`` has one ``+-1`` per row),
  ``H' = P^T H P``, ``g' = P^T g``.
* ``ridge``: ``lambda * ||T - prior||^2`` added (``prior`` defaults to 0); it is what
  decides cells no sample visits (they come out equal to the prior) and directions the
  data leave undetermined. ``ridge=0`` solves the visited cells exactly (minimum-norm
  deviation from the prior where the data are rank deficient, via ``lstsq``).
* ``bounds``: ``lo <= T <= hi`` (scalars or (5, 6) arrays), by :func:`box_qp`, a primal
  active-set method for ``min 1/2 x^T H x - g^T x`` on a box.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from .._native import InputError
from .memberships import Factors

__all__ = ["NormalEquations", "antisymmetry_map", "box_qp", "solve"]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass
class NormalEquations:
    """``H = A^T A`` (30, 30), ``g = A^T y`` (30,), ``yy = y^T y``, ``n`` samples, and the
    firing-strength mass per cell ``mass = A^T 1`` (30,): 0 for a cell no sample fired."""

    H: FloatArray
    g: FloatArray
    yy: float
    n: int
    mass: FloatArray

    @staticmethod
    def empty() -> "NormalEquations":
        return NormalEquations(np.zeros((30, 30)), np.zeros(30), 0.0, 0, np.zeros(30))

    @staticmethod
    def from_factors(f: Factors, y: Any) -> "NormalEquations":
        """From factored firing strengths (:func:`..memberships.factors`) and targets: the
        samples are grouped by their (r0, r1, c0, c1) pattern (at most 900), so that each
        of the 10 distinct products of two of a sample's 4 weights, the 4 ``w y`` and the
        4 masses take one ``bincount`` over the samples; no (n, 16) array is formed."""
        yv = _targets(y, f.r0.size)
        key = f.key
        w = [f.mu0 * f.nu0, f.mu0 * f.nu1, f.mu1 * f.nu0, f.mu1 * f.nu1]
        nk = 900
        used = np.flatnonzero(np.bincount(key, minlength=nk))
        pr, pc = np.divmod(used, 36)
        r0, r1 = np.divmod(pr, 5)
        c0, c1 = np.divmod(pc, 6)
        cell = [r0 * 6 + c0, r0 * 6 + c1, r1 * 6 + c0, r1 * 6 + c1]
        H = np.zeros((30, 30))
        g = np.zeros(30)
        mass = np.zeros(30)
        for a in range(4):
            ga = np.bincount(key, weights=w[a] * yv, minlength=nk)[used]
            ma = np.bincount(key, weights=w[a], minlength=nk)[used]
            np.add.at(g, cell[a], ga)
            np.add.at(mass, cell[a], ma)
            for b in range(a, 4):
                hab = np.bincount(key, weights=w[a] * w[b], minlength=nk)[used]
                np.add.at(H, (cell[a], cell[b]), hab)
                if b != a:
                    np.add.at(H, (cell[b], cell[a]), hab)
        return NormalEquations(H, g, float(yv @ yv), int(yv.size), mass)

    @staticmethod
    def from_samples(cells: IntArray, weights: FloatArray, y: Any) -> "NormalEquations":
        """From sparse firing strengths (n, m) and targets (n,)."""
        yv = _targets(y, cells.shape[0])
        pair_idx = (cells[:, :, None] * 30 + cells[:, None, :]).ravel()
        pair_w = (weights[:, :, None] * weights[:, None, :]).ravel()
        f64 = np.float64
        H = np.bincount(pair_idx, weights=pair_w, minlength=900).astype(f64).reshape(30, 30)
        g = np.bincount(cells.ravel(), weights=(weights * yv[:, None]).ravel(), minlength=30).astype(f64)
        mass = np.bincount(cells.ravel(), weights=weights.ravel(), minlength=30).astype(f64)
        return NormalEquations(H, g, float(yv @ yv), int(yv.size), mass)

    def __add__(self, other: "NormalEquations") -> "NormalEquations":
        return NormalEquations(
            self.H + other.H, self.g + other.g, self.yy + other.yy, self.n + other.n,
            self.mass + other.mass,
        )


def _targets(y: Any, n: int) -> FloatArray:
    yv = np.asarray(y, dtype=np.float64).ravel()
    if yv.size != n:
        raise InputError(f"`y` must have {n} entries (one per sample), got {yv.size}")
    if not np.isfinite(yv).all():
        k = int(np.flatnonzero(~np.isfinite(yv))[0])
        raise InputError(f"target `y[{k}]` must be finite, got {yv[k]!r}")
    return yv


def antisymmetry_map() -> FloatArray:
    """``P`` (30, 15): ``T = P x`` with ``T[i, j] = -T[4 - i, 5 - j]``. Unknown ``k`` is the
    cell of the ``k``-th pair in row-major order whose partner comes later."""
    P = np.zeros((30, 15))
    k = 0
    for c in range(30):
        i, j = divmod(c, 6)
        partner = (4 - i) * 6 + (5 - j)
        if partner > c:
            P[c, k] = 1.0
            P[partner, k] = -1.0
            k += 1
    return P


def box_qp(
    H: FloatArray, g: FloatArray, lo: FloatArray, hi: FloatArray, max_iter: int = 500
) -> FloatArray:
    """``argmin 1/2 x^T H x - g^T x`` subject to ``lo <= x <= hi`` for a symmetric positive
    definite ``H`` (primal active set: each step solves the free variables with the others
    held at their bounds, walks toward that point until a bound is hit, and frees a held
    variable whose gradient points inside; the objective never increases). Exact at
    termination (KKT to rounding). ``lo`` may be ``-inf``, ``hi`` ``+inf``."""
    n = g.size
    lo = np.broadcast_to(np.asarray(lo, dtype=np.float64), (n,)).copy()
    hi = np.broadcast_to(np.asarray(hi, dtype=np.float64), (n,)).copy()
    if np.any(lo > hi):
        k = int(np.flatnonzero(lo > hi)[0])
        raise InputError(f"bounds: lower bound {lo[k]!r} > upper bound {hi[k]!r} at entry {k}")
    x = np.clip(np.zeros(n), lo, hi)
    # Fixed: -1 at lo, +1 at hi, 0 free. Start with every variable at a bound that the
    # zero start already touches, the rest free.
    fixed = np.zeros(n, dtype=np.int64)
    fixed[x <= lo] = -1
    fixed[(x >= hi) & (fixed == 0)] = 1
    fixed[lo == hi] = -1
    scale = max(1.0, float(np.abs(g).max(initial=0.0)), float(np.abs(H).max(initial=0.0)))
    tol = 1e-12 * scale
    for _ in range(max_iter * n + 1):
        free = fixed == 0
        # Solve for the free variables, the others at their bounds.
        target = x.copy()
        if free.any():
            Hf = H[np.ix_(free, free)]
            rhs = g[free] - H[np.ix_(free, ~free)] @ x[~free]
            target[free] = np.linalg.solve(Hf, rhs)
        step = target - x
        # The longest feasible fraction of the step.
        alpha = 1.0
        blocking = -1
        for kk in np.flatnonzero(free & (step != 0)):
            k = int(kk)
            bound = hi[k] if step[k] > 0 else lo[k]
            a = (bound - x[k]) / step[k]
            if a < alpha:
                alpha, blocking = a, int(k)
        x = x + max(alpha, 0.0) * step
        if blocking >= 0:
            x[blocking] = hi[blocking] if step[blocking] > 0 else lo[blocking]
            fixed[blocking] = 1 if step[blocking] > 0 else -1
            continue
        # At the free optimum: free the held variable that most wants to move inside.
        grad = H @ x - g
        want = np.where(fixed == -1, -grad, np.where(fixed == 1, grad, 0.0))
        want[lo == hi] = 0.0
        k = int(np.argmax(want))
        if want[k] <= tol:
            return np.clip(x, lo, hi)
        fixed[k] = 0
    raise RuntimeError("box_qp did not converge (cycling); report this with the inputs")


def solve(
    ne: NormalEquations,
    *,
    antisymmetric: bool = False,
    ridge: float = 0.0,
    prior: Any = None,
    bounds: tuple[Any, Any] | None = None,
) -> FloatArray:
    """The 30 consequents (5, 6) in N m for the accumulated samples ``ne`` (module docs).
    Cells no sample fired are the prior's (with ``ridge=0`` too). ``prior``: (5, 6) or None
    (zeros); ``bounds``: ``(lo, hi)``, scalars or (5, 6) arrays (N m)."""
    if not np.isfinite(ridge) or ridge < 0.0:
        raise InputError(f"`ridge` must be finite and >= 0, got {ridge!r}")
    p0 = np.zeros(30) if prior is None else _table("prior", prior)
    if antisymmetric:
        P = antisymmetry_map()
        # Project the prior onto the antisymmetric tables.
        x0 = 0.5 * (P.T @ p0)
    else:
        P = np.eye(30)
        x0 = p0
    H = P.T @ ne.H @ P
    g = P.T @ ne.g
    mass = np.abs(P.T) @ ne.mass
    # Solve for the deviation from the prior: H dx = g - H x0.
    rhs = g - H @ x0
    m = H.shape[0]
    visited = mass > 0.0
    Hr = H + ridge * np.eye(m)
    if bounds is not None:
        lo_t = _table("bounds[0]", bounds[0], allow_inf=True)
        hi_t = _table("bounds[1]", bounds[1], allow_inf=True)
        if antisymmetric:
            # x_k = T[c] for the pair's first cell c and -T[partner]: both bounds apply.
            first = np.argmax(P > 0, axis=0)
            second = np.argmax(P < 0, axis=0)
            lo = np.maximum(lo_t[first], -hi_t[second])
            hi = np.minimum(hi_t[first], -lo_t[second])
        else:
            lo, hi = lo_t, hi_t
        if np.any(lo > hi):
            k = int(np.flatnonzero(lo > hi)[0])
            raise InputError(
                f"bounds: empty for unknown {k} (lower {lo[k]!r} > upper {hi[k]!r}; "
                "with antisymmetric=True a cell's bounds must contain minus its partner's)"
            )
        # Unvisited cells without ridge: held at the prior (clipped into the bounds).
        # 1/2 ||A P x - y||^2 + ridge/2 ||x - x0||^2 (+ 1/2 (x_k - x0_k)^2 for an
        # unvisited k; + a 1e-12 relative ridge when ridge = 0, for a definite H).
        Hb = Hr.copy()
        Hb[~visited, ~visited] += 1.0
        if ridge == 0.0:
            Hb += 1e-12 * max(1.0, float(np.abs(np.diag(H)).max())) * np.eye(m)
        x = box_qp(Hb, g + (Hb - H) @ x0, lo, hi)
    else:
        dx = np.zeros(m)
        if visited.any():
            Hv = Hr[np.ix_(visited, visited)]
            dx[visited] = np.linalg.lstsq(Hv, rhs[visited], rcond=None)[0]
        x = x0 + dx
    return (P @ x).reshape(5, 6)


def _table(name: str, v: Any, allow_inf: bool = False) -> FloatArray:
    a = np.asarray(v, dtype=np.float64)
    if a.ndim == 0:
        a = np.full((5, 6), float(a))
    if a.shape != (5, 6):
        raise InputError(f"`{name}` must be a number or shape (5, 6), got shape {a.shape}")
    bad = np.isnan(a) if allow_inf else ~np.isfinite(a)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise InputError(f"`{name}[{i}][{j}]` must be {'a number' if allow_inf else 'finite'}, got {a[i, j]!r}")
    return a.ravel().copy()
