"""The controllers the suite compares, by name.

Each entry is the ``[controller]`` table a scene gets (plus, where the controller needs it,
``[sim]`` keys for scenes with moving obstacles and a ``[safety]`` table), so every
controller runs on exactly the same scene tables. Defaults are the library's:

``fuzzy``       the paper's controller (``kind = "fuzzy"``, paper preset and gains)
``pd_gravity``  PD plus gravity, eq. (14)
``khatib``      Khatib's FIRAS potential
``harmonic``    the harmonic potential, eq. (16); on scenes with movers the field is
                rebuilt every ``HARMONIC_REPLAN_PERIOD`` s (``sim.replan_period``) for
                the obstacles' current poses
``robust``      the robust fuzzy preset (``preset = "robust"``: self-avoidance,
                anticipation, the goal fade and the safety filter, with round 3's tuned
                gains and filter settings, :data:`ROBUST_MINED3`), when the installed wheel
                has it (:func:`available`)

``robust_tuned`` (not in the default set) is the robust preset with the gains and filter
settings :data:`ROBUST_TUNED` found by ``benchmarks/tune_suite.py`` (``pf.tune`` on the
moving families of suite seed 2 at 0.1-0.4 m/s, 40 scenes each): scenes of any other seed
were never seen by the tuner. ``robust_mined`` (not in the default set) is the preset as it
is now with the settings :data:`ROBUST_MINED` that ``benchmarks/tune_suite.py
--mine-seeds 3-17,100-129`` found when the scenes where the defaults collide joined its
training scenes: held out it collides about five times less than the defaults and succeeds
0.7 % less (docs/fitting.md, "Tuned on mined hard scenes"); ``robust_mined2`` is a second
round from it (``--start-from``), ``robust_mined3`` a third, mined on fresh seeds (the
preset's defaults since 2026-12-25: ``robust`` runs the same), and ``robust_mined4`` a
fourth (fewer successes than the third). ``robust_one_round`` is one round of under ten
minutes from the paper's gains on the rounds' mined scenes, with the damping held at or above
the paper's (:data:`ROBUST_ONE_ROUND`). ``robust_untuned`` is the preset with its defaults
from before that (the paper's gains, the filter's generic barrier gains and margin,
:data:`ROBUST_UNTUNED`): what every ``robust`` row measured until then.

The ablation (not in the default set; ``pyfuzzy suite --controllers ...``): the robust
preset without each mechanism (``robust_no_safety``, ``robust_no_evasion``,
``robust_no_return``, ``robust_no_anticipation``, ``robust_no_self_avoidance``,
``robust_no_goal_fade``), with the constant-velocity evasion instead of the space-time
search (``robust_velocities``), with return's straight course only (``robust_straight_return``),
with the swept barriers on (``robust_swept``), the preset
before the space-time search (``robust_previous``), and the safety filter alone around the
paper's law and the baselines (``fuzzy_safety``, ``pd_gravity_safety``, ``khatib_safety``).

The controllers that need a newer wheel than the one installed are reported by
:func:`available` and left out of the default set, never silently replaced.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .. import _native
from .._errors import input_error

__all__ = ["ControllerSpec", "CONTROLLERS", "DEFAULT_CONTROLLERS", "HARMONIC_REPLAN_PERIOD",
           "ROBUST_MINED", "ROBUST_MINED2", "ROBUST_MINED3", "ROBUST_MINED4", "ROBUST_ONE_ROUND",
           "ROBUST_PREVIOUS_SAFETY", "ROBUST_TUNED", "ROBUST_UNTUNED", "available", "resolve"]

#: Replanning period (s) of the harmonic field on scenes with moving obstacles (the
#: shipped ``limits/harmonic_moving_obstacle.toml`` uses the same).
HARMONIC_REPLAN_PERIOD = 0.25

#: The robust preset's tuned settings (``benchmarks/tune_suite.py`` before evasion was among
#: its coordinates, seed 0, 265 candidates on 120 scenes of suite seed 2;
#: ``docs/img/tune_suite_before_evasion.json``, rounded to 4 digits): the ``[controller]`` keys
#: and the ``[safety]`` table, ``sweep_time`` (the swept barriers) tuned with the rest. The
#: re-tunings with evasion among the coordinates did worse on held-out scenes than the
#: preset's defaults (docs/fitting.md), so this set stays. It was tuned on the preset
#: before the space-time search, whose evasion (constant velocities, no return) it pins.
ROBUST_TUNED: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [35.08, 103.7], "Df": [0.2218, 0.3238],
                   "d_a": 0.03339, "kd": [12.12, 22.57], "lookahead": 0.5173},
    "safety": {"k0": 51.54, "k1": 5.319, "margin": 0.04899, "sweep_time": 1.58,
               "evasion_search": "velocities", "return_clearance": 0.0, "evasion_horizon": 3.0},
}

#: The robust preset's settings tuned on mined hard scenes (``benchmarks/tune_suite.py
#: --mine-seeds 3-17,100-129 --mine-families two_movers``, seed 0, 111 candidates on 146
#: scenes; ``docs/img/tune_suite_mined.json``'s ``best``, unrounded, so that the suite runs
#: the set that was measured held out): the ``[controller]`` keys and the ``[safety]`` keys
#: tuned, the rest of the filter (evasion's space-time search, return) at its defaults.
ROBUST_MINED: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [19.716632536354545, 82.29235745013494],
                   "Df": [0.2464431053327564, 0.37876897355088623], "d_a": 0.06092979269615055,
                   "kd": [7.519117784711353, 18.908957182749653], "lookahead": 0.056608170366664795},
    "safety": {"k0": 188.04600154169407, "k1": 7.993045608480748, "margin": 0.0667720908514059,
               "sweep_time": 0.005263226667118343, "evasion_horizon": 3.5453072608183853},
}

#: A second round of the same (``benchmarks/tune_suite.py --start-from
#: docs/img/tune_suite_mined.json``): started from :data:`ROBUST_MINED`, trained with its
#: hard scenes and the 11 more where it collides; ``docs/img/tune_suite_mined2.json``'s
#: ``best``, unrounded.
ROBUST_MINED2: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [15.613306008301937, 97.83387387742923], "Df": [0.41732945137964517, 0.2751534323077016], "d_a": 0.08125398259159329, "kd": [10.37622558322278, 15.777829215125724], "lookahead": 0.37843625144091864},
    "safety": {"k0": 139.66911647608757, "k1": 3.751412054683722, "margin": 0.04953145491090635, "sweep_time": 0.0467042943909644, "evasion_horizon": 2.1722721745365887},
}

#: A third round (``benchmarks/tune_suite.py --start-from docs/img/tune_suite_mined2.json
#: --mine-seeds 150-169 --mine-families rising,crossing,two_movers``): started from
#: :data:`ROBUST_MINED2`, trained with its 37 hard scenes and the 9 more where it collides on
#: the seeds 150-169; ``docs/img/tune_suite_mined3.json``'s ``best``, unrounded.
ROBUST_MINED3: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [29.730050395744634, 81.34035627620166], "Df": [0.5025391761018384, 0.4582694512418599], "d_a": 0.10615880682094161, "kd": [12.225098267493461, 12.378525938885593], "lookahead": 0.47109525518607476},
    "safety": {"k0": 199.11134922260698, "k1": 6.189976746409523, "margin": 0.047171788446129244, "sweep_time": 0.005575136014147908, "evasion_horizon": 2.9623236802178545},
}

#: A fourth round (``--start-from docs/img/tune_suite_mined3.json --mine-seeds 180-199``):
#: started from :data:`ROBUST_MINED3`, trained with its 46 hard scenes and the 2 more where it
#: collides on the seeds 180-199; ``docs/img/tune_suite_mined4.json``'s ``best``, unrounded.
#: Held out it trades successes for its few collisions (goal_near_obstacle 75 of 100 on seed
#: 200): docs/fitting.md.
ROBUST_MINED4: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [37.85049073042447, 70.3994896589742], "Df": [0.49355182047949164, 0.5304500890216988], "d_a": 0.0686701206587556, "kd": [9.056827932522364, 23.041941202341743], "lookahead": 0.4570895657794141},
    "safety": {"k0": 187.57571086080543, "k1": 10.82377695535915, "margin": 0.05408655431012656, "sweep_time": 0.007300281238748946, "evasion_horizon": 2.617235399573026},
}

#: One round from the paper's gains (``--start-from untuned --hard-from
#: docs/img/tune_suite_mined4.json --budget 88 --bounds '{"controller.kd": [[8, 20], [15, 40]]}'``):
#: trained on the 48 mined scenes and 15 per family of seed 2, 89 candidates in 291 s;
#: ``docs/img/tune_suite_one_round.json``'s ``best``, unrounded. Held out on the fresh seeds
#: 250-259 it meets the rule written before its runs (docs/fitting.md, "One round with the
#: paper's damping"); the same round with the tuner's seeds 1 and 2 does not, and on the seeds
#: 260-269 this set collides once at up to 0.4 m/s ("The procedure or one seed?").
ROBUST_ONE_ROUND: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [19.42593477835969, 134.68184864343894], "Df": [0.2894793396715041, 0.611937588813603], "d_a": 0.03238630802221066, "kd": [11.183733419252851, 22.908780289576065], "lookahead": 0.5964138170963872},
    "safety": {"k0": 34.98981154580755, "k1": 7.171554845450154, "margin": 0.02510557392846694, "sweep_time": 0.086672437459829, "evasion_horizon": 2.843512377520765},
}

#: The robust preset's defaults before round 3's tuned set became them (2026-12-25): the
#: paper's gains with the 0.25 s look ahead, and the filter's generic barrier gains and
#: margin, no sweep and a 3 s evasion horizon: ``robust_untuned``. Every ``robust`` row of
#: SUITE.md and docs/fitting.md measured before that date measured these.
ROBUST_UNTUNED: dict[str, dict[str, Any]] = {
    "controller": {"kind": "fuzzy", "preset": "robust", "K": [15.0, 70.0], "Df": [0.15, 0.35],
                   "d_a": 0.15, "kd": [8.0, 15.0], "lookahead": 0.25},
    "safety": {"k0": 36.0, "k1": 12.0, "margin": 0.02, "sweep_time": 0.0, "evasion_horizon": 3.0},
}

#: The robust preset's ``[safety]`` defaults before the space-time search became its
#: evasion (1 s swept barriers, the 25 constant velocities, no return): ``robust_previous``,
#: with :data:`ROBUST_UNTUNED`'s gains and barriers.
ROBUST_PREVIOUS_SAFETY: dict[str, Any] = {**ROBUST_UNTUNED["safety"], "sweep_time": 1.0,
                                          "evasion_search": "velocities", "return_clearance": 0.0}


@dataclass(frozen=True)
class ControllerSpec:
    """A named controller of the suite: its ``[controller]`` table, ``[sim]`` keys for
    scenes with movers, and extra top-level tables (``safety``)."""

    name: str
    controller: dict[str, Any]
    description: str
    moving_sim: dict[str, Any] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)

    def on(self, scene: _native.Scenario) -> _native.Scenario:
        """``scene`` (any scenario, not only a suite scene) run by this controller: its
        ``[controller]`` table, its extra tables, and its ``[sim]`` keys for movers when an
        obstacle of the scene moves."""
        changes: dict[str, Any] = {"controller": dict(self.controller)}
        changes.update({k: dict(v) for k, v in self.extra.items()})
        if self.moving_sim and any("motion" in o for o in scene.to_dict().get("obstacles", [])):
            changes.update({f"sim.{k}": v for k, v in self.moving_sim.items()})
        return scene.replace(changes)


CONTROLLERS: dict[str, ControllerSpec] = {
    s.name: s
    for s in [
        ControllerSpec("fuzzy", {"kind": "fuzzy"}, "the paper's fuzzy controller (eq. 17, paper gains)"),
        ControllerSpec("pd_gravity", {"kind": "pd_gravity"}, "PD plus gravity (eq. 14)"),
        ControllerSpec("khatib", {"kind": "khatib"}, "Khatib's FIRAS potential"),
        ControllerSpec(
            "harmonic",
            {"kind": "harmonic"},
            f"harmonic potential (eq. 16), field rebuilt every {HARMONIC_REPLAN_PERIOD} s among movers",
            moving_sim={"replan_period": HARMONIC_REPLAN_PERIOD},
        ),
        ControllerSpec("robust", {"kind": "fuzzy", "preset": "robust"}, "the robust fuzzy preset"),
        ControllerSpec("robust_tuned", ROBUST_TUNED["controller"],
                       "the robust preset with gains and filter tuned on suite seed 2 (benchmarks/tune_suite.py)",
                       extra={"safety": ROBUST_TUNED["safety"]}),
        ControllerSpec("robust_mined", ROBUST_MINED["controller"],
                       "the robust preset tuned with the scenes its defaults collide in (benchmarks/tune_suite.py --mine-seeds)",
                       extra={"safety": ROBUST_MINED["safety"]}),
        ControllerSpec("robust_mined2", ROBUST_MINED2["controller"],
                       "robust_mined tuned again with the scenes it collides in (tune_suite.py --start-from)",
                       extra={"safety": ROBUST_MINED2["safety"]}),
        ControllerSpec("robust_mined3", ROBUST_MINED3["controller"],
                       "robust_mined2 tuned again with the scenes it collides in on fresh seeds (tune_suite.py --start-from)",
                       extra={"safety": ROBUST_MINED3["safety"]}),
        ControllerSpec("robust_mined4", ROBUST_MINED4["controller"],
                       "robust_mined3 tuned again with the scenes it collides in on fresh seeds (fewer successes)",
                       extra={"safety": ROBUST_MINED4["safety"]}),
        ControllerSpec("robust_one_round", ROBUST_ONE_ROUND["controller"],
                       "the robust preset tuned in one round of under ten minutes from the paper's gains, damping at or above theirs",
                       extra={"safety": ROBUST_ONE_ROUND["safety"]}),
        ControllerSpec("robust_no_safety", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset without the safety filter (and so without its goal fade)",
                       extra={"safety": {"enabled": False}}),
        ControllerSpec("robust_swept", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset with the filter's swept barriers of movers (`[safety] sweep_time = 1`)",
                       extra={"safety": {"sweep_time": 1.0}}),
        ControllerSpec("robust_no_evasion", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset without evasion (the look ahead along movers' predicted paths)",
                       extra={"safety": {"evasion_horizon": 0.0}}),
        ControllerSpec("robust_no_return", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset without evasion's return to the goal (`[safety] return_clearance = 0`)",
                       extra={"safety": {"return_clearance": 0.0}}),
        ControllerSpec("robust_straight_return", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset whose return only takes the straight course (`[safety] return_search = \"straight\"`)",
                       extra={"safety": {"return_search": "straight"}}),
        ControllerSpec("robust_velocities", {"kind": "fuzzy", "preset": "robust"},
                       "robust preset with evasion's 25 constant velocities instead of the space-time search",
                       extra={"safety": {"evasion_search": "velocities"}}),
        ControllerSpec("robust_previous", ROBUST_UNTUNED["controller"],
                       "the robust preset before the space-time search (1 s swept barriers, 25 constant velocities, no return)",
                       extra={"safety": dict(ROBUST_PREVIOUS_SAFETY)}),
        ControllerSpec("robust_untuned", ROBUST_UNTUNED["controller"],
                       "the robust preset with its defaults before round 3's tuned set (paper gains, generic barriers)",
                       extra={"safety": dict(ROBUST_UNTUNED["safety"])}),
        ControllerSpec("robust_no_anticipation", {"kind": "fuzzy", "preset": "robust", "anticipation": False},
                       "robust preset without anticipation"),
        ControllerSpec("robust_no_self_avoidance", {"kind": "fuzzy", "preset": "robust", "self_avoidance": False},
                       "robust preset without self-avoidance"),
        ControllerSpec("robust_no_goal_fade", {"kind": "fuzzy", "preset": "robust", "goal_fade": 0.0},
                       "robust preset without the goal fade of its distance inputs"),
        ControllerSpec("fuzzy_safety", {"kind": "fuzzy"}, "the paper's fuzzy law behind the safety filter",
                       extra={"safety": {}}),
        ControllerSpec("pd_gravity_safety", {"kind": "pd_gravity"}, "PD plus gravity behind the safety filter",
                       extra={"safety": {}}),
        ControllerSpec("khatib_safety", {"kind": "khatib"}, "Khatib behind the safety filter",
                       extra={"safety": {}}),
    ]
}

#: The suite's default comparison (those of them the installed wheel has).
DEFAULT_CONTROLLERS = ("fuzzy", "pd_gravity", "khatib", "harmonic", "robust")

_PROBE = {
    "name": "probe",
    "start": {"q": [1.0, 0.3]},
    "goal": {"q": [-1.0, 0.3]},
    "sim": {"duration": 0.01, "record": False},
}


def available(spec: ControllerSpec) -> str | None:
    """None when the installed wheel accepts ``spec``'s tables, else the reason (the
    scenario error)."""
    try:
        _native.Scenario.from_dict({**_PROBE, "controller": spec.controller, **spec.extra}).controller()
    except _native.PyfuzzyError as e:
        return str(e)
    return None


def resolve(names: list[str] | tuple[str, ...] | None) -> list[ControllerSpec]:
    """The specs for ``names`` (``None``: :data:`DEFAULT_CONTROLLERS` that are available).
    An unknown name or one the wheel cannot build raises ``InputError`` (``param =
    "controllers"``) naming it."""
    if names is None:
        return [CONTROLLERS[n] for n in DEFAULT_CONTROLLERS if available(CONTROLLERS[n]) is None]
    out = []
    for n in names:
        spec = CONTROLLERS.get(n)
        why = f"unknown controller {n!r}; one of {', '.join(CONTROLLERS)}" if spec is None else None
        if spec is not None:
            reason = available(spec)
            if reason is not None:
                why = f"controller {n!r} is not available in this build: {reason}"
        if why is not None:
            raise input_error("controllers", None, why)
        assert spec is not None
        out.append(spec)
    return out
