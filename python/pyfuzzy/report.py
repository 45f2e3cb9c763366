"""Plain-text tables of metrics (for the CLI and the sweeps) and the words figures and
tables use for metrics, controllers and stop reasons."""

from __future__ import annotations

from typing import Any, Iterable, Mapping, Sequence

__all__ = [
    "METRIC_COLUMNS",
    "METRIC_WORDS",
    "CONTROLLER_WORDS",
    "format_value",
    "metrics_table",
    "metrics_row",
    "metric_label",
    "controller_label",
    "stop_label",
]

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

#: Metric key -> (words, unit) for axis labels and captions (crates/arm_dyn/src/sim/metrics.rs
#: defines each: e.g. ``min_clearance`` is over every plant substep, 0 at contact).
METRIC_WORDS: dict[str, tuple[str, str]] = {
    "success": ("reached the goal without collision", ""),
    "collided": ("collided with an obstacle", ""),
    "self_collided": ("self-collision", ""),
    "time_to_goal": ("time to goal", "s"),
    "stalled_at": ("stall detected at", "s"),
    "final_time": ("simulated time", "s"),
    "final_error": ("final joint error", "rad"),
    "min_clearance": ("minimum link clearance", "m"),
    "min_tip_clearance": ("minimum end-effector clearance", "m"),
    "max_penetration": ("deepest penetration", "m"),
    "collision_count": ("number of collisions", ""),
    "self_collision_count": ("number of self-collisions", ""),
    "joint_path_length": ("joint-space path length", "rad"),
    "tip_path_length": ("end-effector path length", "m"),
    "peak_torque": ("peak torque", "N m"),
    "rms_torque": ("RMS torque", "N m"),
    "max_torque_step": ("largest torque step in one tick", "N m"),
    "time_near": ("time near obstacles", "s"),
    "time_far": ("time far from obstacles", "s"),
    "peak_speed_near": ("peak joint speed near obstacles", "rad/s"),
    "peak_speed_far": ("peak joint speed far from obstacles", "rad/s"),
    "peak_tip_speed_near": ("peak end-effector speed near obstacles", "m/s"),
    "peak_tip_speed_far": ("peak end-effector speed far from obstacles", "m/s"),
    "tip_speed_near": ("mean end-effector speed near obstacles", "m/s"),
    "tip_speed_far": ("mean end-effector speed far from obstacles", "m/s"),
    "approach_rate_near": ("approach rate to the goal near obstacles", "rad/s"),
    "approach_rate_far": ("approach rate to the goal far from obstacles", "rad/s"),
    "max_lyapunov_rise": ("largest rise of the Lyapunov function", "J"),
    "ticks": ("control ticks", ""),
}

#: Controller kind (``SimResult.controller``, ``[controller] kind``) -> words (paper equation).
CONTROLLER_WORDS: dict[str, str] = {
    "fuzzy": "fuzzy reactive, eq. (17)",
    "pd_gravity": "PD plus gravity, eq. (14)",
    "khatib": "Khatib potential field",
    "harmonic": "harmonic potential, eq. (16)",
}


def _words(identifier: str) -> str:
    return identifier.replace("_", " ")


def metric_label(key: str, unit: bool = True) -> str:
    """A metric in words with its unit: ``'minimum link clearance (m)'``. Unknown keys read
    as their words (``'a_b'`` -> ``'a b'``)."""
    words, u = METRIC_WORDS.get(key, (_words(key), ""))
    return f"{words} ({u})" if unit and u else words


def controller_label(kind: str) -> str:
    """A controller kind in words: ``'pd_gravity'`` -> ``'PD plus gravity, eq. (14)'``."""
    return CONTROLLER_WORDS.get(kind, _words(kind))


def stop_label(reason: str) -> str:
    """A stop reason in words: ``'goal_reached'`` -> ``'goal reached'``."""
    return _words(reason)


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
