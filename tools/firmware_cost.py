#!/usr/bin/env python3
"""Instructions per control tick from the firmware's QEMU output (``make firmware-test``).

The firmware prints ``calibration insns=N counts=C`` (SysTick counts over a loop of exactly
N instructions) and, per run, ``cost <tick> obstacles=<n> ticks=<k> counts=<c>`` (SysTick
counts summed over the k ticks). Under ``-icount shift=0`` QEMU advances its virtual clock by
1 ns per guest instruction, so counts are proportional to instructions; the calibration gives
the ratio (40 on mps2-an386, SysTick at 25 MHz). Each firmware also prints ``stack bytes=<n>``
after its header ``<name> case2 maths=...``: the stack's high-water mark from the top of RAM
(the firmware paints the stack at start), and per run ``tick_stack <tick> obstacles=<n>
bytes=<b> state=<s>``: the most stack one call of the tick took (painted before each call) and
the size of the tick's value (its configuration and memory); all printed. One count is 40 instructions, so a single
tick is resolved to +-40, the mean over thousands of ticks to well under 1. Instructions are
a proxy for cycles: QEMU models no pipeline, no flash wait states, no FPU or multi-cycle
latencies.

Usage: ``python3 tools/firmware_cost.py QEMU_OUTPUT [--max-f32 INSNS]``: prints the mean
instructions per tick of each run; with ``--max-f32`` exits 1 when an f32 run with 4
obstacles exceeds it.
"""

from __future__ import annotations

import argparse
import re
import sys


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--max-f32", type=float)
    a = p.parse_args()
    text = open(a.output).read()
    cal = re.search(r"^calibration insns=(\d+) counts=(\d+)$", text, re.M)
    if not cal or int(cal.group(2)) == 0:
        print(f"{a.output}: no calibration line", file=sys.stderr)
        return 1
    per_count = int(cal.group(1)) / int(cal.group(2))
    print(f"calibration: {per_count:.3f} instructions per SysTick count")
    ok = True
    runs = re.findall(r"^cost (\S+) obstacles=(\d+) ticks=(\d+) counts=(\d+)$", text, re.M)
    if not runs:
        print(f"{a.output}: no cost lines", file=sys.stderr)
        return 1
    firmware = None
    for line in text.splitlines():
        head = re.match(r"^(\S+) case2 maths=", line)
        if head:
            firmware = head.group(1)
        tick_stack = re.match(r"^tick_stack (\S+) obstacles=(\d+) bytes=(\d+) state=(\d+)$", line)
        if tick_stack:
            tick, n, used, state = tick_stack.groups()
            print(
                f"stack {firmware}: one {tick} tick with {n} obstacles uses {used} bytes of stack at most;"
                f" the tick itself (configuration and memory) is {state} bytes"
            )
        stack = re.match(r"^stack bytes=(\d+)$", line)
        if stack:
            print(f"stack {firmware}: {int(stack.group(1))} bytes at most (high-water mark)")
    for tick, n, ticks, counts in runs:
        mean = int(counts) * per_count / int(ticks)
        print(f"cost {tick} tick, {n} obstacles: {mean:.0f} instructions per tick (mean of {ticks} ticks)")
        if a.max_f32 is not None and tick == "f32" and n == "4" and mean > a.max_f32:
            print(f"  exceeds the budget of {a.max_f32:.0f}", file=sys.stderr)
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
