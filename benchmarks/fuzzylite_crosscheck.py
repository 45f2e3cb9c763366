"""Cross-check of pyfuzzy's general engine against fuzzylite 8 (pyfuzzylite).

pyfuzzylite 8 needs numpy < 2, so it lives in a venv of its own, never in .venv::

    python3 -m venv /tmp/fl-venv
    /tmp/fl-venv/bin/pip install "pyfuzzylite==8.0.6" "numpy<2"
    /tmp/fl-venv/bin/pip install --no-deps target/wheels/pyfuzzy-*.whl   # optional

    /tmp/fl-venv/bin/python benchmarks/fuzzylite_crosscheck.py           # compare
    /tmp/fl-venv/bin/python benchmarks/fuzzylite_crosscheck.py --write   # regenerate

It evaluates every engine of crates/fuzzy_core/tests/data/fll/*.fll (and the FIS files of
crates/fuzzy_core/tests/data/fis/, converted to FLL by pyfuzzy when it is installed) with
fuzzylite at deterministic sample points (random points 20% beyond every range, every
term parameter, the range edges, NaN), and

* with --write: stores the points and fuzzylite's outputs in
  crates/fuzzy_core/tests/data/fuzzylite_reference.txt, which the Rust test
  tests/fuzzylite_reference.rs (run by `make test`, no network, no fuzzylite) compares
  with the engine to 1e-9;
* without: compares fuzzylite's outputs with the stored reference and, if pyfuzzy is
  importable, with pyfuzzy's engine; prints the largest difference; exits 1 above 1e-9.

Without pyfuzzylite it prints a skip message and exits 0.
"""

from __future__ import annotations

import argparse
import math
import random
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "crates" / "fuzzy_core" / "tests" / "data"
REFERENCE = DATA / "fuzzylite_reference.txt"
TOL = 1e-9

try:
    import fuzzylite as fl
    import numpy as np
except ImportError:  # pragma: no cover - depends on the venv
    print("skipped: pyfuzzylite is not installed (see this script's docstring)")
    sys.exit(0)

try:
    import pyfuzzy as pf
except ImportError:
    pf = None


def engines(extra: list[Path]) -> list[tuple[str, str]]:
    """(file name, FLL text) of every test engine, and of the FLL files in `extra`."""
    out = [(p.name, p.read_text()) for p in sorted((DATA / "fll").glob("*.fll"))]
    if pf is not None:
        for p in sorted((DATA / "fis").glob("*.fis")):
            out.append((p.name, pf.Engine.from_fis(p.read_text()).to_fll()))
    for d in extra:
        out.extend((f"{d.name}/{p.name}", p.read_text()) for p in sorted(d.glob("*.fll")))
    return out


KINDS = [
    ("Triangle", 3), ("Trapezoid", 4), ("Rectangle", 2), ("Ramp", 2), ("Gaussian", 2),
    ("GaussianProduct", 4), ("Bell", 3), ("Sigmoid", 2), ("SigmoidDifference", 4),
    ("SigmoidProduct", 4), ("SShape", 2), ("ZShape", 2), ("PiShape", 4), ("Cosine", 2),
    ("Spike", 2), ("Concave", 2), ("Binary", 2),
]
TNORMS = ["Minimum", "AlgebraicProduct", "BoundedDifference", "DrasticProduct",
          "EinsteinProduct", "HamacherProduct", "NilpotentMinimum"]
SNORMS = ["Maximum", "AlgebraicSum", "BoundedSum", "DrasticSum", "EinsteinSum",
          "HamacherSum", "NilpotentMaximum", "NormalizedSum", "UnboundedSum"]
HEDGES = ["", "not ", "very ", "somewhat ", "extremely ", "seldom ", "very not "]
NUMS = ["-2", "-1", "-0.5", "0", "0.25", "0.5", "1", "1.5", "3", "0.1", "-inf", "inf"]


def random_fll(seed: int) -> str:
    """A random engine with every feature (degenerate parameters included)."""
    r = random.Random(seed)
    ni = r.randint(1, 4)
    out = [f"Engine: random{seed}"]
    nterms = []
    for i in range(ni):
        out += [f"InputVariable: x{i}", "  range: -1 1", f"  lock-range: {r.choice(['true', 'false'])}"]
        nt = r.randint(1, 3)
        for k in range(nt):
            kind, ar = r.choice(KINDS)
            ps = " ".join(r.choice(NUMS[:10] if kind not in ("Triangle", "Trapezoid") else NUMS) for _ in range(ar))
            h = " 0.75" if r.random() < 0.3 else ""
            out.append(f"  term: t{k} {kind} {ps}{h}")
        nterms.append(nt)
    no = r.randint(1, 2)
    for o in range(no):
        agg = "none" if r.random() < 0.5 else r.choice(SNORMS)
        out += [f"OutputVariable: y{o}", "  range: -1 1", f"  lock-range: {r.choice(['true', 'false'])}",
                f"  aggregation: {agg}", f"  defuzzifier: {r.choice(['WeightedAverage', 'WeightedSum'])} TakagiSugeno",
                f"  default: {r.choice(['nan', '0', '2'])}", f"  term: c0 Constant {r.choice(NUMS[:10])}",
                f"  term: c1 Linear {' '.join(r.choice(NUMS[:10]) for _ in range(ni))} 0.5"]
    out += ["RuleBlock: b", f"  conjunction: {r.choice(TNORMS)}", f"  disjunction: {r.choice(SNORMS)}",
            "  activation: General"]

    def prop() -> str:
        i = r.randrange(ni)
        if r.random() < 0.12:
            return f"x{i} is {r.choice(HEDGES[:2])}any"
        return f"x{i} is {r.choice(HEDGES)}t{r.randrange(nterms[i])}"

    for _ in range(r.randint(1, 7)):
        ante = prop()
        for _ in range(r.randint(0, 2)):
            op = r.choice(["and", "or"])
            if r.random() < 0.33:
                ante = f"({ante}) {op} {prop()}"
            else:
                ante = f"{ante} {op} ({prop()} {r.choice(['and', 'or'])} {prop()})"
        w = " with 0.5" if r.random() < 0.3 else ""
        conc = f"y{r.randrange(no)} is {r.choice(HEDGES[:3])}c{r.randrange(2)}"
        if no > 1 and r.random() < 0.3:
            conc += f" and y{1 - int(conc[1])} is c{r.randrange(2)}"
        out.append(f"  rule: if {ante} then {conc}{w}")
    return "\n".join(out) + "\n"


def sample_points(engine: "fl.Engine", seed: int, n: int = 100) -> list[list[float]]:
    rng = random.Random(seed)
    ivs = engine.input_variables
    specials: list[list[float]] = []
    for v in ivs:
        vals = {v.minimum, v.maximum}
        for t in v.terms:
            for p in t.parameters().split():
                x = float(p)
                if math.isfinite(x):
                    vals.add(x)
        specials.append(sorted(vals))
    pts = []
    for _ in range(n):
        row = []
        for v, sp in zip(ivs, specials):
            lo, hi = v.minimum, v.maximum
            span = hi - lo
            if rng.random() < 0.25:
                row.append(rng.choice(sp))
            else:
                row.append(rng.uniform(lo - 0.2 * span, hi + 0.2 * span))
        pts.append(row)
    # every special value of each input once, the others at their middle
    for i, sp in enumerate(specials):
        for x in sp:
            row = [0.5 * (v.minimum + v.maximum) for v in ivs]
            row[i] = x
            pts.append(row)
    pts.append([float("nan")] * len(ivs))
    return pts


def evaluate_fl(engine: "fl.Engine", pts: list[list[float]]) -> list[list[float]]:
    out = []
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        for row in pts:
            engine.restart()
            for v, x in zip(engine.input_variables, row):
                v.value = x
            engine.process()
            out.append([float(np.take(o.value, -1)) for o in engine.output_variables])
    return out


def same(a: float, b: float) -> float:
    """|a - b|, 0 if both NaN, inf if only one is."""
    if math.isnan(a) or math.isnan(b):
        return 0.0 if math.isnan(a) and math.isnan(b) else math.inf
    if a == b:
        return 0.0
    return abs(a - b)


def read_reference() -> dict[str, list[tuple[list[float], list[float]]]]:
    ref: dict[str, list[tuple[list[float], list[float]]]] = {}
    for line in REFERENCE.read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        name, xs, ys = line.split("|")
        ref.setdefault(name.strip(), []).append(
            ([float(t) for t in xs.split()], [float(t) for t in ys.split()])
        )
    return ref


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", action="store_true", help="regenerate the reference file")
    ap.add_argument(
        "--extra",
        type=Path,
        action="append",
        default=[],
        help="also compare the FLL files of this folder (e.g. fuzzylite's examples/takagi_sugeno;"
        " not stored in the reference); files pyfuzzy refuses are listed with the reason",
    )
    ap.add_argument("--random", type=int, default=0, metavar="N",
                    help="also compare N random engines (every feature, degenerate parameters)")
    args = ap.parse_args()
    if args.write and (args.extra or args.random):
        ap.error("--extra and --random are for comparing only")
    lines = [
        f"# fuzzylite {fl.__version__} outputs of the engines in tests/data (written by",
        "# benchmarks/fuzzylite_crosscheck.py --write): file | inputs | outputs",
    ]
    worst_ref = worst_pf = 0.0
    ref = {} if args.write or not REFERENCE.exists() else read_reference()
    todo = engines(args.extra) + [(f"random/{k}", random_fll(k)) for k in range(args.random)]
    for seed, (name, text) in enumerate(todo):
        if pf is not None:
            try:
                pf.Engine.from_fll(text)
            except pf.FuzzyError as e:
                print(f"{name:32s} refused by pyfuzzy: {e}")
                continue
        engine = fl.FllImporter().from_string(text)
        pts = sample_points(engine, seed)
        ys = evaluate_fl(engine, pts)
        for x, y in zip(pts, ys):
            lines.append(f"{name} | {' '.join(map(repr, x))} | {' '.join(map(repr, y))}")
        if name in ref:
            for (rx, ry), x, y in zip(ref[name], pts, ys):
                worst_ref = max(worst_ref, *(same(a, b) for a, b in zip(ry, y)))
        if pf is not None:
            ours = pf.Engine.from_fll(text)
            got = ours.evaluate(np.array(pts, dtype=np.float64))
            d = max(same(float(a), b) for r, y in zip(got, ys) for a, b in zip(r, y))
            worst_pf = max(worst_pf, d)
            print(f"{name:32s} {len(pts):4d} points, max |pyfuzzy - fuzzylite| = {d:.3g}")
        else:
            print(f"{name:32s} {len(pts):4d} points")
    if args.write:
        REFERENCE.write_text("\n".join(lines) + "\n")
        print(f"wrote {REFERENCE.relative_to(ROOT)}")
    else:
        print(f"max |fuzzylite now - stored reference| = {worst_ref:.3g}")
    if pf is not None:
        print(f"max |pyfuzzy - fuzzylite| over all engines = {worst_pf:.3g}")
    return 0 if worst_ref <= TOL and worst_pf <= TOL else 1


if __name__ == "__main__":
    sys.exit(main())
