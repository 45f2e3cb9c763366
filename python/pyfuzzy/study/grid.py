"""``grid``: the scenes of a study, one per point of the product of its axes, each built
by ``Scenario.replace`` (arm_dyn's dotted overrides) and kept with its parameters."""

from __future__ import annotations

import itertools
from typing import Any, Iterable, Iterator, Mapping, Sequence, overload

from .. import _native
from .._errors import input_error, type_error

__all__ = ["grid", "Study", "StudyResults"]


class Study(Sequence[_native.Scenario]):
    """The scenes of a study and the parameters of each (a sequence of scenes: pass it
    to :func:`pyfuzzy.simulate_batch`, which then returns :class:`StudyResults`).

    ``scenes[i]`` was built from the base with the overrides ``overrides[i]``;
    ``params[i]`` maps each axis (its dotted path) to the value's label (the value
    itself unless the axis gave labels). ``axes`` are the paths in the order given.
    """

    __slots__ = ("scenes", "params", "overrides", "axes")

    def __init__(
        self,
        scenes: Sequence[_native.Scenario],
        params: Sequence[Mapping[str, Any]],
        overrides: Sequence[Mapping[str, Any]] | None = None,
        axes: Sequence[str] = (),
    ) -> None:
        if len(params) != len(scenes) or (overrides is not None and len(overrides) != len(scenes)):
            raise input_error("params", len(params), "a Study needs one params dict per scene "
                              f"({len(scenes)} scenes, {len(params)} params)")
        self.scenes: tuple[_native.Scenario, ...] = tuple(scenes)
        self.params: tuple[dict[str, Any], ...] = tuple(dict(p) for p in params)
        self.overrides: tuple[dict[str, Any], ...] = tuple(
            dict(o) for o in (overrides if overrides is not None else params))
        self.axes: tuple[str, ...] = tuple(axes)

    @overload
    def __getitem__(self, i: int) -> _native.Scenario: ...
    @overload
    def __getitem__(self, i: slice) -> Study: ...
    def __getitem__(self, i: int | slice) -> _native.Scenario | Study:
        if isinstance(i, slice):
            return Study(self.scenes[i], self.params[i], self.overrides[i], self.axes)
        return self.scenes[i]

    def __len__(self) -> int:
        return len(self.scenes)

    def __iter__(self) -> Iterator[_native.Scenario]:
        return iter(self.scenes)

    def items(self) -> Iterator[tuple[dict[str, Any], _native.Scenario]]:
        """(params, scene) pairs in order."""
        return zip(self.params, self.scenes)

    def __getstate__(self) -> tuple[Any, ...]:
        return (self.scenes, self.params, self.overrides, self.axes)

    def __setstate__(self, state: tuple[Any, ...]) -> None:
        self.scenes, self.params, self.overrides, self.axes = state

    def __repr__(self) -> str:
        return f"Study({len(self)} scenes, axes={list(self.axes)!r})"


class StudyResults(list[_native.SimResult]):
    """The results of a :class:`Study` in its order (a list), with ``params[i]`` the
    parameters of run ``i`` (what :func:`pyfuzzy.to_dataframe` puts in its first columns)."""

    def __init__(self, results: Iterable[_native.SimResult], params: Sequence[Mapping[str, Any]]) -> None:
        super().__init__(results)
        if len(params) != len(self):
            raise input_error("params", len(params),
                              f"{len(self)} results but {len(params)} params dicts")
        self.params: list[dict[str, Any]] = [dict(p) for p in params]


def _axis(path: object, values: object) -> list[tuple[Any, Any]]:
    """(label, value) pairs of one axis: a mapping gives labels, any other iterable
    (not a str) is its own labels."""
    if not isinstance(path, str) or not path:
        raise type_error("axes", f"an axis of `grid` must be a dotted override path (a non-empty str), got {path!r}")
    if isinstance(values, Mapping):
        pairs = list(values.items())
    elif isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise type_error(f"axes[{path!r}]", f"the values of axis {path!r} must be a list or a "
                         f"dict of labels to values, got {type(values).__name__}")
    else:
        pairs = [(_label(v), v) for v in values]
    if not pairs:
        raise input_error(f"axes[{path!r}]", 0, f"axis {path!r} has no values")
    return pairs


def _label(v: Any) -> Any:
    """The label of an unlabelled value, something a table can group by: a number, str,
    bool or None is itself; a list or tuple the tuple of its labels; a table with a
    ``kind`` (``{"kind": "pd_gravity", ...}``) its kind when that is all it says, else its
    items; any other object (a controller, an obstacle) its ``repr``. Give a dict of
    labels to values to choose them."""
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    if isinstance(v, (list, tuple)):
        return tuple(_label(x) for x in v)
    if isinstance(v, Mapping):
        if set(v) == {"kind"}:
            return _label(v["kind"])
        return tuple((k, _label(x)) for k, x in v.items())
    return repr(v)


#: At most this many scenes per grid (the product of the axes is built in memory).
MAX_SCENES = 1_000_000


def grid(base: _native.Scenario, axes: Mapping[str, Any]) -> Study:
    """The scenes of a study: one per point of the product of ``axes`` (the first axis
    varies slowest), each ``base.replace({path: value, ...})``.

    ``axes`` maps a dotted override path (``"controller.K"``, ``"obstacles[2].motion.velocity"``,
    ``"sim.duration"``, or a whole table such as ``"controller"``) to its values: a
    list, or a dict from labels to values (the label is what the study's table and
    plots show, e.g. ``{0.3: (0.0, 0.3)}`` for a speed, ``{"PD": {"kind": "pd_gravity"}}``).
    An override that does not apply raises the ``ScenarioError`` of ``replace``, which
    names the override.
    """
    if not isinstance(base, _native.Scenario):
        raise type_error("base", f"`base` must be a Scenario, got {type(base).__name__}")
    if not isinstance(axes, Mapping):
        raise type_error("axes", f"`axes` must be a dict of override paths to values, got {type(axes).__name__}")
    paths = list(axes)
    columns = [_axis(p, axes[p]) for p in paths]
    total = 1
    for c in columns:
        total *= len(c)
    if total > MAX_SCENES:
        raise input_error("axes", total, f"the grid has {total} scenes, more than {MAX_SCENES}")
    scenes, params, overrides = [], [], []
    for point in itertools.product(*columns):
        change = {p: v for p, (_, v) in zip(paths, point)}
        scenes.append(base.replace(change))
        params.append({p: label for p, (label, _) in zip(paths, point)})
        overrides.append(change)
    return Study(scenes, params, overrides, paths)
