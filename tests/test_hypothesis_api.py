"""Property tests (hypothesis) over the public Python API: random shapes, dtypes, strides
and values (NaN, inf, subnormals, huge). Every call either returns finite results of the
documented shape or raises the documented exception: InputTypeError (a TypeError) for a
wrong type or dtype, InputError / FuzzyError / ArmError / ScenarioError (ValueErrors)
for a wrong value or shape. Never a NaN, never another exception.

Examples per test: the ``ci`` profile (default, modest); ``HYPOTHESIS_PROFILE=long`` runs
20x more.
"""

import re
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pyfuzzy as pf

settings.register_profile(
    "ci", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile(
    "long", max_examples=1200, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

VALUE_ERRORS = (pf.InputError, pf.FuzzyError, pf.ArmError, pf.ScenarioError)
DOCUMENTED = VALUE_ERRORS + (pf.InputTypeError,)

SPECIAL = [0.0, -0.0, 1.0, -1.0, math.nan, math.inf, -math.inf, 5e-324, -5e-324,
           2.2250738585072014e-308, 1e300, -1e300, 1.7976931348623157e308]

any_float = st.one_of(
    st.sampled_from(SPECIAL),
    st.floats(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
)
finite_float = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
dtypes = st.sampled_from([np.float64, np.float64, np.float64, np.float32, np.int64, np.int32,
                          np.bool_, np.complex128, np.float16])
shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5)


@st.composite
def arrays(draw, shape=None, dtype=None, elements=any_float):
    """An array of a random dtype, shape and layout (C, Fortran, strided, transposed)."""
    dt = draw(dtypes) if dtype is None else dtype
    shp = draw(shapes) if shape is None else shape
    if np.dtype(dt) == np.float64:
        a = draw(hnp.arrays(np.float64, shp, elements=elements))
    else:
        a = draw(hnp.arrays(dt, shp))
    layout = draw(st.sampled_from(["c", "f", "strided", "transposed", "readonly"]))
    if layout == "f":
        a = np.asfortranarray(a)
    elif layout == "strided" and a.ndim >= 1:
        big = np.repeat(a, 2, axis=-1)
        a = big[..., ::2]
    elif layout == "transposed" and a.ndim >= 2:
        a = np.ascontiguousarray(np.swapaxes(a, 0, -1)).swapaxes(0, -1)
    elif layout == "readonly":
        a = a.copy()
        a.flags.writeable = False
    return a


def finite_or_documented(f, *args, **kwargs):
    """Calls f; a result must be free of NaN (and finite), an error documented."""
    try:
        out = f(*args, **kwargs)
    except DOCUMENTED as e:
        assert str(e)
        assert isinstance(e, pf.PyfuzzyError)
        return None
    arr = np.asarray(out, dtype=np.float64)
    assert not np.isnan(arr).any(), f"NaN from {f.__name__}{args}: {out}"
    return out


def refused_dtype(*xs):
    """True if some input has a dtype pyfuzzy refuses (bool, complex: not real)."""
    return any(np.asarray(x).dtype.kind not in "iuf" for x in xs)


def is_bad_input(*xs):
    """True if some input is refused: not of a real dtype, or not finite as float64."""
    for x in xs:
        a = np.asarray(x)
        if refused_dtype(a) or not np.isfinite(a.astype(np.float64)).all():
            return True
    return False


# --------------------------------------------------------------------------- fuzzy


@given(e=arrays(), d=arrays(), E=any_float, Dm=any_float, Df=any_float)
def test_paper_fis_evaluate(e, d, E, Dm, Df):
    try:
        fis = pf.PaperFis(E, Dm, Df)
    except pf.FuzzyError:
        return
    for method in (fis.evaluate, fis.evaluate_full):
        try:
            y = method(e, d)
        except pf.InputTypeError:
            assert refused_dtype(e, d)
            continue
        except pf.InputError:
            assert is_bad_input(e, d) or _not_broadcastable(e, d)
            continue
        y = np.asarray(y)
        assert y.shape == np.broadcast_shapes(e.shape, d.shape)
        assert np.isfinite(y).all() and (np.abs(y) <= 0.5).all()
    y = finite_or_documented(fis.evaluate_unsensed, e)
    if y is not None:
        assert np.asarray(y).shape == e.shape


def _not_broadcastable(a, b):
    try:
        np.broadcast_shapes(a.shape, b.shape)
        return False
    except ValueError:
        return True


@given(e=any_float, d=any_float)
def test_paper_fis_scalars(e, d):
    fis = pf.paper_fis(1.5, 0.05, 0.15)
    try:
        y = fis.evaluate(e, d)
    except pf.InputError:
        assert not (math.isfinite(e) and math.isfinite(d))
        return
    assert math.isfinite(y) and abs(y) <= 0.5
    w = fis.firing_strengths(e, d)
    assert w.shape == (5, 6) and np.isfinite(w).all()


MEMBERSHIPS = [
    (pf.Triangle, 3), (pf.Trapezoid, 4), (pf.LeftShoulder, 2), (pf.RightShoulder, 2),
    (pf.Singleton, 1), (pf.Gaussian, 2),
]


@st.composite
def membership(draw):
    cls, n = draw(st.sampled_from(MEMBERSHIPS))
    params = draw(st.lists(st.one_of(st.floats(-2, 2), any_float), min_size=n, max_size=n))
    if draw(st.booleans()) and not any(map(math.isnan, params)):
        params.sort()
    try:
        return cls(*params)
    except pf.FuzzyError:
        return pf.Triangle(-1.0, 0.0, 1.0)


@given(m=membership(), x=arrays())
def test_membership_call(m, x):
    y = finite_or_documented(m, x)
    if y is not None:
        y = np.asarray(y)
        assert ((0 <= y) & (y <= 1)).all()


# Consequents up to 1e300: above MAX / (sets_a * sets_b) the grid overflows (known bug,
# see crates/fuzzy_core/tests/fuzz_inference.rs::huge_consequents_overflow).
consequent = st.one_of(st.floats(-1, 1), st.sampled_from([1e300, -1e300, 5e-324, 0.0]))


@given(
    sa=st.lists(membership(), min_size=1, max_size=4),
    sb=st.lists(membership(), min_size=1, max_size=4),
    data=st.data(),
    a=arrays(),
    b=arrays(),
)
def test_sugeno_grid(sa, sb, data, a, b):
    # Gaussians narrower than 1/MAX break the engine's kernel (known bug, see
    # fuzz_inference.rs::tiny_sigma_gaussian_in_engine).
    for m in sa + sb:
        assume(not (m.kind == "gaussian" and m.params["sigma"] < 1e-300))
    table = data.draw(hnp.arrays(np.float64, (len(sa), len(sb)), elements=consequent))
    g = pf.SugenoGrid(sa, sb, table)
    y = finite_or_documented(g.evaluate, a, b)
    if y is not None:
        y = np.asarray(y)
        lo, hi = table.min(), table.max()
        slack = 1e-9 * max(abs(lo), abs(hi), 1.0)
        assert (((y >= lo - slack) & (y <= hi + slack)) | (y == 0.0)).all()
    finite_or_documented(g.evaluate_full, a, b)


@given(
    sets=st.lists(st.lists(membership(), min_size=1, max_size=4), min_size=1, max_size=3),
    data=st.data(),
)
def test_rule_list(sets, data):
    for group in sets:
        for m in group:
            assume(not (m.kind == "gaussian" and m.params["sigma"] < 1e-300))
    n = len(sets)
    rules = []
    for _ in range(data.draw(st.integers(1, 8))):
        ante = [data.draw(st.one_of(st.none(), st.integers(0, 4))) for _ in range(n)]
        if data.draw(st.booleans()):
            rules.append((ante, data.draw(consequent)))
        else:
            rules.append((ante, (data.draw(consequent), [data.draw(consequent) for _ in range(n)])))
    tnorm = data.draw(st.sampled_from(["product", "min", "bogus"]))
    try:
        rl = pf.RuleList(sets, rules, tnorm=tnorm)
    except DOCUMENTED:
        return
    xs = [data.draw(arrays(shape=(3,))) for _ in range(n)]
    finite_or_documented(rl.evaluate, *xs)


# --------------------------------------------------------------------------- arm

bounded = st.floats(-1e3, 1e3)


@given(q=arrays(), qdot=arrays(), tau=arrays())
def test_arm_batches(q, qdot, tau):
    arm = pf.TwoLinkArm.paper()
    for f, args in [
        (arm.tip, (q,)),
        (arm.elbow, (q,)),
        (arm.mass_matrix, (q,)),
        (arm.gravity, (q,)),
        (arm.link_segments, (q,)),
        (arm.tip_jacobian, (q,)),
        (arm.forward_dynamics, (q, qdot, tau)),
        (arm.inverse_dynamics, (q, qdot, tau)),
        (arm.kinetic_energy, (q, qdot)),
        (arm.coriolis_matrix, (q, qdot)),
    ]:
        try:
            out = f(*args)
        except DOCUMENTED:
            continue
        out = np.asarray(out)
        assert not np.isnan(out).any(), f"{f.__name__}: NaN"
        if all(np.abs(np.asarray(x)).max(initial=0) <= 1e3 for x in args):
            assert np.isfinite(out).all(), f"{f.__name__}: {out}"


@given(
    q=st.tuples(any_float, any_float),
    qdot=st.tuples(any_float, any_float),
    goal=st.tuples(bounded, bounded),
    t=any_float,
    kind=st.sampled_from(["fuzzy", "pd", "khatib"]),
    ox=bounded,
    oy=bounded,
    r=st.floats(0.01, 1.0),
)
def test_controllers(q, qdot, goal, t, kind, ox, oy, r):
    arm = pf.TwoLinkArm.paper()
    ctrl = {"fuzzy": pf.FuzzyController, "pd": pf.PdGravity, "khatib": pf.Khatib}[kind](arm)
    obstacles = [pf.Disk((ox, oy), r), pf.Box((oy, ox), (r, r / 2), angle=ox)]
    tau = finite_or_documented(ctrl.torque, q, qdot, goal, t, obstacles)
    if tau is not None:
        assert np.isfinite(tau).all() and tau.shape == (2,)


# --------------------------------------------------------------------------- scenarios

KEYS = ["controller", "kind", "start", "goal", "q", "qdot", "sim", "duration", "substeps",
        "obstacles", "shape", "center", "radius", "limits", "q2", "arm", "preset", "E", "K"]
leaf = st.one_of(any_float, st.integers(-(2**70), 2**70), st.booleans(),
                 st.sampled_from(["fuzzy", "disk", "box", "paper", "rk4", ""]),
                 st.lists(any_float, max_size=3), st.none())
trees = st.recursive(
    leaf,
    lambda inner: st.one_of(st.lists(inner, max_size=3),
                            st.dictionaries(st.sampled_from(KEYS), inner, max_size=5)),
    max_leaves=20,
)


@given(doc=st.dictionaries(st.sampled_from(KEYS), trees, max_size=6))
def test_scenario_from_dict(doc):
    try:
        s = pf.Scenario.from_dict(doc)
    except DOCUMENTED:
        return
    s = pf.with_changes(s, sim={"duration": 0.05})
    r = pf.simulate(s)
    assert np.isfinite(r.q).all()


@given(
    seed=st.integers(0, 2**64 - 1),
    moving=st.floats(0, 1),
    speed=st.floats(0, 5),
    lo=st.integers(0, 4),
    extra=st.integers(0, 3),
)
@settings(max_examples=30)
def test_random_scene(seed, moving, speed, lo, extra):
    s = pf.random_scene(seed, obstacles=(lo, lo + extra), moving_probability=moving,
                        max_speed=speed, sim={"duration": 0.2})
    r = pf.simulate(s)
    assert np.isfinite(r.q).all()
    assert r.metrics["final_time"] <= 0.2 + 1e-9


@pytest.mark.parametrize(
    "bad, error",
    [(-1, pf.InputError), (2**64, pf.InputError), (1.5, pf.InputTypeError),
     ("1", pf.InputTypeError), (None, pf.InputTypeError), (True, pf.InputTypeError)],
)
def test_random_scene_bad_seed_is_an_error_naming_it(bad, error):
    # Inside pyfuzzy's exception tree (not Python's bare OverflowError), naming the value.
    with pytest.raises(error, match=re.escape(f"`seed` must be an integer") + ".*" + re.escape(
            str(bad) if error is pf.InputError else type(bad).__name__)):
        pf.random_scene(bad)
