"""The README's Python API as a user calls it, checked twice by `make typecheck`:

1. ``mypy --strict`` (tests/typecheck/mypy.ini) against the stubs in python/pyfuzzy: every
   result is bound to an annotated module-level name, so a stub that returns the wrong
   type fails here; ``assert_type`` pins the float-in/float-out and array-in/array-out
   overloads (an annotation alone would also accept ``Any``); the ``TYPE_CHECKING`` block
   at the end lists misuses the stubs must reject (``warn_unused_ignores`` fails the run
   if one of them starts to type-check).
2. run with the installed wheel: the same annotations are then checked against the
   runtime values (``_check_annotations``), which stubtest cannot do for return types.

Not a pytest module (no ``test_`` prefix); run it with ``make typecheck``.
"""

import collections.abc
import tempfile
import types
import typing
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, assert_type

import numpy as np
import numpy.typing as npt

import pyfuzzy as pf
import pyfuzzy._native as native

F64 = npt.NDArray[np.float64]
REPO = Path(__file__).resolve().parents[2]
rng = np.random.default_rng(1)

# --------------------------------------------------------------------------- fuzzy_core

fis: pf.PaperFis = pf.paper_fis(E=1.5, Dm=0.05, Df=0.15)
fis_float: float = assert_type(fis.evaluate(0.3, -0.02), float)
fis_int_args: float = fis.evaluate(1, 0)
fis_broadcast: F64 = assert_type(
    fis.evaluate(np.linspace(-2, 2, 5)[:, None], np.array([-0.1, -0.0, 0.0, 0.1])), F64
)
fis_mixed: F64 = assert_type(fis.evaluate(0.3, np.array([-0.1, 0.1])), F64)
fis_list: F64 = fis.evaluate([0.1, 0.2], 0.0)
fis_full: float = assert_type(fis.evaluate_full(0.3, -0.02), float)
fis_full_arr: F64 = fis.evaluate_full(np.linspace(-1.0, 1.0, 3), 0.1)
fis_weights: F64 = fis.firing_strengths(0.3, -0.02)
fis_unsensed: float = assert_type(fis.evaluate_unsensed(0.3), float)
fis_unsensed_arr: F64 = assert_type(fis.evaluate_unsensed(np.linspace(-1.0, 1.0, 3)), F64)
fis_eval: pf.Evaluation = fis.evaluate_with_weights(0.3, -0.02)
fis_eval_output: float = fis_eval.output
fis_eval_fired: bool = fis_eval.fired
fis_e_labels: list[str] = fis.e_labels
fis_table: F64 = fis.table
fis_peaks: tuple[F64, F64] = fis.peaks
fis_as_grid: pf.SugenoGrid = fis.to_grid()
fis_direct: pf.PaperFis = pf.PaperFis(1.5, 0.05, 0.15, fallback=0.0)

grid = pf.SugenoGrid(
    [pf.LeftShoulder(-1, 0), pf.Triangle(-1, 0, 1), pf.RightShoulder(0, 1)],
    [pf.Gaussian(0, 0.5)],
    [[-1.0], [0.0], [1.0]],
    fallback=0.0,
)
grid_checked: float | None = grid.evaluate_checked(5.0, 3.0)
grid_float: float = assert_type(grid.evaluate(0.5, 0.0), float)
grid_arr: F64 = assert_type(grid.evaluate(np.linspace(-1.0, 1.0, 4), 0.0), F64)
grid_shape: tuple[int, int] = grid.shape
grid_sets: list[pf.Membership] = grid.sets_a

tri: pf.Membership = pf.Triangle(-1, 0, 1)
tri_float: float = assert_type(tri(0.3), float)
tri_arr: F64 = assert_type(tri(np.linspace(-1.0, 1.0, 5)), F64)
tri_eval: float = assert_type(tri.evaluate(0.3), float)
tri_support: tuple[float, float] = tri.support
trap: pf.Trapezoid = pf.Membership.trapezoid(0, 1, 2, 3)
single: pf.Singleton = pf.Singleton(0.5)

rules = pf.RuleList(
    [[pf.LeftShoulder(-1, 0), pf.RightShoulder(0, 1)], [pf.Gaussian(0, 0.5)]],
    [([0, 0], -1.0), ([1, None], 1.0)],
    tnorm="min",
)
rules_float: float = assert_type(rules.evaluate(0.3, 0.1), float)
rules_any: float | F64 = rules.evaluate(np.linspace(-1.0, 1.0, 3), 0.1)
rules_n: int = rules.n_inputs

grid_max_sets: int = pf.GRID_MAX_SETS
paper_kd: list[float] = pf.PAPER_KD

# --------------------------------------------------------------------------- the arm

arm: pf.TwoLinkArm = pf.TwoLinkArm.paper()
arm_physical: pf.TwoLinkArm = pf.TwoLinkArm.from_physical(masses=(10.0, 8.0), lengths=(0.9, 0.9))
q_one = np.array([1.0, 0.3])
q_many: F64 = rng.uniform(-3, 3, (100, 2))
qddot: F64 = arm.forward_dynamics(q=(1.0, 0.3), qdot=(0, 0), tau=(0, 0))
qddot_many: F64 = arm.forward_dynamics(q_many, q_many, np.zeros((100, 2)))
tips: F64 = arm.tip(q_many)
tip_one: F64 = arm.tip(q_one)
mass_one: F64 = arm.mass_matrix(q_one)
mass_many: F64 = arm.mass_matrix(q_many)
gravity_many: F64 = arm.gravity(q_many)
jacobian: F64 = arm.tip_jacobian(q_one)
segments: F64 = arm.link_segments(q_one)
point: F64 = arm.point_on_link(q_many, 1, 0.5)
kinetic_one: float = assert_type(arm.kinetic_energy((1.0, 0.3), (0.1, 0.0)), float)
kinetic_many: float | F64 = assert_type(arm.kinetic_energy(q_many, q_many), float | F64)
potential_one: float = arm.potential_energy([1.0, 0.3])
energies: F64 = arm.energies(q_many, q_many)
step_out: tuple[F64, F64] = arm.step(q_one, (0, 0), (0, 0), 1e-3)
step_euler: tuple[F64, F64] = arm.step(q_one, (0, 0), (0, 0), 1e-3, integrator="semi_implicit_euler")
arm_lengths: tuple[float, float] = arm.lengths
arm_reach: float = arm.reach
arm_limits: tuple[float, float] | None = arm.torque_limits
arm_limited: pf.TwoLinkArm = arm.with_torque_limits((100.0, 50.0)).with_radius(0.05)
arm_coefficients: dict[str, float] = arm.coefficients
arm_equal: bool = arm == pf.TwoLinkArm.paper()

# --------------------------------------------------------------------------- obstacles

rising = pf.Motion.constant_velocity((0.0, 0.3))
obstacles: list[pf.Obstacle] = [
    pf.Box((1.3, 0.5), (0.25, 0.08)),
    pf.Disk((-0.5, -2.6), 0.12, motion=rising),
]
polygon = pf.Polygon([(0.0, 0.0), (0.2, 0.0), (0.0, 0.2)], center=(1.0, 1.0))
circling: pf.Motion = pf.Motion.circular((0.0, 0.0), 0.5, 1.0)
waypoints: pf.Motion = pf.Motion.waypoints([0.0, 1.0], [(0.0, 0.0), (1.0, 1.0)])
motion_kind: str = rising.kind
motion_params: dict[str, Any] = rising.params
disk_at: F64 = obstacles[1].position_at(1.0)
disk_track: F64 = obstacles[1].position_at(np.linspace(0.0, 5.0, 6))
disk_radius: float | None = obstacles[1].radius
box_half_extents: F64 | None = obstacles[0].half_extents
moved: pf.Obstacle = polygon.with_motion(circling)
separation: pf.Separation = obstacles[0].point_separation((0.0, 0.0))
separation_distance: float = separation.distance
separation_normal: F64 = separation.normal

distances: pf.LinkDistances = arm.link_distances((1.0, 0.3), obstacles, t=0.0, approach=0.15)
distances_d: F64 = distances.d
distances_joints: list[pf.JointDistance | None] = distances.joints
sensed: list[pf.LinkProximity | None] = arm.sense(q_one, obstacles)
link_clearances: F64 = arm.link_clearances(q_one, obstacles)
tip_clearance: float = arm.tip_clearance(q_one, obstacles, t=1.0)

# --------------------------------------------------------------------------- controllers

ctrl = pf.FuzzyController(arm, E=(1.5, 3.0), K=(15, 70), Dm=(0.05, 0.2), Df=(0.15, 0.35))
tau: F64 = ctrl.torque(q=(1.0, 0.3), qdot=(0, 0), q_goal=(-1.0, 0.3), t=0.0, obstacles=obstacles)
control: pf.ControlOutput = ctrl.control((1.0, 0.3), (0, 0), (-1.0, 0.3), 0.0, obstacles)
control_tau: F64 = control.tau
control_potential: float | None = control.potential
rule_bases: list[pf.PaperFis] = ctrl.rule_bases
fuzzy_tau: F64 = ctrl.fuzzy_torque((0.1, 0.2), [None, 0.1])
reactive: pf.FuzzyReactive = pf.FuzzyReactive()
pd = pf.PdGravity(kp=(100.0, 50.0), kd=(8.0, 15.0))
khatib = pf.Khatib(kp=(100.0, 50.0), kd=(8.0, 15.0), eta=0.5, rho0=0.3, rho_min=0.01)
harmonic = pf.Harmonic(obstacles, (-1.0, 0.3), kd=(8.0, 15.0))
controllers: list[pf.Controller] = [ctrl, pd, khatib, harmonic]
controller_names: list[str] = [c.name for c in controllers]
controller_gains: dict[str, Any] = pd.gains
pd_potential: float = pd.goal_potential((1.0, 0.3), (-1.0, 0.3))
harmonic_potential: float = harmonic.potential((1.0, 0.3))
harmonic_panels: int = harmonic.panel_count

# --------------------------------------------------------------------------- scenarios

scn: pf.Scenario = pf.load_scenario(REPO / "scenarios" / "paper_case2.toml")
case2: pf.Scenario = pf.paper_scenario("2")
res: pf.SimResult = pf.simulate(scn)
res_t: F64 = res.t
res_q: F64 = res.q
res_tau: F64 = res.tau
res_e: F64 = res.e
res_d: F64 = res.d
res_tip: F64 = res.tip
res_tip_clearance: F64 = res.tip_clearance
res_clearances: F64 = res.clearances
res_V: F64 = res.V
res_final_q: F64 = res.final_q
res_controller: str = res.controller
res_scenario: pf.Scenario | None = res.scenario
res_len: int = len(res)
res_metrics: dict[str, Any] = res.metrics
success: bool = res.metrics["success"]
time_to_goal: float | None = res.metrics["time_to_goal"]
min_clearance: float = res.metrics["min_clearance"]
stop_reason: str = res.metrics["stop_reason"]

pd_scn: pf.Scenario = pf.with_changes(scn, replace=True, controller={"kind": "pd_gravity"})
quick: pf.Scenario = pf.with_changes(scn, sim={"duration": 2.0})
results: list[pf.SimResult] = pf.simulate_batch([scn, pd_scn], threads=2, progress=False)
scenes: list[pf.Scenario] = [pf.random_scene(seed) for seed in range(100)]
short: pf.Scenario = pf.random_scene(
    7, obstacles=(1, 3), controller="pd_gravity", sim={"duration": 1.0, "record": False}
)
shorter: pf.Scenario = pf.with_changes(short, sim={"duration": 0.5})
quiet: list[pf.SimResult] = pf.simulate_batch([short, short], threads=1, progress=False)
progress_calls: list[tuple[int, int]] = []
reported: list[pf.SimResult] = pf.simulate_batch([short], progress=lambda done, total: progress_calls.append((done, total)))
default_progress: list[pf.SimResult] = pf.simulate_batch([short, shorter])
from_file: pf.Scenario = pf.Scenario.from_file(REPO / "scenarios" / "paper_case1a.toml")

scn_name: str = scn.name
scn_source: str | None = scn.source
scn_data: dict[str, Any] = scn.data
scene_data: dict[str, Any] = scenes[0].data
scn_dict: dict[str, Any] = scn.to_dict()
scn_toml: str = scn.to_toml()
scn_goal: F64 = scn.goal
scn_obstacles: list[pf.Obstacle] = scn.obstacles
scn_controller: pf.Controller = scn.controller()
scn_sim: dict[str, Any] = scn.sim
from_toml: pf.Scenario = pf.Scenario.from_toml(scn_toml, source="round trip")
from_dict: pf.Scenario = pf.scenario_from_dict(scn_dict)
shipped: dict[str, Path] = pf.shipped_scenarios()
case1a_path: Path = pf.paper_scenario_path("1a")
paper_cases: dict[str, str] = pf.PAPER_CASES
with tempfile.TemporaryDirectory() as tmp:
    saved: Path = pf.save_scenario(scn, Path(tmp) / "case2.toml")
    reloaded: pf.Scenario = pf.load_scenario(saved)

# --------------------------------------------------------------------------- errors


def raised(call: Callable[[], object]) -> pf.PyfuzzyError:
    try:
        call()
    except pf.PyfuzzyError as err:
        return err
    raise AssertionError(f"{call} raised nothing")


fuzzy_error: pf.PyfuzzyError = raised(lambda: pf.paper_fis(E=-1.0, Dm=0.05, Df=0.15))
fuzzy_error_kind: str = fuzzy_error.kind
fuzzy_error_param: str | None = fuzzy_error.param
fuzzy_error_value: float | str | None = fuzzy_error.value
input_error: pf.PyfuzzyError = raised(lambda: arm.tip((float("nan"), 0.0)))
q_float32 = np.zeros(2, dtype=np.float32)
tip_float32: npt.NDArray[np.float64] = arm.tip(q_float32)  # any real dtype is accepted
q_complex = np.zeros(2, dtype=np.complex128)
type_error: pf.PyfuzzyError = raised(lambda: arm.tip(q_complex))  # type: ignore[arg-type]
assert type_error.value == "complex128" and type_error.param == "q"
assert isinstance(fuzzy_error, pf.FuzzyError) and isinstance(fuzzy_error, ValueError)
assert isinstance(input_error, pf.InputError)
assert isinstance(type_error, pf.InputTypeError) and isinstance(type_error, TypeError)

# --------------------------------------------------------------------------- misuse

if TYPE_CHECKING:
    # Each line must stay an error: an unused ignore fails mypy (warn_unused_ignores).
    res.t = np.zeros(3)  # type: ignore[misc]
    control.tau = np.zeros(2)  # type: ignore[misc]
    arm.tip(0.3)  # type: ignore[arg-type]
    fis.evaluate("0.3", 0.0)  # type: ignore[arg-type]
    wrong_float: float = fis.evaluate(np.zeros(3), 0.0)  # type: ignore[assignment]
    wrong_array: F64 = fis.evaluate(0.3, 0.0)  # type: ignore[assignment]
    wrong_energy: float = arm.kinetic_energy(q_many, q_many)  # type: ignore[assignment]
    pf.FuzzyController(arm, (1.5, 3.0))  # type: ignore[call-arg]
    pf.simulate([scn])  # type: ignore[arg-type]

    class MyDisk(pf.Disk):  # type: ignore[misc]
        pass

# --------------------------------------------------------------------------- runtime check


def _conforms(value: object, annotation: object) -> bool:
    """Whether ``value`` is an instance of ``annotation`` (the few forms used above)."""
    if annotation is Any:
        return True
    if annotation is None or annotation is type(None):
        return value is None
    if annotation is float:  # int is acceptable where a float is (PEP 484)
        return isinstance(value, (float, int)) and not isinstance(value, bool)
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Union or origin is types.UnionType:
        return any(_conforms(value, a) for a in args)
    if origin is np.ndarray:
        (scalar,) = typing.get_args(args[1])
        return isinstance(value, np.ndarray) and value.dtype == np.dtype(scalar)
    if origin is list:
        return isinstance(value, list) and all(_conforms(v, args[0]) for v in value)
    if origin is tuple:
        if not isinstance(value, tuple):
            return False
        if len(args) == 2 and args[1] is Ellipsis:
            return all(_conforms(v, args[0]) for v in value)
        return len(value) == len(args) and all(_conforms(v, a) for v, a in zip(value, args))
    if origin is dict:
        return isinstance(value, dict) and all(
            _conforms(k, args[0]) and _conforms(v, args[1]) for k, v in value.items()
        )
    if origin is collections.abc.Callable:
        return callable(value)
    if isinstance(annotation, type):
        return isinstance(value, annotation)
    raise TypeError(f"_conforms does not handle the annotation {annotation!r}")


def _check_annotations(names: dict[str, Any], annotations: dict[str, Any]) -> int:
    bad = [
        f"{name}: annotated {tp!r}, runtime {type(names[name]).__name__} {names[name]!r:.80}"
        for name, tp in annotations.items()
        if not _conforms(names[name], tp)
    ]
    if bad:
        raise SystemExit("runtime values disagree with the annotations:\n  " + "\n  ".join(bad))
    return len(annotations)


if __name__ == "__main__":
    # Everything the extension exports is exported by the package (its __all__ is literal).
    unexported = sorted(set(native.__all__) - set(pf.__all__))
    if unexported:
        raise SystemExit(f"pyfuzzy.__all__ lacks these names of pyfuzzy._native.__all__: {unexported}")
    checked = _check_annotations(globals(), __annotations__)
    print(f"readme_api: {checked} annotated results match the runtime")
