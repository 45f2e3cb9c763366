"""Fitting the paper's rule base to a teacher: :func:`fit_rule_base` (docs/fitting.md).

* :mod:`.memberships`: the paper's partitions as vectorised sparse firing strengths;
* :mod:`.solve`: least squares on them (antisymmetric tying, ridge, bounds);
* :mod:`.rollout`: teachers (our controllers or a callable) rolled through scenes, labels;
* :mod:`.rule_base`: :func:`fit_rule_base`, :func:`fit_samples`;
* :mod:`.result`: :class:`FitResult`, :func:`compare_tables`.
"""

from .memberships import Partition, firing_strengths
from .result import FitResult, compare_tables
from .rule_base import TABLE_2, fit_rule_base, fit_samples
from .solve import NormalEquations, antisymmetry_map, box_qp

__all__ = [
    "FitResult",
    "NormalEquations",
    "Partition",
    "TABLE_2",
    "antisymmetry_map",
    "box_qp",
    "compare_tables",
    "firing_strengths",
    "fit_rule_base",
    "fit_samples",
]
