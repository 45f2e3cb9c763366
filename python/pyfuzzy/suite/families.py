"""The suite's scene families: seeded generators of valid scenes.

Every family draws its scenes from :class:`~pyfuzzy.suite.rng.SplitMix64` seeded by
:func:`~pyfuzzy.suite.rng.scene_seed` (suite seed, family name, scene index), so a seed
gives the same scene on every machine, whatever ``count`` is. A draw is kept only when
it is *valid* (:func:`check_scene`); otherwise it is redrawn, at most ``max_attempts``
times per scene, after which :func:`generate` raises ``InputError`` naming the family.

The suite's arm is the paper's with realistic settings: torque limits of
``TORQUE_LIMITS = (150, 40)`` N m and an elbow range ``|q2| <= 2.6`` rad
(``limits.q2``, the spring-damper stop). The paper's cases (``pf.paper_scenario``) keep
the paper's settings; nothing here changes them.

Families (positions in m, angles in rad, speeds in m/s; "the paper's statics" are Case 1b's
box at (1.3, 0.5) and disk at (-1.3, 0.25), the static part of Case 2):

``clutter``
    Case 1a's or Case 1b's layout (one of them at random), each obstacle moved by up to
    0.15 m (uniform over a disk of that radius). Start (1.0, 0.3), goal (-1.0, 0.3), as in
    the paper. Static: the speed range is not used.
``rising``
    Case 2 from other places and at other speeds: the paper's statics plus a disk of
    radius 0.12 rising straight up from below the reach, ``x0 = +-[0.3, 1.6]``,
    ``y0 in [-2.8, -2.3]``, at a speed uniform in the range. Start and goal: the paper's,
    each joint moved by up to 0.2 rad, swapped with probability 1/2.
``crossing``
    The paper's statics plus a disk (radius 0.10-0.15) crossing the arm's sweep from the
    side: it starts at ``x0 = +-[2.0, 2.6]`` (outside the reach), height
    ``y0 in [-1.7, -0.3]``, and moves horizontally toward the other side. Start and goal
    as in ``rising``.
``two_movers``
    The paper's statics, one rising disk and one crossing disk as above, each with its own
    speed; the scene's speed is the larger one.
``narrow_gap``
    Two thin walls (0.04 m thick, 0.30-0.45 m long) parallel to link 2 at the goal, either
    side of its outer end, with 0.36-0.60 m between their inner faces (link 2 is 0.10 m
    thick); goal ``q1 in [-0.6, 0.6]``, ``q2 in [-0.5, 0.5]``, start 1.0-1.6 rad away on
    joint 1. Static.
``goal_near_obstacle``
    A disk (radius 0.10-0.15) beyond the goal in the tip's direction of travel, 0.05-0.15
    m from link 2's outer half at the goal (the shipped ``stall_goal_near_obstacle`` has
    0.15 m). Goal ``q1 = +-[0.6, 1.4]``, start on the other side. Static.

Moving obstacles start outside the arm's reach and leave it: a disk whose straight path
passes within 0.25 m of the shoulder is redrawn (link 1 is pinned there, so such a disk
would hit it whatever the controller does), and the run lasts until the last mover has
left the reach plus 10 s (30 s at least, 60 s at most); static scenes last 40 s.

Valid means (:func:`check_scene`): the scenario parses and validates; the start is at least
``START_MARGIN`` from every obstacle at t = 0, 0.5 and 1 s; the goal is at least
``GOAL_MARGIN`` from every static obstacle and from every mover at the end of the run;
``|q2| <= 2.4`` at start and goal (no self-collision, inside the elbow range); and the
goal is reachable in principle: start and goal are connected through free configurations
of the static obstacles (:func:`pyfuzzy.suite.geometry.reachable`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from .. import _native
from .._errors import input_error, type_error
from .geometry import Q2_LIMIT, reachable
from .rng import SplitMix64, scene_seed

__all__ = [
    "Family", "SuiteScene", "FAMILIES", "FAMILY_NAMES", "TORQUE_LIMITS", "START_MARGIN",
    "GOAL_MARGIN", "generate", "check_scene", "suite_arm_table", "suite_limits_table",
]

#: Torque limits (N m) of the suite's arm.
TORQUE_LIMITS = (150.0, 40.0)
#: Smallest clearance (m) of the start configuration to any obstacle in the first second.
START_MARGIN = 0.05
#: Smallest clearance (m) of the goal configuration to the static obstacles and to the
#: movers at the end of the run.
GOAL_MARGIN = 0.03
#: Largest |q2| (rad) of a start or goal (inside the 2.6 rad elbow range, far from the
#: self-collision at about 2.8 rad).
Q2_START_GOAL = 2.4
#: Duration of static scenes (s) and the bounds of moving ones.
STATIC_DURATION = 40.0
MOVING_DURATION = (30.0, 60.0)
#: Time (s) a run goes on after the last mover has left the reach.
AFTER_EXIT = 10.0
#: Closest approach (m) of a mover's straight path to the shoulder.
SHOULDER_KEEP_OUT = 0.25

_PAPER_START = (1.0, 0.3)
_PAPER_GOAL = (-1.0, 0.3)
_BOX_1A: dict[str, Any] = {"shape": "box", "center": [0.739, -1.531], "half_extents": [0.25, 0.08]}
_BOX_1B: dict[str, Any] = {"shape": "box", "center": [1.3, 0.5], "half_extents": [0.25, 0.08]}
_DISK_1: dict[str, Any] = {"shape": "disk", "center": [-1.3, 0.25], "radius": 0.15}
_LENGTHS = (0.8938053097345133, 0.9)
_RADIUS = 0.05
_REACH = _LENGTHS[0] + _LENGTHS[1]


def suite_arm_table() -> dict[str, Any]:
    """The ``[arm]`` table of the suite's arm: the paper's with ``TORQUE_LIMITS``."""
    return {"preset": "paper", "torque_limits": list(TORQUE_LIMITS)}


def suite_limits_table() -> dict[str, Any]:
    """The ``[limits]`` table: the elbow range ``|q2| <= 2.6`` rad (spring-damper stop)."""
    return {"q2": {"min": -Q2_LIMIT, "max": Q2_LIMIT}}


def _r(x: float) -> float:
    """Generated values are rounded to 0.1 mm / 0.1 mrad: readable files, and the few
    values that pass through libm (cos, sin, sqrt) come out the same everywhere."""
    return round(x, 4)


@dataclass(frozen=True)
class SuiteScene:
    """One generated scene: its family, index and generator seed, the fastest obstacle
    speed (m/s, 0 when static) and the scenario table without a controller."""

    family: str
    index: int
    seed: int
    speed: float
    moving: bool
    data: dict[str, Any] = field(repr=False)

    @property
    def name(self) -> str:
        return str(self.data["name"])

    def scenario_dict(self, controller: dict[str, Any], sim: dict[str, Any] | None = None,
                      extra: dict[str, Any] | None = None) -> dict[str, Any]:
        """The scenario table with ``controller`` (the ``[controller]`` table), ``sim``
        merged into ``[sim]`` and ``extra`` top-level tables (e.g. ``safety``)."""
        d = {k: v for k, v in self.data.items()}
        d["controller"] = dict(controller)
        d["sim"] = {**self.data["sim"], **(sim or {})}
        for k, v in (extra or {}).items():
            d[k] = v
        return d

    def scenario(self, controller: dict[str, Any] | None = None, sim: dict[str, Any] | None = None,
                 extra: dict[str, Any] | None = None) -> _native.Scenario:
        """A :class:`pyfuzzy.Scenario` of this scene (paper fuzzy controller by default)."""
        d = self.scenario_dict(controller or {"kind": "fuzzy"}, sim, extra)
        return _native.Scenario.from_dict(d, source=self.name)


# A draw: start, goal, obstacle tables, scene speed, duration.
Draw = tuple[list[float], list[float], list[dict[str, Any]], float, float]


@dataclass(frozen=True)
class Family:
    """A scene family: ``draw(rng, speed_range)`` gives one candidate scene (or None when
    the candidate breaks a rule of the family itself); :func:`check_scene` decides."""

    name: str
    moving: bool
    summary: str
    draw: Callable[[SplitMix64, tuple[float, float]], Draw | None]


def _moved(o: dict[str, Any], rng: SplitMix64, up_to: float) -> dict[str, Any]:
    r = up_to * math.sqrt(rng.random())
    a = 2.0 * math.pi * rng.random()
    c = o["center"]
    return {**o, "center": [_r(c[0] + r * math.cos(a)), _r(c[1] + r * math.sin(a))]}


def _jittered_pair(rng: SplitMix64) -> tuple[list[float], list[float]]:
    s = [_r(_PAPER_START[0] + rng.uniform(-0.2, 0.2)), _r(_PAPER_START[1] + rng.uniform(-0.2, 0.2))]
    g = [_r(_PAPER_GOAL[0] + rng.uniform(-0.2, 0.2)), _r(_PAPER_GOAL[1] + rng.uniform(-0.2, 0.2))]
    return (g, s) if rng.random() < 0.5 else (s, g)


def _speed(rng: SplitMix64, speeds: tuple[float, float]) -> float:
    lo, hi = speeds
    return min(max(_r(rng.uniform(lo, hi)), lo), hi)


def _exit_time(p0: Sequence[float], v: Sequence[float], radius: float) -> float:
    """When a point starting at ``p0`` moving at ``v`` leaves the disk of radius
    ``reach + radius + 0.05`` about the shoulder for good (s; 0 if it never enters)."""
    R = _REACH + radius + 0.05
    a = v[0] ** 2 + v[1] ** 2
    b = 2.0 * (p0[0] * v[0] + p0[1] * v[1])
    c = p0[0] ** 2 + p0[1] ** 2 - R * R
    disc = b * b - 4.0 * a * c
    if a == 0.0 or disc <= 0.0:
        return 0.0
    return max(0.0, (-b + math.sqrt(disc)) / (2.0 * a))


def _closest_to_shoulder(p0: Sequence[float], v: Sequence[float]) -> float:
    a = v[0] ** 2 + v[1] ** 2
    t = max(0.0, -(p0[0] * v[0] + p0[1] * v[1]) / a) if a > 0 else 0.0
    return math.hypot(p0[0] + v[0] * t, p0[1] + v[1] * t)


def _mover(center: list[float], radius: float, velocity: list[float]) -> dict[str, Any]:
    return {"shape": "disk", "center": center, "radius": radius,
            "motion": {"kind": "constant_velocity", "velocity": velocity}}


def _rising_disk(rng: SplitMix64, speeds: tuple[float, float]) -> tuple[dict[str, Any], float]:
    x0 = _r(rng.sign() * rng.uniform(0.3, 1.6))
    y0 = _r(rng.uniform(-2.8, -2.3))
    v = _speed(rng, speeds)
    return _mover([x0, y0], 0.12, [0.0, v]), v


def _crossing_disk(rng: SplitMix64, speeds: tuple[float, float]) -> tuple[dict[str, Any], float]:
    side = rng.sign()
    x0 = _r(side * rng.uniform(2.0, 2.6))
    y0 = _r(rng.uniform(-1.7, -0.3))
    r = _r(rng.uniform(0.10, 0.15))
    v = _speed(rng, speeds)
    return _mover([x0, y0], r, [-side * v, 0.0]), v


def _moving_duration(movers: Sequence[dict[str, Any]]) -> float | None:
    """The run's duration for these movers, or None when a mover's path passes the
    shoulder or it would not leave the reach within the longest duration."""
    t_exit = 0.0
    for m in movers:
        v = m["motion"]["velocity"]
        if _closest_to_shoulder(m["center"], v) < SHOULDER_KEEP_OUT + m["radius"]:
            return None
        t_exit = max(t_exit, _exit_time(m["center"], v, m["radius"]))
    d = max(MOVING_DURATION[0], math.ceil(t_exit + AFTER_EXIT))
    return None if d > MOVING_DURATION[1] else float(d)


def _draw_clutter(rng: SplitMix64, _speeds: tuple[float, float]) -> Draw:
    layout = [_BOX_1A, _DISK_1] if rng.random() < 0.5 else [_BOX_1B, _DISK_1]
    obstacles = [_moved(o, rng, 0.15) for o in layout]
    return list(_PAPER_START), list(_PAPER_GOAL), obstacles, 0.0, STATIC_DURATION


def _draw_movers(rng: SplitMix64, speeds: tuple[float, float], makers: Sequence[Callable[..., Any]]) -> Draw | None:
    start, goal = _jittered_pair(rng)
    movers, vs = [], []
    for make in makers:
        m, v = make(rng, speeds)
        movers.append(m)
        vs.append(v)
    duration = _moving_duration(movers)
    if duration is None:
        return None
    return start, goal, [dict(_BOX_1B), dict(_DISK_1), *movers], max(vs), duration


def _draw_rising(rng: SplitMix64, speeds: tuple[float, float]) -> Draw | None:
    return _draw_movers(rng, speeds, [_rising_disk])


def _draw_crossing(rng: SplitMix64, speeds: tuple[float, float]) -> Draw | None:
    return _draw_movers(rng, speeds, [_crossing_disk])


def _draw_two_movers(rng: SplitMix64, speeds: tuple[float, float]) -> Draw | None:
    return _draw_movers(rng, speeds, [_rising_disk, _crossing_disk])


def _link2(q: Sequence[float]) -> tuple[tuple[float, float], tuple[float, float], float]:
    """Elbow, unit direction of link 2 and the absolute angle ``q1 + q2``."""
    a = q[0] + q[1]
    elbow = (_LENGTHS[0] * math.sin(q[0]), -_LENGTHS[0] * math.cos(q[0]))
    return elbow, (math.sin(a), -math.cos(a)), a


def _draw_narrow_gap(rng: SplitMix64, _speeds: tuple[float, float]) -> Draw:
    goal = [_r(rng.uniform(-0.6, 0.6)), _r(rng.uniform(-0.5, 0.5))]
    start = [_r(goal[0] + rng.sign() * rng.uniform(1.0, 1.6)), _r(rng.uniform(-0.6, 0.6))]
    elbow, u, a = _link2(goal)
    tip = (elbow[0] + _LENGTHS[1] * u[0], elbow[1] + _LENGTHS[1] * u[1])
    length = rng.uniform(0.30, 0.45)
    gap = rng.uniform(0.36, 0.60)
    n = (math.cos(a), math.sin(a))  # the walls' local x axis, normal to link 2
    along = length / 2.0 - 0.1  # the walls reach 0.1 m beyond the tip
    walls = []
    for side in (1.0, -1.0):
        off = side * (gap / 2.0 + 0.02)
        c = [_r(tip[0] - u[0] * along + n[0] * off), _r(tip[1] - u[1] * along + n[1] * off)]
        walls.append({"shape": "box", "center": c, "half_extents": [0.02, _r(length / 2.0)], "angle": _r(a)})
    return start, goal, walls, 0.0, STATIC_DURATION


def _draw_goal_near_obstacle(rng: SplitMix64, _speeds: tuple[float, float]) -> Draw:
    side = rng.sign()
    goal = [_r(side * rng.uniform(0.6, 1.4)), _r(rng.uniform(-0.6, 0.6))]
    start = [_r(-side * rng.uniform(0.6, 1.4)), _r(rng.uniform(-0.5, 0.5))]
    elbow, u, a = _link2(goal)
    s = rng.uniform(0.5, 1.0) * _LENGTHS[1]
    p = (elbow[0] + u[0] * s, elbow[1] + u[1] * s)
    # The tip's direction of travel at the goal when joint 1 turns from start to goal.
    turn = 1.0 if goal[0] > start[0] else -1.0
    t = (turn * (_LENGTHS[0] * math.cos(goal[0]) + _LENGTHS[1] * math.cos(a)),
         turn * (_LENGTHS[0] * math.sin(goal[0]) + _LENGTHS[1] * math.sin(a)))
    tn = math.hypot(*t)
    r = rng.uniform(0.10, 0.15)
    gap = rng.uniform(0.05, 0.15)
    d = _RADIUS + r + gap
    c = [_r(p[0] + t[0] / tn * d), _r(p[1] + t[1] / tn * d)]
    return start, goal, [{"shape": "disk", "center": c, "radius": _r(r)}], 0.0, STATIC_DURATION


FAMILIES: dict[str, Family] = {
    f.name: f
    for f in [
        Family("clutter", False, "Case 1a/1b layouts, obstacles moved by up to 0.15 m", _draw_clutter),
        Family("rising", True, "Case 2's disk rising from other places at other speeds", _draw_rising),
        Family("crossing", True, "a disk crossing the arm's sweep from the side", _draw_crossing),
        Family("two_movers", True, "a rising and a crossing disk", _draw_two_movers),
        Family("narrow_gap", False, "goal between two walls along link 2", _draw_narrow_gap),
        Family("goal_near_obstacle", False, "a disk 0.05-0.15 m beyond the goal", _draw_goal_near_obstacle),
    ]
}
FAMILY_NAMES = tuple(FAMILIES)


def _min_clearance(arm: _native.TwoLinkArm, q: Sequence[float], obstacles: Sequence[_native.Obstacle], t: float) -> float:
    if not obstacles:
        return math.inf
    return float(min(arm.link_clearances(q, obstacles, t)))


def check_scene(data: dict[str, Any]) -> str | None:
    """Why the scenario table ``data`` (without a controller) is not a valid suite scene,
    or None when it is (the rules are in the module docs)."""
    try:
        scn = _native.Scenario.from_dict({**data, "controller": {"kind": "fuzzy"}}, source=str(data.get("name")))
    except _native.PyfuzzyError as e:
        return f"invalid scenario: {e}"
    arm = scn.arm
    start, goal = [float(x) for x in scn.start], [float(x) for x in scn.goal]
    if max(abs(start[1]), abs(goal[1])) > Q2_START_GOAL:
        return "|q2| of the start or goal above 2.4 rad"
    obstacles = scn.obstacles
    tables = data["obstacles"]
    statics = [o for o, tab in zip(obstacles, tables) if "motion" not in tab]
    movers = [o for o, tab in zip(obstacles, tables) if "motion" in tab]
    for t in (0.0, 0.5, 1.0):
        if _min_clearance(arm, start, obstacles, t) < START_MARGIN:
            return f"start closer than {START_MARGIN} m to an obstacle at t = {t} s"
    if _min_clearance(arm, goal, statics, 0.0) < GOAL_MARGIN:
        return f"goal closer than {GOAL_MARGIN} m to a static obstacle"
    if _min_clearance(arm, goal, movers, float(data["sim"]["duration"])) < GOAL_MARGIN:
        return f"goal closer than {GOAL_MARGIN} m to a mover at the end of the run"
    static_tables = [tab for tab in tables if "motion" not in tab]
    if not reachable(start, goal, static_tables, arm.lengths, arm.radius):
        return "goal not connected to the start through free configurations"
    return None


def _speed_range(speed: Any) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in speed)
    except (TypeError, ValueError):
        raise type_error("speed", f"`speed` must be a pair (lo, hi) of m/s, got {speed!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo <= hi):
        bad = lo if not (math.isfinite(lo) and lo >= 0.0) else hi
        raise input_error("speed", bad, f"`speed` must satisfy 0 <= lo <= hi (finite, m/s), got ({lo}, {hi})")
    return lo, hi


def generate(
    family: str,
    count: int,
    seed: int = 1,
    speed: tuple[float, float] = (0.1, 0.6),
    max_attempts: int = 200,
) -> list[SuiteScene]:
    """``count`` valid scenes of ``family`` (see the module docs) for the suite seed
    ``seed``; scene ``i`` depends only on (seed, family, i). ``speed`` is the range
    (m/s) of the movers' speeds (not used by static families). Raises ``InputError``
    (``param`` = the argument) for an unknown family or a bad count, speed range or
    ``max_attempts``, and when ``max_attempts`` draws of one scene are all invalid
    (``param = "max_attempts"``, the message says the family, the scene and the last
    reason)."""
    from ..sweep import _count  # the shared count check (InputTypeError / InputError)

    if family not in FAMILIES:
        raise input_error("family", None, f"unknown suite family {family!r}; one of {', '.join(FAMILY_NAMES)}")
    count = _count("count", count)
    seed = _count("seed", seed)
    max_attempts = _count("max_attempts", max_attempts)
    if max_attempts < 1:
        raise input_error("max_attempts", 0, "`max_attempts` must be >= 1, got 0")
    lo_hi = _speed_range(speed)
    fam = FAMILIES[family]
    scenes = []
    for i in range(count):
        s = scene_seed(seed, family, i)
        rng = SplitMix64(s)
        why = "no draw"
        for _attempt in range(max_attempts):
            d = fam.draw(rng, lo_hi)
            if d is None:
                why = "a mover's path passes the shoulder or does not leave the reach in time"
                continue
            start, goal, obstacles, v, duration = d
            data = {
                "name": f"suite/{family}/{seed}/{i}",
                "description": f"pyfuzzy suite, family {family} ({fam.summary}), seed {seed}, scene {i}",
                "arm": suite_arm_table(),
                "limits": suite_limits_table(),
                "start": {"q": start},
                "goal": {"q": goal},
                "obstacles": [{"name": f"obstacle {k}", **o} for k, o in enumerate(obstacles)],
                "sim": {"duration": duration, "record": False},
            }
            reason = check_scene(data)
            if reason is None:
                scenes.append(SuiteScene(family, i, s, v, fam.moving, data))
                break
            why = reason
        else:
            raise input_error(
                "max_attempts",
                max_attempts,
                f"suite family {family!r}, scene {i} (seed {seed}): no valid scene in {max_attempts} draws "
                f"(last: {why})",
            )
    return scenes
