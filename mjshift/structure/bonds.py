"""The bond graph: the beam model's view of a structure (which voxels are bonded, and which pairs may collide).

Voxelyze (reference-spec section 3a) bonds every pair of face neighbours with a beam running from the voxel with
the lower cell index on the bond's axis (voxel 1) to its +x, +y or +z neighbour (voxel 2). Self-collision is only
checked between *surface* voxels (at least one face without a bond) that are more than three bonds apart.
Everything here depends on the structure alone, so it is computed once per structure and cached.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from mjshift.structure.grid import Structure

NEARBY_HOPS = 3
"""Voxels at most this many bonds apart never collide (the original's CalcNearby(..., (int)(2 * 1.5)))."""


@dataclass(frozen=True, eq=False)
class Bonds:
    """Bonds and contact candidates of one structure, in its voxel order.

    Attributes:
      cells: (n_voxels, 3) int cell indices (x, y, z).
      bond_v1, bond_v2: (n_bonds,) int voxel indices; voxel 2 is voxel 1's +axis neighbour.
      bond_axis: (n_bonds,) int axis of each bond, 0 = x, 1 = y, 2 = z.
      surface: (n_voxels,) bool, True for voxels with at least one unbonded face.
      pair_i, pair_j: (n_pairs,) int, surface voxel pairs (pair_i < pair_j) more than NEARBY_HOPS bonds apart:
        the only pairs that can ever get a contact.
    """

    cells: np.ndarray
    bond_v1: np.ndarray
    bond_v2: np.ndarray
    bond_axis: np.ndarray
    surface: np.ndarray
    pair_i: np.ndarray
    pair_j: np.ndarray

    @property
    def n_voxels(self) -> int:
        return len(self.cells)


def _face_bonds(structure: Structure) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(v1, v2, axis): one bond per pair of face neighbours, x bonds first, then y, then z."""
    index = np.full(structure.shape, -1, dtype=np.int64)
    x, y, z = structure.coords.T
    index[x, y, z] = np.arange(structure.n_voxels)
    v1, v2, axis = [], [], []
    for a in range(3):
        step = np.zeros(3, dtype=np.int64)
        step[a] = 1
        neighbour = structure.coords + step
        inside = neighbour[:, a] < structure.shape[a]
        first = np.flatnonzero(inside)
        second = index[tuple(neighbour[first].T)]
        bonded = second >= 0
        v1.append(first[bonded])
        v2.append(second[bonded])
        axis.append(np.full(int(bonded.sum()), a, dtype=np.int64))
    return np.concatenate(v1), np.concatenate(v2), np.concatenate(axis)


def _hops(n_voxels: int, v1: np.ndarray, v2: np.ndarray) -> np.ndarray:
    """(n_voxels, n_voxels) number of bonds on the shortest path between each pair of voxels."""
    adjacency = csr_matrix((np.ones(len(v1)), (v1, v2)), shape=(n_voxels, n_voxels))  # scipy refuses some small coo graphs
    return shortest_path(adjacency, directed=False, unweighted=True)


@functools.lru_cache(maxsize=64)
def bonds(structure: Structure) -> Bonds:
    """The bonds and contact candidates of a structure (cached per structure)."""
    v1, v2, axis = _face_bonds(structure)
    n = structure.n_voxels
    n_bonds_per_voxel = np.bincount(v1, minlength=n) + np.bincount(v2, minlength=n)
    surface = n_bonds_per_voxel < 6
    hops = _hops(n, v1, v2)
    i, j = np.nonzero(np.triu(hops > NEARBY_HOPS, k=1) & surface[:, None] & surface[None, :])
    for array in (v1, v2, axis, surface, i, j):
        array.flags.writeable = False
    return Bonds(structure.coords, v1, v2, axis, surface, i, j)
