"""The ``pyfuzzy`` command line (also ``python -m pyfuzzy``).

Commands::

    pyfuzzy reproduce [--out DIR] [--frames N] [--quick] [--no-gif]
        the paper's Cases 1a, 1b and 2: per case the figures 11-14 layout, the workspace
        view and a GIF; a metrics table (plus PD plus gravity in Case 2 for comparison)
    pyfuzzy run FILE.toml [--plot PNG] [--workspace PNG] [--gif GIF] [--frames N] [--json]
    pyfuzzy surface [--E 1.5] [--Dm 0.05] [--Df 0.15] [--png PNG] [--rows 9] [--cols 9]
    pyfuzzy sweep [--count N] [--seed S] [--threads T] [--csv CSV] [--controller KIND]

Exit status: 0 on success, 1 when a run did not reach its goal where that is the point
(``run --check``), 2 on bad input (a scenario error names the file, the key and what
was expected) or an output that cannot be written (``--plot``, ``--csv``, ``--out``...:
checked before the work starts), 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from . import _native
from .report import format_value, metrics_table
from .scenario import PAPER_CASES, load_scenario, paper_scenario, with_changes

__all__ = ["main", "build_parser"]


def _need_plots() -> None:
    try:
        import matplotlib  # noqa: F401
        import PIL  # noqa: F401
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise SystemExit(
            f"error: plotting needs matplotlib and pillow ({e}); install pyfuzzy[plots]"
        ) from None


def _json_safe(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None if v != v else ("inf" if v > 0 else "-inf")
    if isinstance(v, dict):
        return {k: _json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    return v


class OutputError(OSError):
    """An output path that cannot be written (checked before any work is done)."""


def check_output(path: str | Path, what: str) -> Path:
    """Checks that ``path`` can be written as a file (its directory exists and is writable,
    it is not a directory) before any work is done; raises :class:`OutputError` naming
    the option and the path. A file that did not exist is not left behind."""
    p = Path(path)
    if p.is_dir():
        raise OutputError(f"{what} {str(p)!r} is a directory")
    existed = p.exists()
    try:
        with p.open("a"):
            pass
    except OSError as e:
        raise OutputError(f"{what} {str(p)!r} cannot be written: {e.strerror or e}") from None
    if not existed:
        p.unlink(missing_ok=True)
    return p


def check_output_dir(path: str | Path, what: str) -> Path:
    """Creates the directory ``path`` if needed and checks that files can be written in it."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(f"{what} {str(p)!r} cannot be created: {e.strerror or e}") from None
    check_output(p / ".pyfuzzy-write-check", what)
    return p


def cmd_reproduce(args: argparse.Namespace) -> int:
    _need_plots()
    from . import plots

    out = check_output_dir(args.out, "--out")
    frames = 12 if args.quick else args.frames
    rows = []
    summary: dict[str, Any] = {}
    for case in PAPER_CASES:
        scn = paper_scenario(case)
        t0 = time.perf_counter()
        res = _native.simulate(scn)
        dt = time.perf_counter() - t0
        stem = f"case{case}"
        plots.plot_time_series(res, out / f"{stem}_timeseries.png", title=f"Case {case}: {scn.name}")
        plots.plot_workspace(res, out / f"{stem}_workspace.png", title=f"Case {case}: workspace")
        if not args.no_gif:
            plots.animate(res, out / f"{stem}.gif", frames=frames)
        rows.append((f"{case} ({res.controller})", res.metrics))
        summary[case] = {"scenario": scn.name, "seconds": dt, "metrics": res.metrics}
        print(f"case {case}: {scn.name}: {res.metrics['stop_reason']} in {dt * 1e3:.1f} ms -> {out / stem}_*", flush=True)
    # The classical baseline in the moving-obstacle case (docs/design.md section 5).
    pd = with_changes(paper_scenario("2"), replace=True, controller={"kind": "pd_gravity"})
    res = _native.simulate(pd)
    rows.append(("2 (pd_gravity)", res.metrics))
    summary["2_pd_gravity"] = {"scenario": pd.name, "metrics": res.metrics}
    print()
    print(metrics_table(rows))
    print()
    for line in _notes(summary):
        print(line)
    (out / "metrics.json").write_text(json.dumps(_json_safe(summary), indent=2))
    return 0


def _notes(summary: dict[str, Any]) -> list[str]:
    """What the table shows about the paper's claims (docs/design.md section 5)."""
    m1a, m1b, m2 = (summary[c]["metrics"] for c in ("1a", "1b", "2"))
    pd = summary["2_pd_gravity"]["metrics"]
    f = format_value
    notes = [
        f"- Case 1a takes the long way round: joint path {f(m1a['joint_path_length'])} rad "
        f"against {f(m1b['joint_path_length'])} rad in Case 1b.",
    ]
    if m1a["tip_speed_near"] is not None and m1a["tip_speed_far"] is not None:
        slower = m1a["tip_speed_near"] < m1a["tip_speed_far"]
        notes.append(
            f"- Case 1a: the tip moves {'more slowly' if slower else 'faster'} near the obstacles "
            f"({f(m1a['tip_speed_near'])} m/s) than far from them ({f(m1a['tip_speed_far'])} m/s)"
            + (": the paper's 'the robot reduces its velocity'." if slower else ".")
        )
    if m2["approach_rate_near"] is not None:
        notes.append(
            f"- Case 2: progress toward the goal near the moving obstacle is "
            f"{f(m2['approach_rate_near'])} rad/s (far: {f(m2['approach_rate_far'])} rad/s); the tip "
            f"moves at {f(m2['tip_speed_near'])} m/s near it against {f(m2['tip_speed_far'])} m/s far "
            "from it: near a moving obstacle the arm has to get out of its way, so the paper's "
            "'reduces its velocity' holds for static obstacles only."
        )
    notes.append(
        f"- PD plus gravity in Case 2: {pd['stop_reason']}"
        + (" (it ignores obstacles)." if pd["collided"] else ".")
    )
    return notes


def cmd_run(args: argparse.Namespace) -> int:
    scn = load_scenario(args.file)
    for option in ("plot", "workspace", "gif"):
        if getattr(args, option):
            check_output(getattr(args, option), f"--{option}")
    if args.plot or args.gif or args.workspace:
        _need_plots()
    res = _native.simulate(scn)
    if args.plot or args.gif or args.workspace:
        from . import plots

        if args.plot:
            plots.plot_time_series(res, args.plot)
        if args.workspace:
            plots.plot_workspace(res, args.workspace)
        if args.gif:
            plots.animate(res, args.gif, frames=args.frames)
    if args.json:
        m = dict(res.metrics)
        print(json.dumps(_json_safe({"scenario": scn.name, "controller": res.controller, "metrics": m}), indent=2))
    else:
        print(metrics_table([(scn.name or str(args.file), res.metrics)]))
    if args.check and not res.metrics["success"]:
        return 1
    return 0


def cmd_surface(args: argparse.Namespace) -> int:
    import numpy as np

    if args.png:
        check_output(args.png, "--png")

    fis = _native.paper_fis(args.E, args.Dm, args.Df)
    e = np.linspace(-1.2 * args.E, 1.2 * args.E, args.rows)
    d = np.linspace(-1.2 * args.Df, 1.2 * args.Df, args.cols)
    table = fis.evaluate(e[:, None], d[None, :])
    print(f"control surface t(e, d) of {fis!r} (rows e in rad, columns d in m; d < 0: obstacle left)")
    head = "e \\ d".rjust(8) + "".join(f"{x:9.3f}" for x in d)
    print(head)
    for ei, row in zip(e, table):
        print(f"{ei:8.3f}" + "".join(f"{v:9.3f}" for v in row))
    print()
    print("Table 2 (rows " + " ".join(fis.e_labels) + ", columns " + " ".join(fis.d_labels) + "):")
    for label, row in zip(fis.e_labels, fis.table):
        print(f"{label:>4} " + "".join(f"{v:8.3f}" for v in row))
    if args.png:
        _need_plots()
        from . import plots

        plots.plot_surface(fis, args.png)
        print(f"wrote {args.png}")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from . import sweep

    return sweep.run_sweep(
        count=args.count,
        seed=args.seed,
        threads=args.threads,
        csv_path=args.csv,
        controller=args.controller,
        progress=not args.no_progress,
        duration=args.duration,
    )


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="pyfuzzy",
        description="Fuzzy reactive motion control of a two-link arm among moving obstacles.",
    )
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("reproduce", help="reproduce the paper's Cases 1a, 1b and 2 (figures 11-14)")
    r.add_argument("--out", default="out", help="output directory (default: ./out)")
    r.add_argument("--frames", type=int, default=80, help="GIF frames per case (default 80)")
    r.add_argument("--quick", action="store_true", help="few GIF frames (fast, for tests)")
    r.add_argument("--no-gif", action="store_true", help="skip the GIF animations")
    r.set_defaults(func=cmd_reproduce)

    r = sub.add_parser("run", help="simulate one scenario file")
    r.add_argument("file", help="scenario TOML file")
    r.add_argument("--plot", help="write the figures 11-14 layout to this PNG")
    r.add_argument("--workspace", help="write the workspace view to this PNG")
    r.add_argument("--gif", help="write an animation to this GIF")
    r.add_argument("--frames", type=int, default=80, help="GIF frames (default 80)")
    r.add_argument("--json", action="store_true", help="print the metrics as JSON")
    r.add_argument("--check", action="store_true", help="exit 1 unless the run succeeded")
    r.set_defaults(func=cmd_run)

    r = sub.add_parser("surface", help="print (and plot) the control surface of the paper's FIS")
    r.add_argument("--E", type=float, default=1.5, help="error range E (rad, default 1.5)")
    r.add_argument("--Dm", type=float, default=0.05, help="near distance Dm (m, default 0.05)")
    r.add_argument("--Df", type=float, default=0.15, help="far distance Df (m, default 0.15)")
    r.add_argument("--rows", type=int, default=9, help="e samples in the printed table")
    r.add_argument("--cols", type=int, default=9, help="d samples in the printed table")
    r.add_argument("--png", help="write the surface plot to this PNG")
    r.set_defaults(func=cmd_surface)

    r = sub.add_parser("sweep", help="run a batch of seeded random scenes")
    r.add_argument("--count", type=int, default=100, help="number of scenes (default 100)")
    r.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    r.add_argument("--threads", type=int, default=None, help="worker threads (default: CPUs)")
    r.add_argument("--csv", default="sweep.csv", help="CSV output (default sweep.csv)")
    r.add_argument("--controller", default="fuzzy", help="fuzzy, pd_gravity or khatib (default fuzzy)")
    r.add_argument("--duration", type=float, default=None, help="simulated seconds per scene")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_sweep)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except _native.PyfuzzyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (ValueError, TypeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # e.g. `pyfuzzy surface | head`: the reader went away; exit quietly.
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except OSError as e:
        # An output that cannot be written (checked before the work) or that failed
        # during it: one line, no traceback.
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
