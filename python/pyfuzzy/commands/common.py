"""What the subcommands share: output checks before any work, the plotting extra, JSON,
the scenes of ``--scenario`` / ``--family`` / ``--count`` / ``--moving`` / ``--duration``."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..results import json_safe  # one rule for JSON output: NaN -> None, inf -> "inf"

from .. import _native
from ..scenario import load_scenario

__all__ = [
    "OutputError",
    "check_output",
    "check_output_dir",
    "figure_formats",
    "need_plots",
    "json_safe",
    "add_parser",
    "add_family_args",
    "cli_scenes",
]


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


def figure_formats(text: str, what: str = "--formats") -> list[str]:
    """The figure extensions of a comma-separated list ("png,pdf" -> [".png", ".pdf"]);
    ``ValueError`` naming the option and the value for anything but png, pdf and svg
    (checked before any work, like the output paths)."""
    from ..plots import FIGURE_FORMATS

    exts = ["." + f.strip().lower().lstrip(".") for f in text.split(",") if f.strip()]
    if not exts or any(e not in FIGURE_FORMATS for e in exts):
        raise ValueError(f"{what}: figure formats are png (300 dpi), pdf and svg (vector), got {text!r}")
    return list(dict.fromkeys(exts))


def need_plots() -> None:
    """Exits with one line when the ``plots`` extra (matplotlib, pillow) is missing."""
    try:
        import matplotlib  # noqa: F401
        import PIL  # noqa: F401
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise SystemExit(
            f"error: plotting needs matplotlib and pillow ({e}); install pyfuzzy[plots]"
        ) from None


def add_parser(
    sub: argparse._SubParsersAction[argparse.ArgumentParser],
    name: str,
    summary: str,
    writes: str,
) -> argparse.ArgumentParser:
    """A subcommand's parser whose help ends with what it writes (``writes``: one
    line per output, already indented)."""
    return sub.add_parser(
        name,
        help=summary,
        description=summary[0].upper() + summary[1:] + ".",
        epilog="writes:\n" + writes,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def add_family_args(p: argparse.ArgumentParser) -> None:
    """``--family NAME`` (repeatable), ``--family-seed`` and ``--speed``: scenes of the
    suite's families (:mod:`pyfuzzy.suite.families`), ``--count`` of each."""
    p.add_argument("--family", action="append",
                   help="suite scene family (repeatable; --count scenes each), instead of random scenes")
    p.add_argument("--family-seed", type=int, default=1, help="suite seed of --family scenes (default 1)")
    p.add_argument("--speed", default="0.1:0.6", help="movers' speed range LO:HI of --family scenes (m/s, default 0.1:0.6)")


def parse_speed(text: str) -> tuple[float, float]:
    """``"0.1:0.4"`` -> ``(0.1, 0.4)``; anything else is an ``InputError`` naming ``--speed``."""
    parts = text.split(":")
    try:
        if len(parts) != 2:
            raise ValueError
        return float(parts[0]), float(parts[1])
    except ValueError:
        raise _native.InputError(f"--speed {text!r}: expected LO:HI in m/s, e.g. 0.1:0.4") from None


def cli_scenes(
    args: argparse.Namespace, first_seed: int, moving_probability: float
) -> list[_native.Scenario]:
    """The scenes of a command with ``--scenario``, ``--family``, ``--count``, ``--moving``
    and ``--duration``: the given scenario files; else, with ``--family``, ``args.count``
    scenes of each named suite family (suite seed ``--family-seed``, movers' speeds
    ``--speed``; the paper's fuzzy controller in their ``[controller]``); else
    ``args.count`` random scenes with seeds ``first_seed``, ``first_seed + 1``, ...
    (obstacles moving with ``moving_probability`` when ``--moving``, else static);
    ``--duration`` sets each scene's simulated seconds."""
    families = getattr(args, "family", None)
    if args.scenario and families:
        raise _native.InputError("--scenario and --family: give scenario files or suite families, not both")
    if args.scenario:
        scenes = [load_scenario(p) for p in args.scenario]
    elif families:
        from ..suite.families import generate

        speed = parse_speed(args.speed)
        scenes = [s.scenario() for f in families
                  for s in generate(f, args.count, seed=args.family_seed, speed=speed)]
    else:
        mp = moving_probability if args.moving else 0.0
        scenes = [_native.random_scene(first_seed + i, moving_probability=mp) for i in range(args.count)]
    if args.duration is not None:
        scenes = [s.replace({"sim.duration": args.duration}) for s in scenes]
    return scenes
