"""Type stubs of the Rust extension module ``pyfuzzy._native`` (PyO3 bindings of
fuzzy_core and arm_dyn). Units SI; frames and signs as in SPEC.md section 1.

Array arguments accept floats, tuples/lists or numpy float64 arrays of any layout;
other dtypes raise InputTypeError, NaN/inf raise InputError, and so does a result that
overflows for finite inputs (e.g. qdot = 1e200). Bad random_scene settings raise ArmError
naming the setting.
"""

from typing import Any, Callable, Iterable, Sequence, final, overload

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
    "Scenario",
    "SimResult",
    "simulate",
    "simulate_batch",
    "random_scene",
]

FloatArray = npt.NDArray[np.float64]
ArrayLike = float | Sequence[float] | Sequence[Sequence[float]] | FloatArray
Vec2Like = Sequence[float] | FloatArray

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
    value: float | None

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
    def __call__(self, x: FloatArray | Sequence[float]) -> FloatArray: ...
    def evaluate(self, x: ArrayLike) -> float | FloatArray: ...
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
    output: float
    weights: FloatArray
    weight_sum: float
    fired: bool

@final
class SugenoGrid:
    """Complete two-input zero-order Takagi-Sugeno grid, up to 9 x 9 sets."""

    def __new__(
        cls,
        sets_a: Sequence[Membership],
        sets_b: Sequence[Membership],
        table: Sequence[Sequence[float]] | FloatArray,
        fallback: float = 0.0,
    ) -> Self: ...
    def evaluate(self, a: ArrayLike, b: ArrayLike) -> Any: ...
    def evaluate_full(self, a: ArrayLike, b: ArrayLike) -> Any: ...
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

    def __new__(
        cls,
        sets: Sequence[Sequence[Membership]],
        rules: Sequence[tuple[Sequence[int | None], float | tuple[float, Sequence[float]]]],
        tnorm: str = "product",
        fallback: float = 0.0,
    ) -> Self: ...
    def evaluate(self, *x: ArrayLike) -> Any: ...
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

    def __new__(cls, E: float, Dm: float, Df: float, fallback: float = 0.0) -> Self: ...
    @overload
    def evaluate(self, e: float, d: float) -> float: ...
    @overload
    def evaluate(self, e: ArrayLike, d: ArrayLike) -> float | FloatArray: ...
    def evaluate_full(self, e: ArrayLike, d: ArrayLike) -> float | FloatArray: ...
    def evaluate_unsensed(self, e: ArrayLike) -> float | FloatArray: ...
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
    distance: float
    penetration: float
    signed_distance: float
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
    obstacle: int
    separation: Separation

@final
class JointDistance:
    clearance: float
    side: float
    link: int
    obstacle: int
    @property
    def point_on_link(self) -> FloatArray: ...
    @property
    def point_on_obstacle(self) -> FloatArray: ...
    def signed_clipped(self, approach: float) -> float: ...

@final
class LinkDistances:
    joints: list[JointDistance | None]
    links: list[LinkProximity | None]
    d: FloatArray
    clearance: FloatArray
    side: FloatArray

@final
class TwoLinkArm:
    """Planar two-link arm in a vertical plane; immutable (``with_*`` return copies)."""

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
    def mass_matrix(self, q: ArrayLike) -> FloatArray: ...
    def inverse_mass_matrix(self, q: ArrayLike) -> FloatArray: ...
    def coriolis_matrix(self, q: ArrayLike, qdot: ArrayLike) -> FloatArray: ...
    def mass_matrix_derivative(self, q: ArrayLike, qdot: ArrayLike) -> FloatArray: ...
    def coriolis_torque(self, q: ArrayLike, qdot: ArrayLike) -> FloatArray: ...
    def gravity(self, q: ArrayLike) -> FloatArray: ...
    def friction_torque(self, qdot: ArrayLike) -> FloatArray: ...
    def inverse_dynamics(self, q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike) -> FloatArray: ...
    def forward_dynamics(self, q: ArrayLike, qdot: ArrayLike, tau: ArrayLike) -> FloatArray: ...
    def kinetic_energy(self, q: ArrayLike, qdot: ArrayLike) -> float | FloatArray: ...
    def potential_energy(self, q: ArrayLike) -> float | FloatArray: ...
    def total_energy(self, q: ArrayLike, qdot: ArrayLike) -> float | FloatArray: ...
    def energies(self, q: ArrayLike, qdot: ArrayLike) -> FloatArray: ...
    def energy_rate(self, qdot: ArrayLike, tau: ArrayLike) -> float | FloatArray: ...
    def saturate(self, tau: ArrayLike) -> FloatArray: ...
    def elbow(self, q: ArrayLike) -> FloatArray: ...
    def tip(self, q: ArrayLike) -> FloatArray: ...
    def link_segments(self, q: ArrayLike) -> FloatArray: ...
    def tip_jacobian(self, q: ArrayLike) -> FloatArray: ...
    def tip_velocity(self, q: ArrayLike, qdot: ArrayLike) -> FloatArray: ...
    def point_on_link(self, q: ArrayLike, link: int, s: float) -> FloatArray: ...
    def point_jacobian(self, q: ArrayLike, link: int, s: float) -> FloatArray: ...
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
    @staticmethod
    def static() -> Motion: ...
    @staticmethod
    def constant_velocity(velocity: Vec2Like) -> Motion: ...
    @staticmethod
    def waypoints(times: Sequence[float] | FloatArray, points: Sequence[Vec2Like] | FloatArray) -> Motion: ...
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
    def with_motion(self, motion: Motion) -> Obstacle: ...
    def position_at(self, t: float | FloatArray) -> FloatArray: ...
    def velocity_at(self, t: float | FloatArray) -> FloatArray: ...
    def capsule_separation(self, a: Vec2Like, b: Vec2Like, radius: float, t: float = 0.0) -> Separation: ...
    def point_separation(self, p: Vec2Like, t: float = 0.0) -> Separation: ...

@final
class Disk(Obstacle):
    def __new__(cls, center: Vec2Like, radius: float, motion: Motion | None = None) -> Self: ...

@final
class Box(Obstacle):
    def __new__(
        cls, center: Vec2Like, half_extents: Vec2Like, angle: float = 0.0, motion: Motion | None = None
    ) -> Self: ...

@final
class Polygon(Obstacle):
    def __new__(
        cls, vertices: Sequence[Vec2Like] | FloatArray, center: Vec2Like | None = None, motion: Motion | None = None
    ) -> Self: ...

# --------------------------------------------------------------------------- controllers

@final
class ControlOutput:
    tau: FloatArray
    e: FloatArray
    d: FloatArray
    potential: float | None

@disjoint_base
class Controller:
    def torque(
        self,
        q: Vec2Like,
        qdot: Vec2Like,
        q_goal: Vec2Like,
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

# --------------------------------------------------------------------------- scenarios

@final
class Scenario:
    @staticmethod
    def from_dict(data: dict[str, Any], source: str | None = None) -> Scenario: ...
    @staticmethod
    def from_toml(text: str, source: str | None = None) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str | None: ...
    @property
    def data(self) -> dict[str, Any] | None: ...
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

@final
class SimResult:
    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    tau: FloatArray
    tau_command: FloatArray
    e: FloatArray
    observed_e: FloatArray
    d: FloatArray
    tip: FloatArray
    tip_speed: FloatArray
    tip_clearance: FloatArray
    clearances: FloatArray
    potential: FloatArray
    V: FloatArray
    metrics: dict[str, Any]
    controller: str
    final_q: FloatArray
    final_qdot: FloatArray
    scenario: Scenario | None
    def __len__(self) -> int: ...

def simulate(scenario: Scenario) -> SimResult: ...
def simulate_batch(
    scenarios: Iterable[Scenario],
    threads: int | None = None,
    progress: bool | Callable[[int, int], Any] | None = True,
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
