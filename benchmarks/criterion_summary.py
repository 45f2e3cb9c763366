"""Collect the criterion medians of the Rust crates into BENCHMARKS.md.

Reads target/criterion/**/new/{benchmark,estimates}.json (written by `cargo bench`), prints
a markdown table and replaces the section between `<!-- criterion:start -->` and
`<!-- criterion:end -->` of BENCHMARKS.md. Goals are the issues' targets; a goal is judged
on the median of this run. Usage: python benchmarks/criterion_summary.py [--no-write]
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CRITERION = ROOT / "target" / "criterion"
BENCHMARKS = ROOT / "BENCHMARKS.md"
START, END = "<!-- criterion:start -->", "<!-- criterion:end -->"

# full_id -> goal in ns (median must be <= goal)
GOALS = {
    "paper_fis/fast/f64": 5.0,
    "paper_fis/full/f64": 40.0,
    "forward_dynamics_paper": 40.0,
    "rk4_step_paper": 200.0,
    "sense_joint_distances_2links_4obstacles": 150.0,
    "control_tick/fuzzy": 200.0,
    "simulate_case2_20s_1khz_rk4/record": 10e6,
    "engine_4x3/exported_f64": 50.0,
}


def fmt_ns(ns: float) -> str:
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def collect() -> list[tuple[str, float, float, float]]:
    """The newest result per benchmark id (a renamed bench leaves its old directory)."""
    newest: dict[str, tuple[float, tuple[str, float, float, float]]] = {}
    for bench in CRITERION.glob("**/new/benchmark.json"):
        est = bench.with_name("estimates.json")
        if not est.exists():
            continue
        full_id = json.loads(bench.read_text())["full_id"]
        med = json.loads(est.read_text())["median"]
        row = (
            full_id,
            med["point_estimate"],
            med["confidence_interval"]["lower_bound"],
            med["confidence_interval"]["upper_bound"],
        )
        mtime = est.stat().st_mtime
        if full_id not in newest or mtime > newest[full_id][0]:
            newest[full_id] = (mtime, row)
    return [row for _, row in sorted(newest.values(), key=lambda v: v[1][0])]


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def table(rows) -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    out = [
        f"Measured by `make bench` (`cargo bench -p fuzzy_core -p arm_dyn`) on "
        f"{_dt.datetime.now(_dt.timezone.utc):%Y-%m-%d %H:%M} UTC; {cpu_model()}, "
        f"{os.cpu_count()} cores, load average {load:.2f} when collected. Median of "
        "criterion's samples with its 95 % confidence interval. Timings on this shared "
        "2-core machine move by up to 2x with load: compare ratios within one run.",
        "",
        "| benchmark | median | 95 % CI | goal | status |",
        "|---|---:|---:|---:|---|",
    ]
    for full_id, med, lo, hi in rows:
        goal = GOALS.get(full_id)
        status = "" if goal is None else ("met" if med <= goal else "**missed**")
        out.append(
            f"| {full_id} | {fmt_ns(med)} | {fmt_ns(lo)} - {fmt_ns(hi)} | "
            f"{'' if goal is None else '<= ' + fmt_ns(goal)} | {status} |"
        )
    missing = sorted(set(GOALS) - {r[0] for r in rows})
    if missing:
        out.append("")
        out.append("Goals without a measurement in this run: " + ", ".join(missing))
    return "\n".join(out)


def main() -> int:
    rows = collect()
    if not rows:
        print("no criterion results under target/criterion: run `cargo bench` first", file=sys.stderr)
        return 1
    text = table(rows)
    print(text)
    if "--no-write" in sys.argv:
        return 0
    doc = BENCHMARKS.read_text() if BENCHMARKS.exists() else "# Benchmarks\n"
    section = f"{START}\n{text}\n{END}"
    if START in doc and END in doc:
        head, rest = doc.split(START, 1)
        _, tail = rest.split(END, 1)
        doc = head + section + tail
    else:
        doc = doc.replace("# Benchmarks\n", f"# Benchmarks\n\n## Rust (criterion)\n\n{section}\n", 1)
    BENCHMARKS.write_text(doc)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
