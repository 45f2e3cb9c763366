"""fuzzy_core through Python: the paper's rule base, vectorised evaluation, the general
engines and their membership functions."""

import numpy as np
import pytest

import pyfuzzy as pf

TABLE_2 = np.array([
    [0.1, -0.3, -0.5, 0.5, 0.3, 0.3],
    [0.1, -0.001, -0.3, 0.3, 0.3, 0.1],
    [0.0, 0.0, -0.1, 0.1, 0.0, 0.0],
    [-0.1, -0.3, -0.3, 0.3, 0.001, -0.1],
    [-0.3, -0.3, -0.5, 0.5, 0.3, -0.1],
])


def test_table_and_labels(fis):
    np.testing.assert_array_equal(fis.table, TABLE_2)
    assert fis.e_labels == ["BN", "SN", "Z", "SP", "BP"]
    assert fis.d_labels == ["FL", "L", "CL", "CR", "R", "FR"]
    assert (fis.E, fis.Dm, fis.Df) == (1.5, 0.05, 0.15)
    assert len(fis.e_sets) == 5 and len(fis.d_sets) == 6
    assert isinstance(fis.e_sets[0], pf.LeftShoulder)


def test_table_exact_at_peaks(fis):
    e_peaks, d_peaks = fis.peaks
    for i, e in enumerate(e_peaks):
        for j, d in enumerate(d_peaks):
            assert fis.evaluate(float(e), float(d)) == TABLE_2[i, j]


def test_signed_zero_picks_the_side(fis):
    # -0.0 counts as left (CL column), +0.0 as right (CR)
    assert fis.evaluate(0.0, -0.0) == -0.1
    assert fis.evaluate(0.0, 0.0) == 0.1
    out = fis.evaluate(np.zeros(2), np.array([-0.0, 0.0]))
    np.testing.assert_array_equal(out, [-0.1, 0.1])


def test_float_in_float_out(fis):
    assert isinstance(fis.evaluate(0.3, 0.02), float)
    assert isinstance(fis.evaluate(1, 0), float)
    assert isinstance(fis.evaluate(np.float64(0.3), 0.02), float)
    assert isinstance(fis.evaluate_full(0.3, 0.02), float)
    assert isinstance(fis.evaluate_unsensed(0.3), float)


def test_vectorised_equals_scalar(fis, rng):
    e = rng.uniform(-2.5, 2.5, size=(7, 9))
    d = rng.uniform(-0.3, 0.3, size=(7, 9))
    out = fis.evaluate(e, d)
    assert out.shape == (7, 9) and out.dtype == np.float64
    ref = np.array([[fis.evaluate(float(a), float(b)) for a, b in zip(r1, r2)] for r1, r2 in zip(e, d)])
    np.testing.assert_array_equal(out, ref)
    full = fis.evaluate_full(e, d)
    np.testing.assert_allclose(full, out, atol=1e-12)


def test_broadcasting_and_layouts(fis, rng):
    e = rng.uniform(-2, 2, size=(5, 1))
    d = rng.uniform(-0.3, 0.3, size=(1, 4))
    out = fis.evaluate(e, d)
    assert out.shape == (5, 4)
    np.testing.assert_array_equal(out[3, 2], fis.evaluate(float(e[3, 0]), float(d[0, 2])))
    # non-contiguous views, Fortran order, scalar against array, 0-d arrays
    big_e = rng.uniform(-2, 2, size=(6, 8))
    big_d = rng.uniform(-0.3, 0.3, size=(8, 6)).T
    np.testing.assert_array_equal(fis.evaluate(big_e[:, ::2], big_d[:, ::2]),
                                  fis.evaluate(big_e[:, ::2].copy(), big_d[:, ::2].copy()))
    np.testing.assert_array_equal(fis.evaluate(np.asfortranarray(big_e), big_d),
                                  fis.evaluate(big_e, np.ascontiguousarray(big_d)))
    row = fis.evaluate(0.4, big_d[0])
    np.testing.assert_array_equal(row, [fis.evaluate(0.4, float(x)) for x in big_d[0]])
    assert isinstance(fis.evaluate(np.array(0.4), np.array(0.01)), float)
    assert fis.evaluate(np.empty((0, 3)), 0.1).shape == (0, 3)
    lst = fis.evaluate([0.1, 0.2], [0.0, -0.0])
    np.testing.assert_array_equal(lst, [fis.evaluate(0.1, 0.0), fis.evaluate(0.2, -0.0)])


def test_large_arrays_match_scalar_path(fis, rng):
    n = 200_003  # above the threaded threshold, odd length
    e = rng.uniform(-2, 2, n)
    d = rng.uniform(-0.3, 0.3, n)
    out = fis.evaluate(e, d)
    idx = rng.integers(0, n, 200)
    np.testing.assert_array_equal(out[idx], [fis.evaluate(float(e[i]), float(d[i])) for i in idx])
    bad = e.copy()
    bad[n - 7] = np.nan
    with pytest.raises(pf.InputError, match=rf"e\[{n - 7}\]"):
        fis.evaluate(bad, d)


def test_firing_strengths(fis):
    w = fis.firing_strengths(0.3, -0.02)
    assert w.shape == (5, 6)
    assert np.count_nonzero(w) <= 4
    assert w.sum() == pytest.approx(1.0)
    ev = fis.evaluate_with_weights(0.3, -0.02)
    assert ev.fired and ev.weight_sum == pytest.approx(1.0)
    assert ev.output == pytest.approx(float((w * TABLE_2).sum()))
    assert ev.output == pytest.approx(fis.evaluate(0.3, -0.02))
    np.testing.assert_array_equal(ev.weights, w)


def test_unsensed_is_mean_of_far_columns(fis):
    for e in np.linspace(-2, 2, 17):
        expected = 0.5 * (fis.evaluate(float(e), -1.0) + fis.evaluate(float(e), 1.0))
        assert fis.evaluate_unsensed(float(e)) == pytest.approx(expected, abs=1e-15)
    np.testing.assert_allclose(fis.evaluate_unsensed(np.array([-2.0, 0.0, 2.0])), [0.2, 0.0, -0.2])


def test_antisymmetry(fis, rng):
    e = rng.uniform(-2, 2, 500)
    d = rng.uniform(-0.3, 0.3, 500)
    np.testing.assert_allclose(fis.evaluate(-e, -d), -fis.evaluate(e, d), atol=1e-15)


def test_to_grid_and_pickle(fis):
    import pickle

    g = fis.to_grid()
    assert g.shape == (5, 6) and g.has_fast_path
    np.testing.assert_allclose(g.evaluate(0.3, 0.07), fis.evaluate(0.3, 0.07), atol=1e-15)
    f2 = pickle.loads(pickle.dumps(fis))
    assert f2.evaluate(0.3, 0.07) == fis.evaluate(0.3, 0.07)


def test_membership_classes():
    t = pf.Triangle(-1.0, 0.0, 1.0)
    assert isinstance(t, pf.Membership) and t.kind == "triangle"
    assert t(0.5) == 0.5 and t(0.0) == 1.0 and t(2.0) == 0.0
    np.testing.assert_array_equal(t(np.array([[-0.5, 0.25]])), [[0.5, 0.75]])
    assert t.params == {"a": -1.0, "b": 0.0, "c": 1.0} and t.support == (-1.0, 1.0)
    assert pf.Trapezoid(0, 1, 2, 3)(1.5) == 1.0
    assert pf.LeftShoulder(0, 1)(-5.0) == 1.0 and pf.LeftShoulder(0, 1)(0.75) == 0.25
    assert pf.RightShoulder(0, 1)(5.0) == 1.0
    assert pf.Singleton(0.5)(0.5) == 1.0 and pf.Singleton(0.5)(0.6) == 0.0
    assert pf.Gaussian(0.0, 1.0)(1.0) == pytest.approx(np.exp(-0.5))
    assert pf.Membership.triangle(-1, 0, 1) == t
    # vertical edge at zero reads the sign of zero
    cl = pf.Triangle(-0.05, 0.0, 0.0)
    assert cl(-0.0) == 1.0 and cl(0.0) == 0.0
    assert "Triangle(" in repr(t)
    assert pf.Gaussian(0, 1).support == (-np.inf, np.inf)


def test_sugeno_grid_general_sizes():
    three = [pf.LeftShoulder(-1, 0), pf.Triangle(-1, 0, 1), pf.RightShoulder(0, 1)]
    g = pf.SugenoGrid(three, three, np.arange(9.0).reshape(3, 3))
    assert g.has_fast_path and g.shape == (3, 3)
    assert g.evaluate(0.5, -0.5) == pytest.approx(3 * 1.5 + 0.5)
    np.testing.assert_allclose(g.evaluate_full(0.5, -0.5), 5.0)
    for na, nb in [(1, 1), (2, 7), (9, 9), (4, 5)]:
        sa = [pf.Gaussian(float(i), 1.0) for i in range(na)]
        sb = [pf.Gaussian(float(j), 0.5) for j in range(nb)]
        table = np.arange(na * nb, dtype=float).reshape(na, nb)
        gg = pf.SugenoGrid(sa, sb, table)
        w = gg.firing_strengths(0.3, 0.7)
        assert w.shape == (na, nb)
        assert gg.evaluate(0.3, 0.7) == pytest.approx((w * table).sum() / w.sum())


def test_no_rule_fired_fallback():
    g = pf.SugenoGrid([pf.Triangle(-1, 0, 1)], [pf.Triangle(-1, 0, 1)], [[2.0]], fallback=-7.0)
    assert g.evaluate(5.0, 0.0) == -7.0
    assert g.evaluate_checked(5.0, 0.0) is None
    assert g.evaluate_checked(0.0, 0.0) == 2.0
    ev = g.evaluate_with_weights(5.0, 0.0)
    assert ev.fired is False and ev.output == -7.0 and ev.weight_sum == 0.0
    assert g.with_fallback(1.0).evaluate(5.0, 0.0) == 1.0
    np.testing.assert_array_equal(g.evaluate(np.array([0.0, 5.0]), 0.0), [2.0, -7.0])


def test_rule_list():
    sets = [[pf.Triangle(-1, 0, 1), pf.Gaussian(1.0, 0.5)], [pf.Singleton(0.0)]]
    rules = [((0, None), 1.0), ((1, 0), (0.5, [1.0, 2.0]))]
    r = pf.RuleList(sets, rules)
    assert r.n_inputs == 2 and r.tnorm == "product"
    w = r.firing_strengths(0.2, 0.0)
    y1 = 1.0
    y2 = 0.5 + 0.2
    assert r.evaluate(0.2, 0.0) == pytest.approx((w[0] * y1 + w[1] * y2) / w.sum())
    x = np.linspace(-0.5, 0.5, 7)
    np.testing.assert_allclose(r.evaluate(x, 0.0), [r.evaluate(float(v), 0.0) for v in x])
    assert r.rules == [((0, None), 1.0), ((1, 0), (0.5, [1.0, 2.0]))]
    rmin = pf.RuleList(sets, rules, tnorm="min", fallback=3.0)
    assert rmin.evaluate(10.0, 1.0) == 3.0 and rmin.evaluate_checked(10.0, 1.0) is None
    assert rmin.evaluate_with_weights(10.0, 1.0).fired is False
    four = pf.RuleList([[pf.Triangle(-1, 0, 1)]] * 4, [((0, 0, 0, 0), 2.0)])
    assert four.evaluate(0.0, 0.0, 0.0, 0.0) == 2.0


def test_size_limits_are_accepted_and_one_more_is_rejected_naming_the_parameter():
    def sets(n):
        return [pf.Gaussian(float(i), 1.0) for i in range(n)]

    m = pf.GRID_MAX_SETS
    assert pf.SugenoGrid(sets(m), sets(m), np.ones((m, m))).shape == (m, m)
    with pytest.raises(pf.FuzzyError) as e:
        pf.SugenoGrid(sets(2), sets(m + 1), np.ones((2, m + 1)))
    assert (e.value.kind, e.value.param, e.value.value) == ("Capacity", "sets_b", m + 1)

    s = [pf.Triangle(-1, 0, 1)]
    n = pf.RULES_MAX_INPUTS
    assert pf.RuleList([s] * n, [((0,) * n, 1.0)]).n_inputs == n
    with pytest.raises(pf.FuzzyError) as e:
        pf.RuleList([s] * (n + 1), [((0,) * (n + 1), 1.0)])
    assert (e.value.kind, e.value.param) == ("Capacity", "inputs")
    with pytest.raises(pf.FuzzyError) as e:
        pf.RuleList([], [((), 1.0)])
    assert (e.value.kind, e.value.param) == ("Empty", "sets")

    k = pf.RULES_MAX_SETS
    assert len(pf.RuleList([sets(k)], [((k - 1,), 1.0)]).sets[0]) == k
    with pytest.raises(pf.FuzzyError) as e:
        pf.RuleList([sets(k + 1)], [((0,), 1.0)])
    assert (e.value.kind, e.value.param) == ("Capacity", "sets")

    r = pf.RULES_MAX_RULES
    assert len(pf.RuleList([s], [((0,), 1.0)] * r).rules) == r
    with pytest.raises(pf.FuzzyError) as e:
        pf.RuleList([s], [((0,), 1.0)] * (r + 1))
    assert (e.value.kind, e.value.param, e.value.value) == ("Capacity", "rules", r + 1)


def test_tnorm_names_round_trip_and_a_bad_name_lists_the_accepted_ones():
    s = [[pf.Triangle(-1, 0, 1)]]
    for name in ["product", "min"]:
        r = pf.RuleList(s, [((0,), 1.0)], tnorm=name)
        assert r.tnorm == name and f"tnorm='{name}'" in repr(r)
    with pytest.raises(pf.InputError) as e:
        pf.RuleList(s, [((0,), 1.0)], tnorm="max")
    assert str(e.value) == "`tnorm` must be 'product' or 'min', got \"max\""


def test_weights_have_one_entry_per_rule_and_sum_to_weight_sum():
    sets = [[pf.LeftShoulder(-1, 1), pf.RightShoulder(-1, 1)], [pf.Gaussian(0.0, 1.0)]]
    rules = [((0, None), -1.0), ((1, 0), (0.0, [2.0, 0.0])), ((None, 0), 0.5)]
    r = pf.RuleList(sets, rules)
    ev = r.evaluate_with_weights(0.25, 0.5)
    assert ev.weights.shape == (3,) and ev.fired
    assert ev.weight_sum == pytest.approx(ev.weights.sum())
    np.testing.assert_array_equal(r.firing_strengths(0.25, 0.5), ev.weights)
    assert ev.output == r.evaluate(0.25, 0.5)


def test_grid_with_fallback_returns_a_copy_and_leaves_the_original():
    t = [pf.Triangle(-1, 0, 1)]
    g = pf.SugenoGrid(t, t, [[2.0]])
    h = g.with_fallback(-4.0)
    assert (g.fallback, h.fallback) == (0.0, -4.0)
    assert (g.evaluate(9.0, 0.0), h.evaluate(9.0, 0.0)) == (0.0, -4.0)
    np.testing.assert_array_equal(h.table, g.table)
    assert h.sets_a == g.sets_a and h.shape == g.shape
