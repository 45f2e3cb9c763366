"""Scale-out check of ``simulate_batch(..., client=)``: N random scenes on a Dask
LocalCluster of W worker processes against the same batch on this machine's Rust
threads; reports both wall times and checks the results bit for bit (metrics, final
state, and the recorded trajectory of the first scenes) and their order.

    .venv/bin/python benchmarks/dask_batch.py                  # 1,000 scenes of 5 s, 2 workers
    .venv/bin/python benchmarks/dask_batch.py --count 200 --duration 2

Exits 1 if any result differs.
"""

import argparse
import logging
import os
import time

import numpy as np
from distributed import Client, LocalCluster

import pyfuzzy as pf

COLUMNS = ("t", "q", "qdot", "tau", "tau_command", "e", "observed_e", "d", "tip", "tip_speed",
           "tip_clearance", "clearances", "potential", "V", "final_q", "final_qdot")


def same(a: pf.SimResult, b: pf.SimResult) -> bool:
    """Bit for bit: every column's bytes (NaN included), the metrics, the scenario."""
    return (a.metrics == b.metrics and a.controller == b.controller and a.scenario == b.scenario
            and all(np.asarray(getattr(a, c)).tobytes() == np.asarray(getattr(b, c)).tobytes()
                    for c in COLUMNS))


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--count", type=int, default=1000)
    p.add_argument("--duration", type=float, default=5.0)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--recorded", type=int, default=50, help="scenes that also record a trajectory")
    a = p.parse_args()
    scenes = [pf.random_scene(s, moving_probability=0.5, max_speed=1.0,
                              sim={"duration": a.duration, "record": s < a.recorded})
              for s in range(a.count)]
    cpus = len(os.sched_getaffinity(0))
    print(f"{a.count} random scenes of {a.duration} s (the first {a.recorded} recorded), "
          f"{cpus} CPUs")
    t0 = time.perf_counter()
    local = pf.simulate_batch(scenes, progress=False)
    t_local = time.perf_counter() - t0
    print(f"local batch ({cpus} Rust threads):        {t_local:6.2f} s  "
          f"({a.count / t_local:6.0f} scenes/s)")
    t0 = time.perf_counter()
    with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        t_up = time.perf_counter() - t0
        t0 = time.perf_counter()
        remote = pf.simulate_batch(scenes, client=client, progress=False)
        t_dask = time.perf_counter() - t0
    print(f"cluster start ({a.workers} worker processes): {t_up:6.2f} s")
    print(f"Dask batch ({a.workers} workers x {cpus} threads):  {t_dask:6.2f} s  "
          f"({a.count / t_dask:6.0f} scenes/s, {t_dask / t_local:.2f} x the local time)")
    bad = [i for i, (x, y) in enumerate(zip(local, remote)) if not same(x, y)]
    ok = len(remote) == len(local) and not bad
    print(f"bit for bit: {'yes' if ok else 'NO'} ({len(remote)} results, {len(bad)} differ"
          f"{': ' + str(bad[:10]) if bad else ''}; {a.recorded} trajectories compared)")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
