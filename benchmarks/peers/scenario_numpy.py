"""Reads a pyfuzzy scenario TOML (e.g. scenarios/paper_case2.toml) into the numpy loop's
``NumpyScenario``, so both simulations start from the same file.

Only what the numpy loop implements is accepted: the paper arm (or physical
parameters), the fuzzy controller, disks and boxes, static or constant-velocity
motion, RK4 with one substep, no torque shaping. Anything else raises ``ValueError``
naming the key, rather than silently simulating something different.
"""

import math
import tomllib

import numpy as np

from sim_numpy import NumpyScenario, Obstacle, PAPER_COEFFS


def _get(table, *names, default=None):
    for n in names:
        if n in table:
            return table[n]
    return default


def _pair(x):
    if isinstance(x, (int, float)):
        return (float(x), float(x))
    return (float(x[0]), float(x[1]))


def _obstacle(i, ob):
    kind = _get(ob, "kind", "shape", "type")
    center = np.array(_get(ob, "center", "position"), dtype=np.float64)
    motion = _get(ob, "motion", default="static")
    velocity = np.zeros(2)
    if isinstance(motion, dict):
        mkind = _get(motion, "kind", "type")
        if mkind not in ("constant_velocity", "constant", "linear"):
            raise ValueError(f"obstacles[{i}].motion: {mkind!r} not supported by the numpy loop")
        velocity = np.array(motion["velocity"], dtype=np.float64)
    elif motion != "static":
        raise ValueError(f"obstacles[{i}].motion: {motion!r} not supported by the numpy loop")
    if "velocity" in ob:
        velocity = np.array(ob["velocity"], dtype=np.float64)
    if kind in ("disk", "circle"):
        return Obstacle("disk", center, radius=float(ob["radius"]), velocity=velocity)
    if kind in ("box", "rectangle"):
        half = _get(ob, "half_extents", "half_sizes", "half_size")
        if half is None and "size" in ob:
            half = [0.5 * s for s in ob["size"]]
        return Obstacle("box", center, half=np.array(half, dtype=np.float64),
                        angle=float(_get(ob, "angle", default=0.0)), velocity=velocity)
    raise ValueError(f"obstacles[{i}].kind: {kind!r} not supported by the numpy loop")


def load_doc(path):
    """The scenario file as a dict (tomllib)."""
    with open(path, "rb") as f:
        return tomllib.load(f)


def from_toml(path):
    return from_doc(load_doc(path))


def from_doc(doc):
    """A ``NumpyScenario`` from a scenario dict (the TOML layout of arm_dyn's scenario.rs)."""
    limits = doc.get("limits", {})
    if limits:
        raise ValueError(f"limits.{next(iter(limits))}: not supported by the numpy loop")
    sim = _get(doc, "sim", "simulation", "simulator", default={})
    arm = _get(doc, "arm", default={})
    ctrl = _get(doc, "controller", default={})
    start = _get(doc, "start", "q0", default={"q": [1.0, 0.3]})
    goal = _get(doc, "goal", "q_d", default={"q": [-1.0, 0.3]})
    start_q = start["q"] if isinstance(start, dict) else start
    goal_q = goal["q"] if isinstance(goal, dict) else goal
    sc = NumpyScenario(
        start=np.array(start_q, dtype=np.float64),
        goal=np.array(goal_q, dtype=np.float64),
        obstacles=[_obstacle(i, ob) for i, ob in enumerate(_get(doc, "obstacles", default=[]))],
    )
    if isinstance(start, dict) and "qdot" in start:
        sc.start_velocity = np.array(start["qdot"], dtype=np.float64)
    duration = _get(sim, "duration", default=_get(doc, "duration"))
    if duration is not None:
        sc.duration = float(duration)
    rate = _get(sim, "control_rate", default=_get(doc, "control_rate"))
    if rate is not None:
        sc.dt = 1.0 / float(rate)
    if _get(sim, "substeps", default=1) != 1:
        raise ValueError("sim.substeps: only 1 is supported by the numpy loop")
    if _get(sim, "integrator", default="rk4") != "rk4":
        raise ValueError("sim.integrator: only rk4 is supported by the numpy loop")
    rng = _get(sim, "sensing_range", default=_get(doc, "sensing_range"))
    if rng is not None:
        sc.sensing_range = float(rng)
    # Arm: the paper preset unless physical parameters are given.
    preset = _get(arm, "preset", "kind", default="paper")
    if preset == "physical" or "masses" in arm:
        m1, m2 = _pair(arm["masses"])
        l1, l2 = _pair(arm["lengths"])
        lc1, lc2 = _pair(arm["com"])
        i1, i2 = _pair(arm["inertias"])
        r1, r2 = _pair(_get(arm, "rotor_inertias", default=[0.0, 0.0]))
        a3 = i2 + m2 * lc2 ** 2
        sc.coeffs = dict(a1=i1 + m1 * lc1 ** 2 + i2 + m2 * (l1 ** 2 + lc2 ** 2) + r1,
                         a2=m2 * l1 * lc2, a3=a3, a4=a3 + r2, b1=m1 * lc1 + m2 * l1, b2=m2 * lc2)
        sc.lengths = (l1, l2)
    elif preset != "paper":
        raise ValueError(f"arm: {preset!r} not supported by the numpy loop")
    else:
        sc.coeffs = dict(PAPER_COEFFS)
        if "lengths" in arm:
            sc.lengths = _pair(arm["lengths"])
        elif "l2" in arm:
            sc.lengths = (sc.lengths[0], float(arm["l2"]))
    if "radius" in arm or "capsule_radius" in arm:
        sc.capsule_radius = float(_get(arm, "radius", "capsule_radius"))
    if "friction" in arm:
        sc.friction = _pair(arm["friction"])
    if "gravity" in arm:
        sc.gravity = float(arm["gravity"])
    if "torque_limits" in arm:
        raise ValueError("arm.torque_limits: not supported by the numpy loop")
    # Controller: the fuzzy one, with the default gains (docs/design.md section 3) for what is not given.
    kind = _get(ctrl, "kind", default="fuzzy")
    if kind != "fuzzy":
        raise ValueError(f"controller.kind: {kind!r}: the numpy loop implements the fuzzy controller")
    for attr, names in (("e_range", ("E", "e_range")), ("torque_gain", ("K", "torque_gain")),
                        ("d_mid", ("Dm", "d_mid")), ("d_far", ("Df", "d_far")),
                        ("approach", ("d_a", "approach")), ("kd", ("K_D", "kd", "KD")),
                        ("kp_attract", ("kp", "K_pa", "kp_attract"))):
        v = _get(ctrl, *names)
        if v is not None:
            setattr(sc, attr, _pair(v))
    if not math.isfinite(sc.duration) or sc.duration <= 0:
        raise ValueError("duration must be finite and > 0")
    return sc
