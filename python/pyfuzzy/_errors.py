"""The documented exceptions raised from Python code, with ``kind``, ``param`` and
``value`` filled like those the Rust side raises (crates/pyfuzzy/src/errors.rs)."""

from __future__ import annotations

import math

from . import _native

__all__ = ["input_error", "type_error"]


def input_error(param: str, value: object, message: str) -> _native.InputError:
    """An :class:`pyfuzzy.InputError` (kind ``"Input"``) naming ``param``; ``value`` is
    kept when it is a real number (as a float), else None."""
    e = _native.InputError(message)
    v: float | None = None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        v = float(value) if abs(value) <= 1e308 else (-math.inf if value < 0 else math.inf)
    e.kind, e.param, e.value = "Input", param, v
    return e


def type_error(param: str, message: str) -> _native.InputTypeError:
    """An :class:`pyfuzzy.InputTypeError` (kind ``"Type"``) naming ``param``."""
    e = _native.InputTypeError(message)
    e.kind, e.param, e.value = "Type", param, None
    return e
