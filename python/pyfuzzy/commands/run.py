"""``pyfuzzy run``: simulate one scenario file, optionally changed from the command line."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from .. import _native
from ..report import metrics_table
from ..scenario import load_scenario, scenario_file, with_changes
from .common import add_parser, check_output, figure_formats, json_safe, need_plots

WRITES = """\
  stdout  the metrics table (--json: the scenario name, controller and metrics as JSON)
  figure  the figures 11-14 layout plus link clearances (--plot) and the workspace view
          (--workspace): .png at 300 dpi, .pdf or .svg (vector), by extension
  GIF     an animation (--gif) stating its playback speed
"""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    r = add_parser(sub, "run", "simulate one scenario file", WRITES)
    r.add_argument("file", help="scenario TOML file, or the name of a shipped one (u_trap, limits/...)")
    r.add_argument("--controller", metavar="KIND",
                   help="replace the file's controller by KIND with its default gains "
                        "(fuzzy, pd_gravity, khatib, harmonic)")
    r.add_argument("--duration", type=float, metavar="S", help="simulated seconds (sim.duration)")
    r.add_argument("--plot", help="write the figures 11-14 layout (+ link clearances) to this .png/.pdf/.svg")
    r.add_argument("--workspace", help="write the workspace view to this .png/.pdf/.svg")
    r.add_argument("--gif", help="write an animation to this GIF")
    r.add_argument("--frames", type=int, default=80, help="GIF frames (default 80)")
    r.add_argument("--json", action="store_true", help="print the metrics as JSON")
    r.add_argument("--check", action="store_true", help="exit 1 unless the run succeeded")
    r.set_defaults(func=run)


def scenario_of(args: argparse.Namespace) -> _native.Scenario:
    """The file's scenario with ``--controller`` (a whole new ``[controller]`` table of
    that kind) and then ``--duration`` applied."""
    scn = load_scenario(scenario_file(args.file))
    if args.controller is not None:
        scn = with_changes(scn, replace=True, controller={"kind": args.controller})
    if args.duration is not None:
        scn = with_changes(scn, sim={"duration": args.duration})
    return scn


def run(args: argparse.Namespace) -> int:
    for option in ("plot", "workspace", "gif"):
        if getattr(args, option):
            check_output(getattr(args, option), f"--{option}")
    for option in ("plot", "workspace"):
        if getattr(args, option):
            figure_formats(Path(getattr(args, option)).suffix, f"--{option} {getattr(args, option)!r}")
    scn = scenario_of(args)
    if args.plot or args.gif or args.workspace:
        need_plots()
    res = _native.simulate(scn)
    if args.plot or args.gif or args.workspace:
        from .. import plots

        if args.plot:
            plots.plot_time_series(res, args.plot)
        if args.workspace:
            plots.plot_workspace(res, args.workspace)
        if args.gif:
            plots.animate(res, args.gif, frames=args.frames)
    if args.json:
        m = dict(res.metrics)
        print(json.dumps(json_safe({"scenario": scn.name, "controller": res.controller, "metrics": m}), indent=2))
    else:
        print(metrics_table([(scn.name or str(args.file), res.metrics)]))
    if args.check and not res.metrics["success"]:
        return 1
    return 0
