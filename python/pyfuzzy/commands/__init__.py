"""The subcommands of ``pyfuzzy`` (:mod:`pyfuzzy.cli` is only their dispatcher).

Each module here has ``register(subparsers)``, which adds its parser (help, options and,
in the epilog, what it writes) and sets ``func`` to its entry point ``run(args) -> int``.
A new command is a new module and one entry in :data:`COMMANDS`.
"""

from __future__ import annotations

from types import ModuleType

from . import reproduce, run, suite, surface, sweep

#: The subcommands, in the order ``pyfuzzy --help`` lists them (``suite`` is implemented in
#: its subpackage, :mod:`pyfuzzy.suite.cli`).
COMMANDS: list[ModuleType] = [reproduce, run, surface, sweep, suite]

__all__ = ["COMMANDS"]
