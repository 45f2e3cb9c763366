"""Figures for papers: the paper's figures 11-14 layout with a link-clearance panel, the
workspace view with the links drawn as capsules of their radius, GIF animations that state
their playback speed, and control surfaces (matplotlib, Agg backend; the ``plots`` extra).

Every figure function takes an optional ``path``; :func:`save_figure` picks the format by
its extension: ``.png`` at 300 dpi, ``.pdf`` or ``.svg`` as vector graphics (no timestamp
in the file, so the same run gives the same bytes). Labels are words with units; events are
marked: the time to goal (``metrics["time_to_goal"]``), every contact episode of
``metrics["collisions"]`` and the minimum link clearance ``metrics["min_clearance"]`` that
the title quotes. The marking artists carry a ``gid`` (``"time_to_goal"``, ``"collision"``,
``"min_clearance"``, ``"capsule"``) so that tests and users can find them.

Frames (docs/design.md section 1): x right, y up, metres; the arm's base at the origin.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any, Callable, Sequence, cast

import numpy as np
import numpy.typing as npt

from . import _native
from .report import controller_label, stop_label

if TYPE_CHECKING:  # matplotlib is the optional `plots` extra, imported when a plot is made
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

FloatArray = npt.NDArray[np.float64]

__all__ = [
    "RASTER_DPI",
    "FIGURE_FORMATS",
    "save_figure",
    "obstacle_outline",
    "capsule_outline",
    "plot_time_series",
    "plot_workspace",
    "GifTiming",
    "gif_timing",
    "animation_figure",
    "animate",
    "plot_surface",
]

#: Resolution of PNG output (dots per inch).
RASTER_DPI = 300
#: File extensions :func:`save_figure` writes: PNG (raster, :data:`RASTER_DPI`), PDF and SVG (vector).
FIGURE_FORMATS = (".png", ".pdf", ".svg")
#: Most frames a GIF may have (each is held in memory until the file is written).
MAX_GIF_FRAMES = 2000

_COLLISION_COLOR = "#d62728"
_GOAL_COLOR = "#2ca02c"


def _mpl() -> tuple[ModuleType, ModuleType]:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return matplotlib, plt


def save_figure(fig: Figure, path: str | Path) -> Path:
    """Writes ``fig`` in the format of ``path``'s extension: ``.png`` at 300 dpi, ``.pdf``
    or ``.svg`` as vector graphics (without a creation date, so reruns give the same file).
    Raises ``ValueError`` naming the path for any other extension. Returns the path."""
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == ".png":
        fig.savefig(p, dpi=RASTER_DPI, format="png")
    elif suffix == ".pdf":
        fig.savefig(p, format="pdf", metadata={"CreationDate": None})
    elif suffix == ".svg":
        matplotlib, _ = _mpl()
        with matplotlib.rc_context({"svg.hashsalt": "pyfuzzy"}):  # stable element ids
            fig.savefig(p, format="svg", metadata={"Date": None})
    else:
        raise ValueError(
            f"figure path {str(p)!r}: unknown format {p.suffix or '(no extension)'!r}; "
            "expected .png (300 dpi), .pdf or .svg (vector)"
        )
    return p


def _finish(fig: Figure, path: str | Path | None) -> Figure:
    if path is not None:
        _, plt = _mpl()
        try:
            save_figure(fig, path)
        finally:
            plt.close(fig)
    return fig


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


def capsule_outline(a: npt.ArrayLike, b: npt.ArrayLike, radius: float, n: int = 16) -> FloatArray:
    """The boundary of the capsule of segment ``a``-``b`` and ``radius`` (m) as a closed
    (2 n + 3, 2) polygon: the set of points within ``radius`` of the segment, the shape the
    simulator's distances use for a link (docs/design.md section 2)."""
    pa = np.asarray(a, dtype=float)
    pb = np.asarray(b, dtype=float)
    d = pb - pa
    heading = math.atan2(d[1], d[0]) if np.any(d) else 0.0
    half = np.linspace(-0.5 * math.pi, 0.5 * math.pi, n + 1)
    end_b = pb + radius * np.stack([np.cos(heading + half), np.sin(heading + half)], axis=-1)
    end_a = pa + radius * np.stack([np.cos(heading + math.pi + half), np.sin(heading + math.pi + half)], axis=-1)
    return np.vstack([end_b, end_a, end_b[:1]])


def _obstacle_label(names: Sequence[str | None] | None, i: int) -> str:
    if names and i < len(names) and names[i]:
        return str(names[i])
    return f"obstacle {i + 1}"


def _length(v: float | None) -> str:
    """A clearance in words: metres, 'contact' at 0, 'no obstacle' when infinite."""
    if v is None or not math.isfinite(v):
        return "no obstacle"
    return f"{v:.3f} m" + (" (contact)" if v == 0.0 else "")


def _collision_words(event: dict[str, Any], names: Sequence[str | None] | None) -> str:
    if event.get("kind") == "self_collision":
        return f"self-collision at {event['time']:.2f} s"
    link = event.get("link")
    obstacle = event.get("obstacle")
    what = _obstacle_label(names, int(obstacle)) if obstacle is not None else "an obstacle"
    who = f"link {int(link) + 1}" if link is not None else "the arm"
    return f"collision of {who} with {what} at {event['time']:.2f} s"


def _summary(result: _native.SimResult, width: int = 100) -> str:
    """The caption of a run (wrapped at ``width`` characters): controller, stop reason,
    time to goal, min clearance, final error."""
    m = result.metrics
    parts = [f"{controller_label(result.controller)}: {stop_label(str(m['stop_reason']))}"]
    if m.get("time_to_goal") is not None:
        parts.append(f"time to goal {m['time_to_goal']:.2f} s")
    parts.append(f"min clearance {_length(m.get('min_clearance'))}")
    if m.get("final_error") is not None:
        parts.append(f"final error {m['final_error']:.3f} rad")
    return textwrap.fill(", ".join(parts), width=width)


def _mark_events(axes: Sequence[Axes], result: _native.SimResult) -> None:
    """Vertical lines at the time to goal and at every collision on each panel; the legend
    entry on the first panel."""
    m = result.metrics
    t_goal = m.get("time_to_goal")
    names = result.scenario.obstacle_names if result.scenario is not None else None
    for k, ax in enumerate(axes):
        if t_goal is not None:
            ax.axvline(
                t_goal, color=_GOAL_COLOR, ls="--", lw=1.2, gid="time_to_goal",
                label=f"goal reached at {t_goal:.2f} s" if k == 0 else "_nolegend_",
            )
        for j, c in enumerate(m.get("collisions") or []):
            ax.axvline(
                c["time"], color=_COLLISION_COLOR, lw=1.2, gid="collision",
                label=_collision_words(c, names) if k == 0 and j < 3 else "_nolegend_",
            )


def _row_min(values: FloatArray) -> FloatArray:
    """Per row the smaller finite entry, NaN where none is finite."""
    finite = np.where(np.isfinite(values), values, np.inf)
    low = finite.min(axis=1)
    return np.where(np.isfinite(low), low, np.nan)


def plot_time_series(
    result: _native.SimResult, path: str | Path | None = None, title: str | None = None
) -> Figure:
    """The layout of the paper's figures 11-14 plus the link clearances: joint angles with
    their goals, tracking errors ``q_d - q``, the clearance of each link capsule to the
    nearest obstacle (its minimum marked; the title quotes ``metrics["min_clearance"]``) and
    the end effector's distance to the nearest obstacle, all against time. Markers: the time
    to goal (dashed green) and every collision (red lines; crosses on the clearance panel).
    Returns the figure (written to ``path`` by :func:`save_figure` when given)."""
    _, plt = _mpl()
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    e = np.asarray(result.e)
    clear = np.asarray(result.clearances)
    tip_dist = np.asarray(result.tip_clearance)
    m = result.metrics
    scn = result.scenario
    names = scn.obstacle_names if scn is not None else None
    fig: Figure
    fig, axes = plt.subplots(4, 1, figsize=(7.5, 10.0), sharex=True)
    ax_q, ax_e, ax_c, ax_tip = cast("list[Axes]", list(axes))

    ax_q.plot(t, q[:, 0], color="C0", label="joint 1 (shoulder)")
    ax_q.plot(t, q[:, 1], color="C1", label="joint 2 (elbow)")
    if scn is not None:
        goal = np.asarray(scn.goal)
        ax_q.axhline(goal[0], color="C0", ls=":", lw=1, label="joint 1 goal")
        ax_q.axhline(goal[1], color="C1", ls=":", lw=1, label="joint 2 goal")
    ax_q.set_ylabel("joint angle (rad)")

    ax_e.plot(t, e[:, 0], color="C0", label="joint 1")
    ax_e.plot(t, e[:, 1], color="C1", label="joint 2")
    ax_e.axhline(0.0, color="k", lw=0.5)
    ax_e.set_ylabel("tracking error\n$q_d - q$ (rad)")

    low = _row_min(clear)
    if np.any(np.isfinite(low)):
        for j, words in enumerate(("link 1 (upper arm)", "link 2 (forearm)")):
            col = np.where(np.isfinite(clear[:, j]), clear[:, j], np.nan)
            ax_c.plot(t, col, color=f"C{j}", label=words, gid="link_clearance")
        k = int(np.nanargmin(low))
        ax_c.plot(
            [t[k]], [low[k]], "v", color="k", ms=7, gid="min_clearance",
            label=f"minimum {low[k]:.3f} m at {t[k]:.2f} s",
        )
        metric = m.get("min_clearance")
        if metric is not None and math.isfinite(metric) and metric < low[k]:
            # Between two recorded rows (plant substeps): the metric is the true minimum.
            ax_c.axhline(metric, color="k", ls=":", lw=1, gid="min_clearance",
                         label=f"minimum over plant substeps {metric:.3f} m")
    else:
        ax_c.text(0.5, 0.5, "no obstacle", transform=ax_c.transAxes, ha="center", va="center")
    for c in m.get("collisions") or []:
        ax_c.plot([c["time"]], [0.0], "x", color=_COLLISION_COLOR, ms=9, mew=2, gid="collision")
    ax_c.axhline(0.0, color="k", lw=0.5)
    ax_c.set_ylabel("link clearance to the\nnearest obstacle (m)")

    ax_tip.plot(t, np.where(np.isfinite(tip_dist), tip_dist, np.nan), color="C2",
                label="end effector to the nearest obstacle")
    ax_tip.axhline(0.0, color="k", lw=0.5)
    ax_tip.set_ylabel("end-effector\ndistance (m)")
    ax_tip.set_xlabel("time (s)")

    _mark_events([ax_q, ax_e, ax_c, ax_tip], result)
    for ax in (ax_q, ax_e, ax_c, ax_tip):
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=7, ncol=2)
    head = title or (scn.name if scn is not None else "")
    fig.suptitle(f"{head}\n{_summary(result)}", fontsize=9)
    fig.tight_layout()
    return _finish(fig, path)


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
                ax.annotate(f"{ts:.1f} s", c, fontsize=6, ha="center", va="center", color="0.2")  # type: ignore[arg-type]
        poly = obstacle_outline(o, times[0] if not moving else times[-1])
        words = _obstacle_label(names, i) + (" (at the end, its track dashed)" if moving else "")
        ax.fill(poly[:, 0], poly[:, 1], color=color, alpha=0.6, label=words)
        ax.plot(poly[:, 0], poly[:, 1], color=color, lw=1)


def _arm_points(arm: _native.TwoLinkArm, q: FloatArray) -> FloatArray:
    seg = np.asarray(arm.link_segments(q))
    return np.array([seg[0, 0], seg[0, 1], seg[1, 1]])


def _draw_capsules(ax: Axes, arm: _native.TwoLinkArm, q: FloatArray, gid: str, **style: Any) -> list[Any]:
    """The two links at ``q`` as capsule patches of the arm's radius; returns the patches."""
    from matplotlib.patches import Polygon

    pts = _arm_points(arm, q)
    patches = []
    for j in range(2):
        patch = Polygon(capsule_outline(pts[j], pts[j + 1], arm.radius), closed=True, gid=gid, **style)
        ax.add_patch(patch)
        patches.append(patch)
        style.pop("label", None)
    return patches


def _row_at(t: FloatArray, time: float) -> int:
    """The first recorded row at or after ``time`` (s), the last row if none."""
    return min(int(np.searchsorted(t, time)), len(t) - 1)


def _set_workspace_axes(ax: Axes, arm: _native.TwoLinkArm) -> None:
    r = (arm.reach + arm.radius) * 1.15
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r * 0.8)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def plot_workspace(
    result: _native.SimResult,
    path: str | Path | None = None,
    snapshots: int = 10,
    title: str | None = None,
) -> Figure:
    """The workspace view: arm snapshots as capsules of the link radius (fading from start
    to end, labelled with their time), the tip's path, start and goal poses, the obstacles
    and, for moving ones, their track with snapshots at the same times. The pose at each
    collision is drawn in red and the tip at the time to goal marked with a green star.
    Returns the figure (written to ``path`` by :func:`save_figure` when given)."""
    _, plt = _mpl()
    scn = result.scenario
    if scn is None:
        raise ValueError("plot_workspace needs a result from simulate(scenario)")
    arm = scn.arm
    m = result.metrics
    names = scn.obstacle_names
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    tip = np.asarray(result.tip)
    idx = np.unique(np.linspace(0, len(t) - 1, max(2, snapshots)).round().astype(int))
    fig: Figure
    ax: Axes
    fig, ax = plt.subplots(figsize=(7.0, 7.0))
    _draw_obstacles(ax, list(scn.obstacles), names, t, t[idx])
    ax.plot(tip[:, 0], tip[:, 1], color="0.4", lw=1, label="end-effector path")
    for k, i in enumerate(idx):
        a = 0.1 + 0.5 * k / max(1, len(idx) - 1)
        _draw_capsules(
            ax, arm, q[i], "capsule", facecolor=(0.12, 0.47, 0.71, a), edgecolor="C0", lw=0.8,
            label=f"arm (links as capsules of radius {arm.radius:.3g} m)" if k == 0 else None,
        )
        pts = _arm_points(arm, q[i])
        ax.plot(pts[:, 0], pts[:, 1], "o", color="C0", ms=2)
        ax.annotate(f"{t[i]:.1f} s", pts[-1], xytext=(3, 3), textcoords="offset points", fontsize=6, color="C0")
    for pose, color, words in ((scn.start, "C1", "start pose"), (scn.goal, _GOAL_COLOR, "goal pose")):
        _draw_capsules(ax, arm, np.asarray(pose), "pose", fill=False, edgecolor=color, ls="--", lw=1.2, label=words)
    poses: dict[int, list[str]] = {}  # recorded row -> the contacts that began there
    for c in m.get("collisions") or []:
        poses.setdefault(_row_at(t, c["time"]), []).append(_collision_words(c, names))
    for j, (i, events) in enumerate(poses.items()):
        _draw_capsules(
            ax, arm, q[i], "collision", fill=False, edgecolor=_COLLISION_COLOR, lw=1.5,
            label="\n".join(events) if j < 3 else None,
        )
    if m.get("time_to_goal") is not None:
        i = _row_at(t, m["time_to_goal"])
        ax.plot([tip[i, 0]], [tip[i, 1]], "*", color=_GOAL_COLOR, ms=12, gid="time_to_goal",
                label=f"goal reached at {m['time_to_goal']:.2f} s")
    ax.plot([0], [0], "ks", ms=6, label="base")
    _set_workspace_axes(ax, arm)
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title(f"{title or scn.name + ': workspace'}\n{_summary(result, width=80)}", fontsize=9)
    fig.tight_layout()
    return _finish(fig, path)


@dataclass(frozen=True)
class GifTiming:
    """How a GIF shows a run: the recorded rows drawn, the delay per frame and the speed."""

    #: Indices of the recorded rows drawn, one per frame, increasing.
    rows: npt.NDArray[np.intp]
    #: Display time of each frame (ms); GIF stores centiseconds, so a multiple of 10.
    delay_ms: int
    #: Simulated seconds shown per second of playback (1.0 = real time).
    speed: float

    @property
    def frames(self) -> int:
        return len(self.rows)

    @property
    def fps(self) -> float:
        return 1000.0 / self.delay_ms

    def caption(self) -> str:
        """The playback speed in words (drawn in the GIF and stored as its comment)."""
        return f"playback {self.speed:.3g}x real time ({self.frames} frames at {self.fps:.3g} fps)"


def gif_timing(
    t: npt.ArrayLike, frames: int | None = 60, fps: float = 20.0, speed: float | None = None
) -> GifTiming:
    """The frames of a GIF of a run recorded at times ``t`` (s): ``frames`` rows spread
    evenly over the run, or, when ``speed`` is given, one row every ``speed * delay``
    simulated seconds (``speed = 1`` is real time). ``fps`` is rounded to what GIF can
    store (a delay of whole centiseconds, at least 2); the speed is then the simulated
    span divided by the playback time. Raises ``ValueError`` naming a bad argument."""
    times = np.asarray(t, dtype=float)
    if times.ndim != 1 or len(times) == 0:
        raise ValueError("gif_timing: t must be a non-empty 1-d array of times")
    if not (math.isfinite(fps) and 0.0 < fps <= 50.0):
        raise ValueError(f"fps must be in (0, 50] (GIF delays are whole centiseconds >= 2), got {fps}")
    delay_cs = max(2, round(100.0 / fps))
    delay_s = delay_cs / 100.0
    span = float(times[-1] - times[0])
    if speed is not None:
        if not (math.isfinite(speed) and speed > 0.0):
            raise ValueError(f"speed must be a positive real-time multiple, got {speed}")
        n = int(math.floor(span / (speed * delay_s) + 1e-9)) + 1
        if n > MAX_GIF_FRAMES:
            raise ValueError(f"speed {speed} needs {n} frames, more than {MAX_GIF_FRAMES}: raise speed")
        wanted = times[0] + np.arange(n) * speed * delay_s
        rows = np.unique(np.clip(np.searchsorted(times, wanted), 0, len(times) - 1))
    else:
        if frames is None or not (2 <= int(frames) <= MAX_GIF_FRAMES):
            raise ValueError(f"frames must be in [2, {MAX_GIF_FRAMES}], got {frames}")
        rows = np.unique(np.linspace(0, len(times) - 1, int(frames)).round().astype(np.intp))
    shown = float(times[rows[-1]] - times[rows[0]])
    playback = max(1, len(rows) - 1) * delay_s
    return GifTiming(rows=rows.astype(np.intp), delay_ms=10 * delay_cs, speed=shown / playback)


def animation_figure(result: _native.SimResult, timing: GifTiming) -> tuple[Figure, Callable[[int], None]]:
    """The figure of a GIF and the function that draws its frame ``k`` (row
    ``timing.rows[k]``): the arm as capsules of its link radius (red from the first
    contact on), the tip's trail, the obstacles at the frame's time, the goal pose, axes in
    metres, the simulated time, and the playback speed in the title. :func:`animate` saves
    the frames; this is for tests and for other writers."""
    _, plt = _mpl()
    scn = result.scenario
    if scn is None:
        raise ValueError("animate needs a result from simulate(scenario)")
    arm = scn.arm
    obstacles = list(scn.obstacles)
    t = np.asarray(result.t)
    q = np.asarray(result.q)
    tip = np.asarray(result.tip)
    contacts = result.metrics.get("collisions") or []
    first_contact = min((float(c["time"]) for c in contacts), default=None)
    fig: Figure
    ax: Axes
    fig, ax = plt.subplots(figsize=(5.5, 5.5), dpi=100)
    _set_workspace_axes(ax, arm)
    shapes = []
    for i, o in enumerate(obstacles):
        poly = obstacle_outline(o, t[0])
        (p,) = ax.fill(poly[:, 0], poly[:, 1], color=f"C{3 + i % 6}", alpha=0.6)
        p.set_animated(o.motion.kind != "static")
        shapes.append(p)
    _draw_capsules(ax, arm, np.asarray(scn.goal), "pose", fill=False, edgecolor=_GOAL_COLOR, ls="--", lw=1)
    # animated: drawn per frame by animate(), left out of the static background
    (trail,) = ax.plot([], [], color="0.5", lw=1, animated=True)
    links = _draw_capsules(ax, arm, q[0], "capsule", facecolor="C0", edgecolor="C0", alpha=0.8, animated=True)
    clock = ax.text(0.02, 0.97, "", transform=ax.transAxes, fontsize=9, va="top", animated=True)
    ax.set_title(f"{scn.name}: {controller_label(result.controller)}\n{timing.caption()}", fontsize=8)
    fig.tight_layout()

    def draw(k: int) -> None:
        i = int(timing.rows[k])
        pts = _arm_points(arm, q[i])
        hit = first_contact is not None and t[i] >= first_contact
        for j, patch in enumerate(links):
            patch.set_xy(capsule_outline(pts[j], pts[j + 1], arm.radius))
            patch.set_color(_COLLISION_COLOR if hit else "C0")
        trail.set_data(tip[: i + 1, 0], tip[: i + 1, 1])
        for o, p in zip(obstacles, shapes):
            if o.motion.kind != "static":
                p.set_xy(obstacle_outline(o, t[i]))
        clock.set_text(f"t = {t[i]:5.2f} s (simulated)" + ("\ncontact: arm drawn in red" if hit else ""))

    return fig, draw


def animate(
    result: _native.SimResult,
    path: str | Path,
    frames: int | None = 60,
    fps: float = 20.0,
    speed: float | None = None,
) -> Path:
    """A GIF of the run (:func:`animation_figure`): frames as :func:`gif_timing` chooses
    them (``frames`` spread evenly over the run, or ``speed`` times real time), each shown
    for the same delay, looping; the playback speed is in the title and is the GIF's
    comment. Returns the path."""
    _, plt = _mpl()
    from PIL import Image

    if result.scenario is None:
        raise ValueError("animate needs a result from simulate(scenario)")
    timing = gif_timing(np.asarray(result.t), frames=frames, fps=fps, speed=speed)
    fig, draw = animation_figure(result, timing)
    rgb = []
    canvas = cast(Any, fig.canvas)
    moving = [a for a in fig.findobj() if a.get_animated()]
    try:
        # Blitting: the static part (axes, grid, title, static obstacles, goal pose) is
        # rendered once; each frame restores it and draws only the moving artists.
        canvas.draw()
        background = canvas.copy_from_bbox(fig.bbox)
        for k in range(timing.frames):
            draw(k)
            canvas.restore_region(background)
            for artist in moving:
                fig.draw_artist(artist)
            rgb.append(np.array(canvas.buffer_rgba())[..., :3])
    finally:
        plt.close(fig)
    # One palette for every frame (no flicker), from the first and the last frame (the
    # latter holds the collision colour when there is one).
    palette = Image.fromarray(np.vstack([rgb[0], rgb[-1]])).quantize(256, method=Image.Quantize.FASTOCTREE)
    images = [Image.fromarray(f).quantize(palette=palette, dither=Image.Dither.NONE) for f in rgb]
    out = Path(path)
    images[0].save(
        out, format="GIF", save_all=True, append_images=images[1:], duration=timing.delay_ms,
        loop=0, comment=timing.caption().encode(), optimize=False,
    )
    return out


def plot_surface(fis: Any, path: str | Path | None = None, n: int = 121, title: str | None = None) -> Figure:
    """The control surface t(e, d) of a :class:`pyfuzzy.PaperFis` (or any engine with
    ``evaluate(e, d)``, ``E``/``Df`` ranges taken from it when present): a filled
    contour over e (rad) and d (m). Returns the figure (written to ``path`` by
    :func:`save_figure` when given)."""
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
    fig.colorbar(cs, ax=ax, label="rule-base output t (consequent units; + = counter-clockwise)")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlabel("joint error fed to the rule base, $e = q - q_d$ (rad)")
    ax.set_ylabel("signed clipped distance d (m; < 0: obstacle on the left)")
    ax.set_title(title or repr(fis), fontsize=10)
    fig.tight_layout()
    return _finish(fig, path)
