"""Tuning scenario settings (controller gains) over scenes: :func:`tune` (docs/fitting.md).

* :mod:`.space`: dotted keys -> bounds, the unit cube the optimiser searches;
* :mod:`.objective`: per-candidate summaries and the default ranking;
* :mod:`.tuner`: :func:`tune` (CMA-ES ask and tell, local threads or Dask, study files);
* :mod:`.result`: :class:`TuneResult`, :func:`pareto_front`.
"""

from .objective import default_objective, summarize
from .result import TuneResult, pareto_front
from .space import Space
from .tuner import candidate_scenes, tune

__all__ = ["Space", "TuneResult", "candidate_scenes", "default_objective", "pareto_front", "summarize", "tune"]
