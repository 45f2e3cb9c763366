"""``pyfuzzy surface``: the control surface of the paper's rule base."""

from __future__ import annotations

import argparse

from .. import _native
from .common import add_parser, check_output, need_plots

WRITES = """\
  stdout  the surface t(e, d) sampled on ROWS x COLS points, then Table 2
  PNG     the surface plot (only with --png)
"""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    r = add_parser(sub, "surface", "print (and plot) the control surface of the paper's FIS", WRITES)
    r.add_argument("--E", type=float, default=1.5, help="error range E (rad, default 1.5)")
    r.add_argument("--Dm", type=float, default=0.05, help="near distance Dm (m, default 0.05)")
    r.add_argument("--Df", type=float, default=0.15, help="far distance Df (m, default 0.15)")
    r.add_argument("--rows", type=int, default=9, help="e samples ROWS in the printed table")
    r.add_argument("--cols", type=int, default=9, help="d samples COLS in the printed table")
    r.add_argument("--png", help="write the surface plot to this PNG")
    r.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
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
        need_plots()
        from .. import plots

        plots.plot_surface(fis, args.png)
        print(f"wrote {args.png}")
    return 0
