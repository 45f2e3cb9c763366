"""Dynamics: pyfuzzy's TwoLinkArm.from_physical against Pinocchio on the same arm.

Per call: one state at a time, (2,) numpy arrays in and out, as a Python user calls
them (pin.aba, pin.crba, pin.computeCoriolisMatrix, pin.computeGeneralizedGravity).
Batched: N states at once through pyfuzzy's batch API (leading dimension); Pinocchio has
none from Python for one model, so its "batch" is a Python loop over the states.
"""

import numpy as np

from arm_pinocchio import COM, GRAVITY, INERTIAS, LENGTHS, MASSES, PinocchioArm, batched
from timing import Case

PER_CALL_STATES = 1000
BATCH_STATES = 100_000


def random_states(rng, n):
    q = rng.uniform(-np.pi, np.pi, (n, 2))
    v = rng.uniform(-3.0, 3.0, (n, 2))
    tau = rng.uniform(-20.0, 20.0, (n, 2))
    return q, v, tau


def build(pyfuzzy):
    arm = pyfuzzy.TwoLinkArm.from_physical(masses=MASSES, lengths=LENGTHS, com=COM,
                                           inertias=INERTIAS, gravity=GRAVITY)
    return arm, PinocchioArm()


def agreement(arm, pin_arm, rng, n=20_000):
    """Max abs differences of qddot, M, C, C qdot and G over n random states."""
    q, v, tau = random_states(rng, n)
    ours = {
        "qddot": np.asarray(arm.forward_dynamics(q, v, tau)),
        "M": np.asarray(arm.mass_matrix(q)),
        "C": np.asarray(arm.coriolis_matrix(q, v)),
        "G": np.asarray(arm.gravity(q)),
    }
    theirs = {
        "qddot": batched(pin_arm.forward_dynamics, q, v, tau),
        "M": batched(pin_arm.mass_matrix, q),
        "C": batched(pin_arm.coriolis_matrix, q, v),
        "G": batched(pin_arm.gravity, q),
    }
    rows = [(k, float(np.max(np.abs(ours[k] - theirs[k]))),
             float(np.max(np.abs(theirs[k])))) for k in ours]
    cv = np.einsum("nij,nj->ni", ours["C"], v) - np.einsum("nij,nj->ni", theirs["C"], v)
    rows.insert(3, ("C qdot", float(np.max(np.abs(cv))),
                    float(np.max(np.abs(np.einsum("nij,nj->ni", theirs["C"], v))))))
    return rows, n


def _loop(fn, states):
    def run():
        for s in states:
            fn(*s)
    return run


def per_call_groups(arm, pin_arm, rng):
    q, v, tau = random_states(rng, PER_CALL_STATES)
    qs = [np.ascontiguousarray(x) for x in q]
    vs = [np.ascontiguousarray(x) for x in v]
    ts = [np.ascontiguousarray(x) for x in tau]
    n = PER_CALL_STATES
    spec = [
        ("forward dynamics", arm.forward_dynamics, pin_arm.forward_dynamics, "pin.aba",
         list(zip(qs, vs, ts))),
        ("mass matrix", arm.mass_matrix, pin_arm.mass_matrix, "pin.crba", [(x,) for x in qs]),
        ("Coriolis matrix", arm.coriolis_matrix, pin_arm.coriolis_matrix,
         "pin.computeCoriolisMatrix", list(zip(qs, vs))),
        ("gravity", arm.gravity, pin_arm.gravity, "pin.computeGeneralizedGravity",
         [(x,) for x in qs]),
    ]
    return [
        (title, [Case("pyfuzzy", _loop(ours, states), scale=1.0 / n, per_fn=n),
                 Case("Pinocchio", _loop(theirs, states), scale=1.0 / n, per_fn=n,
                      note=pin_name)])
        for title, ours, theirs, pin_name, states in spec
    ]


def batch_groups(arm, pin_arm, rng):
    q, v, tau = random_states(rng, BATCH_STATES)
    loop = "Python loop over the states"
    spec = [
        ("forward dynamics", lambda: arm.forward_dynamics(q, v, tau),
         lambda: batched(pin_arm.forward_dynamics, q, v, tau), "pin.aba"),
        ("mass matrix", lambda: arm.mass_matrix(q),
         lambda: batched(pin_arm.mass_matrix, q), "pin.crba"),
        ("Coriolis matrix", lambda: arm.coriolis_matrix(q, v),
         lambda: batched(pin_arm.coriolis_matrix, q, v), "pin.computeCoriolisMatrix"),
        ("gravity", lambda: arm.gravity(q),
         lambda: batched(pin_arm.gravity, q), "pin.computeGeneralizedGravity"),
    ]
    return [
        (title, [Case("pyfuzzy", ours, unit="batches", note="batch API"),
                 Case("Pinocchio", theirs, rounds=3, unit="batches", note=f"{pin_name}, {loop}")])
        for title, ours, theirs, pin_name in spec
    ]
