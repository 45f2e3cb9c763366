"""The command line end to end (`pyfuzzy ...` and `python -m pyfuzzy ...`)."""

import json
import subprocess
import sys

import pytest

import pyfuzzy as pf
from pyfuzzy.cli import main

PNG = b"\x89PNG\r\n\x1a\n"


def test_reproduce_writes_figures_and_gifs(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["reproduce", "--out", str(out), "--quick"]) == 0
    for case in ("1a", "1b", "2"):
        for name in (f"case{case}_timeseries.png", f"case{case}_workspace.png"):
            data = (out / name).read_bytes()
            assert len(data) > 1000 and data.startswith(PNG), name
        gif = (out / f"case{case}.gif").read_bytes()
        assert len(gif) > 1000 and gif[:6] in (b"GIF89a", b"GIF87a")
    captured = capsys.readouterr()
    text = captured.out
    assert "success" in text and "pd_gravity" in text
    # Progress and rates: one line per case with its simulation rate, the total rate;
    # no bar, since the captured stderr is not a terminal.
    assert text.count("M ticks/s") == 3 and "cases/s" in text
    assert captured.err == ""
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["1a"]["metrics"]["success"] is True
    assert metrics["2_pd_gravity"]["metrics"]["collided"] is True


def test_run_json_and_plots(tmp_path, capsys):
    scn = pf.paper_scenario_path("1b")
    png, gif = tmp_path / "r.png", tmp_path / "r.gif"
    assert main(["run", str(scn), "--json", "--plot", str(png), "--gif", str(gif), "--frames", "5"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["metrics"]["success"] is True and data["controller"] == "fuzzy"
    assert png.read_bytes().startswith(PNG) and gif.stat().st_size > 100
    assert main(["run", str(scn), "--check"]) == 0
    assert "final_err" in capsys.readouterr().out


def test_run_bad_scenario_exit_status(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[controller]\nkind = "fuzzy"\ngain = 3\n[start]\nq = [0.0, 0.0]\n[goal]\nq = [1.0, 0.0]\n')
    assert main(["run", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "controller" in err and "gain" in err


def test_surface(tmp_path, capsys):
    png = tmp_path / "s.png"
    assert main(["surface", "--png", str(png), "--rows", "5", "--cols", "4"]) == 0
    out = capsys.readouterr().out
    assert "BN" in out and "FR" in out
    assert png.read_bytes().startswith(PNG)
    assert main(["surface", "--Dm", "0.3", "--Df", "0.2"]) == 2


def test_python_dash_m():
    r = subprocess.run([sys.executable, "-m", "pyfuzzy", "surface", "--rows", "3", "--cols", "3"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "control surface" in r.stdout
    r = subprocess.run([sys.executable, "-m", "pyfuzzy", "run", "no/such/file.toml"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "no/such/file.toml" in r.stderr


def test_no_command_is_an_error():
    with pytest.raises(SystemExit) as info:
        main([])
    assert info.value.code != 0


# --- issue 13: --version, run options, outputs checked first, help lists what it writes


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    out = capsys.readouterr().out.strip()
    assert out == f"pyfuzzy {pf.cli.version()}" and out.split()[1][0].isdigit()


def test_run_controller_and_duration_options(capsys):
    scn = pf.paper_scenario_path("2")
    assert main(["run", str(scn), "--controller", "pd_gravity", "--duration", "2.5", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    # PD plus gravity ignores obstacles; the run is cut at the new duration unless it collides first.
    assert data["controller"] == "pd_gravity"
    assert data["metrics"]["final_time"] <= 2.5 + 1e-9
    assert main(["run", str(scn), "--duration", "1", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["controller"] == "fuzzy" and data["metrics"]["final_time"] == pytest.approx(1.0)
    assert main(["run", str(scn), "--controller", "magic"]) == 2
    err = capsys.readouterr().err
    assert "magic" in err and "controller" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv", [
    ["run", "{scn}", "--plot", "{missing}/r.png"],
    ["run", "{scn}", "--gif", "{tmp}"],
    ["sweep", "--count", "3", "--csv", "{missing}/s.csv"],
    ["surface", "--png", "{missing}/s.png"],
    ["reproduce", "--out", "{file}"],
])
def test_outputs_are_checked_before_any_work(argv, tmp_path, capsys, monkeypatch):
    # The work would fail loudly: the check must come first, as one line and exit 2.
    def no_work(*a, **k):
        raise AssertionError("work started before the output check")

    monkeypatch.setattr(pf._native, "simulate", no_work)
    monkeypatch.setattr(pf._native, "simulate_batch", no_work)
    monkeypatch.setattr(pf._native, "random_scene", no_work)
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    subs = {"scn": str(pf.paper_scenario_path("1b")), "missing": str(tmp_path / "no" / "such"),
            "tmp": str(tmp_path), "file": str(a_file / "sub")}
    assert main([a.format(**subs) for a in argv]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("error: --"), err
    assert not (tmp_path / "no").exists()


def test_every_subcommand_help_lists_what_it_writes(capsys):
    from pyfuzzy.commands import COMMANDS

    names = [c.__name__.rsplit(".", 1)[1] for c in COMMANDS]
    assert {"reproduce", "run", "surface", "sweep"} <= set(names)
    for name in names:
        with pytest.raises(SystemExit):
            main([name, "--help"])
        text = capsys.readouterr().out
        assert "writes:" in text, name
        block = text.split("writes:", 1)[1]
        assert any(w in block for w in ("PNG", "CSV", "stdout", "GIF")), (name, block)



def test_run_set_applies_dotted_overrides_after_the_controller(capsys):
    from pyfuzzy.commands.run import parse_override

    assert parse_override("controller.K=[20, 70]") == ("controller.K", [20, 70])
    assert parse_override("sim.duration = 1.5") == ("sim.duration", 1.5)
    assert parse_override("name=trial") == ("name", "trial")  # not TOML: a string
    assert parse_override('name="a=b"') == ("name", "a=b")
    scn = str(pf.paper_scenario_path("2"))
    assert main(["run", scn, "--duration", "1", "--set", "obstacles[2].motion.velocity=[0, 0.8]",
                 "--set", "controller.K=[20, 70]", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    want = pf.simulate(pf.paper_scenario("2").replace(
        {"obstacles[2].motion.velocity": [0, 0.8], "controller.K": [20, 70], "sim.duration": 1.0}))
    assert data["metrics"]["min_clearance"] == want.metrics["min_clearance"]
    # --controller first, then --set on the new table.
    assert main(["run", scn, "--duration", "1", "--controller", "pd_gravity",
                 "--set", "controller.kp=[5, 10]", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["controller"] == "pd_gravity"
    for bad, words in ((["--set", "controller.Kx=3"], ("controller.Kx", "Kx")),
                       (["--set", "obstacles[9].radius=0.1"], ("obstacles[9]",)),
                       (["--set", "nokey"], ("--set", "KEY=VALUE"))):
        assert main(["run", scn] + bad) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and all(w in err for w in words), err
