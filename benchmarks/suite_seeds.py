"""Success and collision rates of suite controllers over many seeds, with 95 % intervals.

    .venv/bin/python benchmarks/suite_seeds.py [--seeds 1,3,4,5,6,7,8,9] [--count 100]
        [--controllers robust,robust_previous] [--families rising,crossing,two_movers]
        [--bands 0.1:0.4,0.4:0.6]

A controller is a suite controller's name, optionally with dotted scenario overrides in
brackets, ``;`` between them: ``robust[safety.sweep_time=1]`` runs the robust preset with
``[safety] sweep_time = 1`` (values are read as JSON, else kept as strings).

One seed's 100 scenes per family cannot tell a 1 % collision rate from 3 % (docs/fitting.md):
this runs ``count`` scenes per family, speed band (0.1-0.4 and 0.4-0.6 m/s) and seed, for
each controller, and prints per family and band the successes and collisions summed over
the seeds, with Wilson's 95 % interval of each rate, and the spread of the per-seed counts
(min-max). Seed 2 is left out by default: the robust preset's evasion and return settings
were chosen on it. The space-time search's settings were chosen on the default seeds (1
and 3-9), so for the preset as it is now a held-out run takes other seeds (SUITE.md used
18-33). Every controller runs on the same scenes. Self-collisions count as
collisions. Runs on local threads (``pf.simulate_batch``).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from typing import Any

import pyfuzzy as pf
from pyfuzzy.suite.controllers import CONTROLLERS
from pyfuzzy.suite.families import generate


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson's score interval (fractions) for k events in n trials."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def pct(k: int, n: int) -> str:
    lo, hi = wilson(k, n)
    return f"{k} ({100 * k / n:.1f} %) [{100 * lo:.1f}, {100 * hi:.1f}]"


def parse_controller(text: str) -> tuple[str, Any, dict[str, Any]]:
    """``name`` or ``name[key=value;...]`` -> (label, the suite's ControllerSpec, overrides)."""
    name, _, rest = text.partition("[")
    if name not in CONTROLLERS:
        raise SystemExit(f"unknown controller {name!r}; one of {', '.join(CONTROLLERS)}")
    overrides: dict[str, Any] = {}
    if rest:
        if not rest.endswith("]"):
            raise SystemExit(f"controller {text!r}: overrides end with ']'")
        for item in filter(None, rest[:-1].split(";")):
            key, eq, value = item.partition("=")
            if not eq or not key:
                raise SystemExit(f"controller {text!r}: override {item!r} is not key=value")
            try:
                overrides[key.strip()] = json.loads(value)
            except json.JSONDecodeError:
                overrides[key.strip()] = value.strip()
    return text, CONTROLLERS[name], overrides


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", default="1,3,4,5,6,7,8,9")
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--controllers", default="robust,robust_previous")
    ap.add_argument("--families", default="rising,crossing,two_movers")
    ap.add_argument("--bands", default="0.1:0.4,0.4:0.6",
                    help="speed bands lo:hi (m/s), comma-separated; one is enough for static families")
    a = ap.parse_args()
    try:
        bands = [(float(lo), float(hi)) for lo, _, hi in (b.partition(":") for b in a.bands.split(",") if b)]
    except ValueError:
        raise SystemExit(f"--bands {a.bands!r}: expected lo:hi pairs such as 0.1:0.4") from None
    seeds = [int(s) for s in a.seeds.split(",") if s]
    # Commas inside brackets belong to the overrides' values, not to the list.
    names, depth, cur = [], 0, ""
    for ch in a.controllers:
        depth += {"[": 1, "]": -1}.get(ch, 0)
        if ch == "," and depth == 0:
            names.append(cur)
            cur = ""
        else:
            cur += ch
    names.append(cur)
    controllers = [parse_controller(c) for c in names if c]
    families = [f for f in a.families.split(",") if f]
    t0 = time.perf_counter()
    # (controller, family, band) -> per-seed (successes, collisions, runs)
    cells: dict[tuple[str, str, tuple[float, float]], list[tuple[int, int, int]]] = {}
    for seed in seeds:
        for family in families:
            for band in bands:
                scenes = generate(family, a.count, seed=seed, speed=band)
                for label, spec, overrides in controllers:
                    runs = [spec.on(s.scenario()) for s in scenes]
                    if overrides:
                        runs = [r.replace(overrides) for r in runs]
                    ms = [r.metrics for r in pf.simulate_batch(runs, progress=False)]
                    ok = sum(bool(m["success"]) for m in ms)
                    hit = sum(bool(m["collided"] or m["self_collided"]) for m in ms)
                    cells.setdefault((label, family, band), []).append((ok, hit, len(ms)))
    wall = time.perf_counter() - t0
    print(f"seeds {','.join(map(str, seeds))}, {a.count} scenes per family, band and seed; {wall:.0f} s\n")
    print("| family | speeds | controller | n | successes (%) [95 % CI] | collisions (%) [95 % CI] | per seed: success, collisions (min-max) |")
    print("|---|---|---|---:|---|---|---|")
    for family in families:
        for band in bands:
            for label, _spec, _overrides in controllers:
                per = cells[(label, family, band)]
                ok, hit, n = (sum(x[i] for x in per) for i in range(3))
                spread = (f"{min(x[0] for x in per)}-{max(x[0] for x in per)}, "
                          f"{min(x[1] for x in per)}-{max(x[1] for x in per)}")
                print(f"| {family} | {band[0]}-{band[1]} m/s | {label} | {n} | {pct(ok, n)} | {pct(hit, n)} | {spread} |")


if __name__ == "__main__":
    main()
