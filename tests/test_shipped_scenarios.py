"""The scenario files shipped inside the package are copies of the repository's."""

import pytest

import pyfuzzy as pf


def test_shipped_copies_equal_repository_files(repo_root):
    repo = repo_root / "scenarios"
    if not repo.is_dir():
        pytest.skip("not run from a source checkout")
    shipped = pf.shipped_scenarios()
    assert {"paper_case1a", "paper_case1b", "paper_case2"} <= set(shipped)
    for name, path in shipped.items():
        original = repo / f"{name}.toml"
        assert original.is_file(), f"{name}.toml is shipped but not in scenarios/"
        assert path.read_bytes() == original.read_bytes(), f"{name}.toml differs from scenarios/"
    for case, file in pf.PAPER_CASES.items():
        assert pf.paper_scenario_path(case).name == file
        assert (repo / file).read_bytes() == pf.paper_scenario_path(case).read_bytes()


@pytest.mark.parametrize("name", ["paper_case1a", "paper_case1b", "paper_case2", "free_space"])
def test_repository_scenarios_load(repo_root, name):
    path = repo_root / "scenarios" / f"{name}.toml"
    if not path.is_file():
        pytest.skip("not run from a source checkout")
    s = pf.load_scenario(path)
    assert s.name == name
    assert s.source == str(path)
