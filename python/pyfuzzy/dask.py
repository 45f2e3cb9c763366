"""``simulate_batch(..., client=)``: a batch on a Dask cluster.

The scenes are cut into chunks; each chunk is one Dask task that runs the Rust batch
(``pyfuzzy._native.simulate_batch``) on its worker with that machine's threads, and the
results come back pickled (``Scenario`` and ``SimResult`` pickle by value, bit for bit).
This module needs ``dask.distributed`` (``pip install pyfuzzy[dask]``) on the client and
the same pyfuzzy version on every worker.

Pointing it at a cluster::

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")      # or pass the address string itself
    results = pf.simulate_batch(scenes, client=client)

Worker threads: a Dask worker runs up to ``nthreads`` tasks at once; each chunk then
uses ``cpu_count // nthreads`` Rust threads (at least one), so a worker started with
``--nthreads 1`` gives all its cores to one chunk at a time, and one with ``--nthreads
N`` (the default) runs N single-threaded chunks. ``threads=`` overrides that per chunk.
"""

from __future__ import annotations

import math
import os
import uuid
from typing import Any, Sequence

from . import _native
from ._errors import input_error, type_error
from .progress import Progress

__all__ = ["simulate_on_dask", "run_chunk", "default_chunk_size", "MAX_CHUNK"]

#: Largest default chunk (scenes per task): small enough that progress moves and a lost
#: worker costs little, large enough that the per-task overhead (milliseconds) vanishes.
MAX_CHUNK = 256


def _distributed() -> Any:
    try:
        import distributed
    except ImportError as e:
        raise ImportError(f"simulate_batch(client=...) needs dask.distributed ({e}); "
                          "install pyfuzzy[dask]") from None
    return distributed


def _cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not Linux
        return os.cpu_count() or 1


def run_chunk(scenes: Sequence[_native.Scenario], threads: int | None) -> list[_native.SimResult]:
    """The task run on a worker: one Rust batch over ``scenes`` (in order), no progress
    drawn. ``threads=None``: the worker machine's CPUs divided by the worker's Dask
    threads (at least 1)."""
    if threads is None:
        slots = 1
        try:
            from distributed import get_worker

            slots = max(1, int(get_worker().state.nthreads))
        except (ImportError, ValueError, AttributeError):  # not inside a Dask worker
            pass
        threads = max(1, _cpus() // slots)
    return _native.simulate_batch(list(scenes), threads=threads, progress=False)


def default_chunk_size(scenes: int, worker_threads: int) -> int:
    """About four chunks per worker thread (load balance), at most :data:`MAX_CHUNK`
    scenes each, at least one."""
    return max(1, min(MAX_CHUNK, math.ceil(scenes / max(1, 4 * worker_threads))))


def simulate_on_dask(
    scenes: list[_native.Scenario],
    client: Any,
    *,
    threads: int | None,
    chunk_size: int | None,
    progress: Progress,
) -> list[_native.SimResult]:
    """Runs ``scenes`` on the cluster of ``client`` (a ``distributed.Client`` or a
    scheduler address) and returns the results in input order (module docs)."""
    distributed = _distributed()
    own = isinstance(client, str)
    if own:
        client = distributed.Client(client)
    elif not isinstance(client, distributed.Client):
        raise type_error("client", "`client` must be None, a dask.distributed.Client or a scheduler "
                         f"address (str), got {type(client).__name__}")
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise input_error("threads", threads, f"`threads` must be an integer >= 1, got {threads!r}")
    futures: list[Any] = []
    try:
        if chunk_size is None:
            worker_threads = sum(client.nthreads().values())
            chunk_size = default_chunk_size(len(scenes), worker_threads)
        elif isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
            raise input_error("chunk_size", chunk_size, f"`chunk_size` must be an integer >= 1, got {chunk_size!r}")
        starts = list(range(0, len(scenes), chunk_size))
        batch = uuid.uuid4().hex[:12]
        futures = [
            client.submit(run_chunk, scenes[a:a + chunk_size], threads,
                          key=f"pyfuzzy-batch-{batch}-{i}", pure=False)
            for i, a in enumerate(starts)
        ]
        where = {f.key: i for i, f in enumerate(futures)}
        chunks: list[list[_native.SimResult] | None] = [None] * len(futures)
        done = 0
        for fut in distributed.as_completed(futures):
            i = where[fut.key]
            chunks[i] = fut.result()  # a worker's exception (ScenarioError...) is raised here
            done += len(scenes[starts[i]:starts[i] + chunk_size])
            progress.update(done)
        out: list[_native.SimResult] = []
        for c in chunks:
            assert c is not None
            out.extend(c)
        return out
    except BaseException:
        if futures:
            client.cancel(futures)
        raise
    finally:
        if own:
            client.close()
