"""Success % / collision % per family, speed band and controller, from suite runs.

    .venv/bin/python benchmarks/suite_bands.py suite_out/runs.csv [ablation_out/runs.csv ...]

Reads the ``runs.csv`` of one or more ``pyfuzzy suite`` outputs (the same scenes: same
seed, count and speed range) and prints the Markdown table of SUITE.md's goals section:
one row per family and band (``<= 0.4 m/s`` and ``> 0.4 m/s`` for the moving families, by
the scene's fastest obstacle; ``static`` for the others), one column per controller, each
cell ``success % / collision %`` (self-collisions count as collisions). A controller run in
two of the files counts once.
"""

from __future__ import annotations

import csv
import sys
from collections import defaultdict

SPLIT = 0.4


def main(paths: list[str]) -> None:
    cells: dict[tuple[str, str], dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    controllers: list[str] = []
    families: list[str] = []
    seen: set[tuple[str, str, str]] = set()
    for path in paths:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                fam, ctl, speed = row["family"], row["controller"], float(row["speed"])
                if (fam, row["index"], ctl) in seen:  # a controller in two files: once
                    continue
                seen.add((fam, row["index"], ctl))
                band = "static" if speed == 0.0 else (f"<= {SPLIT} m/s" if speed <= SPLIT else f"> {SPLIT} m/s")
                cells[(fam, band)][ctl].append(row["outcome"])
                if ctl not in controllers:
                    controllers.append(ctl)
                if fam not in families:
                    families.append(fam)
    print("| family | speeds | n | " + " | ".join(controllers) + " |")
    print("|---|---|---:|" + "---|" * len(controllers))
    for fam in families:
        for band in ("static", f"<= {SPLIT} m/s", f"> {SPLIT} m/s"):
            per = cells.get((fam, band))
            if not per:
                continue
            n = max(len(v) for v in per.values())
            out = []
            for c in controllers:
                runs = per.get(c, [])
                if not runs:
                    out.append("-")
                    continue
                s = 100 * sum(o == "goal_reached" for o in runs) / len(runs)
                k = 100 * sum(o in ("collision", "self_collision") for o in runs) / len(runs)
                out.append(f"{s:.0f} / {k:.0f}")
            print(f"| {fam} | {band} | {n} | " + " | ".join(out) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
