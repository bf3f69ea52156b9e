"""Fixtures shared by the beam-model tests: every original-binary reference case simulated once per path."""

import pytest

from mjshift.reference import load_reference
from mjshift.simulate import beam

REFERENCE = load_reference()  # shipped with the package (mjshift/data/voxelyze_reference.json)


@pytest.fixture(scope="session")
def reference_outcomes():
    """outcomes(fast) -> one Outcome per reference case, in file order (full 4.4 s runs batched per physics), in
    the compiled model (fast=True) or the numpy one; each path is simulated once per test session."""
    cache = {}

    def outcomes(fast: bool) -> list:
        if fast not in cache:
            groups = {}
            for index, case in enumerate(REFERENCE):
                groups.setdefault(case.physics, []).append(index)
            found = [None] * len(REFERENCE)
            for physics, indices in groups.items():
                robots = [REFERENCE[i].robot for i in indices]
                for index, outcome in zip(indices, beam.evaluate(robots, physics, fast=fast)):
                    found[index] = outcome
            cache[fast] = found
        return cache[fast]

    return outcomes
