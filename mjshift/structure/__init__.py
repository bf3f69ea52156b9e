"""Voxel structures: the grid type, the paper's quadruped and its nine damaged bodies, the built-in bodies, a
user's body (``load_body``) and a user's damage (``apply_damage``)."""

from mjshift.structure.bodies import BODIES, BodyError, load_body
from mjshift.structure.damage import DAMAGES, apply_damage, damage
from mjshift.structure.grid import Structure, StructureError, rotate_quarter_turns
from mjshift.structure.quadruped import GRID_SHAPE, QUADRUPED

__all__ = ["BODIES", "DAMAGES", "GRID_SHAPE", "QUADRUPED", "BodyError", "Structure", "StructureError",
           "apply_damage", "damage", "load_body", "rotate_quarter_turns"]
