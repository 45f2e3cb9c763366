"""``pyfuzzy suite``: the command-line front of :func:`pyfuzzy.suite.suite` (registered in
:data:`pyfuzzy.commands.COMMANDS`, the same ``register`` / ``run`` shape as the modules
there).

::

    pyfuzzy suite [--families F,F] [--count N] [--speed LO HI] [--controllers C,C]
                  [--seed S] [--out DIR] [--jobs J] [--no-png] [--no-progress]
                  [--export DIR]
"""

from __future__ import annotations

import argparse
import platform
import shlex
import sys

__all__ = ["register", "run"]

WRITES = """\
  stdout  the table as Markdown: one section per family, one line per controller
  DIR     table.csv (one row per family and controller), runs.csv (one row per run) and
          speed.png (success and collision rate against obstacle speed); DIR and the
          three files are checked before any scene is generated (--out, default suite_out)
  stderr  a progress bar when stderr is a terminal (--no-progress: none)
  --export DIR: instead of running, every scene as the scenario its run simulates,
          DIR/CONTROLLER/FAMILY/NNN.toml, and their count on stdout
"""


def _names(text: str) -> list[str]:
    return [t.strip() for t in text.split(",") if t.strip()]


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    from ..commands.common import add_parser
    from .controllers import DEFAULT_CONTROLLERS
    from .families import FAMILY_NAMES

    r = add_parser(sub, "suite", "the scene benchmark suite: every controller on seeded scene families", WRITES)
    r.add_argument("--families", type=_names, default=None,
                   help=f"comma-separated families (default all: {','.join(FAMILY_NAMES)})")
    r.add_argument("--count", type=int, default=100, help="scenes per family (default 100)")
    r.add_argument("--speed", type=float, nargs=2, metavar=("LO", "HI"), default=(0.1, 0.6),
                   help="movers' speed range in m/s (default 0.1 0.6)")
    r.add_argument("--controllers", type=_names, default=None,
                   help=f"comma-separated controllers (default: those of {','.join(DEFAULT_CONTROLLERS)} this build has)")
    r.add_argument("--seed", type=int, default=1, help="suite seed (default 1)")
    r.add_argument("--out", default="suite_out", help="output directory (default ./suite_out)")
    r.add_argument("--jobs", type=int, default=None, help="worker threads (default: the CPUs)")
    r.add_argument("--no-png", action="store_true", help="skip the speed plot (no matplotlib needed)")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--export", default=None, metavar="DIR",
                   help="write the scenes as scenario TOML files under DIR/CONTROLLER/FAMILY/ and run nothing")
    r.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..commands.common import check_output, check_output_dir, need_plots
    from . import suite

    if args.export is not None:
        from . import export_scenes

        check_output_dir(args.export, "--export")
        exported = export_scenes(args.export, families=args.families, count=args.count, speed=tuple(args.speed),
                                 controllers=args.controllers, seed=args.seed)
        print(f"wrote {len(exported)} scenarios under {args.export}")
        return 0
    out = check_output_dir(args.out, "--out")
    for name in ("table.csv", "runs.csv") + (() if args.no_png else ("speed.png",)):
        check_output(out / name, "--out")
    if not args.no_png:
        need_plots()
    res = suite(families=args.families, count=args.count, speed=tuple(args.speed),
                controllers=args.controllers, seed=args.seed, jobs=args.jobs,
                progress=False if args.no_progress else None)
    paths = res.write(out, png=not args.no_png)
    argv = " ".join(shlex.quote(a) for a in sys.argv[1:]) if "suite" in sys.argv[1:2] else "suite ..."
    s = res.settings
    print(f"pyfuzzy {argv}")
    print(f"{len(res.scenes)} scenes x {len(s['controllers'])} controllers = {len(res.records)} runs, "
          f"seed {s['seed']}, speeds {s['speed'][0]}-{s['speed'][1]} m/s, {s['jobs']} jobs; "
          f"wall {res.wall:.1f} s (generation {res.generation_wall:.1f} s) on {platform.machine()} "
          f"{platform.python_implementation()} {platform.python_version()}")
    for name, why in res.skipped_controllers.items():
        print(f"(controller {name} is not in this build: {why.splitlines()[0][:120]})")
    print()
    print(res.markdown())
    print("wrote " + ", ".join(str(p) for p in paths.values()))
    return 0
