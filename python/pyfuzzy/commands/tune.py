"""``pyfuzzy tune``: defined beside the tuner, in :mod:`pyfuzzy.tune.cli`."""

from ..tune.cli import WRITES, cmd_tune as run, register

__all__ = ["WRITES", "register", "run"]
