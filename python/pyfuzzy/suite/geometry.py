"""Configuration-space checks of generated scenes, vectorised with numpy.

The suite's validity rule "the goal is reachable in principle" is checked on a grid of
joint angles: the arm's clearance to the *static* obstacles is sampled at
``GRID = (72, 60)`` nodes over ``q1 in [-pi, pi]``, ``q2 in [-Q2_LIMIT, Q2_LIMIT]``
(angles not wrapped, like the harmonic field's domain), a node is free when its clearance
exceeds ``margin``, and start and goal must lie in one 4-connected free component. The
clearance of a node is the distance from ``POINTS`` points spread along each link axis (12: at most 0.08 m apart) to
each obstacle, minus the link radius: a sampled approximation (it over-estimates the true
capsule clearance by a few mm at most for the suite's obstacle sizes), good enough for
a connectivity check. Exact clearances at the start and the goal come from
:meth:`pyfuzzy.TwoLinkArm.link_clearances`.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

__all__ = ["Q2_LIMIT", "GRID", "POINTS", "clearance_grid", "reachable"]

#: The suite arm's elbow range (rad): ``limits.q2 = {min = -2.6, max = 2.6}``.
Q2_LIMIT = 2.6
#: Grid nodes (q1, q2) of the reachability check.
GRID = (72, 60)
#: Sample points per link of the sampled clearance.
POINTS = 12


def _obstacle_distance(points: np.ndarray, obstacle: dict[str, Any]) -> np.ndarray:
    """Signed distance (m) of ``points`` (..., 2) to one obstacle table at its start pose."""
    cx, cy = (float(v) for v in obstacle["center"])
    x, y = points[..., 0] - cx, points[..., 1] - cy
    if obstacle["shape"] == "disk":
        return np.hypot(x, y) - float(obstacle["radius"])
    if obstacle["shape"] == "box":
        a = float(obstacle.get("angle", 0.0))
        ca, sa = math.cos(a), math.sin(a)
        hx, hy = (float(v) for v in obstacle["half_extents"])
        dx = np.abs(ca * x + sa * y) - hx
        dy = np.abs(-sa * x + ca * y) - hy
        outside = np.hypot(np.maximum(dx, 0.0), np.maximum(dy, 0.0))
        return outside + np.minimum(np.maximum(dx, dy), 0.0)
    raise ValueError(f"suite geometry: unsupported shape {obstacle['shape']!r}")


def clearance_grid(
    q1: np.ndarray, q2: np.ndarray, obstacles: Sequence[dict[str, Any]], lengths: Sequence[float], radius: float
) -> np.ndarray:
    """Sampled clearance (m) of the arm over the grid ``q1 x q2`` (rad) to the obstacle
    tables at their start poses, shape (len(q1), len(q2)); ``inf`` without obstacles.
    Link 1 depends on ``q1`` only, so it is sampled once per ``q1``."""
    l1, l2 = lengths
    s = np.linspace(0.0, 1.0, POINTS)
    elbow = np.stack([l1 * np.sin(q1), -l1 * np.cos(q1)], axis=-1)  # (n1, 2)
    p1 = elbow[:, None, :] * s[:, None]  # (n1, P, 2)
    a = q1[:, None] + q2[None, :]
    d2 = np.stack([l2 * np.sin(a), -l2 * np.cos(a)], axis=-1)  # (n1, n2, 2)
    p2 = elbow[:, None, None, :] + d2[:, :, None, :] * s[:, None]  # (n1, n2, P, 2)
    out = np.full((len(q1), len(q2)), np.inf)
    for o in obstacles:
        c1 = _obstacle_distance(p1, o).min(axis=-1)[:, None]
        c2 = _obstacle_distance(p2, o).min(axis=-1)
        out = np.minimum(out, np.minimum(c1, c2) - radius)
    return out


def _node(q: Sequence[float], q1: np.ndarray, q2: np.ndarray) -> tuple[int, int]:
    return int(np.abs(q1 - q[0]).argmin()), int(np.abs(q2 - q[1]).argmin())


def reachable(
    start: Sequence[float],
    goal: Sequence[float],
    static_obstacles: Sequence[dict[str, Any]],
    lengths: Sequence[float],
    radius: float,
    margin: float = 0.0,
) -> bool:
    """True when ``start`` and ``goal`` (rad) lie in one 4-connected component of the free
    grid nodes (clearance > ``margin``) among ``static_obstacles`` (see the module docs)."""
    q1 = np.linspace(-math.pi, math.pi, GRID[0])
    q2 = np.linspace(-Q2_LIMIT, Q2_LIMIT, GRID[1])
    free = clearance_grid(q1, q2, static_obstacles, lengths, radius) > margin
    s, g = _node(start, q1, q2), _node(goal, q1, q2)
    if not (free[s] and free[g]):
        return False
    seen = np.zeros_like(free)
    seen[s] = True
    # Flood fill by repeated 4-neighbour dilation inside the free nodes (at most one pass
    # per node, in practice a few dozen).
    for _ in range(free.size):
        grown = seen.copy()
        grown[1:, :] |= seen[:-1, :]
        grown[:-1, :] |= seen[1:, :]
        grown[:, 1:] |= seen[:, :-1]
        grown[:, :-1] |= seen[:, 1:]
        grown &= free
        if grown[g]:
            return True
        if np.array_equal(grown, seen):
            return False
        seen = grown
    return bool(seen[g])
