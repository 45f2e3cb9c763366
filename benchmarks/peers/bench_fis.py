"""The paper FIS: agreement of every peer with pyfuzzy, one scalar call, a 1M batch."""

import contextlib
import io

import numpy as np

from fis_numpy import NumpyPaperFis
from paper_fis_spec import DF, DM, E
from timing import Case

BATCH = 1_000_000
SCALAR_PAIRS = 1000      # distinct (e, d) pairs cycled through by the scalar-call timing
SLOW_SCALAR_PAIRS = 20   # for pyfuzzylite, simpful and scikit-fuzzy (ms per call)
SLOW = ("pyfuzzylite", "simpful", "scikit-fuzzy (Mamdani)")
# simpful and scikit-fuzzy take ms per point: they are checked on every other grid
# point in each direction (51 x 50), the others on the whole 101 x 100 grid.
SLOW_GRID = ("simpful", "scikit-fuzzy (Mamdani)")
EXTRAPOLATE_FROM = 200   # simpful / scikit-fuzzy: N for the extrapolated 1M batch
SKFUZZY = "scikit-fuzzy (Mamdani)"


def agreement_grid(step=1):
    """101 x 100 grid: e in [-2E, 2E], d in [-2Df, 2Df] without d = 0 (CL and CR both
    peak at 0, where pyfuzzy reads the sign bit: no peer can express that); ``step`` = 2
    keeps every other point in each direction (51 x 50)."""
    e = np.linspace(-2 * E, 2 * E, 101)
    d = np.linspace(-2 * DF, 2 * DF, 101)
    d = np.delete(d, 50)
    assert not np.any(d == 0.0)
    ee, dd = np.meshgrid(e[::step], d[::step], indexing="ij")
    return ee.ravel(), dd.ravel()


def build(pyfuzzy):
    """name -> (scalar(e, d) -> float, batch(e, d) -> array or None, kind)."""
    from peer_ferrifuzz import FerrifuzzPaperFis
    from peer_fuzzylite import FuzzylitePaperFis
    from peer_simpful import SimpfulPaperFis
    from peer_skfuzzy import SkfuzzyMamdaniFis

    pf = pyfuzzy.paper_fis(E, DM, DF)
    nf = NumpyPaperFis(E, DM, DF)
    ff = FerrifuzzPaperFis(E, DM, DF)
    fl = FuzzylitePaperFis(E, DM, DF)
    with contextlib.redirect_stdout(io.StringIO()):  # simpful prints "Detected Sugeno model"
        sf = SimpfulPaperFis(E, DM, DF)
    sk = SkfuzzyMamdaniFis(E, DM, DF)
    return {
        "pyfuzzy": (pf.evaluate, pf.evaluate),
        "numpy": (nf.evaluate, nf.evaluate),
        "ferrifuzz": (ff.evaluate, ff.evaluate_batch),
        "pyfuzzylite": (fl.evaluate, fl.evaluate_batch),
        "simpful": (sf.evaluate, None),
        SKFUZZY: (sk.evaluate, sk.evaluate_batch),
    }


def agreement(impls):
    """Max |peer - pyfuzzy| on the grid, through each peer's batch call where it has one
    (else scalar calls), plus pyfuzzy's own scalar call against its batch call."""
    e_full, d_full = agreement_grid()
    pf_batch = impls["pyfuzzy"][1]
    rows = []
    ref_scalar = np.array([impls["pyfuzzy"][0](float(x), float(y)) for x, y in zip(e_full, d_full)])
    rows.append(("pyfuzzy scalar vs pyfuzzy batch", e_full.size,
                 float(np.max(np.abs(ref_scalar - pf_batch(e_full, d_full)))), ""))
    for name, (scalar, batch) in impls.items():
        if name == "pyfuzzy":
            continue
        e, d = agreement_grid(2 if name in SLOW_GRID else 1)
        ref = np.asarray(pf_batch(e, d), dtype=np.float64)
        if batch is not None:
            out = np.asarray(batch(e, d), dtype=np.float64)
        else:
            out = np.array([scalar(float(x), float(y)) for x, y in zip(e, d)])
        note = "Mamdani (min implication, max aggregation, centroid): differs by design" \
            if name == SKFUZZY else ""
        rows.append((name, e.size, float(np.max(np.abs(out - ref))), note))
    # The signed zero: only pyfuzzy and the numpy reference read the sign bit of d.
    ez = np.linspace(-2 * E, 2 * E, 101)
    diff = max(float(np.max(np.abs(impls["numpy"][1](ez, np.full_like(ez, z)) -
                                   pf_batch(ez, np.full_like(ez, z))))) for z in (0.0, -0.0))
    rows.append(("numpy at d = +0.0 and d = -0.0", 2 * ez.size, diff,
                 "both read the sign bit of d (CL for -0.0, CR for +0.0)"))
    return rows


def scalar_cases(impls, rng):
    e = rng.uniform(-2 * E, 2 * E, SCALAR_PAIRS)
    d = rng.uniform(-2 * DF, 2 * DF, SCALAR_PAIRS)
    pairs = [(float(x), float(y)) for x, y in zip(e, d)]
    cases = []
    for name, (scalar, _) in impls.items():
        n = SLOW_SCALAR_PAIRS if name in SLOW else SCALAR_PAIRS
        chunk = pairs[:n]

        def fn(f=scalar, chunk=chunk):
            for x, y in chunk:
                f(x, y)
        note = "nearest Mamdani equivalent" if name == SKFUZZY else ""
        cases.append(Case(name, fn, scale=1.0 / n, per_fn=n, note=note))
    return cases


def batch_cases(impls, rng):
    e = rng.uniform(-2 * E, 2 * E, BATCH)
    d = rng.uniform(-2 * DF, 2 * DF, BATCH)
    en, dn = e[:EXTRAPOLATE_FROM], d[:EXTRAPOLATE_FROM]
    (pf, pfb), (_, nfb) = impls["pyfuzzy"], impls["numpy"]
    ffb = impls["ferrifuzz"][1]
    flb = impls["pyfuzzylite"][1]
    sfs = impls["simpful"][0]
    skb = impls[SKFUZZY][1]

    def simpful_loop():
        for x, y in zip(en.tolist(), dn.tolist()):
            sfs(x, y)
    scale = BATCH / EXTRAPOLATE_FROM
    return [
        Case("pyfuzzy", lambda: pfb(e, d), unit="batches", note="evaluate(array, array)"),
        Case("numpy", lambda: nfb(e, d), unit="batches", note="vectorised, 30 rules"),
        Case("ferrifuzz", lambda: ffb(e, d), rounds=3, number=1, warmup=False, unit="batches",
             note="compute_batch (all cores)"),
        Case("pyfuzzylite", lambda: flb(e, d), rounds=3, number=1, warmup=False, unit="batches",
             note="numpy-vectorised engine"),
        Case("simpful", simpful_loop, scale=scale, per_fn=EXTRAPOLATE_FROM, unit="scalar calls",
             note=f"no batch API: **extrapolated** from {EXTRAPOLATE_FROM} scalar calls"),
        Case(SKFUZZY, lambda: skb(en, dn), scale=scale, per_fn=EXTRAPOLATE_FROM, unit="pairs",
             note=f"array input defuzzified element by element: **extrapolated** from a "
                  f"{EXTRAPOLATE_FROM}-element array call; nearest Mamdani equivalent"),
    ]
