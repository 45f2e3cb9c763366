"""The suite's random numbers: SplitMix64 in pure Python.

The same generator as arm_dyn's scene generator (``scenario/scene_gen.rs``, Steele, Lea
and Flood 2014): a 64-bit state advanced by the golden-ratio increment and scrambled by
two multiply-xorshift rounds; a double is the top 53 bits times 2^-53. It is chosen over
numpy's ``default_rng`` because its stream is fixed by these dozen lines: numpy documents
no stability of ``Generator`` distributions across versions, and a seed must give the same
scene on every machine and every install. Only integer arithmetic and IEEE products are
used, so the draws are bit-identical everywhere.
"""

from __future__ import annotations

import zlib

__all__ = ["SplitMix64", "scene_seed"]

_MASK = (1 << 64) - 1


class SplitMix64:
    """SplitMix64: ``next_u64`` gives 64 random bits, ``uniform(lo, hi)`` a double in
    ``[lo, hi)``."""

    __slots__ = ("state",)

    def __init__(self, seed: int) -> None:
        self.state = seed & _MASK

    def next_u64(self) -> int:
        self.state = (self.state + 0x9E3779B97F4A7C15) & _MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
        return z ^ (z >> 31)

    def random(self) -> float:
        """Uniform in ``[0, 1)``."""
        return (self.next_u64() >> 11) * (1.0 / (1 << 53))

    def uniform(self, lo: float, hi: float) -> float:
        """Uniform in ``[lo, hi)`` (``lo`` when ``hi <= lo``)."""
        if hi <= lo:
            return lo
        return lo + (hi - lo) * self.random()

    def choice(self, n: int) -> int:
        """An index uniform in ``range(n)`` (``n >= 1``)."""
        return min(int(self.random() * n), n - 1)

    def sign(self) -> float:
        return 1.0 if self.random() < 0.5 else -1.0


def scene_seed(seed: int, family: str, index: int) -> int:
    """The generator seed of scene ``index`` of ``family`` in a suite seeded ``seed``:
    independent of how many scenes are asked for (scene 7 is the same with ``count = 10``
    and ``count = 100``) and of the other families. One SplitMix64 output over the three
    parts (the family by its CRC-32)."""
    mix = SplitMix64((seed & _MASK) ^ (zlib.crc32(family.encode()) << 32) ^ ((index * 0x2545F4914F6CDD1D) & _MASK))
    return mix.next_u64()
