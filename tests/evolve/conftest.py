"""Shared helpers for the evolution-layer tests: small configurations and hand-made individuals."""

import numpy as np
import pytest

from mjshift.evolve import Afpo, AfpoConfig, Encoding, Genome, Individual, Phenotype
from mjshift.evolve.mutation import minimal_network


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture
def small():
    """A small, fast AFPO set-up: population 8, phase CPPNs on the 6 x 6 x 5 grid."""
    return Afpo(AfpoConfig(population=8), Encoding("phase"))


def _individual(id_, fitness, age, parent_id=-1, variation="random"):
    return Individual(
        id=id_,
        genome=Genome(phase=minimal_network()),
        phenotype=Phenotype(phase=np.full((2, 2, 2), float(id_))),
        age=age,
        parent_id=parent_id,
        variation=variation,
        fitness=fitness,
    )


@pytest.fixture
def individual():
    """Factory individual(id, fitness, age) of hand-made evaluated individuals; genome and phenotype are
    placeholders (selection ignores them)."""
    return _individual
