"""Voxel structures: the grid type, the paper's quadruped and its nine damaged bodies."""

from mjshift.structure.damage import DAMAGES, damage
from mjshift.structure.grid import Structure, StructureError, rotate_quarter_turns
from mjshift.structure.quadruped import GRID_SHAPE, QUADRUPED

__all__ = ["DAMAGES", "GRID_SHAPE", "QUADRUPED", "Structure", "StructureError", "damage", "rotate_quarter_turns"]
