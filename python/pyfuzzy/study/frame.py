"""``to_dataframe``: results as a pandas table, one row per run."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from .. import _native
from .._errors import input_error, type_error

if TYPE_CHECKING:  # pandas is the optional `study` extra, imported when a table is made
    import pandas

__all__ = ["to_dataframe", "flatten_metrics"]


def _flatten(prefix: str, v: Any, out: dict[str, Any]) -> None:
    if isinstance(v, Mapping):
        for k, x in v.items():
            _flatten(f"{prefix}.{k}", x, out)
    elif isinstance(v, (list, tuple)) and v and all(
            isinstance(x, (int, float)) or x is None for x in v):
        # Per-joint pairs (peak_torque, rms_torque): joint 1, joint 2.
        for i, x in enumerate(v, start=1):
            out[f"{prefix}_{i}"] = x
    else:
        out[prefix] = v


def flatten_metrics(metrics: Mapping[str, Any]) -> dict[str, Any]:
    """The metrics dict of a :class:`pyfuzzy.SimResult` as flat columns: a per-joint list
    ``peak_torque = [a, b]`` becomes ``peak_torque_1``, ``peak_torque_2`` (joint 1, 2); a
    table ``stop = {"kind": ..., "time": ...}`` becomes ``stop.kind``, ``stop.time``;
    scalars (None for an undefined value) stay; ``collisions`` (a list of contact
    episodes, each a dict) stays one cell holding the list (``collision_count`` counts
    them)."""
    out: dict[str, Any] = {}
    for k, v in metrics.items():
        _flatten(k, v, out)
    return out


def _pandas() -> Any:
    try:
        import pandas
    except ImportError as e:
        raise ImportError(f"to_dataframe needs pandas ({e}); install pyfuzzy[study]") from None
    return pandas


def to_dataframe(
    results: Iterable[_native.SimResult],
    params: Sequence[Mapping[str, Any]] | None = None,
) -> pandas.DataFrame:
    """A pandas DataFrame with one row per result, in order.

    Columns: the study's parameters first (``params[i]`` for run ``i``; by default those
    of a :class:`pyfuzzy.StudyResults`, none for a plain list), then ``scene`` (the
    scenario's name), ``controller``, ``stop_reason``, then every metric flattened
    (:func:`flatten_metrics`; None becomes NaN in numeric columns). A parameter keeps
    its column when a built-in one has the same name (an axis ``"controller"`` whose
    labels are ``"fuzzy"``, ``"PD"``... fills the ``controller`` column). Needs ``pandas``
    (``pip install pyfuzzy[study]``).
    """
    pd = _pandas()
    if params is None:
        params = getattr(results, "params", None)
    runs = list(results)
    for i, r in enumerate(runs):
        if not isinstance(r, _native.SimResult):
            raise type_error(f"results[{i}]", f"`results[{i}]` must be a SimResult, got {type(r).__name__}")
    if params is not None and len(params) != len(runs):
        raise input_error("params", len(params), f"{len(runs)} results but {len(params)} params dicts")
    rows = []
    columns: dict[str, None] = {}  # insertion-ordered union of the rows' keys
    for i, r in enumerate(runs):
        row: dict[str, Any] = dict(params[i]) if params is not None else {}
        metrics = r.metrics
        scn = r.scenario
        row.setdefault("scene", scn.name if scn is not None else None)
        row.setdefault("controller", r.controller)
        row.setdefault("stop_reason", metrics.get("stop_reason"))
        for k, v in flatten_metrics(metrics).items():
            row.setdefault(k, v)
        columns.update(dict.fromkeys(row))
        rows.append(row)
    return pd.DataFrame.from_records(rows, columns=list(columns))
