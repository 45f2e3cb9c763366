"""Parameter studies: scenes from axes of dotted overrides (:func:`grid`, on
``Scenario.replace``), each kept with its parameters (:class:`Study`;
:func:`pyfuzzy.simulate_batch` of a Study gives :class:`StudyResults`), results as a table
(:func:`to_dataframe`) and "metric against parameter, one line per controller"
(:func:`plot_metric`)::

    import pyfuzzy as pf
    base = pf.paper_scenario("2")                       # obstacles[2] is the moving disk
    study = pf.grid(base, {
        "obstacles[2].motion.velocity": {v: (0.0, v) for v in (0.1, 0.3, 0.5)},
        "controller": {"fuzzy": {"kind": "fuzzy"}, "PD + gravity": {"kind": "pd_gravity"}},
    })
    df = pf.to_dataframe(pf.simulate_batch(study))      # one row per run
    pf.plot_metric(df, x="obstacles[2].motion.velocity", y="min_clearance", path="speed.png")
"""

from .frame import flatten_metrics, to_dataframe
from .grid import Study, StudyResults, grid
from .plot import plot_metric

__all__ = ["grid", "Study", "StudyResults", "to_dataframe", "flatten_metrics", "plot_metric"]
