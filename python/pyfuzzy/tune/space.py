"""Search spaces of :func:`pyfuzzy.tune`: dotted scenario keys mapped to bounds.

``{"controller.K": [(5, 30), (30, 100)], "controller.kd": (2, 20)}``: a key is a dotted
path into the scenario's tables (``controller.K``, ``controller.d_a``, ``sim.substeps``
...); its value is ``(lo, hi)`` for one number (a per-joint gain given one number sets both
joints) or a list of ``(lo, hi)``, one per array entry. The optimiser works on the unit
cube; :meth:`Space.values` maps a point of it back (linear, or logarithmic for a bound
given as ``(lo, hi, "log")``, lo > 0).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from .._native import InputError, InputTypeError

__all__ = ["Dim", "Space", "nested"]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Dim:
    """One coordinate: ``key`` (dotted), ``index`` into its array or None, bounds, scale."""

    key: str
    index: int | None
    lo: float
    hi: float
    log: bool

    @property
    def name(self) -> str:
        return self.key if self.index is None else f"{self.key}[{self.index}]"

    def value(self, u: float) -> float:
        u = min(max(float(u), 0.0), 1.0)
        if self.log:
            return math.exp(math.log(self.lo) + u * (math.log(self.hi) - math.log(self.lo)))
        return self.lo + u * (self.hi - self.lo)

    def unit(self, v: float) -> float:
        if self.log:
            u = (math.log(v) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        else:
            u = (v - self.lo) / (self.hi - self.lo)
        return min(max(u, 0.0), 1.0)


def _bound(name: str, b: Any) -> tuple[float, float, bool]:
    if not isinstance(b, (tuple, list)) or len(b) not in (2, 3):
        raise InputError(f"space[{name!r}]: a bound must be (lo, hi) or (lo, hi, 'log'), got {b!r}")
    log = False
    if len(b) == 3:
        if b[2] != "log":
            raise InputError(f"space[{name!r}]: the third entry of a bound must be 'log', got {b[2]!r}")
        log = True
    try:
        lo, hi = float(b[0]), float(b[1])
    except (TypeError, ValueError):
        raise InputTypeError(f"space[{name!r}]: bounds must be numbers, got {b!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or not lo < hi:
        raise InputError(f"space[{name!r}]: need finite lo < hi, got ({lo!r}, {hi!r})")
    if log and lo <= 0:
        raise InputError(f"space[{name!r}]: a log bound needs lo > 0, got {lo!r}")
    return lo, hi, log


class Space:
    """The parsed search space (module docs)."""

    def __init__(self, space: Mapping[str, Any]):
        if not isinstance(space, Mapping) or not space:
            raise InputError("`space` must be a non-empty dict of dotted key -> bounds")
        dims: list[Dim] = []
        self.arrays: dict[str, int] = {}
        for key, b in space.items():
            if not isinstance(key, str) or not key or any(not p for p in key.split(".")):
                raise InputError(f"space: {key!r} is not a dotted scenario key like 'controller.K'")
            if isinstance(b, (list, tuple)) and b and all(isinstance(x, (list, tuple)) for x in b):
                for i, bi in enumerate(b):
                    lo, hi, log = _bound(f"{key}[{i}]", bi)
                    dims.append(Dim(key, i, lo, hi, log))
                self.arrays[key] = len(b)
            else:
                lo, hi, log = _bound(key, b)
                dims.append(Dim(key, None, lo, hi, log))
        self.dims = dims

    def __len__(self) -> int:
        return len(self.dims)

    @property
    def names(self) -> list[str]:
        return [d.name for d in self.dims]

    def values(self, u: Sequence[float]) -> dict[str, Any]:
        """Dotted key -> value (a float, or a list for an array key) at unit point ``u``."""
        out: dict[str, Any] = {}
        for d, x in zip(self.dims, u):
            v = d.value(x)
            if d.index is None:
                out[d.key] = v
            else:
                out.setdefault(d.key, [0.0] * self.arrays[d.key])[d.index] = v
        return out

    def unit(self, values: Mapping[str, Any]) -> FloatArray:
        """The unit point of ``values`` (dotted key -> number or list), clipped into the box."""
        u = np.empty(len(self.dims))
        for k, d in enumerate(self.dims):
            v = values[d.key]
            # A scalar dim over a per-joint value starts from its first entry.
            x = np.atleast_1d(np.asarray(v, dtype=np.float64)).ravel()
            if d.index is not None:
                x = np.broadcast_to(x, (self.arrays[d.key],))
            u[k] = d.unit(float(x[0] if d.index is None else x[d.index]))
        return u

    def describe(self) -> list[dict[str, Any]]:
        return [
            {"name": d.name, "lo": d.lo, "hi": d.hi, "log": d.log} for d in self.dims
        ]


def nested(values: Mapping[str, Any]) -> dict[str, Any]:
    """Dotted keys -> nested tables: ``{"controller.K": 3}`` -> ``{"controller": {"K": 3}}``."""
    out: dict[str, Any] = {}
    for key, v in values.items():
        parts = key.split(".")
        t = out
        for p in parts[:-1]:
            t = t.setdefault(p, {})
            if not isinstance(t, dict):
                raise InputError(f"space: {key!r} goes inside a value that is not a table")
        t[parts[-1]] = v
    return out
