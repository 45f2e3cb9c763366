"""Bad input gives a clear exception of the pyfuzzy tree, naming the offending value:
never a panic, a crash or a silent NaN."""

import re

import numpy as np
import pytest

import pyfuzzy as pf


def test_exception_tree():
    assert issubclass(pf.FuzzyError, pf.PyfuzzyError) and issubclass(pf.FuzzyError, ValueError)
    assert issubclass(pf.ArmError, pf.PyfuzzyError) and issubclass(pf.ArmError, ValueError)
    assert issubclass(pf.ScenarioError, pf.PyfuzzyError) and issubclass(pf.ScenarioError, ValueError)
    assert issubclass(pf.InputError, pf.PyfuzzyError) and issubclass(pf.InputError, ValueError)
    assert issubclass(pf.InputTypeError, pf.PyfuzzyError) and issubclass(pf.InputTypeError, TypeError)
    assert pf.FuzzyError.__module__ == "pyfuzzy"


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_fis_rejects_non_finite(fis, bad):
    with pytest.raises(pf.InputError, match="`e` must be finite"):
        fis.evaluate(bad, 0.1)
    with pytest.raises(pf.InputError, match=r"`d\[1, 0\]`"):
        fis.evaluate(0.1, np.array([[0.1], [bad]]))
    with pytest.raises(pf.InputError):
        fis.evaluate_full(0.2, bad)
    with pytest.raises(pf.InputError):
        fis.evaluate_unsensed(bad)
    with pytest.raises(pf.InputError):
        fis.firing_strengths(bad, 0.0)
    with pytest.raises(pf.InputError):
        pf.Triangle(-1, 0, 1)(np.array([0.0, bad]))


def test_fis_error_attributes(fis):
    with pytest.raises(pf.InputError) as info:
        fis.evaluate(np.array([0.0, 1.0, np.nan]), 0.0)
    assert info.value.param == "e" and np.isnan(info.value.value)
    assert "e[2]" in str(info.value)


def test_fis_rejects_wrong_dtypes_and_types(fis):
    with pytest.raises(pf.InputTypeError, match="complex128"):
        fis.evaluate(np.array([1, 2], dtype=complex), 0.0)
    with pytest.raises(pf.InputTypeError, match="bool"):
        fis.evaluate(np.zeros(3, dtype=bool), 0.0)
    with pytest.raises(TypeError):
        fis.evaluate("abc", 0.0)
    with pytest.raises(TypeError):
        fis.evaluate(None, 0.0)
    with pytest.raises(pf.InputError, match="broadcast"):
        fis.evaluate(np.zeros(3), np.zeros(4))
    with pytest.raises(pf.InputError):
        fis.evaluate([[0.1, 0.2], [0.3]], 0.0)  # ragged


@pytest.mark.parametrize(
    "args, param",
    [((0.0, 0.05, 0.15), "E"), ((-1.0, 0.05, 0.15), "E"), ((np.nan, 0.05, 0.15), "E"),
     ((1.5, 0.0, 0.15), "Dm"), ((1.5, 0.2, 0.1), "Df"), ((1.5, 0.05, np.inf), "Df")],
)
def test_paper_fis_bad_parameters(args, param):
    with pytest.raises(pf.FuzzyError) as info:
        pf.paper_fis(*args)
    assert info.value.param == param
    assert param in str(info.value)


def test_membership_bad_parameters():
    with pytest.raises(pf.FuzzyError, match="`b`"):
        pf.Triangle(0.0, -1.0, 1.0)  # unsorted breakpoints
    with pytest.raises(pf.FuzzyError, match="zero-width"):
        pf.Triangle(1.0, 1.0, 1.0)
    with pytest.raises(pf.FuzzyError, match="`c`"):
        pf.Trapezoid(0.0, 1.0, 3.0, 2.0)
    with pytest.raises(pf.FuzzyError, match="sigma"):
        pf.Gaussian(0.0, 0.0)
    with pytest.raises(pf.FuzzyError, match="finite"):
        pf.LeftShoulder(np.nan, 1.0)
    with pytest.raises(pf.FuzzyError):
        pf.Singleton(np.inf)


def test_grid_bad_tables():
    s = [pf.Triangle(-1, 0, 1), pf.Triangle(0, 1, 2)]
    with pytest.raises(pf.InputError, match="shape"):
        pf.SugenoGrid(s, s, [[1.0, 2.0, 3.0], [1.0, 2.0, 3.0]])
    with pytest.raises(pf.InputError):
        pf.SugenoGrid(s, s, [[1.0, 2.0], [3.0]])  # ragged
    with pytest.raises(pf.InputError, match="empty"):
        pf.SugenoGrid(s, s, np.zeros((0, 2)))
    with pytest.raises(pf.InputError, match="finite"):
        pf.SugenoGrid(s, s, [[1.0, np.nan], [0.0, 0.0]])
    with pytest.raises((pf.FuzzyError, pf.InputError), match="empty"):
        pf.SugenoGrid([], s, np.zeros((0, 2)))
    with pytest.raises(pf.InputTypeError, match=r"sets_b\[1\]"):
        pf.SugenoGrid(s, [s[0], 3.0], np.zeros((2, 2)))
    ten = [pf.Gaussian(float(i), 1.0) for i in range(10)]
    with pytest.raises(pf.FuzzyError, match="capacity"):
        pf.SugenoGrid(ten, s, np.zeros((10, 2)))


def test_rule_list_bad_rules():
    sets = [[pf.Triangle(-1, 0, 1)], [pf.Triangle(-1, 0, 1)]]
    with pytest.raises(pf.FuzzyError, match="rule 0"):
        pf.RuleList(sets, [((0, 3), 1.0)])
    with pytest.raises(pf.InputError, match="antecedent"):
        pf.RuleList(sets, [((0,), 1.0)])
    with pytest.raises(pf.FuzzyError, match="empty"):
        pf.RuleList(sets, [])
    with pytest.raises(pf.InputError, match="tnorm"):
        pf.RuleList(sets, [((0, 0), 1.0)], tnorm="max")
    with pytest.raises(pf.InputError, match="finite"):
        pf.RuleList(sets, [((0, 0), np.nan)])
    with pytest.raises(TypeError):
        pf.RuleList(sets, [((0, 0), 1.0)]).evaluate(0.0)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_arm_rejects_non_finite_inputs(arm, bad):
    with pytest.raises(pf.InputError, match=r"`q\[1\]`"):
        arm.forward_dynamics((0.0, bad), (0.0, 0.0), (0.0, 0.0))
    with pytest.raises(pf.InputError, match=r"`tau"):
        arm.forward_dynamics(np.zeros((3, 2)), np.zeros((3, 2)), np.array([[0.0, 0.0], [bad, 0.0], [0.0, 0.0]]))
    with pytest.raises(pf.InputError):
        arm.mass_matrix(np.array([bad, 0.0]))


def test_arm_rejects_wrong_shapes(arm):
    with pytest.raises(pf.InputError, match=r"\(\.\.\., 2\)"):
        arm.mass_matrix(np.zeros(3))
    with pytest.raises(pf.InputError, match="broadcast"):
        arm.forward_dynamics(np.zeros((3, 2)), np.zeros((4, 2)), np.zeros(2))
    with pytest.raises(pf.InputTypeError):
        arm.tip(np.zeros(2, dtype=np.complex64))
    with pytest.raises(TypeError):
        arm.tip("q")


@pytest.mark.parametrize(
    "kwargs, param",
    [(dict(masses=(-1.0, 1.0), lengths=(1.0, 1.0)), "masses[0]"),
     (dict(masses=(1.0, 1.0), lengths=(1.0, 0.0)), "lengths[1]"),
     (dict(masses=(1.0, 1.0), lengths=(1.0, 1.0), com=(0.5, 2.0)), "com[1]"),
     (dict(masses=(1.0, 1.0), lengths=(1.0, 1.0), friction=(-0.1, 0.0)), "friction[0]"),
     (dict(masses=(1.0, 1.0), lengths=(1.0, 1.0), gravity=np.nan), "gravity")],
)
def test_from_physical_bad_parameters(kwargs, param):
    with pytest.raises(pf.ArmError) as info:
        pf.TwoLinkArm.from_physical(**kwargs)
    assert info.value.param == param and param in str(info.value)


def test_arm_setters_reject(arm):
    with pytest.raises(pf.ArmError, match="radius"):
        arm.with_radius(-1.0)
    with pytest.raises(pf.ArmError, match="torque_limits"):
        arm.with_torque_limits((0.0, 1.0))
    with pytest.raises(pf.ArmError, match="integrator"):
        arm.step((0, 0), (0, 0), (0, 0), 1e-3, integrator="euler")
    with pytest.raises(pf.InputError, match="`h`"):
        arm.step((0, 0), (0, 0), (0, 0), -1e-3)


def test_obstacles_reject():
    with pytest.raises(pf.ArmError, match="radius"):
        pf.Disk((0, 0), -0.1)
    with pytest.raises(pf.InputError, match=r"center\[0\]"):
        pf.Disk((np.nan, 0), 0.1)
    with pytest.raises(pf.ArmError, match="convex"):
        pf.Polygon([[0, 0], [0, 1], [1, 0]])  # clockwise
    with pytest.raises(pf.ArmError, match="at least 3"):
        pf.Polygon([[0, 0], [1, 0]])
    with pytest.raises(pf.InputError, match=r"\(n, 2\)"):
        pf.Polygon([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(pf.ArmError, match="increasing"):
        pf.Motion.waypoints([0.0, 0.0], [[0, 0], [1, 1]])
    with pytest.raises(pf.InputTypeError, match="Motion"):
        pf.Disk((0, 0), 0.1, motion="fast")
    with pytest.raises(pf.InputTypeError, match=r"obstacles\[1\]"):
        pf.TwoLinkArm.paper().link_distances((0, 0), [pf.Disk((1, 1), 0.1), "rock"])


def test_controllers_reject_bad_gains_and_inputs():
    with pytest.raises(pf.ArmError, match="Df|d_far"):
        pf.FuzzyController(Dm=0.3, Df=0.2)
    with pytest.raises(pf.ArmError, match="kd"):
        pf.PdGravity(kd=-1.0)
    with pytest.raises(pf.ArmError, match="rho0"):
        pf.Khatib(rho0=0.01, rho_min=0.02)
    with pytest.raises(pf.InputError, match="`E`"):
        pf.FuzzyController(E=np.nan)
    c = pf.FuzzyController()
    with pytest.raises(pf.InputError, match=r"`qdot\[0\]`"):
        c.torque((0, 0), (np.nan, 0), (1, 1))
    with pytest.raises(pf.InputError, match="`t`"):
        c.torque((0, 0), (0, 0), (1, 1), t=np.inf)
    with pytest.raises(pf.InputError, match="shape|entries"):
        c.torque((0, 0, 0), (0, 0), (1, 1))


def _write(tmp_path, text, name="bad.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BASE = """
[controller]
kind = "fuzzy"
[start]
q = [1.0, 0.3]
[goal]
q = [-1.0, 0.3]
"""


def test_scenario_unknown_key_names_file_and_key(tmp_path):
    p = _write(tmp_path, BASE + "[sim]\nduraton = 3.0\n")
    with pytest.raises(pf.ScenarioError) as info:
        pf.load_scenario(p)
    msg = str(info.value)
    assert str(p) in msg and "sim" in msg and "duraton" in msg


def test_scenario_bad_value_names_key(tmp_path):
    p = _write(tmp_path, BASE + '[[obstacles]]\nshape = "disk"\ncenter = [0.0, 2.0]\nradius = -1.0\n')
    with pytest.raises(pf.ScenarioError) as info:
        pf.load_scenario(p)
    assert "obstacles[0].radius" in str(info.value) and info.value.param == "obstacles[0].radius"


def test_scenario_wrong_type_and_missing_key(tmp_path):
    with pytest.raises(pf.ScenarioError, match=r"start\.q"):
        pf.load_scenario(_write(tmp_path, BASE.replace("q = [1.0, 0.3]", 'q = "up"')))
    with pytest.raises(pf.ScenarioError, match="goal"):
        pf.load_scenario(_write(tmp_path, BASE.replace("[goal]\nq = [-1.0, 0.3]\n", "")))
    with pytest.raises(pf.ScenarioError, match="kind"):
        pf.load_scenario(_write(tmp_path, BASE.replace('"fuzzy"', '"magic"')))


def test_scenario_syntax_and_io_errors(tmp_path):
    with pytest.raises(pf.ScenarioError, match="invalid TOML"):
        pf.load_scenario(_write(tmp_path, "[controller\nkind = 1"))
    with pytest.raises(pf.ScenarioError, match="cannot read"):
        pf.load_scenario(tmp_path / "missing.toml")
    with pytest.raises(pf.ScenarioError, match="line"):
        pf.Scenario.from_toml("a = ", source="inline")


def test_scenario_nan_and_overlap(tmp_path):
    with pytest.raises(pf.ScenarioError, match="start.q"):
        pf.scenario_from_dict({"controller": {"kind": "fuzzy"}, "start": {"q": [float("nan"), 0.0]},
                               "goal": {"q": [0.0, 0.0]}})
    with pytest.raises(pf.ScenarioError, match="overlaps"):
        pf.scenario_from_dict({"controller": {"kind": "fuzzy"}, "start": {"q": [0.0, 0.0]},
                               "goal": {"q": [1.0, 0.0]},
                               "obstacles": [{"shape": "disk", "center": [0.0, -1.0], "radius": 0.2}]})
    with pytest.raises(pf.ScenarioError, match="unsupported"):
        pf.scenario_from_dict({"controller": {"kind": "fuzzy"}, "start": {"q": [0.0, object()]},
                               "goal": {"q": [1.0, 0.0]}})


def test_simulate_rejects_non_scenarios():
    with pytest.raises(TypeError):
        pf.simulate("paper_case1a.toml")
    with pytest.raises(TypeError, match=r"scenarios\[1\]"):
        pf.simulate_batch([pf.paper_scenario("1b"), 3], progress=False)
    with pytest.raises(pf.InputError, match="threads"):
        pf.simulate_batch([pf.paper_scenario("1b")], threads=0, progress=False)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"box_probability": 1.5}, "box_probability"),
        ({"moving_probability": float("nan")}, "moving_probability"),
        ({"obstacles": (3, 2)}, "obstacles[0]"),
        ({"disk_radius": (0.3, 0.1)}, "disk_radius[0]"),
        ({"max_speed": -1.0}, "max_speed"),
    ],
)
def test_random_scene_rejects_bad_settings_naming_them(kwargs, name):
    with pytest.raises(pf.ArmError, match=re.escape(name)):
        pf.random_scene(1, **kwargs)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: pf.random_scene(1, obstacles=(-1, 3)), "obstacles[0]"),
        (lambda: pf.random_scene(1, obstacles=(1, 2**70)), "obstacles[1]"),
        (lambda: pf.random_scene(1, max_attempts=-5), "max_attempts"),
        (lambda: pf.Harmonic([], (0.0, 0.0), grid=-3), "grid"),
    ],
)
def test_negative_or_huge_counts_are_input_errors_naming_them(call, name):
    with pytest.raises(pf.InputError, match=re.escape(f"`{name}` must be an integer in [0, ")):
        call()


def test_counts_accept_numpy_integers_and_reject_floats():
    a = pf.random_scene(np.int64(4), obstacles=(np.int32(1), 2), max_attempts=np.uint16(50))
    b = pf.random_scene(4, obstacles=(1, 2), max_attempts=50)
    assert a.to_dict() == b.to_dict()
    with pytest.raises(pf.InputTypeError, match="`max_attempts` must be an integer, got float"):
        pf.random_scene(1, max_attempts=50.0)


def test_arm_results_that_overflow_raise_instead_of_returning_inf():
    arm = pf.TwoLinkArm.paper()
    with pytest.raises(pf.InputError, match="not finite"):
        arm.forward_dynamics((0.1, 0.2), (1e200, 0.0), (0.0, 0.0))
    with pytest.raises(pf.InputError, match="not finite"):
        arm.kinetic_energy(np.array([[0.1, 0.2]] * 3), np.array([[1e200, 0.0]] * 3))


# -- arrays of any real dtype (issue 13 "Arrays") ---------------------------------------------

#: Real dtypes numpy casts to float64 safely: accepted, converted exactly as astype does.
ACCEPTED_DTYPES = [np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32,
                   np.uint64, np.float16, np.float32, np.float64]
#: Refused with an InputTypeError naming the argument and the dtype.
REFUSED_DTYPES = [np.bool_, np.complex64, np.complex128, object, np.longdouble, "U3",
                  "datetime64[s]", "timedelta64[s]"]


@pytest.mark.parametrize("dtype", ACCEPTED_DTYPES)
def test_real_dtypes_are_accepted_and_agree_with_float64(dtype):
    arm, fis = pf.TwoLinkArm.paper(), pf.paper_fis(1.5, 0.05, 0.15)
    q = np.array([[0, 1], [2, 3]], dtype=dtype)
    qf = q.astype(np.float64)
    np.testing.assert_array_equal(arm.mass_matrix(q), arm.mass_matrix(qf))
    np.testing.assert_array_equal(arm.tip(q[0]), arm.tip(qf[0]))
    np.testing.assert_array_equal(fis.evaluate(q[:, 0], q[:, 1]), fis.evaluate(qf[:, 0], qf[:, 1]))
    a = arm.step(q[0], q[1], q[0], 0.001)
    b = arm.step(qf[0], qf[1], qf[0], 0.001)
    np.testing.assert_array_equal(a, b)
    assert pf.Disk(q[1], 1).center.tolist() == [2.0, 3.0]
    m = pf.Motion.waypoints(np.array([0, 1], dtype=dtype), q)
    np.testing.assert_array_equal(m.position_at(qf[0], 0.5), [1.0, 2.0])
    c = pf.PdGravity()
    np.testing.assert_array_equal(c.torque(q[0], q[0], q[1]), c.torque(qf[0], qf[0], qf[1]))


@pytest.mark.parametrize("dtype", REFUSED_DTYPES)
def test_non_real_dtypes_are_refused_naming_argument_and_dtype(dtype):
    bad = np.zeros(2, dtype=dtype)
    for call in (lambda: pf.TwoLinkArm.paper().tip(bad),
                 lambda: pf.TwoLinkArm.paper().step((0, 0), bad, (0, 0), 0.001),
                 lambda: pf.Disk(bad, 0.1)):
        with pytest.raises(pf.InputTypeError) as info:
            call()
        e = info.value
        assert e.param in ("q", "qdot", "center"), e.param
        assert e.value == str(np.dtype(dtype)), (e.value, str(e))
        assert "bool, complex, object" in str(e)


@pytest.mark.parametrize("bad", [[True, False], (np.True_, 0.0), [0.0, True]])
def test_booleans_are_not_numbers_in_pairs(bad):
    with pytest.raises(pf.InputTypeError) as info:
        pf.TwoLinkArm.paper().mass_matrix(bad)
    assert info.value.param.startswith("q") and info.value.value == "bool"


# -- float arguments typed in the signature (issue 17 item 10) ---------------------------------

@pytest.mark.parametrize("call, param, cls", [
    (lambda: pf.TwoLinkArm.paper().link_clearances((0, 0), [], t="x"), "t", pf.InputTypeError),
    (lambda: pf.TwoLinkArm.paper().tip_clearance((0, 0), [], t=10**400), "t", pf.InputError),
    (lambda: pf.TwoLinkArm.paper().sense((0, 0), [], sensing_range="far"),
     "sensing_range", pf.InputTypeError),
    (lambda: pf.TwoLinkArm.paper().with_gravity(True), "g", pf.InputTypeError),
    (lambda: pf.TwoLinkArm.paper().point_on_link((0, 0), 10**400, 0.5), "link", pf.InputError),
    (lambda: pf.TwoLinkArm.paper().point_on_link((0, 0), 1, "s"), "s", pf.InputTypeError),
    (lambda: pf.Disk((0, 0), True), "radius", pf.InputTypeError),
    (lambda: pf.Disk((0, 0), -(10**400)), "radius", pf.InputError),
    (lambda: pf.Motion.circular((0, 0), 1.0, "fast"), "angular_velocity", pf.InputTypeError),
    (lambda: pf.Membership.triangle(10**400, 1, 2), "a", pf.InputError),
    (lambda: pf.paper_fis("1.5", 0.05, 0.15), "E", pf.InputTypeError),
    (lambda: pf.paper_fis(1.5, 0.05, 0.15).evaluate(True, 0.1), "e", pf.InputTypeError),
    (lambda: pf.PdGravity().torque((0, 0), (0, 0), (1, 1), t="now"), "t", pf.InputTypeError),
    (lambda: pf.PdGravity().control((0, 0), (0, 0), (1, 1), sensing_range=10**400 * -1),
     "sensing_range", pf.InputError),
])
def test_float_arguments_raise_documented_errors_with_param_and_value(call, param, cls):
    with pytest.raises(pf.PyfuzzyError) as info:
        call()
    e = info.value
    assert type(e) is cls, (type(e), str(e))
    assert e.param == param and e.value is not None, (e.param, e.value, str(e))


# -- batched controller torque (issue 13 "Arrays") ---------------------------------------------

@pytest.mark.parametrize("make", [lambda: pf.FuzzyController(), lambda: pf.PdGravity(),
                                  lambda: pf.Khatib()])
def test_controller_torque_batches_like_the_arm_methods(make):
    c = make()
    obs = [pf.Disk((1.0, 0.6), 0.1)]
    rng = np.random.default_rng(3)
    q = rng.uniform(-1, 1, (4, 1, 2))
    qdot = rng.uniform(-1, 1, (1, 3, 2))
    goal = np.array([-1.0, 0.3])
    out = c.torque(q, qdot, goal, 0.5, obs)
    assert out.shape == (4, 3, 2) and out.dtype == np.float64
    for i in range(4):
        for j in range(3):
            # each element is an independent tick, bit-identical to the unbatched call
            np.testing.assert_array_equal(out[i, j], c.torque(q[i, 0], qdot[0, j], goal, 0.5, obs))
    assert c.torque((0.1, 0.2), (0, 0), goal).shape == (2,)
    with pytest.raises(pf.InputError) as info:
        c.torque(np.zeros((3, 2)), np.zeros((4, 2)), goal)
    assert "broadcast" in str(info.value)
    with pytest.raises(pf.InputError) as info:
        c.torque(np.zeros((3, 3)), (0, 0), goal)
    assert info.value.param == "q"
    with pytest.raises(pf.InputError) as info:
        c.torque(np.array([[0.0, np.nan]]), (0, 0), goal)
    assert info.value.param == "q"


def test_scenario_errors_carry_the_refused_number():
    # issue 17 item 10: ScenarioError.value was always None.
    s = pf.paper_scenario("1a").to_dict()
    s["limits"] = {"q2": {"min": -1.0, "max": 0.1}}
    with pytest.raises(pf.ScenarioError) as info:
        pf.scenario_from_dict(s)
    assert info.value.param == "start.q[1]" and info.value.value == 0.3
    s = pf.paper_scenario("1a").to_dict()
    s["arm"] = {"lengths": [1e155, 1e155]}
    with pytest.raises(pf.ScenarioError) as info:
        pf.scenario_from_dict(s)
    assert info.value.param == "arm.lengths[0]" and info.value.value == 1e155
    with pytest.raises(pf.ScenarioError) as info:
        pf.Scenario.from_toml("a = 1\nb = = 2\n")
    assert info.value.kind == "Syntax" and info.value.value == 2.0


def test_an_unknown_paper_case_is_an_input_error_naming_it():
    with pytest.raises(pf.InputError) as info:
        pf.paper_scenario(5)
    assert info.value.param == "case" and info.value.value == 5.0
