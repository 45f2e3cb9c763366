"""Tuning the fuzzy controller's gains for moving obstacles, then checking on unseen scenes.

    .venv/bin/python benchmarks/tune_moving.py [--train 16] [--eval 40] [--budget 96] [--out docs/img]

Tunes K, Df, d_a and kd (per joint where they are per joint) with pf.tune (CMA-ES, seed 0,
population 8, the default objective: collisions, then success, then time) on ``--train``
random moving-obstacle scenes (seeds 2000..), starting from the paper's gains; then runs the
paper's gains and the tuned ones on ``--eval`` other moving-obstacle scenes (seeds 5000..)
and on the paper's Case 2. Writes tune_convergence.png, tune_pareto.png, tune_pareto.csv
and tune_moving.json to ``--out``; prints the before/after table and the wall time.
"""

from __future__ import annotations

import argparse
import json
import time

import pyfuzzy as pf
from pyfuzzy.tune import tune
from scene_sets import evaluate, out_dir, random_scenes, train_summary, write_tune_outputs

SPACE = {
    "controller.K": [(5.0, 40.0), (20.0, 140.0)],
    "controller.Df": [(0.1, 0.6), (0.25, 0.9)],
    "controller.d_a": (0.02, 0.4),
    "controller.kd": [(3.0, 20.0), (5.0, 40.0)],
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--train", type=int, default=16)
    ap.add_argument("--eval", type=int, default=40)
    ap.add_argument("--budget", type=int, default=96)
    ap.add_argument("--out", default="docs/img")
    a = ap.parse_args()
    out = out_dir(a.out)
    train = random_scenes(2000, a.train, 1.0)
    t0 = time.perf_counter()
    r = tune(SPACE, train, budget=a.budget, seed=0, popsize=8, base={"kind": "fuzzy"}, progress=True)
    wall = time.perf_counter() - t0
    write_tune_outputs(r, out, "tune")
    evals = random_scenes(5000, a.eval, 1.0)
    paper = {"kind": "fuzzy"}
    res = {
        "tune_wall_s": wall,
        "candidates": len(r.rows),
        "best": r.best,
        "train": train_summary(r, "paper"),
        "eval_moving": {"paper": evaluate(paper, evals), "tuned": evaluate(r.best, evals)},
        "case2": {"paper": evaluate(paper, [pf.paper_scenario("2")]), "tuned": evaluate(r.best, [pf.paper_scenario("2")])},
        "stopped": r.stopped,
    }
    (out / "tune_moving.json").write_text(json.dumps(res, indent=1, default=str))
    print(f"tuned in {wall:.0f} s ({len(r.rows)} candidates x {a.train} scenes); best {json.dumps(r.best)}")
    for split in ("train", "eval_moving", "case2"):
        for who in ("paper", "tuned"):
            s = res[split][who]
            print(f"  {split:11s} {who:6s} success {s['success_rate']:.2f}  collisions {s['collision_rate']:.2f}  mean time {s['mean_time']:.1f} s")


if __name__ == "__main__":
    main()
