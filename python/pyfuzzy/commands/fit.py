"""``pyfuzzy fit``: defined beside the fitting code, in :mod:`pyfuzzy.fit.cli`."""

from ..fit.cli import WRITES, cmd_fit as run, register

__all__ = ["WRITES", "register", "run"]
