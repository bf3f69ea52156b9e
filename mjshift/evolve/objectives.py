"""Cheap synthetic evaluation functions: for tests, smoke runs and benchmarks of the evolution layer.

They have the signature of the real evaluator (a list of Phenotype in, one float per phenotype out) and are
module-level, so every backend can ship them to its workers.
"""

from __future__ import annotations

import numpy as np

from mjshift.units import CM


def travelling_wave(phenotypes) -> list[float]:
    """How closely each phase field is a wave travelling along x with one wavelength across the grid.

    fitness = |mean over cells of exp(2 pi i (phi - x / nx))|, in [0, 1]: 1 exactly for phi = x / nx + c for any
    constant c (the reference-spec's travelling wave phi = x/6), near 0 for unstructured fields.

    Raises:
      ValueError: for a phenotype without a phase field.
    """
    fitness = []
    for phenotype in phenotypes:
        if phenotype.phase is None:
            raise ValueError("travelling_wave needs phenotypes with a phase field")
        nx = phenotype.phase.shape[0]
        x = np.arange(nx).reshape(nx, 1, 1) / nx
        fitness.append(float(np.abs(np.mean(np.exp(2j * np.pi * (phenotype.phase - x))))))
    return fitness


def tall_top(phenotypes) -> list[float]:
    """Mean rest size of the top layer minus that of the bottom layer, cm, in about (-1.75, 1.75).

    Maximised by 2 cm voxels on top and 0.25 cm voxels at the bottom.

    Raises:
      ValueError: for a phenotype without a rest_size field.
    """
    fitness = []
    for phenotype in phenotypes:
        if phenotype.rest_size is None:
            raise ValueError("tall_top needs phenotypes with a rest_size field")
        size = phenotype.rest_size / CM
        fitness.append(float(size[:, :, -1].mean() - size[:, :, 0].mean()))
    return fitness
