"""Benchmarks of the Python API (run by ``make bench``; median of repeats, a table).

Goals (issue 5, 2 cores): ``paper_fis(...).evaluate`` on 1M float64 pairs <= 10 ms;
one scalar ``evaluate`` <= 0.3 us; one ``forward_dynamics`` <= 0.5 us; ``simulate`` of
Case 2 (20 s of simulated time at 1 kHz) <= 15 ms including the conversion to numpy.

Usage: python benchmarks/bench_python.py [--quick]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import timeit

import numpy as np

import pyfuzzy as pf


def median_per_call(stmt, number: int, repeat: int) -> float:
    """Median over `repeat` runs of the time per call (s)."""
    times = timeit.repeat(stmt, number=number, repeat=repeat)
    return statistics.median(t / number for t in times)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats")
    args = ap.parse_args(argv)
    rep = 3 if args.quick else 9

    fis = pf.paper_fis(1.5, 0.05, 0.15)
    rng = np.random.default_rng(0)
    n = 1_000_000
    e = rng.uniform(-2.0, 2.0, n)
    d = rng.uniform(-0.4, 0.4, n)
    e_strided = rng.uniform(-2.0, 2.0, 2 * n)[::2]
    arm = pf.TwoLinkArm.paper()
    q = np.array([1.0, 0.3])
    qd = np.array([0.1, -0.2])
    tau = np.array([5.0, 1.0])
    qs = rng.normal(size=(100_000, 2))
    case2 = pf.with_changes(
        pf.paper_scenario("2"),
        sim={"duration": 20.0, "stop_on_settle": False, "stop_on_stall": False},
    )
    ctrl = pf.FuzzyController(arm)
    obstacles = case2.obstacles
    goal = case2.goal

    rows = []

    def add(name, seconds, goal_s=None, unit="us"):
        scale = {"us": 1e6, "ms": 1e3}[unit]
        ok = "" if goal_s is None else ("ok" if seconds <= goal_s else "MISSED")
        g = "" if goal_s is None else f"{goal_s * scale:.3g}"
        rows.append((name, f"{seconds * scale:.3f}", unit, g, ok))

    add("PaperFis.evaluate, 1M pairs (contiguous)", median_per_call(lambda: fis.evaluate(e, d), 1, rep), 10e-3, "ms")
    add("PaperFis.evaluate, 1M pairs (strided e)", median_per_call(lambda: fis.evaluate(e_strided, d), 1, rep), None, "ms")
    add("PaperFis.evaluate, 1M e vs scalar d", median_per_call(lambda: fis.evaluate(e, 0.05), 1, rep), None, "ms")
    add("PaperFis.evaluate_full, 1M pairs", median_per_call(lambda: fis.evaluate_full(e, d), 1, rep), None, "ms")
    add("PaperFis.evaluate, one scalar pair", median_per_call(lambda: fis.evaluate(0.3, -0.02), 100_000, rep), 0.3e-6)
    add("TwoLinkArm.forward_dynamics, one (2,) state", median_per_call(lambda: arm.forward_dynamics(q, qd, tau), 100_000, rep), 0.5e-6)
    add("TwoLinkArm.forward_dynamics, tuples", median_per_call(lambda: arm.forward_dynamics((1.0, 0.3), (0.1, -0.2), (5.0, 1.0)), 100_000, rep))
    add("TwoLinkArm.mass_matrix, batch of 100k", median_per_call(lambda: arm.mass_matrix(qs), 1, rep), None, "ms")
    add("FuzzyController.torque, 3 obstacles", median_per_call(lambda: ctrl.torque(q, qd, goal, 1.0, obstacles), 20_000, rep))
    add("simulate(Case 2, 20 s at 1 kHz) + numpy", median_per_call(lambda: pf.simulate(case2), 1, rep), 15e-3, "ms")
    batch = [case2] * 8
    add("simulate_batch(8 x Case 2), per run", median_per_call(lambda: pf.simulate_batch(batch, progress=False), 1, max(3, rep // 3)) / 8, None, "ms")

    widths = [max(len(r[i]) for r in rows + [("benchmark", "median", "unit", "goal", "")]) for i in range(5)]
    head = ("benchmark", "median", "unit", "goal", "")
    print("  ".join(h.ljust(w) for h, w in zip(head, widths)))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)))
    missed = [r[0] for r in rows if r[4] == "MISSED"]
    if missed:
        print(f"\n{len(missed)} goal(s) missed: {', '.join(missed)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
