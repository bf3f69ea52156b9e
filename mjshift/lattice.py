"""The spring lattice that holds a voxel structure together in MuJoCo.

Voxelyze joins face neighbours by beams with axial, shear, bending and torsion stiffness. Point masses joined by
axial springs alone have no shear stiffness and the lattice collapses, so the lattice adds diagonal springs:

* axial: between face neighbours, rest length 1 x the mean of the two voxels' scales;
* face diagonal: between voxels that are diagonal neighbours within a face plane and share a face neighbour
  (so an L-shaped corner of three voxels is braced, as Voxelyze's bending stiffness braces it), rest length
  sqrt(2) x the mean scale;
* body diagonal (optional): across each complete 2 x 2 x 2 cube, rest length sqrt(3) x the mean scale.

This module knows nothing about MuJoCo: it returns index arrays that the MJCF builder turns into tendons.
"""

from dataclasses import dataclass
import itertools

import numpy as np

from mjshift.structure import Structure

AXIAL, FACE_DIAGONAL, BODY_DIAGONAL = 0, 1, 2
"""Spring kinds."""


@dataclass(frozen=True, eq=False)
class Springs:
    """The springs of a structure.

    Attributes:
      pairs: (n_springs, 2) int voxel indices (voxel order of the structure), first < second in the grid scan.
      kind: (n_springs,) int, AXIAL, FACE_DIAGONAL or BODY_DIAGONAL.
      length_factor: (n_springs,) rest length in units of the two voxels' mean scale (1, sqrt 2 or sqrt 3).
    """

    pairs: np.ndarray
    kind: np.ndarray
    length_factor: np.ndarray

    def __len__(self) -> int:
        return len(self.kind)

    def rest_lengths(self, scale: np.ndarray) -> np.ndarray:
        """(..., n_springs) rest lengths, m, from (..., n_voxels) voxel scales, m."""
        i, j = self.pairs.T
        return 0.5 * self.length_factor * (scale[..., i] + scale[..., j])


def _index_grid(structure: Structure) -> np.ndarray:
    """(nx, ny, nz) int: voxel index at each cell, -1 where empty; padded by one empty cell on each side."""
    index = np.full(tuple(n + 2 for n in structure.shape), -1, dtype=int)
    x, y, z = structure.coords.T
    index[x + 1, y + 1, z + 1] = np.arange(structure.n_voxels)
    return index


def springs(structure: Structure, body_diagonals: bool = False) -> Springs:
    """The axial and diagonal springs of a structure (see the module docstring)."""
    index = _index_grid(structure)
    coords = structure.coords + 1
    pairs, kinds, factors = [], [], []

    def at(cells):
        return index[cells[:, 0], cells[:, 1], cells[:, 2]]

    def add(kind, factor, offsets, braced):
        for offset in offsets:
            offset = np.asarray(offset)
            other = at(coords + offset)
            keep = (other >= 0) & braced(offset)
            first = np.flatnonzero(keep)
            pairs.extend(zip(first, other[keep]))
            kinds.extend([kind] * len(first))
            factors.extend([factor] * len(first))

    everywhere = lambda offset: np.ones(len(coords), dtype=bool)  # noqa: E731

    def shares_face_neighbour(offset):
        a, b = np.zeros(3, int), np.zeros(3, int)
        axes = np.flatnonzero(offset)
        a[axes[0]], b[axes[1]] = offset[axes[0]], offset[axes[1]]
        return (at(coords + a) >= 0) | (at(coords + b) >= 0)

    def completes_cube(offset):
        corners = [np.array(c) * offset for c in itertools.product((0, 1), repeat=3)]
        return np.all([at(coords + c) >= 0 for c in corners], axis=0)

    add(AXIAL, 1.0, [(1, 0, 0), (0, 1, 0), (0, 0, 1)], everywhere)
    add(FACE_DIAGONAL, np.sqrt(2.0),
        [(1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1)], shares_face_neighbour)
    if body_diagonals:
        add(BODY_DIAGONAL, np.sqrt(3.0), [(1, 1, 1), (1, 1, -1), (1, -1, 1), (1, -1, -1)], completes_cube)
    return Springs(
        pairs=np.array(pairs, dtype=int).reshape(-1, 2),
        kind=np.array(kinds, dtype=int),
        length_factor=np.array(factors, dtype=float),
    )
