"""``plot_metric``: a metric against a study parameter, one line per controller (or any
other column), as a 300 dpi PNG and a vector file."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

from .._errors import input_error, type_error

if TYPE_CHECKING:  # matplotlib and pandas are optional extras (plots, study)
    import pandas
    from matplotlib.figure import Figure

__all__ = ["plot_metric", "LABELS"]

#: Axis labels in words, with units, of the metrics most often plotted.
LABELS: dict[str, str] = {
    "min_clearance": "minimum link clearance (m)",
    "min_tip_clearance": "minimum end-effector clearance (m)",
    "time_to_goal": "time to goal (s)",
    "final_error": "final joint error (rad)",
    "final_time": "run time (s)",
    "joint_path_length": "joint path length (rad)",
    "tip_path_length": "end-effector path length (m)",
    "max_penetration": "maximum penetration (m)",
    "max_torque_step": "largest torque step per tick (N m)",
    "peak_torque_1": "peak torque, joint 1 (N m)",
    "peak_torque_2": "peak torque, joint 2 (N m)",
    "rms_torque_1": "RMS torque, joint 1 (N m)",
    "rms_torque_2": "RMS torque, joint 2 (N m)",
    "success": "success rate",
    "collided": "collision rate",
    "collision_count": "collision episodes",
}

#: Vector formats matplotlib writes without extra packages.
VECTOR = ("svg", "pdf", "eps", "ps")


def _label(column: str) -> str:
    return LABELS.get(column, column.replace("_", " "))


def plot_metric(
    df: pandas.DataFrame,
    x: str,
    y: str,
    by: str | None = "controller",
    path: str | Path | None = None,
    *,
    vector: str | None = "svg",
    xlabel: str | None = None,
    ylabel: str | None = None,
    title: str | None = None,
    aggregate: str = "mean",
) -> Figure:
    """Plots column ``y`` against column ``x`` of a study's table (:func:`pyfuzzy.to_dataframe`),
    one line per value of ``by`` (None: one line), points sorted by ``x``.

    Several rows at the same ``(by, x)`` (repeats, or other axes) are combined by
    ``aggregate`` ("mean", "median", "min" or "max"); booleans (``success``) become
    rates. Undefined values (NaN, None) are left out of the lines. With ``path``
    (a ``.png``), the figure is written at 300 dpi and, unless ``vector`` is None, also
    as ``path`` with the suffix ``vector`` ("svg", "pdf", "eps"). Labels are words with
    units for the usual metrics (:data:`LABELS`). Returns the matplotlib figure.
    """
    for name, col in (("x", x), ("y", y)) + ((("by", by),) if by is not None else ()):
        if col not in df.columns:
            raise input_error(name, None, f"`{name}` = {col!r} is not a column of the table "
                              f"(columns: {', '.join(map(str, df.columns))})")
    if aggregate not in ("mean", "median", "min", "max"):
        raise input_error("aggregate", None, f"`aggregate` must be mean, median, min or max, got {aggregate!r}")
    if vector is not None and vector not in VECTOR:
        raise input_error("vector", None, f"`vector` must be one of {', '.join(VECTOR)} or None, got {vector!r}")
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    data = df[[c for c in dict.fromkeys([x, y] + ([by] if by is not None else []))]].copy()
    data[y] = data[y].astype("float64")  # booleans become 0/1, None NaN
    groups: Sequence[tuple[Any, Any]] = list(data.groupby(by, sort=False)) if by is not None else [(None, data)]
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    for key, g in groups:
        g = g[g[y].notna()]
        if g.empty:
            continue
        agg = g.groupby(x, sort=True)[y].agg(aggregate)
        xs = list(agg.index)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in xs):
            raise type_error("x", f"column {x!r} must hold numbers to be plotted against (give the "
                             "grid axis labels, e.g. {0.3: (0.0, 0.3)}), got "
                             f"{type(next(v for v in xs if not isinstance(v, (int, float)))).__name__}")
        ax.plot(xs, list(agg.values), marker="o", label=None if key is None else str(key))
    ax.set_xlabel(xlabel if xlabel is not None else _label(x))
    ax.set_ylabel(ylabel if ylabel is not None else _label(y))
    if title:
        ax.set_title(title)
    if by is not None:
        ax.legend(title=by.replace("_", " "))
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    if path is not None:
        p = Path(path)
        fig.savefig(p, dpi=300)
        if vector is not None:
            fig.savefig(p.with_suffix("." + vector))
        plt.close(fig)
    return fig
