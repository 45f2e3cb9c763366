"""Stress: simulate_batch with 10,000 random scenes (1 s each, recording off, half the
obstacles moving) completes, keeps input order, uses bounded memory (peak RSS growth
measured with resource.getrusage), and gives bit-identical results across runs and
thread counts (threads=1 vs 2). The full-size measurement is benchmarks/stress.py.
"""

import resource

import pytest

import pyfuzzy as pf

COUNT = 10_000


def fingerprint(results):
    return [
        (r.final_q.tobytes(), r.final_qdot.tobytes(), repr(sorted(r.metrics.items())))
        for r in results
    ]


def peak_rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


@pytest.fixture(scope="module")
def scenes():
    sim = {"duration": 1.0, "record": False}
    return [pf.random_scene(s, moving_probability=0.5, max_speed=1.0, sim=sim)
            for s in range(COUNT)]


def test_batch_of_10000_random_scenes(scenes):
    before = peak_rss_mb()
    two = pf.simulate_batch(scenes, threads=2, progress=False)
    grown = peak_rss_mb() - before
    assert len(two) == COUNT
    # Input order: each result carries its scenario, and a few agree with simulate().
    assert [r.scenario.name for r in two] == [f"random_{s}" for s in range(COUNT)]
    for i in (0, 4321, COUNT - 1):
        assert fingerprint([pf.simulate(scenes[i])]) == fingerprint([two[i]])
    # Recording off: no trajectory rows are kept; the whole batch adds well under
    # 200 MB of peak RSS (measured: see README "Guarantees and limits").
    assert all(len(r) == 0 for r in two)
    assert grown < 200, f"peak RSS grew by {grown:.0f} MB"
    one = pf.simulate_batch(scenes, threads=1, progress=False)
    assert fingerprint(one) == fingerprint(two), "threads=1 and threads=2 differ"
    again = pf.simulate_batch(scenes[:2000], threads=2, progress=False)
    assert fingerprint(again) == fingerprint(two[:2000]), "two runs differ"
