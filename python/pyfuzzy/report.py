"""Plain-text tables of metrics (for the CLI and the sweeps)."""

from __future__ import annotations

from typing import Any, Iterable, Mapping, Sequence

__all__ = ["METRIC_COLUMNS", "format_value", "metrics_table", "metrics_row"]

#: (key, header, unit) of the metrics shown in tables.
METRIC_COLUMNS: list[tuple[str, str, str]] = [
    ("success", "success", ""),
    ("collided", "collided", ""),
    ("stop_reason", "stop", ""),
    ("time_to_goal", "t_goal", "s"),
    ("final_error", "final_err", "rad"),
    ("min_clearance", "min_clear", "m"),
    ("joint_path_length", "joint_path", "rad"),
    ("tip_path_length", "tip_path", "m"),
    ("peak_torque", "peak_tau", "N m"),
    ("rms_torque", "rms_tau", "N m"),
    ("max_torque_step", "max_dtau", "N m"),
    ("peak_speed_near", "qd_near", "rad/s"),
    ("peak_speed_far", "qd_far", "rad/s"),
    ("tip_speed_near", "v_near", "m/s"),
    ("tip_speed_far", "v_far", "m/s"),
    ("approach_rate_near", "appr_near", "rad/s"),
    ("approach_rate_far", "appr_far", "rad/s"),
]


def format_value(v: Any) -> str:
    """A compact string: 3 decimals for floats, '-' for None, '/'-joined pairs."""
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if v != v:
            return "nan"
        if v in (float("inf"), float("-inf")):
            return "inf" if v > 0 else "-inf"
        return f"{v:.3f}"
    if isinstance(v, (list, tuple)):
        return "/".join(format_value(x) for x in v)
    return str(v)


def metrics_row(metrics: Mapping[str, Any], columns: Sequence[tuple[str, str, str]] = METRIC_COLUMNS) -> list[str]:
    """One table row of formatted metric values."""
    return [format_value(metrics.get(k)) for k, _, _ in columns]


def metrics_table(
    rows: Iterable[tuple[str, Mapping[str, Any]]],
    columns: Sequence[tuple[str, str, str]] = METRIC_COLUMNS,
) -> str:
    """A fixed-width table with one column per (label, metrics) pair and one line per
    metric (name and unit on the left); pairs of per-joint values as 'j1/j2'."""
    rows = list(rows)
    head = ["metric"] + [label for label, _ in rows]
    body = []
    for key, _, unit in columns:
        name = key + (f" ({unit})" if unit else "")
        body.append([name] + [format_value(m.get(key)) for _, m in rows])
    widths = [max(len(r[i]) for r in [head] + body) for i in range(len(head))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(head, widths)).rstrip()]
    lines.append("  ".join("-" * w for w in widths))
    for r in body:
        lines.append("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    return "\n".join(lines)
