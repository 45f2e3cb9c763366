"""``pyfuzzy run``: simulate one scenario file, optionally changed from the command line."""

from __future__ import annotations

import argparse
import json
import tomllib
from pathlib import Path
from typing import Any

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
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                   help="change one value by its dotted key, after --controller (repeatable): "
                        "controller.K=[20,70], obstacles[2].motion.velocity=[0,0.5], "
                        "sim.integrator=euler; VALUE is a TOML value (a bare word is a string)")
    r.add_argument("--plot", help="write the figures 11-14 layout (+ link clearances) to this .png/.pdf/.svg")
    r.add_argument("--workspace", help="write the workspace view to this .png/.pdf/.svg")
    r.add_argument("--gif", help="write an animation to this GIF")
    r.add_argument("--frames", type=int, default=80, help="GIF frames (default 80)")
    r.add_argument("--json", action="store_true", help="print the metrics as JSON")
    r.add_argument("--check", action="store_true", help="exit 1 unless the run succeeded")
    r.set_defaults(func=run)


def parse_override(item: str) -> tuple[str, Any]:
    """``KEY=VALUE`` -> (KEY, the TOML value of VALUE, or VALUE itself as a string when it
    is not one: ``name=trial`` works unquoted). A missing ``=`` or key is a ValueError."""
    key, sep, text = item.partition("=")
    key, text = key.strip(), text.strip()
    if not sep or not key:
        raise ValueError(f"--set {item!r}: expected KEY=VALUE, e.g. controller.K=[20,70]")
    try:
        return key, tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return key, text


def scenario_of(args: argparse.Namespace) -> _native.Scenario:
    """The file's scenario with ``--controller`` (a whole new ``[controller]`` table of
    that kind), then every ``--set`` (``Scenario.replace``: arm_dyn's dotted overrides,
    whose errors name the override), then ``--duration`` applied."""
    scn = load_scenario(scenario_file(args.file))
    if args.controller is not None:
        scn = with_changes(scn, replace=True, controller={"kind": args.controller})
    if args.overrides:
        scn = scn.replace(dict(parse_override(o) for o in args.overrides))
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
