"""Shared fixtures of the pyfuzzy test suite (run from tests/ against the installed wheel)."""

from pathlib import Path

import numpy as np
import pytest

import pyfuzzy as pf

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def arm() -> pf.TwoLinkArm:
    return pf.TwoLinkArm.paper()


@pytest.fixture(scope="session")
def fis() -> pf.PaperFis:
    return pf.paper_fis(1.5, 0.05, 0.15)


@pytest.fixture(scope="session")
def paper_results() -> dict:
    """The three paper cases with the fuzzy controller, plus Case 2 with PD plus gravity."""
    out = {case: pf.simulate(pf.paper_scenario(case)) for case in ("1a", "1b", "2")}
    pd = pf.with_changes(pf.paper_scenario("2"), replace=True, controller={"kind": "pd_gravity"})
    out["2_pd"] = pf.simulate(pd)
    return out


@pytest.fixture()
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


@pytest.fixture(autouse=True)
def _close_figures():
    """Close every pyplot figure a test opened (the plotting API returns its figures open,
    for notebooks; a test session would otherwise keep them all)."""
    yield
    import sys

    plt = sys.modules.get("matplotlib.pyplot")
    if plt is not None:
        plt.close("all")
