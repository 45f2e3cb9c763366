"""Whole simulation: pyfuzzy.simulate(Case 2) against the same loop in plain numpy."""

import numpy as np

from scenario_numpy import from_toml
from sim_numpy import simulate_numpy
from timing import Case


def build(pyfuzzy, path):
    scenario = pyfuzzy.load_scenario(path)
    result = pyfuzzy.simulate(scenario)
    ticks = int(np.asarray(result.q).shape[0]) - 1
    sc = from_toml(path)
    # Same number of control ticks as pyfuzzy ran (it may stop early on settling).
    sc.duration = ticks * sc.dt
    return scenario, result, sc


def agreement(result, sc):
    ours = simulate_numpy(sc)
    q_pf = np.asarray(result.q)
    n = min(q_pf.shape[0], ours["q"].shape[0])
    dq = np.abs(q_pf[:n] - ours["q"][:n])
    qd_pf = np.asarray(result.qdot)
    dv = np.abs(qd_pf[:n] - ours["qdot"][:n])
    k = int(np.argmax(dq.max(axis=1)))
    first = np.nonzero(dq.max(axis=1) > 1e-9)[0]
    return {
        "ticks": n - 1,
        "max_dq": float(dq.max()),
        "at_t": k * sc.dt,
        "max_dqdot": float(dv.max()),
        "final_dq": float(dq[n - 1].max()),
        "first_above_1e-9": None if first.size == 0 else float(first[0] * sc.dt),
        "final_q_pyfuzzy": q_pf[n - 1].tolist(),
        "final_q_numpy": ours["q"][n - 1].tolist(),
    }


def cases(pyfuzzy, scenario, sc):
    return [
        Case("pyfuzzy", lambda: pyfuzzy.simulate(scenario), unit="runs", note="pyfuzzy.simulate"),
        Case("numpy", lambda: simulate_numpy(sc), rounds=3, number=1, warmup=False, unit="runs",
             note="Python loop, numpy arrays, RK4"),
    ]
