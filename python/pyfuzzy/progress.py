"""Progress of long runs, shown the way the Python ecosystem shows it.

One rule for every front (``simulate_batch``, ``pyfuzzy reproduce``, ``pyfuzzy sweep``,
``pyfuzzy suite``), decided by the ``progress`` argument:

- ``None`` (the default): a bar only when the stream (stderr) is a terminal and there is
  more than one unit of work; nothing in a file, a pipe, CI or a notebook's captured
  stderr.
- ``True``: a bar whatever the stream is (in a file it prints a line at every tenth of
  the work instead of redrawing).
- ``False``: nothing.
- a callable: ``progress(done, total)`` is called whenever ``done`` moved (and once at
  the end), for notebooks and GUIs; nothing is drawn.

The bar is ``tqdm``'s when it is installed (``pip install pyfuzzy[progress]``), else a
plain one; both show the count, the rate (units per second) and the time left.

Usage::

    with Progress(progress, total=len(scenes), desc="simulate") as bar:
        results = _native.simulate_batch(scenes, progress=bar.callback())
        # or, for work in steps: bar.advance(); bar.write("a line above the bar")
"""

from __future__ import annotations

import io
import math
import os
import sys
import time
from types import TracebackType
from typing import Any, Callable, Protocol, TextIO

from ._errors import type_error

__all__ = ["Progress", "ProgressArg", "check_progress"]

#: What a ``progress=`` argument accepts.
ProgressArg = bool | Callable[[int, int], Any] | None


class _Display(Protocol):
    def update(self, done: int) -> None: ...
    def write(self, text: str, out: TextIO) -> None: ...
    def close(self) -> None: ...


def check_progress(progress: object) -> ProgressArg:
    """``progress`` itself when it is None, a bool or a callable; else
    :class:`pyfuzzy.InputTypeError` naming ``progress``."""
    if progress is None or isinstance(progress, bool) or callable(progress):
        return progress
    raise type_error("progress", "`progress` must be None, a bool or a callable (done, total), "
                     f"got {type(progress).__name__}")


def _is_terminal(stream: TextIO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):  # closed or not a real stream
        return False


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    s = int(round(seconds))
    return f"{s // 60}:{s % 60:02d}" if s >= 60 else f"{s} s"


class _PlainBar:
    """A dependency-free bar: redrawn with ``\\r`` on a terminal; on anything else one
    line per tenth of the work (a log stays short)."""

    WIDTH = 24

    def __init__(self, total: int, desc: str, unit: str, stream: TextIO) -> None:
        self.total, self.desc, self.unit, self.stream = total, desc, unit, stream
        self.tty = _is_terminal(stream)
        self.t0 = time.perf_counter()
        self.done = 0
        self.last_tenth = -1
        self.drawn = False

    def _line(self) -> str:
        dt = time.perf_counter() - self.t0
        rate = self.done / dt if dt > 0 else math.nan
        left = (self.total - self.done) / rate if rate > 0 else math.nan
        filled = self.WIDTH * self.done // self.total if self.total else self.WIDTH
        head = f"{self.desc}: " if self.desc else ""
        rate_s = f"{rate:.1f}" if math.isfinite(rate) else "?"
        return (f"{head}[{'#' * filled}{'.' * (self.WIDTH - filled)}] {self.done}/{self.total} "
                f"{rate_s} {self.unit}/s, {_duration(left)} left")

    def update(self, done: int) -> None:
        self.done = done
        if self.tty:
            self.stream.write("\r" + self._line())
            self.drawn = True
        else:
            tenth = 10 * done // self.total if self.total else 10
            if tenth == self.last_tenth:
                return
            self.last_tenth = tenth
            self.stream.write(self._line() + "\n")
        self.stream.flush()

    def write(self, text: str, out: TextIO) -> None:
        if self.tty and self.drawn:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
        print(text, file=out, flush=True)
        if self.tty and self.drawn:
            self.stream.write(self._line())
            self.stream.flush()

    def close(self) -> None:
        if self.tty and self.drawn:
            self.stream.write("\n")
            self.stream.flush()


def _screen(stream: TextIO) -> dict[str, Any]:
    """tqdm's size arguments: follow the terminal's width, except where it reports a
    zero size (a fresh pseudo-terminal does; tqdm then draws an empty bar, or hides it
    below row 0): 80 x 24 then."""
    try:
        size = os.get_terminal_size(stream.fileno())
    except (AttributeError, ValueError, OSError, io.UnsupportedOperation):
        return {}
    if size.columns <= 0 or size.lines <= 0:
        return {"ncols": size.columns if size.columns > 0 else 80,
                "nrows": size.lines if size.lines > 0 else 24}
    return {"dynamic_ncols": True}


class _TqdmBar:
    def __init__(self, total: int, desc: str, unit: str, stream: TextIO) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=total, desc=desc or None, unit=unit, file=stream, leave=True,
                        mininterval=0.2, **_screen(stream))
        self.done = 0

    def update(self, done: int) -> None:
        self.bar.update(done - self.done)
        self.done = done

    def write(self, text: str, out: TextIO) -> None:
        self.bar.write(text, file=out)  # clears the bar, prints, redraws it

    def close(self) -> None:
        self.bar.close()


def _display(total: int, desc: str, unit: str, stream: TextIO) -> _Display:
    try:
        import tqdm  # noqa: F401
    except ImportError:
        return _PlainBar(total, desc, unit, stream)
    return _TqdmBar(total, desc, unit, stream)


class Progress:
    """The progress of ``total`` units of work (module docs for ``progress``).

    ``update(done)`` sets the count (it never goes back), ``advance(n)`` adds to it,
    ``callback(offset)`` is the ``progress=`` argument for a native ``simulate_batch``
    of one chunk that starts at ``offset``, ``write(text)`` prints a line (above the bar
    when there is one, on ``out``, stdout by default, when not). ``rate`` is units per
    second so far. Use it as a context manager, or call ``close()``.
    """

    def __init__(
        self,
        progress: ProgressArg,
        total: int,
        *,
        desc: str = "",
        unit: str = "scene",
        stream: TextIO | None = None,
    ) -> None:
        progress = check_progress(progress)
        self.total = max(int(total), 0)
        self.stream: TextIO = sys.stderr if stream is None else stream
        self.done = 0
        self._reported = -1
        self.t0 = time.perf_counter()
        self._user: Callable[[int, int], Any] | None = None
        self._display: _Display | None = None
        if callable(progress) and not isinstance(progress, bool):
            self._user = progress
        elif progress is True or (progress is None and self.total > 1 and _is_terminal(self.stream)):
            self._display = _display(self.total, desc, unit, self.stream)

    @property
    def enabled(self) -> bool:
        """Whether anything is reported (a bar or a callback)."""
        return self._user is not None or self._display is not None

    @property
    def elapsed(self) -> float:
        """Seconds since the start."""
        return time.perf_counter() - self.t0

    @property
    def rate(self) -> float:
        """Units done per second so far (NaN before any)."""
        dt = self.elapsed
        return self.done / dt if self.done and dt > 0 else math.nan

    def update(self, done: int) -> None:
        """Sets the count of units done (clamped to ``total``; a smaller count is ignored)."""
        done = min(int(done), self.total)
        if done < self.done or done == self._reported:
            return
        self.done = self._reported = done
        if self._user is not None:
            self._user(done, self.total)
        elif self._display is not None:
            self._display.update(done)

    def advance(self, n: int = 1) -> None:
        """Adds ``n`` units done."""
        self.update(self.done + n)

    def callback(self, offset: int = 0) -> Callable[[int, int], None] | bool:
        """The ``progress=`` argument of ``pyfuzzy._native.simulate_batch`` for a chunk
        whose first scene is unit ``offset``; ``False`` when nothing is reported (the
        native batch then draws nothing either)."""
        if not self.enabled:
            return False

        def report(done: int, _chunk_total: int) -> None:
            self.update(offset + done)

        return report

    def write(self, text: str, out: TextIO | None = None) -> None:
        """Prints ``text`` as a line: above the bar when one is drawn, else on ``out``
        (stdout by default)."""
        out = sys.stdout if out is None else out
        if self._display is not None:
            self._display.write(text, out)
        else:
            print(text, file=out, flush=True)

    def close(self) -> None:
        """Ends the bar (a final newline on a terminal)."""
        if self._display is not None:
            self._display.close()
            self._display = None

    def __enter__(self) -> Progress:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
