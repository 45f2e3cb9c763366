"""Fitting speed: 30 consequents of one joint from N samples (default 10^6).

    .venv/bin/python benchmarks/fit_bench.py [--n 1000000] [--repeat 5]

Prints the median wall time of each stage (firing strengths, normal equations, solve) and
of the whole fit (pyfuzzy.fit.fit_samples), free, tied and bounded, and checks that the
samples' own table came back.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import pyfuzzy as pf
from pyfuzzy.fit import NormalEquations, Partition, firing_strengths, fit_samples
from pyfuzzy.fit.solve import solve


def median_time(f, repeat: int) -> float:  # type: ignore[no-untyped-def]
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    E, Dm, Df = 1.5, 0.05, 0.15
    rng = np.random.default_rng(1)
    e = rng.uniform(-2 * E, 2 * E, a.n)
    d = rng.uniform(-2 * Df, 2 * Df, a.n)
    d[::50] = np.inf
    table = rng.uniform(-0.5, 0.5, (5, 6))
    fis = pf.PaperFis(E, Dm, Df, table=table)
    s = np.isfinite(d)
    y = np.empty(a.n)
    y[s] = fis.evaluate(e[s], d[s])
    y[~s] = fis.evaluate_unsensed(e[~s])
    p = Partition(E, Dm, Df)
    cells, w = firing_strengths(e, d, p)
    ne = NormalEquations.from_samples(cells, w, y)
    rows = [
        ("firing strengths", lambda: firing_strengths(e, d, p)),
        ("normal equations", lambda: NormalEquations.from_samples(cells, w, y)),
        ("solve (30 free)", lambda: solve(ne)),
        ("fit_samples, free", lambda: fit_samples(e, d, y, E, Dm, Df)),
        ("fit_samples, antisymmetric", lambda: fit_samples(e, d, y, E, Dm, Df, antisymmetric=True)),
        ("fit_samples, bounds [-0.3, 0.3]", lambda: fit_samples(e, d, y, E, Dm, Df, bounds=(-0.3, 0.3))),
    ]
    print(f"n = {a.n} samples, median of {a.repeat}")
    for name, f in rows:
        print(f"  {name:34s} {median_time(f, a.repeat) * 1e3:8.1f} ms")
    got, _, _ = fit_samples(e, d, y, E, Dm, Df)
    print(f"  max |fitted - true| = {np.abs(got - table).max():.2e}")


if __name__ == "__main__":
    main()
