"""Stress measurement of simulate_batch: N random scenes (arm_dyn's scene_gen, half of
the obstacles moving at up to 1 m/s), recording off, run on 1 thread and on all CPUs.
Reports wall time, scenes per second, peak RSS (resource.getrusage, whole process) and
checks input order and bit-identical results across runs and thread counts.

    .venv/bin/python benchmarks/stress.py              # 10,000 scenes of 10 s
    .venv/bin/python benchmarks/stress.py --count 1000 --duration 2
"""

import argparse
import os
import resource
import time

import pyfuzzy as pf


def fingerprint(results):
    return [
        (r.final_q.tobytes(), r.final_qdot.tobytes(), repr(sorted(r.metrics.items())))
        for r in results
    ]


def peak_rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--count", type=int, default=10_000)
    p.add_argument("--duration", type=float, default=10.0)
    p.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    a = p.parse_args()
    sim = {"duration": a.duration, "record": False}
    scenes = [pf.random_scene(s, moving_probability=0.5, max_speed=1.0, sim=sim)
              for s in range(a.count)]
    print(f"{a.count} scenes of {a.duration} s, recording off; peak RSS after building "
          f"them {peak_rss_mb():.0f} MB")
    runs = {}
    for threads in (a.threads, 1, a.threads):
        t0 = time.perf_counter()
        res = pf.simulate_batch(scenes, threads=threads, progress=False)
        dt = time.perf_counter() - t0
        assert [r.scenario.name for r in res] == [f"random_{s}" for s in range(a.count)]
        fp = fingerprint(res)
        key = threads
        if key in runs:
            assert runs[key] == fp, "results differ between two runs"
        runs[key] = fp
        ticks = sum(r.metrics["ticks"] for r in res)
        print(f"threads={threads}: {dt:.1f} s, {a.count / dt:.0f} scenes/s, "
              f"{ticks / dt / 1e6:.2f} M ticks/s, peak RSS {peak_rss_mb():.0f} MB")
        del res
    assert runs[1] == runs[a.threads], "results differ between thread counts"
    outcomes = {}
    for r in pf.simulate_batch(scenes[:2000], threads=a.threads, progress=False):
        outcomes[r.metrics["stop_reason"]] = outcomes.get(r.metrics["stop_reason"], 0) + 1
    print("bit-identical across runs and thread counts; input order kept;",
          "stop reasons of the first 2000:", outcomes)


if __name__ == "__main__":
    main()
