"""Units. Everything inside the package is SI; conversions happen only at the edges.

The paper and the original simulator report lengths in voxel lengths, i.e. centimetres.
"""

CM = 0.01
"""One centimetre in metres; also the nominal voxel edge length L of the paper."""


def to_cm(metres: float) -> float:
    """Converts a length in metres to centimetres."""
    return metres / CM
