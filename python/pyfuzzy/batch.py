"""``pyfuzzy.simulate_batch``: many scenarios, on this machine's Rust threads or on a Dask
cluster (:mod:`pyfuzzy.dask`), with the package's progress rule (:mod:`pyfuzzy.progress`)."""

from __future__ import annotations

from typing import Any, Iterable, Mapping

from . import _native
from ._errors import input_error, type_error
from .progress import Progress, ProgressArg, check_progress

__all__ = ["simulate_batch"]


def _scenes(scenarios: Iterable[_native.Scenario | Mapping[str, Any]]) -> list[_native.Scenario]:
    """The scenarios as Scenario objects: a dict in the file layout (objects allowed, as
    ``Scenario.from_dict`` reads it) becomes one, its errors naming ``scenarios[i]``."""
    try:
        items = list(scenarios)
    except TypeError:
        raise type_error("scenarios", "`scenarios` must be an iterable of Scenario, got "
                         f"{type(scenarios).__name__}") from None
    out = []
    for i, s in enumerate(items):
        if isinstance(s, Mapping):
            s = _native.Scenario.from_dict(dict(s), source=f"scenarios[{i}]")
        elif not isinstance(s, _native.Scenario):
            raise type_error(f"scenarios[{i}]", f"`scenarios[{i}]` must be a Scenario or a dict, "
                             f"got {type(s).__name__}")
        out.append(s)
    return out


def simulate_batch(
    scenarios: Iterable[_native.Scenario | Mapping[str, Any]],
    threads: int | None = None,
    progress: ProgressArg = None,
    *,
    client: Any = None,
    chunk_size: int | None = None,
) -> list[_native.SimResult]:
    """Runs every scenario (a Scenario, or a dict that ``Scenario.from_dict`` reads) and
    returns the results in input order.

    ``client=None`` (the default): on this machine, ``threads`` Rust worker threads
    (default: the number of CPUs) with the GIL released, as ``pyfuzzy._native.simulate_batch``.

    ``client``: a ``dask.distributed.Client`` or a scheduler address (``"tcp://host:8786"``;
    a client is then opened and closed for this call). The scenes travel to the workers
    pickled, in chunks of ``chunk_size`` scenes (default: about four chunks per worker
    thread, at most 256 scenes each); each chunk runs as one Rust batch on its worker
    with ``threads`` threads (default: the worker machine's CPUs divided by the worker's
    Dask threads). The results are the same, bit for bit, as on this machine, in input
    order. Needs ``pip install pyfuzzy[dask]`` here and pyfuzzy on every worker.

    ``progress`` follows :mod:`pyfuzzy.progress`: None draws a bar only when stderr is a
    terminal (tqdm's when installed), True always, False never; a callable is called as
    ``progress(done, total)`` in this thread (on a cluster it moves as chunks finish).
    Ctrl-C stops the runs in progress (on a cluster: cancels the chunks) and raises
    ``KeyboardInterrupt``; the first failing scenario raises its ``ScenarioError``.

    A :class:`pyfuzzy.Study` (from :func:`pyfuzzy.grid`) gives a :class:`pyfuzzy.StudyResults`
    (a list that also keeps each scene's parameters, for :func:`pyfuzzy.to_dataframe`).
    """
    progress = check_progress(progress)
    scenes = _scenes(scenarios)
    with Progress(progress, len(scenes), desc="simulate") as bar:
        if client is None:
            if chunk_size is not None:
                raise input_error("chunk_size", chunk_size,
                                  "`chunk_size` applies only with `client=` (a Dask cluster)")
            results = _native.simulate_batch(scenes, threads=threads, progress=bar.callback())
        else:
            from .dask import simulate_on_dask

            results = simulate_on_dask(scenes, client, threads=threads, chunk_size=chunk_size,
                                       progress=bar)
    from .study.grid import Study, StudyResults

    if isinstance(scenarios, Study):
        return StudyResults(results, scenarios.params)
    return results
