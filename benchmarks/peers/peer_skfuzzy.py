"""scikit-fuzzy (0.5.0): the nearest *Mamdani* equivalent of the paper FIS.

skfuzzy's control API (``skfuzzy.control``, checked in its source) is Mamdani only:
consequents are fuzzy sets on a sampled universe, each rule's consequent is clipped at
its firing strength (min implication), the clipped sets are aggregated by max and the
result is defuzzified by centroid. It cannot express a Sugeno rule base, so this is
the nearest equivalent, labelled as such everywhere: the same input sets (sampled on
fine universes containing every breakpoint and +-1e-12, so the linear interpolation of
the sampled sets is exact to ~1e-10), product AND (``and_func=np.multiply``), and each Table 2
singleton replaced by a narrow triangle (half-width 0.1) centred on it, on a 0.001
sampled output universe. Its output differs from the Sugeno one by design.

Scalar calls use ``cache=False`` (otherwise repeated inputs are answered from a cache).
skfuzzy accepts array inputs, but defuzzifies them one element at a time in a Python
loop: the 1M batch is extrapolated from an N-element array call.
"""

import numpy as np
import skfuzzy as fuzz
from skfuzzy import control as ctrl

from paper_fis_spec import D_LABELS, DF, DM, E, E_LABELS, SINGLETONS, TABLE_LABELS, d_breakpoints, e_breakpoints

OUTPUT_HALF_WIDTH = 0.1
OUTPUT_STEP = 0.001


def _mf(universe, kind, params):
    lo, hi = universe[0], universe[-1]
    if kind == "left":
        a, b = params
        return fuzz.trapmf(universe, [lo, lo, a, b])
    if kind == "right":
        a, b = params
        return fuzz.trapmf(universe, [a, b, hi, hi])
    return fuzz.trimf(universe, list(params))


class SkfuzzyMamdaniFis:
    def __init__(self, e_max=E, d_m=DM, d_f=DF):
        e_u = np.linspace(-2 * e_max, 2 * e_max, 401)          # step E/100
        # step Df/300, plus samples at +-1e-12 so CL and CR drop to 0 just across d = 0
        d_u = np.union1d(np.linspace(-2 * d_f, 2 * d_f, 1201), [-1e-12, 1e-12])
        w = OUTPUT_HALF_WIDTH
        u_u = np.round(np.arange(-0.5 - w, 0.5 + w + OUTPUT_STEP / 2, OUTPUT_STEP), 9)
        e = ctrl.Antecedent(e_u, "e")
        d = ctrl.Antecedent(d_u, "d")
        u = ctrl.Consequent(u_u, "u", defuzzify_method="centroid")
        for label, (kind, params) in zip(E_LABELS, e_breakpoints(e_max)):
            e[label] = _mf(e_u, kind, params)
        for label, (kind, params) in zip(D_LABELS, d_breakpoints(d_m, d_f)):
            d[label] = _mf(d_u, kind, params)
        for label, value in SINGLETONS.items():
            u[label] = fuzz.trimf(u_u, [value - w, value, value + w])
        rules = [
            ctrl.Rule(e[el] & d[dl], u[TABLE_LABELS[i][j]], and_func=np.multiply)
            for i, el in enumerate(E_LABELS) for j, dl in enumerate(D_LABELS)
        ]
        self.system = ctrl.ControlSystem(rules)
        self.sim = ctrl.ControlSystemSimulation(self.system, cache=False)
        self.batch_sims = {}  # one simulation per array shape (skfuzzy warns on a change)

    def evaluate(self, e, d):
        self.sim.input["e"] = e
        self.sim.input["d"] = d
        self.sim.compute()
        return float(self.sim.output["u"])

    def evaluate_batch(self, e, d):
        e = np.asarray(e, dtype=np.float64)
        d = np.asarray(d, dtype=np.float64)
        sim = self.batch_sims.get(e.shape)
        if sim is None:
            sim = self.batch_sims[e.shape] = ctrl.ControlSystemSimulation(self.system, cache=False)
        sim.input["e"] = e
        sim.input["d"] = d
        sim.compute()
        return np.asarray(sim.output["u"], dtype=np.float64)
