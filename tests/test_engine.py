"""pyfuzzy.Engine: the general Takagi-Sugeno engine (fuzzylite 8 semantics) from Python:
FLL / FIS import and export, evaluate / process, errors naming the file and the line,
the paper's rule base through both formats, and code export compiled and compared."""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import pyfuzzy as pf

DATA = Path(__file__).resolve().parents[1] / "crates" / "fuzzy_core" / "tests" / "data"
REFERENCE = DATA / "fuzzylite_reference.txt"

SIMPLE = """Engine: simple
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: y
  range: 0 10
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: small Constant 2
  term: big Constant 8
RuleBlock: rules
  rule: if x is low then y is small
  rule: if x is high then y is big
"""


def test_from_fll_evaluate_and_process() -> None:
    e = pf.Engine.from_fll(SIMPLE)
    assert e.name == "simple"
    assert e.input_names == ["x"] and e.output_names == ["y"]
    assert e.evaluate(np.array([0.25])).tolist() == [0.75 * 2 + 0.25 * 8]
    ys = e.evaluate(np.linspace(0, 1, 12).reshape(3, 4, 1))
    assert ys.shape == (3, 4, 1)
    assert e.process({"x": 1.0}) == {"y": 8.0}
    # NaN input: nothing fires and there is no default -> None / NaN
    assert e.process({"x": math.nan}) == {"y": None}
    assert math.isnan(e.evaluate([math.nan])[0])
    with pytest.raises(pf.InputError, match="missing input 'x'"):
        e.process({})
    with pytest.raises(pf.InputError, match="unknown input 'z'"):
        e.process({"x": 0.1, "z": 1.0})
    with pytest.raises(pf.InputError, match=r"shape \(\.\.\., 1\)"):
        e.evaluate(np.zeros((3, 2)))
    assert "Engine(name=" in repr(e)


def test_fuzzylite_reference_numbers() -> None:
    """The stored fuzzylite 8 outputs (benchmarks/fuzzylite_crosscheck.py --write)."""
    rows: dict[str, list[tuple[list[float], list[float]]]] = {}
    for line in REFERENCE.read_text().splitlines():
        if line and not line.startswith("#"):
            name, xs, ys = line.split("|")
            rows.setdefault(name.strip(), []).append(
                ([float(t) for t in xs.split()], [float(t) for t in ys.split()])
            )
    assert len(rows) >= 11
    worst = 0.0
    for name, pts in rows.items():
        sub = "fis" if name.endswith(".fis") else "fll"
        loader = pf.load_fis if sub == "fis" else pf.load_fll
        e = loader(DATA / sub / name)
        got = e.evaluate(np.array([p for p, _ in pts]))
        want = np.array([y for _, y in pts])
        assert np.array_equal(np.isnan(got), np.isnan(want)), name
        ok = ~np.isnan(want)
        if ok.any():
            worst = max(worst, float(np.max(np.abs(got[ok] - want[ok]))))
    assert worst <= 1e-9, worst


def test_round_trips_are_bit_identical() -> None:
    x = np.random.default_rng(3).uniform(-12, 12, size=(500, 8))
    for p in sorted((DATA / "fll").glob("*.fll")):
        a = pf.load_fll(p)
        b = pf.Engine.from_fll(a.to_fll())
        assert b.to_fll() == a.to_fll()
        xa = x[:, : len(a.input_names)]
        assert np.array_equal(a.evaluate(xa), b.evaluate(xa), equal_nan=True), p.name
    for p in sorted((DATA / "fis").glob("*.fis")):
        a = pf.load_fis(p)
        b = pf.Engine.from_fis(a.to_fis())
        xa = x[:, : len(a.input_names)] * 5
        assert np.array_equal(a.evaluate(xa), b.evaluate(xa), equal_nan=True), p.name


def test_paper_rule_base_through_fll_and_fis() -> None:
    fis = pf.paper_fis(1.5, 0.05, 0.15)
    e = pf.Engine.paper(1.5, 0.05, 0.15)
    via_fll = pf.Engine.from_fll(e.to_fll())
    via_fis = pf.Engine.from_fis(e.to_fis())
    ee, dd = np.meshgrid(np.linspace(-2, 2, 81), np.linspace(-0.2, 0.2, 80))
    want = fis.evaluate_full(ee, dd)
    x = np.stack([ee, dd], axis=-1)
    for g in (e, via_fll, via_fis):
        assert np.max(np.abs(g.evaluate(x)[..., 0] - want)) <= 1e-15


def test_errors_name_the_file_line_and_expectation(tmp_path: Path) -> None:
    bad = tmp_path / "bad.fll"
    bad.write_text(SIMPLE.replace("term: big Constant 8", "term: small Constant 8"))
    with pytest.raises(pf.FuzzyError, match=r"bad\.fll: line 11: duplicate term name 'small'") as ex:
        pf.load_fll(bad)
    assert ex.value.kind == "Duplicate" and ex.value.value == 11
    with pytest.raises(pf.FuzzyError, match="unsupported: defuzzifier 'Centroid'") as ex:
        pf.Engine.from_fll(SIMPLE.replace("WeightedAverage TakagiSugeno", "Centroid 100"))
    assert ex.value.kind == "Unsupported"
    with pytest.raises(pf.FuzzyError, match="line 3: unsupported: Type='mamdani'"):
        pf.Engine.from_fis("[System]\nName='m'\nType='mamdani'\n")
    with pytest.raises(pf.FuzzyError, match="no FIS equivalent"):
        pf.load_fll(DATA / "fll" / "all_terms.fll").to_fis()
    with pytest.raises(pf.InputError, match="cannot read"):
        pf.load_fis(tmp_path / "missing.fis")


def test_export_rust_and_c(tmp_path: Path) -> None:
    e = pf.load_fis(DATA / "fis" / "tipper_sugeno.fis")
    e.export_rust(tmp_path / "tipper.rs")
    e.export_rust(tmp_path / "tipper32.rs", float="f32")
    text = (tmp_path / "tipper.rs").read_text()
    assert "pub fn evaluate(x: [F; 3]) -> [F; 2]" in text and "pub type F = f64;" in text
    assert "pub type F = f32;" in (tmp_path / "tipper32.rs").read_text()
    with pytest.raises(pf.InputError, match="'f64' or 'f32'"):
        e.export_rust(tmp_path / "x.rs", float="f16")
    header = e.export_c(tmp_path / "tipper.c")
    assert Path(header).name == "tipper.h"
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    pts = np.random.default_rng(1).uniform(-2, 12, size=(50, 3)) * [1, 1, 10]
    rows = ",".join("{" + ",".join(repr(float(v)) for v in p) + "}" for p in pts)
    (tmp_path / "main.c").write_text(
        '#include <stdio.h>\n#include "tipper.h"\n'
        f"static const double P[50][3] = {{{rows}}};\n"
        "int main(void) { for (int i = 0; i < 50; i++) { double y[2];"
        ' tipper_sugeno_evaluate(P[i], y); printf("%.17g %.17g\\n", y[0], y[1]); } return 0; }\n'
    )
    exe = tmp_path / "main"
    subprocess.run(
        [cc, "-std=c99", "-O2", "-o", str(exe), "main.c", "tipper.c", "-lm"],
        cwd=tmp_path,
        check=True,
    )
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    got = np.array([[float(t) for t in line.split()] for line in out.splitlines()])
    assert np.max(np.abs(got - e.evaluate(pts))) <= 1e-12
