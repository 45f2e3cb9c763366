"""README.md works anywhere: every Python and CLI example in it runs from an empty temporary
folder against the installed wheel (not against this checkout's files).

How README.md's fenced code blocks are treated (README.md repeats this in an invisible
HTML comment; a new example is run by default):

* ```` ```python ```` (or ``py``, ``python3``) blocks run whole, each as a script in a
  subprocess of this interpreter, in a fresh empty temporary folder, without PYTHONPATH.
  They must exit 0; an ``assert`` in an example makes its claim part of the test. The
  script is a file in a folder of its own (not on stdin: multiprocessing's ``spawn``,
  which Dask's worker processes use, imports the main script again by its path).
* ```` ```sh ```` (or ``bash``, ``shell``, ``console``) blocks: every command (a line,
  ``\\`` continuations joined, ``#`` comments and a leading ``$ `` prompt dropped) must be
  ``pyfuzzy ...`` (the installed console script) or ``python -m pyfuzzy ...``; they run in
  order in one fresh empty folder per block and must exit 0. Pipes, redirections and
  ``&&`` are refused (write them as separate commands).
* A block that is not meant to run (install lines, make targets, paths of a checkout)
  carries the HTML comment ``<!-- readme-test: skip REASON -->`` on the line right before
  its opening fence; the reason is required.
* Other languages are not run here: ```` ```rust ```` blocks are doctests of ``arm_dyn``
  (``cargo test``), ``toml``/``text`` blocks are data.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
README = REPO / "README.md"

PYTHON_LANGS = {"python", "py", "python3"}
SHELL_LANGS = {"sh", "bash", "shell", "console"}
SKIP_MARK = re.compile(r"^\s*<!--\s*readme-test:\s*skip\b(?P<reason>.*?)-->\s*$")
FENCE = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
SHELL_OPERATORS = {"|", "||", "&&", ";", ">", ">>", "<", "&", "2>", "2>&1"}
TIMEOUT = 600  # s per block; the slowest example (`pyfuzzy reproduce`) takes ~1 min on 2 loaded cores


@dataclass(frozen=True)
class Block:
    line: int  # 1-based line of the opening fence
    lang: str
    text: str
    skip: str | None  # the reason, when marked with <!-- readme-test: skip REASON -->

    @property
    def id(self) -> str:
        return f"README.md:{self.line}:{self.lang or 'plain'}"


def extract_blocks(markdown: str) -> list[Block]:
    """The fenced code blocks of ``markdown`` (CommonMark fences: 3+ backticks or tildes,
    indented at most 3 spaces, closed by a fence of the same character at least as long),
    with their language (first word of the info string) and skip marker."""
    lines = markdown.splitlines()
    blocks: list[Block] = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or (m["fence"][0] == "`" and "`" in m["info"]):
            i += 1
            continue
        fence, indent = m["fence"], len(m["indent"])
        info = m["info"].strip()
        lang = info.split()[0].split(",")[0].lower() if info else ""
        skip = None
        if i > 0:
            mark = SKIP_MARK.match(lines[i - 1])
            if mark:
                skip = mark["reason"].strip().strip(":-").strip()
                if not skip:
                    raise ValueError(f"README.md:{i}: a readme-test skip marker needs a reason")
        body: list[str] = []
        j = i + 1
        while j < len(lines):
            close = FENCE.match(lines[j])
            if close and close["fence"][0] == fence[0] and len(close["fence"]) >= len(fence) and not close["info"].strip():
                break
            body.append(re.sub(rf"^ {{0,{indent}}}", "", lines[j]))
            j += 1
        blocks.append(Block(line=i + 1, lang=lang, text="\n".join(body) + "\n", skip=skip))
        i = j + 1
    return blocks


def shell_commands(text: str) -> list[list[str]]:
    """The commands of a shell block as argument lists (module docs); raises ValueError
    naming a command that is not a pyfuzzy command or that uses shell syntax."""
    joined = re.sub(r"\\\n", " ", text)
    out = []
    for raw in joined.splitlines():
        line = raw.strip()
        if line.startswith("$ "):
            line = line[2:]
        words = shlex.split(line, comments=True)
        if not words:
            continue
        bad = SHELL_OPERATORS.intersection(words)
        if bad:
            raise ValueError(f"{line!r}: shell syntax {sorted(bad)} is not run; split it or mark the block")
        if words[0] == "pyfuzzy":
            out.append(words)
        elif words[0] in ("python", "python3") and words[1:3] == ["-m", "pyfuzzy"]:
            out.append(words)
        else:
            raise ValueError(
                f"{line!r} is not a `pyfuzzy` / `python -m pyfuzzy` command: mark its block "
                "with <!-- readme-test: skip REASON --> if it is not meant to run"
            )
    return out


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP")}
    env["MPLBACKEND"] = "Agg"
    # Prepend this interpreter's bin folder, so that `pyfuzzy` is the installed console script.
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    return env


def _console_script() -> str:
    here = Path(sys.executable).parent / "pyfuzzy"
    found = str(here) if here.exists() else shutil.which("pyfuzzy")
    if not found:
        pytest.fail("the `pyfuzzy` console script is not installed next to this interpreter")
    return found


def _run(argv: list[str], cwd: Path, what: str) -> None:
    r = subprocess.run(argv, cwd=cwd, env=_env(), capture_output=True, text=True, timeout=TIMEOUT)
    if r.returncode != 0:
        pytest.fail(
            f"{what} failed with exit status {r.returncode} (run in an empty folder)\n"
            f"--- stdout (tail) ---\n{r.stdout[-3000:]}\n--- stderr (tail) ---\n{r.stderr[-3000:]}",
            pytrace=False,
        )


BLOCKS = extract_blocks(README.read_text(encoding="utf-8")) if README.is_file() else []
PYTHON_BLOCKS = [b for b in BLOCKS if b.lang in PYTHON_LANGS and b.skip is None]
SHELL_BLOCKS = [b for b in BLOCKS if b.lang in SHELL_LANGS and b.skip is None]


def test_readme_has_runnable_examples():
    """The extraction found the README's examples (a parser that matches nothing would
    make every test below vacuous)."""
    if not README.is_file():
        pytest.skip("not run from a source checkout")
    assert len(PYTHON_BLOCKS) >= 2, [b.id for b in BLOCKS]
    assert sum(len(shell_commands(b.text)) for b in SHELL_BLOCKS) >= 3, [b.id for b in BLOCKS]


def test_readme_documents_the_marker_convention():
    if not README.is_file():
        pytest.skip("not run from a source checkout")
    text = README.read_text(encoding="utf-8")
    assert "tests/test_readme.py" in text and "readme-test: skip" in text


@pytest.mark.parametrize("block", PYTHON_BLOCKS, ids=[b.id for b in PYTHON_BLOCKS])
def test_python_example_runs_in_an_empty_folder(block: Block, tmp_path: Path):
    """Law: every unmarked Python example of README.md runs, as written, from an empty
    folder against the installed package."""
    # The script lives outside the working folder, which stays empty; its own folder
    # (sys.path[0]) holds nothing else.
    work, own = tmp_path / "work", tmp_path / "script"
    work.mkdir()
    own.mkdir()
    script = own / "readme_example.py"
    script.write_text(block.text, encoding="utf-8")
    _run([sys.executable, str(script)], work, f"the Python example at {block.id} (script line 1 = README line {block.line + 1})")


@pytest.mark.parametrize("block", SHELL_BLOCKS, ids=[b.id for b in SHELL_BLOCKS])
def test_cli_example_runs_in_an_empty_folder(block: Block, tmp_path: Path):
    """Law: every command of an unmarked shell block of README.md is a pyfuzzy command and
    exits 0 from an empty folder against the installed package."""
    try:
        commands = shell_commands(block.text)
    except ValueError as e:
        pytest.fail(f"{block.id}: {e}", pytrace=False)
    assert commands, f"{block.id}: a shell block without commands (mark it or remove it)"
    for words in commands:
        if words[0] == "pyfuzzy":
            argv = [_console_script(), *words[1:]]
        else:
            argv = [sys.executable, *words[1:]]
        _run(argv, tmp_path, f"`{shlex.join(words)}` at {block.id}")


def test_examples_run_against_the_installed_package(tmp_path: Path):
    """The interpreter the examples use imports pyfuzzy from site-packages, not from this
    checkout's python/ folder (else an example could read the checkout's files)."""
    r = subprocess.run(
        [sys.executable, "-c", "import pyfuzzy; print(pyfuzzy.__file__)"],
        cwd=tmp_path, env=_env(), capture_output=True, text=True, check=True,
    )
    where = Path(r.stdout.strip()).resolve()
    assert not where.is_relative_to((REPO / "python").resolve()), where


def test_install_line_works(tmp_path: Path):
    """The README's install line for a wheel built by `make wheel` is valid shell and
    names an existing wheel with the plots extra (pip resolves it in a dry run, offline)."""
    lines = [ln.strip() for ln in README.read_text(encoding="utf-8").splitlines() if "target/wheels" in ln]
    installs = [ln.split("#")[0].strip() for ln in lines if ln.startswith("pip install")]
    assert installs, "README.md has no `pip install ...target/wheels...` line"
    if not list((REPO / "target" / "wheels").glob("pyfuzzy-*.whl")):
        pytest.skip("no wheel built (make wheel)")
    for line in installs:
        assert "[plots]" in line, line
        cmd = line.replace("pip install", f"{shlex.quote(sys.executable)} -m pip install --dry-run --no-deps --no-index -q", 1)
        r = subprocess.run(["bash", "-c", cmd], cwd=REPO, capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, f"{line!r}: {r.stderr[-2000:]}"


# ---------------------------------------------------------------- the extractor itself

SAMPLE = """\
Intro.

```sh
make demo
```

<!-- readme-test: skip needs a checkout -->
```sh
make test
```

~~~python
print("tilde")
~~~

  ```py title="x"
  import math
  ```

````python
```
nested
````

```rust
fn main() {}
```
"""


def test_extractor_finds_languages_skips_and_bodies():
    blocks = extract_blocks(SAMPLE)
    assert [(b.lang, b.skip) for b in blocks] == [
        ("sh", None), ("sh", "needs a checkout"), ("python", None), ("py", None), ("python", None), ("rust", None),
    ]
    assert blocks[2].text == 'print("tilde")\n'
    assert blocks[3].text == "import math\n"
    assert blocks[4].text == "```\nnested\n"
    assert blocks[0].line == 3


def test_extractor_refuses_unmarked_shell_and_empty_reason():
    with pytest.raises(ValueError, match="make demo"):
        shell_commands(extract_blocks(SAMPLE)[0].text)
    with pytest.raises(ValueError, match="needs a reason"):
        extract_blocks("<!-- readme-test: skip -->\n```sh\nmake\n```\n")
    with pytest.raises(ValueError, match="shell syntax"):
        shell_commands("pyfuzzy surface | head\n")
    assert shell_commands("$ pyfuzzy run a.toml \\\n  --json   # comment\npython -m pyfuzzy --help\n") == [
        ["pyfuzzy", "run", "a.toml", "--json"],
        ["python", "-m", "pyfuzzy", "--help"],
    ]
