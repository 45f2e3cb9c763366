"""pyfuzzy: fuzzy reactive motion control of a two-link arm among moving obstacles.

A Python front to two Rust crates: ``fuzzy_core`` (Takagi-Sugeno inference) and
``arm_dyn`` (arm dynamics, obstacles, link distances, controllers, simulator).

Conventions (docs/design.md): the arm moves in a vertical plane, base at the origin, x right,
y up, gravity along -y; joint angles from the downward vertical, counter-clockwise
positive; SI units (m, rad, s, kg, N m). The fuzzy rule base is fed e_f = q - q_d (the
paper's Table 2 as printed needs it) and d = side * max(clearance - d_a, 0) with d < 0
when the nearest obstacle is on the left (the counter-clockwise side of the link).

Quick tour::

    import pyfuzzy as pf
    fis = pf.paper_fis(1.5, 0.05, 0.15)
    fis.evaluate(0.3, -0.02)                   # float in, float out; arrays broadcast
    arm = pf.TwoLinkArm.paper()
    arm.forward_dynamics(q, qdot, tau)         # numpy (2,) or batches (..., 2)
    ctrl = pf.FuzzyController(arm)
    ctrl.torque(q, qdot, q_goal, t, obstacles) # drive your own plant
    result = pf.simulate(pf.paper_scenario("2"))
    result.metrics["success"], result.q, result.tip_clearance
"""

from . import _native
from ._native import (
    ArmError,
    Box,
    Controller,
    ControlOutput,
    Disk,
    Evaluation,
    FuzzyController,
    FuzzyError,
    FuzzyReactive,
    Gaussian,
    Harmonic,
    InputError,
    InputTypeError,
    JointDistance,
    Khatib,
    LeftShoulder,
    LinkDistances,
    LinkProximity,
    Membership,
    Motion,
    Obstacle,
    PaperFis,
    PdGravity,
    Polygon,
    PyfuzzyError,
    RightShoulder,
    RuleList,
    SafetyFilter,
    Scenario,
    ScenarioError,
    Separation,
    SimResult,
    Singleton,
    SugenoGrid,
    Trapezoid,
    Triangle,
    TwoLinkArm,
    paper_fis,
    random_scene,
    simulate,
    Engine,
    load_fll,
    load_fis,
    GRID_MAX_SETS,
    RULES_MAX_INPUTS,
    RULES_MAX_RULES,
    RULES_MAX_SETS,
    PAPER_KD,
    PAPER_GRAVITY,
)
from .batch import simulate_batch  # the native batch, plus the progress rule
from .scenario import (
    PAPER_CASES,
    load_scenario,
    paper_scenario,
    paper_scenario_path,
    save_scenario,
    scenario_file,
    scenario_from_dict,
    shipped_scenarios,
    with_changes,
)
from .results import load_result
from .study import Study, StudyResults, grid, plot_metric, to_dataframe
from . import suite  # the benchmark suite: pf.suite(...) runs it, pf.suite.families etc.
from .fit import FitResult, fit_rule_base

__version__ = "0.1.0"

# Literal, so that type checkers see the re-exports (tests/typecheck/readme_api.py checks
# that every name of _native.__all__ is listed here).
__all__ = [
    # pyfuzzy._native (the Rust extension), in its registration order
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
    "SafetyFilter",
    "PdGravity",
    "Khatib",
    "Harmonic",
    "FuzzyReactive",
    "Scenario",
    "SimResult",
    "simulate",
    "simulate_batch",
    "random_scene",
    "Engine",
    "load_fll",
    "load_fis",
    # pyfuzzy.scenario
    "PAPER_CASES",
    "load_scenario",
    "paper_scenario",
    "paper_scenario_path",
    "save_scenario",
    "scenario_file",
    "scenario_from_dict",
    "shipped_scenarios",
    "with_changes",
    # pyfuzzy.results
    "load_result",
    # pyfuzzy.study (pandas and matplotlib: the `study` extra, imported when used)
    "grid",
    "Study",
    "StudyResults",
    "to_dataframe",
    "plot_metric",
    # pyfuzzy.suite (a callable subpackage)
    "suite",
    # pyfuzzy.fit
    "FitResult",
    "fit_rule_base",
]
