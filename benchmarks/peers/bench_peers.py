"""pyfuzzy against its peers, side by side, in ONE process (make bench-peers).

* The paper FIS (docs/design.md section 3) in pyfuzzy, ferrifuzz, pyfuzzylite, simpful,
  scikit-fuzzy (its nearest Mamdani equivalent) and plain numpy: agreement on a grid,
  one scalar call, a batch of 1M (e, d) pairs.
* Two-link dynamics (qddot, M, C, G) in pyfuzzy and Pinocchio on the same physical arm:
  agreement, per call, batched.
* The whole Case 2 simulation: pyfuzzy.simulate against the same loop in numpy.

Timing: interleaved rounds (timing.py); median, min, max and the ratio to pyfuzzy.
Writes the Peers section of BENCHMARKS.md between its markers (report.py).
"""

import argparse
import os
import sys
import time

import numpy as np

import bench_dynamics
import bench_fis
import bench_simulate
import machine
import report
from timing import run_group

GOALS = (
    # (text, group key, peer, required ratio peer/pyfuzzy)
    ("batch FIS (1M pairs) >= 100x ferrifuzz", "fis_batch", "ferrifuzz", 100.0),
    ("batch FIS (1M pairs) >= 10x numpy", "fis_batch", "numpy", 10.0),
    ("scalar FIS call >= 10x ferrifuzz", "fis_scalar", "ferrifuzz", 10.0),
    ("forward dynamics call at least as fast as pin.aba", "dyn_call_forward dynamics",
     "Pinocchio", 1.0),
    ("simulate(Case 2) >= 300x the numpy loop", "simulate", "numpy", 300.0),
)


_T0 = time.perf_counter()


def log(msg):
    print(f"[{time.perf_counter() - _T0:6.1f} s] {msg}", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repo", default=os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
    ap.add_argument("--out", default=None, help="BENCHMARKS.md to update (default: <repo>/BENCHMARKS.md)")
    ap.add_argument("--scenario", default=None, help="default: <repo>/scenarios/paper_case2.toml")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--target", type=float, default=0.2, help="seconds per timing sample")
    ap.add_argument("--seed", type=int, default=20240601)
    args = ap.parse_args(argv)
    out = args.out or os.path.join(args.repo, "BENCHMARKS.md")
    scenario_path = args.scenario or os.path.join(args.repo, "scenarios", "paper_case2.toml")
    t_start = time.perf_counter()

    import pyfuzzy

    rng = np.random.default_rng(args.seed)
    info = machine.describe(args.repo)
    log(f"bench-peers: {info['cpu']}, {info['cores']}, {info['python']}, pyfuzzy {info['pyfuzzy']}")
    groups = {}

    # --- the paper FIS -------------------------------------------------------------
    log("FIS: building the six implementations")
    impls = bench_fis.build(pyfuzzy)
    log("FIS: agreement grid")
    fis_agree = bench_fis.agreement(impls)
    for name, _, diff, _ in fis_agree:
        log(f"  {name}: max |diff| = {diff:.3e}")
    log("FIS: scalar call")
    groups["fis_scalar"] = ("paper FIS, one scalar call", "per call",
                            run_group(bench_fis.scalar_cases(impls, rng), args.rounds, args.target, log))
    log("FIS: 1M batch")
    groups["fis_batch"] = ("paper FIS, batch of 1M (e, d)", "per 1M",
                           run_group(bench_fis.batch_cases(impls, rng), args.rounds, args.target, log))

    # --- dynamics --------------------------------------------------------------------
    log("dynamics: agreement with Pinocchio")
    arm, pin_arm = bench_dynamics.build(pyfuzzy)
    dyn_agree, dyn_n = bench_dynamics.agreement(arm, pin_arm, rng)
    for name, diff, scale in dyn_agree:
        log(f"  {name}: max |diff| = {diff:.3e} (max |value| {scale:.3g})")
    for title, cases in bench_dynamics.per_call_groups(arm, pin_arm, rng):
        log(f"dynamics per call: {title}")
        groups[f"dyn_call_{title}"] = (f"{title}, one call", "per call",
                                       run_group(cases, args.rounds, args.target, log))
    for title, cases in bench_dynamics.batch_groups(arm, pin_arm, rng):
        log(f"dynamics batched: {title}")
        groups[f"dyn_batch_{title}"] = (f"{title}, {bench_dynamics.BATCH_STATES:,} states",
                                        "per batch", run_group(cases, args.rounds, args.target, log))

    # --- whole simulation ------------------------------------------------------------
    log(f"simulate: {scenario_path}")
    scenario, result, sc = bench_simulate.build(pyfuzzy, scenario_path)
    sim_agree = bench_simulate.agreement(result, sc)
    log(f"  trajectories: max |dq| = {sim_agree['max_dq']:.3e} rad at t = {sim_agree['at_t']:.3f} s")
    groups["simulate"] = (f"simulate Case 2 ({sim_agree['ticks'] * sc.dt:g} s at {1 / sc.dt:g} Hz)",
                          "per run", run_group(bench_simulate.cases(pyfuzzy, scenario, sc, sim_agree),
                                               args.rounds, args.target, log))

    elapsed = time.perf_counter() - t_start
    body = render(info, groups, fis_agree, dyn_agree, dyn_n, sim_agree, result,
                  scenario_path, args, elapsed)
    report.write_section(out, body)
    log(f"bench-peers: wrote {out} ({elapsed:.0f} s)")
    for line in goal_lines(groups):
        log("  " + line)


def ratio(groups, key, peer):
    cases = groups[key][2]
    ref = next(c for c in cases if c.impl == "pyfuzzy")
    other = next(c for c in cases if c.impl == peer)
    return other.median / ref.median


def goal_lines(groups):
    lines = []
    for text, key, peer, need in GOALS:
        r = ratio(groups, key, peer)
        lines.append(f"{'met' if r >= need else 'MISSED'}: {text} (measured {report.fmt_ratio(r)})")
    return lines


def render(info, groups, fis_agree, dyn_agree, dyn_n, sim_agree, result, scenario_path,
           args, elapsed):
    import notes  # the prose of the section, kept apart from the numbers

    peers = ", ".join(f"{k} {v}" for k, v in info["peers"].items())
    md = []
    md.append(f"Measured by `make bench-peers` (`benchmarks/peers/run.sh`) on {info['date']}, "
              f"pyfuzzy {info['pyfuzzy']} (commit {info['commit']}), in one process "
              f"({elapsed:.0f} s).\n")
    md.append(f"- Machine: {info['cpu']}, {info['cores']} cores; {info['python']}; {info['platform']}")
    md.append(f"- Peers: {peers}")
    md.append(f"- Method: {args.rounds} interleaved rounds (fewer where noted); each sample is the "
              f"mean of N calls lasting about {args.target} s; median, min and max over the rounds; "
              f"ratio = median / pyfuzzy's median (> 1: pyfuzzy is faster).\n")
    md.append("### Goals\n")
    md.append("| goal | measured | status |")
    md.append("|---|---:|---|")
    for text, key, peer, need in GOALS:
        r = ratio(groups, key, peer)
        md.append(f"| {text} | {report.fmt_ratio(r)} | {'met' if r >= need else '**missed**'} |")
    md.append("")
    md.append("### Timings\n")
    md.append(report.timing_table([(t, u, c, "pyfuzzy") for t, u, c in groups.values()]))
    md.append("")
    md.append("### Agreement\n")
    md.append("Paper FIS (E = 1.5, Dm = 0.05, Df = 0.15), max |peer - pyfuzzy| on the grid "
              "101 e in [-2E, 2E] x 100 d in [-2Df, 2Df] without d = 0 (10,100 points; "
              "simpful and scikit-fuzzy, at ms per point, on every other point: 51 x 50):\n")
    md.append("| implementation | points | max abs difference | note |")
    md.append("|---|---:|---:|---|")
    for name, points, diff, note in fis_agree:
        md.append(f"| {name} | {points:,} | {report.fmt_diff(diff)} | {note} |")
    md.append("")
    md.append(f"Dynamics, pyfuzzy `TwoLinkArm.from_physical` vs Pinocchio, max abs difference over "
              f"{dyn_n:,} random states (q in [-pi, pi], qdot in [-3, 3], tau in [-20, 20]):\n")
    md.append("| quantity | max abs difference | max abs value |")
    md.append("|---|---:|---:|")
    for name, diff, scale in dyn_agree:
        md.append(f"| {name} | {report.fmt_diff(diff)} | {scale:.3g} |")
    md.append("")
    a = sim_agree
    md.append(f"Case 2 trajectories (`{os.path.relpath(scenario_path, args.repo)}`), pyfuzzy vs the numpy "
              f"loop over {a['ticks']:,} ticks: max |q difference| = {a['max_dq']:.2e} rad "
              f"(at t = {a['at_t']:.3f} s), max |qdot difference| = {a['max_dqdot']:.2e} rad/s, "
              f"at the end {a['final_dq']:.2e} rad; final q pyfuzzy "
              f"({a['final_q_pyfuzzy'][0]:.4f}, {a['final_q_pyfuzzy'][1]:.4f}), numpy "
              f"({a['final_q_numpy'][0]:.4f}, {a['final_q_numpy'][1]:.4f}).")
    m = a["metrics"]
    md.append(f"pyfuzzy's run: stop reason {m.get('stop_reason')}, collided {m.get('collided')}, "
              f"min link clearance {m.get('min_clearance', float('nan')):.3f} m, final error "
              f"{m.get('final_error', float('nan')):.4f} rad. The horizon is fixed at "
              f"{bench_simulate.DURATION:g} s (the file's sim.duration and its early stops on "
              "settling and stalling are overridden), so both loops integrate the same ticks.\n")
    md.append(notes.text(a))
    return "\n".join(md)


if __name__ == "__main__":
    sys.exit(main())
