"""The paper's claim that Table 2 approximates the harmonic potential, tested.

    .venv/bin/python benchmarks/fit_paper_claim.py [--scenes 24] [--eval 40] [--out docs/img]

1. Fit the rule base to the harmonic controller (the teacher) on static scenes: the paper's
   Cases 1a and 1b plus ``--scenes`` seeded random static scenes (seeds 1..), free and tied
   (antisymmetric), with and without 2 DAgger rounds.
2. Compare each fitted table with Table 2: sign agreement per visited cell, correlation.
3. Run the fitted controllers and Table 2 on evaluation scenes they were not fitted on:
   ``--eval`` random static scenes and ``--eval`` random moving-obstacle scenes (seeds
   5000..), and the paper's three cases; report success, collision rates, time to goal.

Writes ``fit_vs_table2.png`` (the tied DAgger fit against Table 2) and ``fit_claim.json``
to ``--out`` and prints the tables used in docs/fitting.md.
"""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

import numpy as np

import pyfuzzy as pf
from pyfuzzy.fit import fit_rule_base
from scene_sets import evaluate, out_dir, random_scenes


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", type=int, default=24)
    ap.add_argument("--eval", type=int, default=40)
    ap.add_argument("--out", default="docs/img")
    a = ap.parse_args()
    out = out_dir(a.out)
    train = [pf.paper_scenario("1a"), pf.paper_scenario("1b")] + random_scenes(1, a.scenes, 0.0)
    fits: dict[str, Any] = {}
    timing = {}
    for name, kw in {
        "free": {},
        "tied": {"antisymmetric": True},
        "tied_dagger2": {"antisymmetric": True, "dagger": 2},
    }.items():
        t0 = time.perf_counter()
        fits[name] = fit_rule_base("harmonic", train, **kw)
        timing[name] = time.perf_counter() - t0
    report: dict[str, Any] = {"train_scenes": len(train), "fits": {}, "timing_s": timing}
    for name, f in fits.items():
        cmp = f.compare()
        report["fits"][name] = {
            "consequents": np.round(f.consequents, 4).tolist(),
            "visited": [int(v.sum()) for v in f.visited],
            "unvisited": f.unvisited,
            "rms_Nm": f.rms.tolist(),
            "samples": f.rounds[-1]["samples"],
            "sign_agreement": [c["sign_agreement"] for c in cmp],
            "correlation": [c["correlation"] for c in cmp],
            "sign_cells": [c["sign_cells"].tolist() for c in cmp],
            "config": f.config,
        }
        print(f"{name}: samples {f.rounds[-1]['samples']}, visited {[int(v.sum()) for v in f.visited]}, "
              f"rms {np.round(f.rms, 2)} N m, sign agreement {[round(c['sign_agreement'], 2) for c in cmp]}, "
              f"correlation {[round(c['correlation'], 2) for c in cmp]}  ({timing[name]:.1f} s)")
        for j in range(2):
            print(f"  joint {j + 1} consequents:\n{np.array2string(f.consequents[j], precision=3, suppress_small=True)}")
    fits["tied_dagger2"].plot(out / "fit_vs_table2.png", title="Rule base fitted to the harmonic controller (tied, 2 DAgger rounds) vs Table 2")
    static = random_scenes(5000, a.eval, 0.0)
    moving = random_scenes(5000, a.eval, 1.0)
    paper = [pf.paper_scenario(c) for c in ("1a", "1b", "2")]
    table2 = {"kind": "fuzzy"}
    rows = {}
    for label, scenes in (("static", static), ("moving", moving), ("paper", paper)):
        rows[label] = {
            "Table 2": evaluate(table2, scenes, skip_unbuildable=True),
            "harmonic": evaluate({"kind": "harmonic"}, scenes, skip_unbuildable=True),
        }
        for name, f in fits.items():
            rows[label][f"fit {name}"] = evaluate(f.config, scenes, skip_unbuildable=True)
    report["evaluation"] = rows
    print("\nevaluation (success rate / collision rate / mean time s / median time to goal s):")
    for label, r in rows.items():
        for ctrl, s in r.items():
            print(f"  {label:6s} {ctrl:18s} {s['success_rate']:.2f} / {s['collision_rate']:.2f} / "
                  f"{s['mean_time']:.1f} / {s['median_time_to_goal']}  ({s['runs']} runs, {s['skipped']} not buildable)")
    (out / "fit_claim.json").write_text(json.dumps(report, indent=1, default=str))
    print(f"wrote {out / 'fit_vs_table2.png'} and {out / 'fit_claim.json'}")


if __name__ == "__main__":
    main()
