"""The nine damage scenarios of the paper (reference-spec section 2), as boxes of cells cut from the quadruped.

Each cut uses the original scripts' slices of the 6 x 6 x 5 grid (half of 6 is 3, half of 5 is 2), so a damaged
body stays on the same grid as the controller that drove it before the damage.
"""

from types import MappingProxyType

import numpy as np

from mjshift.structure.grid import Structure
from mjshift.structure.quadruped import GRID_SHAPE, QUADRUPED

_X_LOW, _X_HIGH = slice(0, 3), slice(3, 6)
_Y_LOW, _Y_HIGH = slice(0, 3), slice(3, 6)
_LEGS = slice(0, 2)
_ALL = slice(None)

_CUTS = {
    # the lower half (z = 0) of leg "front_right", x in {4, 5}, y in {0, 1}
    "half_leg": [(slice(4, 6), slice(0, 2), slice(0, 1))],
    # leg "front_left", x in {0, 1}, y in {0, 1}
    "one_leg": [(_X_LOW, _Y_LOW, _LEGS)],
    "two_adjacent_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_LOW, _LEGS)],
    "three_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_LOW, _LEGS), (_X_LOW, _Y_HIGH, _LEGS)],
    "all_legs": [(_ALL, _ALL, _LEGS)],
    "two_diagonal_legs": [(_X_LOW, _Y_LOW, _LEGS), (_X_HIGH, _Y_HIGH, _LEGS)],
    # one leg and the 27 torso voxels above it
    "quarter_body": [(_X_LOW, _Y_LOW, _ALL)],
    "half_body": [(_ALL, _Y_LOW, _ALL)],
    # everything but the x 3-5, y 3-5 column: 27 torso voxels and one leg
    "three_quarter_body": [(_X_LOW, _ALL, _ALL), (_X_HIGH, _Y_LOW, _ALL)],
}


def _cut_mask(boxes) -> np.ndarray:
    mask = np.zeros(GRID_SHAPE, dtype=bool)
    for box in boxes:
        mask[box] = True
    return mask


DAMAGES = MappingProxyType(
    {name: QUADRUPED.with_cells_removed(_cut_mask(boxes), name=name) for name, boxes in _CUTS.items()}
)
"""The nine damaged bodies by the paper's scenario name, in the paper's order."""


def damage(name: str) -> Structure:
    """The quadruped after the named damage scenario.

    Raises:
      KeyError: for an unknown name; the message lists the nine scenarios.
    """
    try:
        return DAMAGES[name]
    except KeyError:
        raise KeyError(f"unknown damage scenario {name!r}; choose one of: {', '.join(DAMAGES)}") from None
