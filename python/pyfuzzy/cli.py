"""The ``pyfuzzy`` command line (also ``python -m pyfuzzy``): a dispatcher over the
subcommands of :mod:`pyfuzzy.commands` (each one's ``--help`` lists what it writes).

Commands::

    pyfuzzy reproduce [--out DIR] [--frames N] [--quick] [--no-gif] [--formats png,pdf] [--no-progress]
    pyfuzzy run FILE.toml|NAME [--controller KIND] [--duration S] [--plot PNG|PDF|SVG] [--workspace ...]
                          [--gif GIF] [--frames N] [--json] [--check]
    pyfuzzy surface [--E 1.5] [--Dm 0.05] [--Df 0.15] [--png PNG] [--rows 9] [--cols 9]
    pyfuzzy sweep [--count N] [--seed S] [--threads T] [--csv CSV] [--controller KIND]
    pyfuzzy fit [--teacher harmonic] [--scenario FILE ...] [--antisymmetric] [--dagger N]
                [--png PNG] [--json JSON] [--controller-toml TOML]     (docs/fitting.md)
    pyfuzzy tune --space controller.K=5:30,30:100 [--budget N] [--seed S] [--study FILE]
                 [--convergence PNG] [--pareto PNG] [--controller-toml TOML]
    pyfuzzy --version

Exit status: 0 on success, 1 when a run did not reach its goal where that is the point
(``run --check``), 2 on bad input (a scenario error names the file, the key and what
was expected) or an output that cannot be written (``--plot``, ``--csv``, ``--out``...:
checked before the work starts), 130 on Ctrl-C (a sweep keeps the rows it wrote).
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Sequence

from . import _native
from .commands import COMMANDS
from .commands.common import OutputError, check_output, check_output_dir

__all__ = ["main", "build_parser", "version", "OutputError", "check_output", "check_output_dir"]


def version() -> str:
    """The installed distribution's version (the package's ``__version__`` when run from
    a source tree without metadata)."""
    from importlib import metadata

    try:
        return metadata.version("pyfuzzy")
    except metadata.PackageNotFoundError:  # pragma: no cover - a bare checkout on sys.path
        from . import __version__

        return __version__


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="pyfuzzy",
        description="Fuzzy reactive motion control of a two-link arm among moving obstacles.",
        epilog="Each command's --help lists what it writes. Exit status: 0 ok, 1 a failed "
               "--check, 2 bad input or an output that cannot be written, 130 Ctrl-C.",
    )
    p.add_argument("--version", action="version", version=f"pyfuzzy {version()}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.register(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    try:
        # Inside the try: a Ctrl-C while the parser is built (regex compiles, lazy imports)
        # also exits 130 without a traceback.
        args = build_parser().parse_args(argv)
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
