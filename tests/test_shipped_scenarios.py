"""The wheel ships every scenario file of the repository's scenarios/ (limits/ included), byte
for byte: one copy in the repository (python/pyfuzzy/scenarios is a symlink to scenarios/),
packaged by the build (pyproject.toml [tool.maturin] include)."""

import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

import pyfuzzy as pf


def _repository_files(repo_root: Path) -> dict[str, bytes]:
    root = repo_root / "scenarios"
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*.toml"))}


@pytest.fixture(scope="module")
def repo_files(repo_root) -> dict[str, bytes]:
    if not (repo_root / "scenarios").is_dir():
        pytest.skip("not run from a source checkout")
    files = _repository_files(repo_root)
    assert any(k.startswith("limits/") for k in files) and "paper_case2.toml" in files
    return files


def test_built_wheel_holds_every_repository_scenario(repo_root, repo_files):
    """Law: the wheel in target/wheels (what `make wheel` built from this tree) contains
    pyfuzzy/scenarios/<path> for every scenarios/<path>.toml, with the same bytes, and no
    other scenario file."""
    wheels = sorted((repo_root / "target" / "wheels").glob("pyfuzzy-*.whl"))
    if not wheels:
        pytest.skip("no wheel built (make wheel)")
    assert len(wheels) == 1, wheels
    with zipfile.ZipFile(wheels[0]) as z:
        prefix = "pyfuzzy/scenarios/"
        shipped = {n[len(prefix):]: z.read(n) for n in z.namelist() if n.startswith(prefix) and not n.endswith("/")}
        assert not [n for n in z.namelist() if n.startswith("scenarios/")], "scenarios outside the package"
    assert sorted(shipped) == sorted(repo_files)
    for name, data in repo_files.items():
        assert shipped[name] == data, f"{name} differs between the wheel and scenarios/"


def test_sdist_holds_every_scenario_for_a_wheel_built_from_it(repo_root, repo_files, tmp_path):
    """Law: the sdist carries every scenario as plain files at python/pyfuzzy/scenarios/
    (a wheel built from it then ships them; the checkout's symlink is not packed) and at
    scenarios/ (arm_dyn's include_str!), with the repository's bytes."""
    maturin = Path(sys.executable).parent / "maturin"
    if not maturin.exists() and not shutil.which("maturin"):
        pytest.skip("maturin not installed")
    r = subprocess.run(
        [str(maturin) if maturin.exists() else "maturin", "sdist", "-o", str(tmp_path)],
        cwd=repo_root, capture_output=True, text=True, timeout=300,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    (sdist,) = tmp_path.glob("pyfuzzy-*.tar.gz")
    with tarfile.open(sdist) as tar:
        top = tar.getnames()[0].split("/")[0]
        for prefix in ("python/pyfuzzy/scenarios/", "scenarios/"):
            members = {
                m.name[len(top) + 1 + len(prefix):]: m
                for m in tar.getmembers()
                if m.name.startswith(f"{top}/{prefix}") and m.name.endswith(".toml")
            }
            assert sorted(members) == sorted(repo_files), prefix
            for name, m in members.items():
                assert m.isfile(), f"{prefix}{name} is not a plain file"
                f = tar.extractfile(m)
                assert f is not None and f.read() == repo_files[name], f"{prefix}{name}"


def test_installed_package_lists_every_scenario(repo_files):
    """Law: pf.shipped_scenarios() lists every repository scenario by its path below
    scenarios/ without .toml, each file equal to the repository's."""
    shipped = pf.shipped_scenarios()
    assert list(shipped) == sorted(shipped)
    assert sorted(shipped) == sorted(k[: -len(".toml")] for k in repo_files)
    for name, path in shipped.items():
        assert path.read_bytes() == repo_files[name + ".toml"], name
        assert pf.load_scenario(path).name  # every shipped file loads


def test_installed_copy_is_not_the_checkout(repo_root):
    """The tests run against the installed wheel: its scenarios are files of the package,
    not this checkout's (else the comparisons above would compare a file with itself)."""
    for path in pf.shipped_scenarios().values():
        assert not path.resolve().is_relative_to((repo_root / "scenarios").resolve()), path


def test_paper_cases_are_shipped(repo_root):
    for case, file in pf.PAPER_CASES.items():
        assert pf.paper_scenario_path(case).name == file
        assert pf.paper_scenario_path(case) == pf.shipped_scenarios()[file[: -len(".toml")]]


def test_scenario_file_resolves_names_and_paths(tmp_path, monkeypatch):
    shipped = pf.shipped_scenarios()
    assert pf.scenario_file("u_trap") == shipped["u_trap"]
    assert pf.scenario_file("limits/stall_goal_near_obstacle") == shipped["limits/stall_goal_near_obstacle"]
    own = tmp_path / "u_trap"  # an existing file wins over a shipped name
    own.write_text("")
    monkeypatch.chdir(tmp_path)
    assert pf.scenario_file("u_trap") == Path("u_trap")
    assert pf.scenario_file("missing.toml") == Path("missing.toml")  # load_scenario names it
    with pytest.raises(ValueError, match=r"'no_such_scene'.*shipped: .*paper_case2"):
        pf.scenario_file("no_such_scene")


@pytest.mark.parametrize("name", ["paper_case1a", "paper_case1b", "paper_case2", "free_space"])
def test_repository_scenarios_load(repo_root, name):
    path = repo_root / "scenarios" / f"{name}.toml"
    if not path.is_file():
        pytest.skip("not run from a source checkout")
    s = pf.load_scenario(path)
    assert s.name == name
    assert s.source == str(path)
