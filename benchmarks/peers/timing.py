"""Interleaved timing rounds: every case of a group is sampled once per round, in a
rotating order, so slow drift of the machine (frequency, other load) hits all alike.

A sample is the mean time of ``number`` calls of ``fn`` (``number`` calibrated once so a
sample lasts about ``target`` seconds), multiplied by ``scale`` to express it per
reported unit (e.g. per 1M pairs when N < 1M pairs were timed: "extrapolated").
"""

import gc
import statistics
import time
from dataclasses import dataclass, field


@dataclass
class Case:
    impl: str                 # implementation name, e.g. "pyfuzzy", "ferrifuzz"
    fn: object                # zero-argument callable, one "call"
    scale: float = 1.0        # reported time = measured time per call * scale
    rounds: int = None        # None: the group's rounds; fewer for very slow cases
    note: str = ""            # e.g. "extrapolated from 400 scalar calls"
    number: int = 0           # fn calls per sample (0: calibrate)
    per_fn: int = 1           # timed units (calls, pairs, runs) per fn call, for the table
    unit: str = "calls"       # what per_fn counts
    warmup: bool = True       # call fn once before sampling (off for multi-second cases
                              # already warmed by the agreement checks)
    samples: list = field(default_factory=list)

    @property
    def timed(self):
        """E.g. '5 rounds x 1000 calls'."""
        return f"{len(self.samples)} rounds x {self.number * self.per_fn} {self.unit}"

    @property
    def median(self):
        return statistics.median(self.samples)

    @property
    def min(self):
        return min(self.samples)

    @property
    def max(self):
        return max(self.samples)


def _sample(fn, number):
    gc_was = gc.isenabled()
    gc.disable()
    try:
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        return (time.perf_counter() - t0) / number
    finally:
        if gc_was:
            gc.enable()


def calibrate(case, target):
    """Warm up once and pick ``number`` so that a sample lasts about ``target`` s."""
    if case.number > 0 and not case.warmup:
        return
    t0 = time.perf_counter()
    case.fn()
    once = time.perf_counter() - t0
    if case.number <= 0:
        case.number = max(1, int(target / max(once, 1e-9)))
        if case.number > 1:  # refine with a short measurement (the first call is cold)
            probe = max(1, case.number // 10)
            per = _sample(case.fn, probe)
            case.number = max(1, int(target / max(per, 1e-9)))


def run_group(cases, rounds, target=0.2, log=None):
    """Calibrates then samples every case ``rounds`` times (``case.rounds`` if smaller),
    interleaved. Returns the cases with their samples (seconds per reported unit)."""
    for c in cases:
        calibrate(c, target)
    n = len(cases)
    for r in range(rounds):
        for k in range(n):
            c = cases[(k + r) % n]
            if c.rounds is not None and r >= c.rounds:
                continue
            c.samples.append(_sample(c.fn, c.number) * c.scale)
        if log:
            log(f"  round {r + 1}/{rounds} done")
    return cases
