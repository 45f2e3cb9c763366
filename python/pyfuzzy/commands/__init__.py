"""The subcommands of ``pyfuzzy`` (:mod:`pyfuzzy.cli` is only their dispatcher).

Each module here has ``register(subparsers)``, which adds its parser (help, options and,
in the epilog, what it writes) and sets ``func`` to its entry point ``run(args) -> int``.
A new command is a new module and one entry in :data:`COMMANDS`.
"""

from __future__ import annotations

from types import ModuleType

from . import fit, reproduce, run, suite, surface, sweep, tune

#: The subcommands, in the order ``pyfuzzy --help`` lists them (``suite``, ``fit`` and
#: ``tune`` are implemented in their subpackages: :mod:`pyfuzzy.suite.cli`,
#: :mod:`pyfuzzy.fit.cli`, :mod:`pyfuzzy.tune.cli`).
COMMANDS: list[ModuleType] = [reproduce, run, surface, sweep, suite, fit, tune]

__all__ = ["COMMANDS"]
