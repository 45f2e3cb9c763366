"""The paper FIS in simpful (2.12.0): a Sugeno system with crisp consequents.

API (checked in the package source, ``simpful/simpful.py``): ``FuzzySystem(operators=
["AND_PRODUCT"])`` switches AND from min to product; ``set_crisp_output_value(name,
value)`` declares a zero-order consequent; ``Sugeno_inference(["u"])`` returns
``sum(w_i z_i) / sum(w_i)`` over the rules (eq. 20). Sets are point-based ``FuzzySet``s
with explicit ``boundary_values`` (left/right fill outside the points): simpful's
default fills with the end points' values, which would make CL = 1 for all d > 0.
simpful evaluates one state at a time (no batch API): the 1M batch is extrapolated from
N scalar calls.
"""

import numpy as np
import simpful as sf

from paper_fis_spec import D_LABELS, DF, DM, E, E_LABELS, SINGLETONS, TABLE_LABELS, d_breakpoints, e_breakpoints


def _set(label, kind, params):
    if kind == "left":
        a, b = params
        return sf.FuzzySet(points=[[a, 1.0], [b, 0.0]], term=label, boundary_values=[1.0, 0.0])
    if kind == "right":
        a, b = params
        return sf.FuzzySet(points=[[a, 0.0], [b, 1.0]], term=label, boundary_values=[0.0, 1.0])
    a, b, c = params
    points = [[a, 0.0], [b, 1.0], [c, 0.0]]
    if a == b:
        points = [[b, 1.0], [c, 0.0]]
    elif b == c:
        points = [[a, 0.0], [b, 1.0]]
    return sf.FuzzySet(points=points, term=label, boundary_values=[0.0, 0.0])


class SimpfulPaperFis:
    def __init__(self, e_max=E, d_m=DM, d_f=DF):
        fs = sf.FuzzySystem(operators=["AND_PRODUCT"], show_banner=False, verbose=False)
        fs.add_linguistic_variable("e", sf.LinguisticVariable(
            [_set(lb, k, p) for lb, (k, p) in zip(E_LABELS, e_breakpoints(e_max))],
            concept="e", universe_of_discourse=[-2 * e_max, 2 * e_max]))
        fs.add_linguistic_variable("d", sf.LinguisticVariable(
            [_set(lb, k, p) for lb, (k, p) in zip(D_LABELS, d_breakpoints(d_m, d_f))],
            concept="d", universe_of_discourse=[-2 * d_f, 2 * d_f]))
        for label, value in SINGLETONS.items():
            fs.set_crisp_output_value(label, value)
        fs.add_rules([
            f"IF (e IS {el}) AND (d IS {dl}) THEN (u IS {TABLE_LABELS[i][j]})"
            for i, el in enumerate(E_LABELS) for j, dl in enumerate(D_LABELS)
        ])
        self.system = fs

    def evaluate(self, e, d):
        self.system.set_variable("e", e)
        self.system.set_variable("d", d)
        return float(self.system.Sugeno_inference(["u"], ignore_warnings=True)["u"])

    def evaluate_many(self, e, d):
        return np.array([self.evaluate(float(x), float(y)) for x, y in zip(e, d)])
