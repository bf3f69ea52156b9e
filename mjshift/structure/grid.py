"""Voxel structures: which cells of a regular grid hold a voxel.

A :class:`Structure` is a boolean ``(nx, ny, nz)`` array indexed ``[x, y, z]``, z up. Its voxels are numbered in
the original simulator's order (z slowest, then y, then x fastest), and every per-voxel array in the package,
shape ``(n_voxels,)``, follows that order. A structure must be non-empty and face-connected.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from mjshift.errors import MjshiftError


class StructureError(MjshiftError, ValueError):
    """A structure that cannot be simulated: empty, not 3-D, or falling apart into pieces."""


@dataclass(frozen=True, eq=False)
class Structure:
    """A set of occupied cells on a regular grid.

    Attributes:
      occupied: (nx, ny, nz) bool, True where a voxel sits; read-only.
      name: a label for reports and files, e.g. "quadruped" or "half_leg".
    """

    occupied: np.ndarray
    name: str = "custom"
    _coords: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        grid = np.asarray(self.occupied)
        if grid.ndim != 3:
            raise StructureError(f"structure {self.name!r}: occupied must be a 3-D (nx, ny, nz) array, got shape {grid.shape}")
        if grid.dtype != bool:
            if not np.all(np.isin(grid, (0, 1))):
                raise StructureError(f"structure {self.name!r}: occupied must be boolean (or 0/1), got values {np.unique(grid)[:5]}")
            grid = grid.astype(bool)
        if not grid.any():
            raise StructureError(f"structure {self.name!r} has no voxels")
        sizes = piece_sizes(grid)
        if len(sizes) != 1:
            raise StructureError(
                f"structure {self.name!r} is not face-connected: it falls apart into {len(sizes)} pieces of "
                f"{', '.join(map(str, sizes))} voxels"
            )
        grid = grid.copy()
        grid.flags.writeable = False
        object.__setattr__(self, "occupied", grid)
        # (z, y, x) argwhere is in z-major order; reverse the columns to get (x, y, z)
        coords = np.argwhere(grid.transpose(2, 1, 0))[:, ::-1].copy()
        coords.flags.writeable = False
        object.__setattr__(self, "_coords", coords)

    @property
    def shape(self) -> tuple[int, int, int]:
        """Grid size (nx, ny, nz) in cells."""
        return tuple(self.occupied.shape)

    @property
    def n_voxels(self) -> int:
        return len(self._coords)

    @property
    def coords(self) -> np.ndarray:
        """(n_voxels, 3) int cell indices (x, y, z), in voxel order."""
        return self._coords

    def to_grid(self, values: np.ndarray, fill: float = 0.0) -> np.ndarray:
        """Scatters a per-voxel array (n_voxels,) into a (nx, ny, nz) float grid, empty cells set to fill."""
        values = np.asarray(values, dtype=float)
        if values.shape != (self.n_voxels,):
            raise ValueError(f"values must have shape ({self.n_voxels},) for structure {self.name!r}, got {values.shape}")
        grid = np.full(self.shape, fill, dtype=float)
        x, y, z = self._coords.T
        grid[x, y, z] = values
        return grid

    def from_grid(self, grid: np.ndarray) -> np.ndarray:
        """Gathers a (nx, ny, nz) field at this structure's voxels, giving (n_voxels,) in voxel order."""
        grid = np.asarray(grid)
        if grid.shape != self.shape:
            raise ValueError(f"grid must have shape {self.shape} for structure {self.name!r}, got {grid.shape}")
        x, y, z = self._coords.T
        return grid[x, y, z]

    def with_cells_removed(self, cells: np.ndarray, name: str) -> Structure:
        """A new structure with the cells where ``cells`` (bool, grid-shaped) is True emptied."""
        return Structure(self.occupied & ~np.asarray(cells, dtype=bool), name=name)

    def __eq__(self, other) -> bool:
        return isinstance(other, Structure) and np.array_equal(self.occupied, other.occupied)

    def __hash__(self) -> int:
        return hash((self.shape, np.packbits(self.occupied).tobytes()))


def piece_sizes(occupied: np.ndarray) -> list[int]:
    """The voxel counts of the face-connected pieces of a (nx, ny, nz) bool grid, largest first ([] if empty)."""
    labels, n_parts = ndimage.label(occupied, structure=ndimage.generate_binary_structure(3, 1))
    return sorted(np.bincount(labels.ravel())[1:].tolist(), reverse=True) if n_parts else []


def rotate_quarter_turns(field_grid: np.ndarray, k: int) -> np.ndarray:
    """Rotates a (nx, ny, ...) grid field by k quarter-turns about z, as the original code rotates controllers.

    For k = 1, new[x, y, z] = old[y, nx - 1 - x, z] (numpy's rot90 on axes (0, 1)); k may be any integer.
    """
    field_grid = np.asarray(field_grid)
    if field_grid.ndim < 2:
        raise ValueError(f"field must be at least 2-D (nx, ny, ...), got shape {field_grid.shape}")
    return np.rot90(field_grid, k=k, axes=(0, 1)).copy()
