"""``pyfuzzy fit``: fit the rule base to a teacher on scenes (registered by pyfuzzy.cli).

    pyfuzzy fit [--teacher harmonic] [--scenario FILE ...] [--count 8] [--seed 1]
                [--moving] [--duration 20] [--antisymmetric] [--bounds LO HI] [--ridge R]
                [--dagger N] [--dt 0.01] [--png PNG] [--json JSON] [--controller-toml TOML]

Scenes: the given scenario files, else ``--count`` seeded random scenes (static unless
``--moving``). Prints per joint the fitted consequents, the cells no sample reached, the
RMS residual and the comparison with Table 2; writes the side-by-side figure, a JSON
summary and the fitted ``[controller]`` table when asked.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from .. import _native

__all__ = ["register", "cmd_fit"]


def _table_text(t: np.ndarray, visited: np.ndarray) -> str:
    from .result import D_LABELS, E_LABELS

    lines = ["      " + "".join(f"{c:>8s}" for c in D_LABELS)]
    for i, r in enumerate(E_LABELS):
        cells = "".join(
            f"{t[i, j]:8.3f}" if visited[i, j] else f"{'(' + format(t[i, j], '.2f') + ')':>8s}"
            for j in range(6)
        )
        lines.append(f"  {r:3s} {cells}")
    return "\n".join(lines)


def cmd_fit(args: argparse.Namespace) -> int:
    from ..commands.common import check_output, cli_scenes
    from .rule_base import fit_rule_base

    for path, what in ((args.png, "--png"), (args.json, "--json"), (args.controller_toml, "--controller-toml")):
        if path:
            check_output(path, what)
    bounds = None if args.bounds is None else (args.bounds[0], args.bounds[1])
    fit = fit_rule_base(
        args.teacher,
        cli_scenes(args, args.seed, moving_probability=0.5),
        antisymmetric=args.antisymmetric,
        bounds=bounds,
        ridge=args.ridge,
        dagger=args.dagger,
        dt=args.dt,
        threads=args.threads,
    )
    cmp = fit.compare()
    for j in range(2):
        print(f"joint {j + 1}: fitted consequents (unvisited cells in parentheses: the prior)")
        print(_table_text(fit.consequents[j], fit.visited[j]))
        c = cmp[j]
        print(
            f"  visited {int(fit.visited[j].sum())}/30 cells, RMS residual {fit.rms[j]:.3f} N m, "
            f"vs Table 2: sign agreement {c['sign_agreement']:.2f}, correlation {c['correlation']:.2f}"
        )
    if args.png:
        fit.plot(args.png)
        print(f"wrote {args.png}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(fit.summary(), f, indent=1, default=_json_default)
        print(f"wrote {args.json}")
    if args.controller_toml:
        _write_controller(args.controller_toml, fit.config)
        print(f"wrote {args.controller_toml}")
    return 0


def _json_default(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    raise TypeError(type(v).__name__)


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (int, float, np.integer, np.floating)):
        return repr(float(v)) if isinstance(v, (float, np.floating)) else str(int(v))
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def _write_controller(path: str, cfg: dict[str, Any], others: dict[str, dict[str, Any]] | None = None) -> None:
    """``cfg`` as a ``[controller]`` table, then each of ``others`` as its own table (e.g.
    ``[safety]``), every key written (checked: it reads back)."""
    lines = ["[controller]"] + [f"{k} = {_toml_value(v)}" for k, v in cfg.items() if v is not None]
    for name, table in (others or {}).items():
        lines += ["", f"[{name}]"] + [f"{k} = {_toml_value(v)}" for k, v in table.items() if v is not None]
    text = "\n".join(lines) + "\n"
    _native.Scenario.from_toml(text + "[start]\nq = [0.0, 0.0]\n[goal]\nq = [0.0, 0.0]\n")
    with open(path, "w") as f:
        f.write(text)


WRITES = """\
  stdout  per joint the fitted consequents (unvisited cells in parentheses), the RMS
          residual, sign agreement and correlation with Table 2
  PNG     the fitted tables beside Table 2 (--png)
  JSON    a summary: consequents, tables in N m, visited cells, rounds (--json)
  TOML    the fitted [controller] table, to paste into a scenario (--controller-toml)
"""


def register(sub: Any) -> None:
    """Adds the ``fit`` subcommand to the CLI's subparsers."""
    from ..commands.common import add_family_args, add_parser

    r = add_parser(sub, "fit", "fit the fuzzy rule base to a teacher controller on scenes", WRITES)
    r.add_argument("--teacher", default="harmonic", help="teacher controller kind (default harmonic)")
    r.add_argument("--scenario", action="append", help="scenario file (repeatable); else random scenes")
    r.add_argument("--count", type=int, default=8, help="random scenes, or scenes per --family (default 8)")
    r.add_argument("--seed", type=int, default=1, help="first random scene seed (default 1)")
    r.add_argument("--moving", action="store_true", help="random scenes with moving obstacles")
    r.add_argument("--duration", type=float, default=None, help="simulated seconds per scene")
    add_family_args(r)
    r.add_argument("--antisymmetric", action="store_true", help="tie T(-e,-d) = -T(e,d)")
    r.add_argument("--bounds", type=float, nargs=2, metavar=("LO", "HI"), help="consequent bounds (N m)")
    r.add_argument("--ridge", type=float, default=0.0, help="ridge toward K x Table 2 (default 0)")
    r.add_argument("--dagger", type=int, default=0, help="DAgger rounds (default 0)")
    r.add_argument("--dt", type=float, default=0.01, help="sampling interval (s, default 0.01)")
    r.add_argument("--threads", type=int, default=None, help="worker threads (default: CPUs)")
    r.add_argument("--png", help="write the fitted-vs-Table-2 figure to this PNG")
    r.add_argument("--json", help="write a JSON summary")
    r.add_argument("--controller-toml", help="write the fitted [controller] table (TOML)")
    r.set_defaults(func=cmd_fit)
