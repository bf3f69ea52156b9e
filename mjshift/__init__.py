"""mjshift: automated shapeshifting for function recovery in damaged soft robots, on MuJoCo.

The pipeline, one module per arrow (engines are imported from their modules, so that this package and its
evolution layer load without MuJoCo):

  structure -> robot -> MJCF -> simulate -> fitness -> evolve -> campaign -> report / export
  mjshift.structure, mjshift.robot, mjshift.mjcf, mjshift.simulate.mujoco (main engine) and
  mjshift.simulate.beam (reference), mjshift.fitness, mjshift.evolve, mjshift.campaign, mjshift.report,
  mjshift.export; mjshift.render draws runs, mjshift.crosscheck compares the engines.

Configuration: mjshift.physics holds the values and presets (Physics, its MuJoCo settings MujocoPhysics and
their named MUJOCO_PRESETS), mjshift.settings reads physics settings from text (``--set``), and
mjshift.records.compat reads the records of earlier releases.
"""

from mjshift.fitness import WORST_FITNESS, displacement
from mjshift.physics import BIG, CONTROL_RECOVERY, PRESETS, PRETRAIN, SHAPE_RECOVERY, Physics
from mjshift.robot import Robot, RobotError
from mjshift.simulate.outcome import Outcome, Trajectory
from mjshift.structure import (
    BODIES,
    DAMAGES,
    GRID_SHAPE,
    QUADRUPED,
    BodyError,
    Structure,
    StructureError,
    apply_damage,
    damage,
    load_body,
    rotate_quarter_turns,
)
from mjshift.units import CM

__all__ = [
    "BIG", "BODIES", "CM", "CONTROL_RECOVERY", "DAMAGES", "GRID_SHAPE", "BodyError", "Outcome", "PRESETS", "PRETRAIN",
    "Physics", "QUADRUPED", "Robot", "RobotError", "SHAPE_RECOVERY", "Structure", "StructureError", "Trajectory",
    "WORST_FITNESS", "apply_damage", "damage", "displacement", "load_body", "rotate_quarter_turns",
]
