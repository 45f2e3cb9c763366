"""``pyfuzzy.simulate_batch``: many scenarios on this machine's Rust threads, with the
package's progress rule (:mod:`pyfuzzy.progress`)."""

from __future__ import annotations

from typing import Any, Iterable

from . import _native
from ._errors import type_error
from .progress import Progress, ProgressArg, check_progress

__all__ = ["simulate_batch"]


def _scenes(
    scenarios: Iterable[_native.Scenario | dict[str, Any]],
) -> list[_native.Scenario | dict[str, Any]]:
    try:
        items = list(scenarios)
    except TypeError:
        raise type_error("scenarios", "`scenarios` must be an iterable of Scenario, got "
                         f"{type(scenarios).__name__}") from None
    for i, s in enumerate(items):
        # A dict is what Scenario(...) takes (objects allowed): the native batch reads it.
        if not isinstance(s, (_native.Scenario, dict)):
            raise type_error(
                f"scenarios[{i}]",
                f"`scenarios[{i}]` must be a Scenario or a dict of its keys, got {type(s).__name__}",
            )
    return items


def simulate_batch(
    scenarios: Iterable[_native.Scenario | dict[str, Any]],
    threads: int | None = None,
    progress: ProgressArg = None,
) -> list[_native.SimResult]:
    """Runs every scenario and returns the results in input order.

    On this machine, ``threads`` Rust worker threads (default: the number of CPUs) with
    the GIL released, as ``pyfuzzy._native.simulate_batch``.

    ``progress`` follows :mod:`pyfuzzy.progress`: None draws a bar only when stderr is a
    terminal (tqdm's when installed), True always, False never; a callable is called as
    ``progress(done, total)`` in this thread.
    Ctrl-C stops the runs in progress and raises
    ``KeyboardInterrupt``; the first failing scenario raises its ``ScenarioError``.

    A :class:`pyfuzzy.Study` (from :func:`pyfuzzy.grid`) gives a :class:`pyfuzzy.StudyResults`
    (a list that also keeps each scene's parameters, for :func:`pyfuzzy.to_dataframe`).
    """
    progress = check_progress(progress)
    scenes = _scenes(scenarios)
    with Progress(progress, len(scenes), desc="simulate") as bar:
        results = _native.simulate_batch(scenes, threads=threads, progress=bar.callback())
    from .study.grid import Study, StudyResults

    if isinstance(scenarios, Study):
        return StudyResults(results, scenarios.params)
    return results
