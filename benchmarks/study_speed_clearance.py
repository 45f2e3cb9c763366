"""A small parameter study done only with pyfuzzy's public API (issue 13's closing note):
the speed of the moving obstacle of the paper's Case 2 against the minimum link clearance,
for three controllers (the fuzzy law with the paper's gains, PD plus gravity, Khatib's
potential field with their default gains), as a DataFrame and a PNG (+ SVG).

    .venv/bin/python benchmarks/study_speed_clearance.py            # writes docs/img/speed_clearance.{png,svg,csv}
    .venv/bin/python benchmarks/study_speed_clearance.py --speeds 0.1 0.5 --out /tmp/study

Case 2's third obstacle (``obstacles[2]``, radius 0.12 m) starts at (-0.5, -2.6) and moves
up; its speed is the study's axis (``obstacles[2].motion.velocity = (0, v)``), the
controller the other. A contact shows as a clearance of 0 (``max_penetration`` is its
depth); the stop reason says how a run ended (``self_collision``: the two links touched).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

import pyfuzzy as pf

ROOT = Path(__file__).resolve().parent.parent
SPEEDS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0)  # m/s; the paper's Case 2 is 0.3
#: The baselines with their default gains (the fuzzy law keeps Case 2's own table).
BASELINES = {"PD + gravity": {"kind": "pd_gravity"}, "Khatib": {"kind": "khatib"}}
COLUMNS = ["controller", "obstacles[2].motion.velocity", "min_clearance", "max_penetration",
           "success", "stop_reason", "time_to_goal"]


def study(speeds: tuple[float, ...], duration: float | None = None) -> pf.Study:
    """The scenes: Case 2 without recording, one per (controller, speed)."""
    base = pf.paper_scenario("2").replace({"sim.record": False})
    if duration is not None:
        base = base.replace({"sim.duration": duration})
    controllers = {"fuzzy": base.to_dict()["controller"], **BASELINES}
    return pf.grid(base, {
        "controller": controllers,
        "obstacles[2].motion.velocity": {v: (0.0, v) for v in speeds},
    })


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--speeds", type=float, nargs="+", default=list(SPEEDS), help="obstacle speeds (m/s)")
    p.add_argument("--duration", type=float, default=None, help="run length (s; default Case 2's 40 s)")
    p.add_argument("--out", type=Path, default=ROOT / "docs" / "img", help="folder of the figure and table")
    a = p.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    scenes = study(tuple(a.speeds), a.duration)
    df = pf.to_dataframe(pf.simulate_batch(scenes, progress=False))
    table = df[COLUMNS].rename(columns={"obstacles[2].motion.velocity": "speed"})
    table.to_csv(a.out / "speed_clearance.csv", index=False)
    fig_path = a.out / "speed_clearance.png"
    pf.plot_metric(df, x="obstacles[2].motion.velocity", y="min_clearance", path=fig_path,
                   xlabel="obstacle speed (m/s)",
                   title="Case 2: obstacle speed against minimum link clearance")
    with pd.option_context("display.width", 120, "display.max_rows", 200):
        print(table.to_string(index=False))
    print(f"wrote {fig_path}, {fig_path.with_suffix('.svg')} and {a.out / 'speed_clearance.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
