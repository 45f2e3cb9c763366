"""The paper FIS in pyfuzzylite (8.0.6): a Takagi-Sugeno engine.

Settings (checked against the package source, ``fuzzylite/defuzzifier.py`` and
``term.py``): conjunction ``AlgebraicProduct`` (product AND), activation ``General``
(every rule), implication ``None`` (irrelevant for TSK), output terms ``Constant``,
defuzzifier ``WeightedAverage("TakagiSugeno")``. Since version 8 the output
*aggregation* operator combines several activations of the same term before the
weighted average; it must be ``None`` (= ``UnboundedSum``, a plain sum) to get
eq. (20): ``Maximum`` would silently drop weight when two rules share a consequent
(Table 2 repeats LB, RB, ... several times). Shoulders are ``Ramp`` terms; inputs are
not range-locked. Scalar call: set the two input values, ``process()``, read the
output. pyfuzzylite 8 is vectorised with numpy: the batch call sets arrays as values.

pyfuzzylite 8.0.6 declares ``numpy<2``; it is installed with ``--no-deps`` next to
numpy 2.x (see run.sh) and checked against pyfuzzy on the agreement grid.
"""

import fuzzylite as fl
import numpy as np

from paper_fis_spec import D_LABELS, DF, DM, E, E_LABELS, SINGLETONS, TABLE_LABELS, d_breakpoints, e_breakpoints


def _term(label, kind, params):
    if kind == "left":  # 1 at/below a, 0 from b
        a, b = params
        return fl.Ramp(label, b, a)
    if kind == "right":  # 0 up to a, 1 from b
        a, b = params
        return fl.Ramp(label, a, b)
    return fl.Triangle(label, *params)


class FuzzylitePaperFis:
    def __init__(self, e_max=E, d_m=DM, d_f=DF):
        e = fl.InputVariable(
            name="e", minimum=-10 * e_max, maximum=10 * e_max, lock_range=False,
            terms=[_term(lb, k, p) for lb, (k, p) in zip(E_LABELS, e_breakpoints(e_max))],
        )
        d = fl.InputVariable(
            name="d", minimum=-10 * d_f, maximum=10 * d_f, lock_range=False,
            terms=[_term(lb, k, p) for lb, (k, p) in zip(D_LABELS, d_breakpoints(d_m, d_f))],
        )
        u = fl.OutputVariable(
            name="u", minimum=-1.0, maximum=1.0, lock_range=False, lock_previous=False,
            default_value=fl.nan, aggregation=None,
            defuzzifier=fl.WeightedAverage(type="TakagiSugeno"),
            terms=[fl.Constant(label, value) for label, value in SINGLETONS.items()],
        )
        rules = [
            fl.Rule.create(f"if e is {el} and d is {dl} then u is {TABLE_LABELS[i][j]}")
            for i, el in enumerate(E_LABELS) for j, dl in enumerate(D_LABELS)
        ]
        block = fl.RuleBlock(
            name="paper", conjunction=fl.AlgebraicProduct(), disjunction=None,
            implication=None, activation=fl.General(), rules=rules,
        )
        self.engine = fl.Engine(name="paper", input_variables=[e, d], output_variables=[u],
                                rule_blocks=[block])
        errors = []
        if not self.engine.is_ready(errors):
            raise RuntimeError(f"pyfuzzylite engine not ready: {errors}")
        self._e, self._d = self.engine.input_variables
        self._u = self.engine.output_variables[0]

    def evaluate(self, e, d):
        self._e.value = e
        self._d.value = d
        self.engine.process()
        return float(np.asarray(self._u.value).reshape(-1)[0])

    def evaluate_batch(self, e, d):
        self._e.value = np.asarray(e, dtype=np.float64)
        self._d.value = np.asarray(d, dtype=np.float64)
        self.engine.process()
        return np.array(self._u.value, dtype=np.float64)
