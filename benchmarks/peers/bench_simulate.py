"""Whole simulation: pyfuzzy.simulate(Case 2) against the same loop in plain numpy.

Both run the same scenario dict: scenarios/paper_case2.toml read with tomllib, with a
fixed horizon of DURATION s (``sim.duration``) and the early stops on settling and on
stalling switched off (``stop_on_settle = stop_on_stall = false``), so both integrate
exactly the same number of 1 kHz ticks. pyfuzzy gets it through ``Scenario.from_dict``,
the numpy loop through ``scenario_numpy.from_doc``.
"""

import copy
import time

import numpy as np

from scenario_numpy import from_doc, load_doc
from sim_numpy import simulate_numpy
from timing import Case

DURATION = 20.0


def bench_doc(path):
    doc = copy.deepcopy(load_doc(path))
    sim = doc.setdefault("sim", {})
    sim["duration"] = DURATION
    sim["stop_on_settle"] = False
    sim["stop_on_stall"] = False
    return doc


def build(pyfuzzy, path):
    doc = bench_doc(path)
    scenario = pyfuzzy.Scenario.from_dict(doc, source=path)
    result = pyfuzzy.simulate(scenario)
    ticks = int(np.asarray(result.q).shape[0]) - 1
    sc = from_doc(doc)
    # Same number of control ticks as pyfuzzy ran (fewer than DURATION only if it stopped
    # on a collision).
    sc.duration = ticks * sc.dt
    return scenario, result, sc


def agreement(result, sc):
    t0 = time.perf_counter()
    ours = simulate_numpy(sc)
    numpy_seconds = time.perf_counter() - t0
    q_pf = np.asarray(result.q)
    n = min(q_pf.shape[0], ours["q"].shape[0])
    dq = np.abs(q_pf[:n] - ours["q"][:n]).max(axis=1)
    dv = np.abs(np.asarray(result.qdot)[:n] - ours["qdot"][:n]).max(axis=1)
    k = int(np.argmax(dq))

    def first_above(x):
        idx = np.nonzero(dq > x)[0]
        return None if idx.size == 0 else float(idx[0] * sc.dt)
    return {
        "ticks": n - 1,
        "max_dq": float(dq.max()),
        "at_t": k * sc.dt,
        "max_dqdot": float(dv.max()),
        "final_dq": float(dq[n - 1]),
        "first_above": {x: first_above(x) for x in (1e-12, 1e-9, 1e-6, 1e-3)},
        "final_q_pyfuzzy": q_pf[n - 1].tolist(),
        "final_q_numpy": ours["q"][n - 1].tolist(),
        "metrics": dict(result.metrics),
        "numpy_seconds": numpy_seconds,
    }


def cases(pyfuzzy, scenario, sc, agree):
    """The numpy loop takes seconds per run: its agreement run counts as its first sample
    and the rounds add two more."""
    numpy_case = Case("numpy", lambda: simulate_numpy(sc), rounds=2, number=1, warmup=False,
                      unit="runs", note="Python loop, numpy arrays, RK4 (the first of its runs "
                                        "is the agreement run)")
    numpy_case.samples.append(agree["numpy_seconds"])
    return [
        Case("pyfuzzy", lambda: pyfuzzy.simulate(scenario), unit="runs", note="pyfuzzy.simulate"),
        numpy_case,
    ]
