"""The robust fuzzy preset and the safety filter from Python (issue 12, part 2): the
constructor and ``FuzzyController.robust``, the ``[safety]`` table and its metrics, errors
by key, and the suite's filter columns and ablation variants."""

from __future__ import annotations

import math

import pytest

import pyfuzzy as pf



def _case2(**changes):
    d = pf.paper_scenario("2").to_dict()
    d.update(changes)
    return pf.Scenario.from_dict(d)


def test_robust_classmethod_is_the_constructor_with_the_robust_preset():
    arm = pf.TwoLinkArm.paper()
    a = pf.FuzzyController.robust(arm)
    b = pf.FuzzyController(arm, preset="robust")
    assert a.gains == b.gains
    assert a.gains["preset"] == "robust"
    assert pf.FuzzyController().gains["preset"] == "paper"
    c = pf.FuzzyController.robust(arm, anticipation=False, lookahead=0.5, K=(20, 70))
    assert c.gains["anticipation"] is False and c.gains["lookahead"] == 0.5 and list(c.gains["K"]) == [20, 70]
    with pytest.raises(TypeError, match="preset"):
        pf.FuzzyController.robust(arm, preset="paper")


@pytest.mark.parametrize("kwargs, key", [
    ({"preset": "sturdy"}, "preset"),
    ({"fold_angle": -1.0}, "fold_angle"),
    ({"lookahead": float("nan")}, "lookahead"),
    ({"rate_smoothing": -0.1}, "rate_smoothing"),
])
def test_bad_robust_settings_name_the_key(kwargs, key):
    with pytest.raises(pf.PyfuzzyError, match=key):
        pf.FuzzyController(**kwargs)


def test_safety_metrics_are_none_without_a_filter_and_counted_with_one():
    m = pf.simulate(pf.paper_scenario("2")).metrics
    assert m["safety_active_fraction"] is None and m["safety_infeasible_ticks"] is None and m["min_barrier"] is None
    ctl = {"kind": "pd_gravity"}
    bare = pf.simulate(_case2(controller=ctl)).metrics
    assert bare["stop_reason"] == "collision"
    guarded = pf.simulate(_case2(controller=ctl, safety={})).metrics
    assert guarded["stop_reason"] != "collision" and not guarded["collided"]
    assert 0.0 < guarded["safety_active_fraction"] < 1.0
    assert guarded["safety_infeasible_ticks"] == 0
    assert math.isfinite(guarded["min_barrier"])


def test_robust_preset_implies_the_filter_and_enabled_false_removes_it():
    robust = {"kind": "fuzzy", "preset": "robust"}
    on = pf.simulate(_case2(controller=robust)).metrics
    assert on["safety_active_fraction"] is not None
    off = pf.simulate(_case2(controller=robust, safety={"enabled": False})).metrics
    assert off["safety_active_fraction"] is None


def test_safety_table_errors_name_the_key_and_round_trip():
    with pytest.raises(pf.ScenarioError, match=r"safety\.k3"):
        _case2(safety={"k3": 1.0})
    with pytest.raises(pf.ScenarioError, match="k0"):
        _case2(safety={"k0": -1.0})
    s = _case2(safety={"margin": 0.03})
    assert s.to_dict()["safety"] == {"margin": 0.03}
    assert pf.Scenario.from_toml(s.to_toml()).to_dict() == s.to_dict()


def test_suite_ablation_variants_exist_and_the_table_has_filter_columns():
    res = pf.suite(families=["rising"], count=2, seed=1,
                   controllers=["robust", "robust_no_safety", "robust_no_evasion", "fuzzy_safety"], jobs=2,
                   progress=False)
    rows = {r["controller"]: r for r in res.rows}
    assert rows["robust"]["filter_active_pct"] is not None
    assert rows["fuzzy_safety"]["filter_active_pct"] is not None
    assert rows["robust_no_safety"]["filter_active_pct"] is None
    # Evasion runs behind the robust preset only, and only when told elsewhere.
    assert rows["robust_no_evasion"]["evading_pct"] == 0.0 == rows["fuzzy_safety"]["evading_pct"]
    assert rows["robust_no_safety"]["evading_pct"] is None
    assert "filter active %" in res.markdown() and "evading %" in res.markdown()
