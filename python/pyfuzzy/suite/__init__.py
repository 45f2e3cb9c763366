"""The scene benchmark suite: seeded scene families, every controller on the same scenes,
one table (``pf.suite(...)`` and ``pyfuzzy suite``).

::

    import pyfuzzy as pf
    res = pf.suite(families=["rising", "crossing"], count=20, seed=1)
    print(res.markdown())          # one table per family, one line per controller
    res.rows                       # the table as a list of dicts (TABLE_COLUMNS)
    res.records                    # one RunRecord per run
    res.write("suite_out")         # table.csv, runs.csv, speed.png (with matplotlib)

Families: :mod:`pyfuzzy.suite.families`; controllers: :mod:`pyfuzzy.suite.controllers`;
the table's definitions: :mod:`pyfuzzy.suite.report`.
"""

from __future__ import annotations

import sys
import types
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from .._errors import input_error
from ..progress import Progress, check_progress
from .controllers import CONTROLLERS, DEFAULT_CONTROLLERS, ControllerSpec, available, resolve
from .families import FAMILIES, FAMILY_NAMES, SuiteScene, generate
from .report import TABLE_COLUMNS, aggregate, markdown, plot_speed, write_runs_csv, write_table_csv
from .runner import OUTCOMES, RunRecord, default_jobs, run_all, scenario_of

__all__ = [
    "suite", "SuiteResult", "generate", "FAMILIES", "FAMILY_NAMES", "CONTROLLERS",
    "DEFAULT_CONTROLLERS", "ControllerSpec", "SuiteScene", "RunRecord", "OUTCOMES",
    "TABLE_COLUMNS", "available", "default_jobs", "export_scenes",
]


@dataclass
class SuiteResult:
    """What :func:`suite` ran and found. ``rows`` is the table (one dict per family and
    controller, :data:`TABLE_COLUMNS`), ``records`` one :class:`RunRecord` per run, and
    ``wall`` the seconds the whole call took (generation included)."""

    settings: dict[str, Any]
    scenes: list[SuiteScene]
    records: list[RunRecord]
    rows: list[dict[str, Any]]
    wall: float
    generation_wall: float = 0.0
    skipped_controllers: dict[str, str] = field(default_factory=dict)

    def markdown(self) -> str:
        """The table as Markdown (one section per family)."""
        return markdown(self.rows, {f: FAMILIES[f].summary for f in FAMILIES})

    def to_dataframe(self) -> Any:
        """The table as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.rows, columns=TABLE_COLUMNS)

    def write(self, out_dir: str | Path, png: bool = True) -> dict[str, Path]:
        """Writes ``table.csv``, ``runs.csv`` and (with matplotlib, unless ``png`` is
        False) ``speed.png`` into ``out_dir``; returns their paths."""
        out = Path(out_dir)
        paths = {"table": write_table_csv(out / "table.csv", self.rows),
                 "runs": write_runs_csv(out / "runs.csv", self.records)}
        if png:
            paths["png"] = plot_speed(out / "speed.png", self.records)
        return paths


def suite(
    families: Sequence[str] | None = None,
    count: int = 100,
    speed: tuple[float, float] = (0.1, 0.6),
    controllers: Sequence[str] | None = None,
    seed: int = 1,
    jobs: int | None = None,
    progress: bool | Callable[[int, int], Any] | None = None,
    max_attempts: int = 200,
) -> SuiteResult:
    """Generates ``count`` scenes per family (all of :data:`FAMILY_NAMES` by default) with
    movers at speeds in ``speed`` (m/s), runs each with every controller (the available
    ones of :data:`DEFAULT_CONTROLLERS` by default) on ``jobs`` threads, and returns the
    table. ``progress``: as everywhere in pyfuzzy (:mod:`pyfuzzy.progress`: None = a bar
    when stderr is a terminal, True/False, or a ``(done, total)`` callable). Bad arguments raise ``InputError``/``InputTypeError``
    naming them before anything runs."""
    t0 = time.perf_counter()
    check_progress(progress)
    fams = list(FAMILY_NAMES if families is None else families)
    specs = resolve(None if controllers is None else list(controllers))
    skipped = {} if controllers is not None else {
        n: why for n in DEFAULT_CONTROLLERS if (why := available(CONTROLLERS[n])) is not None
    }
    if jobs is not None:
        from ..sweep import _count

        if _count("jobs", jobs) < 1:
            raise input_error("jobs", 0, "`jobs` must be >= 1, got 0")
    scenes: list[SuiteScene] = []
    for f in fams:
        scenes.extend(generate(f, count, seed=seed, speed=speed, max_attempts=max_attempts))
    t_gen = time.perf_counter() - t0
    with Progress(progress, total=len(scenes) * len(specs), desc="suite", unit="run") as bar:
        report = (lambda done, _total: bar.update(done)) if bar.enabled else None
        records = run_all(scenes, specs, jobs=jobs, progress=report)
    rows = aggregate(records)
    settings = {"families": fams, "count": count, "speed": tuple(speed), "controllers": [s.name for s in specs],
                "seed": seed, "jobs": default_jobs() if jobs is None else jobs}
    return SuiteResult(settings, scenes, records, rows, time.perf_counter() - t0, t_gen, skipped)


def export_scenes(
    out_dir: str | Path,
    families: Sequence[str] | None = None,
    count: int = 100,
    speed: tuple[float, float] = (0.1, 0.6),
    controllers: Sequence[str] | None = None,
    seed: int = 1,
    max_attempts: int = 200,
) -> list[Path]:
    """Writes the scenes :func:`suite` would run with the same arguments, each as the
    scenario its run simulates (the controller's tables included), to
    ``out_dir/CONTROLLER/FAMILY/NNN.toml`` (``NNN`` the scene's index), and returns the
    paths; nothing is run. For the suite's scenes in other tools, or a batch of them in
    ``pyfuzzy run``, ``simulate_batch`` or a Rust program (``Scenario::from_file``). Bad
    arguments raise ``InputError``/``InputTypeError`` naming them before anything is
    written."""
    from ..scenario import save_scenario

    fams = list(FAMILY_NAMES if families is None else families)
    specs = resolve(None if controllers is None else list(controllers))
    scenes = [sc for f in fams for sc in generate(f, count, seed=seed, speed=speed, max_attempts=max_attempts)]
    out = Path(out_dir)
    paths = []
    for spec in specs:
        for sc in scenes:
            path = out / spec.name / sc.family / f"{sc.index:03d}.toml"
            path.parent.mkdir(parents=True, exist_ok=True)
            paths.append(save_scenario(scenario_of(sc, spec), path))
    return paths


class _SuiteModule(types.ModuleType):
    """``pyfuzzy.suite`` is both this subpackage and the function :func:`suite`:
    ``pf.suite(...)`` calls it, ``pf.suite.families`` is the module. Typed code can import
    the function: ``from pyfuzzy.suite import suite``."""

    def __call__(self, *args: Any, **kwargs: Any) -> SuiteResult:
        return suite(*args, **kwargs)


sys.modules[__name__].__class__ = _SuiteModule
