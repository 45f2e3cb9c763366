"""simulate_batch(..., client=) on a Dask LocalCluster of 2 worker processes started
here: the same results, bit for bit and in input order, as the local Rust batch."""

import logging

import numpy as np
import pytest

import pyfuzzy as pf

distributed = pytest.importorskip("distributed")  # installed in the dev venv: CI runs this

COLUMNS = ("t", "q", "qdot", "tau", "e", "observed_e", "d", "tip", "tip_clearance",
           "clearances", "V", "final_q", "final_qdot")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=logging.ERROR) as c:
        yield c


@pytest.fixture(scope="module")
def client(cluster):
    with distributed.Client(cluster) as c:
        yield c


def _scenes(n, record=True):
    return [pf.random_scene(s, moving_probability=0.5, max_speed=1.0,
                            sim={"duration": 1.0, "record": record}) for s in range(n)]


def test_a_cluster_run_is_the_local_batch_bit_for_bit_in_input_order(client):
    scenes = _scenes(40)
    local = pf.simulate_batch(scenes, threads=2, progress=False)
    seen = []
    with distributed.get_task_stream(client) as tasks:
        remote = pf.simulate_batch(scenes, client=client, chunk_size=6,
                                   progress=lambda d, n: seen.append((d, n)))
    assert len(remote) == len(scenes)
    for s, a, b in zip(scenes, local, remote):
        assert b.scenario == s and b.scenario.name == s.name  # input order
        assert b.metrics == a.metrics and b.controller == a.controller
        for c in COLUMNS:
            assert np.asarray(getattr(b, c)).tobytes() == np.asarray(getattr(a, c)).tobytes(), c
    # 7 chunks (6 scenes, the last 4), spread over both workers; progress by chunks.
    workers = {t["worker"] for t in tasks.data if str(t["key"]).startswith("pyfuzzy-batch-")}
    assert len(workers) == 2
    assert seen[-1] == (40, 40) and all(x[0] < y[0] for x, y in zip(seen, seen[1:]))
    # Each step is a finished chunk: 6 scenes, or the last chunk's 4 (in any order).
    assert all(d % 6 in (0, 4) for d, _ in seen)


def test_a_scheduler_address_and_the_default_chunks(cluster):
    scenes = _scenes(9, record=False)
    local = pf.simulate_batch(scenes, progress=False)
    remote = pf.simulate_batch(scenes, client=cluster.scheduler_address, progress=False)
    assert [r.metrics for r in remote] == [r.metrics for r in local]


def test_a_failing_scene_raises_its_error_from_the_worker(client):
    good = _scenes(3, record=False)
    bad = pf.random_scene(1, controller="harmonic", sim={"duration": 0.5})  # eps 0.4 cannot fit
    with pytest.raises(pf.ScenarioError) as info:
        pf.simulate_batch([good[0], bad, good[2]], client=client, chunk_size=1, progress=False)
    assert "eps" in str(info.value)


def test_bad_arguments_are_named(client):
    scenes = _scenes(2, record=False)
    with pytest.raises(pf.InputTypeError) as info:
        pf.simulate_batch(scenes, client=42)
    assert info.value.param == "client"
    with pytest.raises(pf.InputError) as info:
        pf.simulate_batch(scenes, client=client, chunk_size=0)
    assert info.value.param == "chunk_size"
    with pytest.raises(pf.InputError) as info:
        pf.simulate_batch(scenes, chunk_size=4)  # no cluster
    assert info.value.param == "chunk_size"
