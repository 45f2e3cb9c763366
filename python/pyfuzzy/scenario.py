"""Scenario files: reading TOML, the shipped paper scenarios, and modified copies.

A scenario file describes the arm, the controller and its gains, start, goal, obstacles,
simulation settings and limits (SI units: m, rad, s, N m). The schema is arm_dyn's
(``crates/arm_dyn/src/scenario/mod.rs``): the runtime types themselves, read and written
by serde; unknown keys are errors. Errors are
:class:`pyfuzzy.ScenarioError` naming the file, the key and what was expected.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

from . import _native
from ._errors import input_error
from ._native import Scenario

__all__ = [
    "load_scenario",
    "scenario_from_dict",
    "paper_scenario",
    "paper_scenario_path",
    "shipped_scenarios",
    "scenario_file",
    "with_changes",
    "save_scenario",
    "PAPER_CASES",
]

#: The paper's cases and the shipped files that describe them (docs/design.md section 5).
PAPER_CASES: dict[str, str] = {
    "1a": "paper_case1a.toml",
    "1b": "paper_case1b.toml",
    "2": "paper_case2.toml",
}


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Reads and validates a scenario TOML file (parsed once, in Rust).

    Raises :class:`pyfuzzy.ScenarioError` (a ``ValueError``) whose message starts with the
    file name and names the offending key, e.g.
    ``case.toml: obstacles[0].radius: must be > 0, got -1``, or for invalid TOML the line
    and column.
    """
    return _native.Scenario.from_file(Path(path))


def scenario_from_dict(data: Mapping[str, Any], source: str | None = None) -> Scenario:
    """A scenario from a dict with the layout of a scenario file."""
    return _native.Scenario.from_dict(dict(data), source=source)


def _scenario_dir() -> Path:
    return Path(str(resources.files("pyfuzzy").joinpath("scenarios")))


def shipped_scenarios() -> dict[str, Path]:
    """Every scenario file shipped inside the package (the repository's ``scenarios/``,
    ``limits/`` included), by name: the path below ``scenarios/`` without ``.toml``, with
    ``/`` as separator (``"paper_case2"``, ``"limits/stall_goal_near_obstacle"``). Sorted
    by name; load one with ``pf.load_scenario(pf.shipped_scenarios()[name])``."""
    root = _scenario_dir()
    found = {p.relative_to(root).with_suffix("").as_posix(): p for p in root.rglob("*.toml")}
    return dict(sorted(found.items()))


def scenario_file(name_or_path: str | os.PathLike[str]) -> Path:
    """The scenario file meant by ``name_or_path``: the path itself when it exists or ends
    in ``.toml``; otherwise the shipped scenario of that name (a key of
    :func:`shipped_scenarios`, e.g. ``"u_trap"`` or ``"limits/stall_goal_near_obstacle"``),
    so that ``pyfuzzy run u_trap`` works from any folder. Raises ``ValueError`` naming the
    value and the shipped names when it is neither."""
    p = Path(name_or_path)
    if p.exists() or p.suffix == ".toml":
        return p
    shipped = shipped_scenarios()
    key = p.as_posix()
    if key in shipped:
        return shipped[key]
    raise ValueError(
        f"{str(name_or_path)!r} is neither a file nor a shipped scenario; shipped: {', '.join(shipped)}"
    )


def paper_scenario_path(case: str) -> Path:
    """The shipped file of one of the paper's cases: '1a', '1b' or '2'."""
    try:
        name = PAPER_CASES[str(case)]
    except KeyError:
        raise input_error(
            "case", case, f"unknown paper case {case!r}: expected one of {sorted(PAPER_CASES)}"
        ) from None
    return _scenario_dir() / name


def paper_scenario(case: str) -> Scenario:
    """The paper's Case 1a, 1b or 2 (docs/design.md section 5) as a :class:`Scenario`."""
    return load_scenario(paper_scenario_path(case))


def _overrides(prefix: str, changes: Mapping[str, Any], whole: bool) -> dict[str, Any]:
    """Sections of ``with_changes`` as dotted overrides: tables merged key by key (each
    leaf one override), other values (and with ``whole`` every section) replaced."""
    out: dict[str, Any] = {}
    for k, v in changes.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, Mapping) and not whole:
            out.update(_overrides(key, v, False))
        else:
            out[key] = v
    return out


def with_changes(scenario: Scenario, replace: bool = False, **sections: Any) -> Scenario:
    """A copy of ``scenario`` with sections changed, validated again.

    Tables are merged key by key (a value ``None`` deletes the key); other values replace.
    With ``replace=True`` every given section replaces the old one whole, which is what
    a different controller needs::

        pd = with_changes(case2, replace=True, controller={"kind": "pd_gravity"})
        quick = with_changes(case2, sim={"duration": 5.0})

    The same road as :meth:`Scenario.replace` (``with_changes(s, sim={"duration": 5})``
    is ``s.replace({"sim.duration": 5})``): errors name the changed key and its value,
    not the file the scenario came from.
    """
    return scenario.replace(_overrides("", sections, replace))


def scene_list(scenes: Iterable[Scenario] | Scenario) -> list[Scenario]:
    """The ``scenes`` argument of ``fit_rule_base`` and ``tune`` as a list: one Scenario or
    any iterable of them, at least one (:class:`pyfuzzy.InputError`), each a Scenario
    (:class:`pyfuzzy.InputTypeError` naming its index)."""
    items = [scenes] if isinstance(scenes, Scenario) else list(scenes)
    if not items:
        raise _native.InputError("`scenes` must hold at least one Scenario")
    for i, s in enumerate(items):
        if not isinstance(s, Scenario):
            raise _native.InputTypeError(f"`scenes[{i}]` must be a Scenario, got {type(s).__name__}")
    return items


def save_scenario(scenario: Scenario, path: str | os.PathLike[str]) -> Path:
    """Writes ``scenario`` as a TOML file (arm_dyn's writer; comments are not kept) that
    :func:`load_scenario` reads back to the same scenario. Returns the path."""
    p = Path(path)
    p.write_text(scenario.to_toml(), encoding="utf-8")
    return p
