"""The paper FIS in ferrifuzz (0.2.1): a zero-order Sugeno system.

API (from the package's README and ``_core.pyi``): ``FuzzySystem(and_method="product",
defuzz_method="weighted_average")`` makes a Sugeno system whose rules output their
consequent term's ``center()``; constant consequents are ``ff.mf.singleton`` terms.
Inputs are clamped into each variable's range by default (``clamp_inputs=True``): the
universes below reach far beyond every grid, and the shoulders are flat trapezoids out
to the universe's ends, so clamping never changes a value. ``evaluate([e, d])`` is the
positional scalar call, ``compute_batch({...})`` the batch call (it runs on all cores).
The OR method and the implication are irrelevant (no OR, Sugeno ignores implication).
"""

import ferrifuzz as ff
import numpy as np

from paper_fis_spec import D_LABELS, DF, DM, E, E_LABELS, SINGLETONS, TABLE_LABELS, d_breakpoints, e_breakpoints

UNIVERSE_FACTOR = 10.0  # universes are +-10 E and +-10 Df


def _mf(kind, params, lo, hi):
    if kind == "left":
        a, b = params
        return ff.mf.trapezoid(lo, lo, a, b)
    if kind == "right":
        a, b = params
        return ff.mf.trapezoid(a, b, hi, hi)
    return ff.mf.triangle(*params)


class FerrifuzzPaperFis:
    def __init__(self, e_max=E, d_m=DM, d_f=DF):
        sys_ = ff.FuzzySystem(and_method="product", defuzz_method="weighted_average")
        e_lim, d_lim = UNIVERSE_FACTOR * e_max, UNIVERSE_FACTOR * d_f
        e = ff.Variable("e", -e_lim, e_lim)
        for label, (kind, params) in zip(E_LABELS, e_breakpoints(e_max)):
            e[label] = _mf(kind, params, -e_lim, e_lim)
        d = ff.Variable("d", -d_lim, d_lim)
        for label, (kind, params) in zip(D_LABELS, d_breakpoints(d_m, d_f)):
            d[label] = _mf(kind, params, -d_lim, d_lim)
        u = ff.Variable("u", -1.0, 1.0)
        for label, value in SINGLETONS.items():
            u[label] = ff.mf.singleton(value)
        sys_.add_input(e)
        sys_.add_input(d)
        sys_.add_output(u)
        sys_.add_rules([
            f"IF e IS {el} AND d IS {dl} THEN u IS {TABLE_LABELS[i][j]}"
            for i, el in enumerate(E_LABELS) for j, dl in enumerate(D_LABELS)
        ])
        sys_.check()
        self.system = sys_

    def evaluate(self, e, d):
        return self.system.evaluate([e, d])[0]

    def evaluate_batch(self, e, d):
        return np.asarray(self.system.compute_batch({"e": e, "d": d})["u"])
