"""``pyfuzzy sweep``: a batch of seeded random scenes, summarised, rows streamed to a CSV."""

from __future__ import annotations

import argparse

from .common import add_parser, check_output

WRITES = """\
  CSV     one row per scene (--csv, default sweep.csv), written as the chunks finish: an
          interrupted sweep (Ctrl-C, exit 130) keeps the rows of every finished chunk
  stdout  the summary: rates of success, collision, stall, and medians
  stderr  a progress bar when stderr is a terminal (--no-progress: none)
"""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    r = add_parser(sub, "sweep", "run a batch of seeded random scenes", WRITES)
    r.add_argument("--count", type=int, default=100, help="number of scenes (default 100)")
    r.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    r.add_argument("--threads", type=int, default=None, help="worker threads (default: CPUs)")
    r.add_argument("--csv", default="sweep.csv", help="CSV output (default sweep.csv)")
    r.add_argument("--controller", default="fuzzy",
                   help="fuzzy, pd_gravity, khatib or harmonic (default fuzzy)")
    r.add_argument("--duration", type=float, default=None, help="simulated seconds per scene")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from .. import sweep

    if args.csv:
        check_output(args.csv, "--csv")
    return sweep.run_sweep(
        count=args.count,
        seed=args.seed,
        threads=args.threads,
        csv_path=args.csv,
        controller=args.controller,
        progress=False if args.no_progress else None,
        duration=args.duration,
    )
