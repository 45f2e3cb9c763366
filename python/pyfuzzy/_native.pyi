"""Type stubs of the Rust extension module ``pyfuzzy._native`` (PyO3 bindings of
fuzzy_core and arm_dyn). Units SI; frames and signs as in docs/design.md section 1.

Array arguments accept floats, tuples/lists or numpy arrays of any layout and of any real
dtype numpy casts to float64 safely (int8..int64, uint8..uint64, float16, float32,
float64); bool, complex, object, string, datetime and float128 arrays (and bool scalars)
raise InputTypeError, NaN/inf raise InputError, and so does a result that overflows for
finite inputs (e.g. qdot = 1e200). Bad random_scene settings raise ArmError
naming the setting.

Every class pickles and deep-copies (``__reduce__``: its description in the scenario
schema, or for the fuzzy classes its constructor arguments) and compares with ``==`` by
value; those are unhashable (``__hash__ = None``) except the memberships.
"""

import os
import pathlib
from typing import Any, Callable, ClassVar, Iterable, Literal, Mapping, Sequence, TypedDict, final, overload

from typing_extensions import Self, disjoint_base

import numpy as np
import numpy.typing as npt

# The module's runtime __all__ (PyO3 fills it in registration order); stubtest compares them.
__all__ = [
    "PyfuzzyError",
    "FuzzyError",
    "ArmError",
    "ScenarioError",
    "InputError",
    "InputTypeError",
    "Membership",
    "Triangle",
    "Trapezoid",
    "LeftShoulder",
    "RightShoulder",
    "Singleton",
    "Gaussian",
    "Evaluation",
    "SugenoGrid",
    "RuleList",
    "PaperFis",
    "paper_fis",
    "GRID_MAX_SETS",
    "RULES_MAX_INPUTS",
    "RULES_MAX_SETS",
    "RULES_MAX_RULES",
    "TwoLinkArm",
    "PAPER_KD",
    "PAPER_GRAVITY",
    "Motion",
    "Obstacle",
    "Disk",
    "Box",
    "Polygon",
    "Separation",
    "LinkProximity",
    "JointDistance",
    "LinkDistances",
    "ControlOutput",
    "Controller",
    "FuzzyController",
    "PdGravity",
    "Khatib",
    "Harmonic",
    "FuzzyReactive",
    "SafetyFilter",
    "Scenario",
    "SimResult",
    "simulate",
    "simulate_batch",
    "random_scene",
    "Engine",
    "load_fll",
    "load_fis",
]

FloatArray = npt.NDArray[np.float64]
# Arguments: any real dtype numpy casts to float64 safely (module docs).
RealArray = npt.NDArray[np.floating[Any] | np.integer[Any]]
ArrayLike = float | Sequence[float] | Sequence[Sequence[float]] | RealArray
Vec2Like = Sequence[float] | RealArray
# Array-likes that are not a bare float: a fis returns an array for them (a 0-d numpy
# array counts as a float at runtime, which the types cannot tell apart).
_Arrays = Sequence[float] | Sequence[Sequence[float]] | RealArray
# Joint vectors of shape (2,) or batches (..., 2).
_Vec2s = _Arrays

GRID_MAX_SETS: int
RULES_MAX_INPUTS: int
RULES_MAX_SETS: int
RULES_MAX_RULES: int
PAPER_KD: list[float]
PAPER_GRAVITY: float

# --------------------------------------------------------------------------- errors

class PyfuzzyError(Exception):
    """Base of every pyfuzzy error: ``kind`` (Rust variant), ``param``, ``value``."""

    kind: str
    param: str | None
    # The offending value; for an InputTypeError the type or dtype given (e.g. "str").
    value: float | str | None

class FuzzyError(PyfuzzyError, ValueError): ...
class ArmError(PyfuzzyError, ValueError): ...
class ScenarioError(PyfuzzyError, ValueError): ...
class InputError(PyfuzzyError, ValueError): ...
class InputTypeError(PyfuzzyError, TypeError): ...

# --------------------------------------------------------------------------- fuzzy_core

@disjoint_base
class Membership:
    """A fuzzy set over one input; ``mf(x)`` gives the degree of membership in [0, 1]."""

    @staticmethod
    def triangle(a: float, b: float, c: float) -> Triangle: ...
    @staticmethod
    def trapezoid(a: float, b: float, c: float, d: float) -> Trapezoid: ...
    @staticmethod
    def left_shoulder(a: float, b: float) -> LeftShoulder: ...
    @staticmethod
    def right_shoulder(a: float, b: float) -> RightShoulder: ...
    @staticmethod
    def singleton(x: float) -> Singleton: ...
    @staticmethod
    def gaussian(mean: float, sigma: float) -> Gaussian: ...
    @overload
    def __call__(self, x: float) -> float: ...
    @overload
    def __call__(self, x: _Arrays) -> FloatArray: ...
    @overload
    def evaluate(self, x: float) -> float: ...
    @overload
    def evaluate(self, x: _Arrays) -> FloatArray: ...
    @property
    def kind(self) -> str: ...
    @property
    def params(self) -> dict[str, float]: ...
    @property
    def support(self) -> tuple[float, float]: ...

@final
class Triangle(Membership):
    def __new__(cls, a: float, b: float, c: float) -> Self: ...

@final
class Trapezoid(Membership):
    def __new__(cls, a: float, b: float, c: float, d: float) -> Self: ...

@final
class LeftShoulder(Membership):
    def __new__(cls, a: float, b: float) -> Self: ...

@final
class RightShoulder(Membership):
    def __new__(cls, a: float, b: float) -> Self: ...

@final
class Singleton(Membership):
    def __new__(cls, x: float) -> Self: ...

@final
class Gaussian(Membership):
    def __new__(cls, mean: float, sigma: float) -> Self: ...

@final
class Evaluation:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    output: float
    weights: FloatArray
    weight_sum: float
    fired: bool

@final
class SugenoGrid:
    """Complete two-input zero-order Takagi-Sugeno grid, up to 9 x 9 sets."""

    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable

    def __new__(
        cls,
        sets_a: Sequence[Membership],
        sets_b: Sequence[Membership],
        table: Sequence[Sequence[float]] | RealArray,
        fallback: float = 0.0,
    ) -> Self: ...
    @overload
    def evaluate(self, a: float, b: float) -> float: ...
    @overload
    def evaluate(self, a: _Arrays, b: ArrayLike) -> FloatArray: ...
    @overload
    def evaluate(self, a: ArrayLike, b: _Arrays) -> FloatArray: ...
    @overload
    def evaluate_full(self, a: float, b: float) -> float: ...
    @overload
    def evaluate_full(self, a: _Arrays, b: ArrayLike) -> FloatArray: ...
    @overload
    def evaluate_full(self, a: ArrayLike, b: _Arrays) -> FloatArray: ...
    def evaluate_checked(self, a: float, b: float) -> float | None: ...
    def firing_strengths(self, a: float, b: float) -> FloatArray: ...
    def evaluate_with_weights(self, a: float, b: float) -> Evaluation: ...
    def with_fallback(self, fallback: float) -> SugenoGrid: ...
    @property
    def sets_a(self) -> list[Membership]: ...
    @property
    def sets_b(self) -> list[Membership]: ...
    @property
    def table(self) -> FloatArray: ...
    @property
    def shape(self) -> tuple[int, int]: ...
    @property
    def fallback(self) -> float: ...
    @property
    def has_fast_path(self) -> bool: ...

@final
class RuleList:
    """General rule base: up to 4 inputs, 16 sets per input, 256 rules."""

    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable

    def __new__(
        cls,
        sets: Sequence[Sequence[Membership]],
        rules: Sequence[tuple[Sequence[int | None], float | tuple[float, Sequence[float]]]],
        tnorm: str = "product",
        fallback: float = 0.0,
    ) -> Self: ...
    @overload
    def evaluate(self, *x: float) -> float: ...
    @overload
    def evaluate(self, *x: ArrayLike) -> float | FloatArray: ...
    def evaluate_checked(self, *x: float) -> float | None: ...
    def firing_strengths(self, *x: float) -> FloatArray: ...
    def evaluate_with_weights(self, *x: float) -> Evaluation: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def sets(self) -> list[list[Membership]]: ...
    @property
    def rules(self) -> list[tuple[tuple[int | None, ...], Any]]: ...
    @property
    def tnorm(self) -> str: ...
    @property
    def fallback(self) -> float: ...

@final
class PaperFis:
    """The paper's 5 x 6 rule base (Table 2). e = q - q_d (rad), d signed (m, < 0 left)."""

    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable

    def __new__(
        cls, E: float, Dm: float, Df: float, fallback: float = 0.0, table: npt.ArrayLike | None = None
    ) -> Self: ...
    @overload
    def evaluate(self, e: float, d: float) -> float: ...
    @overload
    def evaluate(self, e: _Arrays, d: ArrayLike) -> FloatArray: ...
    @overload
    def evaluate(self, e: ArrayLike, d: _Arrays) -> FloatArray: ...
    @overload
    def evaluate_full(self, e: float, d: float) -> float: ...
    @overload
    def evaluate_full(self, e: _Arrays, d: ArrayLike) -> FloatArray: ...
    @overload
    def evaluate_full(self, e: ArrayLike, d: _Arrays) -> FloatArray: ...
    @overload
    def evaluate_unsensed(self, e: float) -> float: ...
    @overload
    def evaluate_unsensed(self, e: _Arrays) -> FloatArray: ...
    def firing_strengths(self, e: float, d: float) -> FloatArray: ...
    def evaluate_with_weights(self, e: float, d: float) -> Evaluation: ...
    def to_grid(self) -> SugenoGrid: ...
    @property
    def E(self) -> float: ...
    @property
    def Dm(self) -> float: ...
    @property
    def Df(self) -> float: ...
    @property
    def fallback(self) -> float: ...
    @property
    def e_labels(self) -> list[str]: ...
    @property
    def d_labels(self) -> list[str]: ...
    @property
    def table(self) -> FloatArray: ...
    @property
    def e_sets(self) -> list[Membership]: ...
    @property
    def d_sets(self) -> list[Membership]: ...
    @property
    def peaks(self) -> tuple[FloatArray, FloatArray]: ...

def paper_fis(E: float, Dm: float, Df: float) -> PaperFis: ...

# --------------------------------------------------------------------------- arm

@final
class Separation:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def distance(self) -> float: ...
    @property
    def penetration(self) -> float: ...
    @property
    def signed_distance(self) -> float: ...
    @property
    def point_on_link(self) -> FloatArray: ...
    @property
    def point_on_obstacle(self) -> FloatArray: ...
    @property
    def normal(self) -> FloatArray: ...
    @property
    def overlapping(self) -> bool: ...

@final
class LinkProximity:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def obstacle(self) -> int: ...
    @property
    def separation(self) -> Separation: ...

@final
class JointDistance:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def clearance(self) -> float: ...
    @property
    def side(self) -> float: ...
    @property
    def link(self) -> int: ...
    @property
    def obstacle(self) -> int: ...
    @property
    def point_on_link(self) -> FloatArray: ...
    @property
    def point_on_obstacle(self) -> FloatArray: ...
    def signed_clipped(self, approach: float) -> float: ...

@final
class LinkDistances:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def joints(self) -> list[JointDistance | None]: ...
    @property
    def links(self) -> list[LinkProximity | None]: ...
    @property
    def d(self) -> FloatArray: ...
    @property
    def clearance(self) -> FloatArray: ...
    @property
    def side(self) -> FloatArray: ...

@final
class TwoLinkArm:
    """Planar two-link arm in a vertical plane; immutable (``with_*`` return copies).

    Array methods take one joint vector (2,) or a batch (..., 2); the energies are a
    float for one joint vector (a tuple, list or (2,) array) and an array for a batch."""

    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable

    @staticmethod
    def paper() -> TwoLinkArm: ...
    @staticmethod
    def from_physical(
        *,
        masses: Vec2Like,
        lengths: Vec2Like,
        com: Vec2Like | None = None,
        inertias: Vec2Like | None = None,
        rotor_inertias: Vec2Like | None = None,
        friction: Vec2Like | None = None,
        gravity: float = 9.81,
    ) -> TwoLinkArm: ...
    @staticmethod
    def from_coefficients(
        *, a1: float, a2: float, a3: float, a4: float, b1: float, b2: float, lengths: Vec2Like
    ) -> TwoLinkArm: ...
    def with_lengths(self, lengths: Vec2Like) -> TwoLinkArm: ...
    def with_radius(self, radius: float) -> TwoLinkArm: ...
    def with_friction(self, friction: Vec2Like) -> TwoLinkArm: ...
    def with_gravity(self, g: float) -> TwoLinkArm: ...
    def with_torque_limits(self, limits: Vec2Like | None) -> TwoLinkArm: ...
    @property
    def coefficients(self) -> dict[str, float]: ...
    @property
    def g(self) -> float: ...
    @property
    def lengths(self) -> tuple[float, float]: ...
    @property
    def reach(self) -> float: ...
    @property
    def radius(self) -> float: ...
    @property
    def friction(self) -> tuple[float, float]: ...
    @property
    def torque_limits(self) -> tuple[float, float] | None: ...
    def mass_matrix(self, q: _Vec2s) -> FloatArray: ...
    def inverse_mass_matrix(self, q: _Vec2s) -> FloatArray: ...
    def coriolis_matrix(self, q: _Vec2s, qdot: _Vec2s) -> FloatArray: ...
    def mass_matrix_derivative(self, q: _Vec2s, qdot: _Vec2s) -> FloatArray: ...
    def coriolis_torque(self, q: _Vec2s, qdot: _Vec2s) -> FloatArray: ...
    def gravity(self, q: _Vec2s) -> FloatArray: ...
    def friction_torque(self, qdot: _Vec2s) -> FloatArray: ...
    def inverse_dynamics(self, q: _Vec2s, qdot: _Vec2s, qddot: _Vec2s) -> FloatArray: ...
    def forward_dynamics(self, q: _Vec2s, qdot: _Vec2s, tau: _Vec2s) -> FloatArray: ...
    @overload
    def kinetic_energy(self, q: Sequence[float], qdot: Sequence[float]) -> float: ...
    @overload
    def kinetic_energy(self, q: _Vec2s, qdot: _Vec2s) -> float | FloatArray: ...
    @overload
    def potential_energy(self, q: Sequence[float]) -> float: ...
    @overload
    def potential_energy(self, q: _Vec2s) -> float | FloatArray: ...
    @overload
    def total_energy(self, q: Sequence[float], qdot: Sequence[float]) -> float: ...
    @overload
    def total_energy(self, q: _Vec2s, qdot: _Vec2s) -> float | FloatArray: ...
    def energies(self, q: _Vec2s, qdot: _Vec2s) -> FloatArray: ...
    @overload
    def energy_rate(self, qdot: Sequence[float], tau: Sequence[float]) -> float: ...
    @overload
    def energy_rate(self, qdot: _Vec2s, tau: _Vec2s) -> float | FloatArray: ...
    def saturate(self, tau: _Vec2s) -> FloatArray: ...
    def elbow(self, q: _Vec2s) -> FloatArray: ...
    def tip(self, q: _Vec2s) -> FloatArray: ...
    def link_segments(self, q: _Vec2s) -> FloatArray: ...
    def tip_jacobian(self, q: _Vec2s) -> FloatArray: ...
    def tip_velocity(self, q: _Vec2s, qdot: _Vec2s) -> FloatArray: ...
    def point_on_link(self, q: _Vec2s, link: int, s: float) -> FloatArray: ...
    def point_jacobian(self, q: _Vec2s, link: int, s: float) -> FloatArray: ...
    def step(
        self, q: Vec2Like, qdot: Vec2Like, tau: Vec2Like, h: float, integrator: str = "rk4"
    ) -> tuple[FloatArray, FloatArray]: ...
    def sense(
        self, q: Vec2Like, obstacles: Iterable[Obstacle], t: float = 0.0, sensing_range: float = ...
    ) -> list[LinkProximity | None]: ...
    def link_distances(
        self,
        q: Vec2Like,
        obstacles: Iterable[Obstacle],
        t: float = 0.0,
        approach: float | Vec2Like | None = None,
        sensing_range: float = ...,
    ) -> LinkDistances: ...
    def link_clearances(self, q: Vec2Like, obstacles: Iterable[Obstacle], t: float = 0.0) -> FloatArray: ...
    def tip_clearance(self, q: Vec2Like, obstacles: Iterable[Obstacle], t: float = 0.0) -> float: ...

# --------------------------------------------------------------------------- obstacles

@final
class Motion:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @staticmethod
    def static() -> Motion: ...
    @staticmethod
    def constant_velocity(velocity: Vec2Like) -> Motion: ...
    @staticmethod
    def waypoints(times: Sequence[float] | RealArray, points: Sequence[Vec2Like] | RealArray) -> Motion: ...
    @staticmethod
    def circular(center: Vec2Like, radius: float, angular_velocity: float, phase: float = 0.0) -> Motion: ...
    @property
    def kind(self) -> str: ...
    @property
    def params(self) -> dict[str, Any]: ...
    def position_at(self, start: Vec2Like, t: float) -> FloatArray: ...
    def velocity_at(self, t: float) -> FloatArray: ...

@disjoint_base
class Obstacle:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def kind(self) -> str: ...
    @property
    def center(self) -> FloatArray: ...
    @property
    def radius(self) -> float | None: ...
    @property
    def half_extents(self) -> FloatArray | None: ...
    @property
    def angle(self) -> float: ...
    @property
    def vertices(self) -> FloatArray | None: ...
    @property
    def bounding_radius(self) -> float: ...
    @property
    def motion(self) -> Motion: ...
    @property
    def name(self) -> str | None: ...
    def with_motion(self, motion: Motion) -> Obstacle: ...
    def position_at(self, t: float | FloatArray) -> FloatArray: ...
    def velocity_at(self, t: float | FloatArray) -> FloatArray: ...
    def capsule_separation(self, a: Vec2Like, b: Vec2Like, radius: float, t: float = 0.0) -> Separation: ...
    def point_separation(self, p: Vec2Like, t: float = 0.0) -> Separation: ...

@final
class Disk(Obstacle):
    def __new__(cls, center: Vec2Like, radius: float, motion: Motion | None = None, name: str | None = None) -> Self: ...

@final
class Box(Obstacle):
    def __new__(
        cls,
        center: Vec2Like,
        half_extents: Vec2Like,
        angle: float = 0.0,
        motion: Motion | None = None,
        name: str | None = None,
    ) -> Self: ...

@final
class Polygon(Obstacle):
    def __new__(
        cls,
        vertices: Sequence[Vec2Like] | RealArray,
        center: Vec2Like | None = None,
        motion: Motion | None = None,
        name: str | None = None,
    ) -> Self: ...

# --------------------------------------------------------------------------- controllers

@final
class ControlOutput:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def tau(self) -> FloatArray: ...
    @property
    def e(self) -> FloatArray: ...
    @property
    def d(self) -> FloatArray: ...
    @property
    def potential(self) -> float | None: ...

@disjoint_base
class Controller:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    # (2,) for one state, (..., 2) for broadcast batches; each element an independent tick.
    def torque(
        self,
        q: _Vec2s,
        qdot: _Vec2s,
        q_goal: _Vec2s,
        t: float = 0.0,
        obstacles: Iterable[Obstacle] | None = None,
        sensing_range: float = ...,
    ) -> FloatArray: ...
    def control(
        self,
        q: Vec2Like,
        qdot: Vec2Like,
        q_goal: Vec2Like,
        t: float = 0.0,
        obstacles: Iterable[Obstacle] | None = None,
        sensing_range: float = ...,
    ) -> ControlOutput: ...
    def reset(self) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def arm(self) -> TwoLinkArm: ...
    @property
    def gains(self) -> dict[str, Any]: ...

PerJoint = float | Vec2Like

@final
class FuzzyController(Controller):
    def __new__(
        cls,
        arm: TwoLinkArm | None = None,
        *,
        E: PerJoint | None = None,
        K: PerJoint | None = None,
        Dm: PerJoint | None = None,
        Df: PerJoint | None = None,
        d_a: PerJoint | None = None,
        kd: PerJoint | None = None,
        kp: PerJoint | None = None,
        table: npt.ArrayLike | None = None,
        preset: Literal["paper", "robust"] | None = None,
        self_avoidance: bool | None = None,
        anticipation: bool | None = None,
        fold_angle: float | None = None,
        lookahead: float | None = None,
        rate_smoothing: float | None = None,
        goal_fade: float | None = None,
    ) -> Self: ...
    @classmethod
    def robust(
        cls,
        arm: TwoLinkArm | None = None,
        *,
        E: PerJoint | None = None,
        K: PerJoint | None = None,
        Dm: PerJoint | None = None,
        Df: PerJoint | None = None,
        d_a: PerJoint | None = None,
        kd: PerJoint | None = None,
        kp: PerJoint | None = None,
        table: npt.ArrayLike | None = None,
        self_avoidance: bool | None = None,
        anticipation: bool | None = None,
        fold_angle: float | None = None,
        lookahead: float | None = None,
        rate_smoothing: float | None = None,
        goal_fade: float | None = None,
    ) -> Self: ...
    @property
    def rule_bases(self) -> list[PaperFis]: ...
    def fuzzy_torque(self, e_f: Vec2Like, d: Sequence[float | None]) -> FloatArray: ...

FuzzyReactive = FuzzyController

@final
class PdGravity(Controller):
    def __new__(cls, arm: TwoLinkArm | None = None, *, kp: PerJoint | None = None, kd: PerJoint | None = None) -> Self: ...
    def goal_potential(self, q: Vec2Like, q_goal: Vec2Like) -> float: ...

@final
class Khatib(Controller):
    def __new__(
        cls,
        arm: TwoLinkArm | None = None,
        *,
        kp: PerJoint | None = None,
        kd: PerJoint | None = None,
        eta: float | None = None,
        rho0: float | None = None,
        rho_min: float | None = None,
    ) -> Self: ...
    def force_magnitude(self, rho: float) -> float: ...
    def repulsive_potential(self, rho: float) -> float: ...
    def goal_potential(self, q: Vec2Like, q_goal: Vec2Like) -> float: ...

@final
class Harmonic(Controller):
    def __new__(
        cls,
        obstacles: Iterable[Obstacle],
        goal: Vec2Like,
        arm: TwoLinkArm | None = None,
        *,
        t: float = 0.0,
        kd: PerJoint | None = None,
        sink_strength: float | None = None,
        eps: float | None = None,
        grid: int | None = None,
        contour_level: float | None = None,
        simplify_tol: float | None = None,
        max_panel_len: float | None = None,
        domain: tuple[Vec2Like, Vec2Like] | None = None,
    ) -> Self: ...
    @property
    def goal(self) -> FloatArray: ...
    def potential(self, q: Vec2Like) -> float: ...
    def gradient(self, q: Vec2Like) -> FloatArray: ...
    def lyapunov(self, q: Vec2Like, qdot: Vec2Like) -> float: ...
    @property
    def panel_count(self) -> int: ...

class _SafetyReport(TypedDict):
    active: bool
    infeasible: bool
    barrier_min: float
    evading: bool

@final
class SafetyFilter:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    def __new__(
        cls,
        arm: TwoLinkArm | None = None,
        *,
        q2_range: Vec2Like | None = None,
        k0: float | None = None,
        k1: float | None = None,
        margin: float | None = None,
        joint_range: bool | None = None,
        joint_margin: float | None = None,
        rate_smoothing: float | None = None,
        torque_bound: Vec2Like | None = None,
        sweep_time: float | None = None,
        evasion_horizon: float | None = None,
        return_clearance: float | None = None,
        evasion_search: Literal["velocities", "space_time"] | None = None,
        return_search: Literal["straight", "space_time"] | None = None,
        evaluation_delay: float | None = None,
    ) -> Self: ...
    def filter(
        self,
        tau: Vec2Like,
        q: Vec2Like,
        qdot: Vec2Like,
        t: float = 0.0,
        obstacles: Iterable[Obstacle] | None = None,
        sensing_range: float = ...,
        q_goal: Vec2Like | None = None,
    ) -> tuple[FloatArray, _SafetyReport]: ...
    @classmethod
    def robust(
        cls,
        arm: TwoLinkArm | None = None,
        *,
        q2_range: Vec2Like | None = None,
        k0: float | None = None,
        k1: float | None = None,
        margin: float | None = None,
        joint_range: bool | None = None,
        joint_margin: float | None = None,
        rate_smoothing: float | None = None,
        torque_bound: Vec2Like | None = None,
        sweep_time: float | None = None,
        evasion_horizon: float | None = None,
        return_clearance: float | None = None,
        evasion_search: Literal["velocities", "space_time"] | None = None,
        return_search: Literal["straight", "space_time"] | None = None,
        evaluation_delay: float | None = None,
    ) -> Self: ...
    def evaluate(
        self,
        q: Vec2Like,
        qdot: Vec2Like,
        t: float = 0.0,
        obstacles: Iterable[Obstacle] | None = None,
        sensing_range: float = ...,
        q_goal: Vec2Like | None = None,
    ) -> FloatArray | None: ...
    @staticmethod
    def evaluation_due(last: float, t: float) -> bool: ...
    def deliver(self, velocity: Vec2Like | None) -> None: ...
    def reset(self) -> None: ...
    @property
    def settings(self) -> dict[str, Any]: ...
    @property
    def arm(self) -> TwoLinkArm: ...
    @property
    def q2_range(self) -> tuple[float, float] | None: ...

# --------------------------------------------------------------------------- scenarios

@final
class Scenario:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    def __new__(
        cls,
        *,
        arm: TwoLinkArm | dict[str, Any] | None = None,
        controller: Controller | dict[str, Any] | str | None = None,
        start: Vec2Like | dict[str, Any] | None = None,
        goal: Vec2Like | dict[str, Any] | None = None,
        obstacles: Sequence[Obstacle | dict[str, Any]] | None = None,
        sim: dict[str, Any] | None = None,
        limits: dict[str, Any] | None = None,
        safety: dict[str, Any] | None = None,
        name: str | None = None,
        description: str | None = None,
    ) -> Self: ...
    def replace(self, overrides: Mapping[str, Any]) -> Scenario: ...
    @staticmethod
    def from_dict(data: dict[str, Any], source: str | None = None) -> Scenario: ...
    @staticmethod
    def from_toml(text: str, source: str | None = None) -> Scenario: ...
    @staticmethod
    def from_file(path: str | os.PathLike[str]) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str | None: ...
    @property
    def data(self) -> dict[str, Any]:
        """The same as ``to_dict()`` (a new dict each time: editing it changes nothing)."""
    def to_toml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def controller_kind(self) -> str: ...
    @property
    def start(self) -> FloatArray: ...
    @property
    def start_qdot(self) -> FloatArray: ...
    @property
    def goal(self) -> FloatArray: ...
    @property
    def arm(self) -> TwoLinkArm: ...
    @property
    def obstacles(self) -> list[Obstacle]: ...
    @property
    def obstacle_names(self) -> list[str | None]: ...
    def controller(self) -> Controller: ...
    @property
    def sim(self) -> dict[str, Any]: ...
    @property
    def safety(self) -> dict[str, Any] | None: ...

@final
class SimResult:
    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable
    @property
    def t(self) -> FloatArray: ...
    @property
    def q(self) -> FloatArray: ...
    @property
    def qdot(self) -> FloatArray: ...
    @property
    def tau(self) -> FloatArray: ...
    @property
    def tau_command(self) -> FloatArray: ...
    @property
    def e(self) -> FloatArray: ...
    @property
    def observed_e(self) -> FloatArray: ...
    @property
    def d(self) -> FloatArray: ...
    @property
    def tip(self) -> FloatArray: ...
    @property
    def tip_speed(self) -> FloatArray: ...
    @property
    def tip_clearance(self) -> FloatArray: ...
    @property
    def clearances(self) -> FloatArray: ...
    @property
    def potential(self) -> FloatArray: ...
    @property
    def V(self) -> FloatArray: ...
    @property
    def metrics(self) -> dict[str, Any]: ...
    @property
    def controller(self) -> str: ...
    @property
    def final_q(self) -> FloatArray: ...
    @property
    def final_qdot(self) -> FloatArray: ...
    @property
    def scenario(self) -> Scenario | None: ...
    def __len__(self) -> int: ...
    def to_dict(self, trajectory: bool = True) -> dict[str, Any]: ...
    def save(self, path: str | os.PathLike[str]) -> pathlib.Path: ...
    # The unpickler's constructor (every class has one); pyfuzzy.results.load_result calls it.
    @classmethod
    def _from_state(cls, state: Mapping[str, Any]) -> Self: ...

def simulate(scenario: Scenario | dict[str, Any]) -> SimResult: ...
def simulate_batch(
    scenarios: Iterable[Scenario | dict[str, Any]],
    threads: int | None = None,
    progress: bool | Callable[[int, int], Any] | None = None,
) -> list[SimResult]: ...

def random_scene(
    seed: int,
    *,
    obstacles: tuple[int, int] | None = None,
    box_probability: float | None = None,
    disk_radius: Vec2Like | None = None,
    box_half_extent: Vec2Like | None = None,
    center_distance: Vec2Like | None = None,
    moving_probability: float | None = None,
    max_speed: float | None = None,
    q_range: tuple[Vec2Like, Vec2Like] | None = None,
    min_goal_distance: float | None = None,
    clearance: float | None = None,
    max_attempts: int | None = None,
    controller: str | dict[str, Any] | None = None,
    sim: dict[str, Any] | None = None,
) -> Scenario:
    """A seeded random scene (arm_dyn's scene_gen); the same seed gives the same scene.

    ``seed`` (in ``[0, 2**64)``), ``obstacles`` and ``max_attempts`` are integers (numpy
    integers too): a negative or too-large one raises InputError naming it, a float or
    bool InputTypeError. Inconsistent settings raise ArmError naming the setting."""

# --------------------------------------------------------------------------- general engine

@final
class Engine:
    """A Takagi-Sugeno engine with fuzzylite 8's semantics, read from FLL or FIS text.

    ``evaluate`` maps (..., n_inputs) to (..., n_outputs); an output is NaN when no rule
    fired and it has no default. Errors are FuzzyError with ``kind`` 'Syntax',
    'Unsupported', 'Duplicate', 'Unknown', 'Invalid' or 'Capacity' and ``value`` the line."""

    __hash__: ClassVar[None]  # type: ignore[assignment]  # == by value, unhashable

    @staticmethod
    def from_fll(text: str) -> Engine: ...
    @staticmethod
    def from_fis(text: str) -> Engine: ...
    @staticmethod
    def paper(E: float, Dm: float, Df: float, table: npt.ArrayLike | None = None) -> Engine: ...
    def to_fll(self) -> str: ...
    def to_fis(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def output_names(self) -> list[str]: ...
    def evaluate(self, x: ArrayLike) -> FloatArray: ...
    def process(self, inputs: dict[str, float]) -> dict[str, float | None]: ...
    def export_rust(self, path: str | os.PathLike[str], float: str = "f64") -> None: ...
    def export_c(self, path: str | os.PathLike[str]) -> pathlib.Path: ...

def load_fll(path: str | os.PathLike[str]) -> Engine: ...
def load_fis(path: str | os.PathLike[str]) -> Engine: ...
