"""The smoke campaign, run once per test session, and small helpers shared by the campaign tests."""

from dataclasses import replace

import pytest

from mjshift.campaign import SMOKE, run_campaign


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The whole SMOKE campaign (56 runs: every scenario, all three options, 2 controllers), run once."""
    directory = tmp_path_factory.mktemp("smoke")
    lines = []
    summary = run_campaign(directory, SMOKE, nthread=2, report=lines.append)
    return directory, summary, lines


@pytest.fixture
def tiny():
    """A cheap subset of SMOKE: its pretraining, one body, shape and both recovery, and the size effect; its runs
    have SMOKE's seeds, so they must equal the smoke campaign's runs of the same paths."""
    return replace(SMOKE, scenarios=("three_quarter_body",), options=("shape", "both"))
