#!/usr/bin/env python3
"""Layout check of the Rust crates: no import cycle between files, no overlong file.

Run by ``make lint``; exits 1 (printing every problem) when

(a) the source files of a crate (``crates/*/src/**.rs``) import each other in a cycle.
    Each file is a node. ``F -> G`` when ``F`` names, in a ``use`` declaration or in
    code, a path (``crate::..``, ``super::..``, ``self::..``, or a child module of
    ``F``'s module) whose longest module prefix is ``G``'s module. A path that stops at
    a folder's module (an item defined *or re-exported* there) is a reference to that
    folder's ``mod.rs`` (or to ``lib.rs`` for the crate root). ``mod child;`` alone is
    no reference, so ``mod.rs`` declaring ``pub mod child;`` and re-exporting
    ``pub use child::X;`` is fine; ``child.rs`` then importing anything through the
    parent's ``mod.rs`` (``crate::parent::Y`` or ``super::Y``) closes a cycle: import it
    from the file that defines it. Comments (doc comments included), string literals and
    ``#[cfg(test)]`` items are ignored.

(b) a ``.rs`` file under ``crates/`` has more than ``MAX_LINES`` lines and none of its
    first 15 lines starts with ``//! Length:`` (followed by the reason it is long).

``--allow-list`` suppresses the length failures of the files listed in ``ALLOW_LONG``
and leaves the file references listed in ``ALLOW_EDGES`` out of the cycle check (files
other engineers are splitting or fixing right now; both are still reported, as notes).
``--self-test`` runs only the built-in test of the checker on a temporary tree; it also
runs, silently, before every check.

Python 3.11, standard library only. Usage: ``python3 tools/check_layout.py [--allow-list]``.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

MAX_LINES = 600
LENGTH_MARK = "//! Length:"
LENGTH_MARK_WINDOW = 15

# Overlong files that are being split by their owners right now. One comment line per
# entry; remove the entry once the file is split (the check says when it is stale).
ALLOW_LONG: dict[str, str] = {}

# File references (from, to) left out of the cycle check, in files of other owners who
# are fixing them right now. One comment line per entry; remove it once fixed.
ALLOW_EDGES: dict[tuple[str, str], str] = {}

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"


# --------------------------------------------------------------------------- lexing


def blank_comments_and_strings(src: str) -> str:
    """`src` with every comment and the inside of every string and char literal replaced
    by spaces (newlines kept, so offsets and line numbers stay valid)."""
    out = list(src)
    n = len(src)
    i = 0

    def blank(a: int, b: int) -> None:
        for k in range(a, min(b, n)):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = src[i]
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
        elif src.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if src.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif src.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            blank(i, j)
            i = j
        elif (m := re.compile(r'b?r(#*)"').match(src, i)) and (i == 0 or not _ident_char(src[i - 1])):
            close = '"' + m.group(1)
            j = src.find(close, m.end())
            j = n if j < 0 else j + len(close)
            blank(m.end(), j - len(close))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and src[j] != '"':
                j += 2 if src[j] == "\\" else 1
            blank(i + 1, j)
            i = j + 1
        elif c == "'":
            # char literal ('x', '\n', '\u{..}') or lifetime ('a)
            if i + 1 < n and src[i + 1] == "\\":
                j = src.find("'", i + 3)
                j = n if j < 0 else j
                blank(i + 1, j)
                i = j + 1
            elif i + 2 < n and src[i + 2] == "'":
                blank(i + 1, i + 2)
                i += 3
            else:
                i += 1
        else:
            i += 1
    return "".join(out)


def _ident_char(c: str) -> bool:
    return c.isalnum() or c == "_"


def matching_brace(text: str, open_at: int) -> int:
    """Index just past the `}` matching the `{` at `open_at` (text already blanked)."""
    depth = 0
    for k in range(open_at, len(text)):
        if text[k] == "{":
            depth += 1
        elif text[k] == "}":
            depth -= 1
            if depth == 0:
                return k + 1
    return len(text)


CFG_TEST = re.compile(r"#\s*\[\s*cfg\s*\(\s*test\s*\)\s*\]")
ATTR = re.compile(r"\s*#\s*\[[^\]]*\]")
VIS = r"(?:pub(?:\s*\([^)]*\))?\s+)?"


def blank_cfg_test(text: str) -> tuple[str, list[str]]:
    """Blanks every item carrying `#[cfg(test)]` (inline modules, uses, functions...).
    Returns the text and the names of `#[cfg(test)] mod x;` file modules."""
    out = list(text)
    test_mods: list[str] = []
    for m in CFG_TEST.finditer(text):
        k = m.end()
        while (a := ATTR.match(text, k)) is not None:
            k = a.end()
        fm = re.compile(rf"\s*{VIS}mod\s+({IDENT})\s*;").match(text, k)
        if fm:
            test_mods.append(fm.group(1))
            continue
        # the item ends at the first `;` at depth 0 or at the end of its first `{...}`
        j = k
        while j < len(text) and text[j] not in "{;":
            j += 1
        end = matching_brace(text, j) if j < len(text) and text[j] == "{" else j + 1
        for p in range(m.start(), min(end, len(text))):
            if out[p] != "\n":
                out[p] = " "
    return "".join(out), test_mods


# ------------------------------------------------------------------ use declarations


def split_top(s: str, sep: str = ",") -> list[str]:
    parts, depth, cur = [], 0, []
    for ch in s:
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        if ch == sep and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return [p.strip() for p in parts if p.strip()]


def expand_use_tree(tree: str, prefix: list[str]) -> list[list[str]]:
    """`a::{b, c::{d, self}, e as f, *}` -> [[a,b], [a,c,d], [a,c], [a,e], [a]]."""
    tree = re.sub(r"\s+", " ", tree).strip()
    tree = re.sub(r"\s+as\s+" + IDENT + r"$", "", tree)
    if tree.startswith("{") and tree.endswith("}"):
        result: list[list[str]] = []
        for part in split_top(tree[1:-1]):
            result += expand_use_tree(part, prefix)
        return result
    brace = tree.find("{")
    if brace >= 0:
        head = [s.strip() for s in tree[:brace].split("::") if s.strip()]
        return expand_use_tree(tree[brace:], prefix + head)
    segs = [s.strip() for s in tree.split("::") if s.strip()]
    if segs and segs[-1] == "*":
        segs = segs[:-1]
    if segs and segs[-1] == "self":
        segs = segs[:-1]
    return [prefix + segs]


USE_DECL = re.compile(r"(?<![\w:$])use\s+(?!<)")


def use_declarations(text: str) -> list[tuple[int, int, str]]:
    """(start, end, tree) of every `use ...;` (end just past the `;`)."""
    found = []
    for m in USE_DECL.finditer(text):
        j, depth = m.end(), 0
        while j < len(text):
            if text[j] == "{":
                depth += 1
            elif text[j] == "}":
                depth -= 1
            elif text[j] == ";" and depth == 0:
                break
            j += 1
        found.append((m.start(), j + 1, text[m.end() : j]))
    return found


# ------------------------------------------------------------------------ the graph


@dataclass
class SourceFile:
    path: Path
    module: tuple[str, ...]
    text: str = ""
    inline_mods: list[tuple[int, int, str]] = field(default_factory=list)
    refs: list[tuple[int, tuple[str, ...], str]] = field(default_factory=list)


def module_of(src_dir: Path, path: Path) -> tuple[str, ...]:
    rel = path.relative_to(src_dir).with_suffix("")
    parts = list(rel.parts)
    if parts == ["lib"] or parts == ["main"]:
        return ()
    if parts[-1] == "mod":
        parts = parts[:-1]
    return tuple(parts)


INLINE_MOD = re.compile(rf"(?<![\w:]){VIS}mod\s+({IDENT})\s*\{{")
CODE_PATH = re.compile(rf"(?<![\w:$#])({IDENT}(?:\s*::\s*{IDENT})+)")


class Crate:
    def __init__(self, src_dir: Path) -> None:
        self.src_dir = src_dir
        self.files: dict[tuple[str, ...], SourceFile] = {}
        self.modules: dict[tuple[str, ...], tuple[str, ...]] = {}  # module -> file module
        test_only: set[tuple[str, ...]] = set()
        for path in sorted(src_dir.rglob("*.rs")):
            if "bin" in path.relative_to(src_dir).parts[:-1]:
                continue  # binaries are crates of their own
            f = SourceFile(path, module_of(src_dir, path))
            raw = blank_comments_and_strings(path.read_text(encoding="utf-8"))
            f.text, test_mods = blank_cfg_test(raw)
            test_only.update(f.module + (name,) for name in test_mods)
            for m in INLINE_MOD.finditer(f.text):
                f.inline_mods.append((m.start(), matching_brace(f.text, m.end() - 1), m.group(1)))
            self.files[f.module] = f
        for mod in test_only:
            self.files.pop(mod, None)
        for mod, f in self.files.items():
            self.modules[mod] = mod
            for start, _, _ in f.inline_mods:
                self.modules[self.scope(f, start + 1)] = mod
        for f in self.files.values():
            self.collect_refs(f)

    def scope(self, f: SourceFile, pos: int) -> tuple[str, ...]:
        """The module path at offset `pos` of `f` (its inline modules included)."""
        names = [name for start, end, name in sorted(f.inline_mods) if start < pos < end]
        return f.module + tuple(names)

    def resolve(self, segs: list[str], here: tuple[str, ...]) -> tuple[str, ...] | None:
        """The file module a path points into, or None (extern crate, local name...)."""
        if not segs:
            return None
        if segs[0] == "crate":
            absolute = list(segs[1:])
        elif segs[0] in ("super", "self"):
            base, k = list(here), 0
            while k < len(segs) and segs[k] in ("super", "self"):
                if segs[k] == "super":
                    if not base:
                        return None
                    base.pop()
                k += 1
            absolute = base + list(segs[k:])
        elif here + (segs[0],) in self.modules:
            absolute = list(here) + list(segs)  # a child module, named relatively
        else:
            return None
        for k in range(len(absolute), -1, -1):
            target = self.modules.get(tuple(absolute[:k]))
            if target is not None:
                return target
        return None

    def collect_refs(self, f: SourceFile) -> None:
        text = list(f.text)
        for start, end, tree in use_declarations(f.text):
            here = self.scope(f, start)
            line = f.text.count("\n", 0, start) + 1
            for segs in expand_use_tree(tree, []):
                target = self.resolve(segs, here)
                if target is not None:
                    f.refs.append((line, target, "use " + "::".join(segs)))
            for p in range(start, end):
                if text[p] != "\n":
                    text[p] = " "
        code = "".join(text)
        for m in CODE_PATH.finditer(code):
            segs = re.sub(r"\s+", "", m.group(1)).split("::")
            target = self.resolve(segs, self.scope(f, m.start()))
            if target is not None:
                line = code.count("\n", 0, m.start()) + 1
                f.refs.append((line, target, "::".join(segs)))

    def edges(self) -> dict[tuple[str, ...], dict[tuple[str, ...], tuple[int, str]]]:
        graph: dict[tuple[str, ...], dict[tuple[str, ...], tuple[int, str]]] = {}
        for mod, f in self.files.items():
            out = graph.setdefault(mod, {})
            for line, target, what in f.refs:
                if target != mod and target not in out:
                    out[target] = (line, what)
        return graph

    def rel(self, mod: tuple[str, ...], root: Path) -> str:
        try:
            return str(self.files[mod].path.relative_to(root))
        except ValueError:
            return str(self.files[mod].path)


def cycles(
    graph: dict[tuple[str, ...], dict[tuple[str, ...], tuple[int, str]]],
) -> list[tuple[list[tuple[str, ...]], list[tuple[str, ...]]]]:
    """Per strongly connected component of more than one file (Tarjan, iterative): one
    shortest cycle through its first file, as [a, b, ..., a], and all its files."""
    index: dict[tuple[str, ...], int] = {}
    low: dict[tuple[str, ...], int] = {}
    on_stack: set[tuple[str, ...]] = set()
    stack: list[tuple[str, ...]] = []
    comps: list[list[tuple[str, ...]]] = []
    counter = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.get(root, {}))))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            nxt = next(it, None)
            if nxt is not None:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph.get(nxt, {})))))
                elif nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == node:
                        break
                if len(comp) > 1:
                    comps.append(comp)
    found = []
    for comp in comps:
        members = set(comp)
        start = min(comp)
        # shortest path back to `start` inside the component (BFS)
        prev: dict[tuple[str, ...], tuple[str, ...]] = {}
        frontier, seen, end = [start], {start}, None
        while frontier and end is None:
            nxt_frontier = []
            for u in frontier:
                for v in sorted(graph.get(u, {})):
                    if v == start:
                        end = u
                        break
                    if v in members and v not in seen:
                        seen.add(v)
                        prev[v] = u
                        nxt_frontier.append(v)
                if end is not None:
                    break
            frontier = nxt_frontier
        path = [start]
        node = end
        back = []
        while node is not None and node != start:
            back.append(node)
            node = prev.get(node)
        path += list(reversed(back)) + [start]
        found.append((path, sorted(comp)))
    return found


# ------------------------------------------------------------------------- checks


def check_cycles(
    root: Path, allow: dict[tuple[str, str], str] | None = None
) -> tuple[list[str], list[str]]:
    """Cycle problems, and notes on the allow-listed edges (`allow`) left out."""
    problems, notes = [], []
    allow = allow or {}
    used = set()
    for src_dir in sorted(root.glob("crates/*/src")):
        crate = Crate(src_dir)
        graph = crate.edges()
        for a, outs in graph.items():
            for b in list(outs):
                key = (crate.rel(a, root), crate.rel(b, root))
                if key in allow:
                    used.add(key)
                    line, what = outs.pop(b)
                    notes.append(
                        f"note: {key[0]}:{line}  {what}  ->  {key[1]} left out of the cycle"
                        f" check (allow-listed, {allow[key]})"
                    )
        for cyc, comp in cycles(graph):
            lines = [f"import cycle in {src_dir.parent.name}:"]
            for a, b in zip(cyc, cyc[1:]):
                line, what = graph[a][b]
                lines.append(f"    {crate.rel(a, root)}:{line}  {what}  ->  {crate.rel(b, root)}")
            others = [crate.rel(m, root) for m in comp if m not in cyc]
            if others:
                lines.append(f"    (the same circle also takes in: {', '.join(others)})")
            problems.append("\n".join(lines))
    for key in sorted(set(allow) - used):
        notes.append(f"note: allow-listed edge {key[0]} -> {key[1]} is gone: remove the entry")
    return problems, notes


def has_length_mark(path: Path) -> bool:
    with path.open(encoding="utf-8") as fh:
        for k, line in enumerate(fh):
            if k >= LENGTH_MARK_WINDOW:
                break
            if line.startswith(LENGTH_MARK) and line[len(LENGTH_MARK):].strip():
                return True
    return False


def check_lengths(root: Path, allow: dict[str, str]) -> tuple[list[str], list[str]]:
    problems, notes = [], []
    seen_allowed = set()
    for path in sorted((root / "crates").rglob("*.rs")):
        if "target" in path.relative_to(root).parts:
            continue
        n = len(path.read_text(encoding="utf-8").splitlines())
        rel = path.relative_to(root).as_posix()
        if n <= MAX_LINES or has_length_mark(path):
            continue
        if rel in allow:
            seen_allowed.add(rel)
            notes.append(f"note: {rel}: {n} lines (allow-listed: being split, {allow[rel]})")
        else:
            problems.append(
                f"{rel}: {n} lines > {MAX_LINES}; split it, or give the reason on a line"
                f" starting with '{LENGTH_MARK}' within its first {LENGTH_MARK_WINDOW} lines"
            )
    for rel in sorted(set(allow) - seen_allowed):
        notes.append(f"note: allow-list entry {rel} is stale (file gone, short or marked): remove it")
    return problems, notes


# ---------------------------------------------------------------------- self-test


def self_test() -> None:
    """The checker on a temporary workspace: a parent mod.rs re-exporting a child is
    fine, a child importing an item of its parent's mod.rs (while the parent uses the
    child) is a cycle, and so is a cycle of two sibling files through `super::`; an
    overlong file fails unless marked or allow-listed. Raises AssertionError."""

    def run(files: dict[str, str]) -> list[str]:
        with tempfile.TemporaryDirectory() as tmp:
            for rel, body in files.items():
                p = Path(tmp) / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_text(body, encoding="utf-8")
            return check_cycles(Path(tmp))[0]

    lib = "pub mod m;\n"
    ok = {
        "crates/c/src/lib.rs": lib,
        "crates/c/src/m/mod.rs": "pub mod a;\npub mod b;\npub use a::T;\npub use b::X;\n",
        "crates/c/src/m/a.rs": "//! uses crate::m::X in a doc comment only\npub trait T {}\n",
        "crates/c/src/m/b.rs": 'use crate::m::a::T;\nconst S: &str = "crate::m::X";\n'
        "pub struct X;\nimpl T for X {}\n#[cfg(test)]\nmod tests {\n    use crate::m::X;\n}\n",
    }
    assert run(ok) == [], run(ok)
    bad = dict(ok)
    bad["crates/c/src/m/mod.rs"] = "pub mod a;\npub mod b;\npub use b::X;\npub trait T {}\n"
    bad["crates/c/src/m/b.rs"] = "use crate::m::T;\npub struct X;\nimpl T for X {}\n"
    out = run(bad)
    assert len(out) == 1 and "m/mod.rs" in out[0] and "m/b.rs" in out[0], out
    # the same cycle spelt with a re-export: the child imports T through its parent
    reexp = dict(ok)
    reexp["crates/c/src/m/b.rs"] = "use super::{T};\npub struct X;\nimpl T for X {}\n"
    out = run(reexp)
    assert len(out) == 1 and "use super::T" in out[0], out
    # siblings in a circle, one of them through a code path rather than a use
    sib = dict(ok)
    sib["crates/c/src/m/a.rs"] = "pub trait T {}\npub fn f() -> super::b::X { super::b::X }\n"
    out = run(sib)
    assert len(out) == 1 and "m/a.rs" in out[0] and "m/b.rs" in out[0], out
    # lengths: over the limit fails, unless marked with a reason or allow-listed
    with tempfile.TemporaryDirectory() as tmp:
        long_file = Path(tmp) / "crates/c/src/long.rs"
        long_file.parent.mkdir(parents=True)
        body = "\n" * MAX_LINES + "fn f() {}\n"
        long_file.write_text(body, encoding="utf-8")
        assert len(check_lengths(Path(tmp), {})[0]) == 1
        assert check_lengths(Path(tmp), {"crates/c/src/long.rs": "x"})[0] == []
        long_file.write_text("//! A.\n//! Length: one table\n" + body, encoding="utf-8")
        assert check_lengths(Path(tmp), {}) == ([], [])


# --------------------------------------------------------------------------- main


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--allow-list", action="store_true", help="suppress ALLOW_LONG files")
    parser.add_argument("--self-test", action="store_true", help="only test the checker")
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    args = parser.parse_args()
    self_test()
    if args.self_test:
        print("check_layout self-test: ok")
        return 0
    root = args.root.resolve()
    problems, notes = check_cycles(root, ALLOW_EDGES if args.allow_list else {})
    length_problems, length_notes = check_lengths(root, ALLOW_LONG if args.allow_list else {})
    problems += length_problems
    notes += length_notes
    for note in notes:
        print(note)
    for p in problems:
        print(f"error: {p}", file=sys.stderr)
    if problems:
        print(f"check_layout: {len(problems)} problem(s)", file=sys.stderr)
        return 1
    print("check_layout: no import cycle between files; no unexplained file over"
          f" {MAX_LINES} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
