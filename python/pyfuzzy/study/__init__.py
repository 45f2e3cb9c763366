"""Parameter studies: the scenes of a study kept with their parameters (:class:`Study`;
:func:`pyfuzzy.simulate_batch` of a Study gives :class:`StudyResults`), results as a
table (:func:`to_dataframe`) and "metric against parameter, one line per controller"
(:func:`plot_metric`)::

    df = pf.to_dataframe(pf.simulate_batch(study))      # one row per run
    pf.plot_metric(df, x="speed", y="min_clearance", path="speed.png")  # + speed.svg
"""

from .frame import flatten_metrics, to_dataframe
from .grid import Study, StudyResults
from .plot import plot_metric

__all__ = ["Study", "StudyResults", "to_dataframe", "flatten_metrics", "plot_metric"]
