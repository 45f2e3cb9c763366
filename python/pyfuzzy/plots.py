"""Figures: the paper's figures 11-14 layout, the workspace view, GIF animations and
control surfaces (matplotlib, Agg backend; needs the ``plots`` extra).

Frames (docs/design.md section 1): x right, y up, metres; the arm's base at the origin.
"""

from __future__ import annotations

import math
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any, Sequence, cast

import numpy as np
import numpy.typing as npt

from . import _native

if TYPE_CHECKING:  # matplotlib is the optional `plots` extra, imported when a plot is made
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

FloatArray = npt.NDArray[np.float64]

__all__ = [
    "obstacle_outline",
    "plot_time_series",
    "plot_workspace",
    "animate",
    "plot_surface",
]


def _mpl() -> tuple[ModuleType, ModuleType]:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return matplotlib, plt


def obstacle_outline(obstacle: _native.Obstacle, t: float = 0.0, n: int = 64) -> FloatArray:
    """The obstacle's boundary at time ``t`` (s) as an (m, 2) closed polygon (m)."""
    c = np.asarray(obstacle.position_at(float(t)), dtype=float)
    kind = obstacle.kind
    if kind == "disk":
        a = np.linspace(0.0, 2.0 * math.pi, n + 1)
        return c + cast(float, obstacle.radius) * np.stack([np.cos(a), np.sin(a)], axis=-1)
    if kind == "box":
        hx, hy = cast(FloatArray, obstacle.half_extents)
        local: FloatArray = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy], [-hx, -hy]])
        ca, sa = math.cos(obstacle.angle), math.sin(obstacle.angle)
        rot: FloatArray = np.array([[ca, -sa], [sa, ca]])
        return c + local @ rot.T
    v: FloatArray = np.asarray(obstacle.vertices, dtype=float)
    return c + np.vstack([v, v[:1]])


def _obstacle_label(names: Sequence[str | None] | None, i: int) -> str:
    if names and i < len(names) and names[i]:
        return str(names[i])
    return f"obstacle {i + 1}"


def plot_time_series(
    result: _native.SimResult, path: str | Path | None = None, title: str | None = None
) -> Figure:
    """The layout of the paper's figures 11-14: joint positions, tracking errors and the
    end effector's distance to the nearest obstacle against time. Returns the figure
    (saved to ``path`` as PNG when given)."""
    _, plt = _mpl()
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    e = np.asarray(result.e)
    dist = np.asarray(result.tip_clearance)
    goal: FloatArray | None = None
    if result.scenario is not None:
        goal = np.asarray(result.scenario.goal)
    fig: Figure
    ax: Axes
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.0), sharex=True)
    ax = axes[0]
    ax.plot(t, q[:, 0], label="$q_1$")
    ax.plot(t, q[:, 1], label="$q_2$")
    if goal is not None:
        ax.axhline(goal[0], color="C0", ls=":", lw=1, label="$q_{d1}$")
        ax.axhline(goal[1], color="C1", ls=":", lw=1, label="$q_{d2}$")
    ax.set_ylabel("joint position (rad)")
    ax.legend(loc="best", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    ax = axes[1]
    ax.plot(t, e[:, 0], label="$e_1 = q_{d1} - q_1$")
    ax.plot(t, e[:, 1], label="$e_2 = q_{d2} - q_2$")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_ylabel("tracking error (rad)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    ax = axes[2]
    finite = np.where(np.isfinite(dist), dist, np.nan)
    ax.plot(t, finite, color="C2", label="end effector to nearest obstacle")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_ylabel("distance (m)")
    ax.set_xlabel("time (s)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    m = result.metrics
    head = title or (result.scenario.name if result.scenario is not None else "")
    fig.suptitle(
        f"{head}  [{result.controller}: {m['stop_reason']}, "
        f"final error {m['final_error']:.3f} rad, min clearance {m['min_clearance']:.3f} m]",
        fontsize=10,
    )
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig


def _draw_obstacles(
    ax: Axes,
    obstacles: Sequence[_native.Obstacle],
    names: Sequence[str | None] | None,
    times: FloatArray,
    snapshot_times: FloatArray,
) -> None:
    for i, o in enumerate(obstacles):
        color = f"C{3 + i % 6}"
        moving = o.motion.kind != "static"
        if moving:
            track = np.asarray(o.position_at(np.asarray(times, dtype=float)))
            ax.plot(track[:, 0], track[:, 1], color=color, lw=1, ls="--", alpha=0.8)
            for k, ts in enumerate(snapshot_times):
                poly = obstacle_outline(o, ts)
                alpha = 0.15 + 0.6 * (k + 1) / len(snapshot_times)
                ax.fill(poly[:, 0], poly[:, 1], color=color, alpha=alpha * 0.5, lw=0)
                c = np.asarray(o.position_at(float(ts)))
                # matplotlib's stub wants a tuple for xy; any 2-vector works at runtime
                ax.annotate(f"{ts:.0f} s", c, fontsize=6, ha="center", va="center", color="0.2")  # type: ignore[arg-type]
        poly = obstacle_outline(o, times[0] if not moving else times[-1])
        ax.fill(poly[:, 0], poly[:, 1], color=color, alpha=0.6, label=_obstacle_label(names, i))
        ax.plot(poly[:, 0], poly[:, 1], color=color, lw=1)


def _arm_points(arm: _native.TwoLinkArm, q: FloatArray) -> FloatArray:
    seg = np.asarray(arm.link_segments(q))
    return np.array([seg[0, 0], seg[0, 1], seg[1, 1]])


def plot_workspace(
    result: _native.SimResult,
    path: str | Path | None = None,
    snapshots: int = 10,
    title: str | None = None,
) -> Figure:
    """The workspace view: arm snapshots (fading from start to end, labelled with their
    time), the tip's path, the obstacles, and for moving ones their track with snapshots
    at the same times. Returns the figure."""
    _, plt = _mpl()
    scn = result.scenario
    if scn is None:
        raise ValueError("plot_workspace needs a result from simulate(scenario)")
    arm = scn.arm
    obstacles = list(scn.obstacles)
    names = scn.obstacle_names
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    tip = np.asarray(result.tip)
    idx = np.unique(np.linspace(0, len(t) - 1, max(2, snapshots)).round().astype(int))
    fig: Figure
    ax: Axes
    fig, ax = plt.subplots(figsize=(7.0, 7.0))
    _draw_obstacles(ax, obstacles, names, t, t[idx])
    ax.plot(tip[:, 0], tip[:, 1], color="0.4", lw=1, label="tip path")
    for k, i in enumerate(idx):
        pts = _arm_points(arm, q[i])
        a = 0.15 + 0.85 * k / max(1, len(idx) - 1)
        ax.plot(pts[:, 0], pts[:, 1], "-o", color="C0", alpha=a, lw=2, ms=3)
        ax.annotate(f"{t[i]:.0f} s", pts[-1], xytext=(3, 3), textcoords="offset points", fontsize=6, color="C0")
    goal_pts = _arm_points(arm, scn.goal)
    ax.plot(goal_pts[:, 0], goal_pts[:, 1], "--", color="C2", lw=1.5, label="goal")
    start_pts = _arm_points(arm, scn.start)
    ax.plot(start_pts[:, 0], start_pts[:, 1], "--", color="C1", lw=1.5, label="start")
    ax.plot([0], [0], "ks", ms=6)
    r = arm.reach * 1.15
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r * 0.8)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title or f"{scn.name}: workspace ({result.controller})", fontsize=10)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig


def animate(result: _native.SimResult, path: str | Path, frames: int = 60, fps: int = 15) -> Path:
    """A GIF animation of the run (arm, tip trail, obstacles at each frame's time),
    written with matplotlib's PillowWriter. Returns the path."""
    matplotlib, plt = _mpl()
    from matplotlib.animation import FuncAnimation, PillowWriter

    scn = result.scenario
    if scn is None:
        raise ValueError("animate needs a result from simulate(scenario)")
    arm = scn.arm
    obstacles = list(scn.obstacles)
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    tip = np.asarray(result.tip)
    idx = np.unique(np.linspace(0, len(t) - 1, max(2, int(frames))).round().astype(int))
    fig: Figure
    ax: Axes
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    r = arm.reach * 1.15
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r * 0.8)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    patches = []
    for i, o in enumerate(obstacles):
        poly = obstacle_outline(o, t[0])
        (p,) = ax.fill(poly[:, 0], poly[:, 1], color=f"C{3 + i % 6}", alpha=0.6)
        patches.append(p)
    goal_pts = _arm_points(arm, scn.goal)
    ax.plot(goal_pts[:, 0], goal_pts[:, 1], "--", color="C2", lw=1)
    (line,) = ax.plot([], [], "-o", color="C0", lw=3, ms=4)
    (trail,) = ax.plot([], [], color="0.5", lw=1)
    label = ax.text(0.02, 0.96, "", transform=ax.transAxes, fontsize=9, va="top")
    ax.set_title(f"{scn.name} ({result.controller})", fontsize=10)

    def update(k: int) -> list[Any]:
        i = idx[k]
        pts = _arm_points(arm, q[i])
        line.set_data(pts[:, 0], pts[:, 1])
        trail.set_data(tip[: i + 1, 0], tip[: i + 1, 1])
        for o, p in zip(obstacles, patches):
            if o.motion.kind != "static":
                p.set_xy(obstacle_outline(o, t[i]))
        label.set_text(f"t = {t[i]:5.2f} s")
        return [line, trail, label, *patches]

    anim = FuncAnimation(fig, update, frames=len(idx), blit=False)
    path = Path(path)
    anim.save(str(path), writer=PillowWriter(fps=fps))
    plt.close(fig)
    return path


def plot_surface(fis: Any, path: str | Path | None = None, n: int = 121, title: str | None = None) -> Figure:
    """The control surface t(e, d) of a :class:`pyfuzzy.PaperFis` (or any engine with
    ``evaluate(e, d)``, ``E``/``Df`` ranges taken from it when present): a filled
    contour over e (rad) and d (m), with the sets' peaks marked. Returns the figure."""
    _, plt = _mpl()
    e_max = float(getattr(fis, "E", 1.0))
    d_far = float(getattr(fis, "Df", 1.0))
    e = np.linspace(-1.3 * e_max, 1.3 * e_max, n)
    d = np.linspace(-1.3 * d_far, 1.3 * d_far, n)
    d = np.where(d == 0.0, 0.0, d)
    ee, dd = np.meshgrid(e, d, indexing="xy")
    out = np.asarray(fis.evaluate(ee, dd))
    fig: Figure
    ax: Axes
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    cs = ax.contourf(ee, dd, out, levels=21, cmap="RdBu_r")
    fig.colorbar(cs, ax=ax, label="output t (consequent units; + = counter-clockwise)")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlabel("e = q - q_d (rad)")
    ax.set_ylabel("d (m; < 0: obstacle on the left)")
    ax.set_title(title or repr(fis), fontsize=10)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig
