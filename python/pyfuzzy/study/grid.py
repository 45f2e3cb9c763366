"""The scenes of a study kept with their parameters (:class:`Study`), and the results
kept with them (:class:`StudyResults`)."""

from __future__ import annotations

from typing import Any, Iterable, Iterator, Mapping, Sequence, overload

from .. import _native
from .._errors import input_error

__all__ = ["Study", "StudyResults"]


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
