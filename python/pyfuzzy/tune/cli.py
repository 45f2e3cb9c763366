"""``pyfuzzy tune``: tune controller gains on scenes (registered by pyfuzzy.cli).

    pyfuzzy tune --space controller.K=5:30,30:100 [--space controller.kd=2:20 ...]
                 [--scenario FILE ... | --family NAME ... [--family-seed 1] [--speed LO:HI]]
                 [--count 8] [--scene-seed 1000] [--moving]
                 [--duration S] [--controller NAME] [--budget 60] [--seed 0] [--popsize N]
                 [--study FILE] [--threads T] [--convergence PNG] [--pareto PNG]
                 [--pareto-csv CSV] [--json JSON] [--controller-toml TOML] [--no-progress]

``--space KEY=LO:HI[,LO:HI]``: one range, or one per joint (``:log`` after a range makes
it logarithmic); a key of another table tunes that table (``safety.k0``: the safety
filter's, which is then on in every scene). Scenes: the given files, else ``--count`` scenes
of each suite ``--family`` (suite seed ``--family-seed``, movers at ``--speed`` m/s), else
``--count`` seeded random scenes (moving obstacles with ``--moving``). ``--controller``: a
controller kind, or a suite controller by name (``robust``, ``robust_mined``, ``robust_tuned``,
``pd_gravity_safety``, ...: its ``[controller]`` table, and its other tables such as
``[safety]`` put in every scene), tuned from there. Prints the start and the best candidate
(score, collision and success rates, mean time) and the best ``[controller]`` table, and
every other tuned table.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from .. import _native

__all__ = ["register", "cmd_tune", "parse_space"]


def parse_space(items: list[str]) -> dict[str, Any]:
    """``["controller.K=5:30,30:100", "controller.kd=2:20:log"]`` -> a tune space."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, ranges = item.partition("=")
        if not sep or not key or not ranges:
            raise _native.InputError(f"--space {item!r}: expected KEY=LO:HI[,LO:HI]")
        bounds: list[tuple[Any, ...]] = []
        for r in ranges.split(","):
            parts = r.split(":")
            if len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "log"):
                raise _native.InputError(f"--space {item!r}: a range is LO:HI or LO:HI:log, got {r!r}")
            try:
                b: tuple[Any, ...] = (float(parts[0]), float(parts[1]))
            except ValueError:
                raise _native.InputError(f"--space {item!r}: {r!r} is not two numbers") from None
            bounds.append(b + ("log",) if len(parts) == 3 else b)
        out[key] = bounds[0] if len(bounds) == 1 else bounds
    return out


def cmd_tune(args: argparse.Namespace) -> int:
    from ..commands.common import check_output, cli_scenes
    from ..fit.cli import _write_controller
    from .tuner import tune

    outs = (
        (args.convergence, "--convergence"), (args.pareto, "--pareto"), (args.pareto_csv, "--pareto-csv"),
        (args.json, "--json"), (args.controller_toml, "--controller-toml"),
    )
    for path, what in outs:
        if path:
            check_output(path, what)
    space = parse_space(args.space)  # before the scenes: its errors come first
    # A suite controller's name gives its tables (pyfuzzy.suite.controllers.CONTROLLERS);
    # any other name is a controller kind, checked when the first candidate is built.
    from ..suite.controllers import CONTROLLERS

    spec = CONTROLLERS.get(args.controller) if args.controller else None
    base = dict(spec.controller) if spec else ({"kind": args.controller} if args.controller else None)
    scenes = cli_scenes(args, args.scene_seed, moving_probability=1.0)
    if spec is not None:
        scenes = [spec.on(s) for s in scenes]
    r = tune(
        space, scenes, budget=args.budget, seed=args.seed, base=base,
        popsize=args.popsize, study=args.study, threads=args.threads, progress=not args.no_progress,
    )
    for name, row in (("start", r.start), ("best", r.best_row)):
        print(
            f"{name:5s}: score {row['score']:.4g}, collision rate {row['collision_rate']:.2f}, "
            f"success rate {row['success_rate']:.2f}, mean time {row['mean_time']:.2f} s, params {row['params']}"
        )
    print("best [controller]:", json.dumps(r.best))
    for name, table in r.best_tables.items():
        if name != "controller":
            print(f"best [{name}]:", json.dumps(table))
    if args.convergence:
        r.plot_convergence(args.convergence)
        print(f"wrote {args.convergence}")
    if args.pareto:
        r.plot_pareto(args.pareto)
        print(f"wrote {args.pareto}")
    if args.pareto_csv:
        r.write_pareto_csv(args.pareto_csv)
        print(f"wrote {args.pareto_csv}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r.summary(), f, indent=1, default=str)
        print(f"wrote {args.json}")
    if args.controller_toml:
        _write_controller(args.controller_toml, r.best, {k: v for k, v in r.best_tables.items() if k != "controller"})
        print(f"wrote {args.controller_toml}")
    return 0


WRITES = """\
  stdout  the start and the best candidate (score, collision and success rates, mean
          time to goal) and the best [controller] table as JSON
  stderr  the best so far after each generation (--no-progress: none)
  PNG     the convergence plot (--convergence), the Pareto front (--pareto)
  CSV     the Pareto front (--pareto-csv); JSON a before/after summary (--json)
  TOML    the best [controller] table and every other tuned table (--controller-toml)
  study   every finished generation appended to --study; rerun to resume
"""


def register(sub: Any) -> None:
    """Adds the ``tune`` subcommand to the CLI's subparsers."""
    from ..commands.common import add_family_args, add_parser

    r = add_parser(sub, "tune", "tune controller gains on scenes (CMA-ES)", WRITES)
    r.add_argument("--space", action="append", required=True, help="KEY=LO:HI[,LO:HI] (repeatable)")
    r.add_argument("--scenario", action="append", help="scenario file (repeatable); else random scenes")
    r.add_argument("--count", type=int, default=8, help="random scenes, or scenes per --family (default 8)")
    r.add_argument("--scene-seed", type=int, default=1000, help="first random scene seed (default 1000)")
    r.add_argument("--moving", action="store_true", help="random scenes with moving obstacles")
    r.add_argument("--duration", type=float, default=None, help="simulated seconds per scene")
    add_family_args(r)
    r.add_argument("--controller", default=None,
                   help="controller kind, or suite controller name (robust, ...), to tune (default: the scenes')")
    r.add_argument("--budget", type=int, default=60, help="candidates to evaluate (default 60)")
    r.add_argument("--seed", type=int, default=0, help="optimiser seed (default 0)")
    r.add_argument("--popsize", type=int, default=None, help="CMA-ES population (default 4 + 3 ln n)")
    r.add_argument("--study", help="JSON-lines study file to record to and resume from")
    r.add_argument("--threads", type=int, default=None, help="worker threads (default: CPUs)")
    r.add_argument("--convergence", help="write the convergence plot to this PNG")
    r.add_argument("--pareto", help="write the Pareto front (collision rate vs time) to this PNG")
    r.add_argument("--pareto-csv", help="write the Pareto front as CSV")
    r.add_argument("--json", help="write a JSON summary (before/after, best, front)")
    r.add_argument("--controller-toml", help="write the best [controller] table (TOML)")
    r.add_argument("--no-progress", action="store_true", help="no per-generation progress lines")
    r.set_defaults(func=cmd_tune)
