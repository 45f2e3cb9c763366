"""Progress like the ecosystem (pyfuzzy.progress): off when stderr is not a terminal, a
bar (tqdm's when installed) when it is, a callback for notebooks."""

import io
import os
import subprocess
import sys

import pytest

import pyfuzzy as pf
from pyfuzzy.progress import Progress


class Tty(io.StringIO):
    """A stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


def _scenes(n, duration=0.5):
    return [pf.random_scene(i, sim={"duration": duration, "record": False}) for i in range(n)]


def test_nothing_is_drawn_when_stderr_is_not_a_terminal(capsys):
    # pytest's captured stderr is not a terminal: the default draws nothing.
    pf.simulate_batch(_scenes(4))
    assert capsys.readouterr().err == ""
    assert not Progress(None, 10, stream=io.StringIO()).enabled
    assert not Progress(False, 10, stream=Tty()).enabled


def test_a_terminal_gets_a_bar_with_count_and_rate_and_one_run_gets_none():
    tty = Tty()
    with Progress(None, 8, desc="simulate", stream=tty) as bar:
        assert bar.enabled
        for _ in range(8):
            bar.advance()
    text = tty.getvalue()
    assert "8/8" in text and "scene/s" in text
    assert not Progress(None, 1, stream=Tty()).enabled  # a single run: no bar


def test_plain_bar_without_tqdm(monkeypatch):
    monkeypatch.setitem(sys.modules, "tqdm", None)  # `import tqdm` raises ImportError
    log = io.StringIO()
    with Progress(True, 100, desc="sweep", stream=log) as bar:
        for _ in range(100):
            bar.advance()
    lines = log.getvalue().splitlines()
    # Not a terminal: one line per tenth of the work, no carriage returns.
    assert len(lines) == 11 and "\r" not in log.getvalue()
    assert lines[-1].startswith("sweep: [") and "100/100" in lines[-1] and "scene/s" in lines[-1]
    tty = Tty()
    with Progress(True, 4, stream=tty) as bar:
        bar.advance(4)
        bar.write("a line", out=tty)
    assert "\r" in tty.getvalue() and "a line\n" in tty.getvalue()


def test_callback_gets_done_and_total_in_order_ending_at_the_total():
    seen = []
    results = pf.simulate_batch(_scenes(12), threads=2, progress=lambda d, n: seen.append((d, n)))
    assert len(results) == 12
    assert seen[-1] == (12, 12) and all(n == 12 for _, n in seen)
    assert all(a[0] < b[0] for a, b in zip(seen, seen[1:])), seen


def test_a_failing_callback_stops_the_batch_and_is_raised():
    def boom(done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        pf.simulate_batch(_scenes(6, duration=2.0), progress=boom)


def test_a_bad_progress_argument_names_it():
    with pytest.raises(pf.InputTypeError) as info:
        pf.simulate_batch(_scenes(1), progress="yes")
    assert info.value.param == "progress"


def test_progress_counts_never_go_back_and_chunks_add_up():
    seen = []
    bar = Progress(seen.append and (lambda d, n: seen.append(d)), 10)
    cb = bar.callback(offset=6)
    cb(2, 4)
    bar.update(3)  # behind: ignored
    cb(4, 4)
    assert seen == [8, 10] and bar.done == 10
    assert Progress(False, 3).callback() is False


@pytest.mark.skipif(not hasattr(os, "openpty"), reason="needs a pseudo-terminal")
def test_a_real_terminal_gets_the_tqdm_bar():
    pytest.importorskip("tqdm")
    master, slave = os.openpty()
    code = ("import pyfuzzy as pf; pf.simulate_batch([pf.random_scene(i, sim={'duration': 0.5}) "
            "for i in range(6)], threads=1)")
    r = subprocess.run([sys.executable, "-c", code], stderr=slave, stdout=subprocess.PIPE, timeout=120)
    os.close(slave)
    out = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    os.close(master)
    assert r.returncode == 0
    text = out.decode(errors="replace")
    assert "6/6" in text and "scene/s" in text and "simulate" in text
