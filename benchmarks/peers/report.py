"""Markdown for the Peers section of BENCHMARKS.md, written between the markers
``<!-- peers:start -->`` and ``<!-- peers:end -->`` (the rest of the file is left as is)."""

import os

START = "<!-- peers:start -->"
END = "<!-- peers:end -->"


def fmt_time(s):
    if s != s:  # NaN
        return "n/a"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if s >= scale or unit == "ns":
            v = s / scale
            return f"{v:.3g} {unit}" if v < 1000 else f"{v:.0f} {unit}"
    return f"{s:.3g} s"


def fmt_ratio(r):
    if r != r:
        return "n/a"
    if r >= 100:
        return f"{r:,.0f}x"
    if r >= 10:
        return f"{r:.1f}x"
    return f"{r:.2f}x"


def fmt_diff(x):
    return "n/a" if x is None else f"{x:.2e}"


def timing_table(groups):
    """groups: list of (title, unit, cases, reference_impl)."""
    lines = [
        "| benchmark | implementation | median | min | max | ratio to pyfuzzy | notes |",
        "|---|---|---:|---:|---:|---:|---|",
    ]
    for title, unit, cases, ref in groups:
        ref_case = next((c for c in cases if c.impl == ref), None)
        for c in cases:
            ratio = c.median / ref_case.median if ref_case and ref_case.samples else float("nan")
            lines.append(
                f"| {title} ({unit}) | {c.impl} | {fmt_time(c.median)} | {fmt_time(c.min)} | "
                f"{fmt_time(c.max)} | {fmt_ratio(ratio)} | "
                f"{c.note}{'; ' if c.note else ''}{c.timed} |"
            )
    return "\n".join(lines)


def write_section(path, body):
    """Replaces the text between the markers (creating the file / section if absent)."""
    block = f"{START}\n{body.rstrip()}\n{END}"
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            text = f.read()
    else:
        text = "# Benchmarks\n"
    if START in text and END in text and text.index(START) < text.index(END):
        head, rest = text.split(START, 1)
        _, tail = rest.split(END, 1)
        text = head + block + tail
    else:
        if "## Peers" not in text:
            text = text.rstrip() + "\n\n## Peers\n"
        head, tail = text.split("## Peers", 1)
        # Put the block right after the "## Peers" heading line.
        nl = tail.find("\n")
        heading_rest, after = (tail, "") if nl < 0 else (tail[:nl], tail[nl + 1:])
        text = head + "## Peers" + heading_rest + "\n\n" + block + "\n" + after
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.rstrip() + "\n")
