"""The spring network that holds a voxel structure together in MuJoCo.

Voxelyze joins face neighbours by beams with axial, shear, bending and torsion stiffness. Point masses joined by
axial springs alone have no shear stiffness and the structure collapses, so the network adds diagonal springs:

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

from mjshift.structure.bonds import bonds
from mjshift.structure.grid import Structure

AXIAL, FACE_DIAGONAL, BODY_DIAGONAL = 0, 1, 2
"""Spring kinds."""

BRACINGS = ("both", "alternate")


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
        return (np.take(scale, i, axis=-1) + np.take(scale, j, axis=-1)) * (0.5 * self.length_factor)


def _index_grid(structure: Structure) -> np.ndarray:
    """(nx, ny, nz) int: voxel index at each cell, -1 where empty; padded by one empty cell on each side."""
    index = np.full(tuple(n + 2 for n in structure.shape), -1, dtype=int)
    x, y, z = structure.coords.T
    index[x + 1, y + 1, z + 1] = np.arange(structure.n_voxels)
    return index


def springs(structure: Structure, bracing: str = "both", body_diagonals: bool = False) -> Springs:
    """The axial and diagonal springs of a structure (see the module docstring).

    Args:
      structure: the voxels.
      bracing: "both" puts both diagonals in every complete 2 x 2 square of voxels; "alternate" puts one, its
        direction alternating like a checkerboard (a cube with one diagonal per face is already rigid, and
        this has 30 % fewer springs). A square with three voxels gets its one possible diagonal either way.
      body_diagonals: also add the four body diagonals of every complete 2 x 2 x 2 cube.
    """
    if bracing not in BRACINGS:
        raise ValueError(f"bracing must be one of {BRACINGS}, got {bracing!r}")
    index = _index_grid(structure)
    pairs: list[tuple[int, int]] = []
    kinds: list[int] = []
    factors: list[float] = []

    def add(first: np.ndarray, second: np.ndarray, kind: int, factor: float) -> None:
        keep = (first >= 0) & (second >= 0)
        pairs.extend(zip(first[keep], second[keep]))
        kinds.extend([kind] * int(keep.sum()))
        factors.extend([factor] * int(keep.sum()))

    def shifted(offset) -> np.ndarray:
        """Voxel index at cell + offset for every cell of the padded grid (-1 outside)."""
        return np.roll(index, shift=[-o for o in offset], axis=(0, 1, 2))

    here = index.ravel()
    for axis in np.eye(3, dtype=int):
        add(here, shifted(axis).ravel(), AXIAL, 1.0)

    parity = np.indices(index.shape).sum(axis=0).ravel() % 2
    for a, b in ((0, 1), (0, 2), (1, 2)):
        ea, eb = np.eye(3, dtype=int)[a], np.eye(3, dtype=int)[b]
        corner_a, corner_b, far = shifted(ea).ravel(), shifted(eb).ravel(), shifted(ea + eb).ravel()
        full = (here >= 0) & (corner_a >= 0) & (corner_b >= 0) & (far >= 0)
        if bracing == "both":
            main, anti = np.ones_like(full), np.ones_like(full)
        else:
            main, anti = ~full | (parity == 0), ~full | (parity == 1)
        # a diagonal is only a brace if a third voxel of its square holds it: sharing a face neighbour
        main = main & ((corner_a >= 0) | (corner_b >= 0))
        anti = anti & ((here >= 0) | (far >= 0))
        add(np.where(main, here, -1), far, FACE_DIAGONAL, np.sqrt(2.0))
        add(np.where(anti, corner_a, -1), corner_b, FACE_DIAGONAL, np.sqrt(2.0))

    if body_diagonals:
        cube = [shifted(np.array(c)).ravel() for c in itertools.product((0, 1), repeat=3)]
        complete = np.all([c >= 0 for c in cube], axis=0)
        for c in range(4):  # corner c and its opposite 7 - c
            add(np.where(complete, cube[c], -1), cube[7 - c], BODY_DIAGONAL, np.sqrt(3.0))
    return Springs(
        pairs=np.array(pairs, dtype=int).reshape(-1, 2),
        kind=np.array(kinds, dtype=int),
        length_factor=np.array(factors, dtype=float),
    )


COLLISION_DIAMETER = 1.5
"""A voxel collides with another as a sphere of this diameter, in units of its current scale (Voxelyze's)."""


def self_collision_pairs(structure: Structure, reach: float) -> np.ndarray:
    """(n_pairs, 2) int voxel pairs that may touch each other: Voxelyze's collision candidates (surface voxels more
    than three bonds apart, mjshift.structure.bonds) whose cells are at most ``reach`` cells apart at rest."""

    candidates = bonds(structure)  # the one owner of Voxelyze's rule
    gap = np.linalg.norm(candidates.cells[candidates.pair_i] - candidates.cells[candidates.pair_j], axis=1)
    near = gap <= reach + 1e-9
    return np.stack([candidates.pair_i[near], candidates.pair_j[near]], axis=1).astype(int)
