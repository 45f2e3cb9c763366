"""Hostile input, huge requests and Ctrl-C (issue 17): every reproducer runs in its own
Python process with a memory cap (``RLIMIT_AS``) and a time limit, since the failure modes
being guarded against are crashes (segfaults, aborts), runaway memory and hangs.

Each test names the issue item it guards. A reproducer prints one line that the test
checks; a crash, a MemoryError, an abort or a timeout fails the test.
"""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

#: Address-space cap of every reproducer (the interpreter, numpy and the wheel need about
#: 0.5 GB of it; the rest is what the reproducer may allocate).
MEMORY_CAP = 1536 * 1024 * 1024
#: Wall-clock limit of every reproducer (seconds).
TIME_LIMIT = 60.0


def _cap_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))
    # A shell without job control starts background jobs with SIGINT ignored, and Python
    # keeps an ignored SIGINT ignored (no KeyboardInterrupt): the Ctrl-C tests must not
    # depend on how the test run itself was started.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    return env


def run_capped(args: list[str], timeout: float = TIME_LIMIT, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Runs ``args`` under the memory cap and the time limit (a timeout fails the test)."""
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=timeout,
                              preexec_fn=_cap_memory, env=_env(), cwd=cwd)
    except subprocess.TimeoutExpired:
        pytest.fail(f"timed out after {timeout} s: {args}")


def reproduce(code: str, timeout: float = TIME_LIMIT) -> str:
    """Runs ``code`` (after ``import pyfuzzy as pf``) in a capped subprocess; returns its
    stdout, failing on a non-zero exit (a crash, an abort, an uncaught exception)."""
    src = "import pyfuzzy as pf\nimport numpy as np\n" + textwrap.dedent(code)
    p = run_capped([sys.executable, "-c", src], timeout=timeout)
    assert p.returncode == 0, f"exit {p.returncode}\nstdout: {p.stdout[-2000:]}\nstderr: {p.stderr[-2000:]}"
    return p.stdout.strip()


#: Prints the class, kind and param of the exception `call()` raises (or "returned").
EXPECT = """
def refusal(call):
    try:
        call()
    except pf.PyfuzzyError as e:
        print(type(e).__name__, e.kind, e.param, e.value is not None)
        return
    print("returned")
"""


def refusal(expr: str, timeout: float = TIME_LIMIT) -> list[str]:
    return reproduce(EXPECT + f"refusal(lambda: {expr})\n", timeout=timeout).split()


# -- item 1: unbounded recursion -------------------------------------------------------------

def test_item1_self_containing_list_is_a_scenario_error() -> None:
    out = reproduce(EXPECT + """
d = {"obstacles": []}
d["obstacles"].append(d["obstacles"])
refusal(lambda: pf.scenario_from_dict(d))
""")
    assert out.startswith("ScenarioError Parse obstacles[0]"), out


def test_item1_list_nested_50000_deep_is_a_scenario_error() -> None:
    out = reproduce(EXPECT + """
x = []
for _ in range(50_000):
    x = [x]
refusal(lambda: pf.scenario_from_dict({"obstacles": x}))
""")
    assert out.startswith("ScenarioError Parse obstacles[0]"), out


def test_item1_toml_nested_10000_deep_names_the_file(tmp_path: Path) -> None:
    f = tmp_path / "deep.toml"
    f.write_text("x = " + "[" * 10_000 + "]" * 10_000 + "\n")
    out = reproduce(f"""
try:
    pf.load_scenario({str(f)!r})
except pf.ScenarioError as e:
    print(type(e).__name__, {str(f)!r} in str(e))
""")
    assert out == "ScenarioError True", out
    p = run_capped([sys.executable, "-m", "pyfuzzy", "run", str(f)])
    assert p.returncode == 2 and "Traceback" not in p.stderr and str(f) in p.stderr, p.stderr


# -- item 2: unbounded work from harmonic settings -------------------------------------------

@pytest.mark.parametrize("half", [20.0, 1000.0])
def test_item2_wide_harmonic_domain_is_refused_naming_the_panel_limit(half: float) -> None:
    t = time.perf_counter()
    out = reproduce(EXPECT + f"""
s = pf.paper_scenario("1a").to_dict()
s["controller"] = {{"kind": "harmonic", "domain": {{"lo": [-{half}, -{half}], "hi": [{half}, {half}]}}}}
refusal(lambda: pf.simulate(pf.scenario_from_dict(s)))
""")
    assert out.split()[:3] == ["ScenarioError", "Invalid", "controller.panels"], out
    assert time.perf_counter() - t < 20.0


def test_item2_wide_harmonic_domain_through_the_cli(tmp_path: Path) -> None:
    f = tmp_path / "wide.toml"
    reproduce(f"""
s = pf.paper_scenario("1a").to_dict()
s["controller"] = {{"kind": "harmonic", "domain": {{"lo": [-1000.0, -1000.0], "hi": [1000.0, 1000.0]}}}}
pf.save_scenario(pf.Scenario.from_dict(s), {str(f)!r})
""")
    p = run_capped([sys.executable, "-m", "pyfuzzy", "run", str(f)])
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1, p.stderr
    assert "controller.panels" in p.stderr, p.stderr


# -- item 5: panics and aborts on huge sizes -------------------------------------------------

@pytest.mark.parametrize("obstacles, cls", [
    ("(2**64 - 1, 2**64 - 1)", "InputError"),
    ("(10**8, 10**8)", "InputError"),
    ("(2**70, 2**70)", "InputError"),
])
def test_item5_huge_obstacle_counts_are_refused(obstacles: str, cls: str) -> None:
    out = refusal(f"pf.random_scene(1, obstacles={obstacles})")
    assert out[:3] == [cls, "Input", "obstacles[0]"], out


def test_item5_huge_broadcast_is_refused_before_allocating() -> None:
    out = refusal("pf.TwoLinkArm.paper().coriolis_matrix(np.zeros((30000, 1, 2)), np.zeros((1, 30000, 2)))")
    assert out[:2] == ["InputError", "Input"] and out[3] == "True", out


# -- item 6: quadratic random_scene search ---------------------------------------------------

def test_item6_hopeless_search_is_linear_in_max_attempts() -> None:
    t = time.perf_counter()
    out = refusal("pf.random_scene(1, q_range=((0, 0), (3.1, 3.14)), min_goal_distance=100.0, "
                  "max_attempts=10**6, obstacles=(0, 0))", timeout=30)
    assert out[0] == "ScenarioError", out  # a folded start: refused, after bounded work
    assert time.perf_counter() - t < 30.0


def test_item6_max_attempts_beyond_the_bound_is_refused() -> None:
    out = refusal("pf.random_scene(1, max_attempts=10**7)")
    assert out[:3] == ["InputError", "Input", "max_attempts"], out


# -- item 11: the CLI checks its outputs first -----------------------------------------------

def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return run_capped([sys.executable, "-m", "pyfuzzy", *args])


@pytest.mark.parametrize("option", ["--plot", "--workspace", "--gif"])
def test_item11_run_with_an_unwritable_output_fails_first(option: str, tmp_path: Path) -> None:
    src = Path(__file__).resolve().parent.parent / "scenarios" / "paper_case1a.toml"
    t = time.perf_counter()
    p = _cli("run", str(src), option, str(tmp_path / "missing" / "out.png"))
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1 and option in p.stderr, p.stderr
    assert time.perf_counter() - t < 10.0


def test_item11_sweep_with_an_unwritable_csv_fails_before_the_sweep(tmp_path: Path) -> None:
    t = time.perf_counter()
    p = _cli("sweep", "--count", "100000", "--no-progress", "--csv", str(tmp_path / "missing" / "x.csv"))
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1, p.stderr
    assert time.perf_counter() - t < 10.0


def test_item11_reproduce_into_an_unwritable_directory_fails_first(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    p = _cli("reproduce", "--no-gif", "--out", str(blocker / "out"))
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1 and "--out" in p.stderr, p.stderr


def test_item11_surface_png_unwritable(tmp_path: Path) -> None:
    p = _cli("surface", "--png", str(tmp_path / "missing" / "s.png"))
    assert p.returncode == 2 and "Traceback" not in p.stderr and "--png" in p.stderr, p.stderr


# -- item 4: sweeps stream their rows and keep no trajectory ---------------------------------

def test_item4_sweep_streams_rows_and_memory_does_not_grow_with_count(tmp_path: Path) -> None:
    # 2,000 scenes of 5 s kept with their trajectories (0.9 MB each) needed about 2 GB; streamed with
    # recording off they fit the cap with room to spare.
    csv_path = tmp_path / "sweep.csv"
    p = _cli("sweep", "--count", "2000", "--duration", "5", "--no-progress", "--csv", str(csv_path))
    assert p.returncode == 0, p.stderr[-2000:]
    lines = csv_path.read_text().splitlines()
    assert len(lines) == 2001 and lines[0].startswith("seed,"), len(lines)


# -- item 3: recording is bounded --------------------------------------------------------------

def test_item3_a_recording_beyond_the_row_bound_is_refused_before_the_run() -> None:
    # duration = 1e5 s at 1 kHz with the default recording needed about 18 GB and aborted.
    out = reproduce(EXPECT + """
s = pf.paper_scenario("2").to_dict()
s["sim"] = dict(s.get("sim", {}), duration=1e5)
refusal(lambda: pf.simulate(pf.scenario_from_dict(s)))
try:
    pf.scenario_from_dict(s)
except pf.ScenarioError as e:
    print("bytes" in str(e) and "18400000368" in str(e))
""")
    assert out.splitlines()[0].split()[:3] == ["ScenarioError", "Invalid", "sim.record"], out
    assert out.splitlines()[1] == "True", out


def test_item3_the_same_run_without_recording_is_accepted() -> None:
    out = reproduce("""
s = pf.paper_scenario("2").to_dict()
s["sim"] = dict(s.get("sim", {}), duration=1e5, record=False)
print(pf.scenario_from_dict(s).sim["duration"])
""")
    assert out == "100000.0", out


# -- item 7: Ctrl-C ----------------------------------------------------------------------------

#: A run of about a minute or more (no stop rule fires), started after "ready".
LONG_RUN = r'''
import sys
import pyfuzzy as pf
s = pf.paper_scenario("2").to_dict()
s["sim"] = dict(s.get("sim", {}), duration=30000.0, record=False, stop_on_settle=False,
                stop_on_stall=False, stop_on_collision=False)
scn = pf.scenario_from_dict(s)
print("ready", flush=True)
try:
    if sys.argv[1] == "simulate":
        pf.simulate(scn)
    else:
        pf.simulate_batch([scn] * 4, threads=2, progress=False)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(0)
print("finished", flush=True)
'''


def sigint_latency(args: list[str]) -> tuple[float, int, str]:
    """Seconds from SIGINT to the exit of a process that printed "ready" first."""
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=_cap_memory, env=_env())
    try:
        assert p.stdout is not None
        assert p.stdout.readline().strip() == "ready"
        time.sleep(0.3)
        t = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=20)
        return time.perf_counter() - t, p.returncode, out.strip() + err
    finally:
        p.kill()


@pytest.mark.parametrize("mode", ["simulate", "batch"])
def test_item7_ctrl_c_stops_a_long_run_within_a_fraction_of_a_second(mode: str) -> None:
    latency, code, out = sigint_latency([sys.executable, "-c", LONG_RUN, mode])
    assert code == 0 and out.startswith("KeyboardInterrupt"), (code, out)
    assert "panic" not in out.lower()
    assert latency < 0.5, latency


def test_item7_pyfuzzy_run_exits_130_on_ctrl_c(tmp_path: Path) -> None:
    import pyfuzzy as pf

    s = pf.paper_scenario("2").to_dict()
    s["sim"] = dict(s.get("sim", {}), duration=30000.0, record=False, stop_on_settle=False,
                    stop_on_stall=False, stop_on_collision=False)
    f = pf.save_scenario(pf.scenario_from_dict(s), tmp_path / "long.toml")
    wrapper = ("import sys\nimport pyfuzzy.cli as c\nprint('ready', flush=True)\n"
               "sys.exit(c.main(['run', sys.argv[1]]))\n")
    latency, code, out = sigint_latency([sys.executable, "-c", wrapper, str(f)])
    assert code == 130, (code, out)
    assert "Traceback" not in out and "interrupted" in out, out
    assert latency < 0.5, latency


# -- item 8: collisions the checks could not follow are refused up front ------------------------

def _case1a_with(**changes: object) -> str:
    return EXPECT + f"""
s = pf.paper_scenario("1a").to_dict()
changes = {changes!r}
if "motion" in changes:
    s["obstacles"][0]["motion"] = changes["motion"]
if "arm" in changes:
    s["arm"] = changes["arm"]
if "limits" in changes:
    s["limits"] = changes["limits"]
if "goal" in changes:
    s["goal"] = changes["goal"]
refusal(lambda: pf.simulate(pf.scenario_from_dict(s)))
"""


@pytest.mark.parametrize("motion", [
    {"kind": "constant_velocity", "velocity": [1e6, 0.0]},  # crosses link 1 between checks
    {"kind": "waypoints", "times": [0.0, 1e-9], "points": [[1.3, 0.5], [-1.3, 0.5]]},  # 1 ns jump
])
def test_item8_obstacles_faster_than_the_checks_are_refused(motion: dict) -> None:
    out = reproduce(_case1a_with(motion=motion)).split()
    assert out[:3] == ["ScenarioError", "Invalid", "obstacles[0].motion"], out


def test_item8_an_arm_spinning_faster_than_the_checks_stops_as_too_fast() -> None:
    # 6.45e6 rad/s about joint 1 through a disk on link 1's circle: 1,024 checks per substep
    # alias to nearly the same angle and the run used to end at its time limit with no
    # collision logged (main before this fix: stop_reason "time_limit", 0 collisions).
    out = reproduce('''
s = pf.paper_scenario("1a").to_dict()
s["controller"] = {"kind": "pd_gravity", "kp": [0.0, 0.0]}
s["sim"] = dict(s.get("sim", {}), duration=0.001, detect_self_collision=False)
s["obstacles"] = [{"shape": "disk", "center": [0.0, 0.5], "radius": 0.02}]
s["start"] = {"q": [0.0, 0.0], "qdot": [6451973.244147157, 0.0]}
r = pf.simulate(pf.scenario_from_dict(s))
m = r.metrics
print(m["stop_reason"], m["success"], m["stop"]["travel"] > 1024 * 0.05,
      bool(np.isfinite(r.final_q).all()), r.final_q.tolist() == [0.0, 0.0])
''')
    assert out == "too_fast False True True True", out


def test_item8_absurd_link_lengths_are_refused() -> None:
    out = reproduce(_case1a_with(arm={"lengths": [1e155, 1e155]})).split()
    assert out[:3] == ["ScenarioError", "Invalid", "arm.lengths[0]"], out


# -- item 9: no NaN from finite inputs ------------------------------------------------------

def test_item9_a_huge_step_is_refused_not_nan() -> None:
    out = refusal("pf.TwoLinkArm.paper().step([0.0, 0.0], [0.0, 0.0], [1.0, 1.0], 1e200)")
    assert out == ["InputError", "Input", "h", "True"], out


def test_item9_circular_motion_beyond_the_bound_is_refused() -> None:
    out = reproduce(_case1a_with(motion={"kind": "circular", "center": [0.0, 0.0], "radius": 1.0,
                                         "angular_velocity": 1e308})).split()
    assert out[:3] == ["ScenarioError", "Invalid", "obstacles[0].motion.angular_velocity"], out


def test_item9_a_goal_at_1e200_rad_is_refused() -> None:
    out = reproduce(_case1a_with(goal={"q": [1e200, 0.3]})).split()
    assert out[:3] == ["ScenarioError", "Invalid", "goal.q[0]"], out


def test_item9_a_diverged_run_has_no_nan_metric() -> None:
    out = reproduce("""
import math
s = pf.paper_scenario("2").to_dict()
s["controller"] = {"kind": "pd_gravity", "kp": [1e150, 1e150]}
s["sim"] = dict(s.get("sim", {}), duration=1.0)
m = pf.simulate(pf.scenario_from_dict(s)).metrics
def nans(v):
    if isinstance(v, float):
        return v != v
    if isinstance(v, dict):
        return any(nans(x) for x in v.values())
    if isinstance(v, list):
        return any(nans(x) for x in v)
    return False
print(m["stop_reason"], nans(m))
r = pf.simulate(pf.scenario_from_dict(s))
finite = all(bool(np.isfinite(getattr(r, c)).all()) for c in ("final_q", "final_qdot", "q", "qdot", "tau", "e"))
fe = r.metrics["final_error"]
print(finite, fe is None or math.isfinite(fe))
""")
    # Before the fix: final_q and final_qdot were inf/NaN and the last row non-finite.
    assert out.splitlines() == ["diverged False", "True True"], out


# -- item 10: every refusal is a documented class with param (and value) -------------------

@pytest.mark.parametrize("expr, cls, param", [
    ("pf.TwoLinkArm.paper().link_clearances((0, 0), [], t='x')", "InputTypeError", "t"),
    ("pf.TwoLinkArm.paper().tip_clearance((0, 0), [], t=10**400)", "InputError", "t"),
    ("pf.TwoLinkArm.paper().sense((0, 0), [], sensing_range='far')", "InputTypeError", "sensing_range"),
    ("pf.Disk((0, 0), True)", "InputTypeError", "radius"),
    ("pf.Motion.circular((0, 0), 1.0, 10**400)", "InputError", "angular_velocity"),
    ("pf.TwoLinkArm.paper().point_on_link((0, 0), 2**70, 0.5)", "InputError", "link"),
    ("pf.TwoLinkArm.paper().mass_matrix([True, False])", "InputTypeError", "q[0]"),
])
def test_item10_float_arguments_are_typed_errors_with_param_and_value(expr: str, cls: str,
                                                                      param: str) -> None:
    # Before the fix: PyO3's plain TypeError / OverflowError (no param, no value), and
    # [True, False] was read as (1.0, 0.0).
    out = refusal(expr)
    assert out == [cls, "Input" if cls == "InputError" else "Type", param, "True"], out


def test_item10_bool_is_not_a_number() -> None:
    out = refusal("pf.random_scene(1, box_probability=True)")
    assert out[:3] == ["InputTypeError", "Type", "box_probability"], out


def test_item10_unknown_integrator_names_the_argument() -> None:
    out = reproduce(EXPECT + """
try:
    pf.TwoLinkArm.paper().step([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], 0.001, integrator="bogus")
except pf.ArmError as e:
    print(e.param, "nan" not in str(e).lower(), "bogus" in str(e))
""")
    assert out == "integrator True True", out


def test_item10_start_outside_the_q2_limits_is_refused() -> None:
    out = reproduce(_case1a_with(limits={"q2": {"min": -1.0, "max": 0.1}})).split()
    assert out[:3] == ["ScenarioError", "Invalid", "start.q[1]"], out


def test_item10_shape_errors_fill_param() -> None:
    out = refusal("pf.TwoLinkArm.paper().mass_matrix(np.zeros((3, 3)))")
    assert out[:3] == ["InputError", "Input", "q"], out


@pytest.mark.parametrize("count, cls", [("x", "InputTypeError"), (True, "InputTypeError"),
                                        (2.0, "InputTypeError"), (-5, "InputError"),
                                        ("-10**400", "InputError")])
def test_item10_the_scenes_helper_names_its_count(count: object, cls: str) -> None:
    arg = count if isinstance(count, str) and count.startswith("-10") else repr(count)
    out = refusal(f"__import__('pyfuzzy.sweep').sweep.random_scenes({arg})")
    assert out[:1] == [cls] and out[2] == "count", out
