"""Tuning the robust preset on the suite's moving-obstacle families, checked on held-out seeds.

    .venv/bin/python benchmarks/tune_suite.py [--train 40] [--eval 100] [--budget 120] [--out docs/img]
        [--families rising,crossing,two_movers] [--speed 0.1:0.4] [--near 0.0] [--clearance 0.0]
        [--eval-seeds 1,3] [--space all|gains] [--seed 0]
        [--mine-seeds 3-17] [--mine-families two_movers] [--mine-bands 0.1:0.4,0.4:0.6]
        [--start-from docs/img/tune_suite_mined.json | --start-from untuned]
        [--hard-from docs/img/tune_suite_mined4.json] [--bounds '{"controller.kd": [[8, 20], [15, 40]]}']

Tunes the robust fuzzy preset's gains and its safety filter's settings (``SPACE``, 15
coordinates, the swept barriers' ``sweep_time`` and evasion's ``evasion_horizon`` among
them; ``--space gains``: the controller's 8 alone, the filter at its defaults) with
``pf.tune`` (CMA-ES, seed 0, the default objective: collisions, then success, then time)
on ``--train`` scenes per family of ``--families`` (default the moving ones: ``rising``,
``crossing``, ``two_movers``) of suite seed 2 with movers at ``--speed`` m/s (default
0.1-0.4), starting from the preset's defaults. ``--near D`` (m, > 0) ranks by a stricter
objective: a run that did not collide but came within ``D`` of an obstacle counts a tenth
of a collision. ``--clearance D`` (m, > 0) keeps collisions and success first and ranks by
the share of such near runs before time (collisions, then success, then near runs, then
time; strictly so for up to 1,000 scenes). Then runs the default preset and the tuned one
on scenes the tuner never saw: ``--eval`` scenes per moving family of suite seeds
``--eval-seeds`` (default 1 and 3) at 0.1-0.4 m/s (the issue's goal band), the same
families at 0.4-0.6 m/s and the static families (the first of those seeds) and the paper's
Case 2.
``--mine-seeds`` adds hard scenes to the training scenes: the default preset runs the
first ``--mine-count`` (default 100) scenes of each of ``--mine-families`` and
``--mine-bands`` of those suite seeds, and every scene where it collides joins the training
set (the tuner's training scenes otherwise show no collision to rank by). The mining's
wall time is printed apart from the tuning's. ``--start-from FILE`` (the JSON of an earlier
run) starts from that run's best instead of the defaults, mines with it (the scenes where it
collides), keeps that run's hard scenes in the training set (a further round of the same
idea), and compares the tuned set with it, not with the defaults, on the held-out scenes.
``--start-from untuned`` starts (and compares) from the preset's defaults before round 3's
set became them (the paper's gains: the suite's ``robust_untuned``). ``--hard-from FILE``
adds an earlier run's hard scenes (its ``hard`` scenario tables) to the training set without
mining: one round on a fixed training set, with the earlier mining's cost paid once (that
file's ``mine_wall_s``, and its own ``--start-from`` chain's); its mined seeds are refused as
held-out seeds. ``--bounds JSON`` replaces the bounds of some of the space's keys (the
same forms as ``SPACE``'s values; a key not in the space is refused): a narrower box, such
as the damping gains held at or above the paper's.
Writes ``tune_suite_convergence.png``, ``tune_suite_pareto.png``, ``tune_suite_pareto.csv``
and ``tune_suite.json`` to ``--out``; prints the before/after table and the wall times.
"""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

import pyfuzzy as pf
from pyfuzzy.commands.common import parse_speed
from pyfuzzy.suite.controllers import ROBUST_UNTUNED
from pyfuzzy.suite.families import generate
from pyfuzzy.tune import default_objective, summarize, tune
from scene_sets import out_dir, train_summary, write_tune_outputs

MOVING = ("rising", "crossing", "two_movers")
STATIC = ("clutter", "narrow_gap", "goal_near_obstacle")
#: The preset as the suite runs it, with an explicit [safety] table so that its keys tune.
BASE = {"kind": "fuzzy", "preset": "robust"}
SAFETY: dict[str, Any] = {"safety": {}}
SPACE = {
    "controller.K": [(5.0, 40.0), (20.0, 140.0)],
    "controller.Df": [(0.1, 0.6), (0.25, 0.9)],
    "controller.d_a": (0.02, 0.3),
    "controller.kd": [(3.0, 20.0), (5.0, 40.0)],
    "controller.lookahead": (0.0, 1.0),
    "safety.k0": (4.0, 200.0, "log"),
    "safety.k1": (2.0, 40.0, "log"),
    "safety.margin": (0.0, 0.1),
    "safety.sweep_time": (0.0, 2.0),
    "safety.evasion_horizon": (0.0, 4.0),
}


def scenes(families: tuple[str, ...], count: int, seed: int, speed: tuple[float, float],
           controller: dict[str, Any]) -> list[pf.Scenario]:
    out = []
    for f in families:
        for s in generate(f, count, seed=seed, speed=speed):
            out.append(pf.Scenario.from_dict(s.scenario_dict(controller, {"record": False}, SAFETY), source=s.name))
    return out


def parse_seeds(text: str, flag: str) -> list[int]:
    """``"3-17,100"`` -> ``[3, 4, ..., 17, 100]``; anything else exits naming ``flag``."""
    out: list[int] = []
    try:
        for part in (p for p in text.split(",") if p):
            lo, _, hi = part.partition("-")
            out.extend(range(int(lo), int(hi or lo) + 1))
    except ValueError:
        raise SystemExit(f"{flag} {text!r}: expected seeds such as 3-17,100") from None
    return out


def collides(metrics: dict[str, Any]) -> bool:
    """Whether a run collided with an obstacle or with itself."""
    return bool(metrics.get("collided") or metrics.get("self_collided"))


def run_with(controller: dict[str, Any], safety: dict[str, Any], runs: list[pf.Scenario],
             progress: bool = False) -> tuple[list[pf.Scenario], list[Any]]:
    """``runs`` (their own scene tables) with ``controller`` and ``safety``, and their results."""
    cands = [s.replace({"controller": dict(controller), "safety": dict(safety)}) for s in runs]
    return cands, pf.simulate_batch(cands, progress=progress)


def collided(runs: list[pf.Scenario], controller: dict[str, Any], safety: dict[str, Any],
             progress: bool = False) -> list[pf.Scenario]:
    """The scenes of ``runs`` (with their own tables) where ``controller`` with ``safety``
    collides or self-collides."""
    _, res = run_with(controller, safety, runs, progress)
    return [s for s, r in zip(runs, res) if collides(r.metrics)]


def grid(seeds: list[int], families: tuple[str, ...], bands: list[tuple[float, float]],
         count: int) -> list[pf.Scenario]:
    """The first ``count`` scenes of each seed, family and speed band, in that order."""
    return [s for seed in seeds for f in families for band in bands
            for s in scenes((f,), count, seed, band, BASE)]


def mine(families: tuple[str, ...], bands: list[tuple[float, float]], seeds: list[int],
         count: int, controller: dict[str, Any], safety: dict[str, Any]) -> tuple[list[pf.Scenario], int]:
    """The scenes among the first ``count`` of each family, band and seed where
    ``controller`` with ``safety`` collides (or self-collides), as training scenes, and how
    many ran."""
    runs = grid(seeds, families, bands, count)
    return collided(runs, controller, safety, progress=True), len(runs)


def earlier_hard(run: dict[str, Any], seeds: list[int], families: tuple[str, ...],
                 bands: list[tuple[float, float]], count: int) -> list[pf.Scenario]:
    """An earlier run's hard scenes: its ``hard`` scenario tables; from a run written before
    those (``hard_scenes`` names alone, mined with the defaults), the scenes of those names
    among ``seeds``, ``families``, ``bands`` (the first ``count``) where the defaults collide."""
    if "hard" in run:
        return [pf.Scenario.from_dict(h["scenario"], source=h["name"]) for h in run["hard"]]
    names = set(run["hard_scenes"])
    return collided([s for s in grid(seeds, families, bands, count) if s.source in names], BASE, {})


def identity(scene: pf.Scenario) -> tuple[str, str]:
    """A scene's name and whole table: a hard scene mined again is the same scene."""
    return scene.source, json.dumps(scene.to_dict(), sort_keys=True)


def with_new(hard: list[pf.Scenario], new: list[pf.Scenario]) -> list[pf.Scenario]:
    """``hard`` followed by the scenes of ``new`` not already in it (by :func:`identity`)."""
    known = {identity(s) for s in hard}
    return hard + [s for s in new if identity(s) not in known]


def with_bounds(space: dict[str, Any], text: str) -> dict[str, Any]:
    """``space`` with the bounds of ``text`` (a JSON object of dotted keys, each already in
    ``space``) in place of its own; the tuner checks the bounds themselves."""
    if not text:
        return space
    try:
        given = json.loads(text)
    except json.JSONDecodeError as e:
        raise SystemExit(f"--bounds {text!r}: not JSON ({e})") from None
    if not isinstance(given, dict):
        raise SystemExit(f"--bounds {text!r}: expected a JSON object of dotted keys")
    unknown = sorted(set(given) - set(space))
    if unknown:
        raise SystemExit(f"--bounds: {', '.join(map(repr, unknown))} not in the space ({', '.join(space)})")
    bad = [k for k, v in given.items() if not isinstance(v, list) or not v]
    if bad:
        raise SystemExit(f"--bounds: {bad[0]!r} = {given[bad[0]]!r}: expected [lo, hi] or [[lo, hi], ...] per joint")
    return {**space, **{k: [tuple(b) for b in v] if isinstance(v[0], list) else tuple(v)
                        for k, v in given.items()}}


def split(best: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """A candidate's dotted keys as the preset's ``[controller]`` table and a ``[safety]``
    table."""
    return ({**BASE, **{k.split(".", 1)[1]: v for k, v in best.items() if k.startswith("controller.")}},
            {k.split(".", 1)[1]: v for k, v in best.items() if k.startswith("safety.")})


def evaluate(controller: dict[str, Any], safety: dict[str, Any], runs: list[pf.Scenario]) -> dict[str, Any]:
    """The summary of ``controller`` with ``safety`` on ``runs`` (their own scene tables)."""
    cands, res = run_with(controller, safety, runs)
    ms = [{**r.metrics, "duration": s.sim["duration"]} for r, s in zip(res, cands)]
    out = {k: v for k, v in summarize(ms).items() if k != "max_time"}
    out["collisions"] = sum(1 for m in ms if collides(m))
    out["successes"] = sum(1 for m in ms if m.get("success"))
    return out


def near_share(metrics: list[dict[str, Any]], near: float) -> float:
    """The share of runs that did not collide but whose smallest clearance fell below
    ``near`` (m)."""
    return sum(1 for m in metrics if not collides(m)
               and float(m.get("min_clearance") or 0.0) < near) / len(metrics)


def near_miss_objective(near: float) -> Any:
    """The default objective plus a tenth of a collision for each run that did not collide
    but whose smallest clearance fell below ``near`` (m)."""

    def objective(metrics: list[dict[str, Any]], params: Any = None) -> float:
        return default_objective(metrics) + 1e3 * near_share(metrics, near)

    return objective


def clearance_objective(near: float) -> Any:
    """Collisions, then success, then the share of runs that did not collide but came
    within ``near`` (m) of an obstacle, then time: ``1e7 collision_rate + 1e4 (1 -
    success_rate) + 10 near_share + 1e-2 mean_time / max_time``, lexicographic for up to
    1,000 scenes (each step of one run in a term outweighs the whole of the next)."""

    def objective(metrics: list[dict[str, Any]], params: Any = None) -> float:
        s = summarize(metrics)
        return float(1e7 * s["collision_rate"] + 1e4 * (1.0 - s["success_rate"])
                     + 10.0 * near_share(metrics, near) + 1e-2 * s["mean_time"] / s["max_time"])

    return objective


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--train", type=int, default=40)
    ap.add_argument("--eval", type=int, default=100)
    ap.add_argument("--budget", type=int, default=120)
    ap.add_argument("--out", default="docs/img")
    ap.add_argument("--families", default=",".join(MOVING))
    ap.add_argument("--near", type=float, default=0.0)
    ap.add_argument("--clearance", type=float, default=0.0)
    ap.add_argument("--space", choices=("all", "gains"), default="all",
                    help="all: gains and the filter's settings; gains: the [controller] keys alone")
    ap.add_argument("--speed", default="0.1:0.4", help="movers' speeds of the training scenes, LO:HI m/s")
    ap.add_argument("--eval-seeds", default="1,3", help="suite seeds of the held-out sets, comma-separated")
    ap.add_argument("--mine-seeds", default="", help="suite seeds to mine hard training scenes from, e.g. 3-17")
    ap.add_argument("--mine-families", default="two_movers")
    ap.add_argument("--mine-bands", default="0.1:0.4,0.4:0.6", help="movers' speed bands to mine, LO:HI,...")
    ap.add_argument("--mine-count", type=int, default=100)
    ap.add_argument("--start-from", default="", help="an earlier run's JSON: start from its best, mine with it; "
                    "'untuned': start from the preset's defaults before round 3 (the paper's gains)")
    ap.add_argument("--hard-from", default="", help="an earlier run's JSON: its hard scenes join the training set "
                    "(no mining needed)")
    ap.add_argument("--seed", type=int, default=0, help="the tuner's seed (pf.tune's seed)")
    ap.add_argument("--bounds", default="", help="JSON object: new bounds for some of the space's keys, "
                    "e.g. '{\"controller.kd\": [[8, 20], [15, 40]]}'")
    a = ap.parse_args()
    eval_seeds = parse_seeds(a.eval_seeds, "--eval-seeds")
    mine_seeds = parse_seeds(a.mine_seeds, "--mine-seeds")
    if not eval_seeds or 2 in eval_seeds:
        raise SystemExit(f"--eval-seeds {a.eval_seeds!r}: give at least one seed, and not 2 (the training seed)")
    if set(eval_seeds) & set(mine_seeds):
        raise SystemExit(f"--eval-seeds {a.eval_seeds!r} and --mine-seeds {a.mine_seeds!r} share seeds: "
                         "held-out scenes would be trained on")
    families = tuple(f for f in a.families.split(",") if f)
    out = out_dir(a.out)
    if a.near > 0 and a.clearance > 0:
        raise SystemExit("--near and --clearance are two objectives: give one")
    train_speed = parse_speed(a.speed)
    train = scenes(families, a.train, 2, train_speed, BASE)
    space = SPACE if a.space == "all" else {k: v for k, v in SPACE.items() if k.startswith("controller.")}
    space = with_bounds(space, a.bounds)
    untuned = a.start_from == "untuned"
    earlier = json.loads(open(a.start_from).read()) if a.start_from and not untuned else None
    # The start as dotted keys (--start-from's best, or the untuned set's tables), None for
    # the preset as it ships.
    start_best = (earlier["best"] if earlier
                  else {f"{table}.{k}": v for table, keys in ROBUST_UNTUNED.items() for k, v in keys.items()
                        if not (table == "controller" and k in BASE)} if untuned else None)
    start_controller, start_safety = split(start_best) if start_best is not None else (BASE, {})
    mine_families = tuple(f for f in a.mine_families.split(",") if f)
    mine_bands = [parse_speed(b) for b in a.mine_bands.split(",") if b]
    t_mine = time.perf_counter()
    hard = earlier_hard(earlier, mine_seeds, mine_families, mine_bands, a.mine_count) if earlier else []
    if earlier and set(eval_seeds) & set(earlier.get("mine_seeds", mine_seeds)):
        raise SystemExit(f"--eval-seeds {a.eval_seeds!r}: {a.start_from} mined some of them")
    given = json.loads(open(a.hard_from).read()) if a.hard_from else None
    if given is not None:
        if "hard" not in given:
            raise SystemExit(f"--hard-from {a.hard_from}: the file has no 'hard' scenario tables")
        if set(eval_seeds) & set(given.get("mine_seeds", [])):
            raise SystemExit(f"--eval-seeds {a.eval_seeds!r}: {a.hard_from} mined some of them")
        hard = with_new(hard, earlier_hard(given, [], (), [], 0))
    mined = 0
    if mine_seeds:
        new, mined = mine(mine_families, mine_bands, mine_seeds, a.mine_count, start_controller, start_safety)
        hard = with_new(hard, new)
    train += hard
    mine_wall = time.perf_counter() - t_mine
    t0 = time.perf_counter()
    if start_best is not None:
        start = {k: v for k, v in start_best.items() if k in space}
    else:
        # Start from the preset and the filter as they ship (the filter's keys are not in the
        # scene's controller, so the tuner would start them at the box centre): the settings a
        # run of the preset uses (Scenario.safety, its defaults filled in).
        shipped = train[0].safety or {}
        start = {f"safety.{k}": float(shipped[k]) for k in ("k0", "k1", "margin", "sweep_time", "evasion_horizon")
                 if f"safety.{k}" in space}
    objective = (near_miss_objective(a.near) if a.near > 0
                 else clearance_objective(a.clearance) if a.clearance > 0 else None)
    r = tune(space, train, objective=objective, budget=a.budget, seed=a.seed, base=BASE, start=start, progress=True)
    wall = time.perf_counter() - t0
    write_tune_outputs(r, out, "tune_suite")
    best = r.best_params
    tuned_controller, tuned_safety = split(best)
    sets: dict[str, list[pf.Scenario]] = {}
    for seed in eval_seeds:
        for f in MOVING:
            sets[f"{f}, seed {seed}, 0.1-0.4 m/s"] = scenes((f,), a.eval, seed, (0.1, 0.4), BASE)
    first = eval_seeds[0]
    for f in MOVING:
        sets[f"{f}, seed {first}, 0.4-0.6 m/s"] = scenes((f,), a.eval, first, (0.4, 0.6), BASE)
    for f in STATIC:
        sets[f"{f}, seed {first}"] = scenes((f,), a.eval, first, (0.1, 0.4), BASE)
    sets["Case 2 (paper arm)"] = [pf.paper_scenario("2").replace({"sim.record": False})]
    t1 = time.perf_counter()
    # "default": the run's start (the preset's defaults, or --start-from's best).
    table = {name: {"default": evaluate(start_controller, start_safety, runs),
                    "tuned": evaluate(tuned_controller, tuned_safety, runs)}
             for name, runs in sets.items()}
    eval_wall = time.perf_counter() - t1
    res = {
        "tune_wall_s": wall, "eval_wall_s": eval_wall, "mine_wall_s": mine_wall, "mined_runs": mined,
        "hard_scenes": [s.source for s in hard],
        # The chain's mined seeds (this run's and its --start-from's), so a later round started
        # from this file refuses held-out seeds any round trained on.
        "mine_seeds": sorted(set(mine_seeds) | set(earlier.get("mine_seeds", []) if earlier else [])
                             | set(given.get("mine_seeds", []) if given else [])),
        "hard_from": a.hard_from,
        "hard": [{"name": s.source, "scenario": s.to_dict()} for s in hard],
        "mine_families": list(mine_families), "mine_bands": [list(b) for b in mine_bands],
        "mine_count": a.mine_count, "start_from": a.start_from, "candidates": len(r.rows), "train_scenes": len(train),
        "train_families": list(families), "train_speed": list(train_speed), "near": a.near,
        "clearance": a.clearance, "space": a.space, "bounds": a.bounds, "seed": a.seed, "eval_seeds": eval_seeds,
        "best": best, "tuned_controller": tuned_controller, "tuned_safety": tuned_safety,
        "train": train_summary(r, "default"),
        "held_out": table,
    }
    (out / "tune_suite.json").write_text(json.dumps(res, indent=1, default=float))
    if mine_seeds:
        print(f"mining: {len(hard)} hard scenes of {mined} in {mine_wall:.0f} s")
    print(f"tuning: {len(r.rows)} candidates x {len(train)} scenes in {wall:.0f} s; evaluation {eval_wall:.0f} s")
    print("| scenes | n | default: success / collisions | tuned: success / collisions |")
    print("|---|---:|---:|---:|")
    for name, row in table.items():
        d, t = row["default"], row["tuned"]
        print(f"| {name} | {d['runs']} | {d['successes']} / {d['collisions']} | {t['successes']} / {t['collisions']} |")
    print("tuned:", json.dumps(best))


if __name__ == "__main__":
    main()
