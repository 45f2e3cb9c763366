"""``pyfuzzy suite``: registered here, implemented in :mod:`pyfuzzy.suite.cli`."""

from __future__ import annotations

from ..suite.cli import WRITES, register, run

__all__ = ["WRITES", "register", "run"]
