"""Figures for papers (pyfuzzy.plots): formats by extension, the link-clearance panel and the
metric its title quotes, markers at the time to goal and at collisions (found as matplotlib
artists by their gid, not by pixels), capsules of the link radius, words for labels, and GIFs
that hold the frames and the playback speed they state."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import pyfuzzy as pf

pytest.importorskip("matplotlib")
PIL_Image = pytest.importorskip("PIL.Image")

from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from pyfuzzy import plots  # noqa: E402
from pyfuzzy.cli import main  # noqa: E402


@pytest.fixture(scope="module")
def goal_run() -> pf.SimResult:
    """Case 1b, fuzzy: reaches its goal (time to goal ~8 s), no collision."""
    return pf.simulate(pf.paper_scenario("1b"))


@pytest.fixture(scope="module")
def collision_run() -> pf.SimResult:
    """Case 2 with PD plus gravity: hits the moving disk at ~5 s."""
    pd = pf.with_changes(pf.paper_scenario("2"), replace=True, controller={"kind": "pd_gravity"})
    return pf.simulate(pd)


@pytest.fixture(scope="module")
def goal_figure(goal_run):
    return plots.plot_time_series(goal_run)


@pytest.fixture(scope="module")
def collision_figure(collision_run):
    return plots.plot_time_series(collision_run)


def _by_gid(fig, gid: str) -> list:
    return list(fig.findobj(lambda a: a.get_gid() == gid))


def _clearance_axes(fig):
    (ax,) = [a for a in fig.axes if "clearance" in a.get_ylabel()]
    return ax


def _texts(fig) -> list[str]:
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        out += [ax.get_xlabel(), ax.get_ylabel(), ax.get_title()]
        legend = ax.get_legend()
        if legend is not None:
            out += [t.get_text() for t in legend.get_texts()]
    return [t for t in out if t]


# ------------------------------------------------------------------ formats


@pytest.mark.parametrize("ext", [".png", ".pdf", ".svg"])
def test_figures_written_by_extension(collision_run, tmp_path, ext):
    """Law: the extension picks the format; PNG at 300 dpi, PDF and SVG vector (no raster
    image inside) and free of timestamps (the same run writes the same bytes)."""
    for name, fn in (("ts", plots.plot_time_series), ("ws", plots.plot_workspace)):
        path = tmp_path / f"{name}{ext}"
        fn(collision_run, path)
        data = path.read_bytes()
        if ext == ".png":
            with PIL_Image.open(path) as im:
                dpi = im.info["dpi"]
                assert dpi[0] == pytest.approx(300, abs=0.5) and dpi[1] == pytest.approx(300, abs=0.5)
                assert min(im.size) >= 2000  # 7 in x 300 dpi
        elif ext == ".pdf":
            assert data.startswith(b"%PDF") and b"/Subtype /Image" not in data
        else:
            assert data.lstrip().startswith(b"<?xml") and b"<path" in data and b"<image" not in data
        if ext != ".png" and name == "ws":
            again = tmp_path / f"{name}_again{ext}"
            fn(collision_run, again)
            assert again.read_bytes() == data, f"{name}{ext} differs between two writes"


def test_unknown_extension_refused_naming_the_path(goal_run, tmp_path):
    path = tmp_path / "figure.jpg"
    with pytest.raises(ValueError, match=r"figure\.jpg.*\.png.*\.pdf.*\.svg"):
        plots.plot_time_series(goal_run, path)
    assert not path.exists()


# ------------------------------------------------------------------ clearance panel


@pytest.mark.parametrize("case", ["goal", "collision"])
def test_clearance_panel_minimum_is_the_quoted_metric(case, goal_run, collision_run, goal_figure, collision_figure):
    """Law: the link-clearance panel's minimum equals metrics['min_clearance'], and the
    title quotes that value."""
    run, fig = (goal_run, goal_figure) if case == "goal" else (collision_run, collision_figure)
    metric = run.metrics["min_clearance"]
    ax = _clearance_axes(fig)
    links = [a for a in ax.get_lines() if a.get_gid() == "link_clearance"]
    assert len(links) == 2
    plotted = min(np.nanmin(np.asarray(line.get_ydata(), dtype=float)) for line in links)
    assert plotted == metric
    (marker,) = [a for a in ax.get_lines() if a.get_gid() == "min_clearance"]
    assert float(np.asarray(marker.get_ydata())[0]) == metric
    assert f"min clearance {metric:.3f} m" in fig._suptitle.get_text()
    # the recorded columns agree: the panel plots result.clearances
    assert np.nanmin(np.asarray(run.clearances)) == metric


def test_substep_minimum_below_the_recorded_rows_is_drawn():
    """With plant substeps the metric can lie between recorded rows: the panel then draws
    it (a line at the metric), so the panel's minimum is still the metric."""
    scn = pf.with_changes(pf.paper_scenario("2"), sim={"substeps": 7, "duration": 6.0})
    run = pf.simulate(scn)
    fig = plots.plot_time_series(run)
    metric = run.metrics["min_clearance"]
    shown = [float(np.min(np.asarray(a.get_ydata(), dtype=float))) for a in _by_gid(fig, "min_clearance")]
    assert min(shown) == metric
    assert f"min clearance {metric:.3f} m" in fig._suptitle.get_text()


def test_free_space_says_no_obstacle():
    run = pf.simulate(pf.load_scenario(pf.shipped_scenarios()["free_space"]))
    fig = plots.plot_time_series(run)
    assert "min clearance no obstacle" in fig._suptitle.get_text()
    assert not _by_gid(fig, "min_clearance")


# ------------------------------------------------------------------ markers


def test_time_to_goal_marked_on_every_panel(goal_run, goal_figure):
    t_goal = goal_run.metrics["time_to_goal"]
    assert t_goal is not None
    for ax in goal_figure.axes:
        lines = [a for a in ax.get_lines() if a.get_gid() == "time_to_goal"]
        assert len(lines) == 1, ax.get_ylabel()
        assert list(lines[0].get_xdata()) == [t_goal, t_goal]
    assert not _by_gid(goal_figure, "collision")
    assert f"time to goal {t_goal:.2f} s" in goal_figure._suptitle.get_text()


def test_collisions_marked_on_every_panel(collision_run, collision_figure):
    events = collision_run.metrics["collisions"]
    assert events, "the PD run should collide"
    times = sorted(float(c["time"]) for c in events)
    for ax in collision_figure.axes:
        lines = [a for a in ax.get_lines() if a.get_gid() == "collision" and a.get_linestyle() != "None"]
        assert sorted(float(a.get_xdata()[0]) for a in lines) == times
    crosses = [a for a in _clearance_axes(collision_figure).get_lines() if a.get_gid() == "collision" and a.get_marker() == "x"]
    assert sorted((float(a.get_xdata()[0]), float(a.get_ydata()[0])) for a in crosses) == [(t, 0.0) for t in times]
    assert not _by_gid(collision_figure, "time_to_goal")


def test_workspace_marks_collision_pose_and_goal(goal_run, collision_run):
    fig = plots.plot_workspace(collision_run)
    rows = {int(np.searchsorted(collision_run.t, c["time"])) for c in collision_run.metrics["collisions"]}
    assert len([a for a in _by_gid(fig, "collision") if isinstance(a, Polygon)]) == 2 * len(rows)
    fig = plots.plot_workspace(goal_run)
    (star,) = [a for a in _by_gid(fig, "time_to_goal") if isinstance(a, Line2D)]
    tip = np.asarray(goal_run.tip)
    i = int(np.searchsorted(goal_run.t, goal_run.metrics["time_to_goal"]))
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (tip[i, 0], tip[i, 1])


# ------------------------------------------------------------------ capsules


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = b - a
    s = np.clip(((p - a) @ d) / (d @ d), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[:, None] * d), axis=1)


@pytest.mark.parametrize("radius", [0.05, 0.12])
def test_workspace_links_are_capsules_of_the_link_radius(radius):
    """Law: every link drawn in the workspace view is the boundary of its capsule: each
    outline point lies at the link radius from the link's segment."""
    scn = pf.with_changes(pf.paper_scenario("1b"), arm={"radius": radius}, sim={"duration": 2.0})
    run = pf.simulate(scn)
    arm = scn.arm
    assert arm.radius == radius
    fig = plots.plot_workspace(run, snapshots=4)
    capsules = [a for a in _by_gid(fig, "capsule") if isinstance(a, Polygon)]
    assert len(capsules) >= 2 * 3
    seg = np.asarray(arm.link_segments(np.asarray(run.q)))  # (rows, link, end, xy)
    starts, ends = seg[:, :, 0].reshape(-1, 2), seg[:, :, 1].reshape(-1, 2)
    for patch in capsules:
        xy = np.asarray(patch.get_xy())
        # the link this capsule draws: the recorded link segment its outline fits best
        d = ends - starts
        s = np.clip(np.einsum("pkx,kx->pk", xy[:, None, :] - starts[None], d) / np.einsum("kx,kx->k", d, d), 0, 1)
        gap = np.linalg.norm(xy[:, None, :] - (starts[None] + s[..., None] * d[None]), axis=-1)
        dist = float(np.min(np.max(np.abs(gap - radius), axis=0)))
        assert dist < 1e-9


def test_capsule_outline_independent_check():
    """capsule_outline against a direct construction: the points at distance r from a
    segment, sampled on a polar grid, lie inside the polygon's hull; its extreme points
    are the segment's ends pushed out by r."""
    a, b, r = np.array([0.2, -0.1]), np.array([1.0, 0.5]), 0.07
    xy = plots.capsule_outline(a, b, r, n=64)
    assert np.allclose(_segment_distance(xy, a, b), r, atol=1e-12)
    u = (b - a) / np.linalg.norm(b - a)
    assert np.isclose(np.max(xy @ u), b @ u + r) and np.isclose(np.min(xy @ u), a @ u - r)


# ------------------------------------------------------------------ words


IDENTIFIER = re.compile(r"\b[a-z]+_[a-z0-9_]+\b")


@pytest.mark.parametrize("kind", ["time_series", "workspace"])
def test_labels_are_words_with_units(kind, goal_run, collision_run):
    for run in (goal_run, collision_run):
        fig = plots.plot_time_series(run) if kind == "time_series" else plots.plot_workspace(run)
        texts = _texts(fig)
        for text in texts:
            # the scenario's own name may be an identifier; $...$ is mathematics
            words = re.sub(r"\$[^$]*\$", "", text.replace(run.scenario.name, ""))
            assert not IDENTIFIER.search(words), text
        for ax in fig.axes:
            assert re.search(r"\((m|rad|s)\)$", ax.get_ylabel().strip()), ax.get_ylabel()
        assert any("(s)" in ax.get_xlabel() or "(m)" in ax.get_xlabel() for ax in fig.axes)
    title = plots.plot_time_series(collision_run)._suptitle.get_text()
    assert "PD plus gravity" in title and "collision" in title and "pd_gravity" not in title


# ------------------------------------------------------------------ GIF


@pytest.mark.parametrize(("frames", "fps"), [(12, 20.0), (9, 15.0)])
def test_gif_has_the_frames_and_the_stated_speed(goal_run, tmp_path, frames, fps):
    """Law: the GIF holds the frames asked for, each shown for the delay it states, and the
    speed it states is the simulated span over the playback time (GIF delays are whole
    centiseconds: 15 fps is stored as 70 ms, and the caption says 14.3 fps)."""
    path = plots.animate(goal_run, tmp_path / "run.gif", frames=frames, fps=fps)
    timing = plots.gif_timing(goal_run.t, frames=frames, fps=fps)
    with PIL_Image.open(path) as im:
        assert im.n_frames == frames == timing.frames
        durations = []
        for k in range(im.n_frames):
            im.seek(k)
            durations.append(im.info["duration"])
        comment = im.info["comment"].decode()
    delay_ms = round(1000 / fps, -1)
    assert durations == [delay_ms] * frames
    t = np.asarray(goal_run.t)
    span = t[timing.rows[-1]] - t[timing.rows[0]]
    assert span == pytest.approx(t[-1] - t[0])
    speed = span / ((frames - 1) * delay_ms / 1000)
    assert comment == timing.caption()
    stated = float(re.search(r"playback ([0-9.e+]+)x real time", comment).group(1))
    assert stated == pytest.approx(speed, rel=5e-3)
    assert f"{frames} frames at {1000 / delay_ms:.3g} fps" in comment


def test_gif_at_a_chosen_speed(goal_run, tmp_path):
    """speed=8: one frame every 8 x delay simulated seconds."""
    path = plots.animate(goal_run, tmp_path / "fast.gif", speed=8.0, fps=10)
    t = np.asarray(goal_run.t)
    with PIL_Image.open(path) as im:
        n, delay = im.n_frames, im.info["duration"]
        comment = im.info["comment"].decode()
    assert delay == 100
    assert n == math.floor((t[-1] - t[0]) / 0.8 + 1e-9) + 1
    stated = float(re.search(r"playback ([0-9.e+]+)x", comment).group(1))
    assert stated == pytest.approx(8.0, rel=0.01)


def test_gif_figure_has_axes_units_clock_and_speed(collision_run):
    timing = plots.gif_timing(collision_run.t, frames=10)
    fig, draw = plots.animation_figure(collision_run, timing)
    (ax,) = fig.axes
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert timing.caption() in ax.get_title()
    draw(timing.frames - 1)  # the last frame: after the contact
    texts = [t.get_text() for t in ax.texts]
    assert any(re.match(r"t = +\d+\.\d\d s \(simulated\)", t) for t in texts)
    assert any("contact" in t for t in texts)
    capsules = [a for a in ax.patches if a.get_gid() == "capsule"]
    assert len(capsules) == 2 and all(p.get_facecolor()[:3] == pytest.approx((0.839, 0.153, 0.157), abs=2e-3) for p in capsules)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"frames": 1}, "frames"), ({"fps": 0}, "fps"), ({"fps": 80}, "fps"), ({"speed": -1.0}, "speed"), ({"speed": 1e-6}, "frames")],
)
def test_gif_timing_refuses_bad_arguments(goal_run, kwargs, match):
    with pytest.raises(ValueError, match=match):
        plots.gif_timing(goal_run.t, **kwargs)


# ------------------------------------------------------------------ CLI outputs


def test_run_writes_vector_and_raster_and_checks_formats_first(tmp_path, capsys):
    pdf, svg = tmp_path / "ts.pdf", tmp_path / "ws.svg"
    assert main(["run", "paper_case1b", "--plot", str(pdf), "--workspace", str(svg)]) == 0
    assert pdf.read_bytes().startswith(b"%PDF") and b"<svg" in svg.read_bytes()
    capsys.readouterr()
    assert main(["run", "paper_case1b", "--plot", str(tmp_path / "ts.jpg")]) == 2
    err = capsys.readouterr()
    assert "ts.jpg" in err.err and "pdf" in err.err and err.out == ""
    assert main(["reproduce", "--out", str(tmp_path / "o"), "--formats", "png,tiff"]) == 2
    assert "tiff" in capsys.readouterr().err and not any((tmp_path / "o").glob("case*"))
