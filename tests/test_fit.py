"""pyfuzzy.fit: the firing strengths match the engine's, least squares recovers a known
table exactly, tying keeps it antisymmetric, bounds hold (and the bounded solver agrees with
an independent projected-gradient solver), the same inputs give the same answer, and
fit_rule_base recovers a fuzzy teacher's own table from its runs."""

from __future__ import annotations

import numpy as np
import pytest

import pyfuzzy as pf
from pyfuzzy.fit import (
    TABLE_2,
    antisymmetry_map,
    box_qp,
    firing_strengths,
    fit_rule_base,
    fit_samples,
    Partition,
)
from pyfuzzy.fit.memberships import dense

PARAMS = [(1.5, 0.05, 0.15), (3.0, 0.2, 0.35), (0.7, 0.3, 2.9)]


def covering_samples(E: float, Dm: float, Df: float, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Inputs spread over every cell, signed zeros, saturation and unsensed included."""
    rng = np.random.default_rng(seed)
    e = rng.uniform(-1.3 * E, 1.3 * E, n)
    d = rng.uniform(-1.3 * Df, 1.3 * Df, n)
    d[::17] = -0.0
    d[1::17] = 0.0
    d[2::23] = np.inf
    e[3::29] = E * np.sign(e[3::29])
    return e, d


def random_table(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-0.6, 0.6, (5, 6))


@pytest.mark.parametrize("E,Dm,Df", PARAMS)
def test_firing_strengths_equal_the_engines(E: float, Dm: float, Df: float) -> None:
    fis = pf.PaperFis(E, Dm, Df)
    e, d = covering_samples(E, Dm, Df, 400, 1)
    cells, w = firing_strengths(e, d, Partition(E, Dm, Df))
    a = dense(cells, w)
    assert np.allclose(a.sum(axis=1), 1.0, atol=1e-14)
    for k in range(e.size):
        if np.isinf(d[k]):
            continue
        ref = np.asarray(fis.firing_strengths(float(e[k]), float(d[k]))).ravel()
        assert np.allclose(a[k], ref, atol=1e-12), (e[k], d[k])


@pytest.mark.parametrize("E,Dm,Df", PARAMS)
def test_weights_times_a_table_is_the_engines_output_including_unsensed(E: float, Dm: float, Df: float) -> None:
    t = random_table(2)
    fis = pf.PaperFis(E, Dm, Df, table=t)
    e, d = covering_samples(E, Dm, Df, 2000, 3)
    cells, w = firing_strengths(e, d, Partition(E, Dm, Df))
    pred = (w * t.ravel()[cells]).sum(axis=1)
    sensed = np.isfinite(d)
    assert np.allclose(pred[sensed], fis.evaluate(e[sensed], d[sensed]), atol=1e-12)
    assert np.allclose(pred[~sensed], fis.evaluate_unsensed(e[~sensed]), atol=1e-12)


@pytest.mark.parametrize("E,Dm,Df", PARAMS)
def test_least_squares_recovers_a_known_table_exactly(E: float, Dm: float, Df: float) -> None:
    t = random_table(4)
    fis = pf.PaperFis(E, Dm, Df, table=t)
    e, d = covering_samples(E, Dm, Df, 5000, 5)
    sensed = np.isfinite(d)
    y = np.where(sensed, 0.0, 0.0)
    y[sensed] = fis.evaluate(e[sensed], d[sensed])
    y[~sensed] = fis.evaluate_unsensed(e[~sensed])
    table, visited, res = fit_samples(e, d, y, E, Dm, Df)
    assert visited.all()
    assert np.abs(table - t).max() < 1e-10
    assert np.abs(res).max() < 1e-10


def test_tying_keeps_the_table_antisymmetric_and_is_exact_on_antisymmetric_data() -> None:
    E, Dm, Df = PARAMS[0]
    P = antisymmetry_map()
    assert np.array_equal(np.abs(P).sum(axis=0), np.full(15, 2.0))
    assert np.array_equal(np.abs(P).sum(axis=1), np.ones(30))
    e, d = covering_samples(E, Dm, Df, 4000, 6)
    rng = np.random.default_rng(7)
    # Noisy, non-antisymmetric data: the tied fit is antisymmetric anyway.
    y = rng.normal(size=e.size) + 3.0 * e
    table, _, _ = fit_samples(e, d, y, E, Dm, Df, antisymmetric=True)
    assert np.array_equal(table, -table[::-1, ::-1])
    # Table 2 is antisymmetric: fitted from its own samples, tied or not, it comes back.
    fis = pf.PaperFis(E, Dm, Df)
    s = np.isfinite(d)
    e, d = e[s], d[s]
    y = fis.evaluate(e, d)
    tied, _, _ = fit_samples(e, d, y, E, Dm, Df, antisymmetric=True)
    free, _, _ = fit_samples(e, d, y, E, Dm, Df)
    assert np.abs(tied - TABLE_2).max() < 1e-10
    assert np.abs(free - TABLE_2).max() < 1e-10


def projected_gradient(H: np.ndarray, g: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """An independent solver of the box QP: accelerated projected gradient."""
    L = np.linalg.eigvalsh(H).max()
    x = np.clip(np.zeros_like(g), lo, hi)
    z, t = x.copy(), 1.0
    for _ in range(20000):
        x_new = np.clip(z - (H @ z - g) / L, lo, hi)
        t_new = 0.5 * (1 + np.sqrt(1 + 4 * t * t))
        z = x_new + (t - 1) / t_new * (x_new - x)
        x, t = x_new, t_new
    return x


@pytest.mark.parametrize("seed", range(6))
def test_the_bounded_solver_agrees_with_projected_gradient_and_meets_kkt(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 12
    A = rng.normal(size=(40, n))
    H = A.T @ A
    g = A.T @ rng.normal(size=40) * 3
    lo = rng.uniform(-1.0, 0.0, n)
    hi = lo + rng.uniform(0.0, 1.0, n)
    hi[0] = np.inf
    x = box_qp(H, g, lo, hi)
    assert np.all(x >= lo) and np.all(x <= hi)
    ref = projected_gradient(H, g, lo, hi)
    assert np.abs(x - ref).max() < 1e-6
    grad = H @ x - g
    free = (x > lo) & (x < hi)
    assert np.abs(grad[free]).max(initial=0.0) < 1e-8
    assert np.all(grad[(x == lo) & ~free] >= -1e-8)
    assert np.all(grad[(x == hi) & ~free] <= 1e-8)


def test_bounds_are_respected_and_inactive_bounds_change_nothing() -> None:
    E, Dm, Df = PARAMS[1]
    t = random_table(8)
    fis = pf.PaperFis(E, Dm, Df, table=t)
    e, d = covering_samples(E, Dm, Df, 3000, 9)
    s = np.isfinite(d)
    e, d = e[s], d[s]
    y = fis.evaluate(e, d)
    table, _, _ = fit_samples(e, d, y, E, Dm, Df, bounds=(-0.2, 0.3))
    assert table.min() >= -0.2 and table.max() <= 0.3
    assert np.abs(table - t).max() > 0.1  # the bounds were active
    loose, _, _ = fit_samples(e, d, y, E, Dm, Df, bounds=(-10.0, 10.0))
    assert np.abs(loose - t).max() < 1e-8
    # Per-cell bounds, and tied with bounds: still antisymmetric and within them.
    lo = np.full((5, 6), -0.25)
    tied, _, _ = fit_samples(e, d, y, E, Dm, Df, antisymmetric=True, bounds=(lo, 0.25))
    assert np.array_equal(tied, -tied[::-1, ::-1])
    assert np.abs(tied).max() <= 0.25


def test_unvisited_cells_take_the_prior_and_are_reported() -> None:
    E, Dm, Df = PARAMS[0]
    rng = np.random.default_rng(10)
    # Only small positive errors and far right obstacles: rows Z, SP; columns R, FR.
    e = rng.uniform(0.01, 0.7, 500)
    d = rng.uniform(0.06, 0.5, 500)
    y = 0.3 * np.ones(500)
    prior = np.arange(30.0).reshape(5, 6)
    table, visited, _ = fit_samples(e, d, y, E, Dm, Df, prior=prior)
    assert set(map(tuple, np.argwhere(visited))) == {(2, 4), (2, 5), (3, 4), (3, 5)}
    assert np.array_equal(table[~visited], prior[~visited])
    assert np.allclose(table[visited], 0.3)
    ridged, visited2, _ = fit_samples(e, d, y, E, Dm, Df, prior=prior, ridge=1e-3)
    assert np.array_equal(visited, visited2) and np.array_equal(ridged[~visited], prior[~visited])


def test_same_inputs_same_answer() -> None:
    E, Dm, Df = PARAMS[2]
    e, d = covering_samples(E, Dm, Df, 3000, 11)
    y = np.random.default_rng(12).normal(size=e.size)
    a = fit_samples(e, d, y, E, Dm, Df, antisymmetric=True, bounds=(-0.5, 0.5), ridge=0.1)
    b = fit_samples(e, d, y, E, Dm, Df, antisymmetric=True, bounds=(-0.5, 0.5), ridge=0.1)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[2], b[2])


def test_bad_samples_and_options_are_rejected_by_name() -> None:
    with pytest.raises(pf.InputError, match=r"e\[1\]"):
        fit_samples([0.0, np.nan], [0.1, 0.1], [0.0, 0.0], 1.5, 0.05, 0.15)
    with pytest.raises(pf.InputError, match=r"d\[0\]"):
        fit_samples([0.0], [-np.inf], [0.0], 1.5, 0.05, 0.15)
    with pytest.raises(pf.InputError, match=r"y\[0\]"):
        fit_samples([0.0], [0.1], [np.inf], 1.5, 0.05, 0.15)
    with pytest.raises(pf.InputError, match="ridge"):
        fit_samples([0.0], [0.1], [0.0], 1.5, 0.05, 0.15, ridge=-1.0)
    with pytest.raises(pf.InputError, match="Df"):
        fit_samples([0.0], [0.1], [0.0], 1.5, 0.15, 0.05)
    with pytest.raises(pf.InputError, match="bounds"):
        fit_samples([0.0], [0.1], [0.0], 1.5, 0.05, 0.15, bounds=(1.0, 0.0))


# --- fit_rule_base on scenes -------------------------------------------------------------


def short_scenes() -> list[pf.Scenario]:
    out = []
    for seed in (3, 4):
        s = pf.random_scene(seed, moving_probability=0.0)
        out.append(pf.with_changes(s, sim={"duration": 4.0}))
    out.append(pf.with_changes(pf.paper_scenario("1a"), sim={"duration": 4.0}))
    return out


def teacher_table() -> np.ndarray:
    t = np.stack([random_table(20), random_table(21)])
    return 0.5 * (t - t[:, ::-1, ::-1])  # antisymmetric, so the teacher behaves


def test_fit_rule_base_recovers_a_fuzzy_teachers_own_table() -> None:
    t = teacher_table()
    teacher = {"kind": "fuzzy", "table": t.tolist()}
    fit = fit_rule_base(teacher, short_scenes(), dt=0.005)
    K = np.array([15.0, 70.0])
    assert fit.tables.shape == (2, 5, 6) and fit.visited.shape == (2, 5, 6)
    v = fit.visited
    assert v.sum() >= 8
    assert np.abs(fit.tables[v] - (K[:, None, None] * t)[v]).max() < 1e-6
    # Unvisited cells are K times Table 2 (the default prior).
    prior = K[:, None, None] * TABLE_2
    assert np.array_equal(fit.tables[~v], prior[~v])
    assert np.all(fit.rms < 1e-6)
    # The fitted controller runs the fitted consequents.
    rb = fit.controller.rule_bases
    assert np.allclose(np.asarray(rb[1].table), fit.tables[1] / 70.0)
    # Same inputs, same answer.
    again = fit_rule_base(teacher, short_scenes(), dt=0.005)
    assert np.array_equal(again.tables, fit.tables)


def test_a_python_callable_teacher_and_dagger_rounds() -> None:
    t = teacher_table()
    ctrl = pf.FuzzyController(table=t)
    calls = {"n": 0}

    def teacher(q, qdot, q_goal, time, obstacles):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        return ctrl.torque(q, qdot, q_goal, time, obstacles)

    scenes = short_scenes()[:2]
    scenes = [pf.with_changes(s, sim={"duration": 1.5}) for s in scenes]
    fit = fit_rule_base(teacher, scenes, dt=0.01, dagger=1)
    assert calls["n"] > 0
    assert len(fit.rounds) == 2 and fit.rounds[1]["samples"][0] > fit.rounds[0]["samples"][0]
    K = np.array([15.0, 70.0])
    v = fit.visited
    assert np.abs(fit.tables[v] - (K[:, None, None] * t)[v]).max() < 1e-6


def test_the_fitted_controller_runs_in_a_scenario_and_exports() -> None:
    scenes = short_scenes()
    fit = fit_rule_base("harmonic", scenes, antisymmetric=True, bounds=(-40.0, 40.0), dt=0.02)
    # random_scene(3)'s goal is too near an obstacle for the harmonic field: left out, named.
    assert [name for name, _ in fit.skipped] == [scenes[0].name]
    assert "eps" in fit.skipped[0][1]
    assert np.array_equal(fit.consequents, -fit.consequents[:, ::-1, ::-1])
    assert np.abs(fit.tables).max() <= 40.0
    s = pf.with_changes(scenes[2], replace=True, controller=fit.config)
    r = pf.simulate(s)
    assert r.controller == "fuzzy" and len(r.t) > 0
    assert s.to_toml().count("table") == 1
    eng = fit.engines()[0]
    fis = fit.controller.rule_bases[0]
    x = np.array([[0.3, 0.07], [-1.0, -0.2], [0.05, 0.4]])
    assert np.allclose(eng.evaluate(x)[:, 0], fis.evaluate(x[:, 0], x[:, 1]), atol=1e-12)
    cmp = fit.compare()
    assert len(cmp) == 2 and -1.0 <= cmp[0]["correlation"] <= 1.0


def test_fit_rule_base_rejects_bad_arguments_by_name() -> None:
    scenes = short_scenes()[:1]
    with pytest.raises(pf.InputTypeError, match="teacher"):
        fit_rule_base(42, scenes)
    with pytest.raises(pf.InputError, match="scenes"):
        fit_rule_base("harmonic", [])
    with pytest.raises(pf.InputError, match="dagger"):
        fit_rule_base("harmonic", scenes, dagger=-1)
    with pytest.raises(pf.InputError, match="memberships"):
        fit_rule_base("harmonic", scenes, memberships={"X": 1.0})
    with pytest.raises(pf.InputError, match="prior"):
        fit_rule_base("harmonic", scenes, prior="paper")
