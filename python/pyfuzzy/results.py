"""Results outside the process: :meth:`SimResult.to_dict` (JSON-safe), :meth:`SimResult.save`
and :func:`load_result` (a ``.npz`` file holding the trajectory, the metrics and the scenario).

JSON-safe means ``json.dumps(result.to_dict(), allow_nan=False)`` works: every float that
is not finite becomes a value JSON has, with one rule everywhere (also the CLI's
``--json`` and ``metrics.json``): NaN (a value that is not defined, e.g. the potential of a
controller without one) becomes ``None``, and +inf / -inf (e.g. the distance input when no
obstacle is sensed, a clearance in free space) become the strings ``"inf"`` / ``"-inf"``.

The ``.npz`` file is exact instead: every column as a float64 array (NaN and inf kept),
the metrics as JSON text (Python's ``json`` writes and reads ``Infinity``), the scenario as
its TOML text (arm_dyn's writer, floats written shortest-exact). ``load_result(path)`` is
then equal (``==``) to the saved result, bit for bit. It is read without pickle
(``allow_pickle=False``), so a file from elsewhere cannot run code.
"""

from __future__ import annotations

import json
import math
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from . import _native
from ._errors import input_error

__all__ = ["json_safe", "result_to_dict", "save_result", "load_result", "FORMAT"]

#: The ``format`` entry of a saved result (checked when it is read back).
FORMAT = "pyfuzzy.SimResult/1"

#: The columns of a SimResult, in the order of the class (its numpy arrays).
COLUMNS = ("t", "q", "qdot", "tau", "tau_command", "e", "observed_e", "d", "tip", "tip_speed",
           "tip_clearance", "clearances", "potential", "V", "final_q", "final_qdot")

#: The columns with one value per row (the others hold a pair per row, or final_q/_qdot one pair).
_ROWS = ("t", "tip_speed", "tip_clearance", "potential", "V")

#: The entries of a saved file other than the columns.
_META = ("format", "controller", "metrics", "scenario", "scenario_source")


def json_safe(v: Any) -> Any:
    """``v`` with NaN as None and infinities as the strings "inf" / "-inf" (valid JSON);
    dicts, lists and tuples (as lists) walked, numpy arrays and scalars as lists and
    Python numbers."""
    if isinstance(v, np.ndarray | np.generic):
        v = v.tolist()
    if isinstance(v, float) and not math.isfinite(v):
        return None if v != v else ("inf" if v > 0 else "-inf")
    if isinstance(v, dict):
        return {k: json_safe(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [json_safe(x) for x in v]
    return v


def result_to_dict(result: _native.SimResult, trajectory: bool = True) -> dict[str, Any]:
    """``result.to_dict(trajectory)``: ``{"controller", "scenario" (the file layout, or
    None), "metrics", "columns": {name: nested lists}}``, JSON-safe (module docs); with
    ``trajectory=False`` the recorded columns are left out (``columns`` then holds only
    ``final_q`` and ``final_qdot``)."""
    names = COLUMNS if trajectory else ("final_q", "final_qdot")
    scn = result.scenario
    return {
        "controller": result.controller,
        "scenario": json_safe(scn.to_dict()) if scn is not None else None,
        "metrics": json_safe(result.metrics),
        "columns": {n: json_safe(getattr(result, n)) for n in names},
    }


def save_result(result: _native.SimResult, path: str | os.PathLike[str]) -> Path:
    """``result.save(path)``: writes the result to ``path`` as a compressed ``.npz``
    (module docs; the name is kept as given, no suffix added). Returns the path."""
    if not isinstance(result, _native.SimResult):
        raise TypeError(f"save_result: expected a SimResult, got {type(result).__name__}")
    p = Path(path)
    scn = result.scenario
    entries: dict[str, Any] = {
        "format": np.array(FORMAT),
        "controller": np.array(result.controller),
        "metrics": np.array(json.dumps(result.metrics)),
        "scenario": np.array(scn.to_toml() if scn is not None else ""),
        "scenario_source": np.array((scn.source or "") if scn is not None else ""),
    }
    for n in COLUMNS:
        entries[n] = np.asarray(getattr(result, n), dtype=np.float64)
    try:
        with open(p, "wb") as f:
            np.savez_compressed(f, **entries)
    except OSError as e:
        raise input_error("path", None, f"cannot write the result to {str(p)!r}: {e.strerror or e}") from None
    return p


def _entry(data: Any, key: str, p: Path) -> Any:
    """Entry ``key`` of the open npz ``data``; one that needs pickle is refused."""
    try:
        return data[key]
    except (ValueError, OSError, zipfile.BadZipFile) as e:
        raise input_error("path", None, f"{str(p)!r}: cannot read `{key}`: {e}") from None


def _text(data: Any, key: str, p: Path) -> str:
    a = _entry(data, key, p)
    if a.shape != () or a.dtype.kind != "U":
        raise input_error("path", None, f"{str(p)!r}: `{key}` is not a text entry of a saved result")
    return str(a[()])


def _scenario(toml: str, source: str | None, p: Path) -> _native.Scenario:
    """The saved scenario with its saved source; an error names the file ``p``."""
    try:
        return _native.Scenario.from_toml(toml, source=source)
    except _native.ScenarioError:
        where = f"{p}: its scenario" + (f" (from {source})" if source else "")
        return _native.Scenario.from_toml(toml, source=where)  # raises again, naming the file


def load_result(path: str | os.PathLike[str]) -> _native.SimResult:
    """The :class:`SimResult` saved at ``path`` by :meth:`SimResult.save`, equal (``==``)
    to the saved one bit for bit (its scenario validated again). Raises
    :class:`pyfuzzy.InputError` naming the file when it cannot be read or is not a saved
    result (a ``ScenarioError`` naming the file for an invalid scenario inside)."""
    p = Path(path)
    try:
        data = np.load(p, allow_pickle=False)
    except (OSError, ValueError, zipfile.BadZipFile) as e:
        raise input_error("path", None, f"cannot read a saved result from {str(p)!r}: {e}") from None
    with data:
        missing = [k for k in _META + COLUMNS if k not in data.files]
        if missing:
            raise input_error("path", None, f"{str(p)!r} is not a saved pyfuzzy result (no "
                              f"{', '.join(missing)}; SimResult.save writes them)")
        fmt = _text(data, "format", p)
        if fmt != FORMAT:
            raise input_error("path", None, f"{str(p)!r}: format {fmt!r} is not {FORMAT!r}")
        try:
            metrics = json.loads(_text(data, "metrics", p))
        except json.JSONDecodeError as e:
            raise input_error("path", None, f"{str(p)!r}: the metrics are not valid JSON: {e}") from None
        if not isinstance(metrics, dict):
            raise input_error("path", None, f"{str(p)!r}: the metrics are not a table")
        toml = _text(data, "scenario", p)
        source = _text(data, "scenario_source", p) or None
        scenario = _scenario(toml, source, p) if toml else None
        t = _entry(data, "t", p)
        rows = t.shape[0] if t.ndim == 1 else -1  # -1: t itself is refused below
        columns = {}
        for n in COLUMNS:
            a = _entry(data, n, p)
            want = (2,) if n in ("final_q", "final_qdot") else (rows,) if n in _ROWS else (rows, 2)
            if a.dtype != np.float64 or a.shape != want:
                raise input_error("path", None, f"{str(p)!r}: column `{n}` is {a.dtype} of shape "
                                  f"{a.shape}, not float64 of shape {want}")
            columns[n] = a
        state = {"columns": columns, "metrics": metrics,
                 "controller": _text(data, "controller", p), "scenario": scenario}
    return _native.SimResult._from_state(state)
