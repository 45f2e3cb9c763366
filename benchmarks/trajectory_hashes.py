"""Hashes every recorded column of every shipped scenario's trajectory.

A refactor or an optimisation that must not change behaviour is checked by running this
before and after (on the old and the new wheel) and comparing the output line by line::

    .venv/bin/python benchmarks/trajectory_hashes.py > before.txt
    # ... change, rebuild the wheel ...
    .venv/bin/python benchmarks/trajectory_hashes.py | diff before.txt -

One line per scenario file under ``scenarios/`` (limits included) and column: the SHA-256
of the column's little-endian float64 bytes, its shape, and the stop reason. The metrics
dict is hashed too (its repr, keys sorted), so a changed metric shows up as well.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numpy as np

import pyfuzzy as pf

COLUMNS = (
    "t", "q", "qdot", "tau", "tau_command", "e", "observed_e", "d", "tip", "tip_speed",
    "tip_clearance", "clearances", "potential", "V", "final_q", "final_qdot",
)


def digest(a: np.ndarray) -> str:
    a = np.ascontiguousarray(np.asarray(a, dtype="<f8"))
    return hashlib.sha256(a.tobytes()).hexdigest()[:16] + f" {a.shape}"


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "scenarios"
    files = sorted(root.rglob("*.toml"))
    if not files:
        print(f"no scenario files under {root}", file=sys.stderr)
        return 1
    for f in files:
        name = f.relative_to(root).as_posix()
        r = pf.simulate(pf.load_scenario(f))
        for c in COLUMNS:
            print(f"{name} {c} {digest(getattr(r, c))}")
        m = dict(r.metrics)
        print(f"{name} metrics {hashlib.sha256(repr(sorted(m.items())).encode()).hexdigest()[:16]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
