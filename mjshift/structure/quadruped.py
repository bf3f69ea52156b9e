"""The paper's 140-voxel quadruped on the 6 x 6 x 5 grid (reference-spec section 1)."""

import numpy as np

from mjshift.structure.grid import Structure

GRID_SHAPE = (6, 6, 5)
"""The workspace (nx, ny, nz) of every robot in the paper, damaged ones included."""

LEGS = {
    "front_right": (slice(4, 6), slice(0, 2)),
    "front_left": (slice(0, 2), slice(0, 2)),
    "back_right": (slice(4, 6), slice(4, 6)),
    "back_left": (slice(0, 2), slice(4, 6)),
}
"""The four 2 x 2 x 2 legs by name, as (x, y) cell slices; each occupies z = 0 and 1."""


def quadruped_grid() -> np.ndarray:
    """(6, 6, 5) bool: a 6 x 6 x 3 torso on z = 2..4 standing on four 2 x 2 x 2 legs at the corners."""
    grid = np.zeros(GRID_SHAPE, dtype=bool)
    grid[:, :, 2:] = True
    for xs, ys in LEGS.values():
        grid[xs, ys, 0:2] = True
    return grid


QUADRUPED = Structure(quadruped_grid(), name="quadruped")
"""The undamaged robot: 140 voxels."""
