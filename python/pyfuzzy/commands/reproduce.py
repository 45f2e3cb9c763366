"""``pyfuzzy reproduce``: the paper's Cases 1a, 1b and 2 (figures 11-14 layout)."""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

from .. import _native
from ..progress import Progress
from ..report import format_value, metrics_table
from ..scenario import PAPER_CASES, paper_scenario, with_changes
from .common import add_parser, check_output_dir, figure_formats, json_safe, need_plots

WRITES = """\
  OUT/caseC_timeseries.EXT  joint angles, tracking errors, link clearances, tip distance
                            (C = 1a, 1b, 2; EXT per --formats: .png at 300 dpi, .pdf, .svg)
  OUT/caseC_workspace.EXT   the workspace: arm snapshots as capsules, obstacle tracks
  OUT/caseC.gif             an animation stating its playback speed (not with --no-gif)
  OUT/metrics.json          every run's metrics (plus PD plus gravity in Case 2)
  stdout                    per case a line with its rate, then the metrics table and notes
  stderr                    a progress bar when stderr is a terminal (--no-progress: none)
"""


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    r = add_parser(sub, "reproduce", "reproduce the paper's Cases 1a, 1b and 2 (figures 11-14)", WRITES)
    r.add_argument("--out", default="out", help="output directory OUT (default: ./out)")
    r.add_argument("--frames", type=int, default=80, help="GIF frames per case (default 80)")
    r.add_argument("--quick", action="store_true", help="few GIF frames (fast, for tests)")
    r.add_argument("--no-gif", action="store_true", help="skip the GIF animations")
    r.add_argument("--formats", default="png,pdf",
                   help="figure formats, comma-separated: png (300 dpi), pdf, svg (default png,pdf)")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    need_plots()
    from .. import plots

    out = check_output_dir(args.out, "--out")
    formats = figure_formats(args.formats)
    frames = 12 if args.quick else args.frames
    rows = []
    summary: dict[str, Any] = {}
    # One unit per case (simulate, then figures and GIF) and one for the baseline run.
    with Progress(False if args.no_progress else None, len(PAPER_CASES) + 1,
                  desc="reproduce", unit="case") as bar:
        for case in PAPER_CASES:
            scn = paper_scenario(case)
            t0 = time.perf_counter()
            res = _native.simulate(scn)
            dt = time.perf_counter() - t0
            stem = f"case{case}"
            for ext in formats:
                plots.plot_time_series(res, out / f"{stem}_timeseries{ext}", title=f"Case {case}: {scn.name}")
                plots.plot_workspace(res, out / f"{stem}_workspace{ext}", title=f"Case {case}: workspace")
            if not args.no_gif:
                plots.animate(res, out / f"{stem}.gif", frames=frames)
            total = time.perf_counter() - t0
            rows.append((f"{case} ({res.controller})", res.metrics))
            summary[case] = {"scenario": scn.name, "seconds": dt, "metrics": res.metrics}
            ticks = res.metrics["ticks"]
            bar.write(f"case {case}: {scn.name}: {res.metrics['stop_reason']}; simulated in "
                      f"{dt * 1e3:.1f} ms ({ticks / dt / 1e6:.2f} M ticks/s), figures in "
                      f"{total - dt:.1f} s -> {out / stem}_*")
            bar.advance()
        # The classical baseline in the moving-obstacle case (docs/design.md section 5).
        pd = with_changes(paper_scenario("2"), replace=True, controller={"kind": "pd_gravity"})
        res = _native.simulate(pd)
        rows.append(("2 (pd_gravity)", res.metrics))
        summary["2_pd_gravity"] = {"scenario": pd.name, "metrics": res.metrics}
        bar.advance()
        elapsed = bar.elapsed
    print(f"reproduced {len(PAPER_CASES)} cases in {elapsed:.1f} s "
          f"({len(PAPER_CASES) / elapsed:.2f} cases/s)")
    print()
    print(metrics_table(rows))
    print()
    for line in _notes(summary):
        print(line)
    (out / "metrics.json").write_text(json.dumps(json_safe(summary), indent=2))
    return 0


def _notes(summary: dict[str, Any]) -> list[str]:
    """What the table shows about the paper's claims (docs/design.md section 5)."""
    m1a, m1b, m2 = (summary[c]["metrics"] for c in ("1a", "1b", "2"))
    pd = summary["2_pd_gravity"]["metrics"]
    f = format_value
    notes = [
        f"- Case 1a takes the long way round: joint path {f(m1a['joint_path_length'])} rad "
        f"against {f(m1b['joint_path_length'])} rad in Case 1b.",
    ]
    if m1a["tip_speed_near"] is not None and m1a["tip_speed_far"] is not None:
        slower = m1a["tip_speed_near"] < m1a["tip_speed_far"]
        notes.append(
            f"- Case 1a: the tip moves {'more slowly' if slower else 'faster'} near the obstacles "
            f"({f(m1a['tip_speed_near'])} m/s) than far from them ({f(m1a['tip_speed_far'])} m/s)"
            + (": the paper's 'the robot reduces its velocity'." if slower else ".")
        )
    if m2["approach_rate_near"] is not None:
        notes.append(
            f"- Case 2: progress toward the goal near the moving obstacle is "
            f"{f(m2['approach_rate_near'])} rad/s (far: {f(m2['approach_rate_far'])} rad/s); the tip "
            f"moves at {f(m2['tip_speed_near'])} m/s near it against {f(m2['tip_speed_far'])} m/s far "
            "from it: near a moving obstacle the arm has to get out of its way, so the paper's "
            "'reduces its velocity' holds for static obstacles only."
        )
    notes.append(
        f"- PD plus gravity in Case 2: {pd['stop_reason']}"
        + (" (it ignores obstacles)." if pd["collided"] else ".")
    )
    return notes
